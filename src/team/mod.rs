//! A planned team's day: the team on its field ([`PlannedTeamField`]), its runner split
//! ([`split`]), its field plan at that split ([`field_plan`]), its tray transport compared
//! ([`transport`]), and the background jobs that compute and store them ([`jobs`]).
//!
//! `split`, `field_plan` and `transport` are domain: plain data in, plain data out, no I/O.
//! `jobs` is the one room of the wing that reads and writes the store, draws the charts and
//! runs on `crate::jobs::Jobs`; `harvest simulate`, `harvest robots` and the web call it.

pub mod costs;
pub mod field_plan;
pub mod fleet;
pub mod jobs;
pub mod split;
pub mod transport;

use importers::Fruit;
use sim::SimError;

/// Why a planned team's day cannot be simulated. Each reads as one sentence for a person and
/// says what to do where there is something to do.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TeamError {
    /// The field map gave the field no rows, lengths, spacing or stations.
    #[error(
        "field {field_id} has no geometry (rows, row length, spacing, stations): import a field map"
    )]
    NoGeometry {
        /// The field.
        field_id: String,
    },
    /// The field has no fruit, so the fruit's weight is unknown.
    #[error("field {field_id} has no fruit: import a field map, or give --fruit-weight-g")]
    NoFruit {
        /// The field.
        field_id: String,
    },
    /// The field has no estimated yield for the day.
    #[error("field {field_id} has no estimated yield for the day")]
    NoYield {
        /// The field.
        field_id: String,
    },
    /// The team has nobody in it.
    #[error("the team has no members")]
    NoMembers,
    /// A member has no modelled speed at the field's fruit.
    #[error("worker {worker_id} has no modelled picking speed")]
    NoSpeed {
        /// The worker.
        worker_id: String,
    },
    /// The worker ids given do not match the simulated team.
    #[error("{given} worker ids for a team of {team}")]
    WorkerIds {
        /// How many ids were given.
        given: usize,
        /// How many workers the simulator has.
        team: usize,
    },
    /// A sweep without a seed.
    #[error("no seeds")]
    NoSeeds,
    /// A fleet sizing over no day.
    #[error("no day in the range has teams to simulate (a plan, or check-ins, and a mapped field)")]
    NoDays,
    /// The simulator refused the field or the team on it.
    #[error("field {field_id}: {source}")]
    Field {
        /// The field.
        field_id: String,
        /// What the simulator said.
        source: SimError,
    },
    /// A run of the simulator failed.
    #[error(transparent)]
    Simulation(#[from] SimError),
}

/// A field's map as the farm's field map gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct FieldMap {
    /// Number of rows (beds).
    pub rows: usize,
    /// Length of every row, metres.
    pub row_length_m: f64,
    /// Distance between neighbouring aisles' centre lines, metres.
    pub row_spacing_m: f64,
    /// The packing stations as the field map writes them: `x` across the rows, `y` along them
    /// (negative before the rows start).
    pub stations: Vec<Station>,
}

/// A packing station in the field map's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Station {
    /// Metres across the rows.
    pub across_m: f64,
    /// Metres along the rows.
    pub along_m: f64,
}

/// A planned team with the field it is simulated on: its field with the largest estimated
/// yield of the day.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedTeamField {
    /// The plan it comes from.
    pub plan_id: i64,
    /// The team's position in the plan.
    pub position: i32,
    /// Every field of the team, in picking order.
    pub fields: Vec<String>,
    /// The field simulated.
    pub field_id: String,
    /// Its fruit, when the field map names one.
    pub fruit: Option<Fruit>,
    /// Its map, when the field map gave one.
    pub map: Option<FieldMap>,
    /// Its estimated yield for the date as planned (the manager's edit, else the sheet's), in grams.
    pub estimated_yield_g: i64,
    /// The members' worker ids, sorted.
    pub worker_ids: Vec<String>,
    /// The members' modelled speeds at the team's fruit, in g/s, beside `worker_ids`.
    pub speeds_g_per_s: Vec<f64>,
    /// The trays the worker model measured each speed on, beside `worker_ids` (0 where the
    /// speed is the level's default): how much MSA trusts it ([`transport::crew`]).
    pub trays_measured: Vec<u32>,
}

/// Depth of the headland beyond each row end, in metres, where the field map gives none.
pub const HEADLAND_M: f64 = 5.0;

impl PlannedTeamField {
    /// The simulated field's geometry of a planned team (the runner split's grid and the robots'
    /// block both start from it).
    pub fn geometry(&self) -> Result<sim::FieldGeometry, TeamError> {
        let map = self.map.as_ref().ok_or_else(|| TeamError::NoGeometry {
            field_id: self.field_id.clone(),
        })?;
        // The field map's x runs across the rows and y along them; the simulator's x runs along
        // the rows and y across.
        Ok(sim::FieldGeometry {
            rows: map.rows,
            row_length_m: map.row_length_m,
            row_spacing_m: map.row_spacing_m,
            headland_m: HEADLAND_M,
            stations: map
                .stations
                .iter()
                .map(|s| sim::Point {
                    x_m: s.along_m,
                    y_m: s.across_m,
                })
                .collect(),
        })
    }

    /// The simulator's refusal of this team's field, with the field named.
    pub fn refused(&self) -> impl Fn(SimError) -> TeamError + '_ {
        |source| TeamError::Field {
            field_id: self.field_id.clone(),
            source,
        }
    }
}
