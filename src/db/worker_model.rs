//! The stored worker model: rebuilt from the check-ins after every import, with the
//! manager's level overrides, which are kept.

use chrono::{NaiveDate, SecondsFormat, Utc};
use importers::Fruit;
use linfa::ParamGuard as _;
use sqlx::QueryBuilder;

use crate::db::Db;
use crate::db::picking_days::picking_days;
use crate::error::{Error, Result};
use crate::workforce::{
    FruitClusters, LevelOverride, WorkerFruitDetail, WorkerModel, WorkerModelParams,
};
use crate::{on_pool, on_tx};

/// Builds the model from the check-ins before `as_of` (all of them when `None`) and the
/// stored overrides.
#[tracing::instrument(skip(db, params))]
pub async fn build(
    db: &Db,
    params: &WorkerModelParams,
    as_of: Option<NaiveDate>,
) -> Result<WorkerModel> {
    let days = picking_days(db, as_of).await?;
    let overrides = overrides(db).await?;
    params
        .fit(&days, &overrides)
        .map_err(|e| Error::Invalid(e.to_string()))
}

/// The live model for planning `date` (only the check-ins before it), read from the stored
/// model when that is the same thing — every check-in is before `date`, the store is not
/// empty and holds exactly the current overrides — and built otherwise. Reading is much
/// cheaper than building: no aggregate over the season, no k-means.
#[tracing::instrument(skip(db))]
pub async fn for_plan_date(db: &Db, date: NaiveDate) -> Result<WorkerModel> {
    let params = WorkerModelParams::new();
    let last: Option<NaiveDate> = on_pool!(db, pool => {
        sqlx::query_scalar("SELECT MAX(date) FROM check_ins").fetch_one(pool).await?
    });
    if last.is_some_and(|last| last < date) {
        let overrides = overrides(db).await?;
        if let Some(model) = stored(db, &params).await?
            && holds_exactly(&model, &overrides)
        {
            return Ok(model);
        }
    }
    build(db, &params, Some(date)).await
}

/// Whether the stored model's overridden pairs are exactly `overrides` (the last of a pair
/// wins), at the level a fit would give them.
fn holds_exactly(model: &WorkerModel, overrides: &[LevelOverride]) -> bool {
    let wanted: std::collections::BTreeMap<(&str, Fruit), i8> = overrides
        .iter()
        .map(|o| ((o.worker_id.as_str(), o.fruit), o.level))
        .collect();
    let overridden = model.details().iter().filter(|d| d.overridden).count();
    overridden == wanted.len()
        && wanted.iter().all(|(&(worker, fruit), &asked)| {
            let highest =
                i8::try_from(model.fruit(fruit).centres_g_per_s.len()).unwrap_or(i8::MAX) - 1;
            model
                .detail(worker, fruit)
                .is_some_and(|d| d.overridden && d.level == asked.min(highest))
        })
}

/// The stored model as the last rebuild left it (with `params`' default speeds), or `None`
/// when nothing is stored.
#[tracing::instrument(skip(db, params))]
pub async fn stored(db: &Db, params: &WorkerModelParams) -> Result<Option<WorkerModel>> {
    type SkillRow = (String, String, i32, f64, Option<f64>, i32, i32, i32, bool);
    type LevelRow = (String, i32, f64, i32);
    let (skills, levels): (Vec<SkillRow>, Vec<LevelRow>) = on_pool!(db, pool => {
        let skills = sqlx::query_as(
            "SELECT worker_id, fruit, level, speed_g_per_s, measured_speed_g_per_s, days_used,
                    trays_used, days_picked, overridden FROM worker_skills",
        )
        .fetch_all(pool)
        .await?;
        let levels = sqlx::query_as(
            "SELECT fruit, level, centre_g_per_s, workers FROM fruit_levels ORDER BY fruit, level",
        )
        .fetch_all(pool)
        .await?;
        (skills, levels)
    });
    if skills.is_empty() {
        return Ok(None);
    }
    let params = params
        .check_ref()
        .map_err(|e| Error::Invalid(e.to_string()))?;
    let fruits = Fruit::ALL
        .into_iter()
        .map(|fruit| {
            let (centres_g_per_s, sizes): (Vec<f64>, Vec<usize>) = levels
                .iter()
                .filter(|(f, ..)| f == fruit.as_str())
                .map(|&(_, _, centre, workers)| (centre, workers.max(0) as usize))
                .unzip();
            let default_speed_g_per_s = centres_g_per_s
                .first()
                .map_or(params.fallback_speed_g_per_s(), |slowest| {
                    params.default_factor() * slowest
                });
            FruitClusters {
                fruit,
                centres_g_per_s,
                sizes,
                default_speed_g_per_s,
            }
        })
        .collect();
    let details = skills
        .into_iter()
        .map(
            |(
                worker_id,
                fruit,
                level,
                speed,
                measured,
                days_used,
                trays_used,
                days_picked,
                overridden,
            )| {
                Ok(WorkerFruitDetail {
                    worker_id,
                    fruit: parse_fruit(&fruit)?,
                    measured_speed_g_per_s: measured,
                    level: i8::try_from(level).unwrap_or(i8::MAX),
                    speed_g_per_s: speed,
                    days_used: days_used.max(0) as u32,
                    trays_used: trays_used.max(0) as u32,
                    days_picked: days_picked.max(0) as u32,
                    overridden,
                })
            },
        )
        .collect::<Result<Vec<_>>>()?;
    Ok(WorkerModel::from_parts(fruits, details))
}

/// Rebuilds the stored model from every check-in (run after each import).
#[tracing::instrument(skip(db))]
pub async fn rebuild(db: &Db) -> Result<WorkerModel> {
    let model = build(db, &WorkerModelParams::new(), None).await?;
    store(db, &model).await?;
    Ok(model)
}

/// The manager's level overrides.
#[tracing::instrument(skip(db))]
pub async fn overrides(db: &Db) -> Result<Vec<LevelOverride>> {
    let rows: Vec<(String, String, i32)> = on_pool!(db, pool => {
        sqlx::query_as("SELECT worker_id, fruit, level FROM expertise_overrides ORDER BY worker_id, fruit")
            .fetch_all(pool)
            .await?
    });
    rows.into_iter()
        .map(|(worker_id, fruit, level)| {
            Ok(LevelOverride {
                worker_id,
                fruit: parse_fruit(&fruit)?,
                level: level as i8,
            })
        })
        .collect()
}

/// Sets (or replaces) a manager's override of one worker's level at one fruit.
#[tracing::instrument(skip(db))]
pub async fn set_override(db: &Db, worker_id: &str, fruit: Fruit, level: i8) -> Result<()> {
    let set_at = Utc::now().to_rfc3339_opts(SecondsFormat::Secs, true);
    on_pool!(db, pool => {
        sqlx::query(
            "INSERT INTO expertise_overrides (worker_id, fruit, level, set_at) VALUES ($1, $2, $3, $4)
             ON CONFLICT (worker_id, fruit) DO UPDATE SET level = excluded.level, set_at = excluded.set_at",
        )
        .bind(worker_id)
        .bind(fruit.as_str())
        .bind(i32::from(level))
        .bind(set_at)
        .execute(pool)
        .await?;
    });
    Ok(())
}

/// Replaces the stored model with `model`, in one transaction.
#[tracing::instrument(skip(db, model))]
pub async fn store(db: &Db, model: &WorkerModel) -> Result<()> {
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM worker_skills").execute(&mut *conn).await?;
        sqlx::query("DELETE FROM fruit_levels").execute(&mut *conn).await?;
        // 9 values a row: 500 rows stay inside both backends' parameter limits.
        for chunk in model.details().chunks(500) {
            let mut insert = QueryBuilder::new(
                "INSERT INTO worker_skills (worker_id, fruit, level, speed_g_per_s, measured_speed_g_per_s,
                 days_used, trays_used, days_picked, overridden) ",
            );
            insert.push_values(chunk, |mut row, detail| {
                row.push_bind(&detail.worker_id)
                    .push_bind(detail.fruit.as_str())
                    .push_bind(i32::from(detail.level))
                    .push_bind(detail.speed_g_per_s)
                    .push_bind(detail.measured_speed_g_per_s)
                    .push_bind(detail.days_used as i32)
                    .push_bind(detail.trays_used as i32)
                    .push_bind(detail.days_picked as i32)
                    .push_bind(detail.overridden);
            });
            insert.build().execute(&mut *conn).await?;
        }
        for clusters in model.fruits() {
            for (level, (centre, size)) in clusters.centres_g_per_s.iter().zip(&clusters.sizes).enumerate() {
                sqlx::query(
                    "INSERT INTO fruit_levels (fruit, level, centre_g_per_s, workers) VALUES ($1, $2, $3, $4)",
                )
                .bind(clusters.fruit.as_str())
                .bind(level as i32)
                .bind(*centre)
                .bind(*size as i32)
                .execute(&mut *conn)
                .await?;
            }
        }
    });
    tx.commit().await
}

fn parse_fruit(text: &str) -> Result<Fruit> {
    Fruit::parse(text).ok_or_else(|| Error::Invalid(format!("unknown fruit {text:?} stored")))
}
