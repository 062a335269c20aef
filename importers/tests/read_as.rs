//! Files as farms export them: a title above the header, text in other encodings, and the
//! report of what was guessed (header row, encoding, date forms, weight unit).

use importers::{
    DateForm, EncodingSource, Format, Kind, ReadAs, ReadOptions, Record, TextEncoding, UnitSource,
    WeightUnit, open_bytes,
};

use crate::util::*;
use crate::workbooks::xlsx;

/// Every row of a file and how it was read.
fn read_all(
    name: &str,
    bytes: impl Into<Vec<u8>>,
    options: &ReadOptions,
) -> (Vec<importers::Row>, ReadAs) {
    let mut rows = open_bytes(name, bytes.into(), options).expect("the file opens");
    let read: Vec<_> = rows.by_ref().collect::<Result<_, _>>().expect("rows");
    (read, rows.read_as())
}

fn name_of(record: &Record) -> Option<&str> {
    match record {
        Record::Worker(entry) => entry.name.as_deref(),
        other => panic!("expected a worker, got {other:?}"),
    }
}

fn utf16(text: &str, big_endian: bool) -> Vec<u8> {
    let bom: [u8; 2] = if big_endian {
        [0xFE, 0xFF]
    } else {
        [0xFF, 0xFE]
    };
    bom.into_iter()
        .chain(text.encode_utf16().flat_map(|unit| {
            if big_endian {
                unit.to_be_bytes()
            } else {
                unit.to_le_bytes()
            }
        }))
        .collect()
}

#[test]
fn a_title_and_a_blank_line_above_the_header_are_skipped_and_rows_keep_their_lines() {
    let text = "Packhouse export 04/06/2021\n\
                \n\
                WorkerID,FieldID,Net Wt (kg),Date,Time\n\
                001,F0,4.1,04/06/2021,07:00\n\
                002,F0,-1,04/06/2021,07:05\n";

    let (rows, read_as) = read_all("export.csv", text, &ReadOptions::default());

    assert_eq!(
        check_ins(&rows),
        [check_in("001", "F0", ymd(2021, 6, 4), hms(7, 0, 0), 4100)]
    );
    assert_eq!(
        reasons(&rows),
        [(5, "weight -1 kg is not positive".to_owned())]
    );
    assert_eq!((read_as.header_row, read_as.rows_above_header), (3, 1));
    assert_eq!(
        (read_as.weight_unit, read_as.weight_unit_source),
        (Some(WeightUnit::Kilograms), Some(UnitSource::Header))
    );
    assert_eq!(read_as.date_forms, [DateForm::DayFirst]);
    assert_eq!(read_as.notes().len(), 1);
    assert_eq!(
        read_as.lines()[0],
        "header on row 3 (1 row above it skipped): WorkerID, FieldID, Net Wt (kg), Date, Time"
    );
}

#[test]
fn a_semicolon_file_under_a_title_finds_its_delimiter_in_the_header() {
    let text =
        "Export Farma Wiśniewski\nWorkerID;FieldID;Weight;Date;Time\n1;F0;4,2;2021-06-04;07:00\n";

    let (rows, read_as) = read_all("trays.csv", text, &ReadOptions::default());

    assert_eq!(read_as.delimiter, Some(';'));
    assert_eq!(check_ins(&rows)[0].weight_g, 4);
}

#[test]
fn a_workbook_title_above_the_header_is_skipped_too() {
    let bytes = xlsx(|sheet| {
        sheet
            .write_string(0, 0, "Yield estimates for 5 June")
            .unwrap();
        for (column, name) in ["Date", "Block", "Yield (kg)"].into_iter().enumerate() {
            sheet.write_string(2, column as u16, name).unwrap();
        }
        sheet.write_string(3, 0, "2021-06-05").unwrap();
        sheet.write_string(3, 1, "F3").unwrap();
        sheet.write_number(3, 2, 850.0).unwrap();
    });

    let (rows, read_as) = read_all("estimates.xlsx", bytes, &ReadOptions::default());

    assert_eq!(
        (read_as.format, read_as.header_row, read_as.encoding),
        (Format::Xlsx, 3, None)
    );
    assert_eq!(accepted(&rows).len(), 1);
    assert_eq!(accepted(&rows)[0].0, 4);
}

#[test]
fn a_windows_1250_worker_list_keeps_polish_names_when_its_encoding_is_given() {
    let bytes =
        b"WorkerID,Name,Available\n7,Gabriela Wi\x9cniewska,y\n8,\xa3ucja B\xb9k,y\n".to_vec();
    let options = ReadOptions {
        encoding: Some(TextEncoding::Windows1250),
        ..ReadOptions::default()
    };

    let (rows, read_as) = read_all("workers_week_2021-W18.csv", bytes, &options);

    let names: Vec<_> = accepted(&rows)
        .iter()
        .map(|(_, r)| name_of(r).map(str::to_owned))
        .collect();
    assert_eq!(
        names,
        [
            Some("Gabriela Wiśniewska".to_owned()),
            Some("Łucja Bąk".to_owned())
        ]
    );
    assert_eq!(
        (read_as.encoding, read_as.encoding_source),
        (Some(TextEncoding::Windows1250), Some(EncodingSource::Given))
    );
    assert!(read_as.notes().is_empty());
}

#[test]
fn text_that_is_not_utf8_is_read_as_windows_1252_and_the_report_says_it_was_assumed() {
    let bytes = b"WorkerID,Name,Available\n7,Gabriela Wi\x9cniewska,y\n".to_vec();

    let (rows, read_as) = read_all("workers_week_2021-W18.csv", bytes, &ReadOptions::default());

    assert_eq!(name_of(&accepted(&rows)[0].1), Some("Gabriela Wiœniewska"));
    assert_eq!(
        (read_as.encoding, read_as.encoding_source),
        (
            Some(TextEncoding::Windows1252),
            Some(EncodingSource::Assumed)
        )
    );
    assert_eq!(read_as.notes(), [read_as.lines()[1].clone()]);
    let line = &read_as.lines()[1];
    assert!(
        line.starts_with("text in Windows-1252, assumed: the file is not UTF-8"),
        "{line}"
    );
}

#[test]
fn iso_8859_2_and_windows_1251_lists_read_with_their_encoding() {
    let latin2 = ReadOptions {
        encoding: Some(TextEncoding::Iso8859_2),
        ..ReadOptions::default()
    };
    let cyrillic = ReadOptions {
        encoding: Some(TextEncoding::Windows1251),
        ..ReadOptions::default()
    };

    let (polish, _) = read_all(
        "workers_week_2021-W18.csv",
        b"WorkerID,Name\n7,Wi\xb6niewska\n".to_vec(),
        &latin2,
    );
    let (bulgarian, _) = read_all(
        "workers_week_2021-W18.csv",
        b"WorkerID,Name\n9,\xc8\xe2\xe0\xed\n".to_vec(),
        &cyrillic,
    );

    assert_eq!(name_of(&accepted(&polish)[0].1), Some("Wiśniewska"));
    assert_eq!(name_of(&accepted(&bulgarian)[0].1), Some("Иван"));
}

#[test]
fn utf16_text_with_a_byte_order_mark_reads_in_either_byte_order() {
    // Excel's "Unicode text" is UTF-16 with tabs between cells.
    let text = "WorkerID\tName\tAvailable\r\n7\tŽofie Dvořáková\tyes\r\n8\tŁucja\tno\r\n";
    for big_endian in [false, true] {
        let (rows, read_as) = read_all(
            "workers_week_2021-W18.txt",
            utf16(text, big_endian),
            &ReadOptions::default(),
        );

        assert_eq!(accepted(&rows).len(), 2, "big endian: {big_endian}");
        assert_eq!(name_of(&accepted(&rows)[0].1), Some("Žofie Dvořáková"));
        assert_eq!(accepted(&rows)[1].0, 3, "rows keep their lines");
        let expected = if big_endian {
            TextEncoding::Utf16Be
        } else {
            TextEncoding::Utf16Le
        };
        assert_eq!(
            (read_as.encoding, read_as.encoding_source, read_as.delimiter),
            (
                Some(expected),
                Some(EncodingSource::ByteOrderMark),
                Some('\t')
            )
        );
    }
}

#[test]
fn a_byte_order_mark_wins_over_a_given_encoding() {
    let mut bytes = vec![0xEF, 0xBB, 0xBF];
    bytes.extend("WorkerID,Name\n7,Wiśniewska\n".as_bytes());
    let options = ReadOptions {
        encoding: Some(TextEncoding::Windows1250),
        ..ReadOptions::default()
    };

    let (rows, read_as) = read_all("workers_week_2021-W18.csv", bytes, &options);

    assert_eq!(name_of(&accepted(&rows)[0].1), Some("Wiśniewska"));
    assert_eq!(read_as.encoding_source, Some(EncodingSource::ByteOrderMark));
}

#[test]
fn the_date_forms_seen_and_where_the_weight_unit_came_from_are_reported() {
    let trays = "WorkerID,FieldID,Weight,Date,Time\n1,F0,4.1,2021-06-04,07:00\n2,F0,4.0,05/06/2021,07:00\n3,F0,x,07/06/2021,07:00\n";
    let pounds = ReadOptions {
        weight_unit: Some(WeightUnit::Pounds),
        ..ReadOptions::default()
    };
    let estimates = "Date,FieldID,EstimatedYield\n44351,F0,850\n";

    let (_, given) = read_all("trays.csv", trays, &pounds);
    let (_, default) = read_all("yields.csv", estimates, &ReadOptions::default());
    let (_, workers) = read_all(
        "workers.csv",
        "WorkerID,Week\n1,2021-W18\n",
        &ReadOptions::default(),
    );

    assert_eq!(given.date_forms, [DateForm::Iso, DateForm::DayFirst]);
    assert_eq!(
        (given.weight_unit, given.weight_unit_source),
        (Some(WeightUnit::Pounds), Some(UnitSource::Given))
    );
    assert_eq!(given.lines()[3], "weights in lb (as given)");
    assert_eq!(default.date_forms, [DateForm::SerialNumber]);
    assert_eq!(
        (default.weight_unit, default.weight_unit_source),
        (Some(WeightUnit::Kilograms), Some(UnitSource::Default))
    );
    assert_eq!(workers.date_forms, [DateForm::IsoWeek]);
    assert_eq!(workers.weight_unit, None);
}

#[test]
fn a_header_on_the_first_line_is_row_one_with_nothing_skipped() {
    let rows = open_bytes(
        "trays.csv",
        b"WorkerID,FieldID,Weight,Date,Time\n".to_vec(),
        &ReadOptions::default(),
    )
    .unwrap();

    assert_eq!((rows.kind(), rows.header_row()), (Kind::CheckIns, 1));
    assert!(rows.read_as().notes().is_empty());
}
