//! Workbooks: XLSX written here with rust_xlsxwriter, ODS built here as a zip archive,
//! both read back through calamine.

use std::io::{Cursor, Write};

use importers::{Format, Kind, ReadOptions};
use rust_xlsxwriter::{ExcelDateTime, Format as CellFormat, Workbook, Worksheet};

use crate::util::xls::{XlsCell, xls};
use crate::util::*;

/// An XLSX file with one sheet filled in by `fill`.
pub fn xlsx(fill: impl FnOnce(&mut Worksheet)) -> Vec<u8> {
    let mut workbook = Workbook::new();
    fill(workbook.add_worksheet());
    workbook.save_to_buffer().unwrap()
}

fn header(sheet: &mut Worksheet, row: u32, names: &[&str]) {
    for (col, name) in names.iter().enumerate() {
        sheet.write_string(row, col as u16, *name).unwrap();
    }
}

fn date_cell() -> CellFormat {
    CellFormat::new().set_num_format("dd/mm/yyyy")
}

fn time_cell() -> CellFormat {
    CellFormat::new().set_num_format("hh:mm:ss")
}

#[test]
fn xlsx_date_and_time_cells_numbers_and_serials_all_read() {
    let bytes = xlsx(|sheet| {
        header(sheet, 0, &["WorkerID", "FieldID", "Weight", "Date", "Time"]);
        let date = ExcelDateTime::from_ymd(2020, 5, 4).unwrap();
        let time = ExcelDateTime::from_hms(7, 36, 44).unwrap();
        // Row 2: real date and time cells, a numeric worker id.
        sheet.write_number(1, 0, 1).unwrap();
        sheet.write_string(1, 1, "F0").unwrap();
        sheet.write_number(1, 2, 4000).unwrap();
        sheet
            .write_datetime_with_format(1, 3, &date, &date_cell())
            .unwrap();
        sheet
            .write_datetime_with_format(1, 4, &time, &time_cell())
            .unwrap();
        // Row 3: a text id with leading zeros, a serial date and a fraction of a day.
        sheet.write_string(2, 0, "001").unwrap();
        sheet.write_string(2, 1, "F0").unwrap();
        sheet.write_number(2, 2, 3999.6).unwrap();
        sheet.write_number(2, 3, 43955).unwrap();
        sheet.write_number(2, 4, 27_404.0 / 86_400.0).unwrap();
        // Row 4: dates and times as text.
        sheet.write_string(3, 0, "002").unwrap();
        sheet.write_string(3, 1, "F1").unwrap();
        sheet.write_string(3, 2, "4100").unwrap();
        sheet.write_string(3, 3, "04/05/2020").unwrap();
        sheet.write_string(3, 4, "07:36:44").unwrap();
    });
    let rows = read("checkins.xlsx", bytes).unwrap();
    let day = ymd(2020, 5, 4);
    let t = hms(7, 36, 44);
    assert_eq!(
        check_ins(&rows),
        vec![
            check_in("1", "F0", day, t, 4000),
            check_in("001", "F0", day, t, 4000),
            check_in("002", "F1", day, t, 4100),
        ]
    );
    assert_eq!(
        rows.iter().map(|r| r.row()).collect::<Vec<_>>(),
        vec![2, 3, 4]
    );
}

#[test]
fn xlsx_bad_rows_get_the_same_reasons_as_csv() {
    let bytes = xlsx(|sheet| {
        header(sheet, 0, &["WorkerID", "FieldID", "Weight", "Date", "Time"]);
        let rows: [[&str; 5]; 3] = [
            ["1", "F0", "", "31/02/2021", "07:00"],
            ["", "F0", "4000", "2021-05-04", "25:61"],
            ["3", "F0", "", "2021-05-04", "07:00"],
        ];
        for (r, cells) in rows.iter().enumerate() {
            for (c, text) in cells.iter().enumerate() {
                if !text.is_empty() {
                    sheet.write_string(r as u32 + 1, c as u16, *text).unwrap();
                }
            }
        }
        sheet.write_number(1, 2, -400).unwrap();
        sheet.write_number(3, 2, 60_000).unwrap();
    });
    let rows = read("checkins.xlsx", bytes).unwrap();
    assert_eq!(
        reasons(&rows),
        vec![
            (
                2,
                "weight -400 g is not positive; date 31/02/2021 does not exist".to_owned()
            ),
            (
                3,
                "no worker id; time 25:61 is not a time of day".to_owned()
            ),
            (
                4,
                "weight 60000 g is over the 50 kg limit for one tray".to_owned()
            ),
        ]
    );
    assert_eq!(rejects(&rows)[0].raw, "1,F0,-400,31/02/2021,07:00");
}

#[test]
fn an_xlsx_timestamp_cell_gives_date_and_time() {
    let bytes = xlsx(|sheet| {
        header(sheet, 0, &["Picker", "Block", "Net Wt (kg)", "Timestamp"]);
        let moment = ExcelDateTime::from_ymd(2020, 5, 4)
            .unwrap()
            .and_hms(7, 36, 44)
            .unwrap();
        sheet.write_string(1, 0, "9").unwrap();
        sheet.write_string(1, 1, "B2").unwrap();
        sheet.write_number(1, 2, 4.25).unwrap();
        let format = CellFormat::new().set_num_format("yyyy-mm-dd hh:mm:ss");
        sheet
            .write_datetime_with_format(1, 3, &moment, &format)
            .unwrap();
    });
    let rows = read("trays.xlsx", bytes).unwrap();
    assert_eq!(
        check_ins(&rows),
        vec![check_in("9", "B2", ymd(2020, 5, 4), hms(7, 36, 44), 4250)]
    );
}

#[test]
fn a_table_lower_on_the_sheet_keeps_its_spreadsheet_row_numbers_and_ignores_notes_beside_it() {
    let bytes = xlsx(|sheet| {
        header(sheet, 2, &["WorkerID", "FieldID", "Weight", "Date", "Time"]);
        for (c, text) in ["5", "F0", "-1", "2020-05-04", "07:00"].iter().enumerate() {
            sheet.write_string(3, c as u16, *text).unwrap();
        }
        sheet.write_string(3, 6, "scale was off").unwrap();
    });
    let rows = read("checkins.xlsx", bytes).unwrap();
    assert_eq!(
        reasons(&rows),
        vec![(4, "weight -1 g is not positive".to_owned())]
    );
}

#[test]
fn a_named_sheet_is_read_and_a_missing_one_is_named() {
    let mut workbook = Workbook::new();
    workbook
        .add_worksheet()
        .set_name("Notes")
        .unwrap()
        .write_string(0, 0, "Read me first")
        .unwrap();
    let sheet = workbook.add_worksheet().set_name("Workers").unwrap();
    header(sheet, 0, &["WorkerID", "Name", "Available"]);
    header(sheet, 1, &["1", "Ana", "yes"]);
    sheet.write_boolean(2, 0, true).unwrap();
    sheet.write_boolean(2, 2, false).unwrap();
    let bytes = workbook.save_to_buffer().unwrap();

    let options = ReadOptions {
        sheet: Some("workers".into()),
        week_start: Some(ymd(2021, 5, 5)),
        ..ReadOptions::default()
    };
    let rows = importers::open_bytes("w.xlsx", bytes.clone(), &options).unwrap();
    assert_eq!(
        (rows.kind(), rows.format(), rows.sheet()),
        (Kind::Workers, Format::Xlsx, Some("Workers"))
    );
    let rows: Vec<_> = rows.collect::<Result<_, _>>().unwrap();
    assert_eq!(accepted(&rows).len(), 2);

    let first = file_error_with("w.xlsx", bytes.clone(), &ReadOptions::default());
    assert!(
        first.starts_with("w.xlsx: not a table: the first row is the single cell 'Read me first'"),
        "{first}"
    );
    let missing = ReadOptions {
        sheet: Some("Trays".into()),
        ..ReadOptions::default()
    };
    assert_eq!(
        file_error_with("w.xlsx", bytes, &missing),
        "w.xlsx: there is no sheet named 'Trays' (the sheets are Notes, Workers)"
    );
}

#[test]
fn an_empty_workbook_sheet_is_an_empty_file() {
    let bytes = xlsx(|_| {});
    assert_eq!(
        file_error("empty.xlsx", bytes),
        "empty.xlsx: the file is empty"
    );
}

/// A minimal OpenDocument spreadsheet with one sheet of `rows` (cells already as ODS XML).
pub fn ods(rows: &[Vec<String>]) -> Vec<u8> {
    let mut content = String::from(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<office:document-content xmlns:office="urn:oasis:names:tc:opendocument:xmlns:office:1.0" xmlns:table="urn:oasis:names:tc:opendocument:xmlns:table:1.0" xmlns:text="urn:oasis:names:tc:opendocument:xmlns:text:1.0" office:version="1.2"><office:body><office:spreadsheet><table:table table:name="Trays">"#,
    );
    for row in rows {
        content.push_str("<table:table-row>");
        row.iter().for_each(|cell| content.push_str(cell));
        content.push_str("</table:table-row>");
    }
    content.push_str("</table:table></office:spreadsheet></office:body></office:document-content>");
    let manifest = r#"<?xml version="1.0" encoding="UTF-8"?>
<manifest:manifest xmlns:manifest="urn:oasis:names:tc:opendocument:xmlns:manifest:1.0" manifest:version="1.2"><manifest:file-entry manifest:full-path="/" manifest:media-type="application/vnd.oasis.opendocument.spreadsheet"/><manifest:file-entry manifest:full-path="content.xml" manifest:media-type="text/xml"/></manifest:manifest>"#;
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let stored =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    let deflated = zip::write::SimpleFileOptions::default();
    zip.start_file("mimetype", stored).unwrap();
    zip.write_all(b"application/vnd.oasis.opendocument.spreadsheet")
        .unwrap();
    zip.start_file("META-INF/manifest.xml", deflated).unwrap();
    zip.write_all(manifest.as_bytes()).unwrap();
    zip.start_file("content.xml", deflated).unwrap();
    zip.write_all(content.as_bytes()).unwrap();
    zip.finish().unwrap().into_inner()
}

pub fn text(value: &str) -> String {
    format!(
        r#"<table:table-cell office:value-type="string"><text:p>{value}</text:p></table:table-cell>"#
    )
}

fn float(value: f64) -> String {
    format!(
        r#"<table:table-cell office:value-type="float" office:value="{value}"><text:p>{value}</text:p></table:table-cell>"#
    )
}

fn date(iso: &str) -> String {
    format!(
        r#"<table:table-cell office:value-type="date" office:date-value="{iso}"><text:p>{iso}</text:p></table:table-cell>"#
    )
}

fn time(duration: &str) -> String {
    format!(
        r#"<table:table-cell office:value-type="time" office:time-value="{duration}"><text:p>{duration}</text:p></table:table-cell>"#
    )
}

#[test]
fn ods_date_and_time_cells_read_even_when_the_file_is_misnamed() {
    let bytes = ods(&[
        ["WorkerID", "FieldID", "Weight", "Date", "Time"]
            .map(text)
            .to_vec(),
        vec![
            text("001"),
            text("F0"),
            float(4000.0),
            date("2020-05-04"),
            time("PT07H36M44S"),
        ],
        vec![
            text("002"),
            text("F0"),
            float(-400.0),
            date("2020-05-04"),
            time("PT07H40M00S"),
        ],
    ]);
    let rows = importers::open_bytes("upload.bin", bytes, &ReadOptions::default()).unwrap();
    assert_eq!(rows.format(), Format::Ods);
    let rows: Vec<_> = rows.collect::<Result<_, _>>().unwrap();
    assert_eq!(
        check_ins(&rows),
        vec![check_in("001", "F0", ymd(2020, 5, 4), hms(7, 36, 44), 4000)]
    );
    assert_eq!(
        reasons(&rows),
        vec![(3, "weight -400 g is not positive".to_owned())]
    );
}

#[test]
fn an_ods_date_time_cell_reads_as_a_timestamp() {
    let bytes = ods(&[
        ["Worker", "Field", "Weight (g)", "DateTime"]
            .map(text)
            .to_vec(),
        vec![
            text("7"),
            text("F2"),
            float(4000.0),
            date("2020-05-04T07:36:44"),
        ],
    ]);
    let rows = read("trays.ods", bytes).unwrap();
    assert_eq!(
        check_ins(&rows),
        vec![check_in("7", "F2", ymd(2020, 5, 4), hms(7, 36, 44), 4000)]
    );
}

#[test]
fn an_xls_workbook_reads_text_number_date_and_time_cells() {
    let header = ["WorkerID", "FieldID", "Weight", "Date", "Time"]
        .map(XlsCell::Text)
        .into_iter()
        .collect();
    let bytes = xls(
        "Trays",
        &[
            header,
            vec![
                XlsCell::Text("001"),
                XlsCell::Text("F0"),
                XlsCell::Number(4000.0),
                XlsCell::Date(43955.0),
                XlsCell::Time(27_404.0 / 86_400.0),
            ],
            vec![
                XlsCell::Number(2.0),
                XlsCell::Text("F0"),
                XlsCell::Number(-400.0),
                XlsCell::Date(43955.0),
                XlsCell::Time(0.5),
            ],
        ],
    );
    let rows = importers::open_bytes("old.xls", bytes, &ReadOptions::default()).unwrap();
    assert_eq!((rows.format(), rows.sheet()), (Format::Xls, Some("Trays")));
    let rows: Vec<_> = rows.collect::<Result<_, _>>().unwrap();
    assert_eq!(
        check_ins(&rows),
        vec![check_in("001", "F0", ymd(2020, 5, 4), hms(7, 36, 44), 4000)]
    );
    assert_eq!(
        reasons(&rows),
        vec![(3, "weight -400 g is not positive".to_owned())]
    );
}

/// The workbook with `entry` replaced (or added) by `data`, deflated.
fn with_entry(bytes: &[u8], entry: &str, write: impl FnOnce(&mut dyn Write)) -> Vec<u8> {
    use std::io::Read;
    let mut archive = zip::ZipArchive::new(Cursor::new(bytes)).unwrap();
    let mut out = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default().compression_level(Some(1));
    for index in 0..archive.len() {
        let mut file = archive.by_index(index).unwrap();
        let name = file.name().unwrap().into_owned();
        if name == entry {
            continue;
        }
        let mut data = Vec::new();
        file.read_to_end(&mut data).unwrap();
        out.start_file(name, options).unwrap();
        out.write_all(&data).unwrap();
    }
    out.start_file(entry, options).unwrap();
    write(&mut out);
    out.finish().unwrap().into_inner()
}

fn a_check_in_sheet() -> Vec<u8> {
    xlsx(|sheet| {
        header(sheet, 0, &["WorkerID", "FieldID", "Weight", "Date", "Time"]);
        for (col, value) in ["W1", "F1", "400", "2021-05-04", "07:00"]
            .iter()
            .enumerate()
        {
            sheet.write_string(1, col as u16, *value).unwrap();
        }
    })
}

#[test]
fn a_workbook_that_unpacks_to_more_than_the_bound_is_refused_unread() {
    let good = a_check_in_sheet();
    assert_eq!(accepted(&read("c.xlsx", good.clone()).unwrap()).len(), 1);

    // 257 MiB of zeros, deflated at the fastest level to under 4 MB.
    let bomb = with_entry(&good, "xl/media/padding.bin", |out| {
        let zeros = vec![0u8; 1 << 20];
        for _ in 0..257 {
            out.write_all(&zeros).unwrap();
        }
    });
    assert!(bomb.len() < 4 << 20, "{} bytes", bomb.len());
    assert_eq!(
        file_error("c.xlsx", bomb),
        "c.xlsx: too big to read: it unpacks to more than 256 MiB (a workbook that large is best sent as CSV)"
    );
}

#[test]
fn a_sheet_spanning_millions_of_cells_is_refused_before_it_is_loaded() {
    // Two cells, A1 and E2000000: the reader would hold the 10-million-cell rectangle.
    let far = with_entry(&a_check_in_sheet(), "xl/worksheets/sheet1.xml", |out| {
        out.write_all(
            br#"<?xml version="1.0" encoding="UTF-8" standalone="yes"?>
<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main"><sheetData><row r="1"><c r="A1" t="inlineStr"><is><t>WorkerID</t></is></c></row><row r="2000000"><c r="E2000000"><v>1</v></c></row></sheetData></worksheet>"#,
        )
        .unwrap();
    });
    let error = file_error("c.xlsx", far);
    assert!(
        error.starts_with(
            "c.xlsx: too big to read: xl/worksheets/sheet1.xml spans at least 10000000 cells"
        ),
        "{error}"
    );

    // An ODS row of 1,000 valued cells repeated 10,000 times: 10 million cells from a line.
    let ods_bomb = with_entry(&ods(&[vec![text("WorkerID")]]), "content.xml", |out| {
        out.write_all(
            br#"<?xml version="1.0" encoding="UTF-8"?><office:document-content xmlns:office="urn:oasis:names:tc:opendocument:xmlns:office:1.0" xmlns:table="urn:oasis:names:tc:opendocument:xmlns:table:1.0" xmlns:text="urn:oasis:names:tc:opendocument:xmlns:text:1.0" office:version="1.2"><office:body><office:spreadsheet><table:table table:name="Trays"><table:table-row table:number-rows-repeated="10000"><table:table-cell table:number-columns-repeated="1000" office:value-type="float" office:value="1"/></table:table-row></table:table></office:spreadsheet></office:body></office:document-content>"#,
        )
        .unwrap();
    });
    let error = file_error("c.ods", ods_bomb);
    assert!(
        error.starts_with("c.ods: too big to read: content.xml spans at least 10000000 cells"),
        "{error}"
    );
}
