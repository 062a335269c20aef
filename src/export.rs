//! A plan as a file: one row per member (date, team leader, fields, worker id and name, role,
//! level, speed), as CSV or XLSX. The web's export routes and `harvest export` write the same bytes.

use rust_xlsxwriter::{Format, Workbook};

use crate::db::teams::ExportRow;
use crate::error::{Error, Result};

/// The header row of both formats.
pub const HEADER: [&str; 8] = [
    "date",
    "team_leader",
    "fields",
    "worker_id",
    "worker_name",
    "role",
    "level",
    "speed_g_per_s",
];

/// Between a team's fields in the `fields` column.
const FIELD_SEPARATOR: &str = ";";

/// A text cell as a spreadsheet may read it safely: one that begins with `=`, `+`, `-`, `@`,
/// a tab or a carriage return would be run as a formula when the file is opened (a worker
/// named `=HYPERLINK(…)`), so it gets a leading `'`, as OWASP's "CSV injection" page advises.
/// Only the farm's text goes through here (ids, names, fields): the numbers this program
/// writes, such as a level of `-1`, are numbers and stay as they are.
pub fn csv_text(cell: &str) -> std::borrow::Cow<'_, str> {
    if cell.starts_with(['=', '+', '-', '@', '\t', '\r']) {
        format!("'{cell}").into()
    } else {
        cell.into()
    }
}

/// The rows as CSV (comma-separated, a header row, speeds to 0.01 g/s); the farm's text is
/// neutralised by [`csv_text`].
pub fn to_csv(rows: &[ExportRow]) -> Result<Vec<u8>> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let failed = |e: csv::Error| Error::Invalid(format!("export: {e}"));
    writer.write_record(HEADER).map_err(failed)?;
    for row in rows {
        writer
            .write_record([
                row.date.to_string(),
                csv_text(&row.team_leader).into_owned(),
                csv_text(&row.fields.join(FIELD_SEPARATOR)).into_owned(),
                csv_text(&row.worker_id).into_owned(),
                csv_text(row.worker_name.as_deref().unwrap_or_default()).into_owned(),
                row.role.to_string(),
                row.level.to_string(),
                format!("{:.2}", row.speed_g_per_s),
            ])
            .map_err(failed)?;
    }
    writer
        .into_inner()
        .map_err(|e| Error::Invalid(format!("export: {e}")))
}

/// The rows as an XLSX workbook with one sheet, `plan`; level and speed are numbers.
pub fn to_xlsx(rows: &[ExportRow]) -> Result<Vec<u8>> {
    let failed = |e: rust_xlsxwriter::XlsxError| Error::Invalid(format!("export: {e}"));
    let mut workbook = Workbook::new();
    let bold = Format::new().set_bold();
    let speed = Format::new().set_num_format("0.00");
    let sheet = workbook.add_worksheet();
    sheet.set_name("plan").map_err(failed)?;
    for (col, name) in HEADER.iter().enumerate() {
        sheet
            .write_string_with_format(0, col as u16, *name, &bold)
            .map_err(failed)?;
    }
    for (i, row) in rows.iter().enumerate() {
        let r = i as u32 + 1;
        sheet
            .write_string(r, 0, row.date.to_string())
            .map_err(failed)?;
        sheet.write_string(r, 1, &row.team_leader).map_err(failed)?;
        sheet
            .write_string(r, 2, row.fields.join(FIELD_SEPARATOR))
            .map_err(failed)?;
        sheet.write_string(r, 3, &row.worker_id).map_err(failed)?;
        if let Some(name) = &row.worker_name {
            sheet.write_string(r, 4, name).map_err(failed)?;
        }
        sheet
            .write_string(r, 5, row.role.as_str())
            .map_err(failed)?;
        sheet
            .write_number(r, 6, f64::from(row.level))
            .map_err(failed)?;
        sheet
            .write_number_with_format(r, 7, row.speed_g_per_s, &speed)
            .map_err(failed)?;
    }
    workbook.save_to_buffer().map_err(failed)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_a_spreadsheet_would_run_as_formulas_are_neutralised() {
        for formula in [
            "=HYPERLINK(\"http://x/?leak\",\"Click\")",
            "@SUM(A1:A9)",
            "+1+1",
            "-2+3",
            "\tcmd",
            "\r=1",
        ] {
            assert_eq!(csv_text(formula), format!("'{formula}"));
        }
        for plain in ["Ana Horvat", "W-017", "", "1+1", "O'Neill"] {
            assert_eq!(csv_text(plain), plain);
        }
    }
}
