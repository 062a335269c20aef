//! API tokens for scripts and the packhouse's nightly push: named, listed without their
//! secret, revoked; and the random secrets and stored hashes that sessions use too.

use rand::RngCore;
use rand::rngs::OsRng;
use serde::Serialize;
use sha2::{Digest, Sha256};

use super::{User, UserRow, user_subject};
use crate::db::audit::{self, Action, NewEvent};
use crate::db::{Db, unique_or};
use crate::error::{Error, Result};
use crate::{on_pool, on_tx};

/// A new random secret token: 32 bytes from the operating system, as hex.
pub(super) fn new_token() -> String {
    let mut bytes = [0u8; 32];
    OsRng.fill_bytes(&mut bytes);
    hex(&bytes)
}

/// The stored form of a token.
pub(super) fn token_hash(token: &str) -> String {
    hex(&Sha256::digest(token.as_bytes()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Creates an API token named `name` for `user` and returns it (the only copy), recording
/// that `actor` made it. Names are unique per user.
#[tracing::instrument(skip(db))]
pub async fn create_api_token(
    db: &Db,
    user: &User,
    name: &str,
    now: i64,
    actor: &str,
) -> Result<String> {
    let name = name.trim();
    if name.is_empty() {
        return Err(Error::Invalid("give the token a name".into()));
    }
    // The prefix makes a leaked token recognisable in logs and secret scanners.
    let token = format!("hvt_{}", new_token());
    let mut tx = db.begin().await?;
    // The user's row is held (a no-op update) while the token is made, so that a disable
    // on another server either comes first, and is seen here, or waits and then revokes
    // the new token with the rest.
    let disabled_at: Option<Option<i64>> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar(
            "UPDATE users SET disabled_at = disabled_at WHERE id = $1 RETURNING disabled_at",
        )
        .bind(user.id)
        .fetch_optional(&mut *conn)
        .await?
    });
    match disabled_at {
        None => return Err(Error::Invalid(format!("there is no user {}", user.login))),
        Some(Some(_)) => {
            return Err(Error::Invalid(format!(
                "{} is disabled, and a disabled login gets no API token",
                user.login
            )));
        }
        Some(None) => {}
    }
    let inserted = on_tx!(&mut tx, conn => {
        sqlx::query(
            "INSERT INTO api_tokens (token_sha256, name, user_id, created_at)
             VALUES ($1, $2, $3, $4)",
        )
        .bind(token_hash(&token))
        .bind(name)
        .bind(user.id)
        .bind(now)
        .execute(&mut *conn)
        .await
        .map(|_| ())
    });
    unique_or(inserted, || {
        format!("this user already has a token named {name:?}")
    })?;
    let event = NewEvent {
        login: actor,
        action: Action::TokenAdd,
        subject: user_subject(&user.login),
        detail: format!("made the API token {name:?} for {}", user.login),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(token)
}

/// The user an API token belongs to; records that the token was used.
#[tracing::instrument(skip_all)]
pub async fn api_token_user(db: &Db, token: &str, now: i64) -> Result<Option<User>> {
    let hash = token_hash(token);
    let row: Option<UserRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT u.id, u.login, u.role, u.team_leader, u.language
             FROM api_tokens t JOIN users u ON u.id = t.user_id
             WHERE t.token_sha256 = $1 AND u.disabled_at IS NULL",
        )
        .bind(&hash)
        .fetch_optional(pool)
        .await?
    });
    if row.is_some() {
        on_pool!(db, pool => {
            sqlx::query("UPDATE api_tokens SET last_used_at = $1 WHERE token_sha256 = $2")
                .bind(now)
                .bind(&hash)
                .execute(pool)
                .await?;
        });
    }
    row.map(UserRow::into_user).transpose()
}

/// An API token as a manager's page lists it (never the token itself).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, sqlx::FromRow)]
pub struct ApiTokenListing {
    /// The token's id.
    pub id: i64,
    /// Its name.
    pub name: String,
    /// The login of the user it acts for.
    pub login: String,
    /// When it was made (seconds since the epoch).
    pub created_at: i64,
    /// When it was last used, if ever.
    pub last_used_at: Option<i64>,
}

/// Every API token, newest first.
#[tracing::instrument(skip(db))]
pub async fn list_api_tokens(db: &Db) -> Result<Vec<ApiTokenListing>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT t.id, t.name, u.login, t.created_at, t.last_used_at
             FROM api_tokens t JOIN users u ON u.id = t.user_id ORDER BY t.id DESC",
        )
        .fetch_all(pool)
        .await?
    }))
}

/// Revokes an API token, recording that `actor` did; false when there was none with this id.
#[tracing::instrument(skip(db))]
pub async fn revoke_api_token(db: &Db, id: i64, actor: &str) -> Result<bool> {
    let mut tx = db.begin().await?;
    let deleted: Option<(String, String)> = on_tx!(&mut tx, conn => {
        let found: Option<(String, String)> = sqlx::query_as(
            "SELECT t.name, u.login FROM api_tokens t JOIN users u ON u.id = t.user_id
             WHERE t.id = $1",
        )
        .bind(id)
        .fetch_optional(&mut *conn)
        .await?;
        sqlx::query("DELETE FROM api_tokens WHERE id = $1")
            .bind(id)
            .execute(&mut *conn)
            .await?;
        found
    });
    let Some((name, login)) = deleted else {
        return Ok(false);
    };
    let event = NewEvent {
        login: actor,
        action: Action::TokenRevoke,
        subject: user_subject(&login),
        detail: format!("revoked the API token {name:?} of {login}"),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(true)
}
