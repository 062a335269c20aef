//! The farm's transport costs (migration 0023): dated rows of a runner's wage, a robot's cost
//! an hour in use and a day hired, and the farm's picked-by time (`transport_costs`), and each
//! field's own picked-by time (`field_picked_by`). Every change is audited
//! ([`Action::TransportCost`]) in its own transaction, and bumps the version of every plan with
//! a stored comparison (the migration's triggers), so that the team pages follow it.

use chrono::NaiveDate;
use importers::Fruit;

use super::audit::{self, Action, NewEvent};
use super::{Db, Tx, settings};
use crate::error::{Error, Result};
use crate::format::hours;
use crate::pay::Pence;
use crate::team::costs::{PickerPay, Pricing, TransportCostRule};
use crate::{on_pool, on_tx};

/// The most a cost may be, pence (£10,000 an hour or a day).
pub const MOST_PENCE: i64 = 1_000_000;

/// A stored rule row: from, runner, robot an hour, robot a day, picked by.
type RuleRow = (NaiveDate, Option<i32>, i32, i32, Option<i32>);

fn rule_from(row: RuleRow) -> Result<TransportCostRule> {
    let (from, runner, per_h, per_day, picked_by) = row;
    let picked_by_s = picked_by
        .map(|s| {
            u32::try_from(s)
                .map_err(|_| Error::Corrupt(format!("transport costs from {from}: picked by {s}")))
        })
        .transpose()?;
    Ok(TransportCostRule {
        from,
        runner_pence_per_h: runner.map(i64::from),
        robot_pence_per_h: i64::from(per_h),
        robot_pence_per_day: i64::from(per_day),
        picked_by_s,
    })
}

/// Every dated row, oldest first.
#[tracing::instrument(skip(db))]
pub async fn rules(db: &Db) -> Result<Vec<TransportCostRule>> {
    let rows: Vec<RuleRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT applies_from, runner_pence_per_h, robot_pence_per_h, robot_pence_per_day,
                    picked_by_s
             FROM transport_costs ORDER BY applies_from",
        )
        .fetch_all(pool)
        .await?
    });
    rows.into_iter().map(rule_from).collect()
}

/// The row in force on `date`: the latest from that day or before; `None` before the first.
pub fn rule_on(rules: &[TransportCostRule], date: NaiveDate) -> Option<&TransportCostRule> {
    rules.iter().rev().find(|rule| rule.from <= date)
}

/// A field with its own picked-by time, if it has one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FieldPickedBy {
    /// The field's id.
    pub field_id: String,
    /// Its name, when the field map gave one.
    pub name: Option<String>,
    /// Its own picked-by time, seconds after midnight; `None`: the farm's.
    pub picked_by_s: Option<u32>,
}

/// Every field, by id, with its own picked-by time.
#[tracing::instrument(skip(db))]
pub async fn fields(db: &Db) -> Result<Vec<FieldPickedBy>> {
    let rows: Vec<(String, Option<String>, Option<i32>)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT f.id, f.name, p.picked_by_s FROM fields f
             LEFT JOIN field_picked_by p ON p.field_id = f.id ORDER BY f.id",
        )
        .fetch_all(pool)
        .await?
    });
    rows.into_iter()
        .map(|(field_id, name, s)| {
            let picked_by_s = s
                .map(|s| {
                    u32::try_from(s)
                        .map_err(|_| Error::Corrupt(format!("field {field_id}: picked by {s}")))
                })
                .transpose()?;
            Ok(FieldPickedBy {
                field_id,
                name,
                picked_by_s,
            })
        })
        .collect()
}

/// Everything the transport options of a team's day on `field_id` are priced with: `None`
/// when no transport costs are in force on `date` (or the block has no kilograms: a
/// comparison stored before issue 27 did not keep them).
#[tracing::instrument(skip(db))]
pub async fn pricing(
    db: &Db,
    date: NaiveDate,
    field_id: &str,
    fruit: Option<Fruit>,
    kg: f64,
) -> Result<Option<Pricing>> {
    let rules = rules(db).await?;
    let Some(rule) = rule_on(&rules, date).copied() else {
        return Ok(None);
    };
    if kg.is_nan() || kg <= 0.0 {
        return Ok(None);
    }
    let field: Option<i32> = on_pool!(db, pool => {
        sqlx::query_scalar("SELECT picked_by_s FROM field_picked_by WHERE field_id = $1")
            .bind(field_id)
            .fetch_optional(pool)
            .await?
    });
    let rates = settings::pay_rates_on(db, date).await?;
    let minimum = rates.minimum_wage_per_h * 100.0;
    let rate = fruit.map_or(0.0, |f| rates.rate_per_kg(f));
    Ok(Some(Pricing {
        costs: rule.costs(minimum, field.and_then(|s| u32::try_from(s).ok())),
        pay: PickerPay {
            minimum_pence_per_h: minimum,
            piece_pence: kg * rate * 100.0,
        },
        start_s: settings::picking_start_s(db).await?,
        kg,
    }))
}

fn check_pence(what: &str, pence: i64) -> Result<()> {
    if (0..=MOST_PENCE).contains(&pence) {
        Ok(())
    } else {
        Err(Error::Invalid(format!(
            "{what} must be from £0 to £{}",
            Pence(MOST_PENCE)
        )))
    }
}

fn check_clock(picked_by_s: u32) -> Result<i32> {
    if (1..86_400).contains(&picked_by_s) {
        Ok(picked_by_s as i32)
    } else {
        Err(Error::Invalid(
            "a picked-by time is a time of day after midnight".into(),
        ))
    }
}

async fn audit_in(tx: &mut Tx, actor: &str, subject: String, detail: String) -> Result<()> {
    audit::record_in(
        tx,
        &NewEvent {
            login: actor,
            action: Action::TransportCost,
            subject,
            detail,
        },
    )
    .await
}

/// Sets the transport costs from `rule.from` (replacing a row of that date). A cost outside
/// £0–£10,000, a runner's wage of £0 or a picked-by time outside the day is
/// [`Error::Invalid`] and stores nothing.
#[tracing::instrument(skip(db))]
pub async fn set_rule(db: &Db, rule: &TransportCostRule, actor: &str) -> Result<()> {
    if let Some(runner) = rule.runner_pence_per_h {
        check_pence("a runner's wage", runner)?;
        if runner == 0 {
            return Err(Error::Invalid(
                "a runner's wage must be more than £0 (leave it empty for the minimum wage)".into(),
            ));
        }
    }
    check_pence("a robot's cost an hour", rule.robot_pence_per_h)?;
    check_pence("a robot's cost a day", rule.robot_pence_per_day)?;
    let picked_by = rule.picked_by_s.map(check_clock).transpose()?;
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO transport_costs
                 (applies_from, runner_pence_per_h, robot_pence_per_h, robot_pence_per_day,
                  picked_by_s)
             VALUES ($1, $2, $3, $4, $5)
             ON CONFLICT (applies_from) DO UPDATE SET
                 runner_pence_per_h = excluded.runner_pence_per_h,
                 robot_pence_per_h = excluded.robot_pence_per_h,
                 robot_pence_per_day = excluded.robot_pence_per_day,
                 picked_by_s = excluded.picked_by_s",
        )
        .bind(rule.from)
        .bind(rule.runner_pence_per_h.map(|p| p as i32))
        .bind(rule.robot_pence_per_h as i32)
        .bind(rule.robot_pence_per_day as i32)
        .bind(picked_by)
        .execute(&mut *conn)
        .await?;
    });
    let runner = rule
        .runner_pence_per_h
        .map_or("the minimum wage".to_owned(), |p| format!("£{}", Pence(p)));
    let picked_by = rule
        .picked_by_s
        .map_or("no picked-by time".to_owned(), |s| {
            format!("picked by {}", hours(f64::from(s)))
        });
    let detail = format!(
        "transport costs from {}: runners {runner} an hour, a robot £{} an hour and £{} a day, {picked_by}",
        rule.from,
        Pence(rule.robot_pence_per_h),
        Pence(rule.robot_pence_per_day),
    );
    audit_in(
        &mut tx,
        actor,
        format!("transport_costs:{}", rule.from),
        detail,
    )
    .await?;
    tx.commit().await
}

/// Removes the transport costs from `from`; `false` when there were none.
#[tracing::instrument(skip(db))]
pub async fn remove_rule(db: &Db, from: NaiveDate, actor: &str) -> Result<bool> {
    let mut tx = db.begin().await?;
    let removed = on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM transport_costs WHERE applies_from = $1")
            .bind(from)
            .execute(&mut *conn)
            .await?
            .rows_affected()
    });
    if removed == 0 {
        return Ok(false);
    }
    let detail = format!("removed the transport costs from {from}");
    audit_in(&mut tx, actor, format!("transport_costs:{from}"), detail).await?;
    tx.commit().await?;
    Ok(true)
}

/// Sets (`Some`) or clears (`None`) a field's own picked-by time; an unknown field is
/// [`Error::Invalid`].
#[tracing::instrument(skip(db))]
pub async fn set_field_picked_by(
    db: &Db,
    field_id: &str,
    picked_by_s: Option<u32>,
    actor: &str,
) -> Result<()> {
    let picked_by = picked_by_s.map(check_clock).transpose()?;
    let mut tx = db.begin().await?;
    let known: Option<String> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar("SELECT id FROM fields WHERE id = $1")
            .bind(field_id)
            .fetch_optional(&mut *conn)
            .await?
    });
    if known.is_none() {
        return Err(Error::Invalid(format!("there is no field {field_id:?}")));
    }
    on_tx!(&mut tx, conn => {
        match picked_by {
            Some(s) => sqlx::query(
                "INSERT INTO field_picked_by (field_id, picked_by_s) VALUES ($1, $2)
                 ON CONFLICT (field_id) DO UPDATE SET picked_by_s = excluded.picked_by_s",
            )
            .bind(field_id)
            .bind(s)
            .execute(&mut *conn)
            .await?,
            None => sqlx::query("DELETE FROM field_picked_by WHERE field_id = $1")
                .bind(field_id)
                .execute(&mut *conn)
                .await?,
        };
    });
    let detail = match picked_by_s {
        Some(s) => format!("field {field_id} picked by {}", hours(f64::from(s))),
        None => format!("field {field_id} follows the farm's picked-by time"),
    };
    audit_in(&mut tx, actor, format!("field:{field_id}"), detail).await?;
    tx.commit().await
}
