//! The overview page: the season at a glance (the last import, what is stored, today's and
//! tomorrow's plans), the warnings that need a person, and the kilograms picked per day.
//! Managers only; `GET /api/v1/stats` gives the same facts as JSON.

use askama::Template;
use axum::extract::State;
use axum::response::Html;
use axum::routing::get;
use axum::{Json, Router};
use chrono::NaiveDate;
use serde::Serialize;

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::{AppState, embed_chart, render};
use crate::charts::daily_kg_svg;
use crate::db::overview::{Overview, overview};
use crate::db::stats::{TableCount, table_counts};
use crate::db::users::User;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/", get(page))
        .route("/api/v1/stats", get(json))
}

/// The server's date: what "today" means on the overview.
fn today() -> NaiveDate {
    chrono::Local::now().date_naive()
}

#[derive(Template)]
#[template(path = "overview.html")]
struct OverviewPage {
    signed_in: Option<User>,
    overview: Overview,
    backend: &'static str,
    /// The kilograms-per-day chart (SVG from plotters), when there are check-ins.
    daily_chart: Option<String>,
}

/// Workers without data listed by name on the page; the rest are counted.
const WORKERS_LISTED: usize = 20;

impl OverviewPage {
    /// The workers without data the page names.
    fn workers_listed(&self) -> &[String] {
        let all = &self.overview.workers_without_data;
        &all[..all.len().min(WORKERS_LISTED)]
    }

    /// How many workers without data are only counted.
    fn workers_not_listed(&self) -> usize {
        self.overview.workers_without_data.len() - self.workers_listed().len()
    }

    fn warnings(&self) -> usize {
        let o = &self.overview;
        o.fields_to_review.len() + o.rejects_waiting.len() + o.workers_without_data.len()
    }

    /// When the last import started, to the second: `2026-05-04 21:03:11 UTC`.
    fn started(&self) -> String {
        self.overview
            .last_import
            .as_ref()
            .map_or_else(String::new, |i| crate::format::instant_s(&i.started_at))
    }
}

async fn page(
    State(state): State<AppState>,
    Manager(user): Manager,
) -> Result<Html<String>, WebError> {
    let overview = overview(&state.db, today()).await?;
    let days: Vec<(NaiveDate, f64)> = overview.daily_kg.iter().map(|d| (d.date, d.kg)).collect();
    let daily_chart = (!days.is_empty())
        .then(|| embed_chart(daily_kg_svg(&days)))
        .flatten();
    let backend = match state.db.backend() {
        crate::db::Backend::Sqlite => "SQLite",
        crate::db::Backend::Postgres => "PostgreSQL",
    };
    Ok(render(&OverviewPage {
        signed_in: Some(user),
        overview,
        backend,
        daily_chart,
    })?)
}

/// The overview's facts and the row count of every table.
#[derive(Serialize)]
struct Stats {
    tables: Vec<TableCount>,
    #[serde(flatten)]
    overview: Overview,
}

async fn json(
    State(state): State<AppState>,
    ApiManager(_): ApiManager,
) -> Result<Json<Stats>, ApiError> {
    Ok(Json(Stats {
        tables: table_counts(&state.db).await?,
        overview: overview(&state.db, today()).await?,
    }))
}
