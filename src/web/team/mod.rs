//! What hangs off a plan's team: the team page with its runner split (simulated in the
//! background, shown as progress and then as the sweep chart and the field plan), here; the
//! team leader's phone page ([`leader`]), the printable plan ([`print`]), the exports
//! ([`downloads`]) and the team's JSON ([`api`]).
//!
//! GET handlers only read: the stored split (`runner_splits`), the transport in use
//! (`db::transport`) and the jobs' status. The split is computed by a job of
//! [`crate::jobs::Jobs`] keyed `runners/PLAN/POSITION`, its CPU work on a blocking thread;
//! when it finishes for a draft, the team's members get their roles, so that publishing
//! carries who runs.
//!
//! Every team page follows the transport in use
//! ([`crate::team::transport::Transport::every_member_picks`]): with runners (or no comparison)
//! it is the runner split's day; with robots or self-transport every member picks, and the
//! page shows no runners, no pickups and the roles of everyone as pickers ([`AllPickView`]).

mod api;
mod downloads;
mod leader;
mod print;

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::header;
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use chrono::NaiveDate;
use serde::Serialize;

use super::auth::{ApiManager, Manager, SignedIn, may_see_team};
use super::error::{ApiError, WebError};
use super::job_page::{self, JobView};
use super::language::Asked;
use super::{AppState, render};
use crate::db::jobs::TeamJob;
use crate::db::names::Names;
use crate::db::plans::{self, KeptState, PlanStatus};
use crate::db::runner_splits::{self, Detail, StoredSplit};
use crate::db::settings;
use crate::db::teams::{self, MemberRole, PlanTeam};
use crate::db::transport::{self, ChosenTransport};
use crate::db::users::{Role, User};
use crate::error::Error;
use crate::export;
use crate::format::hours;
use crate::i18n::Lang;
use crate::jobs::{Followed, Status};
use crate::team::field_plan::{FieldPlan, PickupStint, Stint};
use crate::team::jobs;
use crate::team::split;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/team", get(leader::my_team))
        .route("/team/yesterday", get(leader::yesterday))
        .route("/team/{date}", get(leader::my_team_on))
        .route("/plans/{id}/teams/{position}", get(team_page))
        .route("/plans/{id}/teams/{position}/split", post(start_split))
        .route("/plans/{id}/runners", post(start_all_splits))
        .route("/plans/{id}/print", get(print::print_page))
        .route("/plans/{id}/export.csv", get(downloads::export_csv))
        .route("/plans/{id}/export.xlsx", get(downloads::export_xlsx))
        .route("/api/v1/plans/{id}/teams/{position}", get(api::api_team))
}

/// Starts the split job of a team unless it is already queued or running (on any server).
async fn start_job(state: &AppState, plan_id: i64, position: i32) -> Result<(), WebError> {
    let db = state.db.clone();
    state
        .jobs
        .start(
            TeamJob::RunnerSplit.key(plan_id, position),
            move |progress| jobs::run_split(db, plan_id, position, progress),
        )
        .await?;
    Ok(())
}

/// One member as shown.
struct MemberView {
    worker_id: String,
    name: Option<String>,
    role: MemberRole,
    level: String,
    speed: String,
}

/// The stored split as shown.
struct SplitView {
    stale: bool,
    runners: i32,
    pickers: usize,
    share_percent: String,
    strategy: String,
    seeds: String,
    computed_at: String,
    sweep_svg: String,
    /// The field plan in clock times ([`FieldPlan::starting_at`] the farm's picking start).
    plan: FieldPlan,
    /// When picking starts, `h:mm`.
    start_clock: String,
    /// Whether the printed page lists the runners' condensed pickup sequences.
    print_sequence: bool,
    /// When the split is at an edge of its sweep: what the manager should know.
    advice: Option<&'static str>,
}

/// The team's day when every member picks (robots or self-transport in use).
///
/// The field plan shown is then the runner split's pickers' rows without its runners' part:
/// the auction simulator that makes field plans always plans with at least one runner (its
/// pickers never carry their own trays, `sim::agents::split_roles`), so an every-member-picks
/// plan would need a new mode of that simulator, and the robots' furrow model keeps no
/// per-picker rows. The page says so, names the split's runners as pickers with no rows
/// planned ([`AllPickView::unplanned`]), and takes the expected finish from the transport
/// comparison's block time for the option in use (the robots model), not from the split.
struct AllPickView {
    /// "8 robots carry the trays", "Each picker carries their own trays".
    carrying: String,
    /// When picking starts, `h:mm`.
    start_clock: String,
    /// The start plus the comparison's block time for the option in use, `h:mm`.
    finish_clock: Option<String>,
    /// Members without rows in the split's field plan (its runners, or members added since).
    unplanned: Vec<String>,
}

impl AllPickView {
    fn of(
        chosen: &ChosenTransport,
        team: &PlanTeam,
        plan: Option<&FieldPlan>,
        start_s: f64,
        lang: Lang,
    ) -> Self {
        let carrying = match chosen.transport {
            crate::team::transport::Transport::Robots(r) => lang.t1("carrying-robots", "count", r),
            _ => lang.t("carrying-self"),
        };
        let planned: Vec<&str> = plan
            .map(|p| p.pickers.iter().map(|p| p.worker_id.as_str()).collect())
            .unwrap_or_default();
        AllPickView {
            carrying,
            start_clock: hours(start_s),
            finish_clock: chosen
                .row
                .as_ref()
                .map(|row| hours(start_s + row.block_time_s)),
            unplanned: match plan {
                Some(_) => team
                    .members
                    .iter()
                    .filter(|m| !planned.contains(&m.worker_id.as_str()))
                    .map(|m| m.worker_id.clone())
                    .collect(),
                None => Vec::new(),
            },
        }
    }
}

/// A team with what is known of its split, for the templates.
struct TeamView {
    plan_id: i64,
    position: i32,
    /// The language the team's part of a page is in (on the print page, its leader's).
    lang: Lang,
    date: String,
    day: NaiveDate,
    status: PlanStatus,
    team_leader: String,
    fields: String,
    field_count: usize,
    members: Vec<MemberView>,
    /// The members' display names, for the field plan's pickers and runners.
    names: Names,
    split: Option<SplitView>,
    /// Robots or self-transport in use: every member picks.
    all_pick: Option<AllPickView>,
    /// Appended to element ids: empty on a one-team page, `-POSITION` on the print page.
    anchor: String,
}

fn team_view(
    team: &PlanTeam,
    stored: Option<StoredSplit>,
    chosen: Option<&ChosenTransport>,
    anchor: String,
    picking_start_s: u32,
    lang: Lang,
) -> TeamView {
    let start_s = f64::from(picking_start_s);
    let split = stored.map(|s| {
        let plan = s.field_plan.starting_at(start_s);
        let stale = s.members != team.member_ids();
        SplitView {
            print_sequence: print::room_for_pickup_sequences(&plan),
            advice: split::edge_advice(s.runners, s.members.len()),
            stale,
            runners: s.runners,
            pickers: plan.pickers.len(),
            share_percent: format!("{:.0}", s.runner_share * 100.0),
            strategy: s.strategy.to_string(),
            seeds: format!("{} seeds from {}", s.seed_count, s.first_seed),
            computed_at: s.computed_at,
            sweep_svg: s.sweep_svg,
            plan,
            start_clock: hours(start_s),
        }
    });
    let all_pick = chosen
        .filter(|c| c.transport.every_member_picks())
        .map(|c| AllPickView::of(c, team, split.as_ref().map(|s| &s.plan), start_s, lang));
    // A fresh split says who runs even when the plan was published before it was computed;
    // with robots or self-transport in use nobody runs.
    let runners: Option<Vec<&str>> = if all_pick.is_some() {
        Some(Vec::new())
    } else {
        split
            .as_ref()
            .filter(|s| !s.stale)
            .map(|s| s.plan.runner_ids())
    };
    let members = team
        .members
        .iter()
        .map(|m| MemberView {
            worker_id: m.worker_id.clone(),
            name: m.name.clone(),
            role: match &runners {
                Some(ids) if ids.contains(&m.worker_id.as_str()) => MemberRole::Runner,
                Some(_) => MemberRole::Picker,
                None => m.role,
            },
            level: m.fruit_level.to_string(),
            speed: format!("{:.2}", m.speed_g_per_s),
        })
        .collect();
    TeamView {
        plan_id: team.plan_id,
        position: team.position,
        lang,
        date: team.date.to_string(),
        day: team.date,
        status: team.status,
        team_leader: team.team_leader.clone(),
        fields: team.fields.join(", "),
        field_count: team.fields.len(),
        members,
        names: team
            .members
            .iter()
            .filter_map(|m| Some((m.worker_id.clone(), m.name.clone()?)))
            .collect(),
        split,
        all_pick,
        anchor,
    }
}

#[derive(Template)]
#[template(path = "team_plan.html")]
struct TeamPlanPage {
    signed_in: Option<User>,
    lang: Lang,
    team: TeamView,
    job: JobView,
    manager: bool,
    transport: super::transport::TransportView,
}

async fn load_team(state: &AppState, plan_id: i64, position: i32) -> Result<PlanTeam, WebError> {
    teams::plan_team(&state.db, plan_id, position)
        .await?
        .ok_or(WebError::NotFound)
}

async fn team_page(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    asked: Asked,
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Response, WebError> {
    let kept = plans::team_kept_state(&state.db, plan_id, position)
        .await?
        .ok_or(WebError::NotFound)?;
    let lang = asked.team_page_lang(&user);
    team_response(&state, user, lang, plan_id, position, kept).await
}

/// A team's page for `user`, from memory when neither its plan (at the version `kept` read
/// before anything else of the plan) nor the farm's picking start changed since it was
/// rendered for them, and no job of the team is queued, running or failed (see
/// `page_cache`).
async fn team_response(
    state: &AppState,
    user: User,
    lang: Lang,
    plan_id: i64,
    position: i32,
    kept: KeptState,
) -> Result<Response, WebError> {
    let key = ("team", plan_id, i64::from(position));
    // The page shows clock times from the farm's picking start, so the start is part of
    // what a kept page was rendered from (it is below 86 400).
    let picking_start_s = kept.picking_start_s;
    let version = kept
        .version
        .map(|v| v * 86_400 + i64::from(picking_start_s));
    if kept.jobs_finished
        && let Some(html) = version.and_then(|v| state.pages.get(key, &user, lang, v))
    {
        return Ok(Html(html).into_response());
    }
    let team = load_team(state, plan_id, position).await?;
    may_see_team(&user, team.status, &team.team_leader)?;
    let page = team_plan_page(state, user.clone(), lang, team, picking_start_s).await?;
    let html = Bytes::from(render(&page)?.0);
    if let Some(version) = version
        && page.job.running.is_none()
        && page.job.failed.is_none()
        && jobs_idle(state, plan_id, position).await?
    {
        state.pages.insert(key, &user, lang, version, html.clone());
    }
    Ok(Html(html).into_response())
}

/// Whether no split or transport job of the team is queued, running or failed (one query).
async fn jobs_idle(state: &AppState, plan_id: i64, position: i32) -> Result<bool, WebError> {
    let keys = [
        TeamJob::RunnerSplit.key(plan_id, position),
        TeamJob::Transport.key(plan_id, position),
    ];
    let statuses = state.jobs.statuses_of(&keys).await?;
    Ok(statuses.values().all(|status| *status == Status::Finished))
}

async fn team_plan_page(
    state: &AppState,
    user: User,
    lang: Lang,
    team: PlanTeam,
    picking_start_s: u32,
) -> Result<TeamPlanPage, WebError> {
    let manager = user.role == Role::Manager;
    let detail = if manager {
        Detail::Full
    } else {
        Detail::FieldPlan
    };
    let key = TeamJob::RunnerSplit.key(team.plan_id, team.position);
    let mut stored = runner_splits::find(&state.db, team.plan_id, team.position, detail).await?;
    let mut job = job_page::followed(state, &key).await?;
    let status = |job: &Option<Followed>| job.as_ref().map(|j| j.status.clone());
    if stored.is_none() && status(&job) == Some(Status::Finished) {
        // The job stored its split between the two reads (it stores before it finishes).
        stored = runner_splits::find(&state.db, team.plan_id, team.position, detail).await?;
    }
    if !manager && stored.is_none() && !matches!(status(&job), Some(Status::Failed { .. })) {
        // A team leader's first look at a plan whose split nobody ran: prepare it now.
        start_job(state, team.plan_id, team.position).await?;
        job = job_page::followed(state, &key).await?;
    }
    let what = if manager {
        "Simulating the runner split".to_owned()
    } else {
        lang.t("team-preparing")
    };
    let transport = super::transport::view(state, &team, manager, lang).await?;
    Ok(TeamPlanPage {
        lang,
        team: team_view(
            &team,
            stored,
            transport.chosen.as_ref(),
            String::new(),
            picking_start_s,
            lang,
        ),
        transport,
        job: JobView::new(lang, what, key, job),
        manager,
        signed_in: Some(user),
    })
}

async fn start_split(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Response, WebError> {
    load_team(&state, plan_id, position).await?;
    start_job(&state, plan_id, position).await?;
    Ok(Redirect::to(&format!("/plans/{plan_id}/teams/{position}")).into_response())
}

async fn start_all_splits(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    let positions = teams::team_positions(&state.db, plan_id).await?;
    if positions.is_empty() {
        return Err(WebError::NotFound);
    }
    for position in positions {
        start_job(&state, plan_id, position).await?;
    }
    Ok(Redirect::to(&format!("/plans/{plan_id}")).into_response())
}
