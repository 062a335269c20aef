//! A planned team's transport comparison on its page: the manager's "Compare transport"
//! starts a job of [`crate::jobs::Jobs`] keyed `transport/PLAN/POSITION` ([`transport_job`]);
//! the page reads only the stored comparison (a table of self-transport, the runner split and
//! each robot count, with its chart, "out of date" after the team changed) and the job's
//! status; the team leader's page shows the chosen transport in one line.

use axum::Router;
use axum::extract::{Path, State};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::post;

use super::AppState;
use super::auth::Manager;
use super::error::WebError;
use crate::db::teams::{self, PlanTeam};
use crate::db::transport;
use crate::format::{hours, instant};
use crate::jobs::Status;
use crate::transport_job;

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/plans/{id}/teams/{position}/transport", post(start))
}

/// One option as shown.
pub(super) struct RowView {
    pub(super) label: String,
    pub(super) pickers: usize,
    pub(super) trays_per_hour: String,
    pub(super) block_time: String,
    pub(super) nonproductive_s: String,
    pub(super) wait_s: String,
    pub(super) best: bool,
}

/// The stored comparison as a manager sees it.
pub(super) struct TableView {
    pub(super) rows: Vec<RowView>,
    pub(super) runners_from_split: bool,
    pub(super) runs: usize,
    pub(super) computed_at: String,
    pub(super) chart_svg: String,
}

/// What the team page shows of the comparison.
pub(super) struct TransportView {
    /// The job is queued or running: "done of total runs".
    pub(super) running: Option<String>,
    /// The last job failed with this.
    pub(super) failed: Option<String>,
    /// The chosen transport (the comparison's best), or "self-transport" when none was run.
    pub(super) chosen: String,
    /// Whether the team changed since it was computed.
    pub(super) stale: bool,
    /// For a manager: the table and chart.
    pub(super) table: Option<TableView>,
}

/// The comparison part of `team`'s page: the whole table for a manager, the chosen transport
/// for a team leader.
pub(super) async fn view(
    state: &AppState,
    team: &PlanTeam,
    manager: bool,
) -> Result<TransportView, WebError> {
    let key = transport_job::key(team.plan_id, team.position);
    let status = state.jobs.status(&key).await?;
    let (running, failed) = match status {
        Some(Status::Queued) => (Some("waiting for its turn".to_owned()), None),
        Some(Status::Running { done, total }) => (Some(format!("{done} of {total} runs")), None),
        Some(Status::Failed { message }) => (None, Some(message)),
        Some(Status::Finished) | None => (None, None),
    };
    let members = team.member_ids();
    if !manager {
        let chosen = transport::chosen(&state.db, team.plan_id, team.position).await?;
        return Ok(TransportView {
            running,
            failed,
            stale: chosen.as_ref().is_some_and(|c| c.members != members),
            chosen: chosen.map_or_else(|| "self-transport".to_owned(), |c| c.best),
            table: None,
        });
    }
    let Some(stored) = transport::find(&state.db, team.plan_id, team.position).await? else {
        return Ok(TransportView {
            running,
            failed,
            stale: false,
            chosen: "self-transport".to_owned(),
            table: None,
        });
    };
    let comparison = &stored.comparison;
    let best = comparison.best().map(|row| row.transport);
    let rows = comparison
        .rows
        .iter()
        .map(|row| RowView {
            label: row.transport.label(),
            pickers: row.pickers,
            trays_per_hour: format!(
                "{:.1} ({:.1}–{:.1})",
                row.trays_per_hour, row.trays_per_hour_ci95[0], row.trays_per_hour_ci95[1]
            ),
            block_time: hours(row.block_time_s),
            nonproductive_s: format!("{:.0}", row.mean_nonproductive_s),
            wait_s: format!("{:.0}", row.mean_wait_s),
            best: Some(row.transport) == best,
        })
        .collect();
    Ok(TransportView {
        running,
        failed,
        stale: comparison.members != members,
        chosen: stored.best.clone(),
        table: Some(TableView {
            rows,
            runners_from_split: comparison.runners_from_split,
            runs: comparison.runs,
            computed_at: instant(&stored.computed_at),
            chart_svg: stored.chart_svg,
        }),
    })
}

async fn start(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Response, WebError> {
    teams::plan_team(&state.db, plan_id, position)
        .await?
        .ok_or(WebError::NotFound)?;
    let db = state.db.clone();
    state
        .jobs
        .start(transport_job::key(plan_id, position), move |progress| {
            transport_job::run(db, plan_id, position, progress)
        })
        .await?;
    Ok(Redirect::to(&format!("/plans/{plan_id}/teams/{position}")).into_response())
}
