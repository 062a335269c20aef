//! Sessions: a row per logged-in browser, found by its token's SHA-256, with its lifetime and
//! idle limits.

use super::tokens::{new_token, token_hash};
use super::{User, UserRow};
use crate::db::Db;
use crate::error::Result;
use crate::on_pool;

/// How long a session lasts after logging in, by default: a week, so that a team leader's
/// phone stays logged in through the working days without the password being typed in the
/// field.
pub const SESSION_LIFETIME_S: i64 = 7 * 24 * 3600;

/// How long a session may go unused before it ends, by default: 12 hours, so that a phone
/// used every working day stays in while one left in a shed over the weekend does not.
pub const SESSION_IDLE_S: i64 = 12 * 3600;

/// A session's last use is stored when it is older than this: the idle timeout is kept to
/// the minute, and a busy session writes once a minute rather than on every page.
pub const LAST_SEEN_RESOLUTION_S: i64 = 60;

/// How long sessions last: both limits apply, whichever ends the session first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SessionLimits {
    /// Seconds from logging in to the session's end, however busy it is.
    pub lifetime_s: i64,
    /// Seconds without a request after which the session ends.
    pub idle_s: i64,
}

impl Default for SessionLimits {
    /// [`SESSION_LIFETIME_S`] and [`SESSION_IDLE_S`].
    fn default() -> Self {
        SessionLimits {
            lifetime_s: SESSION_LIFETIME_S,
            idle_s: SESSION_IDLE_S,
        }
    }
}

/// Starts a session for `user_id` lasting `lifetime_s` at most and returns its token (the
/// only copy: only its hash is stored); records the sign-in as the user's last. Sessions
/// that have expired are removed on the way.
#[tracing::instrument(skip(db))]
pub async fn create_session(db: &Db, user_id: i64, now: i64, lifetime_s: i64) -> Result<String> {
    let token = new_token();
    on_pool!(db, pool => {
        sqlx::query("DELETE FROM sessions WHERE expires_at <= $1")
            .bind(now)
            .execute(pool)
            .await?;
        sqlx::query(
            "INSERT INTO sessions (token_sha256, user_id, created_at, expires_at, last_seen_at)
             VALUES ($1, $2, $3, $4, $3)",
        )
        .bind(token_hash(&token))
        .bind(user_id)
        .bind(now)
        .bind(now + lifetime_s)
        .execute(pool)
        .await?;
        sqlx::query("UPDATE users SET last_login_at = $2 WHERE id = $1")
            .bind(user_id)
            .bind(now)
            .execute(pool)
            .await?;
    });
    Ok(token)
}

/// The user a session token belongs to and when the session expires (Unix seconds), if the
/// session exists, has not expired, was used within the last `idle_s` seconds and its login
/// is not disabled. Marks the session used at `now` (to [`LAST_SEEN_RESOLUTION_S`]).
#[tracing::instrument(skip_all)]
pub async fn session_user(
    db: &Db,
    token: &str,
    now: i64,
    idle_s: i64,
) -> Result<Option<(User, i64)>> {
    #[derive(sqlx::FromRow)]
    struct Row {
        #[sqlx(flatten)]
        user: UserRow,
        expires_at: i64,
        last_seen_at: i64,
    }
    let hash = token_hash(token);
    let row: Option<Row> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT u.id, u.login, u.role, u.team_leader, u.language, s.expires_at, s.last_seen_at
             FROM sessions s JOIN users u ON u.id = s.user_id
             WHERE s.token_sha256 = $1 AND s.expires_at > $2 AND s.last_seen_at > $3
               AND u.disabled_at IS NULL",
        )
        .bind(&hash)
        .bind(now)
        .bind(now - idle_s)
        .fetch_optional(pool)
        .await?
    });
    let Some(row) = row else {
        return Ok(None);
    };
    if row.last_seen_at <= now - LAST_SEEN_RESOLUTION_S {
        on_pool!(db, pool => {
            sqlx::query("UPDATE sessions SET last_seen_at = $2 WHERE token_sha256 = $1")
                .bind(&hash)
                .bind(now)
                .execute(pool)
                .await?;
        });
    }
    Ok(Some((row.user.into_user()?, row.expires_at)))
}

/// Ends a session (logging out). Unknown tokens are ignored.
#[tracing::instrument(skip_all)]
pub async fn delete_session(db: &Db, token: &str) -> Result<()> {
    on_pool!(db, pool => {
        sqlx::query("DELETE FROM sessions WHERE token_sha256 = $1")
            .bind(token_hash(token))
            .execute(pool)
            .await?;
    });
    Ok(())
}
