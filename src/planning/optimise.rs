//! `opt`, "RR3, optimised": RR3's teams improved by a search that closes the gap to the lower
//! bound (issue 13; the paper stops at RR3, §3.2.2).
//!
//! The objective is the paper's first metric, the execution time (the longest team ept,
//! §4.2), then the max − min ept. The search keeps two rules of the paper's methods: it never
//! places more workers on a fruit they have no data for than RR3 did (§3.2.1.2, §5.1.3), and it
//! never empties a team. (On a tiny day RR3 can leave a team empty, which never finishes; each
//! such team allows one more worker new to its fruit, so that it can be staffed.)
//!
//! The search runs from up to three starts and keeps the best plan: the allocation the best
//! possible's weights point to ([`super::bound`], issue 28), the rounded optimum of the
//! day's linear relaxation (`relaxed`: workers split freely between teams; on days of up to
//! [`relaxed::MOST_PAIRS`] worker × team pairs) and RR3's teams; once a plan is within
//! [`CLOSE_ENOUGH`] of the best possible, stage 1 ends and no further start is searched. From RR3 alone the descent
//! stalls on multi-fruit days about 1 % above the optimum (the demo's 2026-06-06: 14,610 s
//! against the 14,453 s an exact solver found, issue 13); from the relaxation it reaches
//! 14,451 s. Stages 1 and 2 run from each start, stage 3 once on the better plan; all are
//! deterministic for a given day:
//! 1. **The longest ept, by targets.** A min–max objective is flat: most changes leave the
//!    longest ept where it is, so a descent on it stalls. The search instead sets a target a
//!    little under the best longest ept found, and descends on the teams' total excess over it
//!    (Σ max(0, ept − target)): each step makes the move of one worker, or swap of two, into or
//!    out of the team furthest over the target that lowers the excess most (the next team over
//!    when that team has none). A step may push another team over the target if it takes more
//!    off the first, so chains of moves through several teams, which no single change shows,
//!    happen step by step. Every step lowers the excess, so a descent ends. When it reaches the
//!    target, the plan is the new best and the next target is lower; when it sticks, the target
//!    is raised towards the best (halving the step, from 1 % down to 0.01 %), and past that the
//!    search restarts from the best plan shaken by a few random moves and swaps (a seeded
//!    generator). It ends after [`IDLE_KICKS`] restarts in a row find nothing better.
//! 2. **The spread.** With the longest ept held as a hard ceiling, the same descent lifts the
//!    shortest teams towards a floor (Σ max(0, floor − ept)), raising the floor while it is
//!    reached: the max − min ept falls, the execution time does not move.
//! 3. On a small day (teams^workers at most [`EXHAUSTIVE_LIMIT`]) a branch and bound over
//!    every allocation, started from the search's plan, proves the optimum or finds it. On
//!    days of up to [`MOST_BRANCHED_WORKERS`] it is an attempt at a proof of at most
//!    [`MOST_PROOF_NODES`] nodes, each node bounded also by the best possible's weights with
//!    the placed workers' values in their teams. A plan on the best possible is optimal too.
//!
//! **Budget and determinism.** The search counts its work in *evaluations* (one candidate move
//! or swap scored, or one node of the branch and bound) and stops at
//! [`DEFAULT_EVALUATIONS`] or the given count; that count, the seed and the order of the scans
//! fix the result, whatever the machine. The wall-clock budget ([`DEFAULT_BUDGET`]) is only a
//! safety cap for a slow or overloaded machine: when it cuts, the result depends on how far
//! the search got. Either cut gives the best plan found so far and sets
//! [`SearchOutcome::stopped_early`]. Each change is scored in O(1): only the two teams it
//! touches change, and a team's ept is Eq. 1 over its (at most four) fruits' summed speeds.
//!
//! One job in one file (about 840 lines): the descents and the branch and bound are one search
//! over one objective (`Key`), counting their work on one `Meter` against one budget, and a
//! stage reads the plan the one before left; split, they would pass that state across files.
//! The relaxation it starts from lives apart in `relaxed`, the tests in `tests`.

use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use super::bound::{Dual, Relaxation};
use super::roster::{PerFruit, Roster, field_time_s};
use super::smoothing::gap;
use super::{PlanError, SpeedModel, TeamWork};

mod relaxed;

/// The wall-clock cap when none is given, in milliseconds: what the plan page can wait for.
/// The one definition: the commands' `--opt-budget-ms` defaults and the server's are this.
pub const DEFAULT_BUDGET_MS: u64 = 200;

/// [`DEFAULT_BUDGET_MS`] as a duration.
pub const DEFAULT_BUDGET: Duration = Duration::from_millis(DEFAULT_BUDGET_MS);

/// The evaluations `opt` may make on each day of a season replay: an eighth of a plan's
/// ([`DEFAULT_EVALUATIONS`]), so that the review with `opt` costs about twice the review
/// without it (issue 28; BENCHMARKS.md). Days that get within [`CLOSE_ENOUGH`] of the best
/// possible end before; on the 600-worker bench season the others (about half) end with a
/// median gap of 0.20 % where a plan's budget reaches 0.185 % (RESULTS.md).
pub const REPLAY_EVALUATIONS: u64 = DEFAULT_EVALUATIONS / 8;

/// The wall-clock cap of `opt` on each day of a season replay, in milliseconds: a safety cap
/// only, far above what a day's evaluations take (tens of milliseconds on the 600-worker
/// season), so that the evaluations end every search and a replay's rows are the same on
/// every run whatever the machine's load (issue 28). `harvest evaluate --opt-budget-ms` and
/// the Season review use it.
pub const REPLAY_BUDGET_MS: u64 = 10_000;

/// The evaluations the search may make when no count is given: about 100 ms of the 600-worker,
/// 20-team day on the development machine (BENCHMARKS.md), so that the wall-clock cap rarely
/// cuts and the result is reproducible.
pub const DEFAULT_EVALUATIONS: u64 = 20_000_000;

/// The largest number of allocations (teams^workers) searched exhaustively: 3^13 (1.6 M),
/// which the branch and bound prunes to well under a second even unoptimised; 13 workers in
/// three teams, or 20 in two.
pub const EXHAUSTIVE_LIMIT: u64 = 1_594_323;

/// The most workers of a day whose every allocation the branch and bound searches when the
/// relaxation's dual bounds its nodes (more than [`EXHAUSTIVE_LIMIT`] allows without it): a
/// farm of a few small teams, where one worker is a large part of a team and the relaxation
/// alone lies well under the best plan. Larger days rarely finish within the budget.
pub const MOST_BRANCHED_WORKERS: usize = 60;

/// The nodes an attempt at a proof past [`EXHAUSTIVE_LIMIT`] may visit: a few tens of
/// milliseconds, within the plan's budget.
pub const MOST_PROOF_NODES: u64 = 500_000;

/// Restarts in a row from the best plan that find nothing better, after which stage 1 ends.
pub const IDLE_KICKS: u32 = 30;

/// The first target of stage 1 is this fraction under the best longest ept.
const FIRST_STEP: f64 = 0.01;
/// A plan this close to the best possible (as a fraction: 0.2 %, a minute of an 8-hour day,
/// far inside the yield estimates' error) is not improved further: stage 1 ends there and
/// no further start is searched (issue 28).
pub const CLOSE_ENOUGH: f64 = 2e-3;
/// The smallest step: gains under 0.01 % of the execution time are not chased further.
const LAST_STEP: f64 = 1e-4;
/// The step after a restart.
const KICK_STEP: f64 = 1e-3;
/// The generator's seed for the restarts' shakes.
const SEED: u64 = 13;
/// The cost of a team that never finishes (no one with a speed at one of its fruits): more
/// than any real excess, finite so that differences stay numbers.
const UNFINISHED_S: f64 = 1e15;

/// What the search did.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchOutcome {
    /// Workers the plan has in another team than RR3 put them in.
    pub changes: usize,
    /// Every allocation was searched: none is better than this one.
    pub proved_optimal: bool,
    /// The budget (evaluations or the wall-clock cap) ended the search before it finished;
    /// another run with more may find a better plan.
    pub stopped_early: bool,
    /// Candidate changes scored and branch-and-bound nodes visited (absent in plans stored
    /// before it was counted).
    #[serde(default)]
    pub evaluations: u64,
    /// The best possible execution time's lower bound the search stopped at, in seconds: the
    /// plan's [`super::Metrics::bound_s`] (absent in plans stored before it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bound_s: Option<f64>,
    /// How far the plan is above that bound, as a fraction: [`super::Metrics::gap_to_bound`];
    /// 0 when [`SearchOutcome::proved_optimal`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gap_to_bound: Option<f64>,
}

/// What the search may spend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Budget {
    /// The safety cap on wall time.
    pub wall: Duration,
    /// The work, in evaluations: what makes the result reproducible.
    pub evaluations: u64,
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

/// The lower bound on a day's execution time of the relaxation that keeps workers in teams
/// (each worker's time split freely between them, `relaxed`), for any plan. On days of teams
/// with several fruits it can lie well above the paper's LP bound, which lets every worker
/// pick only their best fruits; BENCHMARKS.md reports both on the 600-worker day. Solving it
/// took 0.7 s at 600 workers in 20 teams: it is a measurement, not part of a plan.
pub fn relaxed_bound_s<M: SpeedModel + ?Sized>(
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
) -> Result<f64, PlanError> {
    let roster = Roster::new(teams, workers.iter().map(String::as_str), model)?;
    relaxed::relaxed_bound_s(&roster, None)
        .ok_or_else(|| PlanError::LowerBound("the relaxation has no solution".into()))
}

/// Improves `members` (RR3's teams) in place; `unskilled_limit` is the most workers the plan
/// may have on a team whose fruits they have no data for (RR3's count); `relaxation` is the
/// day's ([`super::bound`]): the allocation it points to is a start, and stage 1 ends once
/// the plan is within [`CLOSE_ENOUGH`] of its bound (a plan on it is optimal).
pub(super) fn optimise(
    roster: &Roster,
    members: &mut [Vec<usize>],
    unskilled_limit: usize,
    relaxation: &Relaxation,
    budget: Budget,
) -> SearchOutcome {
    let bound_s = relaxation.bound_s;
    let mut meter = Meter::new(budget);
    let rr3 = team_of(roster.workers.len(), members);
    // RR3's plan unsearched is the floor: a search cut short never returns worse. The
    // relaxation is solved only while there is budget (it costs no evaluations).
    let mut best = Search::new(roster, &rr3, unskilled_limit, bound_s);
    let relaxed = if meter.exhausted() {
        None
    } else {
        relaxed::relaxed_start(roster, unskilled_limit)
    };
    let split = relaxation
        .team_of
        .clone()
        .zip(relaxation.dual.as_ref())
        .filter(|_| !meter.exhausted())
        .and_then(|(team_of, dual)| {
            relaxed::repaired(roster, team_of, &dual.shares(), unskilled_limit)
        });
    let mut finished = true;
    for start in [split, relaxed, Some(rr3.clone())].into_iter().flatten() {
        let mut search = Search::new(roster, &start, unskilled_limit, bound_s);
        finished = search.lower_longest(&mut meter) && search.lower_spread(&mut meter);
        if Key::of(&search.epts).better_than(&Key::of(&best.epts)) {
            best = search;
        }
        if !finished || best.longest() <= bound_s * (1.0 + CLOSE_ENOUGH) {
            break;
        }
    }
    best.write(members);
    let on_bound = |longest: f64| longest <= bound_s * (1.0 + 1e-9);
    let mut outcome = SearchOutcome {
        changes: 0,
        proved_optimal: on_bound(best.longest()),
        stopped_early: !finished,
        evaluations: 0,
        bound_s: Some(bound_s),
        gap_to_bound: None,
    };
    let teams = roster.teams.len() as u32;
    let small = (teams as u64)
        .checked_pow(roster.workers.len() as u32)
        .is_some_and(|n| n <= EXHAUSTIVE_LIMIT);
    // Past the exhaustive limit the branch and bound is an attempt at a proof, with nodes of
    // its own: giving up leaves the search's plan, which did finish.
    let attempt =
        !small && relaxation.dual.is_some() && roster.workers.len() <= MOST_BRANCHED_WORKERS;
    if finished && !outcome.proved_optimal && (small || attempt) {
        let mut exhaustive = Exhaustive::new(
            roster,
            members,
            unskilled_limit,
            relaxation.dual.as_ref(),
            &mut meter,
        );
        if attempt {
            exhaustive.most_nodes = MOST_PROOF_NODES;
        }
        let finished = exhaustive.run();
        exhaustive.write(members);
        outcome.proved_optimal = finished;
        outcome.stopped_early = !finished && !attempt;
    }
    let now = team_of(roster.workers.len(), members);
    outcome.changes = rr3.iter().zip(&now).filter(|(a, b)| a != b).count();
    outcome.evaluations = meter.spent;
    let longest = Key::of(&members_epts(roster, members)).longest_s;
    outcome.proved_optimal |= on_bound(longest);
    outcome.gap_to_bound = if outcome.proved_optimal {
        Some(0.0)
    } else if longest.is_finite() && bound_s.is_finite() && bound_s > 0.0 {
        Some((longest / bound_s - 1.0).max(0.0))
    } else {
        None
    };
    outcome
}

/// Each team's ept with `members`.
fn members_epts(roster: &Roster, members: &[Vec<usize>]) -> Vec<f64> {
    members
        .iter()
        .enumerate()
        .map(|(t, m)| roster.ept_s(t, &roster.speed_sums(m)))
        .collect()
}

/// Each worker's team.
fn team_of(workers: usize, members: &[Vec<usize>]) -> Vec<usize> {
    let mut team_of = vec![0; workers];
    for (team, m) in members.iter().enumerate() {
        for &w in m {
            team_of[w] = team;
        }
    }
    team_of
}

/// The budget as it is spent.
struct Meter {
    start: Instant,
    budget: Budget,
    spent: u64,
}

impl Meter {
    fn new(budget: Budget) -> Meter {
        Meter {
            start: Instant::now(),
            budget,
            spent: 0,
        }
    }

    fn spend(&mut self, evaluations: u64) {
        self.spent += evaluations;
    }

    /// Whether the search must stop: its evaluations are spent or the wall-clock cap is past.
    fn exhausted(&self) -> bool {
        self.spent >= self.budget.evaluations || self.start.elapsed() >= self.budget.wall
    }
}

/// One change of the search.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Change {
    /// A worker to another team.
    Move { worker: usize, to: usize },
    /// Two workers of different teams trade places.
    Swap { one: usize, other: usize },
}

/// The epts a descent aims for: every team at most `high` and at least `low`.
#[derive(Clone, Copy, Debug)]
struct Targets {
    high: f64,
    low: f64,
    /// `high` is a ceiling no change may cross, rather than a cost.
    ceiling: bool,
}

impl Targets {
    /// How far an ept is outside the targets, in seconds; `None` past a ceiling.
    fn cost(&self, ept: f64) -> Option<f64> {
        if !ept.is_finite() {
            return if self.ceiling {
                None
            } else {
                Some(UNFINISHED_S)
            };
        }
        if self.ceiling && ept > self.high {
            return None;
        }
        Some((ept - self.high).max(0.0) + (self.low - ept).max(0.0))
    }

    /// Changes in cost smaller than this are rounding.
    fn tolerance(&self) -> f64 {
        let scale = [self.high, self.low]
            .into_iter()
            .find(|t| t.is_finite() && t.abs() < f64::MAX)
            .unwrap_or(1.0);
        1e-9 * scale.abs().max(1.0)
    }
}

/// How a descent ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Reached {
    /// Every team is within the targets.
    Yes,
    /// No move or swap lowers the cost.
    Stuck,
    /// The budget ran out.
    OutOfBudget,
}

/// The search's state: who is where, and each team's speed sums and ept.
struct Search<'r, 'a> {
    roster: &'r Roster<'a>,
    /// Per team, Eq. 1's terms: each of its fruits' index and yield in grams.
    work: Vec<Vec<(usize, f64)>>,
    team_of: Vec<usize>,
    members: Vec<Vec<usize>>,
    sums: Vec<PerFruit<f64>>,
    epts: Vec<f64>,
    /// `skilled[worker * teams + team]`: a known speed at every fruit of the team.
    skilled: Vec<bool>,
    unskilled: usize,
    unskilled_limit: usize,
    /// The best possible: a plan this close to it is not improved further.
    bound_s: f64,
}

impl<'r, 'a> Search<'r, 'a> {
    fn new(roster: &'r Roster<'a>, start: &[usize], unskilled_limit: usize, bound_s: f64) -> Self {
        let teams = roster.teams.len();
        let workers = roster.workers.len();
        let work = (0..teams)
            .map(|t| {
                roster
                    .team_fruits(t)
                    .iter()
                    .map(|&f| (f.index(), roster.yield_g(t, f)))
                    .collect()
            })
            .collect();
        let skilled: Vec<bool> = (0..workers)
            .flat_map(|w| (0..teams).map(move |t| (w, t)))
            .map(|(w, t)| roster.skilled(w, t))
            .collect();
        let mut search = Search {
            roster,
            work,
            team_of: Vec::new(),
            members: Vec::new(),
            sums: Vec::new(),
            epts: Vec::new(),
            skilled,
            unskilled: 0,
            unskilled_limit,
            bound_s,
        };
        search.restore(start);
        search
    }

    fn teams(&self) -> usize {
        self.members.len()
    }

    fn workers(&self) -> usize {
        self.team_of.len()
    }

    /// Puts every worker in the team `team_of` gives, and recomputes the sums from scratch.
    fn restore(&mut self, team_of: &[usize]) {
        let teams = self.roster.teams.len();
        self.team_of = team_of.to_vec();
        self.members = vec![Vec::new(); teams];
        for (worker, &team) in team_of.iter().enumerate() {
            self.members[team].push(worker);
        }
        self.unskilled = (0..team_of.len())
            .filter(|&w| !self.skilled[w * teams + team_of[w]])
            .count();
        self.sums = self
            .members
            .iter()
            .map(|m| self.roster.speed_sums(m))
            .collect();
        self.epts = (0..teams).map(|t| self.ept(t, &self.sums[t])).collect();
    }

    fn longest(&self) -> f64 {
        self.epts.iter().copied().fold(f64::NEG_INFINITY, f64::max)
    }

    fn shortest(&self) -> f64 {
        self.epts.iter().copied().fold(f64::INFINITY, f64::min)
    }

    /// Eq. 1 over the team's fruits for the summed speeds `sums`.
    fn ept(&self, team: usize, sums: &PerFruit<f64>) -> f64 {
        self.work[team]
            .iter()
            .map(|&(fruit, yield_g)| field_time_s(yield_g, sums[fruit]))
            .sum()
    }

    /// Team `team`'s ept with `out` leaving and `inn` joining, in O(its fruits).
    fn ept_with(&self, team: usize, out: Option<usize>, inn: Option<usize>) -> f64 {
        let sums = &self.sums[team];
        self.work[team]
            .iter()
            .map(|&(fruit, yield_g)| {
                let mut sum = sums[fruit];
                if let Some(w) = out {
                    sum -= self.roster.speeds(w)[fruit];
                }
                if let Some(w) = inn {
                    sum += self.roster.speeds(w)[fruit];
                }
                field_time_s(yield_g, sum)
            })
            .sum()
    }

    fn is_skilled(&self, worker: usize, team: usize) -> usize {
        usize::from(self.skilled[worker * self.teams() + team])
    }

    /// Whether `worker` may go to `to`: its team keeps someone, and the unskilled count stays
    /// within the limit.
    fn may_move(&self, worker: usize, to: usize) -> bool {
        let from = self.team_of[worker];
        from != to
            && self.members[from].len() > 1
            && self.unskilled + self.is_skilled(worker, from) - self.is_skilled(worker, to)
                <= self.unskilled_limit
    }

    /// Whether `one` and `other`, of different teams, may trade places.
    fn may_swap(&self, one: usize, other: usize) -> bool {
        let (a, b) = (self.team_of[one], self.team_of[other]);
        a != b
            && self.unskilled + self.is_skilled(one, a) + self.is_skilled(other, b)
                - self.is_skilled(one, b)
                - self.is_skilled(other, a)
                <= self.unskilled_limit
    }

    /// Stage 1: lowers the longest ept by descents to ever lower targets (see the module
    /// docs). Ends at the best plan found; false when the budget ran out first.
    fn lower_longest(&mut self, meter: &mut Meter) -> bool {
        let mut best = self.team_of.clone();
        let mut best_longest = self.longest();
        if best_longest <= 0.0 {
            return true;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(SEED);
        let mut step = FIRST_STEP;
        let mut idle = 0;
        loop {
            // Close enough to the best possible: what is left is not worth the search.
            if best_longest <= self.bound_s * (1.0 + CLOSE_ENOUGH) {
                self.restore(&best);
                return true;
            }
            let high = if best_longest.is_finite() {
                best_longest * (1.0 - step)
            } else {
                // A team that never finishes: any plan where every team finishes is better.
                f64::MAX
            };
            let targets = Targets {
                high,
                low: f64::NEG_INFINITY,
                ceiling: false,
            };
            match self.descend(targets, meter) {
                Reached::OutOfBudget => {
                    self.restore(&best);
                    return false;
                }
                Reached::Yes => {
                    best.clone_from(&self.team_of);
                    best_longest = self.longest();
                    idle = 0;
                    step = (step * 2.0).min(FIRST_STEP);
                }
                Reached::Stuck if step > LAST_STEP => step /= 2.0,
                Reached::Stuck => {
                    idle += 1;
                    self.restore(&best);
                    if idle > IDLE_KICKS {
                        return true;
                    }
                    self.shake(&mut rng, 1 + idle as usize % 3);
                    step = KICK_STEP;
                }
            }
        }
    }

    /// Stage 2: with the longest ept as a ceiling, lifts the shortest teams towards ever
    /// higher floors. Ends at the best plan found; false when the budget ran out first.
    fn lower_spread(&mut self, meter: &mut Meter) -> bool {
        let high = self.longest();
        if !high.is_finite() {
            return true;
        }
        let mut best = self.team_of.clone();
        let mut step = 0.5;
        while step > 1e-3 {
            let shortest = self.shortest();
            if high - shortest <= 1e-9 * high {
                break;
            }
            let targets = Targets {
                high,
                low: shortest + step * (high - shortest),
                ceiling: true,
            };
            match self.descend(targets, meter) {
                Reached::OutOfBudget => {
                    self.restore(&best);
                    return false;
                }
                Reached::Yes => best.clone_from(&self.team_of),
                Reached::Stuck => {
                    self.restore(&best);
                    step /= 2.0;
                }
            }
        }
        true
    }

    /// Applies `count` random allowed changes (half moves, half swaps on average).
    fn shake(&mut self, rng: &mut ChaCha8Rng, count: usize) {
        let (workers, teams) = (self.workers(), self.teams());
        let mut done = 0;
        // Tries are bounded: on a tiny or constrained day few changes may be allowed.
        for _ in 0..100 * count {
            if done == count {
                break;
            }
            let one = rng.gen_range(0..workers);
            let change = if rng.gen_bool(0.5) {
                let to = rng.gen_range(0..teams);
                self.may_move(one, to)
                    .then_some(Change::Move { worker: one, to })
            } else {
                let other = rng.gen_range(0..workers);
                self.may_swap(one, other)
                    .then_some(Change::Swap { one, other })
            };
            if let Some(change) = change {
                self.apply(change);
                done += 1;
            }
        }
    }

    /// Descends on the teams' total cost against `targets` until it is zero, no change lowers
    /// it, or the budget runs out. Each step takes the best change into or out of the team
    /// furthest off target that has one.
    fn descend(&mut self, targets: Targets, meter: &mut Meter) -> Reached {
        loop {
            if meter.exhausted() {
                return Reached::OutOfBudget;
            }
            let mut off: Vec<(f64, usize)> = (0..self.teams())
                .map(|t| (targets.cost(self.epts[t]).unwrap_or(UNFINISHED_S), t))
                .filter(|&(cost, _)| cost > 0.0)
                .collect();
            if off.is_empty() {
                return Reached::Yes;
            }
            off.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
            let change = off
                .iter()
                .find_map(|&(_, team)| self.best_change_at(team, targets, meter))
                .map(|(_, change)| change);
            match change {
                Some(change) => self.apply(change),
                None => return Reached::Stuck,
            }
        }
    }

    /// The change into or out of `team` that lowers the cost against `targets` most, and by
    /// how much (negative).
    fn best_change_at(
        &self,
        team: usize,
        targets: Targets,
        meter: &mut Meter,
    ) -> Option<(f64, Change)> {
        let teams = self.teams();
        let now: Vec<f64> = self
            .epts
            .iter()
            .map(|&e| targets.cost(e).unwrap_or(UNFINISHED_S))
            .collect();
        let tolerance = targets.tolerance();
        let mut best: Option<(f64, Change)> = None;
        let mut evaluations = 0u64;
        let mut consider = |a: usize, a_ept: f64, b: usize, b_ept: f64, change: Change| {
            let (Some(a_cost), Some(b_cost)) = (targets.cost(a_ept), targets.cost(b_ept)) else {
                return;
            };
            let delta = a_cost + b_cost - now[a] - now[b];
            if delta < -tolerance && best.as_ref().is_none_or(|(d, _)| delta < *d) {
                best = Some((delta, change));
            }
        };
        // Moves out of the team.
        for &worker in &self.members[team] {
            let out = self.ept_with(team, Some(worker), None);
            for to in 0..teams {
                if self.may_move(worker, to) {
                    evaluations += 1;
                    let inn = self.ept_with(to, None, Some(worker));
                    consider(team, out, to, inn, Change::Move { worker, to });
                }
            }
        }
        // Moves into the team, and swaps with its members.
        for worker in 0..self.workers() {
            let from = self.team_of[worker];
            if from == team {
                continue;
            }
            if self.may_move(worker, team) {
                evaluations += 1;
                let inn = self.ept_with(team, None, Some(worker));
                let out = self.ept_with(from, Some(worker), None);
                consider(team, inn, from, out, Change::Move { worker, to: team });
            }
            for &member in &self.members[team] {
                if self.may_swap(member, worker) {
                    evaluations += 1;
                    let here = self.ept_with(team, Some(member), Some(worker));
                    let there = self.ept_with(from, Some(worker), Some(member));
                    consider(
                        team,
                        here,
                        from,
                        there,
                        Change::Swap {
                            one: member,
                            other: worker,
                        },
                    );
                }
            }
        }
        meter.spend(evaluations);
        best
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
        self.unskilled =
            self.unskilled + self.is_skilled(worker, from) - self.is_skilled(worker, to);
        self.members[from].retain(|&w| w != worker);
        self.members[to].push(worker);
        self.team_of[worker] = to;
        // Sums are recomputed rather than updated, so that rounding does not accumulate.
        for team in [from, to] {
            self.sums[team] = self.roster.speed_sums(&self.members[team]);
            self.epts[team] = self.ept(team, &self.sums[team]);
        }
    }

    fn write(&self, members: &mut [Vec<usize>]) {
        for (slot, m) in members.iter_mut().zip(&self.members) {
            slot.clone_from(m);
            slot.sort_unstable();
        }
    }
}

/// A branch and bound over every allocation of a small day.
struct Exhaustive<'r, 'a, 'c> {
    roster: &'r Roster<'a>,
    meter: &'c mut Meter,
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
    /// The relaxation's weights: with some workers placed, N over D with their values in
    /// their teams in place of their best bounds every allocation below the node.
    dual: Option<&'r Dual>,
    /// Per worker, the teams in the order they are tried: the one the dual values most first.
    tries: Vec<Vec<usize>>,
    /// The nodes it may visit before it gives up, besides the budget.
    most_nodes: u64,
}

impl<'r, 'a, 'c> Exhaustive<'r, 'a, 'c> {
    fn new(
        roster: &'r Roster<'a>,
        members: &[Vec<usize>],
        unskilled_limit: usize,
        dual: Option<&'r Dual>,
        meter: &'c mut Meter,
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
        let epts = members_epts(roster, members);
        let tries = (0..workers)
            .map(|w| {
                let mut teams: Vec<usize> = (0..teams).collect();
                if let Some(dual) = dual {
                    let row = &dual.values[w];
                    teams.sort_by(|&a, &b| row[b].total_cmp(&row[a]).then(a.cmp(&b)));
                }
                teams
            })
            .collect();
        Exhaustive {
            roster,
            meter,
            dual,
            tries,
            most_nodes: u64::MAX,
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
        let d = self.dual.map_or(0.0, |dual| {
            (0..self.order.len()).map(|w| dual.best(w)).sum::<f64>() + dual.constant
        });
        self.branch(&sums, &sizes, 0, d);
        self.meter.spend(self.nodes % 4096);
        !self.out_of_time
    }

    /// `d`: the dual's D with the workers placed so far in their teams.
    fn branch(&mut self, sums: &[PerFruit<f64>], sizes: &[usize], unskilled: usize, d: f64) {
        self.nodes += 1;
        if self.nodes.is_multiple_of(4096) {
            self.meter.spend(4096);
            if self.meter.exhausted() || self.nodes >= self.most_nodes {
                self.out_of_time = true;
            }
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
        let all_join = (0..teams)
            .map(|t| {
                let mut all = sums[t];
                for (sum, extra) in all.iter_mut().zip(self.remaining[placed]) {
                    *sum += extra;
                }
                roster.ept_s(t, &all)
            })
            .fold(f64::NEG_INFINITY, f64::max);
        let bound = self
            .dual
            .map_or(all_join, |dual| all_join.max(dual.bound_s(d)));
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
        for i in 0..teams {
            let team = self.tries[worker][i];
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
            let d = self.dual.map_or(0.0, |dual| {
                d - dual.best(worker) + dual.values[worker][team]
            });
            self.placing.push(team);
            self.branch(&next, &next_sizes, unskilled, d);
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
