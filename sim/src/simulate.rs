//! One simulated day: seeded patches and start positions, the plan, its execution, the record.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::agents::{Picker, Runner, split_roles};
use crate::error::SimError;
use crate::execution::{Execution, ExecutionInput};
use crate::field::{Field, Point};
use crate::grid::Cell;
use crate::metrics::{FieldLayout, Metrics};
use crate::patches::{Patch, generate_patches};
use crate::planning::{Plan, PlanInput, plan};
use crate::scenario::Scenario;
use crate::strategy::{PickerMechanism, RunnerMechanism, RunnerMode, Strategy};

/// A scenario with its field built, ready to run many days (shareable across threads).
#[derive(Clone, Debug)]
pub struct Simulator {
    scenario: Scenario,
    field: Field,
    capacity_fruit: u32,
}

/// The seeded setting of one run: patches, and the team split into pickers and runners.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Day {
    /// The seed everything random was drawn from.
    pub seed: u64,
    /// Patches with the day's ripe fruit.
    pub patches: Vec<Patch>,
    /// Pickers, fastest first.
    pub pickers: Vec<Picker>,
    /// Runners, fastest walker first.
    pub runners: Vec<Runner>,
}

/// What a seed draws whatever the split or strategy: the patches and every worker's start
/// cell (in team order). A sweep draws it once per seed and shares it across its runs.
#[derive(Clone, Debug)]
pub(crate) struct Draw {
    seed: u64,
    patches: Vec<Patch>,
    starts: Vec<Cell>,
}

/// One run as the CLI reports it (`--json` `runs[]`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunRecord {
    /// Runners ÷ team size.
    pub runner_share: f64,
    /// Number of pickers.
    pub pickers: usize,
    /// Number of runners.
    pub runners: usize,
    /// Picking task allocation.
    pub picker_mechanism: PickerMechanism,
    /// When runners were scheduled.
    pub runner_mode: RunnerMode,
    /// Transport task allocation.
    pub runner_mechanism: RunnerMechanism,
    /// Seed of the patch layout and start positions.
    pub seed: u64,
    /// Execution time, seconds.
    pub execution_time_s: f64,
    /// Total picker wait time, seconds.
    pub wait_time_s: f64,
    /// Max − min fruit picked per picker.
    pub max_min_fruit_picked: u64,
    /// Fruit picked.
    pub fruit_picked: u64,
    /// Ripe fruit available.
    pub fruit_available: u64,
    /// Aisle re-entries per picker, the mean over the pickers (see `PickerMetrics`).
    pub aisle_reentries_per_picker: f64,
}

/// A run's record with its full measurements.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Outcome {
    /// The summary record.
    pub record: RunRecord,
    /// Everything measured.
    pub metrics: Metrics,
}

impl Simulator {
    /// Validates `scenario` and builds its field.
    pub fn new(scenario: Scenario) -> Result<Self, SimError> {
        scenario.validate()?;
        let field = Field::new(scenario.field.clone())?;
        let capacity_fruit = scenario.capacity.fruit(scenario.fruit_weight_g)?;
        Ok(Self {
            scenario,
            field,
            capacity_fruit,
        })
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The built field.
    pub fn field(&self) -> &Field {
        &self.field
    }

    /// Number of workers in the team.
    pub fn team_size(&self) -> usize {
        self.scenario.workers.len()
    }

    /// Picker capacity in fruit.
    pub fn capacity_fruit(&self) -> u32 {
        self.capacity_fruit
    }

    /// The day drawn from `seed` with `runners` of the slowest pickers as runners. The patch
    /// layout is drawn first and each worker's start cell next (in team order), so the same seed
    /// gives the same field and starts whatever the split or strategy (common random numbers).
    pub fn day(&self, runners: usize, seed: u64) -> Result<Day, SimError> {
        self.day_on(&self.draw(seed)?, runners)
    }

    /// The patches and start cells drawn from `seed` ([`Simulator::day`]).
    pub(crate) fn draw(&self, seed: u64) -> Result<Draw, SimError> {
        let s = &self.scenario;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let patches = generate_patches(
            &self.field,
            s.patch_length_m,
            &s.crop,
            s.fruit_weight_g,
            &mut rng,
        )?;
        let cells = self.field.start_cells();
        let starts: Vec<_> = s
            .workers
            .iter()
            .map(|_| cells[rng.gen_range(0..cells.len())])
            .collect();
        Ok(Draw {
            seed,
            patches,
            starts,
        })
    }

    /// The day of `draw` with `runners` of the slowest pickers as runners.
    pub(crate) fn day_on(&self, draw: &Draw, runners: usize) -> Result<Day, SimError> {
        let s = &self.scenario;
        let starts = &draw.starts;
        let (picker_ids, runner_ids) = split_roles(&s.workers, runners)?;
        let pickers = picker_ids
            .iter()
            .map(|&w| {
                let unoccluded_per_s = s.workers[w].picking_speed_g_per_s / s.fruit_weight_g;
                Picker {
                    worker: w,
                    speed_m_per_s: s.workers[w].speed_m_per_s,
                    start: starts[w],
                    unoccluded_per_s,
                    occluded_per_s: unoccluded_per_s * s.occluded_speed_factor,
                    capacity_fruit: self.capacity_fruit,
                }
            })
            .collect();
        let runners = runner_ids
            .iter()
            .map(|&w| Runner {
                worker: w,
                speed_m_per_s: s.workers[w].speed_m_per_s,
                start: starts[w],
            })
            .collect();
        Ok(Day {
            seed: draw.seed,
            patches: draw.patches.clone(),
            pickers,
            runners,
        })
    }

    /// The schedules for `day` under `strategy`.
    pub fn plan(&self, day: &Day, strategy: Strategy) -> Plan {
        plan(
            PlanInput {
                field: &self.field,
                patches: &day.patches,
                pickers: &day.pickers,
                runners: &day.runners,
                handover_s: self.scenario.handover_s,
                reentry_penalty_s: self.scenario.reentry_penalty_s,
            },
            strategy,
        )
    }

    /// The execution of `plan` on `day`, at time 0, to be stepped (e.g. for snapshots).
    pub fn execution<'a>(&'a self, day: &'a Day, plan: &Plan, strategy: Strategy) -> Execution<'a> {
        Execution::new(
            ExecutionInput {
                field: &self.field,
                patches: &day.patches,
                pickers: &day.pickers,
                runners: &day.runners,
                strategy,
                handover_s: self.scenario.handover_s,
                step_s: self.scenario.step_s,
            },
            plan,
        )
    }

    /// Plans and executes one day and measures it.
    pub fn run(&self, runners: usize, strategy: Strategy, seed: u64) -> Result<Outcome, SimError> {
        self.run_on(&self.draw(seed)?, runners, strategy)
    }

    /// [`Simulator::run`] on the patches and starts of `draw`.
    pub(crate) fn run_on(
        &self,
        draw: &Draw,
        runners: usize,
        strategy: Strategy,
    ) -> Result<Outcome, SimError> {
        let day = self.day_on(draw, runners)?;
        let seed = day.seed;
        let plan = self.plan(&day, strategy);
        let metrics = self.execution(&day, &plan, strategy).run()?;
        let record = RunRecord {
            runner_share: runners as f64 / self.team_size() as f64,
            pickers: day.pickers.len(),
            runners: day.runners.len(),
            picker_mechanism: strategy.picker_mechanism,
            runner_mode: strategy.runner_mode,
            runner_mechanism: strategy.runner_mechanism,
            seed,
            execution_time_s: metrics.execution_time_s,
            wait_time_s: metrics.wait_time_s,
            max_min_fruit_picked: metrics.max_min_fruit_picked,
            fruit_picked: metrics.fruit_picked,
            fruit_available: metrics.fruit_available,
            aisle_reentries_per_picker: metrics
                .pickers
                .iter()
                .map(|p| f64::from(p.aisle_reentries))
                .sum::<f64>()
                / metrics.pickers.len().max(1) as f64,
        };
        Ok(Outcome { record, metrics })
    }

    /// The fixed parts of the field, for drawing.
    pub fn layout(&self) -> FieldLayout {
        let g = &self.scenario.field;
        FieldLayout {
            length_m: g.row_length_m + 2.0 * g.headland_m,
            width_m: g.rows as f64 * g.row_spacing_m,
            headland_m: g.headland_m,
            beds: (0..g.rows)
                .map(|i| {
                    let y = (i as f64 + 0.5) * g.row_spacing_m;
                    (Point::new(0.0, y), Point::new(g.row_length_m, y))
                })
                .collect(),
            bed_width_m: g.row_spacing_m / 2.0,
            stations: g.stations.clone(),
        }
    }
}
