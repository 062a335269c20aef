//! A picker executing its tasks: walking to each patch, picking, and waiting full for a runner.

use super::walk::{Walk, World};
use crate::agents::Picker;
use crate::error::SimError;
use crate::grid::Cell;

/// What a picker is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum PickerState {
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

/// A picker during the day: its tasks, where it is, what it holds and what it has done.
#[derive(Clone, Debug)]
pub(super) struct PickerRun {
    pub(super) spec: Picker,
    pub(super) tasks: Vec<usize>,
    pub(super) next_task: usize,
    pub(super) patch: usize,
    pub(super) cell: Cell,
    pub(super) state: PickerState,
    pub(super) clock: f64,
    pub(super) walk: Walk,
    pub(super) progress_s: f64,
    pub(super) held: u32,
    pub(super) max_held: u32,
    pub(super) fills: u32,
    pub(super) offered: bool,
    pub(super) picked: u64,
    pub(super) picking_s: f64,
    pub(super) wait_s: f64,
    pub(super) distance_m: f64,
    pub(super) finished_s: f64,
}

impl PickerRun {
    /// Runs this picker up to `until` unless it has to wait.
    pub(super) fn advance(&mut self, world: &mut World<'_>, until: f64) -> Result<(), SimError> {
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
