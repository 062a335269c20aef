//! The farm's settings (migration 0009): the pay rates the plans' top-up cost uses. One row,
//! absent until a manager saves; until then [`PayRates::default`] applies.

use importers::Fruit;

use super::Db;
use crate::error::{Error, Result};
use crate::on_pool;
use crate::planning::PayRates;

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

/// Stores `pay` as the farm's pay rates; rates with a [`PayRates::problem`] are
/// [`Error::Invalid`] and change nothing.
#[tracing::instrument(skip(db))]
pub async fn save_pay_rates(db: &Db, pay: &PayRates) -> Result<()> {
    if let Some(problem) = pay.problem() {
        return Err(Error::Invalid(problem));
    }
    on_pool!(db, pool => {
        sqlx::query(
            "INSERT INTO settings (id, minimum_wage_per_h, strawberry_rate_per_kg,
                                   raspberry_rate_per_kg, blackberry_rate_per_kg, cherry_rate_per_kg)
             VALUES (1, $1, $2, $3, $4, $5)
             ON CONFLICT (id) DO UPDATE SET
                 minimum_wage_per_h = excluded.minimum_wage_per_h,
                 strawberry_rate_per_kg = excluded.strawberry_rate_per_kg,
                 raspberry_rate_per_kg = excluded.raspberry_rate_per_kg,
                 blackberry_rate_per_kg = excluded.blackberry_rate_per_kg,
                 cherry_rate_per_kg = excluded.cherry_rate_per_kg",
        )
        .bind(pay.minimum_wage_per_h)
        .bind(pay.rate_per_kg(Fruit::Strawberry))
        .bind(pay.rate_per_kg(Fruit::Raspberry))
        .bind(pay.rate_per_kg(Fruit::Blackberry))
        .bind(pay.rate_per_kg(Fruit::Cherry))
        .execute(pool)
        .await?;
    });
    Ok(())
}
