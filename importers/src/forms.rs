//! How a file and its dates are written: the file format, told from the content, and the
//! forms its dates take. Opening a file, reading a value and reporting what was read all
//! name these, so they sit here, in a module that uses no other module of the crate.

/// A file format we read.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "UPPERCASE")]
pub enum Format {
    /// Delimited text: comma, semicolon or tab.
    Csv,
    /// Excel 2007+ workbook.
    Xlsx,
    /// Excel binary workbook.
    Xlsb,
    /// Excel 97–2003 workbook.
    Xls,
    /// OpenDocument spreadsheet.
    Ods,
}

impl Format {
    /// The format's usual name: `CSV`, `XLSX`, `XLSB`, `XLS` or `ODS`.
    pub fn as_str(self) -> &'static str {
        match self {
            Format::Csv => "CSV",
            Format::Xlsx => "XLSX",
            Format::Xlsb => "XLSB",
            Format::Xls => "XLS",
            Format::Ods => "ODS",
        }
    }
}

/// A way dates were written in a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DateForm {
    /// `YYYY-MM-DD` (and the paper's `2020 - 05 - 04`).
    Iso,
    /// `DD/MM/YYYY`, day first (UK farms), read so when no date format is given.
    DayFirst,
    /// The caller's chrono format ([`crate::ReadOptions::date_format`]).
    GivenFormat,
    /// A workbook's date cells.
    DateCell,
    /// Spreadsheet serial numbers (days since 1899-12-30).
    SerialNumber,
    /// ISO weeks such as `2021-W18` (a worker list's week).
    IsoWeek,
}

impl DateForm {
    const ALL: [DateForm; 6] = [
        DateForm::Iso,
        DateForm::DayFirst,
        DateForm::GivenFormat,
        DateForm::DateCell,
        DateForm::SerialNumber,
        DateForm::IsoWeek,
    ];
}

/// The date forms seen so far in a file.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct DateForms(u8);

impl DateForms {
    /// Notes that a date was read in `form`.
    pub(crate) fn note(&mut self, form: DateForm) {
        self.0 |= 1 << form as u8;
    }

    pub(crate) fn to_vec(self) -> Vec<DateForm> {
        DateForm::ALL
            .into_iter()
            .filter(|&form| self.0 & (1 << form as u8) != 0)
            .collect()
    }
}
