//! The measures of a run and of many (Peng Ch. 2 §6; Ch. 3 Eq. 37; Seyyedhasani Eq. 8).

use rayon::prelude::*;
use serde::Serialize;

use super::block::Block;
use super::crew::{CrewDistributions, Harvest};
use super::policy::RunSetup;
use super::run::{CarriedBy, RunOutcome, Searches, run};
use crate::error::SimError;
use crate::stats::Summary;

/// The measures of one run.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RunMetrics {
    /// ΔT_fe: mean non-productive time per tray, s.
    pub mean_nonproductive_s: f64,
    /// ΔT_w: mean wait for a carrier over the trays a carrier took (0 when none did), s.
    pub mean_wait_s: f64,
    /// Mean wait in the station's line over the trays pickers carried (0 when none did), s.
    pub mean_station_wait_s: f64,
    /// E_ff, Peng Eq. 20: the mean over trays of Δt_ef / (Δt_ef + Δt_fe).
    pub efficiency: f64,
    /// Ē, Seyyedhasani Eq. 8: Σ Δt_ef / (Σ Δt_ef + Σ Δt_fe), pooled over trays.
    pub efficiency_pooled: f64,
    /// Full trays picked.
    pub trays: usize,
    /// NumTrays_hour, Peng Ch. 3 Eq. 37: trays / block time in hours.
    pub trays_per_hour: f64,
    /// Block time, s.
    pub block_time_s: f64,
    /// Trays the pickers carried under a carrier policy, % of all trays.
    pub rejected_pct: f64,
    /// Mean D_i, station to full-tray point (Peng Fig. 15), m.
    pub mean_distance_m: f64,
    /// Mean Δt_ef, s.
    pub mean_productive_s: f64,
    /// Branch and bound's decisions, and those proven optimal.
    pub searches: Searches,
}

impl RunMetrics {
    /// The measures of `outcome`; None when it has no full tray.
    pub fn of(outcome: &RunOutcome) -> Option<Self> {
        let trays = &outcome.trays;
        if trays.is_empty() {
            return None;
        }
        let n = trays.len() as f64;
        let productive: f64 = trays.iter().map(|t| t.productive_s()).sum();
        let nonproductive: f64 = trays.iter().map(|t| t.nonproductive_s()).sum();
        let carried: Vec<f64> = trays
            .iter()
            .filter(|t| t.carried_by == CarriedBy::Carrier)
            .map(|t| t.wait_s)
            .collect();
        let queued: Vec<f64> = trays
            .iter()
            .filter(|t| t.carried_by == CarriedBy::Picker)
            .map(|t| t.station_wait_s)
            .collect();
        let mean_or_0 = |v: &[f64]| {
            if v.is_empty() {
                0.0
            } else {
                v.iter().sum::<f64>() / v.len() as f64
            }
        };
        Some(Self {
            mean_nonproductive_s: nonproductive / n,
            mean_wait_s: mean_or_0(&carried),
            mean_station_wait_s: mean_or_0(&queued),
            efficiency: trays
                .iter()
                .map(|t| t.productive_s() / (t.productive_s() + t.nonproductive_s()))
                .sum::<f64>()
                / n,
            efficiency_pooled: productive / (productive + nonproductive),
            trays: trays.len(),
            trays_per_hour: n / (outcome.block_time_s / 3600.0),
            block_time_s: outcome.block_time_s,
            rejected_pct: 100.0 * trays.iter().filter(|t| t.rejected).count() as f64 / n,
            mean_distance_m: trays.iter().map(|t| t.distance_m).sum::<f64>() / n,
            mean_productive_s: productive / n,
            searches: outcome.searches,
        })
    }
}

/// Monte Carlo means over runs, each with its Student-t 95 % interval.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RobotsReport {
    /// The settings.
    pub setup: RunSetup,
    /// Number of runs.
    pub runs: usize,
    /// ΔT_fe over runs, s.
    pub nonproductive_s: Summary,
    /// ΔT_w over runs, s.
    pub wait_s: Summary,
    /// Mean wait in a station's line of the trays pickers carried, over runs.
    pub station_wait_s: Summary,
    /// E_ff (Peng Eq. 20) over runs.
    pub efficiency: Summary,
    /// Ē (Seyyedhasani Eq. 8) over runs.
    pub efficiency_pooled: Summary,
    /// Full trays per run.
    pub trays: Summary,
    /// Crew trays per hour (Peng Eq. 37).
    pub trays_per_hour: Summary,
    /// Block time, s.
    pub block_time_s: Summary,
    /// Rejected trays, %.
    pub rejected_pct: Summary,
    /// Station to full-tray distance, m.
    pub distance_m: Summary,
    /// Δt_ef, s.
    pub productive_s: Summary,
    /// Relative precision of the mean non-productive time (Peng Ch. 2 §6.2, Eq. 21): the
    /// standard error of the mean over runs divided by the mean. Peng computes it for the
    /// mean wait; the non-productive time is used here because it is the headline figure and
    /// is never zero (an all-manual run has no wait at all).
    pub relative_precision: f64,
    /// Branch and bound's decisions over every run, and those proven optimal.
    pub searches: Searches,
}

impl RobotsReport {
    /// The share of branch and bound's decisions proven optimal, %; `None` without any (the
    /// other policies).
    pub fn proven_optimal_pct(&self) -> Option<f64> {
        let s = self.searches;
        (s.decisions > 0).then(|| 100.0 * s.proven as f64 / s.decisions as f64)
    }
}

/// The number of trays drawn per picker: three times the expected share of the block, and
/// ten more, so no picker runs out (a run that does fails with a message rather than
/// inventing draws).
pub fn trays_per_picker(block: &Block, crew: &CrewDistributions, pickers: usize) -> usize {
    let per_tray_m = crew.pick_s.mean() * crew.pick_speed_m_per_s.mean();
    let block_m = block.furrows as f64 * block.furrow_length_m;
    (3.0 * block_m / (per_tray_m * pickers.max(1) as f64)).ceil() as usize + 10
}

/// The most Monte Carlo runs of one setup a caller may ask for: beyond it a count is a typing
/// mistake rather than a wish for precision (a 95 % interval's half-width falls only with
/// the square root of the runs).
pub const MOST_RUNS: usize = 100_000;

/// Refuses no runs and more than [`MOST_RUNS`].
pub(super) fn check_runs(runs: usize) -> Result<(), SimError> {
    if (1..=MOST_RUNS).contains(&runs) {
        Ok(())
    } else {
        Err(SimError::InvalidSetting(format!(
            "the runs must be from 1 to {MOST_RUNS}, not {runs}"
        )))
    }
}

/// Runs `runs` harvests in parallel (rayon) with seeds `seed`, `seed + 1`, …; run i draws
/// its [`Harvest`] from seed + i for a crew of `pickers`, so every setup given the same seed
/// sees the same harvests. `progress` is called once per finished run.
pub fn monte_carlo(
    block: &Block,
    crew: &CrewDistributions,
    pickers: usize,
    setup: &RunSetup,
    runs: usize,
    seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<RobotsReport, SimError> {
    crew.validate()?;
    check_runs(runs)?;
    let per_picker = trays_per_picker(block, crew, pickers);
    let metrics: Vec<RunMetrics> = (0..runs)
        .into_par_iter()
        .map(|i| {
            let s = seed.wrapping_add(i as u64);
            let harvest = Harvest::draw(crew, pickers, per_picker, s);
            let outcome = run(block, &harvest, setup, s)?;
            progress();
            RunMetrics::of(&outcome)
                .ok_or_else(|| SimError::InvalidCrop("the block gave no full tray".into()))
        })
        .collect::<Result<_, _>>()?;
    Ok(summarise(*setup, &metrics))
}

/// The report of runs already made.
pub fn summarise(setup: RunSetup, metrics: &[RunMetrics]) -> RobotsReport {
    let of = |f: fn(&RunMetrics) -> f64| Summary::of(&metrics.iter().map(f).collect::<Vec<_>>());
    let nonproductive_s = of(|m| m.mean_nonproductive_s);
    let relative_precision = if metrics.len() > 1 && nonproductive_s.mean > 0.0 {
        nonproductive_s.sd / (metrics.len() as f64).sqrt() / nonproductive_s.mean
    } else {
        f64::NAN
    };
    RobotsReport {
        setup,
        runs: metrics.len(),
        nonproductive_s,
        wait_s: of(|m| m.mean_wait_s),
        station_wait_s: of(|m| m.mean_station_wait_s),
        efficiency: of(|m| m.efficiency),
        efficiency_pooled: of(|m| m.efficiency_pooled),
        trays: of(|m| m.trays as f64),
        trays_per_hour: of(|m| m.trays_per_hour),
        block_time_s: of(|m| m.block_time_s),
        rejected_pct: of(|m| m.rejected_pct),
        distance_m: of(|m| m.mean_distance_m),
        productive_s: of(|m| m.mean_productive_s),
        relative_precision,
        searches: Searches {
            decisions: metrics.iter().map(|m| m.searches.decisions).sum(),
            proven: metrics.iter().map(|m| m.searches.proven).sum(),
        },
    }
}
