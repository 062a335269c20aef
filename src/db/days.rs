//! What a picking day starts from, read from the stored imports: the teams' work (the
//! evening's yield estimates grouped by team leader), the workers on the weekly list, and the
//! check-ins that show who actually came and in which team.

use std::collections::BTreeMap;

use chrono::{Datelike, Duration, NaiveDate};
use importers::{CheckIn, Fruit};

use crate::db::Db;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::planning::{FieldWork, TeamWork};

/// An open start of a date range. (Not `NaiveDate::MIN`: PostgreSQL's DATE cannot hold it,
/// and SQLite's text dates sort only for four-digit years.)
pub const EARLIEST: NaiveDate = NaiveDate::from_ymd_opt(1, 1, 1).expect("a valid date");
/// The last date both backends store and sort alike: an open end of a date range.
pub const LATEST: NaiveDate = NaiveDate::from_ymd_opt(9999, 12, 31).expect("a valid date");

#[derive(sqlx::FromRow)]
struct EstimateRow {
    date: NaiveDate,
    field_id: String,
    fruit: Option<String>,
    estimated_yield_g: i64,
    team_leader: Option<String>,
}

/// The teams' work of every date from `from` to `to` (inclusive) with yield estimates:
/// each team leader's fields, in field order, teams in team-leader order. The day's team
/// leader comes from the estimate sheet, else from the field map.
///
/// A field whose fruit is not known yet, or with no team leader at all, cannot be planned:
/// that is an error naming it, not a silent omission.
#[tracing::instrument(skip(db))]
pub async fn team_work(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
) -> Result<BTreeMap<NaiveDate, Vec<TeamWork>>> {
    let rows: Vec<EstimateRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT y.date, y.field_id, f.fruit, y.estimated_yield_g,
                    COALESCE(y.team_leader, f.team_leader) AS team_leader
             FROM yield_estimates y JOIN fields f ON f.id = y.field_id
             WHERE y.date >= $1 AND y.date <= $2",
        )
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?
    });
    let mut days: BTreeMap<NaiveDate, BTreeMap<String, Vec<FieldWork>>> = BTreeMap::new();
    for row in rows {
        let fruit = row.fruit.as_deref().and_then(Fruit::parse).ok_or_else(|| {
            Error::Invalid(format!(
                "field {} has an estimate for {} but no fruit yet: import a field map that gives it",
                row.field_id, row.date
            ))
        })?;
        let team_leader = row.team_leader.ok_or_else(|| {
            Error::Invalid(format!(
                "field {} on {} has no team leader in the estimate sheet or the field map",
                row.field_id, row.date
            ))
        })?;
        days.entry(row.date)
            .or_default()
            .entry(team_leader)
            .or_default()
            .push(FieldWork {
                field_id: row.field_id,
                fruit,
                estimated_yield_g: row.estimated_yield_g as u64,
            });
    }
    Ok(days
        .into_iter()
        .map(|(date, teams)| (date, TeamWork::by_team_leader(teams)))
        .collect())
}

/// The Monday of the ISO week `date` is in: the key of the weekly worker list.
pub fn week_start(date: NaiveDate) -> NaiveDate {
    date - Duration::days(i64::from(date.weekday().num_days_from_monday()))
}

/// The workers on the weekly list of `date`'s week who are marked available, sorted.
#[tracing::instrument(skip(db))]
pub async fn listed_workers(db: &Db, date: NaiveDate) -> Result<Vec<String>> {
    let workers: Vec<String> = on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT worker_id FROM availability WHERE week_start = $1 AND available ORDER BY worker_id",
        )
        .bind(week_start(date))
        .fetch_all(pool)
        .await?
    });
    Ok(workers)
}

/// Every check-in from `from` to `to` (inclusive), by date.
#[tracing::instrument(skip(db))]
pub async fn check_ins(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
) -> Result<BTreeMap<NaiveDate, Vec<CheckIn>>> {
    let rows: Vec<(String, String, NaiveDate, i32, i64)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT worker_id, field_id, date, time_s, weight_g FROM check_ins
             WHERE date >= $1 AND date <= $2",
        )
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?
    });
    let mut days: BTreeMap<NaiveDate, Vec<CheckIn>> = BTreeMap::new();
    for (worker_id, field_id, date, time_s, weight_g) in rows {
        days.entry(date).or_default().push(CheckIn {
            worker_id,
            field_id,
            date,
            time_s: time_s as u32,
            weight_g: weight_g as u32,
        });
    }
    Ok(days)
}

/// The workers who checked in at least one tray on `check_ins`' day, sorted: who came.
pub fn workers_who_came(check_ins: &[CheckIn]) -> Vec<String> {
    let mut workers: Vec<String> = check_ins.iter().map(|c| c.worker_id.clone()).collect();
    workers.sort();
    workers.dedup();
    workers
}

/// One field's estimate for a date as the evening sheet gave it, before any planning rule is
/// applied: the fruit or team leader may still be unknown.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldEstimate {
    /// The field.
    pub field_id: String,
    /// Its fruit, when a field map gave it.
    pub fruit: Option<Fruit>,
    /// The estimated ripe yield, in grams.
    pub estimated_yield_g: u64,
    /// The day's team leader from the sheet, else the field map's.
    pub team_leader: Option<String>,
}

/// The yield estimates of `date`, by field id.
#[tracing::instrument(skip(db))]
pub async fn estimates(db: &Db, date: NaiveDate) -> Result<Vec<FieldEstimate>> {
    let rows: Vec<EstimateRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT y.date, y.field_id, f.fruit, y.estimated_yield_g,
                    COALESCE(y.team_leader, f.team_leader) AS team_leader
             FROM yield_estimates y JOIN fields f ON f.id = y.field_id
             WHERE y.date = $1 ORDER BY y.field_id",
        )
        .bind(date)
        .fetch_all(pool)
        .await?
    });
    Ok(rows
        .into_iter()
        .map(|row| FieldEstimate {
            field_id: row.field_id,
            fruit: row.fruit.as_deref().and_then(Fruit::parse),
            estimated_yield_g: row.estimated_yield_g.max(0) as u64,
            team_leader: row.team_leader.filter(|t| !t.trim().is_empty()),
        })
        .collect())
}

/// The date to plan next: the earliest date with yield estimates and no published plan, or
/// `None` when there is none (the picker then suggests tomorrow).
///
/// Only dates after the last check-in count: a farm that imported its past season (as the
/// demo does) has estimates for every past day and no plan published here, and a day with
/// check-ins has been picked already (issue 12, "Smaller things": the season's next day).
#[tracing::instrument(skip(db))]
pub async fn next_date_to_plan(db: &Db) -> Result<Option<NaiveDate>> {
    let found: Option<NaiveDate> = on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT MIN(y.date) FROM yield_estimates y
             WHERE y.date > COALESCE((SELECT MAX(c.date) FROM check_ins c), $1)
               AND NOT EXISTS (
                   SELECT 1 FROM plans p WHERE p.date = y.date AND p.status = 'published')",
        )
        .bind(EARLIEST)
        .fetch_one(pool)
        .await?
    });
    Ok(found)
}
