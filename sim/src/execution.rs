//! Step-by-step execution of the schedules on the grid with real paths (jump point search), so
//! that executed times differ from the bids' estimates as in the paper (§3.3.3).
//!
//! The scheduler owns time: each [`Execution::step`] advances the world by one step. Inside a
//! step every agent runs on its own clock up to the step's end unless it has to wait for
//! another (a full picker for a runner, a runner for a picker); meetings are resolved at the
//! exact time both are there, and the agents then carry on within the same step. Runners are
//! only dispatched in mode E between steps, as the paper's simulator does on its time steps.

use std::collections::VecDeque;

use crate::agents::{Picker, Runner};
use crate::error::SimError;
use crate::field::{Field, Point};
use crate::grid::Cell;
use crate::jps::{Path, PathFinder};
use crate::metrics::{Metrics, PatchView, PickerMetrics, RunnerMetrics, Snapshot, aisle_reentries};
use crate::patches::Patch;
use crate::planning::Plan;
use crate::strategy::{RunnerMechanism, RunnerMode, Strategy};

/// Movement along a path of jump points at a constant speed.
#[derive(Clone, Debug, Default)]
struct Walk {
    points: Vec<Cell>,
    seg: usize,
    into_cells: f64,
}

impl Walk {
    fn new(path: Path) -> Self {
        Self {
            points: path.points,
            seg: 0,
            into_cells: 0.0,
        }
    }

    fn done(&self) -> bool {
        self.seg + 1 >= self.points.len()
    }

    /// Moves up to `budget` cells along the path; returns how many were used.
    fn advance(&mut self, budget: f64) -> f64 {
        let mut used = 0.0;
        while !self.done() {
            let len = self.points[self.seg].octile(self.points[self.seg + 1]);
            let left = len - self.into_cells;
            if used + left <= budget {
                used += left;
                self.seg += 1;
                self.into_cells = 0.0;
            } else {
                self.into_cells += budget - used;
                return budget;
            }
        }
        used
    }

    /// Where along the path the walker is, in (fractional) cell coordinates.
    fn position(&self) -> (f64, f64) {
        let a = self.points[self.seg];
        if self.done() {
            return (f64::from(a.x), f64::from(a.y));
        }
        let b = self.points[self.seg + 1];
        let t = self.into_cells / a.octile(b);
        (
            f64::from(a.x) + t * f64::from(b.x - a.x),
            f64::from(a.y) + t * f64::from(b.y - a.y),
        )
    }

    /// The grid cell on the path nearest to the walker (segments are straight or diagonal, so
    /// every step along one lands on a cell of it).
    fn cell(&self) -> Cell {
        let a = self.points[self.seg];
        if self.done() {
            return a;
        }
        let b = self.points[self.seg + 1];
        let steps = (b.x - a.x).abs().max((b.y - a.y).abs());
        let k = ((self.into_cells / a.octile(b)) * f64::from(steps)).round() as i32;
        Cell::new(
            a.x + k * (b.x - a.x).signum(),
            a.y + k * (b.y - a.y).signum(),
        )
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum PickerState {
    /// Choosing the next task.
    Ready,
    Walking,
    Picking,
    /// At capacity since the given time, waiting for a runner.
    Full {
        since: f64,
    },
    /// Swapping the tray until `until`; full since `since`.
    HandOver {
        until: f64,
        since: f64,
    },
    Done,
}

#[derive(Clone, Debug)]
struct PickerRun {
    spec: Picker,
    tasks: Vec<usize>,
    next_task: usize,
    patch: usize,
    cell: Cell,
    state: PickerState,
    clock: f64,
    walk: Walk,
    progress_s: f64,
    held: u32,
    max_held: u32,
    fills: u32,
    offered: bool,
    picked: u64,
    picking_s: f64,
    wait_s: f64,
    distance_m: f64,
    finished_s: f64,
}

/// A transport task a runner carries out: picker, fill number, pickup cell.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Pickup {
    picker: usize,
    fill: u32,
    cell: Cell,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum RunnerState {
    Idle,
    ToPickup(Pickup),
    AtPickup(Pickup, f64),
    HandOver(f64),
    ToStation,
    ToWaitPoint,
}

#[derive(Clone, Debug)]
struct RunnerRun {
    spec: Runner,
    queue: VecDeque<Pickup>,
    state: RunnerState,
    clock: f64,
    walk: Walk,
    cell: Cell,
    parked: bool,
    free_s: f64,
    free_cell: Cell,
    delivered: u32,
    distance_m: f64,
}

/// The mutable world the agents act on.
struct World<'a> {
    field: &'a Field,
    patches: &'a mut [Patch],
    finder: &'a mut PathFinder,
}

impl World<'_> {
    /// A walk along the shortest path (cached for walks from or to a packing station).
    fn walk(&mut self, from: Cell, to: Cell) -> Result<Walk, SimError> {
        let stations = self.field.stations();
        let path = if let Some(s) = stations.iter().position(|&c| c == from) {
            self.field.station_path(s, to, self.finder).cloned()
        } else if let Some(s) = stations.iter().position(|&c| c == to) {
            self.field.station_path(s, from, self.finder).map(|p| {
                let mut back = p.clone();
                back.points.reverse();
                back
            })
        } else if self.field.aisle_of(from).is_some()
            && self.field.aisle_of(from) == self.field.aisle_of(to)
        {
            // Within one aisle the only shortest path is the straight line along it.
            Some(Path {
                points: vec![from, to],
                length_cells: from.octile(to),
            })
        } else {
            self.finder.find(self.field.grid(), from, to)
        };
        path.map(Walk::new)
            .ok_or(SimError::Unreachable(from.x, from.y, to.x, to.y))
    }
}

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

/// The predefined waiting points of mode E, handed out in turn and then again (§3.3.4).
#[derive(Clone, Debug)]
struct Parking {
    points: Vec<Cell>,
    cursor: usize,
}

impl Parking {
    fn next(&mut self) -> Cell {
        let cell = self.points[self.cursor];
        self.cursor = (self.cursor + 1) % self.points.len();
        cell
    }
}

impl PickerRun {
    /// Runs this picker up to `until` unless it has to wait.
    fn advance(&mut self, world: &mut World<'_>, until: f64) -> Result<(), SimError> {
        let cells_per_s = self.spec.speed_m_per_s / world.field.cell_m();
        while self.clock < until {
            match self.state {
                PickerState::Ready => {
                    if let Some(&k) = self.tasks.get(self.next_task) {
                        self.next_task += 1;
                        self.patch = k;
                        self.walk = world.walk(self.cell, world.patches[k].pick_cell)?;
                        self.state = PickerState::Walking;
                    } else {
                        self.state = PickerState::Done;
                        self.finished_s = self.clock;
                    }
                }
                PickerState::Walking => {
                    let used = self.walk.advance((until - self.clock) * cells_per_s);
                    self.distance_m += used * world.field.cell_m();
                    if self.walk.done() {
                        self.clock += used / cells_per_s;
                        self.cell = world.patches[self.patch].pick_cell;
                        self.state = PickerState::Picking;
                    } else {
                        self.clock = until;
                    }
                }
                PickerState::Picking => {
                    let patch = &mut world.patches[self.patch];
                    if patch.ripe() == 0 {
                        self.state = PickerState::Ready;
                        continue;
                    }
                    let rate = if patch.unoccluded > 0 {
                        self.spec.unoccluded_per_s
                    } else {
                        self.spec.occluded_per_s
                    };
                    let need = 1.0 / rate - self.progress_s;
                    if self.clock + need <= until {
                        self.clock += need;
                        self.picking_s += need;
                        self.progress_s = 0.0;
                        if patch.unoccluded > 0 {
                            patch.unoccluded -= 1
                        } else {
                            patch.occluded -= 1
                        }
                        self.picked += 1;
                        self.held += 1;
                        self.max_held = self.max_held.max(self.held);
                        if self.held == self.spec.capacity_fruit {
                            self.fills += 1;
                            self.offered = false;
                            self.state = PickerState::Full { since: self.clock };
                        }
                    } else {
                        self.progress_s += until - self.clock;
                        self.picking_s += until - self.clock;
                        self.clock = until;
                    }
                }
                PickerState::Full { .. } => return Ok(()),
                PickerState::HandOver { until: done, since } => {
                    if done > until {
                        return Ok(());
                    }
                    self.clock = done;
                    self.wait_s += done - since;
                    self.held = 0;
                    self.state = PickerState::Picking;
                }
                PickerState::Done => self.clock = until,
            }
        }
        Ok(())
    }
}

impl RunnerRun {
    /// Runs this runner up to `until` unless it has to wait; in mode E an idle runner walks to
    /// the next waiting point of `parking`.
    fn advance(
        &mut self,
        world: &mut World<'_>,
        until: f64,
        mut parking: Option<&mut Parking>,
    ) -> Result<(), SimError> {
        let cells_per_s = self.spec.speed_m_per_s / world.field.cell_m();
        while self.clock < until {
            match self.state {
                RunnerState::Idle => {
                    if let Some(task) = self.queue.pop_front() {
                        self.walk = world.walk(self.cell, task.cell)?;
                        self.state = RunnerState::ToPickup(task);
                    } else if let (false, Some(parking)) = (self.parked, parking.as_deref_mut()) {
                        self.walk = world.walk(self.cell, parking.next())?;
                        self.state = RunnerState::ToWaitPoint;
                    } else {
                        self.clock = until;
                    }
                }
                RunnerState::ToPickup(task) => {
                    if self.step_walk(world, until, cells_per_s) {
                        self.cell = task.cell;
                        self.state = RunnerState::AtPickup(task, self.clock);
                    }
                }
                RunnerState::AtPickup(..) => return Ok(()),
                RunnerState::HandOver(done) => {
                    if done > until {
                        return Ok(());
                    }
                    self.clock = done;
                    let station = world.field.stations()[world.field.nearest_station(self.cell)];
                    self.walk = world.walk(self.cell, station)?;
                    self.state = RunnerState::ToStation;
                }
                RunnerState::ToStation => {
                    if self.step_walk(world, until, cells_per_s) {
                        self.cell = *self.walk.points.last().unwrap_or(&self.cell);
                        self.delivered += 1;
                        self.parked = false;
                        self.state = RunnerState::Idle;
                    }
                }
                RunnerState::ToWaitPoint => {
                    if !self.queue.is_empty() {
                        self.cell = self.walk.cell();
                        self.parked = true;
                        self.state = RunnerState::Idle;
                    } else if self.step_walk(world, until, cells_per_s) {
                        self.cell = *self.walk.points.last().unwrap_or(&self.cell);
                        self.parked = true;
                        self.state = RunnerState::Idle;
                    }
                }
            }
        }
        Ok(())
    }

    /// Walks on towards the end of the current path; true when arrived.
    fn step_walk(&mut self, world: &World<'_>, until: f64, cells_per_s: f64) -> bool {
        let used = self.walk.advance((until - self.clock) * cells_per_s);
        self.distance_m += used * world.field.cell_m();
        if self.walk.done() {
            self.clock += used / cells_per_s;
            true
        } else {
            self.clock = until;
            false
        }
    }

    /// When this runner is free to start a new task, from `now`.
    fn free_from(&self, now: f64) -> f64 {
        if self.is_idle() {
            now
        } else {
            self.free_s.max(now)
        }
    }

    fn is_idle(&self) -> bool {
        self.queue.is_empty() && matches!(self.state, RunnerState::Idle | RunnerState::ToWaitPoint)
    }

    /// Estimated (arrival at `cell`, duration) if given a task now, by the distance proxy.
    fn estimate(&self, field: &Field, cell: Cell, now: f64, handover_s: f64) -> (f64, f64) {
        let from = if self.is_idle() {
            self.current_cell()
        } else {
            self.free_cell
        };
        let v = self.spec.speed_m_per_s;
        let to_s = field.proxy_distance_m(from, cell) / v;
        let back_s =
            field.proxy_distance_m(cell, field.stations()[field.nearest_station(cell)]) / v;
        (self.free_from(now) + to_s, to_s + handover_s + back_s)
    }

    fn current_cell(&self) -> Cell {
        if self.state == RunnerState::ToWaitPoint {
            self.walk.cell()
        } else {
            self.cell
        }
    }
}
