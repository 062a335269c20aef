//! A runner executing its transport tasks: walking to a full picker, swapping the tray, taking
//! it to a packing station and, in mode E, waiting at a waiting point.

use std::collections::VecDeque;

use super::walk::{Walk, World};
use crate::agents::Runner;
use crate::error::SimError;
use crate::field::Field;
use crate::grid::Cell;

/// A transport task a runner carries out: picker, fill number, pickup cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Pickup {
    pub(super) picker: usize,
    pub(super) fill: u32,
    pub(super) cell: Cell,
}

/// What a runner is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum RunnerState {
    Idle,
    ToPickup(Pickup),
    AtPickup(Pickup, f64),
    HandOver(f64),
    ToStation,
    ToWaitPoint,
}

/// A runner during the day: its queue of pickups, where it is and what it has done.
#[derive(Clone, Debug)]
pub(super) struct RunnerRun {
    pub(super) spec: Runner,
    pub(super) queue: VecDeque<Pickup>,
    pub(super) state: RunnerState,
    pub(super) clock: f64,
    pub(super) walk: Walk,
    pub(super) cell: Cell,
    pub(super) parked: bool,
    pub(super) free_s: f64,
    pub(super) free_cell: Cell,
    pub(super) delivered: u32,
    pub(super) distance_m: f64,
}

/// The predefined waiting points of mode E, handed out in turn and then again (§3.3.4).
#[derive(Clone, Debug)]
pub(super) struct Parking {
    pub(super) points: Vec<Cell>,
    pub(super) cursor: usize,
}

impl Parking {
    pub(super) fn next(&mut self) -> Cell {
        let cell = self.points[self.cursor];
        self.cursor = (self.cursor + 1) % self.points.len();
        cell
    }
}

impl RunnerRun {
    /// Runs this runner up to `until` unless it has to wait; in mode E an idle runner walks to
    /// the next waiting point of `parking`.
    pub(super) fn advance(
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

    pub(super) fn is_idle(&self) -> bool {
        self.queue.is_empty() && matches!(self.state, RunnerState::Idle | RunnerState::ToWaitPoint)
    }

    /// Estimated (arrival at `cell`, duration) if given a task now, by the distance proxy.
    pub(super) fn estimate(
        &self,
        field: &Field,
        cell: Cell,
        now: f64,
        handover_s: f64,
    ) -> (f64, f64) {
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
