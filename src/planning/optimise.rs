//! `opt`, "RR3, optimised": RR3's teams improved by a search that closes the gap to the
//! lower bound (issue 13; the paper stops at RR3, §3.2.2).
//!
//! The objective is the paper's first metric, the execution time (the longest team ept,
//! §4.2), then the max − min ept. The search keeps two rules of the paper's methods: it never
//! places more workers on a fruit they have no data for than RR3 did (§3.2.1.2, §5.1.3), and it
//! never empties a team. (On a tiny day RR3 can leave a team empty, which never finishes; each
//! such team allows one more worker new to its fruit, so that it can be staffed.)
//!
//! Two stages, both deterministic for a given day:
//! 1. A descent from RR3's teams. Each step looks at the moves of one worker into or out of the
//!    longest and the shortest team, and, when no move helps, at the swaps of one of their
//!    workers with a worker of another team; it makes the change that lowers (longest ept,
//!    max − min ept) the most, compared in that order. It ends when no such change helps.
//! 2. On a small day (teams^workers at most [`EXHAUSTIVE_LIMIT`]) a branch and bound over
//!    every allocation, started from the descent's plan, proves the optimum or finds it.
//!
//! The time budget only cuts the search short: the result is the best plan found so far and
//! [`SearchOutcome::stopped_early`] says so. Without the cut the result does not depend on time.

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use super::roster::{PerFruit, Roster};
use super::smoothing::gap;

/// The time budget when none is given: what the plan page can wait for.
pub const DEFAULT_BUDGET: Duration = Duration::from_millis(200);

/// The largest number of allocations (teams^workers) searched exhaustively: 3^13 (1.6 M),
/// which the branch and bound prunes to well under a second even unoptimised; 13 workers in
/// three teams, or 20 in two.
pub const EXHAUSTIVE_LIMIT: u64 = 1_594_323;

/// What the search did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SearchOutcome {
    /// Moves and swaps the descent made from RR3's teams.
    pub changes: usize,
    /// Every allocation was searched: none is better than this one.
    pub proved_optimal: bool,
    /// The time budget ended the search before it finished; another run may find a better plan.
    pub stopped_early: bool,
}

/// A plan's objective: lower is better, the longest ept first.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Key {
    /// The longest team ept (the execution time), in seconds.
    pub longest_s: f64,
    /// The longest minus the shortest team ept, in seconds.
    pub spread_s: f64,
}

impl Key {
    fn of(epts: &[f64]) -> Key {
        let longest = epts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let shortest = epts.iter().copied().fold(f64::INFINITY, f64::min);
        Key {
            longest_s: longest,
            spread_s: gap(longest, shortest),
        }
    }

    /// Whether `self` is better than `other` by more than rounding: sums of speeds added in
    /// another order differ in their last bits, and such a difference is no improvement (it
    /// would also let the search cycle).
    pub fn better_than(&self, other: &Key) -> bool {
        let tolerance = if other.longest_s.is_finite() {
            1e-9 * other.longest_s.abs().max(1.0)
        } else {
            0.0
        };
        if self.longest_s < other.longest_s - tolerance {
            return true;
        }
        if self.longest_s > other.longest_s + tolerance
            || (self.longest_s.is_infinite() && other.longest_s.is_infinite())
        {
            return false;
        }
        self.spread_s < other.spread_s - tolerance
    }
}

/// Improves `members` (RR3's teams) in place; `unskilled_limit` is the most workers the plan
/// may have on a team whose fruits they have no data for (RR3's count).
pub(super) fn optimise(
    roster: &Roster,
    members: &mut [Vec<usize>],
    unskilled_limit: usize,
    budget: Duration,
) -> SearchOutcome {
    let mut clock = Clock::new(budget);
    let mut search = Descent::new(roster, members, unskilled_limit);
    let mut outcome = SearchOutcome {
        changes: 0,
        proved_optimal: false,
        stopped_early: false,
    };
    loop {
        if clock.out_of_time() {
            outcome.stopped_early = true;
            break;
        }
        match search.best_change() {
            Some(change) => {
                search.apply(change);
                outcome.changes += 1;
            }
            None => break,
        }
    }
    search.write(members);
    let teams = roster.teams.len() as u32;
    let small = (teams as u64).checked_pow(roster.workers.len() as u32);
    if !outcome.stopped_early && small.is_some_and(|n| n <= EXHAUSTIVE_LIMIT) {
        let mut exhaustive = Exhaustive::new(roster, members, unskilled_limit, &mut clock);
        let finished = exhaustive.run();
        exhaustive.write(members);
        outcome.proved_optimal = finished;
        outcome.stopped_early = !finished;
    }
    outcome
}

/// The budget, checked cheaply.
struct Clock {
    start: Instant,
    budget: Duration,
}

impl Clock {
    fn new(budget: Duration) -> Clock {
        Clock {
            start: Instant::now(),
            budget,
        }
    }

    fn out_of_time(&self) -> bool {
        self.start.elapsed() >= self.budget
    }
}

/// One change of the descent.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Change {
    /// A worker to another team.
    Move { worker: usize, to: usize },
    /// Two workers of different teams trade places.
    Swap { one: usize, other: usize },
}

/// The descent's state: who is where, and each team's speed sums and ept.
struct Descent<'r, 'a> {
    roster: &'r Roster<'a>,
    team_of: Vec<usize>,
    members: Vec<Vec<usize>>,
    sums: Vec<PerFruit<f64>>,
    epts: Vec<f64>,
    /// `skilled[worker * teams + team]`: a known speed at every fruit of the team.
    skilled: Vec<bool>,
    unskilled: usize,
    unskilled_limit: usize,
}

impl<'r, 'a> Descent<'r, 'a> {
    fn new(roster: &'r Roster<'a>, members: &[Vec<usize>], unskilled_limit: usize) -> Self {
        let teams = members.len();
        let workers = roster.workers.len();
        let mut team_of = vec![0; workers];
        for (team, m) in members.iter().enumerate() {
            for &w in m {
                team_of[w] = team;
            }
        }
        let skilled: Vec<bool> = (0..workers)
            .flat_map(|w| (0..teams).map(move |t| (w, t)))
            .map(|(w, t)| roster.skilled(w, t))
            .collect();
        let unskilled = (0..workers)
            .filter(|&w| !skilled[w * teams + team_of[w]])
            .count();
        let sums: Vec<PerFruit<f64>> = members.iter().map(|m| roster.speed_sums(m)).collect();
        let epts = (0..teams).map(|t| roster.ept_s(t, &sums[t])).collect();
        Descent {
            roster,
            team_of,
            members: members.to_vec(),
            sums,
            epts,
            skilled,
            unskilled,
            unskilled_limit,
        }
    }

    fn teams(&self) -> usize {
        self.members.len()
    }

    fn is_skilled(&self, worker: usize, team: usize) -> usize {
        usize::from(self.skilled[worker * self.teams() + team])
    }

    /// Team `team`'s sums with `out` leaving and `inn` joining.
    fn sums_with(&self, team: usize, out: Option<usize>, inn: Option<usize>) -> PerFruit<f64> {
        let mut sums = self.sums[team];
        for fruit in self.roster.team_fruits(team) {
            let i = fruit.index();
            if let Some(w) = out {
                sums[i] -= self.roster.speed(w, *fruit);
            }
            if let Some(w) = inn {
                sums[i] += self.roster.speed(w, *fruit);
            }
        }
        sums
    }

    /// The change that improves the plan's key the most, if any.
    fn best_change(&self) -> Option<Change> {
        let teams = self.teams();
        let mut order: Vec<usize> = (0..teams).collect();
        order.sort_by(|&a, &b| self.epts[b].total_cmp(&self.epts[a]).then(a.cmp(&b)));
        let others = Others::new(&order, &self.epts);
        let current = Key::of(&self.epts);
        let mut focus = vec![order[0]];
        if order[teams - 1] != order[0] {
            focus.push(order[teams - 1]);
        }
        let mut best: Option<(Key, Change)> = None;
        let consider = |best: &mut Option<(Key, Change)>, key: Key, change: Change| {
            let reference = best.as_ref().map_or(&current, |(k, _)| k);
            if key.better_than(reference) {
                *best = Some((key, change));
            }
        };
        for &team in &focus {
            for worker in 0..self.team_of.len() {
                let from = self.team_of[worker];
                if from == team {
                    for to in (0..teams).filter(|&to| to != team) {
                        if let Some(key) = self.move_key(worker, to, &others) {
                            consider(&mut best, key, Change::Move { worker, to });
                        }
                    }
                } else if let Some(key) = self.move_key(worker, team, &others) {
                    consider(&mut best, key, Change::Move { worker, to: team });
                }
            }
        }
        if best.is_some() {
            return best.map(|(_, change)| change);
        }
        for &team in &focus {
            for &one in &self.members[team] {
                for other in 0..self.team_of.len() {
                    if self.team_of[other] == team {
                        continue;
                    }
                    if let Some(key) = self.swap_key(one, other, &others) {
                        consider(&mut best, key, Change::Swap { one, other });
                    }
                }
            }
        }
        best.map(|(_, change)| change)
    }

    /// The key after moving `worker` to `to`, if the move is allowed.
    fn move_key(&self, worker: usize, to: usize, others: &Others) -> Option<Key> {
        let from = self.team_of[worker];
        if self.members[from].len() <= 1 {
            return None;
        }
        if self.unskilled_after(worker, from, to) > self.unskilled_limit {
            return None;
        }
        let from_ept = self
            .roster
            .ept_s(from, &self.sums_with(from, Some(worker), None));
        let to_ept = self
            .roster
            .ept_s(to, &self.sums_with(to, None, Some(worker)));
        Some(others.key(from, to, from_ept, to_ept))
    }

    /// The unskilled count after `worker` goes from `from` to `to`.
    fn unskilled_after(&self, worker: usize, from: usize, to: usize) -> usize {
        self.unskilled + self.is_skilled(worker, from) - self.is_skilled(worker, to)
    }

    /// The key after swapping `one` and `other`, if the swap is allowed.
    fn swap_key(&self, one: usize, other: usize, others: &Others) -> Option<Key> {
        let (a, b) = (self.team_of[one], self.team_of[other]);
        let unskilled = self.unskilled + self.is_skilled(one, a) + self.is_skilled(other, b)
            - self.is_skilled(one, b)
            - self.is_skilled(other, a);
        if unskilled > self.unskilled_limit {
            return None;
        }
        let a_ept = self
            .roster
            .ept_s(a, &self.sums_with(a, Some(one), Some(other)));
        let b_ept = self
            .roster
            .ept_s(b, &self.sums_with(b, Some(other), Some(one)));
        Some(others.key(a, b, a_ept, b_ept))
    }

    fn apply(&mut self, change: Change) {
        match change {
            Change::Move { worker, to } => self.relocate(worker, to),
            Change::Swap { one, other } => {
                let (a, b) = (self.team_of[one], self.team_of[other]);
                self.relocate(one, b);
                self.relocate(other, a);
            }
        }
    }

    fn relocate(&mut self, worker: usize, to: usize) {
        let from = self.team_of[worker];
        self.unskilled = self.unskilled_after(worker, from, to);
        self.members[from].retain(|&w| w != worker);
        self.members[to].push(worker);
        self.team_of[worker] = to;
        // Sums are recomputed rather than updated, so that rounding does not accumulate.
        for team in [from, to] {
            self.sums[team] = self.roster.speed_sums(&self.members[team]);
            self.epts[team] = self.roster.ept_s(team, &self.sums[team]);
        }
    }

    fn write(&self, members: &mut [Vec<usize>]) {
        for (slot, m) in members.iter_mut().zip(&self.members) {
            slot.clone_from(m);
            slot.sort_unstable();
        }
    }
}

/// The longest and shortest epts of the teams a change does not touch, from the three
/// longest and three shortest teams.
struct Others {
    longest: Vec<(usize, f64)>,
    shortest: Vec<(usize, f64)>,
}

impl Others {
    /// `order`: the teams, longest ept first.
    fn new(order: &[usize], epts: &[f64]) -> Others {
        let pick = |teams: &mut dyn Iterator<Item = &usize>| -> Vec<(usize, f64)> {
            teams.take(3).map(|&t| (t, epts[t])).collect()
        };
        Others {
            longest: pick(&mut order.iter()),
            shortest: pick(&mut order.iter().rev()),
        }
    }

    /// The plan's key when teams `a` and `b` get the epts `a_ept` and `b_ept`.
    fn key(&self, a: usize, b: usize, a_ept: f64, b_ept: f64) -> Key {
        let untouched = |list: &[(usize, f64)], none: f64| {
            list.iter()
                .find(|(t, _)| *t != a && *t != b)
                .map_or(none, |&(_, ept)| ept)
        };
        let longest = a_ept
            .max(b_ept)
            .max(untouched(&self.longest, f64::NEG_INFINITY));
        let shortest = a_ept
            .min(b_ept)
            .min(untouched(&self.shortest, f64::INFINITY));
        Key {
            longest_s: longest,
            spread_s: gap(longest, shortest),
        }
    }
}

/// A branch and bound over every allocation of a small day.
struct Exhaustive<'r, 'a, 'c> {
    roster: &'r Roster<'a>,
    clock: &'c mut Clock,
    /// Workers in the order they are placed: the fastest first, so the bound bites early.
    order: Vec<usize>,
    /// `remaining[i]`: the summed speeds of `order[i..]`.
    remaining: Vec<PerFruit<f64>>,
    /// `skilled[worker][team]`.
    skilled: Vec<Vec<bool>>,
    unskilled_limit: usize,
    /// The team of each of `order`, as placed so far.
    placing: Vec<usize>,
    best: Key,
    best_placing: Option<Vec<usize>>,
    nodes: u64,
    out_of_time: bool,
}

impl<'r, 'a, 'c> Exhaustive<'r, 'a, 'c> {
    fn new(
        roster: &'r Roster<'a>,
        members: &[Vec<usize>],
        unskilled_limit: usize,
        clock: &'c mut Clock,
    ) -> Self {
        let workers = roster.workers.len();
        let teams = members.len();
        let fastest = |w: usize| {
            roster
                .fruits
                .iter()
                .map(|&f| roster.speed(w, f))
                .fold(0.0, f64::max)
        };
        let mut order: Vec<usize> = (0..workers).collect();
        order.sort_by(|&a, &b| fastest(b).total_cmp(&fastest(a)).then(a.cmp(&b)));
        let mut remaining = vec![[0.0; 4]; workers + 1];
        for i in (0..workers).rev() {
            remaining[i] = remaining[i + 1];
            for fruit in &roster.fruits {
                remaining[i][fruit.index()] += roster.speed(order[i], *fruit);
            }
        }
        let epts: Vec<f64> = members
            .iter()
            .enumerate()
            .map(|(t, m)| roster.ept_s(t, &roster.speed_sums(m)))
            .collect();
        Exhaustive {
            roster,
            clock,
            skilled: (0..workers)
                .map(|w| (0..teams).map(|t| roster.skilled(w, t)).collect())
                .collect(),
            order,
            remaining,
            unskilled_limit,
            placing: Vec::with_capacity(workers),
            best: Key::of(&epts),
            best_placing: None,
            nodes: 0,
            out_of_time: false,
        }
    }

    /// Searches; false when the budget ran out first.
    fn run(&mut self) -> bool {
        let teams = self.roster.teams.len();
        let sums = vec![[0.0; 4]; teams];
        let sizes = vec![0; teams];
        self.branch(&sums, &sizes, 0);
        !self.out_of_time
    }

    fn branch(&mut self, sums: &[PerFruit<f64>], sizes: &[usize], unskilled: usize) {
        self.nodes += 1;
        if self.nodes.is_multiple_of(4096) && self.clock.out_of_time() {
            self.out_of_time = true;
        }
        if self.out_of_time {
            return;
        }
        let roster = self.roster;
        let teams = sums.len();
        let placed = self.placing.len();
        let left = self.order.len() - placed;
        if sizes.iter().filter(|&&n| n == 0).count() > left {
            return;
        }
        // Each team's ept if every worker not yet placed joined it: no plan below this node
        // does better than the largest of these.
        let bound = (0..teams)
            .map(|t| {
                let mut all = sums[t];
                for (sum, extra) in all.iter_mut().zip(self.remaining[placed]) {
                    *sum += extra;
                }
                roster.ept_s(t, &all)
            })
            .fold(f64::NEG_INFINITY, f64::max);
        let floor = Key {
            longest_s: bound,
            spread_s: f64::NEG_INFINITY,
        };
        if !floor.better_than(&self.best) {
            return;
        }
        if left == 0 {
            let epts: Vec<f64> = (0..teams).map(|t| roster.ept_s(t, &sums[t])).collect();
            let key = Key::of(&epts);
            if key.better_than(&self.best) {
                self.best = key;
                self.best_placing = Some(self.placing.clone());
            }
            return;
        }
        let worker = self.order[placed];
        for team in 0..teams {
            let unskilled = unskilled + usize::from(!self.skilled[worker][team]);
            if unskilled > self.unskilled_limit {
                continue;
            }
            let mut next = sums.to_vec();
            for fruit in roster.team_fruits(team) {
                next[team][fruit.index()] += roster.speed(worker, *fruit);
            }
            let mut next_sizes = sizes.to_vec();
            next_sizes[team] += 1;
            self.placing.push(team);
            self.branch(&next, &next_sizes, unskilled);
            self.placing.pop();
        }
    }

    /// Writes the best allocation found, if it beat the one the search started from.
    fn write(&self, members: &mut [Vec<usize>]) {
        let Some(placing) = &self.best_placing else {
            return;
        };
        for m in members.iter_mut() {
            m.clear();
        }
        for (&worker, &team) in self.order.iter().zip(placing) {
            members[team].push(worker);
        }
        for m in members.iter_mut() {
            m.sort_unstable();
        }
    }
}

#[cfg(test)]
mod tests;
