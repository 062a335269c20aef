//! The four kinds of file a farm sends.

/// What a file holds.
///
/// When not given it is detected from the headers: columns only one kind has decide
/// (fruit or field geometry: fields; a yield: yield estimates; a weight, or a worker and
/// a field together: check-ins; a worker, availability or week: a worker list), else the
/// file name does (`checkins_…`, `trays…`, `yields_…`, `workers_…`, `fields…`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    /// Tray check-ins: `WorkerID, FieldID, Weight, Date, Time`.
    CheckIns,
    /// The evening yield estimates: `Date, FieldID, EstimatedYieldKg, TeamLeader`.
    YieldEstimates,
    /// The weekly worker list: `WorkerID, Name, Available`.
    Workers,
    /// The field map: `FieldID, Name, Fruit, TeamLeader, Rows, RowLengthM, RowSpacingM, Stations`.
    Fields,
    /// A time clock's export: `WorkerID, Date, In, Out, BreakMin`, one spell a row.
    Timesheets,
}

impl Kind {
    /// Every kind, in the order a directory import loads them (fields and workers first).
    pub const ALL: [Kind; 5] = [
        Kind::Fields,
        Kind::Workers,
        Kind::YieldEstimates,
        Kind::CheckIns,
        Kind::Timesheets,
    ];

    /// The name stored in the database (`imports.kind`).
    pub fn as_str(self) -> &'static str {
        match self {
            Kind::CheckIns => "check_ins",
            Kind::YieldEstimates => "yield_estimates",
            Kind::Workers => "workers",
            Kind::Fields => "fields",
            Kind::Timesheets => "timesheets",
        }
    }

    /// Reads a kind as a person types it on the command line: the stored name or a
    /// near spelling (`checkins`, `check-ins`, `yields`, `worker`, `field`), any case.
    pub fn parse(text: &str) -> Option<Kind> {
        let word: String = text
            .chars()
            .filter(char::is_ascii_alphanumeric)
            .map(|c| c.to_ascii_lowercase())
            .collect();
        match word.as_str() {
            "checkins" | "checkin" | "trays" => Some(Kind::CheckIns),
            "yieldestimates" | "yieldestimate" | "yields" | "yield" => Some(Kind::YieldEstimates),
            "workers" | "worker" | "workerlist" => Some(Kind::Workers),
            "fields" | "field" | "fieldmap" => Some(Kind::Fields),
            "timesheets" | "timesheet" | "timeclock" | "hours" => Some(Kind::Timesheets),
            _ => None,
        }
    }
}

impl TryFrom<String> for Kind {
    type Error = UnknownName;

    /// The kind whose stored name (`imports.kind`) is exactly `name`.
    fn try_from(name: String) -> Result<Kind, UnknownName> {
        Kind::ALL
            .into_iter()
            .find(|kind| kind.as_str() == name)
            .ok_or(UnknownName {
                what: "stored kind",
                name,
                choices: "check_ins, yield_estimates, workers, fields or timesheets",
            })
    }
}

impl std::str::FromStr for Kind {
    type Err = UnknownName;

    /// As [`Kind::parse`], for command-line parsers.
    fn from_str(text: &str) -> Result<Kind, UnknownName> {
        Kind::parse(text).ok_or_else(|| UnknownName {
            what: "kind",
            name: text.to_owned(),
            choices: "check_ins, yield_estimates, workers, fields or timesheets",
        })
    }
}

/// A name on the command line that is not one of the choices.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown {what} '{name}' (use {choices})")]
pub struct UnknownName {
    /// What was being named (`kind`, `weight unit`).
    pub what: &'static str,
    /// The name given.
    pub name: String,
    /// The names that would do.
    pub choices: &'static str,
}

impl std::fmt::Display for Kind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_stored_name_reads_back_as_its_kind() {
        for kind in Kind::ALL {
            assert_eq!(Kind::parse(kind.as_str()), Some(kind));
        }
    }

    #[test]
    fn an_unknown_kind_lists_the_choices() {
        assert_eq!(
            "banana".parse::<Kind>().unwrap_err().to_string(),
            "unknown kind 'banana' (use check_ins, yield_estimates, workers, fields or timesheets)"
        );
        assert_eq!("yields".parse::<Kind>(), Ok(Kind::YieldEstimates));
    }

    #[test]
    fn command_line_spellings_are_understood() {
        assert_eq!(Kind::parse("Check-Ins"), Some(Kind::CheckIns));
        assert_eq!(Kind::parse("yields"), Some(Kind::YieldEstimates));
        assert_eq!(Kind::parse("banana"), None);
    }
}
