//! Rows of one sheet of a workbook (XLSX, XLS, XLSB, ODS), read with calamine.

use std::borrow::Cow;
use std::io::Cursor;

use calamine::{Data, Ods, Range, Reader as _, Sheets, Xls, Xlsb, Xlsx};
use chrono::NaiveDate;

use crate::cell::{Cell, Cells};
use crate::error::FileProblem;
use crate::forms::Format;
use crate::value::serial_time;

/// The rows of one sheet, loaded whole (workbooks are not streamable).
pub(crate) struct SheetSource {
    range: Range<Data>,
    /// The next row to read, relative to the range.
    next: usize,
    /// The spreadsheet row number of the range's first row.
    first_row: u64,
    /// Columns under a header; cells right of them are ignored (notes beside a table).
    width: usize,
    sheet: String,
}

impl SheetSource {
    /// Opens the named sheet, or the first one, of a workbook in `format`, once
    /// [`super::unpacked::check`] has bounded what it unpacks to.
    pub(crate) fn open(
        bytes: Vec<u8>,
        format: Format,
        sheet: Option<&str>,
    ) -> Result<SheetSource, FileProblem> {
        super::unpacked::check(&bytes, format)?;
        let cursor = Cursor::new(bytes);
        // Reader messages can span lines; a file error is one line.
        let failed = |message: String| FileProblem::Workbook {
            format: format.as_str(),
            message: message.split_whitespace().collect::<Vec<_>>().join(" "),
        };
        let mut workbook: Sheets<Cursor<Vec<u8>>> = match format {
            Format::Xlsx => Sheets::Xlsx(Xlsx::new(cursor).map_err(|e| failed(e.to_string()))?),
            Format::Xlsb => Sheets::Xlsb(Xlsb::new(cursor).map_err(|e| failed(e.to_string()))?),
            Format::Xls => Sheets::Xls(Xls::new(cursor).map_err(|e| failed(e.to_string()))?),
            Format::Ods => Sheets::Ods(Ods::new(cursor).map_err(|e| failed(e.to_string()))?),
            Format::Csv => return Err(failed("not a workbook".to_owned())),
        };
        let names = workbook.sheet_names();
        let name = match sheet {
            Some(wanted) => names
                .iter()
                .find(|name| name.as_str() == wanted)
                .or_else(|| names.iter().find(|name| name.eq_ignore_ascii_case(wanted)))
                .ok_or_else(|| FileProblem::NoSuchSheet {
                    sheet: wanted.to_owned(),
                    found: names.clone(),
                })?,
            None => names.first().ok_or(FileProblem::Empty)?,
        }
        .clone();
        let range = workbook
            .worksheet_range(&name)
            .map_err(|e| failed(e.to_string()))?;
        let first_row = range.start().map_or(0, |(row, _)| u64::from(row)) + 1;
        Ok(SheetSource {
            range,
            next: 0,
            first_row,
            width: 0,
            sheet: name,
        })
    }

    /// The sheet being read.
    pub(crate) fn sheet(&self) -> &str {
        &self.sheet
    }

    /// Limits rows to the columns under a header, from now on.
    pub(crate) fn set_width(&mut self, width: usize) {
        self.width = width;
    }

    /// The next non-blank row and its spreadsheet row number; `None` after the last.
    pub(crate) fn next_row(&mut self) -> Option<(u64, SheetRow<'_>)> {
        let height = self.range.height();
        let width = if self.width == 0 {
            self.range.width()
        } else {
            self.width
        };
        while self.next < height {
            let index = self.next;
            self.next += 1;
            let row = SheetRow {
                range: &self.range,
                row: index,
                width,
            };
            if !row.is_blank() {
                return Some((self.first_row + index as u64, row));
            }
        }
        None
    }
}

/// One row of a sheet.
pub(crate) struct SheetRow<'r> {
    range: &'r Range<Data>,
    row: usize,
    width: usize,
}

impl Cells for SheetRow<'_> {
    fn cell(&self, index: usize) -> Cell<'_> {
        if index >= self.width {
            return Cell::Empty;
        }
        self.range.get((self.row, index)).map_or(Cell::Empty, cell)
    }

    fn len(&self) -> usize {
        self.width
    }
}

fn cell(data: &Data) -> Cell<'_> {
    match data {
        Data::Empty => Cell::Empty,
        Data::String(text) | Data::DateTimeIso(text) | Data::DurationIso(text) => {
            Cell::text(Cow::Borrowed(text))
        }
        Data::Int(n) => Cell::Number(*n as f64),
        Data::Float(n) => Cell::Number(*n),
        Data::Bool(b) => Cell::Bool(*b),
        Data::Error(error) => Cell::Text(Cow::Owned(error.to_string())),
        Data::DateTime(moment) => {
            let serial = moment.as_f64();
            let time_s = serial_time(serial).unwrap_or(0);
            if moment.is_duration() || serial < 1.0 {
                return Cell::DateTime { date: None, time_s };
            }
            let (year, month, day, hour, minute, second, _) = moment.to_ymd_hms_milli();
            match NaiveDate::from_ymd_opt(i32::from(year), u32::from(month), u32::from(day)) {
                Some(date) => Cell::DateTime {
                    date: Some(date),
                    time_s: u32::from(hour) * 3600 + u32::from(minute) * 60 + u32::from(second),
                },
                // Only the spreadsheet's phantom 29 February 1900 lands here.
                None => Cell::Number(serial),
            }
        }
    }
}
