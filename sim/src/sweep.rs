//! Sweeping the runner share over seeds and strategies, and recommending the split (§5.2.1).

use rayon::prelude::*;
use serde::Serialize;

use crate::error::SimError;
use crate::simulate::{RunRecord, Simulator};
use crate::stats::Summary;
use crate::strategy::{PickerMechanism, RunnerMechanism, RunnerMode, Strategy};

/// Teams up to this size are swept over every integer split (1 to size − 1 runners).
pub const SMALL_TEAM: usize = 15;

/// Teams up to this size are swept over every runner count from 1 to the share grid's largest
/// (75 %); larger ones over the share grid alone (issue 12). Up to 40 workers that is at most
/// 30 counts: a split job of a few seconds (BENCHMARKS.md).
pub const EVERY_COUNT_TEAM: usize = 40;

/// One (strategy, split) point of a sweep, summarised over its seeds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Picking task allocation.
    pub picker_mechanism: PickerMechanism,
    /// When runners were scheduled.
    pub runner_mode: RunnerMode,
    /// Transport task allocation.
    pub runner_mechanism: RunnerMechanism,
    /// Runners ÷ team size.
    pub runner_share: f64,
    /// Number of runners.
    pub runners: usize,
    /// Number of pickers.
    pub pickers: usize,
    /// Execution time over the seeds, seconds.
    pub execution_time_s: Summary,
    /// Total wait time over the seeds, seconds.
    pub wait_time_s: Summary,
    /// Max − min fruit picked over the seeds.
    pub max_min_fruit_picked: Summary,
    /// Aisle re-entries per picker over the seeds.
    pub aisle_reentries_per_picker: Summary,
}

impl SweepPoint {
    /// The strategy of this point.
    pub fn strategy(&self) -> Strategy {
        Strategy::new(
            self.picker_mechanism,
            self.runner_mode,
            self.runner_mechanism,
        )
    }
}

/// The recommended split (`--json` `recommendation`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Recommendation {
    /// Runners ÷ team size.
    pub runner_share: f64,
    /// Number of runners.
    pub runners: usize,
    /// Number of pickers.
    pub pickers: usize,
    /// Mean execution time, seconds.
    pub execution_time_s: f64,
    /// 95 % interval of the mean execution time, [lower, upper] seconds.
    pub ci95: [f64; 2],
    /// Picking task allocation of the recommended point.
    pub picker_mechanism: PickerMechanism,
    /// Runner mode of the recommended point.
    pub runner_mode: RunnerMode,
    /// Runner mechanism of the recommended point.
    pub runner_mechanism: RunnerMechanism,
    /// Runner shares of the neighbouring splits (same strategy) whose execution time is not
    /// significantly different (Welch's t-test, 5 %): as good a choice on this evidence.
    pub not_significantly_different: Vec<f64>,
    /// Where the point lies among the splits tried (same strategy): a boundary is not an
    /// optimum.
    pub edge: Edge,
}

impl Recommendation {
    /// A sentence for a manager when the point is at an edge of the splits tried.
    pub fn advice(&self) -> Option<&'static str> {
        self.edge.advice(self.runners, self.pickers)
    }
}

/// Where a recommended split lies among the splits tried with its strategy.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    /// Splits with fewer and with more runners were tried and were slower on average.
    Inside,
    /// The fewest runners tried: fewer might be faster still.
    Fewest,
    /// The most runners tried: more might be faster still.
    Most,
}

impl Edge {
    /// Where `runners` of a team of `team_size` lies after [`sweep_past_edges`] from the default
    /// counts, which passes every edge but 1 runner and 1 picker: for a stored split, whose
    /// sweep is not kept.
    pub fn past_edges(runners: usize, team_size: usize) -> Self {
        if runners <= 1 {
            Edge::Fewest
        } else if runners + 1 >= team_size {
            Edge::Most
        } else {
            Edge::Inside
        }
    }

    /// A sentence for a manager when a split of `runners` and `pickers` is at this edge.
    pub fn advice(self, runners: usize, pickers: usize) -> Option<&'static str> {
        match self {
            Edge::Inside => None,
            Edge::Fewest if runners <= 1 => Some(
                "This is the fewest runners possible; fewer runners could be better still: \
                 compare with self-transport.",
            ),
            Edge::Fewest => {
                Some("This is the fewest runners tried; fewer runners could be better still.")
            }
            Edge::Most if pickers <= 1 => Some(
                "Every worker but one would run: the team is probably larger than the field \
                 needs.",
            ),
            Edge::Most => {
                Some("This is the most runners tried; more runners could be better still.")
            }
        }
    }
}

/// All runs of a sweep, their summaries and the recommendation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepReport {
    /// Every run, ordered by strategy, runners, seed.
    pub runs: Vec<RunRecord>,
    /// One summary per (strategy, runners), same order.
    pub points: Vec<SweepPoint>,
    /// The point with the lowest mean execution time.
    pub recommendation: Recommendation,
}

/// The splits to try for a team of `team_size`: every integer split (1 to size − 1 runners)
/// for teams up to [`SMALL_TEAM`]; every count from 1 to 75 % of the team up to
/// [`EVERY_COUNT_TEAM`]; otherwise 10 % to 75 % of runners in 5 % steps (§5.2.1).
/// [`sweep_past_edges`] goes beyond these when the best is at either end.
pub fn default_runner_counts(team_size: usize) -> Vec<usize> {
    let grid = runner_counts_for_shares(team_size, &share_range(0.10, 0.75, 0.05));
    match grid.last() {
        _ if team_size <= SMALL_TEAM => (1..team_size).collect(),
        Some(&most) if team_size <= EVERY_COUNT_TEAM => (1..=most).collect(),
        _ => grid,
    }
}

/// `from`, `from + step`, … up to `to` (inclusive, allowing for rounding).
pub fn share_range(from: f64, to: f64, step: f64) -> Vec<f64> {
    if !(step.is_finite() && step > 0.0 && to.is_finite() && from.is_finite() && to >= from) {
        return vec![from];
    }
    let n = ((to - from) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}

/// Runner counts for `shares` of a team: each share rounded to a whole number of runners, kept
/// within 1 to size − 1, duplicates dropped, in increasing order.
pub fn runner_counts_for_shares(team_size: usize, shares: &[f64]) -> Vec<usize> {
    let mut counts: Vec<usize> = shares
        .iter()
        .map(|s| {
            ((s * team_size as f64).round() as usize).clamp(1, team_size.saturating_sub(1).max(1))
        })
        .collect();
    counts.sort_unstable();
    counts.dedup();
    counts
}

/// Runs every (strategy, runners, seed) combination on both cores and summarises.
pub fn sweep(
    sim: &Simulator,
    runner_counts: &[usize],
    strategies: &[Strategy],
    seeds: &[u64],
) -> Result<SweepReport, SimError> {
    sweep_with_progress(sim, runner_counts, strategies, seeds, &|| {})
}

/// [`sweep`], calling `on_run` (from any thread) as each run finishes, e.g. for a progress bar.
pub fn sweep_with_progress(
    sim: &Simulator,
    runner_counts: &[usize],
    strategies: &[Strategy],
    seeds: &[u64],
    on_run: &(dyn Fn() + Sync),
) -> Result<SweepReport, SimError> {
    let runs = run_all(sim, runner_counts, strategies, seeds, on_run)?;
    Ok(report(runs, strategies, seeds.len()))
}

/// [`sweep_with_progress`] that does not stop at an edge it can pass (issue 12): while the
/// best point is at the fewest (most) runners tried and fewer (more) are possible, the count
/// one step beyond — the gap between the edge and its neighbour, within 1 to size − 1 — is
/// run too, for every strategy, until the time rises. `on_total` is told the number of runs
/// at the start and whenever it grows.
pub fn sweep_past_edges(
    sim: &Simulator,
    runner_counts: &[usize],
    strategies: &[Strategy],
    seeds: &[u64],
    on_total: &(dyn Fn(usize) + Sync),
    on_run: &(dyn Fn() + Sync),
) -> Result<SweepReport, SimError> {
    let mut counts = runner_counts.to_vec();
    counts.sort_unstable();
    counts.dedup();
    let per_count = strategies.len() * seeds.len();
    on_total(counts.len() * per_count);
    let mut runs = run_all(sim, &counts, strategies, seeds, on_run)?;
    loop {
        let swept = report(runs, strategies, seeds.len());
        let Some(next) = next_count(&counts, &swept.recommendation, sim.team_size()) else {
            return Ok(swept);
        };
        counts.push(next);
        counts.sort_unstable();
        on_total(counts.len() * per_count);
        runs = swept.runs;
        runs.extend(run_all(sim, &[next], strategies, seeds, on_run)?);
    }
}

/// The count beyond the edge `best` is at, if there is one to try.
fn next_count(counts: &[usize], best: &Recommendation, team_size: usize) -> Option<usize> {
    let (&fewest, &most) = (counts.first()?, counts.last()?);
    match best.edge {
        Edge::Fewest if fewest > 1 => {
            let step = counts.get(1).map_or(1, |&next| next - fewest);
            Some(fewest.saturating_sub(step).max(1))
        }
        Edge::Most if most + 1 < team_size => {
            let step = counts.len().checked_sub(2).map_or(1, |i| most - counts[i]);
            Some((most + step).min(team_size - 1))
        }
        _ => None,
    }
}

/// Every (strategy, runners, seed) run, on both cores.
fn run_all(
    sim: &Simulator,
    runner_counts: &[usize],
    strategies: &[Strategy],
    seeds: &[u64],
    on_run: &(dyn Fn() + Sync),
) -> Result<Vec<RunRecord>, SimError> {
    if runner_counts.is_empty() || strategies.is_empty() || seeds.is_empty() {
        return Err(SimError::InvalidTeam(
            "a sweep needs at least one split, strategy and seed".into(),
        ));
    }
    // The patches and starts of a seed are the same for every split and strategy (common
    // random numbers): drawn once per seed, like the field and its paths once per sweep.
    let draws = seeds
        .par_iter()
        .map(|&seed| sim.draw(seed))
        .collect::<Result<Vec<_>, _>>()?;
    let mut jobs = Vec::with_capacity(strategies.len() * runner_counts.len() * seeds.len());
    for &strategy in strategies {
        for &runners in runner_counts {
            for draw in &draws {
                jobs.push((strategy, runners, draw));
            }
        }
    }
    jobs.par_iter()
        .map(|&(strategy, runners, draw)| {
            let record = sim.run_on(draw, runners, strategy).map(|o| o.record);
            on_run();
            record
        })
        .collect()
}

/// The runs ordered by strategy (as given), runners and seed (as given), summarised per
/// (strategy, runners), and the recommendation.
fn report(mut runs: Vec<RunRecord>, strategies: &[Strategy], seeds: usize) -> SweepReport {
    let rank = |r: &RunRecord| {
        let strategy = Strategy::new(r.picker_mechanism, r.runner_mode, r.runner_mechanism);
        strategies.iter().position(|&s| s == strategy)
    };
    // Stable: each (strategy, runners)'s seeds stay in the order they were run.
    runs.sort_by_key(|r| (rank(r), r.runners));
    let points: Vec<SweepPoint> = runs.chunks(seeds).map(summarise).collect();
    let recommendation = recommend(&points);
    SweepReport {
        runs,
        points,
        recommendation,
    }
}

fn summarise(runs: &[RunRecord]) -> SweepPoint {
    let first = &runs[0];
    let of = |f: fn(&RunRecord) -> f64| Summary::of(&runs.iter().map(f).collect::<Vec<_>>());
    SweepPoint {
        picker_mechanism: first.picker_mechanism,
        runner_mode: first.runner_mode,
        runner_mechanism: first.runner_mechanism,
        runner_share: first.runner_share,
        runners: first.runners,
        pickers: first.pickers,
        execution_time_s: of(|r| r.execution_time_s),
        wait_time_s: of(|r| r.wait_time_s),
        max_min_fruit_picked: of(|r| r.max_min_fruit_picked as f64),
        aisle_reentries_per_picker: of(|r| r.aisle_reentries_per_picker),
    }
}

/// The point with the lowest mean execution time (first on ties), with its neighbours of the
/// same strategy that a t-test cannot tell apart from it.
fn recommend(points: &[SweepPoint]) -> Recommendation {
    let best = (0..points.len())
        .min_by(|&a, &b| {
            points[a]
                .execution_time_s
                .mean
                .total_cmp(&points[b].execution_time_s.mean)
                .then(a.cmp(&b))
        })
        .unwrap_or(0);
    let p = &points[best];
    let same = |i: usize| points.get(i).filter(|q| q.strategy() == p.strategy());
    let neighbours = [best.checked_sub(1).and_then(same), same(best + 1)];
    let edge = match neighbours {
        [None, _] => Edge::Fewest,
        [_, None] => Edge::Most,
        _ => Edge::Inside,
    };
    Recommendation {
        runner_share: p.runner_share,
        runners: p.runners,
        pickers: p.pickers,
        execution_time_s: p.execution_time_s.mean,
        ci95: p.execution_time_s.ci95,
        picker_mechanism: p.picker_mechanism,
        runner_mode: p.runner_mode,
        runner_mechanism: p.runner_mechanism,
        not_significantly_different: neighbours
            .into_iter()
            .flatten()
            .filter(|q| !q.execution_time_s.differs_from(&p.execution_time_s))
            .map(|q| q.runner_share)
            .collect(),
        edge,
    }
}
