//! What pay reads and keeps of the store for a range of dates: each worker's days, with their
//! time clock spells (`timesheet_spells`, migration 0021), a manager's correction of the day's
//! hours (`hours_corrections`, migration 0022: kept, shown, audited) and their trays with the
//! fruit of the field each came from.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::Db;
use crate::error::{Error, Result};
use crate::pay::{Spell, Tray, WorkerDay};
use crate::{on_pool, on_tx};

/// A tray as read: worker, date, time, weight, its field's fruit, the field.
type TrayRow = (String, NaiveDate, i32, i64, Option<String>, String);

/// A spell as read: worker, date, clock-in, clock-out, break minutes.
type SpellRow = (String, NaiveDate, i32, i32, i32);

/// Every worker's (or one worker's) days from `from` to `to` (inclusive) that have a spell or
/// a tray, by worker and date. A tray from a field no field map names a fruit for cannot be
/// priced: refused, naming the field.
#[tracing::instrument(skip(db))]
pub async fn worker_days(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
    worker: Option<&str>,
) -> Result<Vec<WorkerDay>> {
    let worker = worker.unwrap_or_default();
    let (trays, spells): (Vec<TrayRow>, Vec<SpellRow>) = on_pool!(db, pool => {
        let trays = sqlx::query_as(
            "SELECT c.worker_id, c.date, c.time_s, c.weight_g, f.fruit, c.field_id
                 FROM check_ins c JOIN fields f ON f.id = c.field_id
                 WHERE c.date >= $1 AND c.date <= $2 AND ($3 = '' OR c.worker_id = $3)",
        )
        .bind(from)
        .bind(to)
        .bind(worker)
        .fetch_all(pool)
        .await?;
        let spells = sqlx::query_as(
            "SELECT worker_id, date, clock_in_s, clock_out_s, break_min FROM timesheet_spells
             WHERE date >= $1 AND date <= $2 AND ($3 = '' OR worker_id = $3)",
        )
        .bind(from)
        .bind(to)
        .bind(worker)
        .fetch_all(pool)
        .await?;
        (trays, spells)
    });
    let corrections = corrections(db, from, to)
        .await?
        .into_iter()
        .filter(|c| worker.is_empty() || c.worker_id == worker);
    let mut days: BTreeMap<(String, NaiveDate), WorkerDay> = BTreeMap::new();
    fn entry(
        days: &mut BTreeMap<(String, NaiveDate), WorkerDay>,
        worker_id: String,
        date: NaiveDate,
    ) -> &mut WorkerDay {
        days.entry((worker_id.clone(), date))
            .or_insert_with(|| WorkerDay {
                worker_id,
                date,
                spells: Vec::new(),
                trays: Vec::new(),
                corrected_paid_s: None,
            })
    }
    for (worker_id, date, time_s, weight_g, fruit, field_id) in trays {
        let fruit = fruit.as_deref().and_then(Fruit::parse).ok_or_else(|| {
            Error::Invalid(format!(
                "field {field_id} has no fruit, so its trays cannot be paid: import a field map"
            ))
        })?;
        entry(&mut days, worker_id, date).trays.push(Tray {
            time_s: time_s as u32,
            fruit,
            weight_g: weight_g as u32,
        });
    }
    for (worker_id, date, clock_in_s, clock_out_s, break_min) in spells {
        entry(&mut days, worker_id, date).spells.push(Spell {
            start_s: clock_in_s as u32,
            end_s: clock_out_s as u32,
            break_s: break_min as u32 * 60,
        });
    }
    for c in corrections {
        entry(&mut days, c.worker_id, c.date).corrected_paid_s = Some(c.paid_s);
    }
    let mut days: Vec<WorkerDay> = days.into_values().collect();
    for day in &mut days {
        day.trays.sort_by_key(|t| t.time_s);
        day.spells.sort_by_key(|s| s.start_s);
    }
    Ok(days)
}

/// The latest day with a check-in, if any: where the Pay page starts.
#[tracing::instrument(skip(db))]
pub async fn last_picking_date(db: &Db) -> Result<Option<NaiveDate>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar("SELECT MAX(date) FROM check_ins").fetch_one(pool).await?
    }))
}

/// Per day from `from` to `to`, the grams and trays of `fruit` picked: what a piece rate would
/// have paid (the Settings page's check).
#[tracing::instrument(skip(db))]
pub async fn picked_by_day(
    db: &Db,
    fruit: Fruit,
    from: NaiveDate,
    to: NaiveDate,
) -> Result<Vec<(NaiveDate, u64, u64)>> {
    let rows: Vec<(NaiveDate, i64, i64)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT d.date, CAST(SUM(d.weight_g) AS BIGINT), CAST(SUM(d.trays) AS BIGINT)
             FROM worker_field_days d JOIN fields f ON f.id = d.field_id
             WHERE f.fruit = $1 AND d.date >= $2 AND d.date <= $3
             GROUP BY d.date ORDER BY d.date",
        )
        .bind(fruit.as_str())
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?
    });
    Ok(rows
        .into_iter()
        .map(|(date, g, trays)| (date, g.max(0) as u64, trays.max(0) as u64))
        .collect())
}

/// A manager's correction of a worker's paid time on a day.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Correction {
    /// The worker.
    pub worker_id: String,
    /// The day.
    pub date: NaiveDate,
    /// The paid seconds that replace the clock's or the scans' estimate.
    pub paid_s: u32,
    /// Why, in the manager's words.
    pub reason: String,
    /// Who corrected it.
    pub corrected_by: String,
    /// When, RFC 3339 UTC.
    pub corrected_at: String,
}

/// The corrections of the days `from` to `to`, by worker and date.
#[tracing::instrument(skip(db))]
pub async fn corrections(db: &Db, from: NaiveDate, to: NaiveDate) -> Result<Vec<Correction>> {
    let rows: Vec<(String, NaiveDate, i32, String, String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT worker_id, date, paid_s, reason, corrected_by, corrected_at
             FROM hours_corrections WHERE date >= $1 AND date <= $2
             ORDER BY worker_id, date",
        )
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?
    });
    rows.into_iter()
        .map(
            |(worker_id, date, paid_s, reason, corrected_by, corrected_at)| {
                Ok(Correction {
                    paid_s: u32::try_from(paid_s).map_err(|_| {
                        Error::Corrupt(format!(
                            "hours correction of {worker_id} on {date}: {paid_s} s"
                        ))
                    })?,
                    worker_id,
                    date,
                    reason,
                    corrected_by,
                    corrected_at,
                })
            },
        )
        .collect()
}

/// The longest paid day a correction may give: 16 hours, as a timesheet's day.
pub const LONGEST_CORRECTED_S: u32 = 16 * 3600;

/// Corrects `worker_id`'s paid time on `date` to `paid_s` (replacing an earlier correction),
/// or with `None` removes the correction; audited with `reason`, as `actor`. An unknown worker,
/// a day over 16 hours or a reason over 500 characters is [`Error::Invalid`] and changes
/// nothing.
#[tracing::instrument(skip(db))]
pub async fn correct_hours(
    db: &Db,
    worker_id: &str,
    date: NaiveDate,
    paid_s: Option<u32>,
    reason: &str,
    actor: &str,
) -> Result<()> {
    let reason = reason.trim();
    if reason.chars().count() > 500 {
        return Err(Error::Invalid(
            "a reason holds at most 500 characters".into(),
        ));
    }
    if paid_s.is_some_and(|s| s > LONGEST_CORRECTED_S) {
        return Err(Error::Invalid("a day holds at most 16 hours".into()));
    }
    let mut tx = db.begin().await?;
    let known: Option<String> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar("SELECT id FROM workers WHERE id = $1")
            .bind(worker_id)
            .fetch_optional(&mut *conn)
            .await?
    });
    if known.is_none() {
        return Err(Error::Invalid(format!("there is no worker {worker_id}")));
    }
    let at = super::now().text();
    on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM hours_corrections WHERE worker_id = $1 AND date = $2")
            .bind(worker_id)
            .bind(date)
            .execute(&mut *conn)
            .await?;
        if let Some(paid_s) = paid_s {
            sqlx::query(
                "INSERT INTO hours_corrections
                     (worker_id, date, paid_s, reason, corrected_by, corrected_at)
                 VALUES ($1, $2, $3, $4, $5, $6)",
            )
            .bind(worker_id)
            .bind(date)
            .bind(paid_s as i32)
            .bind(reason)
            .bind(actor)
            .bind(&at)
            .execute(&mut *conn)
            .await?;
        }
    });
    let what = match paid_s {
        Some(s) => format!("{} h paid", crate::format::hours(f64::from(s))),
        None => "the correction removed".to_owned(),
    };
    let detail = if reason.is_empty() {
        format!("{worker_id} on {date}: {what}")
    } else {
        format!("{worker_id} on {date}: {what} ({reason})")
    };
    super::audit::record_in(
        &mut tx,
        &super::audit::NewEvent {
            login: actor,
            action: super::audit::Action::Hours,
            subject: format!("worker:{worker_id}"),
            detail,
        },
    )
    .await?;
    tx.commit().await
}
