//! Allocation of picking tasks by RR, OSI or SSI (§3.3.2, §3.3.3), with the provisional
//! transport tasks of each bid and, in modes W and P, the runners' schedules (§3.3.4).

use std::collections::BinaryHeap;
use std::collections::binary_heap::PeekMut;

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

    /// SSI: each round the cheapest bid of any picker on any remaining task wins (ties: task
    /// order, then picker order).
    ///
    /// Lazy evaluation at two levels: each picker keeps its bids in a queue keyed by a lower
    /// bound, and a global queue holds each picker's cheapest key. A bid that waits for runners
    /// in mode W is evaluated exactly only when its key is the cheapest of all, and again when it
    /// comes back to the top after the runners' schedules changed. Assigning a task only ever
    /// makes the other bids dearer (runners get busier, and a picker's own bids change only when
    /// it wins, when its queue is rebuilt), so an old exact cost is a lower bound, and the top
    /// key once exact is the round's true minimum. Evaluating one bid at a time across all
    /// pickers, rather than a picker's queue until its own top is exact, evaluates only bids
    /// whose bound is below the round's winner. Under W-RR that is not strictly so — the
    /// round-robin turn moves on to another runner, which may be less busy — and this lazy SSI
    /// is then an approximation of SSI.
    ///
    /// A picker's queue does not bound every task each time the picker wins one: the tasks
    /// wait in groups (stretches of an aisle, [`TaskGroups`]) behind a bound of all their bids
    /// (the picker's finish, the walk to the stretch and each task's picking and handovers),
    /// and a task's bid is bounded and queued only once its group's bound is no dearer than
    /// the queue's top ([`Planner::settle`]). The queue's top is then the top a queue of every
    /// bid would have, so the auction runs the same evaluations and gives the same plan.
    fn ssi(&mut self, order: &[usize]) {
        let groups = TaskGroups::new(self, order);
        let mut taken = vec![false; order.len()];
        let mut left = order.len();
        let mut queues: Vec<LazyQueue> = (0..self.input.pickers.len())
            .map(|p| {
                let mut queue = LazyQueue::default();
                self.rebuild(p, order, &groups, &taken, &mut queue);
                queue
            })
            .collect();
        // One entry per picker with tasks left, the key of its queue's top; both heaps are
        // updated in place (a re-evaluated bid is usually still near the top, so sifting it
        // down is cheaper than a pop and a push), and the keys are total orders, so the order
        // of winners does not depend on the heaps' layout.
        let mut heap: BinaryHeap<MinFirst<Entry>> = queues
            .iter()
            .enumerate()
            .filter_map(|(p, queue)| queue.heap.peek().map(|c| MinFirst(Entry::top(&c.0, p))))
            .collect();
        while let Some(mut entry) = heap.peek_mut() {
            let p = entry.0.picker;
            let queue = &mut queues[p];
            let Some(mut top) = queue.heap.peek_mut() else {
                PeekMut::pop(entry);
                continue;
            };
            let c = top.0;
            if taken[c.rank] {
                // Another picker won it.
                PeekMut::pop(top);
            } else if c.version == EXACT || c.version == self.book.version {
                drop(top);
                self.bid(p, order[c.rank], Pass::Commit);
                taken[c.rank] = true;
                left -= 1;
                if left == 0 {
                    break;
                }
                self.rebuild(p, order, &groups, &taken, queue);
            } else {
                *top = MinFirst(Candidate {
                    cost: self.bid(p, order[c.rank], Pass::Evaluate).cost,
                    rank: c.rank,
                    version: self.book.version,
                });
                drop(top);
            }
            self.settle(p, order, &groups, &taken, queue);
            match queue.heap.peek() {
                Some(c) => *entry = MinFirst(Entry::top(&c.0, p)),
                None => {
                    PeekMut::pop(entry);
                }
            }
        }
    }

    /// Picker `p`'s queue from scratch after it won a task (its bids all changed): no bid
    /// evaluated yet, each group of tasks waiting behind a lower bound of all its bids, and
    /// then as many bids as make the top the cheapest of all ([`Planner::settle`]).
    fn rebuild(
        &self,
        p: usize,
        order: &[usize],
        groups: &TaskGroups,
        taken: &[bool],
        queue: &mut LazyQueue,
    ) {
        queue.heap.clear();
        let mut fronts = std::mem::take(&mut queue.fronts).into_vec();
        fronts.clear();
        queue.next.clear();
        queue
            .next
            .extend_from_slice(&groups.starts[..groups.shape.len()]);
        let st = self.states[p];
        let speed = self.input.pickers[p].speed_m_per_s;
        let sorted = &groups.sorted[p];
        for (g, &(aisle, x0, x1)) in groups.shape.iter().enumerate() {
            let (mut i, end) = (groups.starts[g], groups.starts[g + 1]);
            while i < end && taken[sorted[i].1 as usize] {
                i += 1;
            }
            queue.next[g] = i;
            if i == end {
                continue;
            }
            let near_s = match aisle {
                Some(a) if speed > 0.0 => {
                    self.input.field.proxy_lower_bound_m(st.cell, a, x0, x1) / speed
                }
                Some(_) => f64::NEG_INFINITY,
                None => 0.0,
            };
            let from_s = st.end_s + near_s;
            fronts.push(MinFirst(Front {
                from_s,
                key: slack(from_s + sorted[i].0),
                group: g,
            }));
        }
        queue.fronts = BinaryHeap::from(fronts);
        self.settle(p, order, groups, taken, queue);
    }

    /// Moves bids from picker `p`'s waiting groups into its queue until no waiting bid could
    /// be cheaper than the queue's top: the top is then what a queue of all the bids would
    /// have on top (its key is below every waiting bound, and the bound is below the bid).
    fn settle(
        &self,
        p: usize,
        order: &[usize],
        groups: &TaskGroups,
        taken: &[bool],
        queue: &mut LazyQueue,
    ) {
        let sorted = &groups.sorted[p];
        while let Some(mut front) = queue.fronts.peek_mut() {
            if queue
                .heap
                .peek()
                .is_some_and(|top| front.0.key > top.0.cost)
            {
                break;
            }
            let g = front.0.group;
            let rank = sorted[queue.next[g]].1 as usize;
            let lower = self.lower_bound(p, order[rank]);
            let waits = self.mode == RunnerMode::W && lower.fills > 0;
            queue.heap.push(MinFirst(Candidate {
                cost: lower.cost,
                rank,
                version: if waits { STALE } else { EXACT },
            }));
            let (mut i, end) = (queue.next[g] + 1, groups.starts[g + 1]);
            while i < end && taken[sorted[i].1 as usize] {
                i += 1;
            }
            queue.next[g] = i;
            if i == end {
                PeekMut::pop(front);
            } else {
                front.0.key = slack(front.0.from_s + sorted[i].0);
            }
        }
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

/// Tasks grouped by where they lie (a stretch of an aisle), so that a picker's SSI queue need
/// not bound every task each time it wins: a group's bids are at least the picker's finish,
/// the walk to the nearest cell of the stretch and each task's own picking (and handovers).
struct TaskGroups {
    /// Per group: its aisle (`None`: not in an aisle, bounded by no walk) and the least and
    /// greatest x of its tasks' pick cells.
    shape: Vec<(Option<usize>, i32, i32)>,
    /// Group `g` is `starts[g]..starts[g + 1]` of every picker's `sorted`.
    starts: Vec<usize>,
    /// Per picker, each group's tasks as (bound without the walk, rank), cheapest first.
    sorted: Vec<Vec<(f64, u32)>>,
}

/// How much of an aisle one [`TaskGroups`] group spans, metres.
const GROUP_STRETCH_M: f64 = 20.0;

impl TaskGroups {
    fn new(planner: &Planner<'_>, order: &[usize]) -> Self {
        let input = planner.input;
        let field = input.field;
        let stretch = ((GROUP_STRETCH_M / field.cell_m()).ceil() as i32).max(1);
        let mut keyed: Vec<(Option<usize>, i32, u32)> = order
            .iter()
            .enumerate()
            .map(|(rank, &k)| {
                let cell = input.patches[k].pick_cell;
                match field.aisle_of(cell) {
                    Some(a) => (Some(a), cell.x.div_euclid(stretch), rank as u32),
                    None => (None, 0, rank as u32),
                }
            })
            .collect();
        keyed.sort_unstable();
        let (mut shape, mut starts) = (Vec::new(), Vec::new());
        let mut i = 0;
        while i < keyed.len() {
            let (aisle, bucket, _) = keyed[i];
            let mut j = i;
            let (mut x0, mut x1) = (i32::MAX, i32::MIN);
            while j < keyed.len() && (keyed[j].0, keyed[j].1) == (aisle, bucket) {
                let x = input.patches[order[keyed[j].2 as usize]].pick_cell.x;
                (x0, x1) = (x0.min(x), x1.max(x));
                j += 1;
            }
            shape.push((aisle, x0, x1));
            starts.push(i);
            i = j;
        }
        starts.push(keyed.len());
        let waits = planner.mode == RunnerMode::W;
        // The bound adds no re-entry penalty and only the handovers every fill takes: with a
        // negative one (a caller's own input; scenarios refuse them) nothing is bounded.
        let bounded = input.handover_s >= 0.0 && input.reentry_penalty_s >= 0.0;
        let sorted = input
            .pickers
            .iter()
            .map(|picker| {
                let mut all: Vec<(f64, u32)> = keyed
                    .iter()
                    .map(|&(_, _, rank)| {
                        let patch = &input.patches[order[rank as usize]];
                        let mut base = picker.picking_time_s(patch.unoccluded, patch.occluded);
                        if waits {
                            base +=
                                f64::from(patch.ripe() / picker.capacity_fruit) * input.handover_s;
                        }
                        (if bounded { base } else { f64::NEG_INFINITY }, rank)
                    })
                    .collect();
                for g in 0..shape.len() {
                    all[starts[g]..starts[g + 1]]
                        .sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                }
                all
            })
            .collect();
        Self {
            shape,
            starts,
            sorted,
        }
    }
}

/// A little below `s`: the bounds are sums in another order than the bids', so they are
/// lowered by far more than any rounding before they are compared.
fn slack(s: f64) -> f64 {
    s - 1e-9 * (1.0 + s.abs())
}

/// A picker's SSI queue: the bids taken in, keyed by their lower bound or exact cost, and
/// the groups of tasks still waiting behind a bound of all their bids.
#[derive(Default)]
struct LazyQueue {
    heap: BinaryHeap<MinFirst<Candidate>>,
    fronts: BinaryHeap<MinFirst<Front>>,
    /// Per group, the first of its tasks (in the picker's `sorted`) not yet taken in.
    next: Vec<usize>,
}

/// A group of tasks waiting outside a picker's queue: `key` bounds all of its bids from below,
/// `from_s` is the picker's finish plus the walk to the group.
#[derive(Clone, Copy, Debug)]
struct Front {
    from_s: f64,
    key: f64,
    group: usize,
}

impl HeapKey for Front {
    type Key = (TotalF64, usize);

    fn key(&self) -> Self::Key {
        (TotalF64(self.key), self.group)
    }
}

/// The key of a picker's cheapest SSI bid in the global queue; the heap pops the cheapest,
/// then the earliest task, then the earliest picker.
#[derive(Clone, Copy, Debug)]
struct Entry {
    cost: f64,
    rank: usize,
    picker: usize,
}

impl Entry {
    fn top(c: &Candidate, picker: usize) -> Self {
        Self {
            cost: c.cost,
            rank: c.rank,
            picker,
        }
    }
}

impl HeapKey for Entry {
    type Key = (TotalF64, usize, usize);

    fn key(&self) -> Self::Key {
        (TotalF64(self.cost), self.rank, self.picker)
    }
}

/// Version marks of a [`Candidate`]: its cost is exact for good (no wait for runners), or
/// only a lower bound not yet evaluated against any runner schedule.
const EXACT: u64 = u64::MAX;
const STALE: u64 = u64::MAX - 1;

/// One of a picker's SSI bids: its cost (exact, or a lower bound), task rank, and the runner
/// schedule version its cost was computed at.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    cost: f64,
    rank: usize,
    version: u64,
}

impl HeapKey for Candidate {
    type Key = (TotalF64, usize);

    fn key(&self) -> Self::Key {
        (TotalF64(self.cost), self.rank)
    }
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
mod tests {
    use super::*;
    use crate::{Point, RunnerMechanism, Scenario, Simulator};

    /// SSI by exhaustion: every round, every remaining (picker, task) bid evaluated exactly
    /// against the runners' schedules of that round, the cheapest winning (ties: task order,
    /// then picker order).
    fn exhaustive_ssi(input: PlanInput<'_>, strategy: Strategy) -> Vec<Vec<usize>> {
        let mut planner = Planner::new(input, strategy);
        let order = task_order(input.patches);
        let mut taken = vec![false; order.len()];
        for _ in 0..order.len() {
            let mut best = (f64::INFINITY, usize::MAX, usize::MAX);
            for (rank, &k) in order.iter().enumerate() {
                if taken[rank] {
                    continue;
                }
                for p in 0..input.pickers.len() {
                    let cost = planner.bid(p, k, Pass::Evaluate).cost;
                    if (cost, rank, p) < best {
                        best = (cost, rank, p);
                    }
                }
            }
            planner.bid(best.2, order[best.1], Pass::Commit);
            taken[best.1] = true;
        }
        planner.tasks
    }

    #[test]
    fn lazy_ssi_whilst_scheduling_osi_runners_agrees_with_exhaustive_ssi() {
        let sim = Simulator::new(Scenario::small_field()).unwrap();
        let strategy = Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi);
        for runners in 1..=5 {
            for seed in 1..=3 {
                let day = sim.day(runners, seed).unwrap();
                let input = PlanInput {
                    field: sim.field(),
                    patches: &day.patches,
                    pickers: &day.pickers,
                    runners: &day.runners,
                    handover_s: sim.scenario().handover_s,
                    reentry_penalty_s: sim.scenario().reentry_penalty_s,
                };
                assert_eq!(
                    plan(input, strategy).picker_tasks,
                    exhaustive_ssi(input, strategy),
                    "{runners} runners, seed {seed}"
                );
            }
        }
    }

    #[test]
    fn lazy_ssi_agrees_with_exhaustive_ssi_with_two_stations_and_mixed_walking_speeds() {
        // Both row ends have a station, runners walk at different speeds and trays are small,
        // so idle gaps in the runners' schedules and bids with two fills come into play; SSI
        // without waits (modes P and E) takes its tasks from the same lazy queues.
        let mut scenario = Scenario::small_field();
        scenario.field.stations = vec![Point::new(-1.5, 6.0), Point::new(26.5, 3.0)];
        scenario.capacity = crate::Capacity::Fruit(14);
        for (i, worker) in scenario.workers.iter_mut().enumerate() {
            worker.speed_m_per_s = [0.7, 1.3, 1.0, 1.6, 0.9, 1.2, 0.8][i];
        }
        let sim = Simulator::new(scenario).unwrap();
        let strategies = [
            Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi),
            Strategy::new(PickerMechanism::Ssi, RunnerMode::P, RunnerMechanism::Osi),
            Strategy::new(PickerMechanism::Ssi, RunnerMode::E, RunnerMechanism::Rr),
        ];
        for strategy in strategies {
            for runners in 1..=4 {
                for seed in 1..=2 {
                    let day = sim.day(runners, seed).unwrap();
                    let input = PlanInput {
                        field: sim.field(),
                        patches: &day.patches,
                        pickers: &day.pickers,
                        runners: &day.runners,
                        handover_s: sim.scenario().handover_s,
                        reentry_penalty_s: sim.scenario().reentry_penalty_s,
                    };
                    assert_eq!(
                        plan(input, strategy).picker_tasks,
                        exhaustive_ssi(input, strategy),
                        "{strategy}, {runners} runners, seed {seed}"
                    );
                }
            }
        }
    }

    #[test]
    fn planned_tasks_run_forward_in_time_and_the_last_picking_task_ends_the_day() {
        let sim = Simulator::new(Scenario::small_field()).unwrap();
        let strategy = Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi);
        let day = sim.day(2, 7).unwrap();
        let plan = sim.plan(&day, strategy);
        assert_eq!(plan.picker_task_times_s.len(), plan.picker_tasks.len());
        let mut latest: f64 = 0.0;
        for (tasks, times) in plan.picker_tasks.iter().zip(&plan.picker_task_times_s) {
            assert_eq!(tasks.len(), times.len());
            let mut previous_end = 0.0;
            for &(start, end) in times {
                assert!(
                    start >= previous_end && end > start,
                    "{start}..{end} after {previous_end}"
                );
                previous_end = end;
            }
            latest = latest.max(previous_end);
        }
        assert_eq!(latest, plan.planned_end_s);
        for (tasks, arrivals) in plan.runner_tasks.iter().zip(&plan.runner_arrivals_s) {
            assert_eq!(tasks.len(), arrivals.len());
            for (&(picker, fill), &arrive_s) in tasks.iter().zip(arrivals) {
                let planned = plan
                    .fills
                    .iter()
                    .find(|f| f.picker == picker && f.fill == fill);
                // A runner may arrive early and wait, but the tray exists.
                assert!(planned.is_some() && arrive_s >= 0.0);
            }
            for pair in arrivals.windows(2) {
                assert!(
                    pair[0] <= pair[1],
                    "a runner's schedule runs forward: {pair:?}"
                );
            }
        }
    }
}
