//! The stored worker model: rebuilt from the check-ins after every import, with the
//! manager's level overrides, which are kept.

use chrono::NaiveDate;
use importers::Fruit;
use linfa::ParamGuard as _;
use sqlx::QueryBuilder;

use crate::db::Db;
use crate::db::audit::{self, Action, NewEvent};
use crate::db::speed_tallies;
use crate::error::{Error, Result};
use crate::workforce::{
    FruitClusters, LevelOverride, SpeedTallies, WorkerFruitDetail, WorkerModel, WorkerModelParams,
};
use crate::{on_pool, on_tx};

/// Builds the model from the check-ins before `as_of` (all of them when `None`) and the
/// stored overrides, measuring the speeds from the kept tallies where they serve
/// (`db::speed_tallies`: exactly what measuring every picking day gives).
#[tracing::instrument(skip(db, params))]
pub async fn build(
    db: &Db,
    params: &WorkerModelParams,
    as_of: Option<NaiveDate>,
) -> Result<WorkerModel> {
    fit(db, params, &speed_tallies::tallies(db, as_of).await?).await
}

/// The model of `tallies` and the stored overrides.
async fn fit(db: &Db, params: &WorkerModelParams, tallies: &SpeedTallies) -> Result<WorkerModel> {
    let overrides = overrides(db).await?;
    params
        .fit_measured(&tallies.measured(), &overrides)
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

/// Rebuilds the stored model from every check-in (run after each import), keeping the
/// tallies of the days before the latest for the next rebuild.
#[tracing::instrument(skip(db))]
pub async fn rebuild(db: &Db) -> Result<WorkerModel> {
    let tallies = speed_tallies::tallies_keeping(db).await?;
    let model = fit(db, &WorkerModelParams::new(), &tallies).await?;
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

/// Sets (`Some`) or clears (`None`) a manager's override of one worker's level at one fruit,
/// recorded as done by `actor` in the same transaction. The stored model is not rebuilt:
/// [`change_override`] checks the level and rebuilds.
#[tracing::instrument(skip(db))]
pub async fn store_override(
    db: &Db,
    worker_id: &str,
    fruit: Fruit,
    level: Option<i8>,
    actor: &str,
) -> Result<()> {
    let set_at = super::now().text();
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        match level {
            Some(level) => sqlx::query(
                "INSERT INTO expertise_overrides (worker_id, fruit, level, set_at) VALUES ($1, $2, $3, $4)
                 ON CONFLICT (worker_id, fruit) DO UPDATE SET level = excluded.level, set_at = excluded.set_at",
            )
            .bind(worker_id)
            .bind(fruit.as_str())
            .bind(i32::from(level))
            .bind(&set_at)
            .execute(&mut *conn)
            .await?,
            None => sqlx::query("DELETE FROM expertise_overrides WHERE worker_id = $1 AND fruit = $2")
                .bind(worker_id)
                .bind(fruit.as_str())
                .execute(&mut *conn)
                .await?,
        };
    });
    let detail = match level {
        Some(level) => format!("set {worker_id}'s level at {fruit} to {level}"),
        None => format!("cleared {worker_id}'s level at {fruit}: the data decides again"),
    };
    let event = NewEvent {
        login: actor,
        action: Action::Level,
        subject: format!("worker:{worker_id}"),
        detail,
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await
}

/// The highest level a manager may set: the top level of the stored model.
pub fn highest_level() -> i8 {
    let levels = WorkerModelParams::new()
        .check_ref()
        .map_or(6, |params| params.levels());
    i8::try_from(levels - 1).unwrap_or(i8::MAX)
}

/// Sets (`Some(level)`, 0 up to [`highest_level`]) or clears (`None`) a manager's override of
/// a known worker's level at a fruit, recorded as done by `actor`, then rebuilds the stored
/// model so that it shows at once. An unknown worker or a level out of range is
/// [`Error::Invalid`] and changes nothing.
#[tracing::instrument(skip(db))]
pub async fn change_override(
    db: &Db,
    worker_id: &str,
    fruit: Fruit,
    level: Option<i8>,
    actor: &str,
) -> Result<WorkerModel> {
    let known: Option<String> = on_pool!(db, pool => {
        sqlx::query_scalar("SELECT id FROM workers WHERE id = $1")
            .bind(worker_id)
            .fetch_optional(pool)
            .await?
    });
    if known.is_none() {
        return Err(Error::Invalid(format!("there is no worker {worker_id:?}")));
    }
    if let Some(level) = level
        && !(0..=highest_level()).contains(&level)
    {
        return Err(Error::Invalid(format!(
            "level {level} is not between 0 and {}",
            highest_level()
        )));
    }
    store_override(db, worker_id, fruit, level, actor).await?;
    rebuild(db).await
}

/// A worker as stored: the farm's id, an optional display name, whether they are active.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, sqlx::FromRow)]
pub struct StoredWorker {
    /// The id as the farm writes it.
    pub id: String,
    /// The display name, when a worker list gave one.
    pub name: Option<String>,
    /// Whether the worker is active.
    pub active: bool,
}

/// The stored workers (one, or everyone), sorted by id.
#[tracing::instrument(skip(db))]
pub async fn stored_workers(db: &Db, worker_id: Option<&str>) -> Result<Vec<StoredWorker>> {
    let mut workers: Vec<StoredWorker> = on_pool!(db, pool => {
        sqlx::query_as("SELECT id, name, active FROM workers WHERE $1 = '' OR id = $1")
            .bind(worker_id.unwrap_or_default())
            .fetch_all(pool)
            .await?
    });
    workers.sort_by(|a, b| a.id.cmp(&b.id));
    Ok(workers)
}

#[derive(sqlx::FromRow)]
struct SkillRow {
    worker_id: String,
    fruit: String,
    level: i32,
    speed_g_per_s: f64,
    measured_speed_g_per_s: Option<f64>,
    days_used: i32,
    trays_used: i32,
    days_picked: i32,
    overridden: bool,
}

/// The stored model's worker–fruit pairs (of one worker, or of everyone), sorted by worker
/// then fruit: what the pages show without refitting.
#[tracing::instrument(skip(db))]
pub async fn stored_details(db: &Db, worker_id: Option<&str>) -> Result<Vec<WorkerFruitDetail>> {
    let rows: Vec<SkillRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT worker_id, fruit, level, speed_g_per_s, measured_speed_g_per_s, days_used,
                    trays_used, days_picked, overridden
             FROM worker_skills WHERE $1 = '' OR worker_id = $1",
        )
        .bind(worker_id.unwrap_or_default())
        .fetch_all(pool)
        .await?
    });
    let mut details = rows
        .into_iter()
        .map(|row| {
            Ok(WorkerFruitDetail {
                fruit: parse_fruit(&row.fruit)?,
                worker_id: row.worker_id,
                measured_speed_g_per_s: row.measured_speed_g_per_s,
                level: row.level as i8,
                speed_g_per_s: row.speed_g_per_s,
                days_used: row.days_used as u32,
                trays_used: row.trays_used as u32,
                days_picked: row.days_picked as u32,
                overridden: row.overridden,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    // Sorted here, not in SQL, for the same order on both backends.
    details.sort_by(|a, b| (&a.worker_id, a.fruit).cmp(&(&b.worker_id, b.fruit)));
    Ok(details)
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
    Fruit::parse(text).ok_or_else(|| Error::Corrupt(format!("unknown fruit {text:?}")))
}
