//! Matching a file's header row to the columns we read, and telling the kind of file
//! from them.

use crate::error::FileProblem;
use crate::kind::Kind;
use crate::options::{UNIT_WORDS, WeightUnit};

/// A column we read, in any of the four kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Column {
    WorkerId,
    FieldId,
    Weight,
    Date,
    Time,
    Timestamp,
    EstimatedYield,
    TeamLeader,
    Name,
    Available,
    Week,
    Fruit,
    Rows,
    RowLength,
    RowSpacing,
    Stations,
    ClockIn,
    ClockOut,
    BreakMinutes,
}

impl Column {
    const COUNT: usize = 19;

    /// The header the farm's files use for this column, as shown in errors.
    pub(crate) fn title(self) -> &'static str {
        match self {
            Column::WorkerId => "WorkerID",
            Column::FieldId => "FieldID",
            Column::Weight => "Weight",
            Column::Date => "Date",
            Column::Time => "Time",
            Column::Timestamp => "Timestamp",
            Column::EstimatedYield => "EstimatedYieldKg",
            Column::TeamLeader => "TeamLeader",
            Column::Name => "Name",
            Column::Available => "Available",
            Column::Week => "Week",
            Column::Fruit => "Fruit",
            Column::Rows => "Rows",
            Column::RowLength => "RowLengthM",
            Column::RowSpacing => "RowSpacingM",
            Column::Stations => "Stations",
            Column::ClockIn => "In",
            Column::ClockOut => "Out",
            Column::BreakMinutes => "BreakMin",
        }
    }
}

/// Headers a farm might write for each column, normalised (see [`normalize`]). Our own
/// snake-case names (`worker_id`, `row_length_m`) normalise into this table too, which is
/// what lets a column map name our column either way.
const SYNONYMS: &[(Column, &[&str])] = &[
    (
        Column::WorkerId,
        &[
            "workerid",
            "worker",
            "workerno",
            "workernumber",
            "workercode",
            "picker",
            "pickerid",
            "pickerno",
            "pickernumber",
            "pickercode",
            "employee",
            "employeeid",
            "employeeno",
            "employeenumber",
            "employeecode",
            "staffid",
            "staffno",
            "staffnumber",
            "badge",
            "badgeid",
            "badgeno",
            "badgenumber",
            "payrollno",
            "payrollid",
            "payrollnumber",
        ],
    ),
    (
        Column::FieldId,
        &[
            "fieldid",
            "field",
            "fieldno",
            "fieldnumber",
            "fieldcode",
            "block",
            "blockid",
            "blockno",
            "blocknumber",
            "blockcode",
            "plot",
            "plotid",
            "plotno",
        ],
    ),
    (
        Column::Date,
        &[
            "date",
            "scandate",
            "checkindate",
            "pickdate",
            "pickingdate",
            "harvestdate",
            "traydate",
            "day",
        ],
    ),
    (
        Column::Time,
        &[
            "time",
            "scantime",
            "checkintime",
            "picktime",
            "pickingtime",
            "traytime",
            "timeofday",
        ],
    ),
    (
        Column::Timestamp,
        &[
            "timestamp",
            "datetime",
            "dateandtime",
            "scantimestamp",
            "scandatetime",
            "checkedin",
            "checkedinat",
            "scannedat",
            "checkinat",
            "checkintimestamp",
        ],
    ),
    (
        Column::TeamLeader,
        &[
            "teamleader",
            "teamlead",
            "leader",
            "supervisor",
            "team",
            "teamleadername",
            "supervisorname",
        ],
    ),
    (
        Column::Name,
        &[
            "name",
            "workername",
            "fullname",
            "pickername",
            "employeename",
            "fieldname",
            "displayname",
        ],
    ),
    (
        Column::Available,
        &[
            "available",
            "availability",
            "expected",
            "working",
            "present",
            "attending",
            "active",
        ],
    ),
    (
        Column::Week,
        &[
            "week",
            "weekstart",
            "weekstarting",
            "weekstartdate",
            "weekcommencing",
            "weekbeginning",
            "weekof",
            "wc",
        ],
    ),
    (Column::Fruit, &["fruit", "crop", "fruittype", "croptype"]),
    (
        Column::Rows,
        &["rows", "rowcount", "numberofrows", "norows", "nrows"],
    ),
    (
        Column::RowLength,
        &[
            "rowlengthm",
            "rowlength",
            "rowlen",
            "rowlenm",
            "rowlengthmetres",
            "rowlengthmeters",
            "length",
            "lengthm",
        ],
    ),
    (
        Column::RowSpacing,
        &[
            "rowspacingm",
            "rowspacing",
            "spacing",
            "spacingm",
            "rowspacingmetres",
            "rowspacingmeters",
            "rowgap",
        ],
    ),
    (
        Column::Stations,
        &[
            "stations",
            "station",
            "packingstations",
            "stationsxy",
            "packingstationsxy",
            "stationsm",
        ],
    ),
    (
        Column::ClockIn,
        &[
            "in",
            "clockin",
            "clockedin",
            "clockintime",
            "timein",
            "signin",
            "signedin",
            "start",
            "starttime",
            "shiftstart",
        ],
    ),
    (
        Column::ClockOut,
        &[
            "out",
            "clockout",
            "clockedout",
            "clockouttime",
            "timeout",
            "signout",
            "signedout",
            "end",
            "endtime",
            "finish",
            "finishtime",
            "shiftend",
        ],
    ),
    (
        Column::BreakMinutes,
        &[
            "breakmin",
            "breakmins",
            "breakminutes",
            "break",
            "breaks",
            "unpaidbreak",
            "unpaidbreakmin",
            "unpaidbreakminutes",
        ],
    ),
];

/// Words for a tray weight; a unit may follow (`weightkg`, `netwtg`) or stand alone (`kg`).
const WEIGHT_WORDS: &[&str] = &[
    "weight",
    "wt",
    "netwt",
    "netweight",
    "trayweight",
    "traywt",
    "weighed",
    "net",
];

/// Words for a yield estimate; a unit may follow (`estimatedyieldkg`, `yieldg`).
const YIELD_WORDS: &[&str] = &[
    "estimatedyield",
    "estyield",
    "yield",
    "yieldestimate",
    "expectedyield",
    "forecast",
    "forecastyield",
    "estimate",
    "estimated",
];

/// Lower-case letters and digits only: `Net Wt (kg)` → `netwtkg`, `Picker No.` → `pickerno`.
pub(crate) fn normalize(header: &str) -> String {
    header
        .chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

/// The column a normalised header names, with the weight unit it states.
pub(crate) fn classify(normalized: &str) -> Option<(Column, Option<WeightUnit>)> {
    if let Some(&(column, _)) = SYNONYMS
        .iter()
        .find(|(_, words)| words.contains(&normalized))
    {
        return Some((column, None));
    }
    let measured = |base: &str| {
        if base.is_empty() || WEIGHT_WORDS.contains(&base) {
            Some(Column::Weight)
        } else if YIELD_WORDS.contains(&base) {
            Some(Column::EstimatedYield)
        } else {
            None
        }
    };
    if !normalized.is_empty()
        && let Some(column) = measured(normalized)
    {
        return Some((column, None));
    }
    UNIT_WORDS.iter().find_map(|&(word, unit)| {
        let base = normalized.strip_suffix(word)?;
        measured(base).map(|column| (column, Some(unit)))
    })
}

/// Where each of our columns is in a file's header row.
#[derive(Clone, Debug)]
pub(crate) struct Header {
    /// The header cells as written (trimmed), for messages.
    pub(crate) names: Vec<String>,
    found: [Option<(usize, Option<WeightUnit>)>; Column::COUNT],
}

impl Header {
    /// Matches header cells to columns, then applies the caller's `(our column, their
    /// header)` map, which wins over matching.
    pub(crate) fn resolve(
        names: Vec<String>,
        column_map: &[(String, String)],
    ) -> Result<Header, FileProblem> {
        let mut found = [None; Column::COUNT];
        let mut mapped = [false; Column::COUNT];
        for (ours, theirs) in column_map {
            let (column, unit) = classify(&normalize(ours))
                .ok_or_else(|| FileProblem::UnknownMappedColumn(ours.clone()))?;
            let wanted = normalize(theirs);
            let index = names
                .iter()
                .position(|name| normalize(name) == wanted)
                .ok_or_else(|| FileProblem::MappedHeaderMissing {
                    header: theirs.clone(),
                    found: names.clone(),
                })?;
            let unit = unit.or_else(|| classify(&wanted).and_then(|(_, unit)| unit));
            found[column as usize] = Some((index, unit));
            mapped[column as usize] = true;
        }
        let is_mapped = |index: usize| found.iter().flatten().any(|&(i, _)| i == index);
        let mut automatic: [Option<(usize, Option<WeightUnit>)>; Column::COUNT] =
            [None; Column::COUNT];
        for (index, name) in names.iter().enumerate() {
            let Some((column, unit)) = classify(&normalize(name)) else {
                continue;
            };
            if mapped[column as usize] || is_mapped(index) {
                continue;
            }
            if let Some((first, _)) = automatic[column as usize] {
                return Err(FileProblem::AmbiguousColumn {
                    column: column.title(),
                    first: names[first].clone(),
                    second: name.clone(),
                });
            }
            automatic[column as usize] = Some((index, unit));
        }
        for (slot, auto) in found.iter_mut().zip(automatic) {
            *slot = slot.or(auto);
        }
        Ok(Header { names, found })
    }

    /// The position of `column`, if the file has it.
    pub(crate) fn index(&self, column: Column) -> Option<usize> {
        self.found[column as usize].map(|(index, _)| index)
    }

    /// The unit `column`'s header states, if any.
    pub(crate) fn unit(&self, column: Column) -> Option<WeightUnit> {
        self.found[column as usize].and_then(|(_, unit)| unit)
    }

    fn has(&self, column: Column) -> bool {
        self.index(column).is_some()
    }

    /// The kind of file these headers belong to. Columns only one kind has decide first
    /// (fruit or geometry: fields; a yield: estimates; a clock-in or clock-out: a
    /// timesheet; a weight, or worker and field together: check-ins; a worker, availability
    /// or week: a worker list); otherwise the file name (`checkins_…`, `yields_…`,
    /// `workers_…`, `fields…`, `timesheet…`) decides.
    pub(crate) fn detect_kind(&self, file_name: &str) -> Option<Kind> {
        use Column::*;
        let any = |columns: &[Column]| columns.iter().any(|&c| self.has(c));
        if any(&[Fruit, Rows, RowLength, RowSpacing, Stations]) {
            Some(Kind::Fields)
        } else if self.has(EstimatedYield) {
            Some(Kind::YieldEstimates)
        } else if any(&[ClockIn, ClockOut]) {
            Some(Kind::Timesheets)
        } else if self.has(Weight) || (self.has(WorkerId) && self.has(FieldId)) {
            Some(Kind::CheckIns)
        } else if any(&[WorkerId, Available, Week]) {
            Some(Kind::Workers)
        } else {
            kind_from_file_name(file_name)
        }
    }
}

fn kind_from_file_name(file_name: &str) -> Option<Kind> {
    let name = normalize(file_name);
    [
        ("timesheet", Kind::Timesheets),
        ("timeclock", Kind::Timesheets),
        ("checkin", Kind::CheckIns),
        ("tray", Kind::CheckIns),
        ("yield", Kind::YieldEstimates),
        ("worker", Kind::Workers),
        ("field", Kind::Fields),
    ]
    .into_iter()
    .find(|(word, _)| name.contains(word))
    .map(|(_, kind)| kind)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(names: &[&str]) -> Header {
        Header::resolve(names.iter().map(|s| s.to_string()).collect(), &[]).unwrap()
    }

    #[test]
    fn farm_spellings_of_each_column_are_recognised() {
        let cases: &[(&str, Column)] = &[
            ("Worker ID", Column::WorkerId),
            ("WorkerID", Column::WorkerId),
            ("Picker", Column::WorkerId),
            ("Picker No.", Column::WorkerId),
            ("Employee", Column::WorkerId),
            ("Field", Column::FieldId),
            ("FieldID", Column::FieldId),
            ("Block", Column::FieldId),
            ("Date", Column::Date),
            ("Scan Date", Column::Date),
            ("Time", Column::Time),
            ("Scan Time", Column::Time),
            ("Timestamp", Column::Timestamp),
            ("DateTime", Column::Timestamp),
            ("Team Leader", Column::TeamLeader),
            ("Supervisor", Column::TeamLeader),
            ("Week Start", Column::Week),
            ("Row Length (m)", Column::RowLength),
        ];
        for &(name, column) in cases {
            assert_eq!(
                classify(&normalize(name)).map(|(c, _)| c),
                Some(column),
                "{name}"
            );
        }
    }

    #[test]
    fn weight_headers_carry_their_unit() {
        let cases: &[(&str, Column, Option<WeightUnit>)] = &[
            ("Weight", Column::Weight, None),
            ("Weight (g)", Column::Weight, Some(WeightUnit::Grams)),
            ("Net Wt (kg)", Column::Weight, Some(WeightUnit::Kilograms)),
            ("Weight kg", Column::Weight, Some(WeightUnit::Kilograms)),
            ("lb", Column::Weight, Some(WeightUnit::Pounds)),
            ("Weight (lbs)", Column::Weight, Some(WeightUnit::Pounds)),
            (
                "EstimatedYieldKg",
                Column::EstimatedYield,
                Some(WeightUnit::Kilograms),
            ),
            (
                "Estimated Yield (kg)",
                Column::EstimatedYield,
                Some(WeightUnit::Kilograms),
            ),
            ("Yield g", Column::EstimatedYield, Some(WeightUnit::Grams)),
            ("Yield", Column::EstimatedYield, None),
        ];
        for &(name, column, unit) in cases {
            assert_eq!(classify(&normalize(name)), Some((column, unit)), "{name}");
        }
    }

    #[test]
    fn headers_we_do_not_read_match_nothing() {
        for name in ["Notes", "Gross Weight", "", "Picking"] {
            assert_eq!(classify(&normalize(name)), None, "{name}");
        }
    }

    #[test]
    fn a_column_map_wins_over_matching() {
        let names = vec!["Badge".to_string(), "Date".into(), "Scan Date".into()];
        let map = [
            ("worker_id".to_string(), "badge".to_string()),
            ("date".to_string(), "Scan Date".to_string()),
        ];
        let header = Header::resolve(names, &map).unwrap();
        assert_eq!(header.index(Column::WorkerId), Some(0));
        assert_eq!(header.index(Column::Date), Some(2));
    }

    #[test]
    fn a_mapped_unit_sets_the_weight_unit() {
        let map = [("weight_kg".to_string(), "Net".to_string())];
        let header = Header::resolve(vec!["Net".into()], &map).unwrap();
        assert_eq!(header.unit(Column::Weight), Some(WeightUnit::Kilograms));
    }

    #[test]
    fn two_headers_for_one_column_are_an_error() {
        let names = vec!["Date".to_string(), "Scan Date".into()];
        let err = Header::resolve(names, &[]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "headers 'Date' and 'Scan Date' both look like Date; map one of them"
        );
    }

    #[test]
    fn kinds_are_told_apart_by_their_headers() {
        let cases: &[(&[&str], Kind)] = &[
            (
                &["WorkerID", "FieldID", "Weight", "Date", "Time"],
                Kind::CheckIns,
            ),
            (&["WorkerID", "FieldID", "Date", "Time"], Kind::CheckIns),
            (
                &["Date", "FieldID", "EstimatedYieldKg", "TeamLeader"],
                Kind::YieldEstimates,
            ),
            (&["WorkerID", "Name", "Available"], Kind::Workers),
            (
                &["WorkerID", "Name", "Date", "In", "Out", "BreakMin"],
                Kind::Timesheets,
            ),
            (
                &["Employee No", "Date", "Clock In", "Clock Out"],
                Kind::Timesheets,
            ),
            (
                &[
                    "FieldID",
                    "Name",
                    "Fruit",
                    "TeamLeader",
                    "Rows",
                    "RowLengthM",
                    "RowSpacingM",
                    "Stations",
                ],
                Kind::Fields,
            ),
        ];
        for &(names, kind) in cases {
            assert_eq!(
                header(names).detect_kind("data.csv"),
                Some(kind),
                "{names:?}"
            );
        }
    }

    #[test]
    fn the_file_name_decides_when_headers_cannot() {
        let h = header(&["Date", "FieldID", "TeamLeader"]);
        assert_eq!(
            h.detect_kind("yields_2021-05-04.csv"),
            Some(Kind::YieldEstimates)
        );
        assert_eq!(h.detect_kind("export.csv"), None);
    }
}
