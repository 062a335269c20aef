//! Streaming rows out of delimited text.
//!
//! One `csv::ByteRecord` is reused for every row and cells are borrowed from it, so a
//! row costs no allocation beyond the record's own strings.

use std::borrow::Cow;
use std::io::Read;

use csv::ByteRecord;

use crate::cell::{Cell, Cells};
use crate::error::FileProblem;

/// The delimiter of a table: the most frequent of `,`, `;` and tab (outside quotes) in its
/// first line that has any — a title line above the header has none — `,` on a tie or when
/// no line has one.
pub(crate) fn sniff_delimiter(head: &[u8]) -> u8 {
    let delimiters = [b',', b';', b'\t'];
    let mut counts = [0usize; 3];
    let mut quoted = false;
    for &byte in head {
        match byte {
            b'"' => quoted = !quoted,
            b'\n' | b'\r' if !quoted && counts != [0; 3] => break,
            _ if quoted => {}
            _ => {
                if let Some(i) = delimiters.iter().position(|&d| d == byte) {
                    counts[i] += 1;
                }
            }
        }
    }
    let best = (0..3).fold(0, |best, i| if counts[i] > counts[best] { i } else { best });
    delimiters[best]
}

/// Rows of a delimited text file.
pub(crate) struct CsvSource {
    reader: csv::Reader<Box<dyn Read + Send>>,
    record: ByteRecord,
    delimiter: u8,
    /// The row number given to the last record read.
    last_row: u64,
}

impl CsvSource {
    /// A reader over `input`: UTF-8 text (decoded already if the file was not) after any
    /// byte order mark.
    pub(crate) fn new(input: Box<dyn Read + Send>, delimiter: u8) -> CsvSource {
        let reader = csv::ReaderBuilder::new()
            .delimiter(delimiter)
            .has_headers(false)
            .flexible(true)
            .buffer_capacity(1 << 16)
            .from_reader(input);
        CsvSource {
            reader,
            record: ByteRecord::new(),
            delimiter,
            last_row: 0,
        }
    }

    /// The delimiter, as the character raw rows are joined with.
    pub(crate) fn delimiter(&self) -> char {
        char::from(self.delimiter)
    }

    /// Reads the next non-blank row and the line it starts on (1 for the first line);
    /// `None` at the end of the file.
    pub(crate) fn next_row(&mut self) -> Option<Result<(u64, CsvRow<'_>), FileProblem>> {
        loop {
            match self.reader.read_byte_record(&mut self.record) {
                Ok(false) => return None,
                Ok(true) if is_blank(&self.record) => continue,
                Ok(true) => break,
                Err(error) => return Some(Err(FileProblem::Io(csv_io_error(error)))),
            }
        }
        let row_number = self.row_number();
        let row = CsvRow {
            record: &self.record,
        };
        Some(Ok((row_number, row)))
    }

    /// The line the record just read starts on.
    ///
    /// The csv reader skips blank lines and reports the line where the gap before a
    /// record starts; the lines it consumed in all are known after the read. Those are
    /// the blank lines, the newlines inside quoted cells, and the record's own
    /// terminator (assumed present: only a last record can lack it, which then reads one
    /// line late if blank lines precede it). Files ending lines with a bare `\r` count
    /// no lines at all, so rows are at least numbered one after another.
    fn row_number(&mut self) -> u64 {
        let gap_start = self.record.position().map_or(1, |p| p.line());
        let consumed = self.reader.position().line() - gap_start;
        let inside = self
            .record
            .as_slice()
            .iter()
            .filter(|&&b| b == b'\n')
            .count() as u64;
        let blank_lines = consumed.saturating_sub(inside).saturating_sub(1);
        self.last_row = (gap_start + blank_lines).max(self.last_row + 1);
        self.last_row
    }
}

fn is_blank(record: &ByteRecord) -> bool {
    record
        .iter()
        .all(|bytes| bytes.iter().all(u8::is_ascii_whitespace))
}

fn csv_io_error(error: csv::Error) -> std::io::Error {
    match error.into_kind() {
        csv::ErrorKind::Io(error) => error,
        other => std::io::Error::other(format!("{other:?}")),
    }
}

/// One row, borrowed from the reader's record.
pub(crate) struct CsvRow<'r> {
    record: &'r ByteRecord,
}

impl Cells for CsvRow<'_> {
    fn cell(&self, index: usize) -> Cell<'_> {
        match self.record.get(index) {
            Some(bytes) => Cell::text(decode(bytes)),
            None => Cell::Empty,
        }
    }

    fn len(&self) -> usize {
        self.record.len()
    }

    fn raw(&self, delimiter: char) -> String {
        let mut raw = String::new();
        for (i, bytes) in self.record.iter().enumerate() {
            if i > 0 {
                raw.push(delimiter);
            }
            raw.push_str(&decode(bytes));
        }
        raw
    }
}

/// A cell's text; bytes that are not UTF-8 in a file taken for UTF-8 become U+FFFD.
fn decode(bytes: &[u8]) -> Cow<'_, str> {
    String::from_utf8_lossy(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_delimiter_is_the_commonest_separator_in_the_header() {
        assert_eq!(sniff_delimiter(b"a,b,c\n1;2;3;4;5"), b',');
        assert_eq!(sniff_delimiter(b"a;b;c\r\n"), b';');
        assert_eq!(sniff_delimiter(b"a\tb\tc"), b'\t');
        assert_eq!(sniff_delimiter(b"\"a;b\",c"), b',');
        assert_eq!(sniff_delimiter(b"single"), b',');
        assert_eq!(sniff_delimiter(b"Export 04/06/2021\n\na;b;c\n"), b';');
    }
}
