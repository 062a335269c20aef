//! The manager's "Plan tomorrow" flow: pick a date, edit the evening's yields and team
//! leaders and tick off absences, generate (every method scored, the chosen one stored as the
//! date's draft), move workers between teams and see the metrics change, publish. Plus the
//! plans API. Showing a stored plan reads what is stored: no model build, no LP.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::sync::{Arc, Mutex, PoisonError};

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Form, Path, Query, State};
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use chrono::{Duration, NaiveDate, Utc};
use serde::Deserialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError, capitalise};
use super::{AppState, render};
use crate::db::days;
use crate::db::plans::{self, PlanListing, PlanStatus, Publication, StoredPlan};
use crate::db::runner_splits::{self, Detail, SplitSummary};
use crate::db::users::User;
use crate::error::Error;
use crate::jobs::Status;
use crate::planner::{
    self, DayBasis, Edits, METHODS, MoveError, ProblemAt, hours, hours_change, kilograms_to_grams,
};
use crate::planning::{Method, Metrics};
use crate::runner_split::{self, FieldPlan};

/// Plans listed on the date picker.
const RECENT_PLANS: i64 = 20;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/plan", get(pick_page))
        .route("/plan/{date}", get(form_page).post(generate))
        .route("/plans/{id}", get(plan_page))
        .route("/plans/{id}/move", post(move_worker))
        .route("/plans/{id}/publish", post(publish))
        .route("/api/v1/plans", get(api_list))
        .route("/api/v1/plans/{id}", get(api_plan))
        .route("/api/v1/plans/{id}/publish", post(api_publish))
}

fn parse_date(text: &str) -> Option<NaiveDate> {
    NaiveDate::parse_from_str(text.trim(), "%Y-%m-%d").ok()
}

fn status_word(status: PlanStatus) -> &'static str {
    match status {
        PlanStatus::Draft => "Draft",
        PlanStatus::Published => "Published",
        PlanStatus::Superseded => "Superseded",
    }
}

// ---- GET /plan ----------------------------------------------------------------------------

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct PickQuery {
    date: Option<String>,
}

/// A plan in the list of recent plans.
struct ListedPlan {
    id: i64,
    date: NaiveDate,
    method: String,
    status: &'static str,
    execution_time: String,
    edited: bool,
}

impl From<PlanListing> for ListedPlan {
    fn from(listing: PlanListing) -> Self {
        ListedPlan {
            id: listing.id,
            date: listing.date,
            method: listing.method.as_str().to_uppercase(),
            status: status_word(listing.status),
            execution_time: hours(listing.execution_time_s),
            edited: listing.edited,
        }
    }
}

#[derive(Template)]
#[template(path = "plan_pick.html")]
struct PickPage {
    signed_in: Option<User>,
    date: String,
    date_error: Option<String>,
    plans: Vec<ListedPlan>,
}

/// The date picker; `?date=D` (the picker's GET form) goes on to that date's form.
async fn pick_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<PickQuery>,
) -> Result<Response, WebError> {
    let mut date_error = None;
    if let Some(text) = &query.date {
        match parse_date(text) {
            Some(date) => return Ok(Redirect::to(&format!("/plan/{date}")).into_response()),
            None => date_error = Some("Enter a date as YYYY-MM-DD.".to_owned()),
        }
    }
    let default = match days::next_date_to_plan(&state.db).await? {
        Some(date) => date,
        None => Utc::now().date_naive() + Duration::days(1),
    };
    let page = PickPage {
        signed_in: Some(user),
        date: query.date.clone().unwrap_or_else(|| default.to_string()),
        date_error: date_error.clone(),
        plans: plans::list(&state.db, None, RECENT_PLANS)
            .await?
            .into_iter()
            .map(ListedPlan::from)
            .collect(),
    };
    let status = if date_error.is_some() {
        StatusCode::BAD_REQUEST
    } else {
        StatusCode::OK
    };
    Ok((status, render(&page)?).into_response())
}

// ---- GET/POST /plan/{date} ----------------------------------------------------------------

/// One field row of the form.
struct FieldRow {
    index: usize,
    id: String,
    fruit: String,
    yield_kg: String,
    team_leader: String,
    yield_error: Option<String>,
    leader_error: Option<String>,
}

/// One worker's absence box.
struct WorkerBox {
    id: String,
    absent: bool,
}

/// One option of the method menu.
struct MethodChoice {
    value: &'static str,
    label: &'static str,
    selected: bool,
}

/// The menu's value for "the method whose plan has the lowest execution time".
const FASTEST: &str = "fastest";

impl MethodChoice {
    /// The fastest plan (the default, `None`), then every method.
    fn all(selected: Option<Method>) -> Vec<MethodChoice> {
        let fastest = MethodChoice {
            value: FASTEST,
            label: "The lowest execution time of all methods (recommended)",
            selected: selected.is_none(),
        };
        std::iter::once(fastest)
            .chain(METHODS.iter().map(|&method| MethodChoice {
                value: method.as_str(),
                label: match method {
                    Method::Rr0 => "RR0 — round robin",
                    Method::Rr1 => "RR1 — repaired round robin",
                    Method::Rr2 => "RR2 — round robin, smoothed",
                    Method::Rr3 => "RR3 — repaired and smoothed",
                    _ => "OPT — RR3, optimised",
                },
                selected: Some(method) == selected,
            }))
            .collect()
    }
}

#[derive(Template)]
#[template(path = "plan_form.html")]
struct FormPage {
    signed_in: Option<User>,
    date: NaiveDate,
    fields: Vec<FieldRow>,
    leaders: Vec<String>,
    workers: Vec<WorkerBox>,
    absent_count: usize,
    methods: Vec<MethodChoice>,
    day_error: Option<String>,
    absent_error: Option<String>,
    method_error: Option<String>,
    draft: Option<i64>,
}

impl FormPage {
    async fn new(state: &AppState, user: User, basis: &DayBasis) -> Result<FormPage, WebError> {
        let leaders: Vec<String> = basis
            .fields
            .iter()
            .filter_map(|f| f.team_leader.clone())
            .collect::<BTreeSet<_>>()
            .into_iter()
            .collect();
        Ok(FormPage {
            signed_in: Some(user),
            date: basis.date,
            fields: basis
                .fields
                .iter()
                .enumerate()
                .map(|(index, f)| FieldRow {
                    index,
                    id: f.field_id.clone(),
                    fruit: f
                        .fruit
                        .map_or_else(|| "unknown".to_owned(), |x| x.to_string()),
                    yield_kg: kilograms(f.estimated_yield_g),
                    team_leader: f.team_leader.clone().unwrap_or_default(),
                    yield_error: None,
                    leader_error: None,
                })
                .collect(),
            leaders,
            workers: basis
                .listed
                .iter()
                .map(|id| WorkerBox {
                    id: id.clone(),
                    absent: false,
                })
                .collect(),
            absent_count: 0,
            methods: MethodChoice::all(None),
            day_error: None,
            absent_error: None,
            method_error: None,
            draft: plans::draft_of(&state.db, basis.date).await?,
        })
    }
}

/// Grams as kilograms the way a person types them: `2100`, `2100.5`.
fn kilograms(grams: u64) -> String {
    let kg = grams as f64 / 1000.0;
    let text = format!("{kg:.3}");
    text.trim_end_matches('0').trim_end_matches('.').to_owned()
}

async fn form_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
) -> Result<Response, WebError> {
    let date = parse_date(&date).ok_or(WebError::NotFound)?;
    let basis = planner::day_basis(&state.db, date).await?;
    let mut page = FormPage::new(&state, user, &basis).await?;
    // The sheet as imported may already need a person (a field in no team, no worker list);
    // a date without estimates says so in the page itself.
    if !basis.fields.is_empty()
        && let Err(problems) = basis.input(&Edits::new(None))
    {
        apply_problems(&mut page, problems);
    }
    Ok(render(&page)?.into_response())
}

fn apply_problems(page: &mut FormPage, problems: Vec<planner::Problem>) {
    let mut by_field: BTreeMap<String, usize> = BTreeMap::new();
    for row in &page.fields {
        by_field.insert(row.id.clone(), row.index);
    }
    for problem in problems {
        let message = capitalise(&problem.message);
        let join = |slot: &mut Option<String>| {
            *slot = Some(match slot.take() {
                Some(earlier) => format!("{earlier} {message}"),
                None => message.clone(),
            });
        };
        match problem.at {
            ProblemAt::Yield(field) => match by_field.get(&field) {
                Some(&i) => join(&mut page.fields[i].yield_error),
                None => join(&mut page.day_error),
            },
            ProblemAt::TeamLeader(field) => match by_field.get(&field) {
                Some(&i) => join(&mut page.fields[i].leader_error),
                None => join(&mut page.day_error),
            },
            ProblemAt::Absent => join(&mut page.absent_error),
            ProblemAt::Method => join(&mut page.method_error),
            ProblemAt::Day => join(&mut page.day_error),
        }
    }
}

/// Generates the date's draft from the form: `yield:FIELD` (kg), `leader:FIELD`, `absent`
/// (repeated, worker ids) and `method`. A bad value re-renders the form with the message
/// beside its input (422).
async fn generate(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
    Form(form): Form<Vec<(String, String)>>,
) -> Result<Response, WebError> {
    let date = parse_date(&date).ok_or(WebError::NotFound)?;
    let basis = planner::day_basis(&state.db, date).await?;
    let mut page = FormPage::new(&state, user, &basis).await?;
    let mut edits = Edits::new(None);
    let values: BTreeMap<&str, &str> = form
        .iter()
        .filter(|(name, _)| name != "absent")
        .map(|(name, value)| (name.as_str(), value.as_str()))
        .collect();
    edits.absent = form
        .iter()
        .filter(|(name, _)| name == "absent")
        .map(|(_, value)| value.clone())
        .collect();
    if let Some(text) = values.get("method").filter(|t| t.trim() != FASTEST) {
        match Method::parse(text).filter(|m| METHODS.contains(m)) {
            Some(method) => edits.method = Some(method),
            None => {
                page.method_error = Some(format!(
                    "Choose the lowest execution time, RR0, RR1, RR2, RR3 or OPT, not '{text}'."
                ))
            }
        }
    }
    let mut parse_errors = page.method_error.is_some();
    for row in &mut page.fields {
        if let Some(text) = values.get(format!("yield:{}", row.id).as_str()) {
            row.yield_kg = text.trim().to_owned();
            match kilograms_to_grams(text) {
                Some(grams) => {
                    edits.yields_g.insert(row.id.clone(), grams);
                }
                None => {
                    parse_errors = true;
                    row.yield_error = Some(if text.trim().is_empty() {
                        "Enter the estimated yield in kg (0 when nothing is to be picked)."
                            .to_owned()
                    } else if text.trim().starts_with('-') {
                        "The yield cannot be negative.".to_owned()
                    } else {
                        format!("'{}' is not a number of kg.", text.trim())
                    });
                }
            }
        }
        if let Some(text) = values.get(format!("leader:{}", row.id).as_str()) {
            row.team_leader = text.trim().to_owned();
            edits
                .team_leaders
                .insert(row.id.clone(), text.trim().to_owned());
        }
    }
    for worker in &mut page.workers {
        worker.absent = edits.absent.contains(&worker.id);
    }
    page.absent_count = page.workers.iter().filter(|w| w.absent).count();
    page.methods = MethodChoice::all(edits.method);
    let problems = basis.input(&edits).err().unwrap_or_default();
    if parse_errors || !problems.is_empty() {
        apply_problems(&mut page, problems);
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    }
    match planner::generate(&state.db, &basis, &edits, state.config.opt_budget).await {
        Ok(generated) => {
            tracing::info!(plan_id = generated.plan_id, %date, method = %generated.plan.method, "plan generated");
            Ok(Redirect::to(&format!("/plans/{}", generated.plan_id)).into_response())
        }
        Err(Error::Invalid(message)) => {
            page.day_error = Some(capitalise(&message));
            Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response())
        }
        Err(other) => Err(other.into()),
    }
}

// ---- GET /plans/{id} ------------------------------------------------------------------------

/// One member of a team.
struct MemberView {
    id: String,
    level: i8,
    speed: String,
    /// Runs trays, by the team's current split.
    runner: bool,
}

/// A team's runner split in one line: its job's status if it has one, else what is stored.
struct SplitLine {
    /// `not-run`, `queued`, `running`, `failed`, `done` or `stale` (a CSS class suffix).
    state: &'static str,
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
            (Some(Status::Queued), _) => line("queued", "Runner split: queued.".into()),
            (Some(Status::Running { done, total }), _) if *total > 0 => line(
                "running",
                format!("Runner split: running, {done} of {total} runs."),
            ),
            (Some(Status::Running { .. }), _) => line("running", "Runner split: running.".into()),
            (Some(Status::Failed { message }), _) => {
                line("failed", format!("Runner split failed: {message}"))
            }
            (_, None) => line("not-run", "Runner split: not run yet.".into()),
            (_, Some((split, facts))) => {
                match runner_split::describe(split, facts.as_ref().map(|f| f.finish_s), members) {
                    (true, text) => line("done", text),
                    (false, text) => line("stale", text),
                }
            }
        }
    }

    fn active(&self) -> bool {
        matches!(self.state, "queued" | "running")
    }

    /// Whether the line offers to run the team's split again.
    fn rerun(&self) -> bool {
        matches!(self.state, "stale" | "failed")
    }
}

/// What is known of each team's split, by position: its job's status (from memory) and its
/// stored summary with what its field plan says.
type Splits = Vec<(Option<Status>, Option<(SplitSummary, Option<PlanFacts>)>)>;

/// What the plan page shows of a stored field plan: its finish and who runs.
#[derive(Clone, Debug)]
struct PlanFacts {
    finish_s: f64,
    runners: Vec<String>,
}

/// Field plans' facts kept at most; then they are read again as the page needs them.
const KEPT_FACTS: usize = 10_000;

/// The key of a stored split: plan, position, members, when computed.
type SplitKey = (i64, i32, String, String);

/// The [`PlanFacts`] of the stored splits the plan page has shown: a split is stored once and
/// viewed often, and its field plan is tens of kilobytes of JSON per team, too much to read
/// and parse on every view.
#[derive(Clone, Debug, Default)]
pub(super) struct SplitFacts(Arc<Mutex<HashMap<SplitKey, PlanFacts>>>);

impl SplitFacts {
    /// The facts of `split` of plan `plan_id`, reading its field plan when they are not kept.
    async fn of(
        &self,
        db: &crate::db::Db,
        plan_id: i64,
        split: &SplitSummary,
    ) -> Result<Option<PlanFacts>, Error> {
        let key = (
            plan_id,
            split.position,
            split.members.clone(),
            split.computed_at.clone(),
        );
        if let Some(facts) = self.lock().get(&key) {
            return Ok(Some(facts.clone()));
        }
        let stored = runner_splits::find(db, plan_id, split.position, Detail::FieldPlan).await?;
        // Stored again since the summary was read: its job was shown as running just before,
        // so the page refreshes and the next view reads the new one.
        let Some(stored) =
            stored.filter(|s| s.members == split.members && s.computed_at == split.computed_at)
        else {
            return Ok(None);
        };
        let Ok(plan) = serde_json::from_str::<FieldPlan>(&stored.field_plan) else {
            tracing::warn!(
                plan_id,
                position = split.position,
                "a stored field plan is unreadable"
            );
            return Ok(None);
        };
        let facts = PlanFacts {
            finish_s: plan.finish_s,
            runners: plan.runner_ids().into_iter().map(str::to_owned).collect(),
        };
        let mut kept = self.lock();
        if kept.len() >= KEPT_FACTS {
            kept.clear();
        }
        kept.insert(key, facts.clone());
        Ok(Some(facts))
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<SplitKey, PlanFacts>> {
        self.0.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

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

const METRICS: [MetricDef; 7] = [
    time_metric("Execution time", "execution-time", |m| m.execution_time_s),
    time_metric("Lower bound", "lower-bound", |m| m.lower_bound_s),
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
    absent: Vec<String>,
    workers: usize,
    error: Option<String>,
    /// A team's split job is queued or running: the page refreshes itself.
    refreshing: bool,
}

impl PlanPage {
    fn new(user: User, stored: StoredPlan, splits: Splits) -> Result<PlanPage, askama::Error> {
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
                let mut ids: Vec<&str> = team.workers.iter().map(|w| w.worker.as_str()).collect();
                ids.sort_unstable();
                let split = SplitLine::new(status, stored, &ids);
                // Who runs is shown only from a split of the team as it is now.
                let runners: Vec<&str> = match stored {
                    Some((_, Some(facts))) if split.state == "done" => {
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
                            id: w.worker.clone(),
                            level: w.fruit_level,
                            speed: format!("{:.2}", w.speed_g_per_s),
                            runner: runners.contains(&w.worker.as_str()),
                        })
                        .collect(),
                    split,
                    move_options: MoveOptions { choices }.render()?,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(PlanPage {
            refreshing: teams.iter().any(|t| t.split.active()),
            signed_in: Some(user),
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
            absent: stored.absent,
            error: None,
        })
    }
}

/// An RFC 3339 instant as `2026-06-05 21:03 UTC`.
fn instant(text: &str) -> String {
    let text = text.replace('T', " ");
    match text.get(..16) {
        Some(minutes) => format!("{minutes} UTC"),
        None => text,
    }
}

async fn load_page(state: &AppState, user: User, id: i64) -> Result<PlanPage, WebError> {
    let stored = plans::load(&state.db, id)
        .await?
        .ok_or(WebError::NotFound)?;
    // Statuses before the stored splits: a job stores its split before it finishes, so a
    // split missed here is one whose job is still shown as running (and refreshing).
    let statuses: Vec<Option<Status>> = (0..stored.plan.teams.len())
        .map(|position| {
            let position = i32::try_from(position).unwrap_or(i32::MAX);
            state.jobs.status(&super::team::job_key(id, position))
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
    Ok(PlanPage::new(user, stored, splits).map_err(Error::from)?)
}

async fn plan_page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(id): Path<i64>,
) -> Result<Response, WebError> {
    // The version is read before the plan (see `page_cache`). While a split job of the plan
    // is queued, running or failed the page shows its state from memory: not kept then.
    let showing_jobs = state.jobs.any_unfinished(&format!("runners/{id}/"));
    let version = plans::version(&state.db, id)
        .await?
        .filter(|_| !showing_jobs);
    let key = ("plan", id, 0);
    if let Some(html) = version.and_then(|v| state.pages.get(key, &user, v)) {
        return Ok(Html(html).into_response());
    }
    let html = Bytes::from(render(&load_page(&state, user.clone(), id).await?)?.0);
    if let Some(version) = version {
        state.pages.insert(key, &user, version, html.clone());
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
        Ok(to) => match planner::move_worker(&state.db, id, form.worker.trim(), to).await {
            Ok(_) => return Ok(Redirect::to(&format!("/plans/{id}#metrics")).into_response()),
            Err(MoveError::NoPlan(_)) => return Err(WebError::NotFound),
            Err(error @ MoveError::ReadOnly(..)) => {
                WebError::Conflict(capitalise(&error.to_string()))
            }
            Err(MoveError::Refused(message) | MoveError::App(Error::Invalid(message))) => {
                invalid(&message)
            }
            Err(MoveError::App(other)) => return Err(other.into()),
        },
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
    match plans::publish(&state.db, id).await {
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

// ---- API ------------------------------------------------------------------------------------

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct ListQuery {
    date: Option<String>,
}

/// `GET /api/v1/plans?date=D`: the stored plans (of the date), newest first.
async fn api_list(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Query(query): Query<ListQuery>,
) -> Result<Json<Vec<PlanListing>>, ApiError> {
    let date = match query.date.as_deref().filter(|d| !d.trim().is_empty()) {
        None => None,
        Some(text) => Some(parse_date(text).ok_or_else(|| {
            WebError::App(Error::Invalid(format!("date '{text}': write YYYY-MM-DD")))
        })?),
    };
    Ok(Json(plans::list(&state.db, date, 1000).await?))
}

/// `GET /api/v1/plans/{id}`: the stored plan, as `harvest plan --json` prints it.
async fn api_plan(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path(id): Path<i64>,
) -> Result<Json<StoredPlan>, ApiError> {
    Ok(Json(
        plans::load(&state.db, id)
            .await?
            .ok_or(WebError::NotFound)?,
    ))
}

/// `POST /api/v1/plans/{id}/publish`: publishes the plan, superseding the date's earlier one.
async fn api_publish(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path(id): Path<i64>,
) -> Result<Json<Publication>, ApiError> {
    Ok(Json(
        plans::publish(&state.db, id)
            .await?
            .ok_or(WebError::NotFound)?,
    ))
}
