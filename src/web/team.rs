//! What hangs off a plan's team: the team page with its runner split (simulated in the
//! background, shown as progress and then as the sweep chart and the field plan), the team
//! leader's phone page, the printable plan and the exports.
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

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Path, State};
use axum::http::header;
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use chrono::NaiveDate;
use serde::Serialize;

use super::auth::{ApiManager, Manager, SignedIn};
use super::error::{ApiError, WebError};
use super::{AppState, render};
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
use crate::jobs::Status;
use crate::team::field_plan::{FieldPlan, PickupStint, Stint};
use crate::team::{jobs, split};

/// Published teams listed in a manager's chooser on `/team`.
const CHOOSER_LENGTH: i64 = 50;

/// What one printed A4 page of a team holds at 8 pt, in table lines of about
/// [`PRINT_LINE_CHARS`] characters, leaving room for the headings (measured in Chromium with
/// the sample day's teams, and kept on the safe side).
const PRINT_PAGE_LINES: usize = 76;
/// Characters per printed table line (a line of a picker's rows holds ~110, less the
/// picker's name before it).
const PRINT_LINE_CHARS: usize = 85;
/// Lines of a printed team's headings, hints and table heads.
const PRINT_FIXED_LINES: usize = 9;

/// Printed lines of a wrapped list of `labels` joined by ` · `.
fn printed_lines(labels: impl Iterator<Item = String>) -> usize {
    let chars: usize = labels.map(|label| label.chars().count() + 3).sum();
    chars.div_ceil(PRINT_LINE_CHARS).max(1)
}

/// Does the printed page have room for each runner's pickups in order (condensed into
/// stints)? A team of ~30 has runners taking ~120 trays each from every picker in turn,
/// which hardly condense: their page gives each runner's summary and says where the order is.
fn room_for_pickup_sequences(plan: &FieldPlan) -> bool {
    let pickers: usize = plan
        .pickers
        .iter()
        .map(|p| printed_lines(p.stints().iter().map(Stint::label)))
        .sum();
    let runners: usize = plan
        .runners
        .iter()
        .map(|r| 1 + printed_lines(r.stints().iter().map(PickupStint::label)))
        .sum();
    PRINT_FIXED_LINES + pickers + runners <= PRINT_PAGE_LINES
}

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/team", get(my_team))
        .route("/team/{date}", get(my_team_on))
        .route("/plans/{id}/teams/{position}", get(team_page))
        .route("/plans/{id}/teams/{position}/split", post(start_split))
        .route("/plans/{id}/runners", post(start_all_splits))
        .route("/plans/{id}/print", get(print_page))
        .route("/plans/{id}/export.csv", get(export_csv))
        .route("/plans/{id}/export.xlsx", get(export_xlsx))
        .route("/api/v1/plans/{id}/teams/{position}", get(api_team))
}

/// Starts the split job of a team unless it is already queued or running (on any server).
async fn start_job(state: &AppState, plan_id: i64, position: i32) -> Result<(), WebError> {
    let db = state.db.clone();
    state
        .jobs
        .start(jobs::split_key(plan_id, position), move |progress| {
            jobs::run_split(db, plan_id, position, progress)
        })
        .await?;
    Ok(())
}

/// May `user` see this team? Managers always; a team leader only their own team's
/// published plan.
fn may_see(user: &User, team: &PlanTeam) -> Result<(), WebError> {
    match user.role {
        Role::Manager => Ok(()),
        Role::TeamLeader
            if team.status == PlanStatus::Published
                && user.team_leader.as_deref() == Some(team.team_leader.as_str()) =>
        {
            Ok(())
        }
        Role::TeamLeader => Err(WebError::Forbidden(
            "This plan is not one of your team's published plans.",
        )),
    }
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
    ) -> Self {
        let carrying = match chosen.transport {
            crate::team::transport::Transport::Robots(1) => "1 robot carries the trays".to_owned(),
            crate::team::transport::Transport::Robots(r) => format!("{r} robots carry the trays"),
            _ => "Each picker carries their own trays".to_owned(),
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
    date: String,
    status: PlanStatus,
    team_leader: String,
    fields: String,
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
) -> TeamView {
    let start_s = f64::from(picking_start_s);
    let split = stored.map(|s| {
        let plan = s.field_plan.starting_at(start_s);
        let stale = s.members != team.member_ids();
        SplitView {
            print_sequence: room_for_pickup_sequences(&plan),
            advice: split::edge_advice(s.runners, s.members.len()),
            stale,
            runners: s.runners,
            pickers: plan.pickers.len(),
            share_percent: format!("{:.0}", s.runner_share * 100.0),
            strategy: s.strategy,
            seeds: format!("{} seeds from {}", s.seed_count, s.first_seed),
            computed_at: s.computed_at,
            sweep_svg: s.sweep_svg,
            plan,
            start_clock: hours(start_s),
        }
    });
    let all_pick = chosen
        .filter(|c| c.transport.every_member_picks())
        .map(|c| AllPickView::of(c, team, split.as_ref().map(|s| &s.plan), start_s));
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
        date: team.date.to_string(),
        status: team.status,
        team_leader: team.team_leader.clone(),
        fields: team.fields.join(", "),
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

/// The job's status as shown.
struct JobView {
    /// Queued or running: "done of total".
    running: Option<String>,
    /// The last run failed with this.
    failed: Option<String>,
}

fn job_view(status: Option<Status>) -> JobView {
    match status {
        Some(Status::Queued) => JobView {
            running: Some("waiting for its turn".into()),
            failed: None,
        },
        Some(Status::Running { done, total }) => JobView {
            running: Some(format!("{done} of {total} runs")),
            failed: None,
        },
        Some(Status::Failed { message }) => JobView {
            running: None,
            failed: Some(message),
        },
        Some(Status::Finished) | None => JobView {
            running: None,
            failed: None,
        },
    }
}

#[derive(Template)]
#[template(path = "team_plan.html")]
struct TeamPlanPage {
    signed_in: Option<User>,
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
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Response, WebError> {
    let kept = plans::team_kept_state(&state.db, plan_id, position, TEAM_JOB_KINDS)
        .await?
        .ok_or(WebError::NotFound)?;
    team_response(&state, user, plan_id, position, kept).await
}

/// The kinds of job a team page shows the progress of: its runner split and its transport
/// comparison (their keys are `{kind}{plan}/{position}`).
const TEAM_JOB_KINDS: [&str; 2] = [jobs::SPLIT_KEY_PREFIX, jobs::TRANSPORT_KEY_PREFIX];

/// A team's page for `user`, from memory when neither its plan (at the version `kept` read
/// before anything else of the plan) nor the farm's picking start changed since it was
/// rendered for them, and no job of the team is queued, running or failed (see
/// `page_cache`).
async fn team_response(
    state: &AppState,
    user: User,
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
        && let Some(html) = version.and_then(|v| state.pages.get(key, &user, v))
    {
        return Ok(Html(html).into_response());
    }
    let team = load_team(state, plan_id, position).await?;
    may_see(&user, &team)?;
    let page = team_plan_page(state, user.clone(), team, picking_start_s).await?;
    let html = Bytes::from(render(&page)?.0);
    if let Some(version) = version
        && page.job.running.is_none()
        && page.job.failed.is_none()
        && jobs_idle(state, plan_id, position).await?
    {
        state.pages.insert(key, &user, version, html.clone());
    }
    Ok(Html(html).into_response())
}

/// Whether no split or transport job of the team is queued, running or failed (one query).
async fn jobs_idle(state: &AppState, plan_id: i64, position: i32) -> Result<bool, WebError> {
    let keys = [
        jobs::split_key(plan_id, position),
        jobs::transport_key(plan_id, position),
    ];
    let statuses = state.jobs.statuses_of(&keys).await?;
    Ok(statuses.values().all(|status| *status == Status::Finished))
}

async fn team_plan_page(
    state: &AppState,
    user: User,
    team: PlanTeam,
    picking_start_s: u32,
) -> Result<TeamPlanPage, WebError> {
    let manager = user.role == Role::Manager;
    let detail = if manager {
        Detail::Full
    } else {
        Detail::FieldPlan
    };
    let key = jobs::split_key(team.plan_id, team.position);
    let mut stored = runner_splits::find(&state.db, team.plan_id, team.position, detail).await?;
    let mut status = state.jobs.status(&key).await?;
    if stored.is_none() && status == Some(Status::Finished) {
        // The job stored its split between the two reads (it stores before it finishes).
        stored = runner_splits::find(&state.db, team.plan_id, team.position, detail).await?;
    }
    if !manager && stored.is_none() && !matches!(status, Some(Status::Failed { .. })) {
        // A team leader's first look at a plan whose split nobody ran: prepare it now.
        start_job(state, team.plan_id, team.position).await?;
        status = state.jobs.status(&key).await?;
    }
    let transport = super::transport::view(state, &team, manager).await?;
    Ok(TeamPlanPage {
        team: team_view(
            &team,
            stored,
            transport.chosen.as_ref(),
            String::new(),
            picking_start_s,
        ),
        transport,
        job: job_view(status),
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

#[derive(Template)]
#[template(path = "team_home.html")]
struct TeamHomePage {
    signed_in: Option<User>,
    heading: String,
    message: String,
    /// For a manager: (date, link, team leader) of published teams.
    chooser: Vec<(String, String, String)>,
}

async fn my_team(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
) -> Result<Response, WebError> {
    leader_page(&state, user, None).await
}

async fn my_team_on(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    Path(date): Path<String>,
) -> Result<Response, WebError> {
    let date = NaiveDate::parse_from_str(&date, "%Y-%m-%d").map_err(|_| WebError::NotFound)?;
    leader_page(&state, user, Some(date)).await
}

async fn leader_page(
    state: &AppState,
    user: User,
    date: Option<NaiveDate>,
) -> Result<Response, WebError> {
    let name = match (user.role, user.team_leader.clone()) {
        (Role::Manager, _) => {
            let chooser = teams::published_teams(&state.db, CHOOSER_LENGTH)
                .await?
                .into_iter()
                .map(|team| {
                    (
                        team.date.to_string(),
                        format!("/plans/{}/teams/{}", team.plan_id, team.position),
                        team.team_leader,
                    )
                })
                .collect::<Vec<_>>();
            let message = if chooser.is_empty() {
                "No plan has been published yet.".into()
            } else {
                "Team leaders see their own team's published plan here. Open a team:".into()
            };
            return home(user, message, chooser);
        }
        (Role::TeamLeader, None) => {
            let message = "Your login is not linked to a team leader yet; ask the manager.";
            return home(user, message.into(), Vec::new());
        }
        (Role::TeamLeader, Some(name)) => name,
    };
    let today = chrono::Local::now().date_naive();
    let Some(shown) = teams::leader_plan(&state.db, &name, date, today, TEAM_JOB_KINDS).await?
    else {
        let message = match date {
            Some(date) => format!("No plan for your team has been published for {date}."),
            None => "No plan has been published for your team yet. Check again later.".into(),
        };
        return home(user, message, Vec::new());
    };
    team_response(state, user, shown.plan_id, shown.position, shown.kept).await
}

fn home(
    user: User,
    message: String,
    chooser: Vec<(String, String, String)>,
) -> Result<Response, WebError> {
    let heading = match (&user.role, &user.team_leader) {
        (Role::Manager, _) => "Team pages".to_owned(),
        (Role::TeamLeader, Some(name)) => format!("Team of {name}"),
        (Role::TeamLeader, None) => "My team".to_owned(),
    };
    Ok(render(&TeamHomePage {
        heading,
        signed_in: Some(user),
        message,
        chooser,
    })?
    .into_response())
}

#[derive(Template)]
#[template(path = "plan_print.html")]
struct PrintPage {
    signed_in: Option<User>,
    date: String,
    teams: Vec<TeamView>,
}

async fn print_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    let positions = teams::team_positions(&state.db, plan_id).await?;
    if positions.is_empty() {
        return Err(WebError::NotFound);
    }
    let picking_start_s = settings::picking_start_s(&state.db).await?;
    let mut teams = Vec::with_capacity(positions.len());
    for position in positions {
        let team = load_team(&state, plan_id, position).await?;
        let stored = runner_splits::find(&state.db, plan_id, position, Detail::FieldPlan).await?;
        let chosen = transport::chosen(&state.db, plan_id, position).await?;
        teams.push(team_view(
            &team,
            stored,
            chosen.as_ref(),
            format!("-{position}"),
            picking_start_s,
        ));
    }
    Ok(render(&PrintPage {
        signed_in: Some(user),
        date: teams.first().map(|t| t.date.clone()).unwrap_or_default(),
        teams,
    })?
    .into_response())
}

/// A plan's export file, as a download named by the plan's date.
async fn export_file(state: &AppState, plan_id: i64, xlsx: bool) -> Result<Response, WebError> {
    let rows = teams::export_rows(&state.db, plan_id)
        .await?
        .ok_or(WebError::NotFound)?;
    let (bytes, content_type, extension) = if xlsx {
        (
            export::to_xlsx(&rows)?,
            "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
            "xlsx",
        )
    } else {
        (export::to_csv(&rows)?, "text/csv; charset=utf-8", "csv")
    };
    let name = match rows.first() {
        Some(row) => format!("plan-{}.{extension}", row.date),
        None => format!("plan-{plan_id}.{extension}"),
    };
    Ok((
        [
            (header::CONTENT_TYPE, content_type.to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!("attachment; filename=\"{name}\""),
            ),
        ],
        bytes,
    )
        .into_response())
}

async fn export_csv(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    export_file(&state, plan_id, false).await
}

async fn export_xlsx(
    State(state): State<AppState>,
    Manager(_): Manager,
    Path(plan_id): Path<i64>,
) -> Result<Response, WebError> {
    export_file(&state, plan_id, true).await
}

/// `GET /api/v1/plans/{id}/teams/{position}`.
#[derive(Serialize)]
struct TeamJson {
    #[serde(flatten)]
    team: PlanTeam,
    job: Option<Status>,
    split: Option<SplitJson>,
    /// The transport in use; `null` when none was compared (the split is the plan).
    transport: Option<TransportJson>,
}

/// The transport in use, as the API gives it.
#[derive(Serialize)]
struct TransportJson {
    /// `self_transport`, `runners` or `robots`.
    kind: &'static str,
    /// Runners or robots; 0 for self-transport.
    carriers: usize,
    /// `8 robots`.
    label: String,
    /// A manager chose it; otherwise it is the comparison's fastest option.
    chosen_by_manager: bool,
    /// Whether every member picks (robots or self-transport): the members' roles are then
    /// all `picker`, though the stored split still has its runners.
    every_member_picks: bool,
    /// The team changed since the comparison was computed.
    stale: bool,
}

#[derive(Serialize)]
struct SplitJson {
    stale: bool,
    strategy: String,
    first_seed: i64,
    seed_count: i32,
    runners: i32,
    runner_share: f64,
    computed_at: String,
    report: serde_json::Value,
    field_plan: FieldPlan,
}

async fn api_team(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path((plan_id, position)): Path<(i64, i32)>,
) -> Result<Json<TeamJson>, ApiError> {
    let mut team = load_team(&state, plan_id, position).await?;
    // The job's state before its split: a job stores its split before it finishes, so a
    // finished job's split is always found (read the other way round, a split stored between
    // the two reads would be missing beside "finished").
    let job = state
        .jobs
        .status(&jobs::split_key(plan_id, position))
        .await?;
    let stored = runner_splits::find(&state.db, plan_id, position, Detail::Full).await?;
    let split = match stored {
        Some(s) => Some(SplitJson {
            stale: s.members != team.member_ids(),
            report: serde_json::from_str(&s.report)
                .map_err(|e| Error::Corrupt(format!("a stored sweep report: {e}")))?,
            strategy: s.strategy,
            first_seed: s.first_seed,
            seed_count: s.seed_count,
            runners: s.runners,
            runner_share: s.runner_share,
            computed_at: s.computed_at,
            field_plan: s.field_plan,
        }),
        None => None,
    };
    let chosen = transport::chosen(&state.db, plan_id, position).await?;
    let transport = chosen.map(|c| TransportJson {
        kind: c.transport.kind(),
        carriers: c.transport.carrier_count(),
        label: c.transport.label(),
        chosen_by_manager: c.by_manager,
        every_member_picks: c.transport.every_member_picks(),
        stale: c.members != team.member_ids(),
    });
    if transport.as_ref().is_some_and(|t| t.every_member_picks) {
        for member in &mut team.members {
            member.role = MemberRole::Picker;
        }
    }
    Ok(Json(TeamJson {
        job,
        team,
        split,
        transport,
    }))
}
