//! The farm's settings (migrations 0009, 0012 and 0022): the dated pay rules — the hourly
//! minimum wage and each fruit's piece rate, each in force from its date (`minimum_wages`,
//! `piece_rates`) —, how pay periods run and what the top-up is assessed over, the multiple of
//! the minimum a fair piece rate gives the average worker, and when the picking day starts.
//! The one settings row is absent until a manager saves; until then [`PaySettings::default`]
//! and [`DEFAULT_PICKING_START_S`] apply. Every change to a rule is audited.

use chrono::{NaiveDate, Weekday};
use importers::Fruit;

use super::audit::{self, Action, NewEvent};
use super::{Db, Tx};
use crate::error::{Error, Result};
use crate::pay::{Assessment, PayPeriod, PayRules, PieceRate, PieceUnit};
use crate::planning::PayRates;
use crate::{on_pool, on_tx};

/// When a farm's picking day starts unless a manager sets it (Settings): 6:00, seconds after
/// midnight. The sample season's teams start between 5:50 and 6:20.
pub const DEFAULT_PICKING_START_S: u32 = 6 * 3600;

/// The minutes a move between fields loses unless the farm sets its own (issue 31).
pub const DEFAULT_MOVE_MINUTES: u32 = 15;

/// The most minutes a move may be set to lose: half a working day.
pub const MOST_MOVE_MINUTES: u32 = 240;

/// The tray weight a plan's estimate reads a per-tray or per-punnet rate at when the store
/// holds no tray of the fruit yet: the simulator's tray (`sim::TRAY_G`), 4 kg.
const UNMEASURED_TRAY_G: f64 = 4000.0;

/// How pay is grouped and assessed, and what a fair rate is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PaySettings {
    /// How days group into pay periods.
    pub period: PayPeriod,
    /// What the piece pay is held against the minimum over.
    pub assessment: Assessment,
    /// A fair piece rate gives the average worker this percentage of the minimum an hour (the
    /// UK's rated output work: 120).
    pub fair_pct: u32,
}

impl Default for PaySettings {
    /// Weeks from Monday, assessed per day, fair at 120 %.
    fn default() -> Self {
        PaySettings {
            period: PayPeriod::Week(Weekday::Mon),
            assessment: Assessment::Day,
            fair_pct: 120,
        }
    }
}

/// The settings row as stored: picking start, period, week start, assessment, fair %, the
/// minutes a move loses.
type SettingsRow = (
    Option<i32>,
    Option<String>,
    Option<i32>,
    Option<String>,
    Option<i32>,
    Option<i32>,
);

async fn settings_row(db: &Db) -> Result<Option<SettingsRow>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT picking_start_s, pay_period, week_starts, assessment, fair_pct, move_minutes
             FROM settings WHERE id = 1",
        )
        .fetch_optional(pool)
        .await?
    }))
}

fn pay_settings_from(row: Option<SettingsRow>) -> Result<PaySettings> {
    let Some((_, period, week_starts, assessment, fair_pct, _)) = row else {
        return Ok(PaySettings::default());
    };
    let corrupt = |what: String| Error::Corrupt(format!("settings: {what}"));
    let default = PaySettings::default();
    let first = match week_starts {
        None => Weekday::Mon,
        Some(n) => u8::try_from(n)
            .ok()
            .and_then(|n| Weekday::try_from(n).ok())
            .ok_or_else(|| corrupt(format!("week start {n}")))?,
    };
    Ok(PaySettings {
        period: match period.as_deref() {
            None | Some("week") => PayPeriod::Week(first),
            Some("day") => PayPeriod::Day,
            Some(other) => return Err(corrupt(format!("pay period {other:?}"))),
        },
        assessment: match assessment.as_deref() {
            None => default.assessment,
            Some(text) => {
                Assessment::parse(text).ok_or_else(|| corrupt(format!("assessment {text:?}")))?
            }
        },
        fair_pct: fair_pct.map_or(Ok(default.fair_pct), |p| {
            u32::try_from(p).map_err(|_| corrupt(format!("fair {p} %")))
        })?,
    })
}

/// How pay is grouped and assessed: the stored settings, or the defaults.
#[tracing::instrument(skip(db))]
pub async fn pay_settings(db: &Db) -> Result<PaySettings> {
    pay_settings_from(settings_row(db).await?)
}

/// When the picking day starts, seconds after midnight: the stored setting, or
/// [`DEFAULT_PICKING_START_S`].
#[tracing::instrument(skip(db))]
pub async fn picking_start_s(db: &Db) -> Result<u32> {
    picking_start_from(settings_row(db).await?.and_then(|row| row.0))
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

/// The minutes a move between fields loses (the re-plan of the rest of a day, `crate::today`):
/// the stored setting, or [`DEFAULT_MOVE_MINUTES`].
#[tracing::instrument(skip(db))]
pub async fn move_minutes(db: &Db) -> Result<u32> {
    match settings_row(db).await?.and_then(|row| row.5) {
        None => Ok(DEFAULT_MOVE_MINUTES),
        Some(m) => u32::try_from(m)
            .ok()
            .filter(|m| *m <= MOST_MOVE_MINUTES)
            .ok_or_else(|| Error::Corrupt(format!("settings: a move loses {m} min"))),
    }
}

/// Stores when the picking day starts (seconds after midnight), the minutes a move between
/// fields loses, and how pay is grouped and assessed; a start outside the day, a move of more
/// than [`MOST_MOVE_MINUTES`] or a fair percentage outside 100–300 is [`Error::Invalid`] and
/// changes nothing.
#[tracing::instrument(skip(db))]
pub async fn save(
    db: &Db,
    picking_start_s: u32,
    move_minutes: u32,
    pay: &PaySettings,
    actor: &str,
) -> Result<()> {
    if move_minutes > MOST_MOVE_MINUTES {
        return Err(Error::Invalid(format!(
            "a move between fields cannot lose more than {MOST_MOVE_MINUTES} minutes, not {move_minutes}"
        )));
    }
    let start = i32::try_from(picking_start_s)
        .ok()
        .filter(|s| *s < 86_400)
        .ok_or_else(|| {
            Error::Invalid(format!(
                "the picking day cannot start {picking_start_s} s after midnight"
            ))
        })?;
    if !(100..=300).contains(&pay.fair_pct) {
        return Err(Error::Invalid(format!(
            "a fair piece rate gives from 100 % to 300 % of the minimum, not {} %",
            pay.fair_pct
        )));
    }
    let (period, week_starts) = match pay.period {
        PayPeriod::Day => ("day", None),
        PayPeriod::Week(first) => ("week", Some(first.num_days_from_monday() as i32)),
    };
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO settings (id, picking_start_s, pay_period, week_starts, assessment, fair_pct, move_minutes)
             VALUES (1, $1, $2, $3, $4, $5, $6)
             ON CONFLICT (id) DO UPDATE SET
                 picking_start_s = excluded.picking_start_s,
                 move_minutes = excluded.move_minutes,
                 pay_period = excluded.pay_period,
                 week_starts = excluded.week_starts,
                 assessment = excluded.assessment,
                 fair_pct = excluded.fair_pct",
        )
        .bind(start)
        .bind(period)
        .bind(week_starts)
        .bind(pay.assessment.as_str())
        .bind(pay.fair_pct as i32)
        .bind(move_minutes as i32)
        .execute(&mut *conn)
        .await?;
    });
    let detail = format!(
        "picking starts {}; a move loses {move_minutes} min; pay {}, assessed per {}; fair at {} % of the minimum",
        crate::format::hours(f64::from(picking_start_s)),
        pay.period,
        pay.assessment.as_str(),
        pay.fair_pct
    );
    audit_in(&mut tx, actor, "settings:pay".into(), detail).await?;
    tx.commit().await
}

async fn audit_in(tx: &mut Tx, actor: &str, subject: String, detail: String) -> Result<()> {
    audit::record_in(
        tx,
        &NewEvent {
            login: actor,
            action: Action::PayRule,
            subject,
            detail,
        },
    )
    .await
}

/// A piece rate row as stored: from, fruit, pence, per, punnets a tray.
type PieceRow = (NaiveDate, String, i32, String, Option<i32>);

fn piece_rate_from(row: PieceRow) -> Result<(NaiveDate, Fruit, PieceRate)> {
    let (from, fruit, pence, per, punnets) = row;
    let corrupt = || Error::Corrupt(format!("piece rate from {from} for {fruit}: {per}"));
    let fruit = Fruit::parse(&fruit).ok_or_else(corrupt)?;
    let per = match (per.as_str(), punnets) {
        ("kg", None) => PieceUnit::Kg,
        ("tray", None) => PieceUnit::Tray,
        ("punnet", Some(n)) => PieceUnit::Punnet(u32::try_from(n).map_err(|_| corrupt())?),
        _ => return Err(corrupt()),
    };
    Ok((
        from,
        fruit,
        PieceRate {
            pence: i64::from(pence),
            per,
        },
    ))
}

/// The farm's pay rules: the dated minimum wage and piece rates, with the stored period and
/// assessment.
#[tracing::instrument(skip(db))]
pub async fn pay_rules(db: &Db) -> Result<PayRules> {
    let (wages, rates): (Vec<(NaiveDate, i32)>, Vec<PieceRow>) = on_pool!(db, pool => {
        let wages = sqlx::query_as(
            "SELECT applies_from, pence_per_h FROM minimum_wages ORDER BY applies_from",
        )
        .fetch_all(pool)
        .await?;
        let rates = sqlx::query_as(
            "SELECT applies_from, fruit, pence, per, punnets_per_tray FROM piece_rates
             ORDER BY applies_from, fruit",
        )
        .fetch_all(pool)
        .await?;
        (wages, rates)
    });
    let settings = pay_settings(db).await?;
    Ok(PayRules {
        minimum_wage: wages
            .into_iter()
            .map(|(from, pence)| (from, i64::from(pence)))
            .collect(),
        piece_rates: rates
            .into_iter()
            .map(piece_rate_from)
            .collect::<Result<_>>()?,
        period: settings.period,
        assessment: settings.assessment,
        fair_pct: settings.fair_pct,
    })
}

/// The rates a plan of `date` estimates its top-up at: the minimum wage and piece rates in
/// force that day, a rate per tray or punnet read per kg at the fruit's mean stored tray
/// weight. A day before a table's first date is estimated at its first rate (pay itself
/// refuses such a day: it is money, this an estimate); a table with no row at all is
/// [`Error::Invalid`], naming it.
#[tracing::instrument(skip(db))]
pub async fn pay_rates_on(db: &Db, date: NaiveDate) -> Result<PayRates> {
    let rules = pay_rules(db).await?;
    rates_on(db, &rules, date).await
}

/// [`pay_rates_on`] of already read `rules`.
pub async fn rates_on(db: &Db, rules: &PayRules, date: NaiveDate) -> Result<PayRates> {
    let wage = rules
        .minimum_on(date)
        .or(rules.minimum_wage.first().map(|&(_, pence)| pence))
        .ok_or_else(|| {
            Error::Invalid("no minimum wage is set: add one on the Settings page".into())
        })?;
    let mut piece_rate_per_kg = [0.0; 4];
    for fruit in Fruit::ALL {
        let first = || {
            rules
                .piece_rates
                .iter()
                .find(|(_, f, _)| *f == fruit)
                .map(|&(_, _, rate)| rate)
        };
        let rate = rules
            .piece_rate_on(date, fruit)
            .or_else(first)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "no {fruit} piece rate is set: add one on the Settings page"
                ))
            })?;
        let tray_g = match rate.per {
            PieceUnit::Kg => UNMEASURED_TRAY_G,
            PieceUnit::Tray | PieceUnit::Punnet(_) => mean_tray_g(db, fruit).await?,
        };
        piece_rate_per_kg[fruit.index()] = rate.pounds_per_kg(tray_g);
    }
    Ok(PayRates {
        minimum_wage_per_h: wage as f64 / 100.0,
        piece_rate_per_kg,
    })
}

/// The mean net weight of a stored tray of `fruit`, grams; the simulator's 4 kg when none is stored.
pub async fn mean_tray_g(db: &Db, fruit: Fruit) -> Result<f64> {
    let mean: Option<f64> = on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT CAST(SUM(d.weight_g) AS DOUBLE PRECISION) / CAST(SUM(d.trays) AS DOUBLE PRECISION)
             FROM worker_field_days d JOIN fields f ON f.id = d.field_id WHERE f.fruit = $1",
        )
        .bind(fruit.as_str())
        .fetch_one(pool)
        .await?
    });
    Ok(mean.filter(|g| *g > 0.0).unwrap_or(UNMEASURED_TRAY_G))
}

/// Sets the hourly minimum wage from `from` (replacing a row of that date).
#[tracing::instrument(skip(db))]
pub async fn set_minimum_wage(
    db: &Db,
    from: NaiveDate,
    pence_per_h: i64,
    actor: &str,
) -> Result<()> {
    if !(1..=100_000).contains(&pence_per_h) {
        return Err(Error::Invalid(
            "the minimum wage must be more than £0 and at most £1,000 per hour".into(),
        ));
    }
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO minimum_wages (applies_from, pence_per_h) VALUES ($1, $2)
             ON CONFLICT (applies_from) DO UPDATE SET pence_per_h = excluded.pence_per_h",
        )
        .bind(from)
        .bind(pence_per_h as i32)
        .execute(&mut *conn)
        .await?;
    });
    let detail = format!(
        "minimum wage £{} per hour from {from}",
        crate::pay::Pence(pence_per_h)
    );
    audit_in(&mut tx, actor, format!("minimum_wage:{from}"), detail).await?;
    tx.commit().await
}

/// Removes the minimum wage row from `from`; `false` when there was none.
#[tracing::instrument(skip(db))]
pub async fn remove_minimum_wage(db: &Db, from: NaiveDate, actor: &str) -> Result<bool> {
    let mut tx = db.begin().await?;
    let removed = on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM minimum_wages WHERE applies_from = $1")
            .bind(from)
            .execute(&mut *conn)
            .await?
            .rows_affected()
    });
    if removed == 0 {
        return Ok(false);
    }
    let detail = format!("removed the minimum wage from {from}");
    audit_in(&mut tx, actor, format!("minimum_wage:{from}"), detail).await?;
    tx.commit().await?;
    Ok(true)
}

/// Sets `fruit`'s piece rate from `from` (replacing a row of that date and fruit).
#[tracing::instrument(skip(db))]
pub async fn set_piece_rate(
    db: &Db,
    from: NaiveDate,
    fruit: Fruit,
    rate: PieceRate,
    actor: &str,
) -> Result<()> {
    if !(0..=100_000).contains(&rate.pence) {
        return Err(Error::Invalid(
            "a piece rate must be from £0 to £1,000 a unit".into(),
        ));
    }
    let (per, punnets) = match rate.per {
        PieceUnit::Kg => ("kg", None),
        PieceUnit::Tray => ("tray", None),
        PieceUnit::Punnet(n) if (1..=1000).contains(&n) => ("punnet", Some(n as i32)),
        PieceUnit::Punnet(_) => {
            return Err(Error::Invalid(
                "a tray holds from 1 to 1,000 punnets".into(),
            ));
        }
    };
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO piece_rates (applies_from, fruit, pence, per, punnets_per_tray)
             VALUES ($1, $2, $3, $4, $5)
             ON CONFLICT (applies_from, fruit) DO UPDATE SET
                 pence = excluded.pence, per = excluded.per,
                 punnets_per_tray = excluded.punnets_per_tray",
        )
        .bind(from)
        .bind(fruit.as_str())
        .bind(rate.pence as i32)
        .bind(per)
        .bind(punnets)
        .execute(&mut *conn)
        .await?;
    });
    let detail = format!("{fruit} piece rate {rate} from {from}");
    audit_in(&mut tx, actor, format!("piece_rate:{fruit}:{from}"), detail).await?;
    tx.commit().await
}

/// Removes `fruit`'s piece rate from `from`; `false` when there was none.
#[tracing::instrument(skip(db))]
pub async fn remove_piece_rate(
    db: &Db,
    from: NaiveDate,
    fruit: Fruit,
    actor: &str,
) -> Result<bool> {
    let mut tx = db.begin().await?;
    let removed = on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM piece_rates WHERE applies_from = $1 AND fruit = $2")
            .bind(from)
            .bind(fruit.as_str())
            .execute(&mut *conn)
            .await?
            .rows_affected()
    });
    if removed == 0 {
        return Ok(false);
    }
    let detail = format!("removed the {fruit} piece rate from {from}");
    audit_in(&mut tx, actor, format!("piece_rate:{fruit}:{from}"), detail).await?;
    tx.commit().await?;
    Ok(true)
}
