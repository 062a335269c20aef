//! A planned team's background jobs on [`crate::jobs::Jobs`]: its runner split and its
//! transport comparison, keyed by [`crate::db::jobs::TeamJob`] (`runners/PLAN/POSITION`, `transport/…`). Each
//! loads the team on its largest field from the store, computes on a blocking thread (CPU,
//! seconds), draws its own chart and stores the result with the plan; pages only read it.
//! `harvest simulate --plan-date D --team L --store` sweeps with its own options and stores
//! through [`store_split`] the same way.
//!
//! The web's settings of both jobs (seeds, strategy, runs) live here, not in the domain.

use std::sync::Arc;

use sim::{Simulator, Strategy, SweepReport};

use super::split::{self, SplitResult};
use super::transport::{CompareOptions, Comparison, ROBOT_COUNTS, compare};
use super::{PlannedTeamField, TeamError};
use crate::db::runner_splits::{self, Detail};
use crate::db::{Db, plans, transport};
use crate::error::{Error, Result};
use crate::jobs::Progress;

/// Seeds per split in the web's background job. The CLI's default is 20; five keep a team of
/// 30 under about 10 s on one core of a small machine (a 27-worker team takes about 3.5 s in
/// a debug build) while the 95 % intervals stay a few per cent of the mean.
pub const SPLIT_SEEDS: u64 = 5;

/// The first seed of both jobs (as the CLI's default `--seed 1`).
pub const FIRST_SEED: u64 = 1;

/// Monte Carlo runs per option in the web's comparison: 20 keep a team of 30 on a 100-furrow
/// field within seconds on the shared 2-core machine, and the options' block times differ by
/// far more than their 95 % intervals.
pub const TRANSPORT_RUNS: usize = 20;

/// The strategy the web's split sweeps with: the CLI's defaults (SSI pickers, runners
/// scheduled whilst scheduling picking, OSI runners).
pub fn split_strategy() -> Strategy {
    Strategy::new(
        sim::PickerMechanism::Ssi,
        sim::RunnerMode::W,
        sim::RunnerMechanism::Osi,
    )
}

/// The seeds of the web's split.
pub fn split_seeds() -> Vec<u64> {
    (0..SPLIT_SEEDS).map(|i| FIRST_SEED + i).collect()
}

/// What the web's comparison compares: [`ROBOT_COUNTS`], [`TRANSPORT_RUNS`] from
/// [`FIRST_SEED`], and the stored split's runners (`None`: the best of a few counts).
pub fn transport_options(runners: Option<usize>) -> CompareOptions {
    CompareOptions {
        runners,
        robots: ROBOT_COUNTS.to_vec(),
        runs: TRANSPORT_RUNS,
        first_seed: FIRST_SEED,
    }
}

/// A team that cannot be simulated is the request's to mend (a field map to import, a
/// weight to give), as [`Error::Invalid`].
impl From<TeamError> for Error {
    fn from(error: TeamError) -> Error {
        Error::Invalid(error.to_string())
    }
}

/// The sweep chart of a finished sweep, SVG.
fn sweep_chart(report: &SweepReport) -> std::result::Result<String, String> {
    crate::charts::sweep_svg(&report.points, &report.recommendation).map_err(|e| e.to_string())
}

/// Summarises a finished sweep of `planned` (the recommendation, the field plan at it), draws
/// its chart and stores both with the plan, which marks who runs (see
/// [`runner_splits::store`]).
pub async fn store_split(
    db: &Db,
    planned: &PlannedTeamField,
    sim: &Simulator,
    report: &SweepReport,
    seeds: &[u64],
) -> Result<SplitResult> {
    let split = split::summarise(sim, planned, report, seeds)?;
    let chart = sweep_chart(report).map_err(Error::Invalid)?;
    runner_splits::store(db, planned.plan_id, planned.position, &split, &chart).await?;
    Ok(split)
}

/// The first step of both jobs: the team on its largest field. `job` names the job in the
/// log and on the page; a store failure is logged and the page says so in a sentence.
async fn load_team(
    db: &Db,
    plan_id: i64,
    position: i32,
    job: &'static str,
) -> std::result::Result<PlannedTeamField, String> {
    plans::planned_team_at(db, plan_id, position)
        .await
        .map_err(logged(plan_id, position, job))?
        .ok_or_else(|| "the team has no field with an estimated yield for the day".to_owned())
}

/// Logs a job's store failure and gives the page's sentence for it.
fn logged(plan_id: i64, position: i32, job: &'static str) -> impl Fn(Error) -> String {
    move |e| {
        tracing::error!(plan_id, position, error = %e, "{job} failed");
        format!("the {job} could not be computed; it has been logged")
    }
}

/// The web's split of the team at `position` of plan `plan_id`: the web's seeds and
/// strategy, progress counted per run. The error is a sentence for the page; a store failure
/// is logged.
pub async fn run_split(
    db: Db,
    plan_id: i64,
    position: i32,
    progress: Arc<Progress>,
) -> std::result::Result<(), String> {
    const JOB: &str = "runner split";
    let planned = load_team(&db, plan_id, position, JOB).await?;
    let (split, chart) = tokio::task::spawn_blocking(move || sweep(&planned, &progress))
        .await
        .map_err(|e| format!("the simulation stopped: {e}"))??;
    runner_splits::store(&db, plan_id, position, &split, &chart)
        .await
        .map_err(logged(plan_id, position, JOB))
}

/// The web's sweep of a planned team (every default runner count and past an edge where the
/// best is, the web's strategy and seeds), its summary and its chart.
fn sweep(
    planned: &PlannedTeamField,
    progress: &Progress,
) -> std::result::Result<(SplitResult, String), String> {
    let scenario = split::scenario(planned, None).map_err(|e| e.to_string())?;
    let sim = Simulator::new(scenario).map_err(|e| e.to_string())?;
    let counts = sim::default_runner_counts(sim.team_size());
    let seeds = split_seeds();
    let strategies = [split_strategy()];
    // Past the edges of the count list until the time rises: never recommend an edge.
    let report = sim::sweep_past_edges(
        &sim,
        &counts,
        &strategies,
        &seeds,
        &|runs| progress.set_total(runs as u64),
        &|| progress.step(),
    )
    .map_err(|e| e.to_string())?;
    let split = split::summarise(&sim, planned, &report, &seeds).map_err(|e| e.to_string())?;
    Ok((split, sweep_chart(&report)?))
}

/// The runner count of the team's stored split, when it was computed for today's members.
pub async fn split_runners(db: &Db, planned: &PlannedTeamField) -> Result<Option<usize>> {
    let stored =
        runner_splits::find(db, planned.plan_id, planned.position, Detail::FieldPlan).await?;
    let mut members = planned.worker_ids.clone();
    members.sort();
    Ok(stored
        .filter(|s| s.members == members)
        .and_then(|s| usize::try_from(s.runners).ok()))
}

/// The comparison and its chart, on the caller's thread (seconds of CPU).
pub fn compare_with_chart(
    planned: &PlannedTeamField,
    options: &CompareOptions,
    progress: &(dyn Fn() + Sync),
) -> std::result::Result<(Comparison, String), String> {
    let comparison = compare(planned, options, progress).map_err(|e| e.to_string())?;
    let chart = crate::charts::transport_comparison_svg(&comparison).map_err(|e| e.to_string())?;
    Ok((comparison, chart))
}

/// The web's comparison for the team at `position` of plan `plan_id`: the web's runs and
/// seeds, progress counted per run. The error is a sentence for the page; a store failure is
/// logged.
pub async fn run_transport(
    db: Db,
    plan_id: i64,
    position: i32,
    progress: Arc<Progress>,
) -> std::result::Result<(), String> {
    const JOB: &str = "transport comparison";
    let failed = logged(plan_id, position, JOB);
    let planned = load_team(&db, plan_id, position, JOB).await?;
    let options = transport_options(split_runners(&db, &planned).await.map_err(&failed)?);
    progress.set_total(options.total_runs(planned.worker_ids.len()) as u64);
    let (comparison, chart) = tokio::task::spawn_blocking(move || {
        compare_with_chart(&planned, &options, &|| progress.step())
    })
    .await
    .map_err(|e| format!("the comparison stopped: {e}"))??;
    transport::store(&db, plan_id, position, &comparison, &chart)
        .await
        .map_err(&failed)
}
