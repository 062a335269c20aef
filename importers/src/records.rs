//! The typed records a farm's files turn into.

use chrono::NaiveDate;
use serde::{Deserialize, Serialize};

/// The soft fruits the farm grows. Each field grows one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fruit {
    /// Strawberry (tabletop or ground-grown).
    Strawberry,
    /// Raspberry.
    Raspberry,
    /// Blackberry.
    Blackberry,
    /// Cherry.
    Cherry,
}

impl Fruit {
    /// Every fruit, in a fixed order (the index of [`Fruit::index`]).
    pub const ALL: [Fruit; 4] = [
        Fruit::Strawberry,
        Fruit::Raspberry,
        Fruit::Blackberry,
        Fruit::Cherry,
    ];

    /// The lower-case name stored in the database and written in files.
    pub fn as_str(self) -> &'static str {
        match self {
            Fruit::Strawberry => "strawberry",
            Fruit::Raspberry => "raspberry",
            Fruit::Blackberry => "blackberry",
            Fruit::Cherry => "cherry",
        }
    }

    /// The position of this fruit in [`Fruit::ALL`], for per-fruit arrays.
    pub fn index(self) -> usize {
        self as usize
    }

    /// Reads a fruit name as a farm writes it: case-insensitive, singular or plural.
    pub fn parse(text: &str) -> Option<Fruit> {
        let word = text.trim().to_ascii_lowercase();
        let word = word
            .strip_suffix("ies")
            .map(|stem| format!("{stem}y"))
            .or_else(|| word.strip_suffix('s').map(str::to_owned))
            .unwrap_or(word);
        Fruit::ALL.into_iter().find(|fruit| fruit.as_str() == word)
    }
}

impl std::fmt::Display for Fruit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One tray scanned at the packing station.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct CheckIn {
    /// The worker's id as the farm writes it.
    pub worker_id: String,
    /// The field the tray came from.
    pub field_id: String,
    /// The date of the scan.
    pub date: NaiveDate,
    /// The time of the scan, in whole seconds since midnight.
    pub time_s: u32,
    /// The tray's net weight in whole grams.
    pub weight_g: u32,
}

/// The manager's evening estimate of what a field will yield on a date.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct YieldEstimate {
    /// The picking date the estimate is for.
    pub date: NaiveDate,
    /// The field.
    pub field_id: String,
    /// The estimated ripe yield in whole grams.
    pub estimated_yield_g: u64,
    /// The team leader in charge of the field that day, when given.
    pub team_leader: Option<String>,
}

/// One line of the weekly worker list.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct WorkerListEntry {
    /// The worker's id as the farm writes it.
    pub worker_id: String,
    /// The worker's name, when given.
    pub name: Option<String>,
    /// Whether the worker is expected to work that week.
    pub available: bool,
    /// The Monday of the week the list is for.
    pub week_start: NaiveDate,
}

/// The longest spell, and the longest day, a timesheet may hold: 16 hours. Longer is a
/// clock-out forgotten and made up later, or two days run together.
pub const LONGEST_SPELL_S: u32 = 16 * 3600;

/// One spell of a worker's day on the time clock: clocked in, clocked out, the unpaid break
/// taken inside it. A day may have several spells.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TimesheetSpell {
    /// The worker's id as the farm writes it.
    pub worker_id: String,
    /// The day worked.
    pub date: NaiveDate,
    /// When they clocked in, whole seconds since midnight.
    pub clock_in_s: u32,
    /// When they clocked out, whole seconds since midnight, after `clock_in_s` on the same day.
    pub clock_out_s: u32,
    /// Unpaid break minutes inside the spell, shorter than the spell.
    pub break_min: u32,
}

impl TimesheetSpell {
    /// The paid time of the spell, in seconds: clocked time less the break.
    pub fn paid_s(&self) -> u32 {
        (self.clock_out_s - self.clock_in_s).saturating_sub(self.break_min * 60)
    }
}

/// One field of the farm's field map.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldRecord {
    /// The field's id as the farm writes it.
    pub id: String,
    /// A display name, when given.
    pub name: Option<String>,
    /// The fruit grown in the field.
    pub fruit: Fruit,
    /// The team leader who usually picks it, when given.
    pub team_leader: Option<String>,
    /// Number of crop rows.
    pub rows: u32,
    /// Length of each row in metres.
    pub row_length_m: f64,
    /// Distance between row centres in metres.
    pub row_spacing_m: f64,
    /// Packing station positions `(x, y)` in metres.
    pub stations: Vec<(f64, f64)>,
}
