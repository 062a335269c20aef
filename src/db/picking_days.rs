//! The worker model's input, aggregated in SQL: per worker, fruit and date, the trays
//! checked in, the first and last check-in times and the weight after the first tray — from
//! `worker_field_days` (`db::field_days`), about a sixteenth of the rows of `check_ins`.

use std::collections::HashMap;

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::Db;
use crate::db::field_days::{self, PackedRow, TIME_KEY};
use crate::error::{Error, Result};
use crate::on_pool;
use crate::workforce::PickingDay;

/// Every picking day before `before` (all of them when `None`), sorted by worker, fruit
/// and date.
#[tracing::instrument(skip(db))]
pub async fn picking_days(db: &Db, before: Option<NaiveDate>) -> Result<Vec<PickingDay>> {
    picking_days_from(db, crate::db::days::EARLIEST, before).await
}

/// Every picking day from `from` on and before `before` (all of them when `None`), sorted by
/// worker, fruit and date.
pub(crate) async fn picking_days_from(
    db: &Db,
    from: NaiveDate,
    before: Option<NaiveDate>,
) -> Result<Vec<PickingDay>> {
    read(db, from, before.unwrap_or(crate::db::days::LATEST), "").await
}

/// One worker's picking days, sorted by fruit and date (for the worker's page).
#[tracing::instrument(skip(db))]
pub async fn worker_picking_days(db: &Db, worker_id: &str) -> Result<Vec<PickingDay>> {
    use crate::db::days::{EARLIEST, LATEST};
    read(db, EARLIEST, LATEST, worker_id).await
}

/// The picking days from `from` on and before `before`, of one worker (all of them when
/// `worker_id` is empty).
///
/// The first tray of a day is the earliest check-in, the lightest of those sharing the
/// earliest second (the rule of `workforce::picking_days`, so both give the same days): the
/// smallest `first_tray_key` (`time_s * TIME_KEY + weight_g`) of the worker's fields that day.
/// Read from `worker_field_days` (the check-ins aggregated per worker, field and date, kept by
/// every import), packed a few texts per date (`field_days::packed`), and summed per fruit here
/// with the fields' fruit as it is now, so that a field whose fruit is set later counts from
/// then on; fields whose fruit is not known yet are left out. (Summing here, not in SQL,
/// spares the database a sort.)
async fn read(
    db: &Db,
    from: NaiveDate,
    before: NaiveDate,
    worker_id: &str,
) -> Result<Vec<PickingDay>> {
    let fields: Vec<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as("SELECT id, fruit FROM fields WHERE fruit IS NOT NULL")
            .fetch_all(pool)
            .await?
    });
    let packed =
        field_days::packed(db, from, crate::db::days::LATEST, Some(before), worker_id).await?;
    let fruits = fields
        .into_iter()
        .map(|(id, fruit)| {
            let fruit = Fruit::parse(&fruit)
                .ok_or_else(|| Error::Corrupt(format!("unknown fruit {fruit:?}")))?;
            Ok((id, fruit))
        })
        .collect::<Result<HashMap<String, Fruit>>>()?;
    let mut days = Vec::new();
    for packed in &packed {
        let mut rows = packed.rows()?;
        // A worker's fields next to each other (the texts give the rows in no set order).
        rows.sort_by(|a, b| a.worker_id.cmp(b.worker_id));
        add_days(&mut days, packed.date, &rows, &fruits);
    }
    // Sorted here, not in SQL: the collation of ids and the order of fruits would differ.
    days.sort_by(|a, b| (&a.worker_id, a.fruit, a.date).cmp(&(&b.worker_id, b.fruit, b.date)));
    Ok(days)
}

/// One worker's day at one fruit, summed over its fields.
struct Sum {
    fruit: Fruit,
    trays: i64,
    first_time_s: i64,
    last_time_s: i64,
    weight_g: i64,
    first_tray_key: i64,
}

/// The rows of `date` (a worker's fields next to each other) summed per worker and fruit,
/// added to `days`.
fn add_days(
    days: &mut Vec<PickingDay>,
    date: NaiveDate,
    rows: &[PackedRow<'_>],
    fruits: &HashMap<String, Fruit>,
) {
    let mut sums: Vec<Sum> = Vec::new();
    let mut current: Option<&str> = None;
    let flush = |days: &mut Vec<PickingDay>, current: Option<&str>, sums: &mut Vec<Sum>| {
        if let Some(worker_id) = current {
            days.extend(sums.drain(..).map(|sum| PickingDay {
                worker_id: worker_id.to_owned(),
                fruit: sum.fruit,
                date,
                trays: sum.trays as u32,
                first_time_s: sum.first_time_s as u32,
                last_time_s: sum.last_time_s as u32,
                weight_after_first_g: (sum.weight_g - sum.first_tray_key % TIME_KEY) as u64,
            }));
        }
    };
    for row in rows {
        let Some(&fruit) = fruits.get(row.field_id) else {
            continue;
        };
        if current != Some(row.worker_id) {
            flush(days, current, &mut sums);
            current = Some(row.worker_id);
        }
        match sums.iter_mut().find(|s| s.fruit == fruit) {
            Some(sum) => {
                sum.trays += row.trays;
                sum.first_time_s = sum.first_time_s.min(row.first_time_s);
                sum.last_time_s = sum.last_time_s.max(row.last_time_s);
                sum.weight_g += row.weight_g;
                sum.first_tray_key = sum.first_tray_key.min(row.first_tray_key);
            }
            None => sums.push(Sum {
                fruit,
                trays: row.trays,
                first_time_s: row.first_time_s,
                last_time_s: row.last_time_s,
                weight_g: row.weight_g,
                first_tray_key: row.first_tray_key,
            }),
        }
    }
    flush(days, current, &mut sums);
}
