//! `GET /healthz`, for a load balancer or a monitor: no login, and a real query of the
//! database (its migration level), so that "up" means "can serve pages", not just "the
//! process answers".

use std::time::Duration;

use axum::Json;
use axum::extract::State;
use axum::http::StatusCode;
use axum::response::{IntoResponse, Response};
use serde::Serialize;

use super::AppState;
use crate::db::Backend;

/// How long the database may take to answer before the server is reported unavailable: well
/// under a proxy's health-check timeout, and under the pool's own wait for a connection.
const DATABASE_WAIT: Duration = Duration::from_secs(3);

/// The answer: `ok` with the database's kind and migration, or `unavailable`.
#[derive(Debug, Serialize)]
struct Health {
    status: &'static str,
    /// `sqlite` or `postgres`.
    database: &'static str,
    /// The last migration applied (when the database answered).
    #[serde(skip_serializing_if = "Option::is_none")]
    migration: Option<i64>,
}

/// 200 `{"status":"ok",…}` when the database answers, 503 `{"status":"unavailable",…}`
/// when it does not (the cause goes to the log, not to an unauthenticated caller).
pub(super) async fn healthz(State(state): State<AppState>) -> Response {
    let database = match state.db.backend() {
        Backend::Sqlite => "sqlite",
        Backend::Postgres => "postgres",
    };
    let answer = tokio::time::timeout(DATABASE_WAIT, state.db.migration_level()).await;
    match answer {
        Ok(Ok(migration)) => Json(Health {
            status: "ok",
            database,
            migration: Some(migration),
        })
        .into_response(),
        failed => {
            match failed {
                Ok(Err(error)) => tracing::warn!(%error, "health check: the database failed"),
                _ => tracing::warn!(
                    wait_s = DATABASE_WAIT.as_secs(),
                    "health check: the database did not answer"
                ),
            }
            let health = Health {
                status: "unavailable",
                database,
                migration: None,
            };
            (StatusCode::SERVICE_UNAVAILABLE, Json(health)).into_response()
        }
    }
}
