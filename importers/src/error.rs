//! The one error a whole file can fail with.

/// A file that cannot be read at all. Its `Display` is one line naming the file and the
/// problem, for example `checkins.csv: required column Weight is missing (found WorkerID,
/// FieldID, Date, Time)`. Bad rows are never a `FileError`; they are [`crate::Reject`]s.
#[derive(Debug, thiserror::Error)]
#[error("{}: {}", .file, crate::shown::shown(&.problem.to_string(), crate::shown::MESSAGE_CHARS))]
pub struct FileError {
    /// The file's name as given (a path's file name, or an upload's name).
    pub file: String,
    /// What is wrong with it.
    pub problem: FileProblem,
}

/// What can make a whole file unreadable.
#[derive(Debug, thiserror::Error)]
pub enum FileProblem {
    /// The file could not be opened or read.
    #[error("cannot be read: {0}")]
    Io(#[from] std::io::Error),
    /// Nothing in it (no bytes, only white space, or an empty sheet).
    #[error("the file is empty")]
    Empty,
    /// Bytes that are neither text nor a spreadsheet.
    #[error("not a table: it holds binary data that is not a spreadsheet (CSV, XLSX, XLS or ODS)")]
    Binary,
    /// A workbook the spreadsheet reader rejected.
    #[error("cannot be read as a {format} workbook: {message}")]
    Workbook {
        /// The format it looked like.
        format: &'static str,
        /// The reader's message.
        message: String,
    },
    /// A workbook without the sheet asked for.
    #[error("there is no sheet named '{sheet}' (the sheets are {})", found.join(", "))]
    NoSuchSheet {
        /// The sheet asked for.
        sheet: String,
        /// The sheets the workbook has.
        found: Vec<String>,
    },
    /// The first row has a single cell, so it is not a row of column headers.
    #[error("not a table: the first row is the single cell '{0}', not a row of column headers")]
    NotATable(String),
    /// Headers that fit none of the four kinds.
    #[error(
        "cannot tell whether this is check-ins, yield estimates, a worker list or fields \
         from its headers (found {}); give the kind",
        found.join(", ")
    )]
    UnknownKind {
        /// The headers found.
        found: Vec<String>,
    },
    /// Columns the kind needs that no header matches.
    #[error(
        "required column{} {} {} missing (found {})",
        if missing.len() == 1 { "" } else { "s" },
        missing.join(", "),
        if missing.len() == 1 { "is" } else { "are" },
        found.join(", ")
    )]
    MissingColumns {
        /// The canonical names of the missing columns (`Weight`, `Time`, …).
        missing: Vec<&'static str>,
        /// The headers found.
        found: Vec<String>,
    },
    /// Two headers that both match one column.
    #[error("headers '{first}' and '{second}' both look like {column}; map one of them")]
    AmbiguousColumn {
        /// The canonical column name.
        column: &'static str,
        /// The first matching header.
        first: String,
        /// The second matching header.
        second: String,
    },
    /// A column map naming a column we do not have.
    #[error("the column map names '{0}', which is not a column we read")]
    UnknownMappedColumn(String),
    /// A column map naming a header the file does not have.
    #[error("the column map names header '{header}', which is not in the file (found {})", found.join(", "))]
    MappedHeaderMissing {
        /// The header asked for.
        header: String,
        /// The headers found.
        found: Vec<String>,
    },
    /// A workbook that would unpack to more than can be read safely (a zip bomb, or a sheet
    /// of millions of cells): what is too big.
    #[error("too big to read: {0}")]
    TooBig(String),
    /// A `date_format` chrono cannot use.
    #[error("the date format '{0}' is not a valid chrono format")]
    BadDateFormat(String),
    /// A worker list with no way to know its week.
    #[error(
        "a worker list needs its week: add a Week column, name the file \
         workers_week_YYYY-Www.csv, or give the week start"
    )]
    NoWeek,
}

impl FileError {
    pub(crate) fn new(file: &str, problem: impl Into<FileProblem>) -> FileError {
        FileError {
            file: file.to_owned(),
            problem: problem.into(),
        }
    }
}
