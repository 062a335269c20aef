//! Opening a file: telling its format from its content, reading its header row, and
//! iterating its rows.

use std::fs::File;
use std::io::{Cursor, Read};
use std::path::Path;

use chrono::format::{Item, StrftimeItems};

use crate::cell::Cells;
use crate::encoding::{Decoded, EncodingSource, TextEncoding};
use crate::error::{FileError, FileProblem};
use crate::forms::{DateForms, Format};
use crate::header::Header;
use crate::kind::Kind;
use crate::layout::{Layout, weight_unit};
use crate::options::{ReadOptions, WeightUnit};
use crate::read_as::{ReadAs, UnitSource};
use crate::shown::{MESSAGE_CHARS, RAW_CHARS, control_character, shown};
use crate::source::csv::{CsvSource, sniff_delimiter};
use crate::source::sheet::SheetSource;
use crate::value::Conventions;
use crate::{Reject, Row};

/// How much of a file is looked at to tell its format.
const HEAD_BYTES: usize = 64 * 1024;

/// What the first bytes of a file say it is.
enum Sniffed {
    Text {
        /// Bytes of a byte order mark to skip.
        bom: usize,
        encoding: TextEncoding,
        source: EncodingSource,
    },
    Workbook(Format),
}

/// Tells a file's format from its content; the extension only chooses between
/// workbook formats sharing a container. Anything else is taken for text, checked once
/// decoded ([`text_source`]).
fn sniff(head: &[u8], file_name: &str, encoding: Option<TextEncoding>) -> Sniffed {
    let extension = Path::new(file_name)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if head.starts_with(b"PK\x03\x04") {
        // An ODS names its type in an uncompressed first entry; XLSX and XLSB do not.
        let ods = contains(head, b"application/vnd.oasis.opendocument.spreadsheet");
        return Sniffed::Workbook(match extension.as_deref() {
            _ if ods => Format::Ods,
            Some("ods") => Format::Ods,
            Some("xlsb") => Format::Xlsb,
            _ => Format::Xlsx,
        });
    }
    if head.starts_with(&[0xD0, 0xCF, 0x11, 0xE0, 0xA1, 0xB1, 0x1A, 0xE1]) {
        return Sniffed::Workbook(Format::Xls);
    }
    let (encoding, bom, source) = crate::encoding::settle(head, encoding);
    Sniffed::Text {
        bom,
        encoding,
        source,
    }
}

/// The rows of text: `input` (after any byte order mark) decoded to UTF-8, its start
/// checked to be a table's text, and its delimiter sniffed.
fn text_source(
    input: Box<dyn Read + Send>,
    encoding: TextEncoding,
) -> Result<CsvSource, FileProblem> {
    let mut input: Box<dyn Read + Send> = match encoding {
        TextEncoding::Utf8 => input,
        other => Box::new(Decoded::new(input, other)),
    };
    let mut text = Vec::with_capacity(HEAD_BYTES);
    (&mut input)
        .take(HEAD_BYTES as u64)
        .read_to_end(&mut text)?;
    if text.iter().all(u8::is_ascii_whitespace) {
        return Err(FileProblem::Empty);
    }
    // Control bytes, the NUL among them: a few are a bad cell (its row is rejected, see
    // `control_in`); more than one in a hundred is binary data.
    let controls = text
        .iter()
        .filter(|&&b| (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c)) || b == 0x7f)
        .count();
    // Bytes the decoder could not map (U+FFFD): binary data read as UTF-16, say.
    let replaced = text.windows(3).filter(|w| *w == [0xEF, 0xBF, 0xBD]).count();
    if controls * 100 > text.len() || replaced * 3 * 100 > text.len() {
        return Err(FileProblem::Binary);
    }
    // Spreadsheet programs honour (and some exports write) a first line `sep=;`.
    let sep_line = text
        .strip_prefix(b"sep=")
        .and_then(|rest| Some((*rest.first()?, rest.get(1..)?)))
        .and_then(|(sep, rest)| {
            let newline = [&b"\r\n"[..], b"\n"]
                .into_iter()
                .find(|nl| rest.starts_with(nl))?;
            Some((sep, 5 + newline.len()))
        });
    let (delimiter, skip) = match sep_line {
        Some((sep, line)) => (sep, line),
        None => (sniff_delimiter(&text), 0),
    };
    let mut start = Cursor::new(text);
    start.set_position(skip as u64);
    Ok(CsvSource::new(Box::new(start.chain(input)), delimiter))
}

fn contains(haystack: &[u8], needle: &[u8]) -> bool {
    haystack.windows(needle.len()).any(|w| w == needle)
}

/// Opens a file on disk. CSV is streamed; workbooks are read whole.
pub fn open(path: impl AsRef<Path>, options: &ReadOptions) -> Result<Rows, FileError> {
    let path = path.as_ref();
    let file_name = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let fail = |problem: FileProblem| FileError::new(&file_name, problem);
    let mut file = File::open(path).map_err(|e| fail(e.into()))?;
    let mut head = Vec::with_capacity(HEAD_BYTES);
    (&mut file)
        .take(HEAD_BYTES as u64)
        .read_to_end(&mut head)
        .map_err(|e| fail(e.into()))?;
    match sniff(&head, &file_name, options.encoding) {
        Sniffed::Text {
            bom,
            encoding,
            source,
        } => {
            let mut start = Cursor::new(head);
            start.set_position(bom as u64);
            let csv = text_source(Box::new(start.chain(file)), encoding).map_err(fail)?;
            let source = Source::Csv(csv, encoding, source);
            Rows::start(file_name, Format::Csv, source, options)
        }
        Sniffed::Workbook(format) => {
            file.read_to_end(&mut head).map_err(|e| fail(e.into()))?;
            let source = SheetSource::open(head, format, options.sheet.as_deref()).map_err(fail)?;
            Rows::start(file_name, format, Source::Sheet(source), options)
        }
    }
}

/// Opens a file held in memory, such as an HTTP upload, under its file name.
pub fn open_bytes(
    file_name: &str,
    bytes: Vec<u8>,
    options: &ReadOptions,
) -> Result<Rows, FileError> {
    let fail = |problem: FileProblem| FileError::new(file_name, problem);
    let head = &bytes[..bytes.len().min(HEAD_BYTES)];
    match sniff(head, file_name, options.encoding) {
        Sniffed::Text {
            bom,
            encoding,
            source,
        } => {
            let mut input = Cursor::new(bytes);
            input.set_position(bom as u64);
            let csv = text_source(Box::new(input), encoding).map_err(fail)?;
            let source = Source::Csv(csv, encoding, source);
            Rows::start(file_name.to_owned(), Format::Csv, source, options)
        }
        Sniffed::Workbook(format) => {
            let source =
                SheetSource::open(bytes, format, options.sheet.as_deref()).map_err(fail)?;
            Rows::start(file_name.to_owned(), format, Source::Sheet(source), options)
        }
    }
}

enum Source {
    /// Text, with its encoding and how that was settled.
    Csv(CsvSource, TextEncoding, EncodingSource),
    Sheet(SheetSource),
}

/// How many non-blank rows at the top of a file are tried as its header: a title, a date
/// or a note above the table take a few at most.
const HEADER_SEARCH_ROWS: usize = 10;

/// The rows of an opened file, read one at a time. Each item is a [`Row`] — accepted or
/// rejected — or, only if the file cannot be read further (an I/O error part-way), a
/// [`FileError`], after which the iteration ends.
///
/// The header is the first of the top non-blank rows that maps to a kind's required
/// columns; rows above it (a title, an export date) are skipped. Blank rows are skipped.
/// Row numbers are as a spreadsheet shows them (in CSV, the line a row starts on), so the
/// first data row of a file whose header is row 1 is row 2.
pub struct Rows {
    file_name: String,
    kind: Kind,
    format: Format,
    headers: Vec<String>,
    layout: Layout,
    conventions: Conventions,
    source: Source,
    /// The number of header cells; CSV rows must have as many.
    width: usize,
    header_row: u64,
    rows_above_header: usize,
    weight_unit: Option<(WeightUnit, UnitSource)>,
    date_forms: DateForms,
    failed: bool,
}

impl Rows {
    fn start(
        file_name: String,
        format: Format,
        mut source: Source,
        options: &ReadOptions,
    ) -> Result<Rows, FileError> {
        let fail = |problem: FileProblem| FileError::new(&file_name, problem);
        if let Some(format) = &options.date_format
            && StrftimeItems::new(format).any(|item| item == Item::Error)
        {
            return Err(fail(FileProblem::BadDateFormat(format.clone())));
        }
        // When no row maps, the file fails with what was wrong with its first row of
        // several cells (the likeliest header), else with its first row.
        let mut first_problem = None;
        let mut table_problem = None;
        let mut found = None;
        for rows_above_header in 0..HEADER_SEARCH_ROWS {
            let (row, names) = match &mut source {
                Source::Csv(csv, ..) => match csv.next_row() {
                    None => break,
                    Some(Err(problem)) => return Err(fail(problem)),
                    Some(Ok((row, cells))) => (row, header_names(&cells)),
                },
                Source::Sheet(sheet) => match sheet.next_row() {
                    None => break,
                    Some((row, cells)) => (row, header_names(&cells)),
                },
            };
            let names = trim_trailing_empty(names);
            let cells = names.len();
            match read_header(names, options, &file_name) {
                Ok(header) => {
                    found = Some((row, rows_above_header, header));
                    break;
                }
                Err(problem) if cells > 1 => {
                    table_problem.get_or_insert(problem);
                }
                Err(problem) => {
                    first_problem.get_or_insert(problem);
                }
            }
        }
        let Some((header_row, rows_above_header, (header, kind, layout))) = found else {
            return Err(fail(
                table_problem
                    .or(first_problem)
                    .unwrap_or(FileProblem::Empty),
            ));
        };
        let width = header.names.len();
        if let Source::Sheet(sheet) = &mut source {
            sheet.set_width(width);
        }
        let decimal_comma = matches!(&source, Source::Csv(csv, ..) if csv.delimiter() == ';');
        Ok(Rows {
            weight_unit: weight_unit(kind, &header, options),
            file_name,
            kind,
            format,
            headers: header.names,
            layout,
            conventions: Conventions {
                date_format: options.date_format.clone(),
                decimal_comma,
            },
            source,
            width,
            header_row,
            rows_above_header,
            date_forms: DateForms::default(),
            failed: false,
        })
    }

    /// The file's name, as errors name it.
    pub fn file_name(&self) -> &str {
        &self.file_name
    }

    /// The kind of file, given or detected.
    pub fn kind(&self) -> Kind {
        self.kind
    }

    /// The file's format, told from its content.
    pub fn format(&self) -> Format {
        self.format
    }

    /// The header row as written.
    pub fn headers(&self) -> &[String] {
        &self.headers
    }

    /// The row number of the header, as a spreadsheet shows it.
    pub fn header_row(&self) -> u64 {
        self.header_row
    }

    /// The sheet being read, for a workbook.
    pub fn sheet(&self) -> Option<&str> {
        match &self.source {
            Source::Sheet(sheet) => Some(sheet.sheet()),
            Source::Csv(..) => None,
        }
    }

    /// How the file is being read: what was settled or guessed. The date forms are those
    /// seen in the rows read so far; after the last row, in the whole file.
    pub fn read_as(&self) -> ReadAs {
        let (encoding, delimiter) = match &self.source {
            Source::Csv(csv, encoding, source) => {
                (Some((*encoding, *source)), Some(csv.delimiter()))
            }
            Source::Sheet(_) => (None, None),
        };
        ReadAs {
            format: self.format,
            sheet: self.sheet().map(str::to_owned),
            header_row: self.header_row,
            rows_above_header: self.rows_above_header,
            headers: self.headers.clone(),
            encoding: encoding.map(|(encoding, _)| encoding),
            encoding_source: encoding.map(|(_, source)| source),
            delimiter,
            weight_unit: self.weight_unit.map(|(unit, _)| unit),
            weight_unit_source: self.weight_unit.map(|(_, source)| source),
            date_forms: self.date_forms.to_vec(),
            date_format: self.conventions.date_format.clone(),
        }
    }
}

/// The header, kind and layout a row gives, when it is a header.
fn read_header(
    names: Vec<String>,
    options: &ReadOptions,
    file_name: &str,
) -> Result<(Header, Kind, Layout), FileProblem> {
    if let [single] = names.as_slice() {
        return Err(FileProblem::NotATable(shown(single, MESSAGE_CHARS)));
    }
    let header = Header::resolve(names, &options.column_map)?;
    let kind = options
        .kind
        .or_else(|| header.detect_kind(file_name))
        .ok_or_else(|| FileProblem::UnknownKind {
            found: header.names.clone(),
        })?;
    let layout = Layout::new(kind, &header, options, file_name)?;
    Ok((header, kind, layout))
}

impl Iterator for Rows {
    type Item = Result<Row, FileError>;

    fn next(&mut self) -> Option<Self::Item> {
        let Rows {
            file_name,
            layout,
            conventions,
            source,
            width,
            date_forms,
            failed,
            ..
        } = self;
        if *failed {
            return None;
        }
        match source {
            Source::Csv(csv, ..) => {
                let delimiter = csv.delimiter();
                match csv.next_row()? {
                    Ok((line, row)) => {
                        let read = RowReader {
                            layout,
                            conventions,
                            date_forms,
                        };
                        Some(Ok(read.judge(line, &row, Some(*width), delimiter)))
                    }
                    Err(problem) => {
                        *failed = true;
                        Some(Err(FileError::new(file_name, problem)))
                    }
                }
            }
            Source::Sheet(sheet) => {
                let (number, row) = sheet.next_row()?;
                let read = RowReader {
                    layout,
                    conventions,
                    date_forms,
                };
                Some(Ok(read.judge(number, &row, None, ',')))
            }
        }
    }
}

/// The header cells, white space inside them collapsed (a header cell can span lines).
fn header_names(row: &impl Cells) -> Vec<String> {
    (0..row.len())
        .map(|i| {
            let name = row.cell(i).display().into_owned();
            name.split_whitespace().collect::<Vec<_>>().join(" ")
        })
        .collect()
}

fn trim_trailing_empty(mut names: Vec<String>) -> Vec<String> {
    while names.last().is_some_and(String::is_empty) {
        names.pop();
    }
    names
}

/// What turns a row into a record, and notes the date forms it sees.
struct RowReader<'r> {
    layout: &'r Layout,
    conventions: &'r Conventions,
    date_forms: &'r mut DateForms,
}

impl RowReader<'_> {
    /// What a row becomes: a record, or a reject with its reason.
    fn judge(self, row: u64, cells: &impl Cells, width: Option<usize>, delimiter: char) -> Row {
        let result = match width
            .and_then(|width| wrong_cell_count(cells, width))
            .or_else(|| control_in(cells))
        {
            Some(reason) => Err(reason),
            None => self.layout.record(cells, self.conventions, self.date_forms),
        };
        match result {
            Ok(record) => Row::Accepted { row, record },
            Err(reason) => Row::Rejected(Reject {
                row,
                raw: shown(&cells.raw(delimiter), RAW_CHARS),
                reason: shown(&reason, MESSAGE_CHARS),
            }),
        }
    }
}

/// A row with a control character in a cell (a NUL, a bell): no farm's value has one, and
/// PostgreSQL's text cannot store a NUL, so the row is rejected saying where.
fn control_in(cells: &impl Cells) -> Option<String> {
    (0..cells.len()).find_map(|i| match cells.cell(i) {
        crate::cell::Cell::Text(text) => control_character(&text).map(|c| {
            format!(
                "cell {} holds the control character U+{:04X}, which no value has",
                i + 1,
                u32::from(c)
            )
        }),
        _ => None,
    })
}

/// A CSV row must have a cell for every header (empty cells after the last are fine):
/// more or fewer usually means an unquoted delimiter inside a value.
fn wrong_cell_count(cells: &impl Cells, width: usize) -> Option<String> {
    let len = cells.len();
    let extra_filled = (width..len).any(|i| cells.cell(i) != crate::cell::Cell::Empty);
    (len < width || extra_filled).then(|| {
        let used = if extra_filled { len } else { len.min(width) };
        format!(
            "row has {used} cell{}, the header has {width}",
            if used == 1 { "" } else { "s" }
        )
    })
}
