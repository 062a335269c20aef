//! The Pay page (managers only): each worker's hours, piece pay, minimum wage and top-up per
//! pay period for a range of days (`crate::payroll`), with what the other assessment rules
//! would pay, and the payroll CSV to download; `GET /api/v1/pay` gives the same document as
//! `harvest pay --json`, by API token.

use askama::Template;
use axum::body::Bytes;
use axum::extract::{Query, State};
use axum::http::{StatusCode, header};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::get;
use axum::{Json, Router};
use chrono::{Days, NaiveDate, Weekday};
use serde::Deserialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::kept::pay_fingerprint;
use super::{AppState, render};
use crate::db::settings;
use crate::db::users::User;
use crate::error::Error;
use crate::i18n::Lang;
use crate::pay::{Assessment, PayPeriod, PayRules};
use crate::payroll::{self, Payroll};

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

/// What a query asks for: the days and the rules to pay them by.
struct Asked {
    from: NaiveDate,
    to: NaiveDate,
    rules: PayRules,
}

impl PayQuery {
    /// What this query asks for: the range defaulting to the seven days up to the latest with
    /// check-ins, the period and assessment to the farm's; or what is wrong with it, one
    /// sentence.
    async fn asked(&self, state: &AppState) -> Result<Asked, WebError> {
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
        let mut rules = settings::pay_rules(&state.db).await?;
        let stored_first = match rules.period {
            PayPeriod::Week(first) => first,
            PayPeriod::Day => Weekday::Mon,
        };
        let first = match self.week_starts.trim() {
            "" => stored_first,
            text => text
                .parse()
                .map_err(|_| invalid(format!("'{text}' is not a weekday")))?,
        };
        rules.period = match (self.period.trim(), rules.period) {
            ("", PayPeriod::Day) | ("day", _) => PayPeriod::Day,
            ("" | "week", _) => PayPeriod::Week(first),
            (other, _) => {
                return Err(invalid(format!(
                    "'{other}' is not a pay period: day or week"
                )));
            }
        };
        rules.assessment = match self.assess.trim() {
            "" => rules.assessment,
            text => Assessment::parse(text).ok_or_else(|| {
                invalid(format!(
                    "'{text}' is not an assessment: spell, day or period"
                ))
            })?,
        };
        Ok(Asked { from, to, rules })
    }
}

fn invalid(message: String) -> WebError {
    WebError::App(Error::Invalid(message))
}

/// The payroll the query asks for, at the farm's stored rules.
async fn payroll_of(state: &AppState, query: &PayQuery) -> Result<(Asked, Payroll), WebError> {
    let asked = query.asked(state).await?;
    let payroll = payroll::load(&state.db, asked.from, asked.to, &asked.rules, None).await?;
    Ok((asked, payroll))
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
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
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
    let fingerprint = pay_fingerprint(&state.db).await?;
    let key = format!(
        "pay/{}/{}|{}|{}|{}|{}",
        user.login,
        query.from.trim(),
        query.to.trim(),
        query.period.trim(),
        query.week_starts.trim(),
        query.assess.trim()
    );
    if let Some(html) = state.pay_pages.get(&key, &fingerprint) {
        return Ok(Html(html).into_response());
    }
    let (status, html) = rendered(&state, user, &query).await?;
    if status == StatusCode::OK {
        state
            .pay_pages
            .put(key, fingerprint, Bytes::from(html.clone()));
    }
    Ok((status, Html(html)).into_response())
}

/// The page `query` asks for, with its status: a query with a problem is shown back with it.
async fn rendered(
    state: &AppState,
    user: User,
    query: &PayQuery,
) -> Result<(StatusCode, String), WebError> {
    let outcome = payroll_of(state, query).await;
    let (status, payroll, asked) = match outcome {
        Ok((asked, payroll)) => (StatusCode::OK, Ok(payroll), Some(asked)),
        Err(WebError::App(Error::Invalid(message))) => {
            (StatusCode::BAD_REQUEST, Err(message), None)
        }
        Err(other) => return Err(other),
    };
    let (period, week_start, assess) =
        match asked.as_ref().map(|a| (a.rules.period, a.rules.assessment)) {
            Some((PayPeriod::Day, a)) => ("day", Weekday::Mon, a),
            Some((PayPeriod::Week(w), a)) => ("week", w, a),
            None => ("week", Weekday::Mon, Assessment::Day),
        };
    let week_value = WEEKDAYS[week_start.num_days_from_monday() as usize].0;
    let other_rules = match &payroll {
        Ok(p) => Assessment::ALL
            .into_iter()
            .filter(|&a| a != p.assessment)
            .map(|a| format!("per {} £{}", a.as_str(), p.totals.topup_by_assessment[&a]))
            .collect::<Vec<_>>()
            .join(", "),
        Err(_) => String::new(),
    };
    let (from, to) = match &asked {
        Some(a) => (a.from.to_string(), a.to.to_string()),
        None => (query.from.clone(), query.to.clone()),
    };
    let page = PayPage {
        signed_in: Some(user),
        lang: Lang::english(),
        query: format!(
            "from={from}&to={to}&period={period}&week_starts={week_value}&assess={}",
            assess.as_str()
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
            assess.as_str(),
        ),
        payroll,
        other_rules,
        assessment: assess.as_str(),
    };
    Ok((status, render(&page)?.0))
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
    let (asked, payroll) = payroll_of(state, query).await?;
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
                    asked.from, asked.to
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
