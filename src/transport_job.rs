//! A planned team's transport comparison as one job: load the team on its largest field and
//! its stored runner split from the store, compare self-transport, the split's runners and
//! robots (CPU, seconds, on a blocking thread), and store the table and its chart with the
//! plan. The web runs it in the background on [`crate::jobs::Jobs`].

use std::sync::Arc;

use crate::db::runner_splits::{self, Detail};
use crate::db::{Db, transport};
use crate::jobs::Progress;
use crate::runner_split::PlannedTeamField;
use crate::transport::{CompareOptions, Comparison, compare};

/// The start of every comparison job's key on [`crate::jobs::Jobs`].
pub const KEY_PREFIX: &str = "transport/";

/// The key of the comparison job of a plan's team: `transport/PLAN/POSITION`.
pub fn key(plan_id: i64, position: i32) -> String {
    format!("{KEY_PREFIX}{plan_id}/{position}")
}

/// The runner count of the team's stored split, when it was computed for today's members.
pub async fn split_runners(
    db: &Db,
    planned: &PlannedTeamField,
) -> crate::error::Result<Option<usize>> {
    let stored =
        runner_splits::find(db, planned.plan_id, planned.position, Detail::FieldPlan).await?;
    let mut members = planned.worker_ids.clone();
    members.sort();
    Ok(stored
        .filter(|s| s.members == members)
        .and_then(|s| usize::try_from(s.runners).ok()))
}

/// The comparison and its chart, on the caller's thread (seconds of CPU).
pub fn compute(
    planned: &PlannedTeamField,
    options: &CompareOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<(Comparison, String), String> {
    let comparison = compare(planned, options, progress)?;
    let chart = crate::charts::transport_comparison_svg(&comparison).map_err(|e| e.to_string())?;
    Ok((comparison, chart))
}

/// The web's job for the team at `position` of plan `plan_id`: the web's runs and seeds,
/// progress counted per run. The error is a sentence for the page; a store failure is logged.
pub async fn run(
    db: Db,
    plan_id: i64,
    position: i32,
    progress: Arc<Progress>,
) -> Result<(), String> {
    let failed = crate::split_job::logged(plan_id, position, "transport comparison");
    let planned =
        crate::split_job::load_team(&db, plan_id, position, "transport comparison").await?;
    let options = CompareOptions::web(split_runners(&db, &planned).await.map_err(&failed)?);
    progress.set_total(options.total_runs(planned.worker_ids.len()) as u64);
    let (comparison, chart) =
        tokio::task::spawn_blocking(move || compute(&planned, &options, &|| progress.step()))
            .await
            .map_err(|e| format!("the comparison stopped: {e}"))??;
    transport::store(&db, plan_id, position, &comparison, &chart)
        .await
        .map_err(&failed)
}
