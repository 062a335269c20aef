//! The farm's settings (migrations 0009 and 0012): the pay rates the plans' top-up cost uses
//! and when the picking day starts. One row, absent until a manager saves; until then
//! [`PayRates::default`] and [`DEFAULT_PICKING_START_S`] apply.

use importers::Fruit;

use super::Db;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::planning::PayRates;

/// When a farm's picking day starts unless a manager sets it (Settings): 6:00, seconds after
/// midnight. The sample season's teams start between 5:50 and 6:20.
pub const DEFAULT_PICKING_START_S: u32 = 6 * 3600;

/// The stored pay rates, or the defaults when none were saved.
#[tracing::instrument(skip(db))]
pub async fn pay_rates(db: &Db) -> Result<PayRates> {
    let row: Option<(f64, f64, f64, f64, f64)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT minimum_wage_per_h, strawberry_rate_per_kg, raspberry_rate_per_kg,
                    blackberry_rate_per_kg, cherry_rate_per_kg
             FROM settings WHERE id = 1",
        )
        .fetch_optional(pool)
        .await?
    });
    Ok(
        row.map_or_else(PayRates::default, |(wage, s, r, b, c)| PayRates {
            minimum_wage_per_h: wage,
            // In `Fruit::ALL` order, as `PayRates` indexes them.
            piece_rate_per_kg: [s, r, b, c],
        }),
    )
}

/// When the picking day starts, seconds after midnight: the stored setting, or
/// [`DEFAULT_PICKING_START_S`].
#[tracing::instrument(skip(db))]
pub async fn picking_start_s(db: &Db) -> Result<u32> {
    let stored: Option<Option<i32>> = on_pool!(db, pool => {
        sqlx::query_scalar("SELECT picking_start_s FROM settings WHERE id = 1")
            .fetch_optional(pool)
            .await?
    });
    picking_start_from(stored.flatten())
}

/// The picking start that the stored `picking_start_s` column (`NULL`, or no settings row:
/// `None`) says.
pub(crate) fn picking_start_from(stored: Option<i32>) -> Result<u32> {
    match stored {
        None => Ok(DEFAULT_PICKING_START_S),
        Some(s) => u32::try_from(s)
            .ok()
            .filter(|s| *s < 86_400)
            .ok_or_else(|| Error::Corrupt(format!("settings: picking start {s} s"))),
    }
}

/// Stores `pay` as the farm's pay rates and `picking_start_s` (seconds after midnight) as
/// when its picking day starts; rates with a [`PayRates::problem`] or a start outside the
/// day are [`Error::Invalid`] and change nothing.
#[tracing::instrument(skip(db))]
pub async fn save(db: &Db, pay: &PayRates, picking_start_s: u32) -> Result<()> {
    if let Some(problem) = pay.problem() {
        return Err(Error::Invalid(problem));
    }
    let start = i32::try_from(picking_start_s)
        .ok()
        .filter(|s| *s < 86_400)
        .ok_or_else(|| {
            Error::Invalid(format!(
                "the picking day cannot start {picking_start_s} s after midnight"
            ))
        })?;
    on_pool!(db, pool => {
        sqlx::query(
            "INSERT INTO settings (id, minimum_wage_per_h, strawberry_rate_per_kg,
                                   raspberry_rate_per_kg, blackberry_rate_per_kg, cherry_rate_per_kg,
                                   picking_start_s)
             VALUES (1, $1, $2, $3, $4, $5, $6)
             ON CONFLICT (id) DO UPDATE SET
                 minimum_wage_per_h = excluded.minimum_wage_per_h,
                 strawberry_rate_per_kg = excluded.strawberry_rate_per_kg,
                 raspberry_rate_per_kg = excluded.raspberry_rate_per_kg,
                 blackberry_rate_per_kg = excluded.blackberry_rate_per_kg,
                 cherry_rate_per_kg = excluded.cherry_rate_per_kg,
                 picking_start_s = excluded.picking_start_s",
        )
        .bind(pay.minimum_wage_per_h)
        .bind(pay.rate_per_kg(Fruit::Strawberry))
        .bind(pay.rate_per_kg(Fruit::Raspberry))
        .bind(pay.rate_per_kg(Fruit::Blackberry))
        .bind(pay.rate_per_kg(Fruit::Cherry))
        .bind(start)
        .execute(pool)
        .await?;
    });
    Ok(())
}
