//! The worker model's input, aggregated in SQL: per worker, fruit and date, the trays
//! checked in, the first and last check-in times and the weight after the first tray.

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::Db;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::workforce::PickingDay;

/// Weights stay below this many grams (the importers reject trays over 50 kg), so
/// `time_s * TIME_KEY + weight_g` orders trays by time, then weight, and `MIN` of it names
/// the first tray of a day with its weight — one pass of plain aggregation, no window.
const TIME_KEY: i64 = 100_000;

/// The first tray of a day is the earliest check-in, the lightest of those sharing the
/// earliest second (the rule of `workforce::picking_days`, so both give the same days).
/// Check-ins from fields whose fruit is not known yet are left out until it is set.
const PICKING_DAYS: &str = "
    SELECT c.worker_id, f.fruit, c.date, COUNT(*) AS trays,
           MIN(c.time_s) AS first_time_s, MAX(c.time_s) AS last_time_s,
           CAST(SUM(c.weight_g) AS BIGINT) AS weight_g,
           MIN(c.time_s * $2 + c.weight_g) AS first_tray_key
    FROM check_ins c JOIN fields f ON f.id = c.field_id
    WHERE f.fruit IS NOT NULL AND c.date < $1
    GROUP BY c.worker_id, f.fruit, c.date";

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
        sqlx::query_as(PICKING_DAYS).bind(before).bind(TIME_KEY).fetch_all(pool).await?
    });
    into_days(rows)
}

/// One worker's picking days, sorted by fruit and date (for the worker's page).
#[tracing::instrument(skip(db))]
pub async fn worker_picking_days(db: &Db, worker_id: &str) -> Result<Vec<PickingDay>> {
    // The same aggregate, narrowed to one worker; the id is a bound parameter.
    let sql =
        sqlx::AssertSqlSafe(PICKING_DAYS.replace("GROUP BY", "AND c.worker_id = $3 GROUP BY"));
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(sql)
            .bind(crate::db::days::LATEST)
            .bind(TIME_KEY)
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
