//! The Season review's finished results (migration 0020), stored as the page draws them
//! (JSON), so that every server on the database shows them and none replays again.

use crate::db::Db;
use crate::error::Result;
use crate::on_pool;

/// Reviews kept at most: storing one more forgets the oldest.
pub const KEPT: i64 = 8;

/// The review stored under `key`, as JSON.
#[tracing::instrument(skip(db))]
pub async fn get(db: &Db, key: &str) -> Result<Option<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar("SELECT review FROM season_reviews WHERE key = $1")
            .bind(key)
            .fetch_optional(pool)
            .await?
    }))
}

/// The review finished last, whatever its key.
#[tracing::instrument(skip(db))]
pub async fn last(db: &Db) -> Result<Option<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT review FROM season_reviews ORDER BY finished_at DESC, key DESC LIMIT 1",
        )
        .fetch_optional(pool)
        .await?
    }))
}

/// Stores `review` (JSON) under `key`, finished at `now`, and forgets all but the
/// [`KEPT`] newest; one transaction.
#[tracing::instrument(skip(db, review))]
pub async fn store(db: &Db, key: &str, review: &str, now: i64) -> Result<()> {
    let mut tx = db.begin().await?;
    crate::on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO season_reviews (key, finished_at, review) VALUES ($1, $2, $3)
             ON CONFLICT (key) DO UPDATE SET finished_at = excluded.finished_at,
                 review = excluded.review",
        )
        .bind(key)
        .bind(now)
        .bind(review)
        .execute(&mut *conn)
        .await?;
        sqlx::query(
            "DELETE FROM season_reviews WHERE key NOT IN
                 (SELECT key FROM season_reviews ORDER BY finished_at DESC, key DESC LIMIT $1)",
        )
        .bind(KEPT)
        .execute(&mut *conn)
        .await?;
    });
    tx.commit().await
}
