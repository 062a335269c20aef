//! Step-by-step execution of the schedules on the grid with real paths (jump point search), so
//! that executed times differ from the bids' estimates as in the paper (§3.3.3).
//!
//! The scheduler owns time: each [`Execution::step`] advances the world by one step. Inside a
//! step every agent runs on its own clock up to the step's end unless it has to wait for
//! another (a full picker for a runner, a runner for a picker); meetings are resolved at the
//! exact time both are there, and the agents then carry on within the same step. Runners are
//! only dispatched in mode E between steps, as the paper's simulator does on its time steps.
//!
//! A picker's own steps are in [`picker`], a runner's in [`runner`], and the walks both take
//! along the field's shortest paths in [`walk`].

mod picker;
mod runner;
mod walk;

use std::collections::VecDeque;

use crate::agents::{Picker, Runner};
use crate::error::SimError;
use crate::field::{Field, Point};
use crate::grid::Cell;
use crate::jps::PathFinder;
use crate::metrics::{Metrics, PatchView, PickerMetrics, RunnerMetrics, Snapshot, aisle_reentries};
use crate::patches::Patch;
use crate::planning::Plan;
use crate::strategy::{RunnerMechanism, RunnerMode, Strategy};
use picker::{PickerRun, PickerState};
use runner::{Parking, Pickup, RunnerRun, RunnerState};
use walk::{Walk, World};

/// One day being executed.
#[derive(Debug)]
pub struct Execution<'a> {
    field: &'a Field,
    patches: Vec<Patch>,
    pickers: Vec<PickerRun>,
    runners: Vec<RunnerRun>,
    mode: RunnerMode,
    mechanism: RunnerMechanism,
    handover_s: f64,
    step_s: f64,
    now_s: f64,
    limit_s: f64,
    finder: PathFinder,
    parking: Parking,
    rr_cursor: usize,
    available: u64,
    planned_end_s: f64,
}

/// What an execution starts from.
#[derive(Clone, Copy, Debug)]
pub struct ExecutionInput<'a> {
    /// The field.
    pub field: &'a Field,
    /// Patches at the start of the day.
    pub patches: &'a [Patch],
    /// Pickers, in the plan's order.
    pub pickers: &'a [Picker],
    /// Runners, in the plan's order.
    pub runners: &'a [Runner],
    /// The strategy the plan was made with.
    pub strategy: Strategy,
    /// Seconds to swap a tray.
    pub handover_s: f64,
    /// Length of one scheduler step, seconds.
    pub step_s: f64,
}

impl<'a> Execution<'a> {
    /// Sets the day up at time 0 with every agent at its initial location.
    pub fn new(input: ExecutionInput<'a>, plan: &Plan) -> Self {
        let pickers = input
            .pickers
            .iter()
            .zip(&plan.picker_tasks)
            .map(|(spec, tasks)| PickerRun {
                spec: *spec,
                tasks: tasks.clone(),
                next_task: 0,
                patch: 0,
                cell: spec.start,
                state: PickerState::Ready,
                clock: 0.0,
                walk: Walk::default(),
                progress_s: 0.0,
                held: 0,
                max_held: 0,
                fills: 0,
                offered: false,
                picked: 0,
                picking_s: 0.0,
                wait_s: 0.0,
                distance_m: 0.0,
                finished_s: 0.0,
            })
            .collect();
        let cell_of_fill = |picker: usize, fill: u32| {
            plan.fills
                .iter()
                .find(|f| f.picker == picker && f.fill == fill)
                .map_or(input.pickers[picker].start, |f| {
                    input.patches[f.patch].pick_cell
                })
        };
        let runners = input
            .runners
            .iter()
            .enumerate()
            .map(|(r, spec)| RunnerRun {
                spec: *spec,
                queue: plan
                    .runner_tasks
                    .get(r)
                    .map_or_else(VecDeque::new, |tasks| {
                        tasks
                            .iter()
                            .map(|&(picker, fill)| Pickup {
                                picker,
                                fill,
                                cell: cell_of_fill(picker, fill),
                            })
                            .collect()
                    }),
                state: RunnerState::Idle,
                clock: 0.0,
                walk: Walk::default(),
                cell: spec.start,
                parked: false,
                free_s: 0.0,
                free_cell: spec.start,
                delivered: 0,
                distance_m: 0.0,
            })
            .collect();
        Self {
            field: input.field,
            patches: input.patches.to_vec(),
            pickers,
            runners,
            mode: input.strategy.runner_mode,
            mechanism: input.strategy.runner_mechanism,
            handover_s: input.handover_s,
            step_s: input.step_s,
            now_s: 0.0,
            // A guard against a stalled day, far beyond any plausible day.
            limit_s: 20.0 * plan.planned_end_s + 24.0 * 3600.0,
            finder: PathFinder::new(),
            parking: Parking {
                points: input.field.wait_points(),
                cursor: 0,
            },
            rr_cursor: 0,
            available: input.patches.iter().map(|p| u64::from(p.ripe())).sum(),
            planned_end_s: plan.planned_end_s,
        }
    }

    /// Seconds since the start.
    pub fn time_s(&self) -> f64 {
        self.now_s
    }

    /// Whether every picker has finished its tasks and every tray taken is at a station.
    /// (Execution time still ends when the last picker stops picking, §4.2.)
    pub fn is_finished(&self) -> bool {
        self.pickers.iter().all(|p| p.state == PickerState::Done)
            && self.runners.iter().all(|r| {
                r.queue.is_empty()
                    && matches!(r.state, RunnerState::Idle | RunnerState::ToWaitPoint)
            })
    }

    /// Runs steps until the day is finished, and measures it.
    pub fn run(mut self) -> Result<Metrics, SimError> {
        while !self.is_finished() {
            self.step()?;
        }
        Ok(self.metrics())
    }

    /// Advances the world by one step.
    pub fn step(&mut self) -> Result<(), SimError> {
        if self.now_s > self.limit_s {
            return Err(SimError::Stalled(self.now_s));
        }
        let end = self.now_s + self.step_s;
        loop {
            let mut world = World {
                field: self.field,
                patches: &mut self.patches,
                finder: &mut self.finder,
            };
            for p in &mut self.pickers {
                p.advance(&mut world, end)?;
            }
            let mut parking = (self.mode == RunnerMode::E).then_some(&mut self.parking);
            for r in &mut self.runners {
                r.advance(&mut world, end, parking.as_deref_mut())?;
            }
            if !self.meet() {
                break;
            }
        }
        if self.mode == RunnerMode::E {
            self.dispatch(end);
        }
        self.now_s = end;
        Ok(())
    }

    /// Starts every handover whose runner and picker are both at the pickup; true if any did.
    fn meet(&mut self) -> bool {
        let mut met = false;
        for r in &mut self.runners {
            if let RunnerState::AtPickup(task, arrived) = r.state {
                let p = &mut self.pickers[task.picker];
                if let PickerState::Full { since } = p.state
                    && p.fills == task.fill
                {
                    let start = arrived.max(since);
                    let until = start + self.handover_s;
                    p.state = PickerState::HandOver { until, since };
                    p.clock = start;
                    r.state = RunnerState::HandOver(until);
                    r.clock = start;
                    met = true;
                }
            }
        }
        met
    }

    /// Mode E: offers each newly full picker's transport task to the runners (§3.3.4).
    fn dispatch(&mut self, now: f64) {
        for i in 0..self.pickers.len() {
            let p = &mut self.pickers[i];
            if !matches!(p.state, PickerState::Full { .. }) || p.offered {
                continue;
            }
            p.offered = true;
            let task = Pickup {
                picker: i,
                fill: p.fills,
                cell: p.cell,
            };
            let r = match self.mechanism {
                RunnerMechanism::Rr => {
                    self.rr_cursor = (self.rr_cursor + 1) % self.runners.len();
                    (self.rr_cursor + self.runners.len() - 1) % self.runners.len()
                }
                RunnerMechanism::Osi => {
                    let mut best = (f64::INFINITY, f64::INFINITY, 0);
                    for (r, runner) in self.runners.iter().enumerate() {
                        let (arrive, duration) =
                            runner.estimate(self.field, task.cell, now, self.handover_s);
                        if (arrive, duration) < (best.0, best.1) {
                            best = (arrive, duration, r);
                        }
                    }
                    best.2
                }
            };
            let runner = &mut self.runners[r];
            let (arrive, _) = runner.estimate(self.field, task.cell, now, self.handover_s);
            let station = self.field.stations()[self.field.nearest_station(task.cell)];
            runner.free_s = arrive
                + self.handover_s
                + self.field.proxy_distance_m(task.cell, station) / runner.spec.speed_m_per_s;
            runner.free_cell = station;
            runner.queue.push_back(task);
        }
    }

    /// The state of the field now, for drawing.
    pub fn snapshot(&self) -> Snapshot {
        let cell_m = self.field.cell_m();
        let at = |cell: Cell, walk: Option<&Walk>| match walk {
            Some(w) if !w.points.is_empty() => {
                let (x, y) = w.position();
                let origin = self.field.point_of(Cell::new(0, 0));
                Point::new(origin.x_m + x * cell_m, origin.y_m + y * cell_m)
            }
            _ => self.field.point_of(cell),
        };
        Snapshot {
            time_s: self.now_s,
            patches: self
                .patches
                .iter()
                .map(|p| PatchView {
                    position: p.position,
                    ripe: p.ripe(),
                })
                .collect(),
            pickers: self
                .pickers
                .iter()
                .map(|p| at(p.cell, (p.state == PickerState::Walking).then_some(&p.walk)))
                .collect(),
            runners: self
                .runners
                .iter()
                .map(|r| {
                    let moving = matches!(
                        r.state,
                        RunnerState::ToPickup(_)
                            | RunnerState::ToStation
                            | RunnerState::ToWaitPoint
                    );
                    at(r.cell, moving.then_some(&r.walk))
                })
                .collect(),
        }
    }

    /// The measurements so far (final once [`Execution::is_finished`]).
    pub fn metrics(&self) -> Metrics {
        let execution_time_s = self
            .pickers
            .iter()
            .map(|p| p.finished_s)
            .fold(0.0, f64::max);
        let picked: Vec<u64> = self.pickers.iter().map(|p| p.picked).collect();
        let pickers = self
            .pickers
            .iter()
            .map(|p| PickerMetrics {
                worker: p.spec.worker,
                fruit_picked: p.picked,
                picking_time_s: p.picking_s,
                wait_time_s: p.wait_s,
                distance_m: p.distance_m,
                finished_s: p.finished_s,
                max_held_fruit: p.max_held,
                fills: p.fills,
                efficiency: if execution_time_s > 0.0 {
                    p.picking_s / execution_time_s
                } else {
                    0.0
                },
                aisle_reentries: aisle_reentries(
                    p.tasks
                        .iter()
                        .filter_map(|&k| self.field.aisle_of(self.patches[k].pick_cell)),
                ),
            })
            .collect::<Vec<_>>();
        let runners = self
            .runners
            .iter()
            .map(|r| RunnerMetrics {
                worker: r.spec.worker,
                delivered: r.delivered,
                distance_m: r.distance_m,
            })
            .collect::<Vec<_>>();
        Metrics {
            execution_time_s,
            wait_time_s: self.pickers.iter().map(|p| p.wait_s).sum(),
            max_min_fruit_picked: picked.iter().max().unwrap_or(&0)
                - picked.iter().min().unwrap_or(&0),
            fruit_picked: picked.iter().sum(),
            fruit_available: self.available,
            distance_walked_m: pickers.iter().map(|p| p.distance_m).sum::<f64>()
                + runners.iter().map(|r| r.distance_m).sum::<f64>(),
            planned_execution_time_s: self.planned_end_s,
            pickers,
            runners,
        }
    }
}
