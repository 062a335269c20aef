//! `GET/POST /plan/{date}`: the evening's form (yields, team leaders, absences, method) and
//! generating the date's draft from it, with each problem beside its input.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use askama::Template;
use axum::Router;
use axum::extract::{Form, Path, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;
use chrono::NaiveDate;

use crate::db::names::{self, Names};
use crate::db::plans;
use crate::db::users::User;
use crate::error::Error;
use crate::format::{kilograms, parse_date};
use crate::i18n::Lang;
use crate::planner::{self, DayBasis, Edits, METHODS, ProblemAt, kilograms_to_grams};
use crate::planning::Method;
use crate::web::auth::Manager;
use crate::web::error::{WebError, capitalise};
use crate::web::{AppState, render};

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/plan/{date}", get(form_page).post(generate))
}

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
    /// The display name, when the worker list gave one.
    name: Option<String>,
    absent: bool,
}

/// The absence boxes of the workers who were in one team on the last plan before the date
/// (or in none), sorted by name.
struct AbsentGroup {
    heading: String,
    workers: Vec<WorkerBox>,
}

/// Under which heading a worker in no team of the last plan is listed.
const NO_RECENT_TEAM: &str = "Not in a recent team";

/// The week's `listed` workers grouped by the team they were in last (`last_teams`: worker
/// → team leader), teams by leader, then those in none; each group sorted by name, then id.
fn absent_groups(
    listed: &[String],
    names: &Names,
    last_teams: &HashMap<String, String>,
) -> Vec<AbsentGroup> {
    let mut groups: BTreeMap<(bool, &str), Vec<WorkerBox>> = BTreeMap::new();
    for id in listed {
        let key = match last_teams.get(id) {
            Some(leader) => (false, leader.as_str()),
            None => (true, NO_RECENT_TEAM),
        };
        groups.entry(key).or_default().push(WorkerBox {
            id: id.clone(),
            name: names.get(id).map(str::to_owned),
            absent: false,
        });
    }
    groups
        .into_iter()
        .map(|((none, leader), mut workers)| {
            workers.sort_by(|a, b| (names.of(&a.id), &a.id).cmp(&(names.of(&b.id), &b.id)));
            AbsentGroup {
                heading: if none {
                    leader.to_owned()
                } else {
                    format!("Last in {leader}'s team")
                },
                workers,
            }
        })
        .collect()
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
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    date: NaiveDate,
    fields: Vec<FieldRow>,
    leaders: Vec<String>,
    groups: Vec<AbsentGroup>,
    /// How many workers are on the week's list.
    listed: usize,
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
            lang: Lang::english(),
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
            groups: absent_groups(
                &basis.listed,
                &names::worker_names(&state.db).await?,
                &names::last_teams(&state.db, basis.date).await?,
            ),
            listed: basis.listed.len(),
            absent_count: 0,
            methods: MethodChoice::all(None),
            day_error: None,
            absent_error: None,
            method_error: None,
            draft: plans::draft_of(&state.db, basis.date).await?,
        })
    }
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
    let actor = user.login.clone();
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
    page.absent_count = 0;
    for worker in page.groups.iter_mut().flat_map(|g| &mut g.workers) {
        worker.absent = edits.absent.contains(&worker.id);
        page.absent_count += usize::from(worker.absent);
    }
    page.methods = MethodChoice::all(edits.method);
    let problems = basis.input(&edits).err().unwrap_or_default();
    if parse_errors || !problems.is_empty() {
        apply_problems(&mut page, problems);
        return Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response());
    }
    match planner::generate(&state.db, &basis, &edits, state.config.opt_budget, &actor).await {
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
