//! Stored transport comparisons (migration 0011): a planned team's self-transport, runner
//! split and robots compared, with its chart, for the members it was computed for.

use crate::db::{Db, join_list, split_list};
use crate::error::{Error, Result};
use crate::on_pool;
use crate::transport::Comparison;

/// A stored comparison.
#[derive(Clone, Debug, PartialEq)]
pub struct StoredComparison {
    /// The comparison (its `members` are those it was computed for).
    pub comparison: Comparison,
    /// The option that picks the block soonest, as shown.
    pub best: String,
    /// SVG.
    pub chart_svg: String,
    /// When, RFC 3339.
    pub computed_at: String,
}

/// What the team leader's page reads: the chosen transport and whom it was chosen for.
#[derive(Clone, Debug, PartialEq)]
pub struct ChosenTransport {
    /// The members it was computed for, sorted.
    pub members: Vec<String>,
    /// The option that picks the block soonest, as shown.
    pub best: String,
}

#[derive(sqlx::FromRow)]
struct ComparisonRow {
    comparison: String,
    best: String,
    chart_svg: String,
    computed_at: String,
}

/// Stores (or replaces) the comparison of a plan's team.
#[tracing::instrument(skip(db, comparison, chart_svg))]
pub async fn store(
    db: &Db,
    plan_id: i64,
    position: i32,
    comparison: &Comparison,
    chart_svg: &str,
) -> Result<()> {
    let json = serde_json::to_string(comparison).map_err(|e| Error::Corrupt(e.to_string()))?;
    let best = comparison
        .best()
        .map(|row| row.transport.label())
        .ok_or_else(|| Error::Invalid("a comparison without options".into()))?;
    let computed_at = super::now().text();
    on_pool!(db, pool => {
        sqlx::query(
            "INSERT INTO transport_comparisons
                 (plan_id, team_position, members, comparison, best, chart_svg, computed_at)
             VALUES ($1, $2, $3, $4, $5, $6, $7)
             ON CONFLICT (plan_id, team_position) DO UPDATE SET
                 members = excluded.members, comparison = excluded.comparison,
                 best = excluded.best, chart_svg = excluded.chart_svg,
                 computed_at = excluded.computed_at",
        )
        .bind(plan_id)
        .bind(position)
        .bind(join_list(&comparison.members))
        .bind(&json)
        .bind(&best)
        .bind(chart_svg)
        .bind(&computed_at)
        .execute(pool)
        .await?;
    });
    Ok(())
}

/// The stored comparison of a plan's team.
#[tracing::instrument(skip(db))]
pub async fn find(db: &Db, plan_id: i64, position: i32) -> Result<Option<StoredComparison>> {
    let row: Option<ComparisonRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT comparison, best, chart_svg, computed_at FROM transport_comparisons
             WHERE plan_id = $1 AND team_position = $2",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?
    });
    row.map(|row| {
        let comparison = serde_json::from_str(&row.comparison)
            .map_err(|e| Error::Corrupt(format!("a stored transport comparison: {e}")))?;
        Ok(StoredComparison {
            comparison,
            best: row.best,
            chart_svg: row.chart_svg,
            computed_at: row.computed_at,
        })
    })
    .transpose()
}

/// The chosen transport of a plan's team, without the table and chart.
#[tracing::instrument(skip(db))]
pub async fn chosen(db: &Db, plan_id: i64, position: i32) -> Result<Option<ChosenTransport>> {
    let row: Option<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT members, best FROM transport_comparisons
             WHERE plan_id = $1 AND team_position = $2",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?
    });
    Ok(row.map(|(members, best)| ChosenTransport {
        members: split_list(&members),
        best,
    }))
}
