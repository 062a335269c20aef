//! `speed_tallies` (migration 0018): the worker model's speed tallies of the picking days
//! before a date, kept between imports, so that rebuilding the model after a nightly file
//! reads one tally per worker and fruit picked (1,045 in BENCHMARKS.md's season) and the
//! latest day's aggregates instead of the whole season (BENCHMARKS.md, issue 14).
//!
//! Exact, not approximate: the tallies of the days before `through` with the days from
//! `through` on added in date order are the sums, in the same order, that measuring every day
//! gives ([`SpeedTallies`]), so the model fitted on them is the model of a full read to the bit
//! (`tests/field_days.rs` checks it after imports, replacements, deletions, a field's fruit set
//! later and a restore). The latest date is never in the kept tallies, so that the usual
//! nightly file — that day again, corrected, or the next day — leaves them valid.
//!
//! Never stale: every change to the check-ins or to a field's fruit calls [`changed_from`] in
//! its own transaction, which adds one to the state's `generation` and forgets the tallies when
//! the change reaches a date before `through`. Tallies are kept ([`keep`]) only when the
//! generation is still the one read before the days they sum were read, so tallies summed
//! from what a concurrent import changed are never kept.

use chrono::NaiveDate;
use importers::Fruit;

use crate::db::picking_days::picking_days_from;
use crate::db::{Db, Tx};
use crate::error::{Error, Result};
use crate::workforce::{PickingDay, SpeedTallies, SpeedTally};
use crate::{on_pool, on_tx};

/// The kept state: the tallies are of the days before `through` (none kept when `None`), at
/// `generation`.
#[derive(Clone, Copy)]
struct State {
    through: Option<NaiveDate>,
    generation: i64,
}

/// The state and the tallies, in one statement (one snapshot on both backends).
type KeptRow = (
    Option<NaiveDate>,
    i64,
    Option<String>,
    Option<String>,
    Option<f64>,
    Option<i32>,
    Option<i32>,
    Option<i32>,
);

/// The kept state and tallies (empty when none are kept).
async fn kept(db: &Db) -> Result<(State, SpeedTallies)> {
    let rows: Vec<KeptRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT s.through, s.generation, t.worker_id, t.fruit, t.speed_sum, t.days_used,
                    t.trays_used, t.days_picked
             FROM speed_tallies_state s LEFT JOIN speed_tallies t ON s.through IS NOT NULL
             WHERE s.id = 1",
        )
        .fetch_all(pool)
        .await?
    });
    let corrupt = |what: String| Error::Corrupt(format!("speed_tallies: {what}"));
    let count = |n: i32| u32::try_from(n).map_err(|_| corrupt(format!("a count of {n}")));
    let mut state = State {
        through: None,
        generation: -1,
    };
    let mut tallies = SpeedTallies::default();
    for (through, generation, worker_id, fruit, sum, used, trays, picked) in rows {
        state = State {
            through,
            generation,
        };
        let (Some(worker_id), Some(fruit), Some(speed_sum), Some(used), Some(trays), Some(picked)) =
            (worker_id, fruit, sum, used, trays, picked)
        else {
            continue;
        };
        let fruit =
            Fruit::parse(&fruit).ok_or_else(|| corrupt(format!("unknown fruit {fruit:?}")))?;
        let tally = SpeedTally {
            speed_sum,
            days_used: count(used)?,
            trays_used: count(trays)?,
            days_picked: count(picked)?,
        };
        tallies.insert(worker_id, fruit, tally);
    }
    Ok((state, tallies))
}

/// The date the kept tallies reach (they sum the days before it); `None` when none are kept.
pub async fn kept_through(db: &Db) -> Result<Option<NaiveDate>> {
    Ok(kept(db).await?.0.through)
}

/// The tallies of every picking day before `before` (all of them when `None`): the kept
/// tallies with the days since added when they cover a prefix of those days, otherwise every
/// day read and added.
#[tracing::instrument(skip(db))]
pub async fn tallies(db: &Db, before: Option<NaiveDate>) -> Result<SpeedTallies> {
    let (_, mut tallies, days) = kept_and_since(db, before).await?;
    for day in &days {
        tallies.add(day);
    }
    Ok(tallies)
}

/// The tallies of every picking day, as [`tallies`] gives them; on the way, the tallies of
/// the days before the latest date are kept when they are not yet (the model's rebuild after
/// an import).
#[tracing::instrument(skip(db))]
pub async fn tallies_keeping(db: &Db) -> Result<SpeedTallies> {
    let (state, mut tallies, days) = kept_and_since(db, None).await?;
    let Some(latest) = days.iter().map(|day| day.date).max() else {
        return Ok(tallies);
    };
    // Each tally's days stay in date order: the earlier days first, then the latest.
    for day in days.iter().filter(|day| day.date < latest) {
        tallies.add(day);
    }
    if state.through != Some(latest) {
        keep(db, state.generation, latest, &tallies).await?;
    }
    for day in days.iter().filter(|day| day.date == latest) {
        tallies.add(day);
    }
    Ok(tallies)
}

/// The kept state, the kept tallies if they serve the days before `before` (else none), and
/// the picking days they lack, by worker, fruit and date.
async fn kept_and_since(
    db: &Db,
    before: Option<NaiveDate>,
) -> Result<(State, SpeedTallies, Vec<PickingDay>)> {
    let (state, kept) = kept(db).await?;
    let usable = state
        .through
        .filter(|through| before.is_none_or(|before| before >= *through));
    let (tallies, from) = match usable {
        Some(through) => (kept, through),
        None => (SpeedTallies::default(), crate::db::days::EARLIEST),
    };
    let days = picking_days_from(db, from, before).await?;
    Ok((state, tallies, days))
}

/// Keeps `tallies` as those of the days before `through`, unless something changed since
/// `generation` was read (then nothing is kept).
async fn keep(db: &Db, generation: i64, through: NaiveDate, tallies: &SpeedTallies) -> Result<()> {
    let rows: Vec<(&str, Fruit, &SpeedTally)> = tallies.iter().collect();
    let mut tx = db.begin().await?;
    let claimed = on_tx!(&mut tx, conn => {
        sqlx::query("UPDATE speed_tallies_state SET through = $1 WHERE id = 1 AND generation = $2")
            .bind(through)
            .bind(generation)
            .execute(&mut *conn)
            .await?
            .rows_affected()
    });
    if claimed == 0 {
        return tx.rollback().await;
    }
    on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM speed_tallies").execute(&mut *conn).await?;
        // 6 values a row: 1,000 rows stay inside both backends' parameter limits.
        for chunk in rows.chunks(1000) {
            let mut insert = sqlx::QueryBuilder::new(
                "INSERT INTO speed_tallies (worker_id, fruit, speed_sum, days_used, trays_used, days_picked) ",
            );
            insert.push_values(chunk, |mut row, (worker_id, fruit, tally)| {
                row.push_bind(*worker_id)
                    .push_bind(fruit.as_str())
                    .push_bind(tally.speed_sum)
                    .push_bind(tally.days_used as i32)
                    .push_bind(tally.trays_used as i32)
                    .push_bind(tally.days_picked as i32);
            });
            insert.build().execute(&mut *conn).await?;
        }
    });
    tx.commit().await
}

/// Records, in the changing transaction, that the check-ins of `from` and later (every date
/// when `None`: a field's fruit changed, or the check-ins were all rewritten) changed: the kept
/// tallies are forgotten when they reach past `from`, and none computed before now is kept.
pub(crate) async fn changed_from(tx: &mut Tx, from: Option<NaiveDate>) -> Result<()> {
    on_tx!(tx, conn => {
        sqlx::query(
            "UPDATE speed_tallies_state SET generation = generation + 1,
                 through = CASE WHEN $1 IS NULL OR $1 < through THEN NULL ELSE through END
             WHERE id = 1",
        )
        .bind(from)
        .execute(&mut *conn)
        .await?;
    });
    Ok(())
}

/// Recomputes `worker_field_days` from every stored check-in and forgets the tallies kept
/// from it, in one transaction. The maintained table always equals what this gives; it is
/// here to check that (and to repair a database whose check-ins were changed behind the
/// application's back).
#[tracing::instrument(skip(db))]
pub async fn rebuild_with_field_days(db: &Db) -> Result<()> {
    let mut tx = db.begin().await?;
    super::field_days::rebuild_in(&mut tx).await?;
    changed_from(&mut tx, None).await?;
    tx.commit().await
}
