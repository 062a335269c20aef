//! A planned team's runner split as one job: load the team on its largest field from the
//! store, sweep the runner shares (CPU, seconds, on a blocking thread), and store the sweep,
//! its chart and the field plan with the plan. The web runs it in the background on
//! [`crate::jobs::Jobs`]; `harvest simulate --plan-date D --team L --store` sweeps with its own
//! options and stores through [`store`] the same way.

use std::sync::Arc;

use sim::{Simulator, SweepReport};

use crate::db::{Db, plans, runner_splits};
use crate::error::Result;
use crate::jobs::Progress;
use crate::runner_split::{self, PlannedTeamField, SplitResult};

/// The start of every split job's key on [`crate::jobs::Jobs`].
pub const KEY_PREFIX: &str = "runners/";

/// The key of the split job of a plan's team: `runners/PLAN/POSITION`.
pub fn key(plan_id: i64, position: i32) -> String {
    format!("{}{position}", plan_prefix(plan_id))
}

/// The start of the keys of every split job of a plan.
pub fn plan_prefix(plan_id: i64) -> String {
    format!("{KEY_PREFIX}{plan_id}/")
}

/// Summarises a finished sweep of `planned` (the recommendation, its chart, the field plan at
/// it) and stores it with the plan, which marks who runs (see [`runner_splits::store`]).
pub async fn store(
    db: &Db,
    planned: &PlannedTeamField,
    sim: &Simulator,
    report: &SweepReport,
    seeds: &[u64],
) -> Result<SplitResult> {
    let split = runner_split::summarise(sim, planned, report, seeds)
        .map_err(crate::error::Error::Invalid)?;
    runner_splits::store(db, planned.plan_id, planned.position, &split).await?;
    Ok(split)
}

/// The first step of a planned team's background job (its split, its transport comparison):
/// the team on its largest field. `job` names the job in the log and on the page; a store
/// failure is logged and the page says so in a sentence.
pub(crate) async fn load_team(
    db: &Db,
    plan_id: i64,
    position: i32,
    job: &'static str,
) -> Result<PlannedTeamField, String> {
    plans::planned_team_at(db, plan_id, position)
        .await
        .map_err(logged(plan_id, position, job))?
        .ok_or_else(|| "the team has no field with an estimated yield for the day".to_owned())
}

/// Logs a job's store failure and gives the page's sentence for it.
pub(crate) fn logged(
    plan_id: i64,
    position: i32,
    job: &'static str,
) -> impl Fn(crate::error::Error) -> String {
    move |e| {
        tracing::error!(plan_id, position, error = %e, "{job} failed");
        format!("the {job} could not be computed; it has been logged")
    }
}

/// The web's job for the team at `position` of plan `plan_id`: the web's seeds and strategy,
/// progress counted per run. The error is a sentence for the page; a store failure is logged.
pub async fn run(
    db: Db,
    plan_id: i64,
    position: i32,
    progress: Arc<Progress>,
) -> Result<(), String> {
    let planned = load_team(&db, plan_id, position, "runner split").await?;
    let split = tokio::task::spawn_blocking(move || simulate(&planned, &progress))
        .await
        .map_err(|e| format!("the simulation stopped: {e}"))??;
    runner_splits::store(&db, plan_id, position, &split)
        .await
        .map_err(logged(plan_id, position, "runner split"))
}

/// The web's sweep of a planned team (every default runner count and past an edge where the
/// best is, the default strategy, the web's seeds) and its summary.
fn simulate(planned: &PlannedTeamField, progress: &Progress) -> Result<SplitResult, String> {
    let scenario = runner_split::scenario(planned, None)?;
    let sim = Simulator::new(scenario).map_err(|e| e.to_string())?;
    let counts = sim::default_runner_counts(sim.team_size());
    let seeds = runner_split::web_seeds();
    let strategies = [runner_split::default_strategy()];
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
    runner_split::summarise(&sim, planned, &report, &seeds)
}
