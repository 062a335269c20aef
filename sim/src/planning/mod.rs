//! Allocation of picking tasks by RR, OSI or SSI (§3.3.2, §3.3.3), with the provisional
//! transport tasks of each bid and, in modes W and P, the runners' schedules (§3.3.4).
//!
//! The bids, RR, OSI and mode P's runner auction are here; SSI, which takes the bids in lazily,
//! is in [`ssi`].

mod ssi;

use std::collections::BinaryHeap;

use serde::Serialize;

use crate::agents::{Picker, Runner};
use crate::field::Field;
use crate::heap::{HeapKey, MinFirst, TotalF64};
use crate::patches::Patch;
use crate::strategy::{PickerMechanism, RunnerMode, Strategy};
use crate::transport::{Award, Request, RunnerBook};

/// A transport task made real when its picking bid won: picker `picker` reaches capacity for
/// the `fill`-th time (1-based) in patch `patch` at the planned time `required_s`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PlannedFill {
    /// Picker index (in the team's fastest-first order).
    pub picker: usize,
    /// Which of the picker's fills this is, from 1.
    pub fill: u32,
    /// Patch index.
    pub patch: usize,
    /// Planned time the runner is needed, seconds from the start.
    pub required_s: f64,
}

/// The schedules produced before execution.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// Each picker's patches in the order it will pick them.
    pub picker_tasks: Vec<Vec<usize>>,
    /// Beside `picker_tasks`: when each task is planned to start (the picker reaches the patch)
    /// and finish, seconds from the start, by the bids' estimates. In mode P the runners' delays
    /// are added after allocation and show only in `planned_end_s`.
    pub picker_task_times_s: Vec<Vec<(f64, f64)>>,
    /// Every planned transport task.
    pub fills: Vec<PlannedFill>,
    /// Each runner's transport tasks as (picker, fill), in schedule order (modes W and P; empty
    /// in mode E, where runners are given tasks during execution).
    pub runner_tasks: Vec<Vec<(usize, u32)>>,
    /// Beside `runner_tasks`: when the runner is planned to reach the picker, seconds.
    pub runner_arrivals_s: Vec<Vec<f64>>,
    /// When the last picker is planned to finish, by the bids' estimates, seconds.
    pub planned_end_s: f64,
}

/// Everything the allocation needs about the day.
#[derive(Clone, Copy, Debug)]
pub struct PlanInput<'a> {
    /// The field.
    pub field: &'a Field,
    /// The picking tasks.
    pub patches: &'a [Patch],
    /// Pickers, fastest first.
    pub pickers: &'a [Picker],
    /// Runners, fastest first.
    pub runners: &'a [Runner],
    /// Seconds a runner and a picker spend swapping a tray.
    pub handover_s: f64,
    /// Seconds added to a picker's bid for a patch in an aisle it has worked in and left (0:
    /// the paper's bid). See [`crate::Scenario::reentry_penalty_s`].
    pub reentry_penalty_s: f64,
}

/// Allocates every patch with ripe fruit to a picker, and in modes W and P every transport task
/// to a runner, as `strategy` prescribes.
pub fn plan(input: PlanInput<'_>, strategy: Strategy) -> Plan {
    let mut planner = Planner::new(input, strategy);
    let order = task_order(input.patches);
    match strategy.picker_mechanism {
        PickerMechanism::Rr => {
            for (i, &k) in order.iter().enumerate() {
                planner.bid(i % input.pickers.len(), k, Pass::Commit);
            }
        }
        PickerMechanism::Osi => {
            let mut scratch = Vec::new();
            for &k in &order {
                let p = planner.best_picker(k, &mut scratch);
                planner.bid(p, k, Pass::Commit);
            }
        }
        PickerMechanism::Ssi => planner.ssi(&order),
    }
    if strategy.runner_mode == RunnerMode::P {
        planner.schedule_runners_after();
    }
    planner.finish()
}

/// Patches with ripe fruit, most fruit first (ties by index) (§3.3.3).
fn task_order(patches: &[Patch]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..patches.len())
        .filter(|&k| patches[k].ripe() > 0)
        .collect();
    order.sort_by(|&a, &b| patches[b].ripe().cmp(&patches[a].ripe()).then(a.cmp(&b)));
    order
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Pass {
    /// Exact cost with provisional transport tasks, taken back afterwards.
    Evaluate,
    /// The bid won: record it.
    Commit,
}

#[derive(Clone, Copy, Debug)]
struct PickerState {
    end_s: f64,
    cell: crate::grid::Cell,
    held: u32,
    fills: u32,
}

#[derive(Clone, Copy, Debug)]
struct Bid {
    fills: u32,
    /// What the auction compares: when the picker would finish the patch, plus the re-entry
    /// penalty when the patch lies in an aisle the picker has left.
    cost: f64,
}

struct Planner<'a> {
    input: PlanInput<'a>,
    mode: RunnerMode,
    book: RunnerBook<'a>,
    states: Vec<PickerState>,
    tasks: Vec<Vec<usize>>,
    task_times: Vec<Vec<(f64, f64)>>,
    fills: Vec<PlannedFill>,
    provisional: Vec<Award>,
    /// Per picker, the aisle of its last task.
    aisles: Vec<Option<usize>>,
    /// Per picker, per aisle: worked in and left.
    left: Vec<Vec<bool>>,
}

impl<'a> Planner<'a> {
    fn new(input: PlanInput<'a>, strategy: Strategy) -> Self {
        let states = input
            .pickers
            .iter()
            .map(|p| PickerState {
                end_s: 0.0,
                cell: p.start,
                held: 0,
                fills: 0,
            })
            .collect();
        Self {
            input,
            mode: strategy.runner_mode,
            book: RunnerBook::new(
                input.field,
                input.runners,
                strategy.runner_mechanism,
                input.handover_s,
            ),
            states,
            tasks: vec![Vec::new(); input.pickers.len()],
            task_times: vec![Vec::new(); input.pickers.len()],
            fills: Vec::new(),
            provisional: Vec::new(),
            aisles: vec![None; input.pickers.len()],
            left: vec![vec![false; input.field.geometry().rows + 1]; input.pickers.len()],
        }
    }

    /// What picker `p` is charged on top of its finish for patch `k`: the re-entry penalty if
    /// `k` lies in an aisle `p` has left and is not back in. It depends on `p`'s own schedule alone, so it changes
    /// only when `p` wins a task, and lazy SSI stays exact for the cost with it.
    fn penalty_s(&self, p: usize, k: usize) -> f64 {
        match self.input.field.aisle_of(self.input.patches[k].pick_cell) {
            Some(a) if self.left[p][a] && self.aisles[p] != Some(a) => self.input.reentry_penalty_s,
            _ => 0.0,
        }
    }

    /// The bid of picker `p` for patch `k`: the time it would finish all its tasks plus this one
    /// (§3.3.3), plus the re-entry penalty (issue 12; 0 for the paper's bid). Unoccluded fruit is picked first; each time capacity is reached a transport task
    /// is created, and in mode W the picker waits for the runner the transport auction picks.
    fn bid(&mut self, p: usize, k: usize, pass: Pass) -> Bid {
        let input = self.input;
        let picker = &input.pickers[p];
        let patch = &input.patches[k];
        let st = self.states[p];
        let h = input.handover_s;
        let start = st.end_s
            + input.field.proxy_distance_m(st.cell, patch.pick_cell) / picker.speed_m_per_s;
        // Times are start + waits so far + time to pick everything picked so far, not running
        // sums, so that equal bids come out bit-for-bit equal and ties go by task order.
        let (mut fills, mut waited) = (0, 0.0);
        for (picked_u, picked_o, more) in fill_points(picker.capacity_fruit, st.held, patch) {
            fills += 1;
            let full_s = start + waited + picker.picking_time_s(picked_u, picked_o);
            let request = Request {
                picker: p,
                fill: st.fills + fills,
                cell: patch.pick_cell,
                required_s: full_s,
            };
            if pass == Pass::Commit {
                self.fills.push(PlannedFill {
                    picker: p,
                    fill: request.fill,
                    patch: k,
                    required_s: full_s,
                });
            }
            if self.mode == RunnerMode::W {
                let resume_s = match pass {
                    Pass::Evaluate => {
                        let award = self.book.award(request, self.provisional.len());
                        // Only a later fill in this same bid needs to see this one in the runners'
                        // schedules.
                        if more {
                            self.book.insert(&award);
                            self.provisional.push(award);
                        }
                        award.slot.arrive_s + h
                    }
                    Pass::Commit => {
                        let award = self.book.award(request, 0);
                        self.book.commit(&award);
                        award.slot.arrive_s + h
                    }
                };
                waited += resume_s - full_s;
            }
        }
        let t = start + waited + picker.picking_time_s(patch.unoccluded, patch.occluded);
        while let Some(award) = self.provisional.pop() {
            self.book.remove(&award);
        }
        let cost = t + self.penalty_s(p, k);
        if pass == Pass::Commit {
            let aisle = input.field.aisle_of(patch.pick_cell);
            if let Some(last) = self.aisles[p].filter(|&last| Some(last) != aisle) {
                self.left[p][last] = true;
            }
            self.aisles[p] = aisle;
            self.states[p] = PickerState {
                end_s: t,
                cell: patch.pick_cell,
                held: (st.held + patch.ripe()) % picker.capacity_fruit,
                fills: st.fills + fills,
            };
            self.tasks[p].push(k);
            self.task_times[p].push((start, t));
        }
        Bid { fills, cost }
    }

    /// A lower bound of picker `p`'s bid for patch `k`: every wait for a runner taken as just
    /// the handover. It is the exact cost in modes P and E, whose bids include no waits, and in
    /// mode W when no tray fills. The sums are those of [`Planner::bid`], so equal bids come out
    /// equal.
    fn lower_bound(&self, p: usize, k: usize) -> Bid {
        let picker = &self.input.pickers[p];
        let patch = &self.input.patches[k];
        let st = self.states[p];
        let h = self.input.handover_s;
        let start = st.end_s
            + self.input.field.proxy_distance_m(st.cell, patch.pick_cell) / picker.speed_m_per_s;
        let (mut fills, mut waited) = (0, 0.0);
        for (picked_u, picked_o, _) in fill_points(picker.capacity_fruit, st.held, patch) {
            fills += 1;
            if self.mode == RunnerMode::W {
                let full_s = start + waited + picker.picking_time_s(picked_u, picked_o);
                waited += (full_s + h) - full_s;
            }
        }
        let end_s = start + waited + picker.picking_time_s(patch.unoccluded, patch.occluded);
        Bid {
            fills,
            cost: end_s + self.penalty_s(p, k),
        }
    }

    /// The exact cost of `p` for `k`, evaluating provisional transports only when needed.
    fn exact(&mut self, p: usize, k: usize, lower: Bid) -> f64 {
        if self.mode == RunnerMode::W && lower.fills > 0 {
            self.bid(p, k, Pass::Evaluate).cost
        } else {
            lower.cost
        }
    }

    /// OSI: the picker with the cheapest bid for `k` (earlier picker on ties). Bids are
    /// evaluated exactly in order of their lower bound until no remaining bound can win.
    fn best_picker(&mut self, k: usize, scratch: &mut Vec<(f64, usize, Bid)>) -> usize {
        scratch.clear();
        for p in 0..self.input.pickers.len() {
            let lower = self.lower_bound(p, k);
            scratch.push((lower.cost, p, lower));
        }
        scratch.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut best = (f64::INFINITY, usize::MAX);
        for &(bound, p, lower) in scratch.iter() {
            if (bound, p) >= best {
                break;
            }
            let cost = self.exact(p, k, lower);
            if (cost, p) < best {
                best = (cost, p);
            }
        }
        best.1
    }

    /// Mode P: after all picking tasks are allocated, transport tasks are auctioned in order of
    /// the time the runner is required; each delay is pushed into the picker's later tasks and
    /// the required times of its later transport tasks (§3.3.4).
    fn schedule_runners_after(&mut self) {
        let mut by_picker: Vec<Vec<usize>> = vec![Vec::new(); self.input.pickers.len()];
        for (i, f) in self.fills.iter().enumerate() {
            by_picker[f.picker].push(i);
        }
        let mut delay = vec![0.0; self.input.pickers.len()];
        let mut next = vec![0usize; self.input.pickers.len()];
        let mut heap = BinaryHeap::new();
        for (p, list) in by_picker.iter().enumerate() {
            if let Some(&i) = list.first() {
                heap.push(MinFirst(Due {
                    required_s: self.fills[i].required_s,
                    picker: p,
                }));
            }
        }
        while let Some(MinFirst(Due { required_s, picker })) = heap.pop() {
            let i = by_picker[picker][next[picker]];
            let f = &mut self.fills[i];
            f.required_s = required_s;
            let request = Request {
                picker,
                fill: f.fill,
                cell: self.input.patches[f.patch].pick_cell,
                required_s,
            };
            let award = self.book.award(request, 0);
            self.book.commit(&award);
            delay[picker] += award.delay_s;
            next[picker] += 1;
            if let Some(&j) = by_picker[picker].get(next[picker]) {
                heap.push(MinFirst(Due {
                    required_s: self.fills[j].required_s + delay[picker],
                    picker,
                }));
            }
        }
        for (st, d) in self.states.iter_mut().zip(delay) {
            st.end_s += d;
        }
    }

    fn finish(self) -> Plan {
        let planned_end_s = self.states.iter().map(|s| s.end_s).fold(0.0, f64::max);
        let (runner_tasks, runner_arrivals_s) = if self.mode == RunnerMode::E {
            let none = self.input.runners.len();
            (vec![Vec::new(); none], vec![Vec::new(); none])
        } else {
            self.book.into_tasks()
        };
        Plan {
            picker_tasks: self.tasks,
            picker_task_times_s: self.task_times,
            fills: self.fills,
            runner_tasks,
            runner_arrivals_s,
            planned_end_s,
        }
    }
}

/// Where a picker holding `held` fruit fills its tray while picking `patch`, unoccluded fruit
/// first: for each fill, the unoccluded and occluded fruit picked in the patch so far, and
/// whether another fill follows in the patch.
fn fill_points(capacity: u32, held: u32, patch: &Patch) -> impl Iterator<Item = (u32, u32, bool)> {
    let (total_u, total_o) = (patch.unoccluded, patch.occluded);
    let (mut u, mut o, mut held) = (total_u, total_o, held);
    std::iter::from_fn(move || {
        let room = capacity - held;
        if u + o < room {
            return None;
        }
        let take_u = u.min(room);
        u -= take_u;
        o -= room - take_u;
        held = 0;
        Some((total_u - u, total_o - o, u + o >= capacity))
    })
}

/// A picker's next transport task in mode P; the heap pops the earliest, then the earliest picker.
#[derive(Clone, Copy, Debug)]
struct Due {
    required_s: f64,
    picker: usize,
}

impl HeapKey for Due {
    type Key = (TotalF64, usize);

    fn key(&self) -> Self::Key {
        (TotalF64(self.required_s), self.picker)
    }
}

#[cfg(test)]
mod tests;
