//! The day-after page (managers only), "Yesterday" on the overview and the plan: a date's teams,
//! fields and workers against the plan (`crate::day_after`) with two charts, and the form that
//! corrects a worker's hours for the day (kept, shown as a correction, audited).
//! The page is kept by what it was worked out from (`kept`). `GET /day` opens the latest day
//! with scans; `GET /api/v1/day/{date}` gives the same facts as
//! JSON, by API token.

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Form, Path, State};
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
use crate::charts::{Finish, finish_svg, topup_svg};
use crate::day_after::{self, DayAfter};
use crate::db::pay as pay_db;
use crate::db::users::User;
use crate::error::Error;
use crate::format::hours;
use crate::i18n::Lang;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/day", get(latest))
        .route("/day/{date}", get(page))
        .route("/day/{date}/hours", post(correct))
        .route("/api/v1/day/{date}", get(json))
}

fn date_of(text: &str) -> Result<NaiveDate, WebError> {
    NaiveDate::parse_from_str(text, "%Y-%m-%d").map_err(|_| {
        WebError::App(Error::Invalid(format!(
            "'{text}' is not a date (YYYY-MM-DD)"
        )))
    })
}

#[derive(Template)]
#[template(path = "day_after.html")]
struct DayAfterPage {
    signed_in: Option<User>,
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
    day: DayAfter,
    finish_chart: Option<String>,
    topup_chart: Option<String>,
    /// The correction form's worker, hours, reason and problem.
    worker: String,
    paid: String,
    reason: String,
    problem: Option<String>,
    corrected: bool,
}

impl DayAfterPage {
    fn before(&self) -> NaiveDate {
        self.day.date.pred_opt().unwrap_or(self.day.date)
    }

    fn after(&self) -> NaiveDate {
        self.day.date.succ_opt().unwrap_or(self.day.date)
    }

    fn clock(&self, s: &Option<u32>) -> String {
        s.map_or_else(|| "—".to_owned(), |s| hours(f64::from(s)))
    }

    fn per_kg(&self, pence: &Option<f64>) -> String {
        pence.map_or_else(|| "—".to_owned(), |p| format!("£{:.2}", p / 100.0))
    }

    fn people(&self, people: &[day_after::Person]) -> String {
        people
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn predicted(&self) -> Option<String> {
        self.day
            .plan
            .as_ref()
            .map(|p| format!("{:.2}", p.predicted_topup))
    }
}

async fn view(state: &AppState, user: User, date: NaiveDate) -> Result<DayAfterPage, WebError> {
    let day = day_after::load(&state.db, date).await?;
    let finishes: Vec<Finish> = day
        .teams
        .iter()
        .map(|t| Finish {
            team_leader: t.team_leader.clone(),
            planned_h: t.planned_finish_s.map(|s| f64::from(s) / 3600.0),
            actual_h: t.actual_finish_s.map(|s| f64::from(s) / 3600.0),
        })
        .collect();
    let topups: Vec<f64> = day
        .workers
        .iter()
        .map(|w| w.pay.topup.0 as f64 / 100.0)
        .collect();
    Ok(DayAfterPage {
        signed_in: Some(user),
        lang: Lang::english(),
        finish_chart: embed_chart(finish_svg(
            &finishes,
            f64::from(day.picking_start_s) / 3600.0,
        )),
        topup_chart: embed_chart(topup_svg(&topups)),
        day,
        worker: String::new(),
        paid: String::new(),
        reason: String::new(),
        problem: None,
        corrected: false,
    })
}

async fn latest(State(state): State<AppState>, Manager(_): Manager) -> Result<Response, WebError> {
    let date = pay_db::last_picking_date(&state.db)
        .await?
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    Ok(Redirect::to(&format!("/day/{date}")).into_response())
}

#[derive(Debug, Default, Deserialize)]
struct Shown {
    #[serde(default)]
    corrected: String,
}

async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
    axum::extract::Query(shown): axum::extract::Query<Shown>,
) -> Result<Response, WebError> {
    let date = date_of(&date)?;
    let corrected = shown.corrected == "1";
    let fingerprint = pay_fingerprint(&state.db).await?;
    let key = format!("day/{}/{date}/{corrected}", user.login);
    if let Some(html) = state.pay_pages.get(&key, &fingerprint) {
        return Ok(Html(html).into_response());
    }
    let mut page = view(&state, user, date).await?;
    page.corrected = corrected;
    let html = render(&page)?.0;
    state
        .pay_pages
        .put(key, fingerprint, Bytes::from(html.clone()));
    Ok(Html(html).into_response())
}

/// A correction as sent: the worker, their paid time for the day (`H:MM`, or hours as a
/// decimal), why; `action=remove` removes the worker's correction.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct CorrectionForm {
    worker_id: String,
    paid: String,
    reason: String,
    action: String,
}

/// Reads paid time: `7:30` or `7.5` hours; seconds.
fn paid_s(text: &str) -> Result<u32, String> {
    let text = text.trim();
    let bad = || format!("'{text}' is not a time worked: write hours:minutes, e.g. 7:30");
    let seconds = if text.contains(':') {
        super::settings::hours_minutes(text).ok_or_else(bad)?
    } else {
        let h: f64 = text.parse().map_err(|_| bad())?;
        if !(0.0..=24.0).contains(&h) {
            return Err(bad());
        }
        (h * 3600.0).round() as u32
    };
    if seconds > pay_db::LONGEST_CORRECTED_S {
        return Err("A day holds at most 16 hours.".into());
    }
    Ok(seconds)
}

async fn correct(
    State(state): State<AppState>,
    Manager(user): Manager,
    Path(date): Path<String>,
    Form(form): Form<CorrectionForm>,
) -> Result<Response, WebError> {
    let date = date_of(&date)?;
    let worker = form.worker_id.trim();
    let paid = if form.action == "remove" {
        Ok(None)
    } else {
        paid_s(&form.paid).map(Some)
    };
    let problem = match &paid {
        Err(problem) => Some(problem.clone()),
        Ok(_) if worker.is_empty() => Some("Choose the worker whose hours to correct.".into()),
        Ok(_) if form.reason.trim().chars().count() > 500 => {
            Some("A reason holds at most 500 characters.".into())
        }
        Ok(_) => None,
    };
    if let (None, Ok(paid)) = (&problem, paid) {
        match pay_db::correct_hours(&state.db, worker, date, paid, &form.reason, &user.login).await
        {
            Ok(()) => {
                return Ok(
                    Redirect::to(&format!("/day/{date}?corrected=1#workers")).into_response()
                );
            }
            Err(Error::Invalid(message)) => {
                return refused(&state, user, date, &form, message).await;
            }
            Err(other) => return Err(other.into()),
        }
    }
    refused(&state, user, date, &form, problem.unwrap_or_default()).await
}

async fn refused(
    state: &AppState,
    user: User,
    date: NaiveDate,
    form: &CorrectionForm,
    problem: String,
) -> Result<Response, WebError> {
    let mut page = view(state, user, date).await?;
    page.worker = form.worker_id.trim().to_owned();
    page.paid = form.paid.trim().to_owned();
    page.reason = form.reason.trim().to_owned();
    page.problem = Some(problem);
    Ok((StatusCode::UNPROCESSABLE_ENTITY, render(&page)?).into_response())
}

async fn json(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Path(date): Path<String>,
) -> Result<Json<DayAfter>, ApiError> {
    let date = date_of(&date)?;
    Ok(Json(day_after::load(&state.db, date).await?))
}

#[cfg(test)]
mod tests {
    use super::paid_s;

    #[test]
    fn paid_time_reads_as_hours_and_minutes_or_decimal_hours() {
        assert_eq!(paid_s("7:30"), Ok(7 * 3600 + 1800));
        assert_eq!(paid_s("7.5"), Ok(7 * 3600 + 1800));
        assert_eq!(paid_s("0"), Ok(0));
        for bad in ["", "7:3", "7:60", "abc", "-1", "17:00", "25"] {
            assert!(paid_s(bad).is_err(), "{bad}");
        }
    }
}
