//! The Today page (managers only; kept like the day-after page, `kept`), linked from the
//! overview while a published plan's day is under way: the day so far per team, field and worker (`crate::today`) with the chart of
//! picked kg against the plan's line, a re-plan of the rest of the day on request, and the
//! form that accepts it as the plan's new published version. `GET /today` opens the latest
//! day with scans; `GET /api/v1/today/{date}` gives `harvest today --json`'s document by API
//! token.

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Form, Path, Query, State};
use axum::http::StatusCode;
use axum::response::{Html, IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use chrono::NaiveDate;
use serde::Deserialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::kept::pay_fingerprint;
use super::{AppState, embed_chart, render};
use crate::charts::{PickedLine, today_svg};
use crate::db::pay as pay_db;
use crate::db::settings;
use crate::db::users::User;
use crate::error::Error;
use crate::i18n::Lang;
use crate::today::{self, Person, Today, TodayReplan, clock};

/// The most moves the page's re-plan may propose unless told otherwise.
const DEFAULT_MAX_MOVES: usize = 10;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/today", get(latest))
        .route("/today/{date}", get(page))
        .route("/today/{date}/accept", post(accept))
        .route("/api/v1/today/{date}", get(json))
}

fn date_of(text: &str) -> Result<NaiveDate, Error> {
    NaiveDate::parse_from_str(text, "%Y-%m-%d")
        .map_err(|_| Error::Invalid(format!("'{text}' is not a date (YYYY-MM-DD)")))
}

/// `HH:MM` as seconds after midnight; empty: `None`.
fn at_of(text: &str) -> Result<Option<u32>, Error> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(None);
    }
    super::settings::hours_minutes(text)
        .filter(|s| *s < 86_400)
        .map(Some)
        .ok_or_else(|| {
            Error::Invalid(format!(
                "'{text}' is not a time of day: write hours:minutes, e.g. 10:30"
            ))
        })
}

/// The page's query: the moment, whether to re-plan and with how many moves at most, and a
/// version just accepted.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct TodayQuery {
    at: String,
    replan: String,
    max_moves: String,
    accepted: String,
}

impl TodayQuery {
    fn max_moves(&self) -> Result<usize, Error> {
        let text = self.max_moves.trim();
        if text.is_empty() {
            return Ok(DEFAULT_MAX_MOVES);
        }
        text.parse::<usize>()
            .ok()
            .filter(|n| *n <= today::MOST_MOVES)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "'{text}' is not a number of moves from 0 to {}",
                    today::MOST_MOVES
                ))
            })
    }
}

#[derive(Template)]
#[template(path = "today.html")]
struct TodayPage {
    signed_in: Option<User>,
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    day: Today,
    chart: Option<String>,
    replan: Option<TodayReplan>,
    /// The moves of the re-plan as the accept form sends them (JSON).
    moves_sent: String,
    max_moves: usize,
    move_minutes: u32,
    accepted: Option<i64>,
    problem: Option<String>,
}

impl TodayPage {
    fn clock(&self, s: &Option<u32>) -> String {
        s.map_or_else(|| "—".to_owned(), clock)
    }

    fn at(&self) -> String {
        clock(self.day.at_s)
    }

    fn start(&self) -> String {
        clock(self.day.picking_start_s)
    }

    fn people(&self, people: &[Person]) -> String {
        people
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn speed(&self, speed: &Option<f64>) -> String {
        speed.map_or_else(|| "—".to_owned(), |s| format!("{s:.2}"))
    }

    /// The team's finish without and with the re-plan's moves.
    fn replanned(&self, team: &usize) -> Option<(String, String)> {
        let replan = self.replan.as_ref()?;
        Some((
            self.clock(replan.finish_before_s.get(*team)?),
            self.clock(replan.finish_after_s.get(*team)?),
        ))
    }
}

async fn view(
    state: &AppState,
    user: User,
    date: NaiveDate,
    query: &TodayQuery,
) -> Result<TodayPage, WebError> {
    let at = at_of(&query.at)?;
    let max_moves = query.max_moves()?;
    let day = today::load(&state.db, date, at).await?;
    let move_minutes = settings::move_minutes(&state.db).await?;
    let replan = if query.replan == "1" && !day.teams.is_empty() {
        Some(today::replan(&state.db, &day, move_minutes, max_moves).await?)
    } else {
        None
    };
    let moves_sent = match &replan {
        Some(r) => serde_json::to_string(
            &r.moves
                .iter()
                .map(|m| (m.worker_id.as_str(), m.to.as_str()))
                .collect::<Vec<_>>(),
        )
        .map_err(|e| Error::Invalid(e.to_string()))?,
        None => String::new(),
    };
    let hours = |s: u32| f64::from(s) / 3600.0;
    let lines: Vec<PickedLine> = day
        .lines
        .iter()
        .map(|l| PickedLine {
            field_id: l.field_id.clone(),
            picked: l.picked.iter().map(|&(s, kg)| (hours(s), kg)).collect(),
            planned: l.planned.map(|p| p.map(|(s, kg)| (hours(s), kg))),
        })
        .collect();
    Ok(TodayPage {
        signed_in: Some(user),
        lang: Lang::english(),
        chart: embed_chart(today_svg(&lines, hours(day.at_s))),
        accepted: query.accepted.trim().parse().ok(),
        day,
        replan,
        moves_sent,
        max_moves,
        move_minutes,
        problem: None,
    })
}

async fn latest(State(state): State<AppState>, Manager(_): Manager) -> Result<Response, WebError> {
    let date = pay_db::last_picking_date(&state.db)
        .await?
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    Ok(Redirect::to(&format!("/today/{date}")).into_response())
}

async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
    Query(query): Query<TodayQuery>,
) -> Result<Response, WebError> {
    let date = date_of(&date)?;
    // Kept by what it was worked out from: the check-ins, the plan, the settings and the model
    // (`kept`), so that a page under load is read once per change.
    let fingerprint = pay_fingerprint(&state.db).await?;
    let key = format!(
        "today/{}/{date}/{}/{}/{}/{}",
        user.login, query.at, query.replan, query.max_moves, query.accepted
    );
    if let Some(html) = state.pay_pages.get(&key, &fingerprint) {
        return Ok(Html(html).into_response());
    }
    let html = render(&view(&state, user, date, &query).await?)?.0;
    state
        .pay_pages
        .put(key, fingerprint, Bytes::from(html.clone()));
    Ok(Html(html).into_response())
}

/// An acceptance as sent: the moment the re-plan was read at and its moves, as JSON pairs of
/// (worker id, the team leader they go to).
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct AcceptForm {
    at: String,
    moves: String,
    max_moves: String,
}

async fn accept(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
    Form(form): Form<AcceptForm>,
) -> Result<Response, WebError> {
    let date = date_of(&date)?;
    let at = at_of(&form.at)?;
    let moves: Result<Vec<(String, String)>, Error> = serde_json::from_str(&form.moves)
        .map_err(|_| Error::Invalid("the moves sent are not a re-plan's: re-plan again".into()));
    let day = today::load(&state.db, date, at).await?;
    let outcome = match moves {
        Ok(moves) => today::accept(&state.db, &day, &moves, &user.login).await,
        Err(error) => Err(error),
    };
    match outcome {
        Ok(accepted) => Ok(Redirect::to(&format!(
            "/today/{date}?at={}&accepted={}",
            clock(day.at_s),
            accepted.plan_id
        ))
        .into_response()),
        Err(Error::Invalid(message) | Error::Conflict(message)) => {
            let query = TodayQuery {
                at: form.at.clone(),
                max_moves: form.max_moves.clone(),
                ..TodayQuery::default()
            };
            let mut page = view(&state, user, date, &query).await?;
            page.problem = Some(message);
            Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response())
        }
        Err(other) => Err(other.into()),
    }
}

async fn json(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path(date): Path<String>,
    Query(query): Query<TodayQuery>,
) -> Result<Response, ApiError> {
    let date = date_of(&date)?;
    let at = at_of(&query.at)?;
    let day = today::load(&state.db, date, at).await?;
    let replan = if query.replan == "1" {
        let minutes = settings::move_minutes(&state.db).await?;
        Some(today::replan(&state.db, &day, minutes, query.max_moves()?).await?)
    } else {
        None
    };
    let report = today::Report::of(&day, replan.as_ref(), None);
    let json = serde_json::to_value(&report).map_err(|e| Error::Invalid(e.to_string()))?;
    Ok(Json(json).into_response())
}
