//! Finished long results kept as the pages draw them (JSON), so that every server on the
//! database shows them and none computes them again: the Season review's (migration 0020,
//! `season_reviews`) and the season's fleet sizings (migration 0024, `fleet_sizings`).

use crate::db::Db;
use crate::error::Result;
use crate::on_pool;

/// Results kept at most of each kind: storing one more forgets the oldest.
pub const KEPT: i64 = 8;

/// What kind of result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kept {
    /// The Season review.
    Review,
    /// A season's fleet sizing ("Robots for the season").
    FleetSizing,
}

/// The statements of one kind's table.
struct Sql {
    get: &'static str,
    last: &'static str,
    insert: &'static str,
    forget: &'static str,
}

macro_rules! kept_sql {
    ($table:literal) => {
        Sql {
            get: concat!("SELECT review FROM ", $table, " WHERE key = $1"),
            last: concat!(
                "SELECT review FROM ",
                $table,
                " ORDER BY finished_at DESC, key DESC LIMIT 1"
            ),
            insert: concat!(
                "INSERT INTO ",
                $table,
                " (key, finished_at, review) VALUES ($1, $2, $3)
                 ON CONFLICT (key) DO UPDATE SET finished_at = excluded.finished_at,
                     review = excluded.review"
            ),
            forget: concat!(
                "DELETE FROM ",
                $table,
                " WHERE key NOT IN (SELECT key FROM ",
                $table,
                " ORDER BY finished_at DESC, key DESC LIMIT $1)"
            ),
        }
    };
}

impl Kept {
    fn sql(self) -> Sql {
        match self {
            Kept::Review => kept_sql!("season_reviews"),
            Kept::FleetSizing => kept_sql!("fleet_sizings"),
        }
    }
}

/// The result stored under `key`, as JSON.
#[tracing::instrument(skip(db))]
pub async fn get(db: &Db, kind: Kept, key: &str) -> Result<Option<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(kind.sql().get)
            .bind(key)
            .fetch_optional(pool)
            .await?
    }))
}

/// The result finished last, whatever its key.
#[tracing::instrument(skip(db))]
pub async fn last(db: &Db, kind: Kept) -> Result<Option<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(kind.sql().last).fetch_optional(pool).await?
    }))
}

/// Stores `result` (JSON) under `key`, finished at `now`, and forgets all but the [`KEPT`]
/// newest; one transaction.
#[tracing::instrument(skip(db, result))]
pub async fn store(db: &Db, kind: Kept, key: &str, result: &str, now: i64) -> Result<()> {
    let sql = kind.sql();
    let mut tx = db.begin().await?;
    crate::on_tx!(&mut tx, conn => {
        sqlx::query(sql.insert)
            .bind(key)
            .bind(now)
            .bind(result)
            .execute(&mut *conn)
            .await?;
        sqlx::query(sql.forget).bind(KEPT).execute(&mut *conn).await?;
    });
    tx.commit().await
}
