//! Re-planning the rest of a day (issue 31): given each team's remaining work and the workers
//! now picking for it, the fewest moves between teams that bring the day's end forward most,
//! each move costing the minutes a walk between fields loses.
//!
//! Neither paper re-plans during the day, so the choices are ours:
//! - **The day's end** is the last team's finish (the execution time of §4.2 over what is
//!   left). A team's time is Eq. 1 over its remaining grams: Σ over its fruits of remaining
//!   yield ÷ the members' summed speed at that fruit, as the evening's plan computes it.
//! - **A field's pace.** Every speed at a team's fields is the model's times the team's
//!   `pace` (the caller's: `crate::today` gives its observed rate over the modelled one), so
//!   that what the model cannot know of a field today slows or speeds its movers too.
//! - **A move's cost.** A moved worker picks nothing for `move_cost_s` (the farm's setting),
//!   then picks at their speed in the new team. For a team of one fruit this is exact: with
//!   stayers' speed `S`, movers' speed `s` and `R` grams left, the team finishes at `R ÷ S` if
//!   that is before the movers arrive, else at `(R + s·c) ÷ (S + s)`. A team of several
//!   fruits picks its fields one after another, so the movers' lost grams are counted at the
//!   fruit of its first field with fruit left.
//! - **The search** is the one `opt`'s is at heart (`optimise`, moving single workers from a
//!   start allocation), started from the teams as they are and with the move cost in the
//!   objective. Each step makes the change that most brings the day's end forward (or, of
//!   teams tied last, leaves fewer at the end): a worker moved, a moved worker sent elsewhere
//!   or home, a moved worker sent home and another moved, and on a small day two moves at
//!   once ([`PAIRED_MOVES`]), while at most `max_moves` workers are moved. A step must bring
//!   the end forward by [`MIN_GAIN_S`] (or leave one team fewer at it). On a small day the
//!   search also starts from every single move and keeps the best ([`RESTARTED_MOVES`]).
//!   The moves kept are then pruned: moves whose undoing costs the end less than that minute
//!   in all are undone, and two that one other move can replace are replaced, so each
//!   proposed move earns its place. It is a local search: on small days checked against
//!   every allocation it finds the best end on most, not all (the tests give the figures).
//! - **No team is emptied**, as a move by hand on the plan page may not empty one: a team
//!   whose fields are done lends all its members but one (who may start on tomorrow's rows).
//! - **Worth proposing.** A re-plan whose moves bring the end forward by less than
//!   [`MIN_GAIN_S`] proposes nothing: a walk across the farm for less than a minute is not a
//!   plan a manager would send.

use serde::Serialize;

use super::{SpeedModel, TeamWork};

/// The least gain in the day's end, in seconds, for which a re-plan proposes moves.
pub const MIN_GAIN_S: f64 = 60.0;

/// The most allocations one re-plan tries: its bound in time (about a second at the most on
/// these machines, whatever the day's size or the moves allowed); a search cut short says so.
pub const MOST_EVALUATIONS: u64 = 4_000_000;

/// The most single moves whose pairs the search also tries (a small day: 30 workers of 7
/// teams); a larger day is searched one move at a time.
const PAIRED_MOVES: usize = 210;

/// The most first moves from each of which the search also starts (a day of about 30
/// workers in 3 teams); a larger day is searched from the teams as they are only.
const RESTARTED_MOVES: usize = 64;

/// Ends within this many seconds are the same end: the search's tolerance.
const SAME_S: f64 = 1.0;

/// One proposed move: a worker from one team to another, by team index.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Move {
    /// The worker.
    pub worker_id: String,
    /// The team they pick for now.
    pub from: usize,
    /// The team they should go to.
    pub to: usize,
}

/// What a re-plan found: the teams' finishes before and after its moves, in seconds from now
/// (infinite for a team with grams left and nobody picking them).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Replan {
    /// The moves, by worker id.
    pub moves: Vec<Move>,
    /// Each team's finish without moves.
    pub finish_before_s: Vec<f64>,
    /// Each team's finish with the moves.
    pub finish_after_s: Vec<f64>,
    /// Whether the search stopped at [`MOST_EVALUATIONS`] (a larger budget may gain more).
    pub stopped_early: bool,
}

impl Replan {
    /// The day's end without moves.
    pub fn end_before_s(&self) -> f64 {
        latest(&self.finish_before_s)
    }

    /// The day's end with the moves.
    pub fn end_after_s(&self) -> f64 {
        latest(&self.finish_after_s)
    }
}

fn latest(finishes: &[f64]) -> f64 {
    finishes.iter().copied().fold(0.0, f64::max)
}

/// Per team, the summed speeds at each fruit of its own members (stayers) and of those who
/// came from other teams (movers).
type Sums = ([f64; 4], [f64; 4]);

/// Workers sent to teams, one after another: (worker, team).
type Changes = Vec<(usize, usize)>;

/// The day's remaining work as the search reads it.
struct Day {
    /// Per team, (fruit index, remaining grams) of each fruit it has left, in field order.
    remaining: Vec<Vec<(usize, f64)>>,
    /// Per worker, speeds at every fruit.
    speeds: Vec<[f64; 4]>,
    /// Per worker, the team they pick for now.
    origin: Vec<usize>,
    /// Per team, the pace of its fields: every speed there times this.
    pace: Vec<f64>,
    move_cost_s: f64,
    /// Allocations tried so far, against [`MOST_EVALUATIONS`].
    evaluations: std::cell::Cell<u64>,
}

impl Day {
    /// Whether the search has tried as many allocations as it may.
    fn spent(&self) -> bool {
        self.evaluations.get() >= MOST_EVALUATIONS
    }

    /// A team's finish with members of summed speeds `sums`.
    fn finish_s(&self, team: usize, (stayers, movers): &Sums) -> f64 {
        let left = &self.remaining[team];
        if left.is_empty() {
            return 0.0;
        }
        let time = |extra_g: f64, with_movers: bool| -> f64 {
            left.iter()
                .enumerate()
                .map(|(i, &(fruit, grams))| {
                    let grams = if i == 0 { grams + extra_g } else { grams };
                    let speed = self.pace[team]
                        * (stayers[fruit] + if with_movers { movers[fruit] } else { 0.0 });
                    if speed > 1e-12 {
                        grams / speed
                    } else {
                        f64::INFINITY
                    }
                })
                .sum()
        };
        let alone = time(0.0, false);
        if movers.iter().all(|&s| s <= 1e-12) || alone <= self.move_cost_s {
            return alone;
        }
        time(self.pace[team] * movers[left[0].0] * self.move_cost_s, true)
    }

    /// Adds (`sign` 1) or takes away (−1) worker `w` at `team` in `sums`.
    fn count(&self, sums: &mut Sums, w: usize, team: usize, sign: f64) {
        let side = if self.origin[w] == team {
            &mut sums.0
        } else {
            &mut sums.1
        };
        for (sum, speed) in side.iter_mut().zip(&self.speeds[w]) {
            *sum += sign * speed;
        }
    }
}

/// Where the search stands: each worker's team, the teams' sums and finishes.
#[derive(Clone)]
struct State<'d> {
    day: &'d Day,
    team_of: Vec<usize>,
    sums: Vec<Sums>,
    /// Members per team.
    sizes: Vec<usize>,
    finishes: Vec<f64>,
}

impl State<'_> {
    fn moved(&self) -> usize {
        self.team_of
            .iter()
            .zip(&self.day.origin)
            .filter(|(a, o)| a != o)
            .count()
    }

    /// The teams' finishes were `changes` (worker, to team) made, one after another; `None`
    /// when they would leave a team with members without any (as a move by hand may not).
    fn trial(&self, changes: &[(usize, usize)]) -> Option<Vec<f64>> {
        self.day.evaluations.set(self.day.evaluations.get() + 1);
        let mut touched: Vec<(usize, Sums, usize)> = Vec::with_capacity(4);
        let mut team_of: Vec<(usize, usize)> = Vec::with_capacity(2);
        for &(w, to) in changes {
            let from = team_of
                .iter()
                .find(|(m, _)| *m == w)
                .map_or(self.team_of[w], |&(_, t)| t);
            for (team, sign) in [(from, -1.0), (to, 1.0)] {
                let at = match touched.iter().position(|(t, ..)| *t == team) {
                    Some(at) => at,
                    None => {
                        touched.push((team, self.sums[team], self.sizes[team]));
                        touched.len() - 1
                    }
                };
                self.day.count(&mut touched[at].1, w, team, sign);
                if sign > 0.0 {
                    touched[at].2 += 1;
                } else {
                    touched[at].2 -= 1;
                }
            }
            team_of.retain(|(m, _)| *m != w);
            team_of.push((w, to));
        }
        let mut finishes = self.finishes.clone();
        for (team, sums, size) in &touched {
            if *size == 0 && self.sizes[*team] > 0 {
                return None;
            }
            finishes[*team] = self.day.finish_s(*team, sums);
        }
        Some(finishes)
    }

    fn apply(&mut self, changes: &[(usize, usize)], finishes: Vec<f64>) {
        for &(w, to) in changes {
            let from = self.team_of[w];
            let (day, sums) = (self.day, &mut self.sums);
            day.count(&mut sums[from], w, from, -1.0);
            day.count(&mut sums[to], w, to, 1.0);
            self.sizes[from] -= 1;
            self.sizes[to] += 1;
            self.team_of[w] = to;
        }
        self.finishes = finishes;
    }

    /// Makes the best neighbour's change while one improves the sorted finishes, then undoes
    /// every move the end does not need, the least useful first.
    fn descend(&mut self, max_moves: usize) {
        loop {
            let mut best: Option<((f64, usize), Vec<f64>, Changes)> = None;
            let current = key(&self.finishes);
            for changes in self.neighbours(max_moves) {
                if self.day.spent() {
                    break;
                }
                let Some(trial) = self.trial(&changes) else {
                    continue;
                };
                let trial_key = key(&trial);
                let bar = best.as_ref().map_or(current, |(k, ..)| *k);
                if better(trial_key, bar) {
                    best = Some((trial_key, trial, changes));
                }
            }
            // A step must be worth a walk: a minute off the end (or one team fewer at it).
            let Some((_, trial, changes)) =
                best.filter(|(k, ..)| better_by(*k, current, MIN_GAIN_S))
            else {
                break;
            };
            self.apply(&changes, trial);
        }
        let end = latest(&self.finishes);
        loop {
            let undo = (0..self.team_of.len())
                .filter(|&w| self.team_of[w] != self.day.origin[w])
                .filter_map(|w| {
                    let changes = vec![(w, self.day.origin[w])];
                    let trial = self.trial(&changes)?;
                    Some((latest(&trial), changes, trial))
                })
                .filter(|(trial_end, ..)| *trial_end <= end + MIN_GAIN_S)
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((_, changes, trial)) = undo {
                self.apply(&changes, trial);
                continue;
            }
            // Two moves the end needs, made as one: both workers home and another moved.
            let Some((changes, trial)) = self.merged(end) else {
                break;
            };
            self.apply(&changes, trial);
        }
    }

    /// Two moved workers sent home and one worker moved instead, keeping the end within
    /// [`SAME_S`] of `end`, if there is such a change.
    fn merged(&self, end: f64) -> Option<(Changes, Vec<f64>)> {
        let day = self.day;
        let moved: Vec<usize> = (0..self.team_of.len())
            .filter(|&w| self.team_of[w] != day.origin[w])
            .collect();
        for (i, &a) in moved.iter().enumerate() {
            for &b in &moved[i + 1..] {
                for w in 0..self.team_of.len() {
                    let home = self.team_of[w] == day.origin[w];
                    if !(home || w == a || w == b) {
                        continue;
                    }
                    for to in (0..self.sums.len()).filter(|&t| t != day.origin[w]) {
                        if day.spent() {
                            return None;
                        }
                        if day.remaining[to].is_empty() {
                            continue;
                        }
                        let changes = vec![(a, day.origin[a]), (b, day.origin[b]), (w, to)];
                        if let Some(trial) = self.trial(&changes)
                            && latest(&trial) <= end + MIN_GAIN_S
                        {
                            return Some((changes, trial));
                        }
                    }
                }
            }
        }
        None
    }

    /// Every neighbour of the allocation within `max_moves` moved workers: a worker moved (or
    /// a moved one sent elsewhere, or home), or a moved worker sent home and another moved.
    fn neighbours(&self, max_moves: usize) -> Vec<Vec<(usize, usize)>> {
        let day = self.day;
        let teams = self.sums.len();
        let open = |t: usize| !day.remaining[t].is_empty();
        let moved: Vec<usize> = (0..self.team_of.len())
            .filter(|&w| self.team_of[w] != day.origin[w])
            .collect();
        let count = moved.len();
        let mut out = Vec::new();
        for w in 0..self.team_of.len() {
            let home = self.team_of[w] == day.origin[w];
            for to in (0..teams).filter(|&t| t != self.team_of[w]) {
                if !open(to) && to != day.origin[w] {
                    continue;
                }
                if !home || count < max_moves {
                    out.push(vec![(w, to)]);
                }
                if home {
                    for &m in &moved {
                        out.push(vec![(m, day.origin[m]), (w, to)]);
                    }
                }
            }
        }
        // Two moves at once, where they are few enough to pair: a chain such as a fast
        // picker leaving a nearly done team for the last one while a slower one takes the
        // rest of her field, which no single move shows to help.
        let singles: Vec<(usize, usize)> = out
            .iter()
            .filter(|c| c.len() == 1 && day.origin[c[0].0] == self.team_of[c[0].0])
            .map(|c| c[0])
            .collect();
        if singles.len() <= PAIRED_MOVES && count + 2 <= max_moves {
            for (i, &a) in singles.iter().enumerate() {
                for &b in singles[i + 1..].iter().filter(|b| b.0 != a.0) {
                    out.push(vec![a, b]);
                }
            }
        }
        out
    }
}

/// What a step improves: the day's end, then how many teams finish at it (within
/// [`SAME_S`]), so that of two teams tied last, shortening either counts.
fn key(finishes: &[f64]) -> (f64, usize) {
    let end = latest(finishes);
    let at_end = finishes
        .iter()
        .filter(|&&f| f == end || f >= end - SAME_S)
        .count();
    (end, at_end)
}

/// Whether `a` beats `b` (see [`key`]); two never-finishing days compare by how many teams
/// never finish.
fn better(a: (f64, usize), b: (f64, usize)) -> bool {
    better_by(a, b, SAME_S)
}

/// Whether `a` beats `b` by more than `gain_s` in the end (or ties it with fewer teams at it).
fn better_by(a: (f64, usize), b: (f64, usize), gain_s: f64) -> bool {
    if a.0.is_infinite() && b.0.is_infinite() {
        return a.1 < b.1;
    }
    a.0 < b.0 - gain_s || (a.0 <= b.0 + SAME_S && a.1 < b.1)
}

/// Re-plans the rest of the day: `teams` with their *remaining* grams per field (in the order
/// they are picked), `members[i]` the workers picking for `teams[i]` now, their speeds from
/// `model` times `pace[i]` while they pick there (1 for the model as it is; missing: 1); at
/// most `max_moves` workers moved, each losing `move_cost_s`. See the module doc.
pub fn replan<M: SpeedModel + ?Sized>(
    teams: &[TeamWork],
    members: &[Vec<String>],
    model: &M,
    pace: &[f64],
    move_cost_s: f64,
    max_moves: usize,
) -> Replan {
    let workers: Vec<&str> = members.iter().flatten().map(String::as_str).collect();
    let day = Day {
        remaining: teams
            .iter()
            .map(|team| {
                let mut left: Vec<(usize, f64)> = Vec::new();
                for field in team.fields.iter().filter(|f| f.estimated_yield_g > 0) {
                    let fruit = field.fruit.index();
                    match left.iter_mut().find(|(f, _)| *f == fruit) {
                        Some((_, grams)) => *grams += field.estimated_yield_g as f64,
                        None => left.push((fruit, field.estimated_yield_g as f64)),
                    }
                }
                left
            })
            .collect(),
        speeds: workers
            .iter()
            .map(|w| {
                importers::Fruit::ALL.map(|fruit| {
                    let speed = model.speed_g_per_s(w, fruit);
                    if speed.is_finite() {
                        speed.max(0.0)
                    } else {
                        0.0
                    }
                })
            })
            .collect(),
        origin: members
            .iter()
            .enumerate()
            .flat_map(|(team, m)| std::iter::repeat_n(team, m.len()))
            .collect(),
        pace: (0..teams.len())
            .map(|t| {
                pace.get(t)
                    .copied()
                    .filter(|p| p.is_finite() && *p > 0.0)
                    .unwrap_or(1.0)
            })
            .collect(),
        move_cost_s: move_cost_s.max(0.0),
        evaluations: std::cell::Cell::new(0),
    };
    let mut sums: Vec<Sums> = vec![([0.0; 4], [0.0; 4]); teams.len()];
    for (w, &team) in day.origin.iter().enumerate() {
        day.count(&mut sums[team], w, team, 1.0);
    }
    let finishes: Vec<f64> = (0..teams.len())
        .map(|t| day.finish_s(t, &sums[t]))
        .collect();
    let before = finishes.clone();
    let state = State {
        day: &day,
        team_of: day.origin.clone(),
        sums,
        sizes: members.iter().map(Vec::len).collect(),
        finishes,
    };
    let mut best = state.clone();
    best.descend(max_moves);
    // On a small day, also from every single move as the first: the best of those starts.
    let starts: Vec<Vec<(usize, usize)>> = state
        .neighbours(max_moves)
        .into_iter()
        .filter(|c| c.len() == 1)
        .collect();
    if starts.len() <= RESTARTED_MOVES {
        for start in starts.iter().take_while(|_| !day.spent()) {
            let mut from = state.clone();
            let Some(trial) = from.trial(start) else {
                continue;
            };
            from.apply(start, trial);
            from.descend(max_moves);
            let (end, best_end) = (latest(&from.finishes), latest(&best.finishes));
            if end < best_end - SAME_S || (end <= best_end + SAME_S && from.moved() < best.moved())
            {
                best = from;
            }
        }
    }
    let state = best;
    let after = state.finishes.clone();
    let gain = latest(&before) - latest(&after);
    let worth = gain >= MIN_GAIN_S || (latest(&before).is_infinite() && latest(&after).is_finite());
    let stopped_early = day.spent();
    if !worth || state.moved() == 0 {
        return Replan {
            moves: Vec::new(),
            finish_after_s: before.clone(),
            finish_before_s: before,
            stopped_early,
        };
    }
    let mut moves: Vec<Move> = (0..workers.len())
        .filter(|&w| state.team_of[w] != day.origin[w])
        .map(|w| Move {
            worker_id: workers[w].to_owned(),
            from: day.origin[w],
            to: state.team_of[w],
        })
        .collect();
    moves.sort_by(|a, b| a.worker_id.cmp(&b.worker_id));
    Replan {
        moves,
        finish_before_s: before,
        finish_after_s: after,
        stopped_early,
    }
}

#[cfg(test)]
mod tests;
