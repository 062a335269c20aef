//! The overview page: the season at a glance (the last import, what is stored, today's and
//! tomorrow's plans, yesterday, the season's top-up so far), the warnings that need a person,
//! and the kilograms picked per day.
//! Managers only; `GET /api/v1/stats` gives the same facts as JSON.

use askama::Template;
use axum::extract::State;
use axum::response::Html;
use axum::routing::get;
use axum::{Json, Router};
use chrono::NaiveDate;
use serde::Serialize;

use std::sync::{Arc, Mutex, PoisonError};

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use super::{AppState, embed_chart, render};
use crate::charts::daily_kg_svg;
use crate::db::overview::{Overview, data_version, overview};
use crate::db::stats::{TableCount, table_counts};
use crate::db::users::User;
use crate::db::{Db, audit, settings};
use crate::pay::Pence;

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
    /// The season's top-up so far under the farm's rules, or why it cannot be worked out.
    season_topup: Result<Pence, String>,
}

/// The season's top-up so far, kept with the fingerprint it was worked out from: the data's
/// version (`db::overview::data_version`: the newest import and the overrides) and the newest
/// audit event (every pay rule and hours correction writes one). A season's payroll reads
/// every check-in, a second or more on a large farm; the overview is opened far more often
/// than either changes.
#[derive(Clone, Debug, Default)]
pub(super) struct SeasonTopup(Arc<Mutex<Option<(String, Pence)>>>);

impl SeasonTopup {
    async fn get(&self, db: &Db, overview: &Overview) -> crate::error::Result<Pence> {
        let (Some(first), Some(last)) = (overview.first_date, overview.last_date) else {
            return Ok(Pence(0));
        };
        let newest_event = audit::latest(db, None, 1)
            .await?
            .first()
            .map_or(0, |e| e.id);
        let fingerprint = format!("{}/{newest_event}/{first}/{last}", data_version(db).await?);
        let kept = self
            .0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone();
        if let Some((kept_for, topup)) = kept
            && kept_for == fingerprint
        {
            return Ok(topup);
        }
        let rules = settings::pay_rules(db).await?;
        let topup = crate::payroll::load(db, first, last, &rules, None)
            .await?
            .totals
            .topup;
        *self.0.lock().unwrap_or_else(PoisonError::into_inner) = Some((fingerprint, topup));
        Ok(topup)
    }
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
    let season_topup = match state.season_topup.get(&state.db, &overview).await {
        Ok(topup) => Ok(topup),
        Err(crate::error::Error::Invalid(message)) => Err(message),
        Err(other) => return Err(other.into()),
    };
    let backend = match state.db.backend() {
        crate::db::Backend::Sqlite => "SQLite",
        crate::db::Backend::Postgres => "PostgreSQL",
    };
    Ok(render(&OverviewPage {
        signed_in: Some(user),
        overview,
        backend,
        daily_chart,
        season_topup,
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
