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

use super::auth::{ApiManager, Manager};
use super::error::{ApiError, WebError};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use super::kept::{Kept, pay_fingerprint};
use super::{AppState, embed_chart, render};
use crate::charts::daily_kg_svg;
use crate::db::overview::{Overview, overview};
use crate::db::stats::{TableCount, table_counts};
use crate::db::users::User;
use crate::db::{Db, settings};
use crate::i18n::Lang;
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
    /// English: the manager's pages stay English (their messages: `locales/en/overview.ftl`).
    lang: Lang,
    overview: Overview,
    backend: &'static str,
    /// The kilograms-per-day chart (SVG from plotters), when there are check-ins.
    daily_chart: Option<String>,
    /// The season's top-up so far under the farm's rules, as far as it is known.
    season_topup: Shown,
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

    /// The week of the workers' list, `2026-06-01` (empty when there is no list).
    fn listed_week(&self) -> String {
        self.overview
            .listed_week
            .map_or_else(String::new, |week| week.to_string())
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

/// The season's top-up so far (every day from the first with data to the last, at the farm's
/// rules), or why it cannot be worked out. A season's payroll reads every check-in — 5 s for
/// the 180-day, 600-worker bench season — so it is worked out in the background, one at a
/// time, and kept by what it was worked out from (`kept`); meanwhile the page shows the last
/// figure, marked as out of date, or that it is being worked out.
#[derive(Clone, Debug, Default)]
pub(super) struct SeasonTopup {
    kept: Kept<std::result::Result<Pence, String>>,
    working: Arc<AtomicBool>,
}

/// The one key the season's figure is kept under.
const SEASON: &str = "season";

/// What the overview shows of the season's top-up.
enum Shown {
    /// Up to date.
    Fresh(std::result::Result<Pence, String>),
    /// From before the latest change, being brought up to date.
    Stale(std::result::Result<Pence, String>),
    /// Not worked out yet.
    Working,
}

impl SeasonTopup {
    async fn shown(&self, state: &AppState, overview: &Overview) -> crate::error::Result<Shown> {
        let (Some(first), Some(last)) = (overview.first_date, overview.last_date) else {
            return Ok(Shown::Fresh(Ok(Pence(0))));
        };
        let fingerprint = format!("{}/{first}/{last}", pay_fingerprint(&state.db).await?);
        let kept = self.kept.latest(SEASON);
        if let Some((at, topup)) = &kept
            && *at == fingerprint
        {
            return Ok(Shown::Fresh(topup.clone()));
        }
        self.work_out(state.db.clone(), first, last, fingerprint);
        Ok(kept.map_or(Shown::Working, |(_, topup)| Shown::Stale(topup)))
    }

    /// Starts working the figure out unless a run is under way.
    fn work_out(&self, db: Db, first: NaiveDate, last: NaiveDate, fingerprint: String) {
        if self.working.swap(true, Ordering::AcqRel) {
            return;
        }
        let this = self.clone();
        tokio::spawn(async move {
            let topup = async {
                let rules = settings::pay_rules(&db).await?;
                let payroll = crate::payroll::load(&db, first, last, &rules, None).await?;
                crate::error::Result::Ok(payroll.totals.topup)
            }
            .await;
            match topup {
                Ok(topup) => this.kept.put(SEASON.into(), fingerprint, Ok(topup)),
                Err(crate::error::Error::Invalid(message)) => {
                    this.kept.put(SEASON.into(), fingerprint, Err(message));
                }
                Err(error) => tracing::warn!(%error, "the season's top-up was not worked out"),
            }
            this.working.store(false, Ordering::Release);
        });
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
    let season_topup = state.season_topup.shown(&state, &overview).await?;
    let backend = match state.db.backend() {
        crate::db::Backend::Sqlite => "SQLite",
        crate::db::Backend::Postgres => "PostgreSQL",
    };
    Ok(render(&OverviewPage {
        signed_in: Some(user),
        lang: Lang::english(),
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
