//! `GET /plan`: the date picker and the recent plans.

use askama::Template;
use axum::Router;
use axum::extract::{Query, State};
use axum::http::StatusCode;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::get;
use chrono::{Duration, NaiveDate, Utc};
use serde::Deserialize;

use super::status_word;
use crate::db::days;
use crate::db::plans::{self, PlanListing};
use crate::db::users::User;
use crate::format::{hours, parse_date};
use crate::i18n::Lang;
use crate::web::auth::Manager;
use crate::web::error::WebError;
use crate::web::{AppState, render};

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/plan", get(pick_page))
}

/// Plans listed on the date picker.
const RECENT_PLANS: i64 = 20;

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
    /// English: this page is not translated yet (crate::i18n).
    lang: Lang,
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
        lang: Lang::english(),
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
