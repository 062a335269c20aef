//! What a zipped workbook (XLSX, XLSB, ODS) unpacks to, bounded before the spreadsheet
//! reader sees it: a 6 MB file can hold gigabytes of XML (a zip bomb), and a few bytes of
//! XML can name a sheet of millions of cells (`<c r="XFD1048576">`, ODS's
//! `number-columns-repeated`), which the reader would hold in memory as one dense range.
//!
//! Every entry is unpacked once here through a counter, stopping at [`MAX_UNPACKED_BYTES`]
//! (a declared size can lie), and each sheet's XML is scanned for the rectangle of cells
//! with a value that the reader would build, at most [`MAX_CELLS`]. A season's check-ins as
//! a workbook (a million trays in five columns) fits both; a bigger file is CSV's job.

use std::io::{Cursor, Read};

use crate::error::FileProblem;
use crate::forms::Format;

/// The most bytes a workbook's entries may unpack to, together.
pub const MAX_UNPACKED_BYTES: u64 = 256 << 20;
/// The most cells one sheet may span (rows × columns of its cells with a value).
pub const MAX_CELLS: u64 = 6_000_000;

/// Refuses a zipped workbook that unpacks to more than [`MAX_UNPACKED_BYTES`] or has a
/// sheet of more than [`MAX_CELLS`]; other formats pass (XLS is not compressed, so the
/// upload limit bounds it). A file that is not a readable zip passes too, for the
/// spreadsheet reader to say what is wrong with it.
pub(crate) fn check(bytes: &[u8], format: Format) -> Result<(), FileProblem> {
    if !matches!(format, Format::Xlsx | Format::Xlsb | Format::Ods) {
        return Ok(());
    }
    let Ok(mut archive) = zip::ZipArchive::new(Cursor::new(bytes)) else {
        return Ok(());
    };
    let mut unpacked = 0u64;
    let mut chunk = vec![0u8; 64 * 1024];
    for index in 0..archive.len() {
        let Ok(mut entry) = archive.by_index(index) else {
            return Ok(());
        };
        let name = entry
            .name()
            .map(|name| name.into_owned())
            .unwrap_or_default();
        let mut scanner = match format {
            Format::Xlsx if name.starts_with("xl/worksheets/") && name.ends_with(".xml") => {
                Some(Scanner::new(Layout::Xlsx))
            }
            Format::Ods if name == "content.xml" => Some(Scanner::new(Layout::Ods)),
            _ => None,
        };
        loop {
            let read = match entry.read(&mut chunk) {
                Ok(0) => break,
                Ok(read) => read,
                // Damage is the spreadsheet reader's to report.
                Err(_) => return Ok(()),
            };
            unpacked += read as u64;
            if unpacked > MAX_UNPACKED_BYTES {
                return Err(FileProblem::TooBig(format!(
                    "it unpacks to more than {} MiB (a workbook that large is best sent as CSV)",
                    MAX_UNPACKED_BYTES >> 20
                )));
            }
            if let Some(scanner) = &mut scanner {
                scanner.feed(&chunk[..read]);
                scanner.within_bounds(&name)?;
            }
        }
        if let Some(scanner) = &mut scanner {
            scanner.finish();
            scanner.within_bounds(&name)?;
        }
    }
    Ok(())
}

#[derive(Clone, Copy)]
enum Layout {
    Xlsx,
    Ods,
}

/// Reads a sheet's XML tag by tag (split at `<`, the tail carried to the next chunk) and
/// keeps the extent of its cells with a value.
struct Scanner {
    layout: Layout,
    carry: Vec<u8>,
    /// The largest rows × columns of a sheet (or an ODS table) seen so far.
    largest: u64,
    /// XLSX: the current row (1-based), the last column, and the extent of valued cells.
    row: u64,
    column: u64,
    rows: (u64, u64),
    columns: (u64, u64),
    /// ODS: rows of the table so far, rows up to the last with a value, the widest row;
    /// the current row's repeat, position and width up to its last valued cell.
    table_rows: u64,
    valued_rows: u64,
    widest: u64,
    row_repeat: u64,
    position: u64,
    width: u64,
}

impl Scanner {
    fn new(layout: Layout) -> Scanner {
        Scanner {
            layout,
            carry: Vec::new(),
            largest: 0,
            row: 0,
            column: 0,
            rows: (u64::MAX, 0),
            columns: (u64::MAX, 0),
            table_rows: 0,
            valued_rows: 0,
            widest: 0,
            row_repeat: 1,
            position: 0,
            width: 0,
        }
    }

    fn feed(&mut self, bytes: &[u8]) {
        self.carry.extend_from_slice(bytes);
        let Some(last) = self.carry.iter().rposition(|b| *b == b'<') else {
            return;
        };
        let text = std::mem::take(&mut self.carry);
        for tag in text[..last].split(|b| *b == b'<') {
            self.tag(tag);
        }
        self.carry = text[last..].to_vec();
    }

    fn finish(&mut self) {
        let text = std::mem::take(&mut self.carry);
        for tag in text.split(|b| *b == b'<') {
            self.tag(tag);
        }
        self.end_table();
    }

    /// The cells the sheet spans so far.
    fn cells(&self) -> u64 {
        let span = |(low, high): (u64, u64)| if high >= low { high - low + 1 } else { 0 };
        let xlsx = span(self.rows).saturating_mul(span(self.columns));
        let ods = self.valued_rows.saturating_mul(self.widest);
        self.largest.max(xlsx).max(ods)
    }

    fn within_bounds(&self, name: &str) -> Result<(), FileProblem> {
        let cells = self.cells();
        if cells > MAX_CELLS {
            return Err(FileProblem::TooBig(format!(
                "{name} spans at least {cells} cells, more than the {MAX_CELLS} a sheet may have (send it as CSV)"
            )));
        }
        Ok(())
    }

    /// One tag: the bytes after a `<`, up to the next.
    fn tag(&mut self, tag: &[u8]) {
        let end = tag.iter().position(|b| *b == b'>').unwrap_or(tag.len());
        let head = &tag[..end];
        let closed = head.ends_with(b"/");
        match self.layout {
            Layout::Xlsx => {
                if named(head, b"row") {
                    self.row = attribute(head, b"r=\"")
                        .and_then(|r| digits(&r))
                        .unwrap_or(self.row + 1);
                    self.column = 0;
                } else if named(head, b"c") {
                    let reference = attribute(head, b"r=\"");
                    let (column, row) = reference
                        .as_deref()
                        .and_then(cell_reference)
                        .unwrap_or((self.column + 1, self.row.max(1)));
                    self.column = column;
                    // A self-closing cell has no value (a styled blank): the reader skips it.
                    if !closed {
                        self.rows = (self.rows.0.min(row), self.rows.1.max(row));
                        self.columns = (self.columns.0.min(column), self.columns.1.max(column));
                    }
                }
            }
            Layout::Ods => {
                if named(head, b"table:table") || named(head, b"/table:table") {
                    self.end_table();
                } else if named(head, b"table:table-row") {
                    self.row_repeat = repeat(head, b"table:number-rows-repeated=\"");
                    self.position = 0;
                    self.width = 0;
                    if closed {
                        self.end_row();
                    }
                } else if named(head, b"/table:table-row") {
                    self.end_row();
                } else if named(head, b"table:table-cell")
                    || named(head, b"table:covered-table-cell")
                {
                    self.position = self
                        .position
                        .saturating_add(repeat(head, b"table:number-columns-repeated=\""));
                    let valued = !closed || contains(head, b"office:value-type=");
                    if valued {
                        self.width = self.position;
                    }
                }
            }
        }
    }

    fn end_row(&mut self) {
        self.table_rows = self.table_rows.saturating_add(self.row_repeat);
        if self.width > 0 {
            self.valued_rows = self.table_rows;
            self.widest = self.widest.max(self.width);
        }
        self.row_repeat = 1;
        self.width = 0;
    }

    fn end_table(&mut self) {
        self.largest = self.cells();
        self.table_rows = 0;
        self.valued_rows = 0;
        self.widest = 0;
    }
}

/// Whether a tag's head is the element `name` (followed by white space, `/` or its end).
fn named(head: &[u8], name: &[u8]) -> bool {
    head.starts_with(name)
        && head
            .get(name.len())
            .is_none_or(|b| b.is_ascii_whitespace() || *b == b'/')
}

fn contains(head: &[u8], needle: &[u8]) -> bool {
    head.windows(needle.len()).any(|w| w == needle)
}

/// The value of the attribute that starts with `prefix` (`r="`), up to its closing quote.
fn attribute(head: &[u8], prefix: &[u8]) -> Option<Vec<u8>> {
    let start = head
        .windows(prefix.len())
        .position(|w| w == prefix)
        .map(|at| at + prefix.len())?;
    // The attribute must start at a name boundary (` r="`, not `spr="`).
    if start > prefix.len() && !head[start - prefix.len() - 1].is_ascii_whitespace() {
        return None;
    }
    let rest = &head[start..];
    let end = rest.iter().position(|b| *b == b'"')?;
    Some(rest[..end].to_vec())
}

/// An ODS repeat count (1 when absent).
fn repeat(head: &[u8], prefix: &[u8]) -> u64 {
    attribute(head, prefix)
        .and_then(|value| digits(&value))
        .unwrap_or(1)
        .max(1)
}

fn digits(text: &[u8]) -> Option<u64> {
    std::str::from_utf8(text).ok()?.parse().ok()
}

/// `AB12` as (column 28, row 12).
fn cell_reference(reference: &[u8]) -> Option<(u64, u64)> {
    let letters = reference
        .iter()
        .take_while(|b| b.is_ascii_alphabetic())
        .count();
    if letters == 0 {
        return None;
    }
    let column = reference[..letters].iter().fold(0u64, |n, b| {
        n.saturating_mul(26)
            .saturating_add(u64::from(b.to_ascii_uppercase() - b'A' + 1))
    });
    Some((column, digits(&reference[letters..])?))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cells(layout: Layout, xml: &str, chunk: usize) -> u64 {
        let mut scanner = Scanner::new(layout);
        for part in xml.as_bytes().chunks(chunk) {
            scanner.feed(part);
        }
        scanner.finish();
        scanner.cells()
    }

    #[test]
    fn an_xlsx_sheet_spans_the_rectangle_of_its_valued_cells_however_it_is_chunked() {
        let xml = r#"<worksheet><sheetData><row r="2"><c r="B2" t="s"><v>0</v></c><c r="C2" s="1"/></row><row r="5"><c r="D5"><v>1</v></c></row><row><c><v>2</v></c></row></sheetData></worksheet>"#;
        for chunk in [1, 3, 7, 1000] {
            // Rows 2..=6, columns B..=D; the styled blank C2 counts for nothing.
            assert_eq!(cells(Layout::Xlsx, xml, chunk), 5 * 4, "chunk {chunk}");
        }
        let far = r#"<row r="1"><c r="A1"><v>1</v></c></row><row r="1048576"><c r="XFD1048576"><v>1</v></c></row>"#;
        assert_eq!(cells(Layout::Xlsx, far, 64), 1_048_576 * 16_384);
    }

    #[test]
    fn an_ods_table_counts_its_repeats_up_to_the_last_valued_cell_and_row() {
        // LibreOffice's padding: an empty rest of each row and a million empty rows.
        let padded = r#"<table:table table:name="a"><table:table-row><table:table-cell office:value-type="float" office:value="1"/><table:table-cell table:number-columns-repeated="1023"/></table:table-row><table:table-row table:number-rows-repeated="1048575"><table:table-cell table:number-columns-repeated="1024"/></table:table-row></table:table>"#;
        assert_eq!(cells(Layout::Ods, padded, 5), 1);
        let bomb = r#"<table:table table:name="b"><table:table-row table:number-rows-repeated="100000"><table:table-cell table:number-columns-repeated="1000" office:value-type="float" office:value="1"/></table:table-row></table:table>"#;
        assert_eq!(cells(Layout::Ods, bomb, 11), 100_000_000);
    }

    #[test]
    fn references_read_as_column_and_row() {
        assert_eq!(cell_reference(b"A1"), Some((1, 1)));
        assert_eq!(cell_reference(b"AB12"), Some((28, 12)));
        assert_eq!(cell_reference(b"12"), None);
    }
}
