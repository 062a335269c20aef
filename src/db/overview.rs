//! The season at a glance, for the overview page and `GET /api/v1/stats`: the last import,
//! how much is stored, the plans of today and tomorrow, and what needs a person.

use chrono::NaiveDate;
use importers::Kind;
use serde::Serialize;

use crate::db::Db;
use crate::db::days::week_start;
use crate::error::Result;
use crate::on_pool;

/// Recent imports whose rejected rows count as waiting for a person.
const RECENT_IMPORTS: i64 = 20;

/// The newest finished import and its result.
#[derive(Clone, Debug, PartialEq, Serialize, sqlx::FromRow)]
pub struct LastImport {
    /// Its id (the page is `/imports/{id}`).
    pub id: i64,
    /// The file's name.
    pub file_name: String,
    /// What it held.
    #[sqlx(try_from = "String")]
    pub kind: Kind,
    /// Rows stored.
    pub accepted: i64,
    /// Rows already stored before (skipped).
    pub duplicates: i64,
    /// Rows rejected.
    pub rejected: i64,
    /// When it started (RFC 3339, UTC).
    pub started_at: String,
}

/// The plans stored for one date.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PlanStatus {
    /// The date.
    pub date: NaiveDate,
    /// `published` when a plan of the date is published, else `draft` when there is a
    /// draft, else `none`.
    pub status: &'static str,
    /// The plan the status is of: the published one, else the latest draft.
    pub plan_id: Option<i64>,
}

/// An import with rejected rows.
#[derive(Clone, Debug, PartialEq, Serialize, sqlx::FromRow)]
pub struct RejectsWaiting {
    /// The import's id.
    pub import_id: i64,
    /// Its file.
    pub file_name: String,
    /// How many rows it rejected.
    pub rejected: i64,
}

/// A field that cannot be planned or modelled until someone describes it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldToReview {
    /// The field's id.
    pub field_id: String,
    /// Whether its fruit is unknown (its check-ins are left out of the model until set).
    pub fruit_unknown: bool,
}

/// Kilograms checked in on one date.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DailyWeight {
    /// The date.
    pub date: NaiveDate,
    /// Kilograms checked in.
    pub kg: f64,
}

/// Everything the overview shows.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Overview {
    /// The newest finished import.
    pub last_import: Option<LastImport>,
    /// Workers known.
    pub workers: i64,
    /// Fields known.
    pub fields: i64,
    /// Dates with check-ins.
    pub days_of_data: i64,
    /// The first date with check-ins.
    pub first_date: Option<NaiveDate>,
    /// The last date with check-ins.
    pub last_date: Option<NaiveDate>,
    /// The latest date with check-ins, when it has a published plan: a day under way, which
    /// the Today page follows (issue 31).
    pub under_way: Option<NaiveDate>,
    /// The plans of today (the server's date).
    pub today: PlanStatus,
    /// The plans of tomorrow.
    pub tomorrow: PlanStatus,
    /// The latest date with a plan, and its status.
    pub latest_plan: Option<PlanStatus>,
    /// Fields with an unknown fruit or not yet described by a field map.
    pub fields_to_review: Vec<FieldToReview>,
    /// Recent imports with rejected rows.
    pub rejects_waiting: Vec<RejectsWaiting>,
    /// The week of the latest weekly worker list (its Monday).
    pub listed_week: Option<NaiveDate>,
    /// Workers available on that list with no data at any fruit (level −1 everywhere).
    pub workers_without_data: Vec<String>,
    /// Kilograms picked per date, in date order.
    pub daily_kg: Vec<DailyWeight>,
}

/// Reads the overview, taking `today` as the current date.
#[tracing::instrument(skip(db))]
pub async fn overview(db: &Db, today: NaiveDate) -> Result<Overview> {
    let tomorrow = today.succ_opt().unwrap_or(today);
    let (last_import, workers, fields, span, latest_plan, fields_to_review) = on_pool!(db, pool => {
        let last_import: Option<LastImport> = sqlx::query_as(
            "SELECT id, file_name, kind, accepted, duplicates, rejected, started_at
             FROM imports WHERE finished_at IS NOT NULL ORDER BY id DESC LIMIT 1",
        )
        .fetch_optional(pool)
        .await?;
        let workers: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM workers").fetch_one(pool).await?;
        let fields: i64 = sqlx::query_scalar("SELECT COUNT(*) FROM fields").fetch_one(pool).await?;
        let span: (i64, Option<NaiveDate>, Option<NaiveDate>) = sqlx::query_as(
            "SELECT COUNT(DISTINCT date), MIN(date), MAX(date) FROM check_ins",
        )
        .fetch_one(pool)
        .await?;
        let latest_plan: Option<(NaiveDate, String, i64)> = sqlx::query_as(
            "SELECT date, status, id FROM plans WHERE status <> 'superseded'
             ORDER BY date DESC, CASE status WHEN 'published' THEN 0 ELSE 1 END, id DESC LIMIT 1",
        )
        .fetch_optional(pool)
        .await?;
        let fields_to_review: Vec<(String, bool)> = sqlx::query_as(
            "SELECT id, fruit IS NULL FROM fields WHERE fruit IS NULL OR needs_review ORDER BY id",
        )
        .fetch_all(pool)
        .await?;
        (last_import, workers, fields, span, latest_plan, fields_to_review)
    });
    let (rejects_waiting, listed_week, daily_kg) = on_pool!(db, pool => {
        let rejects: Vec<RejectsWaiting> = sqlx::query_as(
            "SELECT id AS import_id, file_name, rejected FROM
               (SELECT id, file_name, rejected FROM imports WHERE finished_at IS NOT NULL
                ORDER BY id DESC LIMIT $1) recent
             WHERE rejected > 0 ORDER BY id DESC",
        )
        .bind(RECENT_IMPORTS)
        .fetch_all(pool)
        .await?;
        let week: Option<NaiveDate> = sqlx::query_scalar("SELECT MAX(week_start) FROM availability")
            .fetch_one(pool)
            .await?;
        let daily: Vec<(NaiveDate, i64)> = sqlx::query_as(
            "SELECT date, CAST(SUM(weight_g) AS BIGINT) FROM check_ins GROUP BY date ORDER BY date",
        )
        .fetch_all(pool)
        .await?;
        (rejects, week, daily)
    });
    let under_way = match span.2 {
        Some(last) => {
            let published: Option<i64> = on_pool!(db, pool => {
                sqlx::query_scalar("SELECT id FROM plans WHERE date = $1 AND status = 'published'")
                    .bind(last)
                    .fetch_optional(pool)
                    .await?
            });
            published.map(|_| last)
        }
        None => None,
    };
    let workers_without_data = match listed_week {
        Some(week) => workers_without_data(db, week_start(week)).await?,
        None => Vec::new(),
    };
    Ok(Overview {
        last_import,
        workers,
        fields,
        days_of_data: span.0,
        first_date: span.1,
        last_date: span.2,
        under_way,
        today: plan_status(db, today).await?,
        tomorrow: plan_status(db, tomorrow).await?,
        latest_plan: latest_plan.map(|(date, status, id)| PlanStatus {
            date,
            status: status_name(Some(&status)),
            plan_id: Some(id),
        }),
        fields_to_review: fields_to_review
            .into_iter()
            .map(|(field_id, fruit_unknown)| FieldToReview {
                field_id,
                fruit_unknown,
            })
            .collect(),
        rejects_waiting,
        listed_week,
        workers_without_data,
        daily_kg: daily_kg
            .into_iter()
            .map(|(date, weight_g)| DailyWeight {
                date,
                kg: weight_g as f64 / 1000.0,
            })
            .collect(),
    })
}

fn status_name(status: Option<&str>) -> &'static str {
    match status {
        Some("published") => "published",
        Some(_) => "draft",
        None => "none",
    }
}

/// Whether `date` has a published plan, a draft, or none, and which plan.
#[tracing::instrument(skip(db))]
pub async fn plan_status(db: &Db, date: NaiveDate) -> Result<PlanStatus> {
    // A superseded plan never counts: its date has a published plan.
    let shown: Option<(String, i64)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT status, id FROM plans WHERE date = $1 AND status <> 'superseded'
             ORDER BY CASE status WHEN 'published' THEN 0 ELSE 1 END, id DESC LIMIT 1",
        )
        .bind(date)
        .fetch_optional(pool)
        .await?
    });
    Ok(PlanStatus {
        date,
        status: status_name(shown.as_ref().map(|(status, _)| status.as_str())),
        plan_id: shown.map(|(_, id)| id),
    })
}

/// The available workers on the list of the week starting `week` who have no level at any
/// fruit in the stored model, sorted.
#[tracing::instrument(skip(db))]
async fn workers_without_data(db: &Db, week: NaiveDate) -> Result<Vec<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT a.worker_id FROM availability a
             WHERE a.week_start = $1 AND a.available
               AND NOT EXISTS (SELECT 1 FROM worker_skills s
                               WHERE s.worker_id = a.worker_id AND s.level >= 0)
             ORDER BY a.worker_id",
        )
        .bind(week)
        .fetch_all(pool)
        .await?
    }))
}

/// A cheap fingerprint of what a season replay depends on: the newest import and the
/// manager's overrides. A replay kept under an older fingerprint is out of date.
#[tracing::instrument(skip(db))]
pub async fn data_version(db: &Db) -> Result<String> {
    let (import, overrides, set_at): (Option<i64>, (i64, Option<i64>), Option<String>) = on_pool!(db, pool => {
        let import: Option<i64> = sqlx::query_scalar("SELECT MAX(id) FROM imports")
            .fetch_one(pool)
            .await?;
        let (count, levels, set_at): (i64, Option<i64>, Option<String>) =
            sqlx::query_as("SELECT COUNT(*), CAST(SUM(level) AS BIGINT), MAX(set_at) FROM expertise_overrides")
                .fetch_one(pool)
                .await?;
        (import, (count, levels), set_at)
    });
    Ok(format!(
        "{}-{}-{}-{}",
        import.unwrap_or(0),
        overrides.0,
        overrides.1.unwrap_or(0),
        set_at.unwrap_or_default()
    ))
}
