//! `/plans/{id}`: a stored plan — its teams with each runner split's state in one line, the
//! day's metrics against the lower bound and every method's, a worker moved by hand, publishing.

use askama::Template;
use axum::Router;
use axum::body::Bytes;
use axum::extract::{Form, Path, State};
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use chrono::NaiveDate;
use serde::Deserialize;

use super::status_word;
use crate::db::audit;
use crate::db::jobs::TeamJob;
use crate::db::names::{self, Names};
use crate::db::plans::{self, PlanStatus, StoredPlan};
use crate::db::runner_splits;
use crate::db::users::User;
use crate::error::Error;
use crate::format::{hours, hours_change, instant, kilograms};
use crate::i18n::Lang;
use crate::jobs::Status;
use crate::planner::{self, METHODS, MoveError};
use crate::planning::Metrics;
use crate::team::split::{self, SplitSummary};
use crate::web::auth::Manager;
use crate::web::error::{WebError, capitalise};
use crate::web::job_page::Following;
use crate::web::people::{EventView, events_of};
use crate::web::split_facts::PlanFacts;
use crate::web::{AppState, render};

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/plans/{id}", get(plan_page))
        .route("/plans/{id}/move", post(move_worker))
        .route("/plans/{id}/publish", post(publish))
}

/// One member of a team.
struct MemberView {
    id: String,
    /// The display name, when the worker list gave one.
    name: Option<String>,
    level: i8,
    speed: String,
    /// Runs trays, by the team's current split.
    runner: bool,
}

/// Where a team's runner split stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SplitState {
    /// Never computed.
    NotRun,
    /// Its job waits for another to finish.
    Queued,
    /// Its job is running.
    Running,
    /// Its last job failed.
    Failed,
    /// Computed for the team as it is.
    Done,
    /// Computed before a move changed the team.
    Stale,
}

impl SplitState {
    /// The suffix of the line's CSS class, `split-…`.
    fn css(self) -> &'static str {
        match self {
            SplitState::NotRun => "not-run",
            SplitState::Queued => "queued",
            SplitState::Running => "running",
            SplitState::Failed => "failed",
            SplitState::Done => "done",
            SplitState::Stale => "stale",
        }
    }
}

/// A team's runner split in one line: its job's status if it has one, else what is stored.
struct SplitLine {
    state: SplitState,
    text: String,
}

impl SplitLine {
    fn new(
        status: Option<&Status>,
        stored: Option<&(SplitSummary, Option<PlanFacts>)>,
        members: &[&str],
    ) -> SplitLine {
        let line = |state, text: String| SplitLine { state, text };
        match (status, stored) {
            (Some(Status::Queued), _) => line(SplitState::Queued, "Runner split: queued.".into()),
            (Some(Status::Running { done, total }), _) if *total > 0 => line(
                SplitState::Running,
                format!("Runner split: running, {done} of {total} runs."),
            ),
            (Some(Status::Running { .. }), _) => {
                line(SplitState::Running, "Runner split: running.".into())
            }
            (Some(Status::Failed { message }), _) => line(
                SplitState::Failed,
                format!("Runner split failed: {message}"),
            ),
            (_, None) => line(SplitState::NotRun, "Runner split: not run yet.".into()),
            (_, Some((split, facts))) => {
                match split::describe(split, facts.as_ref().map(|f| f.finish_s), members) {
                    (true, text) => line(SplitState::Done, text),
                    (false, text) => line(SplitState::Stale, text),
                }
            }
        }
    }

    /// Whether the line offers to run the team's split again.
    fn rerun(&self) -> bool {
        matches!(self.state, SplitState::Stale | SplitState::Failed)
    }
}

/// What is known of each team's split, by position: its job's status (from memory) and its
/// stored summary with what its field plan says.
type Splits = Vec<(Option<Status>, Option<(SplitSummary, Option<PlanFacts>)>)>;

/// One team of the plan.
struct TeamView {
    position: usize,
    team_leader: String,
    fields: Vec<String>,
    ept: String,
    unskilled: usize,
    members: Vec<MemberView>,
    split: SplitLine,
    /// The `<option>`s of the other teams, rendered once for all members' move menus.
    move_options: String,
}

/// The options of a move menu: every team but the member's own.
#[derive(Template)]
#[template(path = "_plan_move_options.html")]
struct MoveOptions<'a> {
    choices: Vec<(usize, &'a str)>,
}

/// One row of the metrics table: this plan now, the change from before the last move, and
/// each method as generated.
struct MetricRow {
    name: &'static str,
    cell_id: &'static str,
    value: String,
    change: String,
    methods: Vec<String>,
}

/// What the metrics table shows of one metric.
struct MetricDef {
    name: &'static str,
    cell_id: &'static str,
    get: fn(&Metrics) -> f64,
    show: fn(f64) -> String,
    change: fn(f64) -> String,
}

/// A metric in hours and minutes.
const fn time_metric(
    name: &'static str,
    cell_id: &'static str,
    get: fn(&Metrics) -> f64,
) -> MetricDef {
    MetricDef {
        name,
        cell_id,
        get,
        show: hours,
        change: hours_change,
    }
}

const METRICS: [MetricDef; 8] = [
    time_metric("Execution time", "execution-time", |m| m.execution_time_s),
    MetricDef {
        name: "Above the best possible (at most)",
        cell_id: "gap-to-bound",
        get: |m| m.gap_to_bound().map_or(f64::NAN, |g| 100.0 * g),
        show: |v| {
            if v.is_nan() {
                "—".to_owned()
            } else {
                format!("{v:.2} %")
            }
        },
        change: |d| {
            if d.is_nan() {
                String::new()
            } else {
                signed(d, 2, " pp")
            }
        },
    },
    time_metric("LP bound (workers free across teams)", "lower-bound", |m| {
        m.lower_bound_s
    }),
    time_metric("Staff time", "staff-time", |m| m.staff_time_s),
    MetricDef {
        name: "Pickers new to their fruit",
        cell_id: "unskilled",
        get: |m| m.unskilled_pct,
        show: |v| format!("{v:.1} %"),
        change: |d| signed(d, 1, " pp"),
    },
    time_metric("Longest − shortest team ept", "max-min-ept", |m| {
        m.max_min_ept_s
    }),
    MetricDef {
        name: "Mean speed entropy",
        cell_id: "entropy",
        get: |m| m.mean_speed_entropy,
        show: |v| format!("{v:.2} bits"),
        change: |d| signed(d, 2, ""),
    },
    MetricDef {
        name: "Minimum-wage top-up",
        cell_id: "topup",
        get: |m| m.topup_cost,
        show: |v| format!("£{v:.2}"),
        change: |d| signed(d, 2, " £"),
    },
];

/// A change with its sign (a real minus), e.g. `+1.5 pp`, `−0.20`.
fn signed(delta: f64, decimals: usize, unit: &str) -> String {
    let text = format!("{:.*}", decimals, delta.abs());
    let zero = text.chars().all(|c| c == '0' || c == '.');
    let sign = if zero {
        "±"
    } else if delta > 0.0 {
        "+"
    } else {
        "−"
    };
    format!("{sign}{text}{unit}")
}

#[derive(Template)]
#[template(path = "plan_show.html")]
struct PlanPage {
    signed_in: Option<User>,
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    id: i64,
    date: NaiveDate,
    method: String,
    /// Why this method, and what `opt`'s search did.
    method_note: Option<String>,
    status: &'static str,
    is_draft: bool,
    superseded: bool,
    created_at: String,
    published_at: String,
    teams: Vec<TeamView>,
    metrics: Vec<MetricRow>,
    method_names: Vec<String>,
    has_change: bool,
    last_move: Option<String>,
    /// The absent workers: (display name, id).
    absent: Vec<(Option<String>, String)>,
    workers: usize,
    error: Option<String>,
    /// The teams' split jobs queued or running, followed in place.
    following: Option<Following>,
    /// The audit trail of this plan: who planned, moved and published it.
    events: Vec<EventView>,
}

impl PlanPage {
    fn new(
        user: User,
        stored: StoredPlan,
        splits: Splits,
        names: &Names,
    ) -> Result<PlanPage, askama::Error> {
        let plan = &stored.plan;
        let compared: Vec<&Metrics> = METHODS
            .iter()
            .filter_map(|method| {
                stored
                    .comparison
                    .iter()
                    .find(|c| c.method == *method)
                    .map(|c| &c.metrics)
            })
            .collect();
        let method_names = METHODS
            .iter()
            .filter(|method| stored.comparison.iter().any(|c| c.method == **method))
            .map(|m| m.as_str().to_uppercase())
            .collect();
        let metrics = METRICS
            .iter()
            .map(|def| {
                let now = (def.get)(&plan.metrics);
                MetricRow {
                    name: def.name,
                    cell_id: def.cell_id,
                    value: (def.show)(now),
                    change: stored
                        .previous_metrics
                        .as_ref()
                        .map_or_else(String::new, |before| (def.change)(now - (def.get)(before))),
                    methods: compared.iter().map(|m| (def.show)((def.get)(m))).collect(),
                }
            })
            .collect();
        let teams = plan
            .teams
            .iter()
            .enumerate()
            .map(|(position, team)| -> Result<TeamView, askama::Error> {
                let choices = plan
                    .teams
                    .iter()
                    .enumerate()
                    .filter(|(other, _)| *other != position)
                    .map(|(other, t)| (other, t.team_leader.as_str()))
                    .collect();
                let (status, stored) = splits
                    .get(position)
                    .map_or((None, None), |(s, d)| (s.as_ref(), d.as_ref()));
                let mut ids: Vec<&str> =
                    team.workers.iter().map(|w| w.worker_id.as_str()).collect();
                ids.sort_unstable();
                let split = SplitLine::new(status, stored, &ids);
                // Who runs is shown only from a split of the team as it is now.
                let runners: Vec<&str> = match stored {
                    Some((_, Some(facts))) if split.state == SplitState::Done => {
                        facts.runners.iter().map(String::as_str).collect()
                    }
                    _ => Vec::new(),
                };
                Ok(TeamView {
                    position,
                    team_leader: team.team_leader.clone(),
                    fields: team
                        .fields
                        .iter()
                        .map(|f| {
                            format!(
                                "{} ({}, {} kg)",
                                f.field_id,
                                f.fruit,
                                kilograms(f.estimated_yield_g)
                            )
                        })
                        .collect(),
                    ept: hours(team.ept_s),
                    unskilled: team.workers.iter().filter(|w| w.fruit_level < 0).count(),
                    members: team
                        .workers
                        .iter()
                        .map(|w| MemberView {
                            id: w.worker_id.clone(),
                            name: names.get(&w.worker_id).map(str::to_owned),
                            level: w.fruit_level,
                            speed: format!("{:.2}", w.speed_g_per_s),
                            runner: runners.contains(&w.worker_id.as_str()),
                        })
                        .collect(),
                    split,
                    move_options: MoveOptions { choices }.render()?,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(PlanPage {
            following: None,
            signed_in: Some(user),
            lang: Lang::english(),
            id: stored.id,
            date: plan.date,
            method: plan.method.as_str().to_uppercase(),
            method_note: planner::method_note(plan.method, &stored.comparison),
            status: status_word(stored.status),
            is_draft: stored.status == PlanStatus::Draft,
            superseded: stored.status == PlanStatus::Superseded,
            created_at: instant(&stored.created_at),
            published_at: stored
                .published_at
                .as_deref()
                .map(instant)
                .unwrap_or_default(),
            teams,
            metrics,
            method_names,
            has_change: stored.previous_metrics.is_some(),
            last_move: stored.last_move.clone(),
            workers: plan.teams.iter().map(|t| t.workers.len()).sum(),
            absent: stored
                .absent
                .iter()
                .map(|id| (names.get(id).map(str::to_owned), id.clone()))
                .collect(),
            error: None,
            events: Vec::new(),
        })
    }
}

async fn load_page(state: &AppState, user: User, id: i64) -> Result<PlanPage, WebError> {
    let stored = plans::load(&state.db, id)
        .await?
        .ok_or(WebError::NotFound)?;
    // Statuses before the stored splits: a job stores its split before it finishes, so a
    // split missed here is one whose job is still shown as running (and followed).
    let mut jobs = state
        .jobs
        .statuses(&TeamJob::RunnerSplit.plan_prefix(id))
        .await?;
    let statuses: Vec<Option<Status>> = (0..stored.plan.teams.len())
        .map(|position| {
            let position = i32::try_from(position).unwrap_or(i32::MAX);
            jobs.remove(&TeamJob::RunnerSplit.key(id, position))
        })
        .collect();
    let mut summaries = runner_splits::summaries(&state.db, id)
        .await?
        .into_iter()
        .peekable();
    let mut splits = Vec::with_capacity(statuses.len());
    for (position, status) in statuses.into_iter().enumerate() {
        let summary = summaries.next_if(|s| usize::try_from(s.position).ok() == Some(position));
        let stored = match summary {
            Some(summary) => {
                let facts = state.split_facts.of(&state.db, id, &summary).await?;
                Some((summary, facts))
            }
            None => None,
        };
        splits.push((status, stored));
    }
    let running: Vec<String> = splits
        .iter()
        .enumerate()
        .filter(|(_, (status, _))| status.as_ref().is_some_and(Status::is_active))
        .map(|(position, _)| {
            TeamJob::RunnerSplit.key(id, i32::try_from(position).unwrap_or(i32::MAX))
        })
        .collect();
    let names = names::worker_names(&state.db).await?;
    let mut page = PlanPage::new(user, stored, splits, &names).map_err(Error::from)?;
    if !running.is_empty() {
        let what = "Simulating the teams' runner splits";
        page.following = Following::active(state, what, running).await?;
    }
    page.events = events_of(&state.db, &audit::plan_subject(id)).await?;
    Ok(page)
}

async fn plan_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
) -> Result<Response, WebError> {
    // The version is read before the plan (see `page_cache`). While a split job of the plan
    // is queued, running or failed the page shows its state from memory: not kept then.
    let version = plans::plan_kept_state(&state.db, id, TeamJob::RunnerSplit)
        .await?
        .filter(|kept| kept.jobs_finished)
        .and_then(|kept| kept.version);
    let key = ("plan", id, 0);
    if let Some(html) = version.and_then(|v| state.pages.get(key, &user, Lang::english(), v)) {
        return Ok(Html(html).into_response());
    }
    let html = Bytes::from(render(&load_page(&state, user.clone(), id).await?)?.0);
    if let Some(version) = version {
        state
            .pages
            .insert(key, &user, Lang::english(), version, html.clone());
    }
    Ok(Html(html).into_response())
}

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct MoveForm {
    worker: String,
    to: String,
}

/// Moves one worker to another team of a draft, rescored, then back to the plan (303). A
/// refused move shows the plan again with the reason: 400, or 409 for a read-only plan.
async fn move_worker(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
    Form(form): Form<MoveForm>,
) -> Result<Response, WebError> {
    let invalid = |message: &str| WebError::App(Error::Invalid(capitalise(message)));
    let refusal = match form.to.trim().parse::<usize>() {
        Err(_) => invalid("Choose the team to move to."),
        Ok(to) => {
            match planner::move_worker(&state.db, id, form.worker.trim(), to, &user.login).await {
                Ok(_) => return Ok(Redirect::to(&format!("/plans/{id}#metrics")).into_response()),
                Err(MoveError::NoPlan(_)) => return Err(WebError::NotFound),
                Err(error @ MoveError::ReadOnly(..)) => {
                    WebError::Conflict(capitalise(&error.to_string()))
                }
                Err(MoveError::Refused(message) | MoveError::App(Error::Invalid(message))) => {
                    invalid(&message)
                }
                Err(MoveError::App(other)) => return Err(other.into()),
            }
        }
    };
    refused(&state, user, id, refusal).await
}

/// The plan page again with why a request on it was refused, under the refusal's status; an
/// error that is not the user's (a 5xx) is answered as such.
async fn refused(
    state: &AppState,
    user: User,
    id: i64,
    refusal: WebError,
) -> Result<Response, WebError> {
    let status = refusal.status();
    if status.is_server_error() {
        return Err(refusal);
    }
    let mut page = load_page(state, user, id).await?;
    page.error = Some(capitalise(&refusal.to_string()));
    Ok((status, render(&page)?).into_response())
}

async fn publish(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
) -> Result<Response, WebError> {
    match plans::publish(&state.db, id, &user.login).await {
        Ok(Some(publication)) => {
            tracing::info!(plan_id = id, superseded = ?publication.superseded, "plan published");
            Ok(Redirect::to(&format!("/plans/{id}")).into_response())
        }
        Ok(None) => Err(WebError::NotFound),
        Err(error @ (Error::Conflict(_) | Error::Invalid(_))) => {
            refused(&state, user, id, error.into()).await
        }
        Err(other) => Err(other.into()),
    }
}
