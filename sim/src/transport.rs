//! Runner schedules built before execution (modes W and P, §3.3.4): transport bids, insertion
//! into a runner's schedule, and the RR / OSI choice of runner.

use crate::agents::Runner;
use crate::field::Field;
use crate::grid::Cell;
use crate::strategy::RunnerMechanism;

/// A transport task: picker `picker` reaches capacity for the `fill`-th time at `cell` and
/// needs a runner at `required_s`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Request {
    pub picker: usize,
    pub fill: u32,
    pub cell: Cell,
    pub required_s: f64,
}

/// A transport task as (picker, fill).
pub(crate) type RunnerTask = (usize, u32);

/// A transport task placed in a runner's schedule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Slot {
    pub request: Request,
    /// Station the tray goes to (nearest to the pickup by the proxy).
    pub station: usize,
    /// When the runner reaches the picker (it waits there if early).
    pub arrive_s: f64,
    /// When the runner is back at the station.
    pub end_s: f64,
}

/// A runner's bid for a request: where it would go in its schedule and what it costs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Award {
    pub runner: usize,
    pub index: usize,
    pub slot: Slot,
    /// Delay to the picker: lateness plus the handover (§3.3.4).
    pub delay_s: f64,
    /// Walk to the picker, handover, walk to the station.
    pub duration_s: f64,
}

impl Award {
    /// Ordering of bids: least delay to the picker, then shortest duration (§3.3.4), then the
    /// runner earlier in the fastest-first order.
    fn better_than(&self, other: &Award) -> bool {
        (self.delay_s, self.duration_s, self.runner)
            < (other.delay_s, other.duration_s, other.runner)
    }
}

/// All runners' schedules while transport tasks are being allocated.
#[derive(Clone, Debug)]
pub(crate) struct RunnerBook<'a> {
    field: &'a Field,
    handover_s: f64,
    mechanism: RunnerMechanism,
    runners: &'a [Runner],
    slots: Vec<Vec<Slot>>,
    /// Per runner, the arrival times of its slots, in order: searched for the first task after a
    /// request without touching the whole slots.
    arrivals: Vec<Vec<f64>>,
    /// Per runner, `room[i]` is the longest idle gap between consecutive tasks from task `i` on
    /// (−∞ if none), so a bid can skip a packed schedule in one step instead of gap by gap.
    room: Vec<Vec<f64>>,
    cursor: usize,
    /// Bumped on every committed task, so cached picker bids know when waits may have changed.
    pub version: u64,
}

impl<'a> RunnerBook<'a> {
    pub fn new(
        field: &'a Field,
        runners: &'a [Runner],
        mechanism: RunnerMechanism,
        handover_s: f64,
    ) -> Self {
        Self {
            field,
            handover_s,
            mechanism,
            runners,
            slots: vec![Vec::new(); runners.len()],
            arrivals: vec![Vec::new(); runners.len()],
            room: vec![Vec::new(); runners.len()],
            cursor: 0,
            version: 0,
        }
    }

    /// The winning bid for `request`. Under RR the runner is the next in turn; `offset` counts
    /// the provisional tasks of the same picking bid already placed, which take the turns before.
    pub fn award(&self, request: Request, offset: usize) -> Award {
        let station = self.field.nearest_station(request.cell);
        match self.mechanism {
            RunnerMechanism::Rr => self.bid(
                (self.cursor + offset) % self.runners.len(),
                request,
                station,
            ),
            RunnerMechanism::Osi => {
                let mut best = self.bid(0, request, station);
                for r in 1..self.runners.len() {
                    let bid = self.bid(r, request, station);
                    if bid.better_than(&best) {
                        best = bid;
                    }
                }
                best
            }
        }
    }

    /// Runner `r`'s bid, delivering to `station`. Following §3.3.4 only the part of the schedule
    /// whose tasks start after the request can take it; each gap there is tried, and a gap fits
    /// when the task can be done without making the next scheduled task later. Appending always
    /// fits.
    fn bid(&self, r: usize, request: Request, station: usize) -> Award {
        let runner = &self.runners[r];
        let slots = &self.slots[r];
        let v = runner.speed_m_per_s;
        let back_s = self.field.station_distance_m(station, request.cell) / v;
        let first = self.arrivals[r].partition_point(|&a| a <= request.required_s);
        let mut best: Option<Award> = None;
        // From any station the walk to the pickup is at least the walk back to the nearest one,
        // so a gap shorter than this cannot fit the task whatever the distances.
        let least_s = self.handover_s + 2.0 * back_s;
        let room = &self.room[r];
        let mut index = first;
        while index <= slots.len() {
            if index > 0 && index < slots.len() {
                if room[index] < least_s {
                    index = slots.len();
                    continue;
                }
                if slots[index].arrive_s - slots[index - 1].end_s < least_s {
                    index += 1;
                    continue;
                }
            }
            let (free_s, to_m) = match index.checked_sub(1) {
                Some(prev) => (
                    slots[prev].end_s,
                    self.field
                        .station_distance_m(slots[prev].station, request.cell),
                ),
                None => (0.0, self.field.proxy_distance_m(runner.start, request.cell)),
            };
            let to_s = to_m / v;
            let arrive_s = request.required_s.max(free_s + to_s);
            let end_s = arrive_s + self.handover_s + back_s;
            if let Some(next) = slots.get(index) {
                let onward = self.field.station_distance_m(station, next.request.cell) / v;
                if end_s + onward > next.arrive_s {
                    index += 1;
                    continue;
                }
            }
            let bid = Award {
                runner: r,
                index,
                slot: Slot {
                    request,
                    station,
                    arrive_s,
                    end_s,
                },
                delay_s: arrive_s - request.required_s + self.handover_s,
                duration_s: to_s + self.handover_s + back_s,
            };
            if best.as_ref().is_none_or(|b| bid.better_than(b)) {
                best = Some(bid);
            }
            // Once late, later gaps start later still (the proxy obeys the triangle inequality),
            // so they cannot arrive earlier; only on-time gaps may still win on duration.
            if arrive_s > request.required_s {
                break;
            }
            index += 1;
        }
        best.expect("appending to a schedule always fits")
    }

    /// Places an award in its runner's schedule (provisionally or for good).
    pub fn insert(&mut self, award: &Award) {
        self.slots[award.runner].insert(award.index, award.slot);
        self.arrivals[award.runner].insert(award.index, award.slot.arrive_s);
        self.refresh_room(award.runner);
    }

    /// Takes back a provisional award; awards must be removed in reverse order of insertion.
    pub fn remove(&mut self, award: &Award) {
        self.slots[award.runner].remove(award.index);
        self.arrivals[award.runner].remove(award.index);
        self.refresh_room(award.runner);
    }

    fn refresh_room(&mut self, r: usize) {
        let slots = &self.slots[r];
        let room = &mut self.room[r];
        room.clear();
        room.resize(slots.len(), f64::NEG_INFINITY);
        for i in (1..slots.len()).rev() {
            let gap = slots[i].arrive_s - slots[i - 1].end_s;
            room[i] = if i + 1 < slots.len() {
                gap.max(room[i + 1])
            } else {
                gap
            };
        }
    }

    /// Makes an award real: inserts it, moves the round-robin turn on, bumps the version.
    pub fn commit(&mut self, award: &Award) {
        self.insert(award);
        self.cursor = (self.cursor + 1) % self.runners.len();
        self.version += 1;
    }

    /// Each runner's tasks in schedule order, as (picker, fill), and beside them when the
    /// runner is planned to reach the picker.
    pub fn into_tasks(self) -> (Vec<Vec<RunnerTask>>, Vec<Vec<f64>>) {
        let tasks = self
            .slots
            .iter()
            .map(|s| {
                s.iter()
                    .map(|slot| (slot.request.picker, slot.request.fill))
                    .collect()
            })
            .collect();
        let arrivals = self
            .slots
            .iter()
            .map(|s| s.iter().map(|slot| slot.arrive_s).collect())
            .collect();
        (tasks, arrivals)
    }
}
