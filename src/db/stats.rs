//! What the database holds, at a glance.

use serde::Serialize;

use crate::db::Db;
use crate::error::{Error, Result};
use crate::on_pool;

/// The stored tables, in the order a person reads them.
pub const TABLES: [&str; 14] = [
    "workers",
    "fields",
    "check_ins",
    "yield_estimates",
    "availability",
    "timesheet_spells",
    "hours_corrections",
    "imports",
    "import_rejects",
    "import_replacements",
    "users",
    "sessions",
    "api_tokens",
    "login_failures",
];

/// The number of rows in one table.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TableCount {
    /// The table's name.
    pub table: &'static str,
    /// How many rows it holds.
    pub rows: i64,
}

/// The number of rows in `table`, one of [`TABLES`] (anything else is refused).
#[tracing::instrument(skip(db))]
pub async fn count(db: &Db, table: &str) -> Result<i64> {
    let Some(table) = TABLES.iter().find(|t| **t == table) else {
        return Err(Error::Invalid(format!("{table:?} is not a stored table")));
    };
    // The table name comes from the constant list above, never from input.
    let sql = sqlx::AssertSqlSafe(format!("SELECT COUNT(*) FROM {table}"));
    Ok(on_pool!(db, pool => sqlx::query_scalar(sql).fetch_one(pool).await?))
}

/// Counts the rows of every stored table.
#[tracing::instrument(skip(db))]
pub async fn table_counts(db: &Db) -> Result<Vec<TableCount>> {
    let mut counts = Vec::with_capacity(TABLES.len());
    for table in TABLES {
        counts.push(TableCount {
            table,
            rows: count(db, table).await?,
        });
    }
    Ok(counts)
}

/// The team leader of the first field (by id) that names one.
#[tracing::instrument(skip(db))]
pub async fn first_team_leader(db: &Db) -> Result<Option<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT team_leader FROM fields WHERE team_leader IS NOT NULL ORDER BY id LIMIT 1",
        )
        .fetch_optional(pool)
        .await?
    }))
}
