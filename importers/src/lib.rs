//! Reads the files a farm sends — tray check-ins, yield estimates, worker lists and field
//! maps — into typed records. Every row either becomes a record or a reject with its row
//! number and a reason a person understands. No database access here.
//!
//! # How a file is read
//!
//! - **Format** comes from the content: a zip is XLSX (or ODS when it says so, XLSB when
//!   so named), an OLE compound file is XLS, readable text is CSV whatever its name.
//!   Text is UTF-8, UTF-16 (LE or BE), Windows-1250, -1251, -1252 or ISO-8859-2
//!   ([`TextEncoding`]): a byte order mark decides, then [`ReadOptions::encoding`], then
//!   UTF-8 when the start of the file is valid UTF-8, else Windows-1252 — assumed, and
//!   [`ReadAs`] says so. The delimiter is the commonest of `,` `;` tab in the first line
//!   that has any, or what a first line `sep=;` says. Workbooks read their first sheet or
//!   the named one.
//! - **Header** is the first of the top ten non-blank rows that maps to the columns a kind
//!   needs; rows above it (a title such as `Packhouse export 04/06/2021`) are skipped, and
//!   when none maps the file fails with what is wrong with its first row of several cells.
//!   Headers match ignoring case, spaces and punctuation, through a table of farm synonyms
//!   (`Picker No`, `Block`, `Net Wt (kg)`, `Scan Date`, …); a caller's column map wins. The
//!   kind comes from the headers (see [`Kind`]), else from the file name.
//! - **Rows** are numbered as a spreadsheet shows them (in CSV the line a row starts on;
//!   the first data row under a header on row 1 is row 2). Blank rows are skipped. A CSV row with more or fewer cells than the
//!   header is rejected (an unquoted delimiter inside a value shifts every cell after it).
//!   A workbook's cells right of the last header are ignored (notes beside the table).
//! - **Dates**: ISO `YYYY-MM-DD` always; otherwise day first, `DD/MM/YYYY` (UK farms;
//!   `-` `/` `.` separators, two-digit years are 20YY), unless [`ReadOptions::date_format`]
//!   gives another chrono format; the paper's `2020 - 05 - 04`; date cells; serial
//!   numbers (1900 system, from 1 March 1900).
//! - **Times**: `HH:MM[:SS[.fff]]` (fractions of a second dropped), `am`/`pm`, time
//!   cells, fractions of a day, ODS `PT07H36M44S`.
//! - **Weights**: the unit in the header (`g`, `kg`, `lb` and their spellings) wins,
//!   then [`ReadOptions::weight_unit`], then grams for trays and kilograms for yield
//!   estimates; a value may carry its own unit (`4.2 kg`). Rounded to whole grams; a
//!   tray must weigh more than 0 and at most 50 kg. In semicolon files a comma is the
//!   decimal point; elsewhere it only separates thousands (`4,000`).
//! - **Availability** on a worker list: yes/y/true/1/x/✓ are yes; no/n/false/0/- and a
//!   blank cell are no (lists are marked with an x against those coming); a list without
//!   the column lists those expected. The week comes from a `Week` column (a date in the
//!   week or `2021-W18`), else [`ReadOptions::week_start`], else the file name
//!   `workers_week_2021-W18.csv`; it is always the Monday.
//!
//! ```no_run
//! let rows = importers::open("checkins_2021-05-04.csv", &importers::ReadOptions::default())?;
//! println!("{} rows of {}", rows.kind(), rows.file_name());
//! for row in rows {
//!     match row? {
//!         importers::Row::Accepted { row, record } => println!("{row}: {record:?}"),
//!         importers::Row::Rejected(reject) => println!("{}: {}", reject.row, reject.reason),
//!     }
//! }
//! # Ok::<(), importers::FileError>(())
//! ```

mod cell;
mod encoding;
mod error;
mod forms;
mod header;
mod kind;
mod layout;
mod options;
mod read_as;
mod reader;
mod records;
pub mod shown;
mod source;
mod value;

pub use encoding::{EncodingSource, TextEncoding};
pub use error::{FileError, FileProblem};
pub use forms::{DateForm, Format};
pub use kind::{Kind, UnknownName};
pub use options::{ReadOptions, WeightUnit};
pub use read_as::{ReadAs, UnitSource};
pub use reader::{Rows, open, open_bytes};
pub use records::{
    CheckIn, FieldRecord, Fruit, LONGEST_SPELL_S, TimesheetSpell, WorkerListEntry, YieldEstimate,
};

/// One record read from a file.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Record {
    /// A tray check-in.
    CheckIn(CheckIn),
    /// A yield estimate.
    YieldEstimate(YieldEstimate),
    /// A line of a worker list.
    Worker(WorkerListEntry),
    /// A field of the field map.
    Field(FieldRecord),
    /// A spell of a worker's day on the time clock.
    Timesheet(TimesheetSpell),
}

/// A row that could not be read, and why.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Reject {
    /// The row number as a spreadsheet shows it (in CSV, the line it starts on).
    pub row: u64,
    /// The row as text, its cells joined with the file's delimiter (`,` for workbooks).
    pub raw: String,
    /// Why it was rejected, in plain words (`weight -400 g is not positive`); several
    /// problems are joined with `; `.
    pub reason: String,
}

/// What one row of a file became.
#[derive(Clone, Debug, PartialEq)]
pub enum Row {
    /// A row read into a record.
    Accepted {
        /// The row number as a spreadsheet shows it (in CSV, the line it starts on).
        row: u64,
        /// The record.
        record: Record,
    },
    /// A row that could not be read.
    Rejected(Reject),
}

impl Row {
    /// The row number as a spreadsheet shows it.
    pub fn row(&self) -> u64 {
        match self {
            Row::Accepted { row, .. } => *row,
            Row::Rejected(reject) => reject.row,
        }
    }
}
