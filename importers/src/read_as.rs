//! What was settled or guessed about a file while reading it — the header row, the text
//! encoding, the date forms, the weight unit — so a person can check the guesses before
//! trusting an import (`harvest import --dry-run`, "Check first" on the Imports page).

use crate::encoding::{EncodingSource, TextEncoding};
use crate::forms::{DateForm, Format};
use crate::options::WeightUnit;

/// Where the unit of a file's weights or yields came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum UnitSource {
    /// The column's header names it (`Net Wt (kg)`).
    Header,
    /// The caller gave it ([`crate::ReadOptions::weight_unit`]).
    Given,
    /// Neither did: grams for tray check-ins, kilograms for yield estimates.
    Default,
}

/// How a file was read: what was settled or guessed, as [`crate::Rows::read_as`] reports it.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct ReadAs {
    /// The file's format, told from its content.
    pub format: Format,
    /// The sheet read, for a workbook.
    pub sheet: Option<String>,
    /// The header's row number, as a spreadsheet shows it.
    pub header_row: u64,
    /// Non-blank rows above the header that were skipped (a title, an export date).
    pub rows_above_header: usize,
    /// The header row as written.
    pub headers: Vec<String>,
    /// The text encoding, for CSV.
    pub encoding: Option<TextEncoding>,
    /// How the encoding was settled, for CSV.
    pub encoding_source: Option<EncodingSource>,
    /// The delimiter, for CSV.
    pub delimiter: Option<char>,
    /// The unit of the weight or yield column whose header names none, for check-ins and
    /// yield estimates (a value may still carry its own, `4.2 kg`).
    pub weight_unit: Option<WeightUnit>,
    /// Where that unit came from.
    pub weight_unit_source: Option<UnitSource>,
    /// The ways dates were written in the rows read.
    pub date_forms: Vec<DateForm>,
    /// The chrono format given for dates, if any.
    pub date_format: Option<String>,
}

impl ReadAs {
    /// One line per fact, in plain words: `header on row 3 (1 row above it skipped): …`,
    /// `text in Windows-1252, assumed: …`, `dates as DD/MM/YYYY (day first; …)`, `weights in
    /// kg (named in the header)`.
    pub fn lines(&self) -> Vec<String> {
        [
            Some(self.header_line()),
            self.encoding_line(),
            self.dates_line(),
            self.weights_line(),
        ]
        .into_iter()
        .flatten()
        .collect()
    }

    /// The lines of what was guessed that a person should look at even when not asked to:
    /// rows skipped above the header, an encoding assumed. Empty when nothing was.
    pub fn notes(&self) -> Vec<String> {
        let skipped = (self.rows_above_header > 0).then(|| self.header_line());
        let assumed = self
            .encoding_line()
            .filter(|_| self.encoding_source == Some(EncodingSource::Assumed));
        skipped.into_iter().chain(assumed).collect()
    }

    fn header_line(&self) -> String {
        let skipped = match self.rows_above_header {
            0 => String::new(),
            1 => " (1 row above it skipped)".to_owned(),
            n => format!(" ({n} rows above it skipped)"),
        };
        let sheet = self
            .sheet
            .as_ref()
            .map_or_else(String::new, |sheet| format!(" of sheet '{sheet}'"));
        format!(
            "header on row {}{sheet}{skipped}: {}",
            self.header_row,
            self.headers.join(", ")
        )
    }

    fn encoding_line(&self) -> Option<String> {
        let (encoding, source) = self.encoding.zip(self.encoding_source)?;
        Some(match source {
            EncodingSource::ByteOrderMark => {
                format!("text in {encoding} (its byte order mark says so)")
            }
            EncodingSource::Given => format!("text in {encoding} (as given)"),
            EncodingSource::ValidUtf8 => format!("text in {encoding}"),
            EncodingSource::Assumed => format!(
                "text in {encoding}, assumed: the file is not UTF-8 and no encoding was given; \
                 if names look wrong, give its encoding (e.g. windows-1250) and import it again \
                 with replace"
            ),
        })
    }

    fn dates_line(&self) -> Option<String> {
        if self.date_forms.is_empty() {
            return None;
        }
        let forms: Vec<String> = self
            .date_forms
            .iter()
            .map(|form| match form {
                DateForm::Iso => "YYYY-MM-DD".to_owned(),
                DateForm::DayFirst => "DD/MM/YYYY (day first; give a date format such as \
                                       %m/%d/%Y if the month comes first)"
                    .to_owned(),
                DateForm::GivenFormat => format!(
                    "the given format {}",
                    self.date_format.as_deref().unwrap_or_default()
                ),
                DateForm::DateCell => "date cells".to_owned(),
                DateForm::SerialNumber => "spreadsheet serial numbers".to_owned(),
                DateForm::IsoWeek => "ISO weeks (2021-W18)".to_owned(),
            })
            .collect();
        Some(format!("dates as {}", forms.join(", ")))
    }

    fn weights_line(&self) -> Option<String> {
        let (unit, source) = self.weight_unit.zip(self.weight_unit_source)?;
        let why = match source {
            UnitSource::Header => "named in the header",
            UnitSource::Given => "as given",
            UnitSource::Default => "the default; the header names no unit",
        };
        Some(format!("weights in {unit} ({why})"))
    }
}
