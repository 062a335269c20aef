//! Stored runner splits (migration 0006): a planned team's sweep, its chart and its field plan
//! at the recommended split.

use sim::Strategy;

use crate::db::plans::PlanStatus;
use crate::db::{Db, join_list, split_list};
use crate::error::{Error, Result};
use crate::team::field_plan::FieldPlan;
use crate::team::split::{SplitResult, SplitSummary};
use crate::{on_pool, on_tx};

/// A stored split.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredSplit {
    /// The members it was computed for, sorted.
    pub members: Vec<String>,
    /// The recommended strategy.
    pub strategy: Strategy,
    /// First seed.
    pub first_seed: i64,
    /// Number of seeds per split.
    pub seed_count: i32,
    /// Recommended runners.
    pub runners: i32,
    /// Their share of the team.
    pub runner_share: f64,
    /// JSON: points and recommendation.
    pub report: String,
    /// SVG.
    pub sweep_svg: String,
    /// The team's field plan at the recommended split.
    pub field_plan: FieldPlan,
    /// When, RFC 3339.
    pub computed_at: String,
}

/// A stored split as its row holds it.
#[derive(sqlx::FromRow)]
struct SplitRow {
    members: String,
    strategy: String,
    first_seed: i64,
    seed_count: i32,
    runners: i32,
    runner_share: f64,
    report: String,
    sweep_svg: String,
    field_plan: String,
    computed_at: String,
}

impl TryFrom<SplitRow> for StoredSplit {
    type Error = Error;

    fn try_from(row: SplitRow) -> Result<Self> {
        let field_plan = serde_json::from_str(&row.field_plan)
            .map_err(|e| Error::Corrupt(format!("a stored field plan: {e}")))?;
        Ok(StoredSplit {
            members: split_list(&row.members),
            strategy: row
                .strategy
                .parse()
                .map_err(|e| Error::Corrupt(format!("a stored split's strategy: {e}")))?,
            first_seed: row.first_seed,
            seed_count: row.seed_count,
            runners: row.runners,
            runner_share: row.runner_share,
            report: row.report,
            sweep_svg: row.sweep_svg,
            field_plan,
            computed_at: row.computed_at,
        })
    }
}

/// Stores (or replaces) the split of a plan's team and sets its members' roles to the split's
/// (unless the plan is superseded): a draft's publish carries who runs, and a split computed
/// after publishing (a team leader's first look, say) reaches the exports too.
#[tracing::instrument(skip(db, split, sweep_svg))]
pub async fn store(
    db: &Db,
    plan_id: i64,
    position: i32,
    split: &SplitResult,
    sweep_svg: &str,
) -> Result<()> {
    let field_plan =
        serde_json::to_string(&split.plan).map_err(|e| Error::Corrupt(e.to_string()))?;
    let computed_at = super::now().text();
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM runner_splits WHERE plan_id = $1 AND team_position = $2")
            .bind(plan_id)
            .bind(position)
            .execute(&mut *conn)
            .await?;
        sqlx::query(
            "INSERT INTO runner_splits (plan_id, team_position, members, strategy, first_seed,
                 seed_count, runners, runner_share, report, sweep_svg, field_plan, computed_at)
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12)",
        )
        .bind(plan_id)
        .bind(position)
        .bind(join_list(&split.members))
        .bind(split.plan.strategy.to_string())
        .bind(split.seeds.0 as i64)
        .bind(split.seeds.1 as i32)
        .bind(split.runners as i32)
        .bind(split.runner_share)
        .bind(&split.report_json)
        .bind(sweep_svg)
        .bind(&field_plan)
        .bind(&computed_at)
        .execute(&mut *conn)
        .await?;
        let status: String = sqlx::query_scalar("SELECT status FROM plans WHERE id = $1")
            .bind(plan_id)
            .fetch_one(&mut *conn)
            .await?;
        if PlanStatus::parse(&status)? != PlanStatus::Superseded {
            sqlx::query(
                "UPDATE plan_members SET role = 'picker' WHERE plan_id = $1 AND team_position = $2",
            )
            .bind(plan_id)
            .bind(position)
            .execute(&mut *conn)
            .await?;
            for runner in split.plan.runner_ids() {
                sqlx::query(
                    "UPDATE plan_members SET role = 'runner'
                     WHERE plan_id = $1 AND team_position = $2 AND worker_id = $3",
                )
                .bind(plan_id)
                .bind(position)
                .bind(runner)
                .execute(&mut *conn)
                .await?;
            }
        }
    });
    tx.commit().await?;
    Ok(())
}

/// What of a stored split to read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detail {
    /// Everything.
    Full,
    /// Without the sweep's report and chart (left empty): the team leader's page, read often.
    FieldPlan,
}

/// The stored split of a plan's team.
#[tracing::instrument(skip(db))]
pub async fn find(
    db: &Db,
    plan_id: i64,
    position: i32,
    detail: Detail,
) -> Result<Option<StoredSplit>> {
    let sql = match detail {
        Detail::Full => {
            "SELECT members, strategy, first_seed, seed_count, runners, runner_share, report,
                    sweep_svg, field_plan, computed_at
             FROM runner_splits WHERE plan_id = $1 AND team_position = $2"
        }
        Detail::FieldPlan => {
            "SELECT members, strategy, first_seed, seed_count, runners, runner_share,
                    '' AS report, '' AS sweep_svg, field_plan, computed_at
             FROM runner_splits WHERE plan_id = $1 AND team_position = $2"
        }
    };
    let row: Option<SplitRow> = on_pool!(db, pool => {
        sqlx::query_as(sql)
            .bind(plan_id)
            .bind(position)
            .fetch_optional(pool)
            .await?
    });
    row.map(StoredSplit::try_from).transpose()
}

/// A split summary as stored.
#[derive(sqlx::FromRow)]
struct SummaryRow {
    position: i32,
    members: String,
    runners: i32,
    runner_share: f64,
    computed_at: String,
}

/// The stored split summaries of every team of a plan, by position, in one query.
#[tracing::instrument(skip(db))]
pub async fn summaries(db: &Db, plan_id: i64) -> Result<Vec<SplitSummary>> {
    let rows: Vec<SummaryRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT team_position AS position, members, runners, runner_share, computed_at
             FROM runner_splits WHERE plan_id = $1 ORDER BY team_position",
        )
        .bind(plan_id)
        .fetch_all(pool)
        .await?
    });
    Ok(rows
        .into_iter()
        .map(|row| SplitSummary {
            position: row.position,
            members: split_list(&row.members),
            runners: row.runners,
            runner_share: row.runner_share,
            computed_at: row.computed_at,
        })
        .collect())
}
