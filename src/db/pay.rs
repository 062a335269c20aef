//! What pay reads of the store for a range of dates: each worker's days, with their time
//! clock spells (`timesheet_spells`, migration 0021) and their trays with the fruit of the
//! field each came from.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::Db;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::pay::{Spell, Tray, WorkerDay};

/// A tray as read: worker, date, time, weight, its field's fruit, the field.
type TrayRow = (String, NaiveDate, i32, i64, Option<String>, String);

/// A spell as read: worker, date, clock-in, clock-out, break minutes.
type SpellRow = (String, NaiveDate, i32, i32, i32);

/// Every worker's days from `from` to `to` (inclusive) that have a spell or a tray, by worker
/// and date. A tray from a field no field map names a fruit for cannot be priced: refused,
/// naming the field.
#[tracing::instrument(skip(db))]
pub async fn worker_days(db: &Db, from: NaiveDate, to: NaiveDate) -> Result<Vec<WorkerDay>> {
    let (trays, spells): (Vec<TrayRow>, Vec<SpellRow>) = on_pool!(db, pool => {
        let trays = sqlx::query_as(
            "SELECT c.worker_id, c.date, c.time_s, c.weight_g, f.fruit, c.field_id
                 FROM check_ins c JOIN fields f ON f.id = c.field_id
                 WHERE c.date >= $1 AND c.date <= $2",
        )
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?;
        let spells = sqlx::query_as(
            "SELECT worker_id, date, clock_in_s, clock_out_s, break_min FROM timesheet_spells
             WHERE date >= $1 AND date <= $2",
        )
        .bind(from)
        .bind(to)
        .fetch_all(pool)
        .await?;
        (trays, spells)
    });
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
