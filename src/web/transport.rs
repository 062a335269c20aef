//! A planned team's transport comparison on its page: the manager's "Compare transport"
//! starts a job of [`crate::jobs::Jobs`] keyed `transport/PLAN/POSITION` ([`crate::team::jobs`]);
//! the page reads only the stored comparison (a table of self-transport, the runner split and
//! each robot count, with its chart, "out of date" after the team changed) and the job's
//! status. Each row has a "Use this" (`POST …/transport/choice`, managers only): the transport
//! in use is the manager's choice, else the comparison's recommendation (by cost and the
//! picked-by time, [`crate::team::costs`]; the fastest without costs), and the team pages follow
//! it ([`crate::team::transport::Transport::every_member_picks`]); the team leader's page says it in
//! one line.

use axum::Form;
use axum::Router;
use axum::extract::{Path, State};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::post;
use serde::Deserialize;

use super::AppState;
use super::auth::Manager;
use super::error::WebError;
use crate::db::jobs::TeamJob;
use crate::db::teams::{self, PlanTeam};
use crate::db::transport::{self, ChosenTransport};
use crate::format::{hours, instant};
use crate::i18n::Lang;

/// A time of day, `H:MM`.
fn clock(seconds_after_midnight: u32) -> String {
    hours(f64::from(seconds_after_midnight))
}
use super::job_page::{self, JobView};
use crate::team::jobs;
use crate::team::transport::Transport;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/plans/{id}/teams/{position}/transport", post(start))
        .route(
            "/plans/{id}/teams/{position}/transport/choice",
            post(choose),
        )
}

/// One option as shown.
pub(super) struct RowView {
    pub(super) label: String,
    pub(super) pickers: usize,
    pub(super) trays_per_hour: String,
    pub(super) block_time: String,
    pub(super) nonproductive_s: String,
    pub(super) wait_s: String,
    /// Its cost when priced: pickers and runners, robots, per kg, and whether it finishes by
    /// the picked-by time ("yes", "no", or "—" without one).
    pub(super) cost: Option<CostView>,
    /// The recommended option.
    pub(super) recommended: bool,
    /// The transport in use (the manager's choice, else the recommended).
    pub(super) in_use: bool,
    /// The option as the "Use this" form posts it: [`Transport::kind`] and its count.
    pub(super) kind: &'static str,
    pub(super) carriers: usize,
}

/// An option's cost as shown, to the penny.
pub(super) struct CostView {
    pub(super) labour: String,
    pub(super) robots: String,
    pub(super) per_kg: String,
    pub(super) in_time: &'static str,
}

/// The stored comparison as a manager sees it.
pub(super) struct TableView {
    pub(super) rows: Vec<RowView>,
    pub(super) runners_from_split: bool,
    pub(super) runs: usize,
    pub(super) computed_at: String,
    pub(super) chart_svg: String,
    /// The recommended option, e.g. "4 robots".
    pub(super) recommended: String,
    /// Why: "the cheapest that finishes by the picked-by time", or the fastest without costs.
    pub(super) reason: String,
    /// What the options are priced with, when they are: "picked by 11:30, over 612 kg".
    pub(super) priced: Option<String>,
    /// "chosen by ana on …" when a manager chose; `None` while the recommended is in use.
    pub(super) chosen_by: Option<String>,
}

/// What the team page shows of the comparison.
pub(super) struct TransportView {
    /// The comparison's job: followed while it runs, or why it failed.
    pub(super) job: JobView,
    /// The transport in use (the manager's choice, else the comparison's fastest), or `None`
    /// when no comparison was run (the runner split is then the plan).
    pub(super) chosen: Option<ChosenTransport>,
    /// The transport in use as the page's language says it ("2 runners").
    pub(super) chosen_label: String,
    /// Whether the team changed since it was computed.
    pub(super) stale: bool,
    /// For a manager: the table and chart.
    pub(super) table: Option<TableView>,
}

/// `transport` in `lang`: "self-transport", "2 runners", "1 robot".
pub(super) fn label(lang: Lang, transport: Transport) -> String {
    match transport {
        Transport::SelfTransport => lang.t("transport-self"),
        Transport::Runners(count) => lang.t1("count-runners", "count", count),
        Transport::Robots(count) => lang.t1("count-robots", "count", count),
    }
}

/// The comparison part of `team`'s page: the whole table for a manager, the transport in use
/// for a team leader.
pub(super) async fn view(
    state: &AppState,
    team: &PlanTeam,
    manager: bool,
    lang: Lang,
) -> Result<TransportView, WebError> {
    let key = TeamJob::Transport.key(team.plan_id, team.position);
    let what = if manager {
        "Comparing transport".to_owned()
    } else {
        lang.t("team-working-transport")
    };
    let job = JobView::new(
        lang,
        what,
        key.clone(),
        job_page::followed(state, &key).await?,
    );
    let members = team.member_ids();
    if !manager {
        let chosen = transport::chosen(&state.db, team.plan_id, team.position).await?;
        return Ok(TransportView {
            job,
            stale: chosen.as_ref().is_some_and(|c| c.members != members),
            chosen_label: chosen
                .as_ref()
                .map(|c| label(lang, c.transport))
                .unwrap_or_default(),
            chosen,
            table: None,
        });
    }
    let Some(stored) = transport::find(&state.db, team.plan_id, team.position).await? else {
        return Ok(TransportView {
            job,
            stale: false,
            chosen: None,
            chosen_label: String::new(),
            table: None,
        });
    };
    let chosen = stored.chosen();
    let comparison = &stored.comparison;
    let pricing = stored.pricing.as_ref();
    let (recommended, reason) = comparison
        .recommended(pricing)
        .map(|(i, reason)| (Some(comparison.rows[i].transport), reason))
        .unwrap_or_default();
    let in_use = chosen.as_ref().map(|c| c.transport);
    let pounds = |pence: f64| format!("£{:.2}", pence / 100.0);
    let rows = comparison
        .rows
        .iter()
        .map(|row| RowView {
            cost: pricing.map(|pricing| {
                let cost = pricing.cost(&row.candidate());
                CostView {
                    labour: pounds(cost.labour_pence),
                    robots: pounds(cost.robot_pence),
                    per_kg: pounds(cost.per_kg_pence),
                    in_time: match cost.finishes_by_deadline {
                        Some(true) => "yes",
                        Some(false) => "no",
                        None => "—",
                    },
                }
            }),
            label: row.transport.label(),
            pickers: row.pickers,
            trays_per_hour: format!(
                "{:.1} ({:.1}–{:.1})",
                row.trays_per_hour, row.trays_per_hour_ci95[0], row.trays_per_hour_ci95[1]
            ),
            block_time: hours(row.block_time_s),
            nonproductive_s: format!("{:.0}", row.mean_nonproductive_s),
            wait_s: format!("{:.0}", row.mean_wait_s),
            recommended: Some(row.transport) == recommended,
            in_use: Some(row.transport) == in_use,
            kind: row.transport.kind(),
            carriers: row.transport.carrier_count(),
        })
        .collect();
    Ok(TransportView {
        job,
        stale: comparison.members != members,
        chosen_label: chosen
            .as_ref()
            .map(|c| label(lang, c.transport))
            .unwrap_or_default(),
        chosen,
        table: Some(TableView {
            rows,
            runners_from_split: comparison.runners_from_split,
            runs: comparison.runs,
            computed_at: instant(&stored.computed_at),
            chart_svg: stored.chart_svg.clone(),
            recommended: recommended.map(|t| t.label()).unwrap_or_default(),
            reason,
            priced: pricing.map(|p| {
                let by = p
                    .costs
                    .picked_by_s
                    .map_or("no picked-by time".to_owned(), |s| {
                        format!("picked by {}", clock(s))
                    });
                format!(
                    "from {} with {by}, over the field's {:.0} kg",
                    clock(p.start_s),
                    p.kg
                )
            }),
            chosen_by: stored
                .choice
                .as_ref()
                .map(|c| format!("chosen by {} on {}", c.chosen_by, instant(&c.chosen_at))),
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
        .start(TeamJob::Transport.key(plan_id, position), move |progress| {
            jobs::run_transport(db, plan_id, position, progress)
        })
        .await?;
    Ok(Redirect::to(&format!("/plans/{plan_id}/teams/{position}")).into_response())
}

/// A row's "Use this": the option's kind and count.
#[derive(Deserialize)]
struct ChoiceForm {
    kind: String,
    carriers: usize,
}

/// `POST /plans/{id}/teams/{position}/transport/choice`: the manager chooses one of the
/// compared options (400 for one that is not in the stored comparison).
async fn choose(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path((plan_id, position)): Path<(i64, i32)>,
    Form(form): Form<ChoiceForm>,
) -> Result<Response, WebError> {
    teams::plan_team(&state.db, plan_id, position)
        .await?
        .ok_or(WebError::NotFound)?;
    let transport = Transport::from_kind(&form.kind, form.carriers).ok_or_else(|| {
        crate::error::Error::Invalid(format!(
            "{} {:?} is not a transport",
            form.carriers, form.kind
        ))
    })?;
    transport::choose(&state.db, plan_id, position, transport, &user.login).await?;
    Ok(Redirect::to(&format!("/plans/{plan_id}/teams/{position}#transport")).into_response())
}
