//! How the caller can steer reading a file.

use chrono::NaiveDate;

use crate::Kind;
use crate::encoding::TextEncoding;
use crate::kind::UnknownName;

/// A unit a weight can be written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub enum WeightUnit {
    /// Grams.
    #[serde(rename = "g")]
    Grams,
    /// Kilograms.
    #[serde(rename = "kg")]
    Kilograms,
    /// Avoirdupois pounds (453.59237 g).
    #[serde(rename = "lb")]
    Pounds,
}

impl WeightUnit {
    /// The symbol written after a number: `g`, `kg` or `lb`.
    pub fn as_str(self) -> &'static str {
        match self {
            WeightUnit::Grams => "g",
            WeightUnit::Kilograms => "kg",
            WeightUnit::Pounds => "lb",
        }
    }

    /// Grams in one of this unit.
    pub fn grams(self) -> f64 {
        match self {
            WeightUnit::Grams => 1.0,
            WeightUnit::Kilograms => 1000.0,
            WeightUnit::Pounds => 453.592_37,
        }
    }

    /// Reads a unit word: `g`, `gram(s)`, `kg`, `kilo(s)`, `kilogram(s)`, `lb`, `lbs`,
    /// `pound(s)`, any case.
    pub fn parse(text: &str) -> Option<WeightUnit> {
        let word = text.trim().to_ascii_lowercase();
        UNIT_WORDS
            .iter()
            .find(|(name, _)| *name == word)
            .map(|&(_, unit)| unit)
    }
}

impl std::str::FromStr for WeightUnit {
    type Err = UnknownName;

    /// As [`WeightUnit::parse`], for command-line parsers.
    fn from_str(text: &str) -> Result<WeightUnit, UnknownName> {
        WeightUnit::parse(text).ok_or_else(|| UnknownName {
            what: "weight unit",
            name: text.to_owned(),
            choices: "g, kg or lb",
        })
    }
}

impl std::fmt::Display for WeightUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Unit words, longest first among those sharing an ending so that suffix matching
/// (`weightkg`, `netwtlbs`) takes the whole word.
pub(crate) const UNIT_WORDS: &[(&str, WeightUnit)] = &[
    ("kilograms", WeightUnit::Kilograms),
    ("kilogram", WeightUnit::Kilograms),
    ("kilos", WeightUnit::Kilograms),
    ("kilo", WeightUnit::Kilograms),
    ("kgs", WeightUnit::Kilograms),
    ("kg", WeightUnit::Kilograms),
    ("grams", WeightUnit::Grams),
    ("gram", WeightUnit::Grams),
    ("gms", WeightUnit::Grams),
    ("gm", WeightUnit::Grams),
    ("gr", WeightUnit::Grams),
    ("g", WeightUnit::Grams),
    ("pounds", WeightUnit::Pounds),
    ("pound", WeightUnit::Pounds),
    ("lbs", WeightUnit::Pounds),
    ("lb", WeightUnit::Pounds),
];

/// Options for reading one file. `Default` reads any file with everything detected.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ReadOptions {
    /// The kind of file; detected from the headers when `None`.
    pub kind: Option<Kind>,
    /// The sheet of a workbook to read; the first sheet when `None`. Ignored for CSV.
    pub sheet: Option<String>,
    /// Overrides of header matching: `(our column, their header)`, for example
    /// `("worker_id", "Badge")`. Our column is any name or synonym we know
    /// (`worker_id`, `WorkerID`, `weight_kg`, …); a unit in it sets the weight unit.
    pub column_map: Vec<(String, String)>,
    /// A chrono format (`%m/%d/%Y`) for dates that are not ISO `YYYY-MM-DD`; without it
    /// such dates are read as UK `DD/MM/YYYY`.
    pub date_format: Option<String>,
    /// The unit of weight and yield columns whose header names none. Without it tray
    /// weights are grams and yield estimates kilograms. A unit in the header wins.
    pub weight_unit: Option<WeightUnit>,
    /// The week a worker list is for (any day of it; its Monday is used), when the file
    /// has no `Week` column.
    pub week_start: Option<NaiveDate>,
    /// The text encoding of a CSV file. A byte order mark wins over it; without either,
    /// text is UTF-8 when its start is valid UTF-8, else Windows-1252 (and
    /// [`crate::ReadAs`] says it was assumed). Ignored for workbooks.
    pub encoding: Option<TextEncoding>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_words_read_back_as_their_unit() {
        assert_eq!(WeightUnit::parse("KG"), Some(WeightUnit::Kilograms));
        assert_eq!(WeightUnit::parse("lbs"), Some(WeightUnit::Pounds));
        assert_eq!(WeightUnit::parse("grams"), Some(WeightUnit::Grams));
        assert_eq!(WeightUnit::parse("stone"), None);
    }

    #[test]
    fn an_unknown_unit_lists_the_choices() {
        assert_eq!(
            "stone".parse::<WeightUnit>().unwrap_err().to_string(),
            "unknown weight unit 'stone' (use g, kg or lb)"
        );
    }

    #[test]
    fn every_unit_symbol_reads_back_as_itself() {
        for unit in [WeightUnit::Grams, WeightUnit::Kilograms, WeightUnit::Pounds] {
            assert_eq!(WeightUnit::parse(unit.as_str()), Some(unit));
        }
    }
}
