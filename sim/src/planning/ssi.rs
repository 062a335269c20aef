//! SSI (§3.3.3), lazily: a picker's bids are bounded before they are evaluated and evaluated
//! only when their bound could win the round, so the auction evaluates few bids and gives the
//! plan that evaluating them all would give.

use std::collections::BinaryHeap;
use std::collections::binary_heap::PeekMut;

use super::{Pass, Planner};
use crate::heap::{HeapKey, MinFirst, TotalF64};
use crate::strategy::RunnerMode;

impl Planner<'_> {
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
    pub(super) fn ssi(&mut self, order: &[usize]) {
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
