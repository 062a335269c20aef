//! The worker model's input, aggregated in SQL: per worker, fruit and date, the trays
//! checked in, the first and last check-in times and the weight after the first tray — from
//! `worker_field_days` (`db::field_days`), about a sixteenth of the rows of `check_ins`.

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::Db;
use crate::db::field_days::TIME_KEY;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::workforce::PickingDay;

/// The first tray of a day is the earliest check-in, the lightest of those sharing the
/// earliest second (the rule of `workforce::picking_days`, so both give the same days): the
/// smallest `first_tray_key` (`time_s * TIME_KEY + weight_g`) of the worker's fields that day.
/// Read from `worker_field_days` (the check-ins aggregated per worker, field and date, kept by
/// every import), grouped by the fields' fruit now, so that a field whose fruit is set later
/// counts from then on; fields whose fruit is not known yet are left out.
const PICKING_DAYS: &str = "
    SELECT d.worker_id, f.fruit, d.date, CAST(SUM(d.trays) AS BIGINT) AS trays,
           MIN(d.first_time_s) AS first_time_s, MAX(d.last_time_s) AS last_time_s,
           CAST(SUM(d.weight_g) AS BIGINT) AS weight_g,
           MIN(d.first_tray_key) AS first_tray_key
    FROM worker_field_days d JOIN fields f ON f.id = d.field_id
    WHERE f.fruit IS NOT NULL AND d.date < $1
    GROUP BY d.worker_id, f.fruit, d.date";

#[derive(sqlx::FromRow)]
struct Row {
    worker_id: String,
    fruit: String,
    date: NaiveDate,
    trays: i64,
    first_time_s: i32,
    last_time_s: i32,
    weight_g: i64,
    first_tray_key: i64,
}

/// Every picking day before `before` (all of them when `None`), sorted by worker, fruit
/// and date.
#[tracing::instrument(skip(db))]
pub async fn picking_days(db: &Db, before: Option<NaiveDate>) -> Result<Vec<PickingDay>> {
    let before = before.unwrap_or(crate::db::days::LATEST);
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(PICKING_DAYS).bind(before).fetch_all(pool).await?
    });
    into_days(rows)
}

/// One worker's picking days, sorted by fruit and date (for the worker's page).
#[tracing::instrument(skip(db))]
pub async fn worker_picking_days(db: &Db, worker_id: &str) -> Result<Vec<PickingDay>> {
    // The same aggregate, narrowed to one worker; the id is a bound parameter.
    let sql =
        sqlx::AssertSqlSafe(PICKING_DAYS.replace("GROUP BY", "AND d.worker_id = $2 GROUP BY"));
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(sql)
            .bind(crate::db::days::LATEST)
            .bind(worker_id)
            .fetch_all(pool)
            .await?
    });
    into_days(rows)
}

fn into_days(rows: Vec<Row>) -> Result<Vec<PickingDay>> {
    let mut days = rows
        .into_iter()
        .map(|row| {
            let fruit = Fruit::parse(&row.fruit)
                .ok_or_else(|| Error::Corrupt(format!("unknown fruit {:?}", row.fruit)))?;
            Ok(PickingDay {
                worker_id: row.worker_id,
                fruit,
                date: row.date,
                trays: row.trays as u32,
                first_time_s: row.first_time_s as u32,
                last_time_s: row.last_time_s as u32,
                weight_after_first_g: (row.weight_g - row.first_tray_key % TIME_KEY) as u64,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    // Sorted here, not in SQL: the collation of ids and the order of fruits would differ.
    days.sort_by(|a, b| (&a.worker_id, a.fruit, a.date).cmp(&(&b.worker_id, b.fruit, b.date)));
    Ok(days)
}
