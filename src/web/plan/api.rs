//! The plans API: list, read and publish stored plans with a bearer token.

use axum::extract::{Path, Query, State};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::Deserialize;

use crate::db::plans::{self, PlanListing, Publication, StoredPlan};
use crate::error::Error;
use crate::format::parse_date;
use crate::web::AppState;
use crate::web::auth::ApiManager;
use crate::web::error::{ApiError, WebError};

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/api/v1/plans", get(api_list))
        .route("/api/v1/plans/{id}", get(api_plan))
        .route("/api/v1/plans/{id}/publish", post(api_publish))
}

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
    ApiManager(user): ApiManager,
    Path(id): Path<i64>,
) -> Result<Json<Publication>, ApiError> {
    Ok(Json(
        plans::publish(&state.db, id, &user.login)
            .await?
            .ok_or(WebError::NotFound)?,
    ))
}
