//! The Pay page (managers only): each worker's hours, piece pay, minimum wage and top-up per
//! pay period for a range of days (`crate::payroll`), with what the other assessment rules
//! would pay, and the payroll CSV to download; `GET /api/v1/pay` gives the same document as
//! `harvest pay --json`, by API token.

use askama::Template;
use axum::extract::{Query, State};
use axum::http::{StatusCode, header};
use axum::response::{IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use chrono::{Days, NaiveDate, Weekday};
use serde::Deserialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::{AppState, render};
use crate::db::settings;
use crate::db::users::User;
use crate::error::Error;
use crate::pay::{Assessment, PayPeriod};
use crate::payroll::{self, Payroll, Request, assessment_name};

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/pay", get(page))
        .route("/pay.csv", get(csv))
        .route("/pay.xlsx", get(xlsx))
        .route("/api/v1/pay", get(json))
}

/// The range and rules as a query string gives them; every one may be absent.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct PayQuery {
    from: String,
    to: String,
    period: String,
    week_starts: String,
    assess: String,
}

impl PayQuery {
    /// The request this query asks for, the range defaulting to the seven days up to the
    /// latest with check-ins; or what is wrong with it, one sentence.
    async fn request(&self, state: &AppState) -> Result<Request, WebError> {
        let date = |text: &str, what: &str| -> Result<Option<NaiveDate>, WebError> {
            let text = text.trim();
            if text.is_empty() {
                return Ok(None);
            }
            NaiveDate::parse_from_str(text, "%Y-%m-%d")
                .map(Some)
                .map_err(|_| {
                    invalid(format!(
                        "the {what} day '{text}' is not a date (YYYY-MM-DD)"
                    ))
                })
        };
        let last = crate::db::pay::last_picking_date(&state.db).await?;
        let to = date(&self.to, "last")?
            .or(last)
            .unwrap_or_else(|| chrono::Local::now().date_naive());
        let from = date(&self.from, "first")?.unwrap_or(to - Days::new(6));
        if to < from {
            return Err(invalid(format!(
                "the last day {to} is before the first {from}"
            )));
        }
        if (to - from).num_days() > 366 {
            return Err(invalid("a payroll covers at most a year".to_owned()));
        }
        let week_starts = match self.week_starts.trim() {
            "" => Weekday::Mon,
            text => text
                .parse()
                .map_err(|_| invalid(format!("'{text}' is not a weekday")))?,
        };
        let period = match self.period.trim() {
            "" | "week" => PayPeriod::Week(week_starts),
            "day" => PayPeriod::Day,
            other => {
                return Err(invalid(format!(
                    "'{other}' is not a pay period: day or week"
                )));
            }
        };
        let assessment = match self.assess.trim() {
            "" | "day" => Assessment::Day,
            "spell" => Assessment::Spell,
            "period" => Assessment::Period,
            other => {
                return Err(invalid(format!(
                    "'{other}' is not an assessment: spell, day or period"
                )));
            }
        };
        Ok(Request {
            from,
            to,
            period,
            assessment,
            minimum_wage_per_h: None,
        })
    }
}

fn invalid(message: String) -> WebError {
    WebError::App(Error::Invalid(message))
}

/// The payroll the query asks for, at the farm's stored piece rates.
async fn payroll_of(state: &AppState, query: &PayQuery) -> Result<(Request, Payroll), WebError> {
    let request = query.request(state).await?;
    let rates = settings::pay_rates(&state.db).await?;
    let payroll = payroll::load(&state.db, &request, &rates).await?;
    Ok((request, payroll))
}

/// One choice of a menu.
struct Choice {
    value: &'static str,
    label: &'static str,
    selected: bool,
}

fn menu(choices: &[(&'static str, &'static str)], selected: &str) -> Vec<Choice> {
    choices
        .iter()
        .map(|&(value, label)| Choice {
            value,
            label,
            selected: value == selected,
        })
        .collect()
}

#[derive(Template)]
#[template(path = "pay.html")]
struct PayPage {
    signed_in: Option<User>,
    from: String,
    to: String,
    periods: Vec<Choice>,
    week_starts: Vec<Choice>,
    assessments: Vec<Choice>,
    /// The payroll, or why there is none.
    payroll: Result<Payroll, String>,
    /// The query string of this payroll, for its CSV.
    query: String,
    /// The other rules, as "per spell £x, per period £y".
    other_rules: String,
    assessment: &'static str,
}

const WEEKDAYS: [(&str, &str); 7] = [
    ("mon", "Monday"),
    ("tue", "Tuesday"),
    ("wed", "Wednesday"),
    ("thu", "Thursday"),
    ("fri", "Friday"),
    ("sat", "Saturday"),
    ("sun", "Sunday"),
];

async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
    Query(query): Query<PayQuery>,
) -> Result<Response, WebError> {
    let outcome = payroll_of(&state, &query).await;
    let (status, payroll, request) = match outcome {
        Ok((request, payroll)) => (StatusCode::OK, Ok(payroll), Some(request)),
        Err(WebError::App(Error::Invalid(message))) => {
            (StatusCode::BAD_REQUEST, Err(message), None)
        }
        Err(other) => return Err(other),
    };
    let (period, week_start, assess) = match request.map(|r| (r.period, r.assessment)) {
        Some((PayPeriod::Day, a)) => ("day", Weekday::Mon, a),
        Some((PayPeriod::Week(w), a)) => ("week", w, a),
        None => ("week", Weekday::Mon, Assessment::Day),
    };
    let week_value = WEEKDAYS[week_start.num_days_from_monday() as usize].0;
    let other_rules = match &payroll {
        Ok(p) => Assessment::ALL
            .into_iter()
            .filter(|&a| a != p.assessment)
            .map(|a| {
                format!(
                    "per {} £{}",
                    assessment_name(a),
                    p.totals.topup_by_assessment[&a]
                )
            })
            .collect::<Vec<_>>()
            .join(", "),
        Err(_) => String::new(),
    };
    let (from, to) = match request {
        Some(r) => (r.from.to_string(), r.to.to_string()),
        None => (query.from.clone(), query.to.clone()),
    };
    let page = PayPage {
        signed_in: Some(user),
        query: format!(
            "from={from}&to={to}&period={period}&week_starts={week_value}&assess={}",
            assessment_name(assess)
        ),
        from,
        to,
        periods: menu(&[("week", "Week"), ("day", "Day")], period),
        week_starts: menu(&WEEKDAYS, week_value),
        assessments: menu(
            &[
                ("spell", "each clock record (spell)"),
                ("day", "each day"),
                ("period", "the whole pay period"),
            ],
            assessment_name(assess),
        ),
        payroll,
        other_rules,
        assessment: assessment_name(assess),
    };
    Ok((status, render(&page)?).into_response())
}

async fn csv(
    State(state): State<AppState>,
    Manager(_): Manager,
    Query(query): Query<PayQuery>,
) -> Result<Response, WebError> {
    download(&state, &query, false).await
}

async fn xlsx(
    State(state): State<AppState>,
    Manager(_): Manager,
    Query(query): Query<PayQuery>,
) -> Result<Response, WebError> {
    download(&state, &query, true).await
}

/// The payroll the query asks for as a file, named by its range.
async fn download(state: &AppState, query: &PayQuery, xlsx: bool) -> Result<Response, WebError> {
    let (request, payroll) = payroll_of(state, query).await?;
    let (bytes, content_type, extension) = if xlsx {
        (
            payroll.xlsx()?,
            "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet",
            "xlsx",
        )
    } else {
        (payroll.csv()?, "text/csv; charset=utf-8", "csv")
    };
    Ok((
        [
            (header::CONTENT_TYPE, content_type.to_owned()),
            (
                header::CONTENT_DISPOSITION,
                format!(
                    "attachment; filename=\"payroll-{}-to-{}.{extension}\"",
                    request.from, request.to
                ),
            ),
        ],
        bytes,
    )
        .into_response())
}

async fn json(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
    Query(query): Query<PayQuery>,
) -> Result<Json<Payroll>, ApiError> {
    Ok(Json(payroll_of(&state, &query).await?.1))
}
