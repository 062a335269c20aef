//! Failed logins: counted before the hash, per login and per login and client address, with
//! a lockout that doubles after the free ones.

use crate::db::Db;
use crate::error::Result;
use crate::{on_pool, on_tx};

/// Failed logins in a row that are let through before the login is locked.
pub const FREE_FAILURES: i64 = 5;

/// Failed attempts in a row at one login from every client address together before it is
/// locked for all of them: high, so that a stranger failing someone's login from elsewhere
/// does not lock its owner out (their own address has its own count), yet a guesser with
/// many addresses is still stopped.
pub const FREE_FAILURES_PER_LOGIN: i64 = 50;

/// The first lockout, in seconds; each further failure doubles it, up to [`MAX_LOCKOUT_S`].
pub const FIRST_LOCKOUT_S: i64 = 30;

/// The longest lockout, in seconds.
pub const MAX_LOCKOUT_S: i64 = 3600;

/// The failed logins recorded for one login name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, sqlx::FromRow)]
pub struct LoginFailures {
    /// Failed attempts in a row.
    pub failures: i64,
    /// No attempt is checked before this instant.
    pub locked_until: i64,
}

impl LoginFailures {
    /// The seconds left of the lockout at `now` (0 when not locked).
    pub fn seconds_locked(&self, now: i64) -> i64 {
        (self.locked_until - now).max(0)
    }
}

/// How long a login is locked after `failures` failed attempts in a row when the first
/// `free` are free: not at all for those, then [`FIRST_LOCKOUT_S`] doubling with each
/// further failure, at most [`MAX_LOCKOUT_S`]. A login tried from one client address has
/// [`FREE_FAILURES`] free; the login from all addresses together [`FREE_FAILURES_PER_LOGIN`].
pub fn lockout_s(failures: i64, free: i64) -> i64 {
    if failures < free {
        return 0;
    }
    let doublings = (failures - free).min(20) as u32;
    (FIRST_LOCKOUT_S << doublings).min(MAX_LOCKOUT_S)
}

/// The failed logins recorded for `login`, if any.
#[tracing::instrument(skip(db))]
pub async fn login_failures(db: &Db, login: &str) -> Result<Option<LoginFailures>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as("SELECT failures, locked_until FROM login_failures WHERE login = $1")
            .bind(login)
            .fetch_optional(pool)
            .await?
    }))
}

/// Counts an attempt under `login` (a login name, or a name and a client address) at `now`
/// before its password is checked, as a failure until [`clear_login_failures`] says it
/// succeeded, and locks it as [`lockout_s`] says with `free` free failures: `Ok(None)` when the attempt may be checked, `Ok(Some(failures))` with
/// the lockout when it may not (a locked attempt is not counted). Claim and lock are one
/// transaction that holds the login's row, so parallel attempts are counted one after
/// another: a hundred at once get [`FREE_FAILURES`] checks between them, not a hundred.
#[tracing::instrument(skip(db))]
pub async fn claim_login_attempt(
    db: &Db,
    login: &str,
    free: i64,
    now: i64,
) -> Result<Option<LoginFailures>> {
    let mut tx = db.begin().await?;
    let claimed: Option<i64> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar(
            "INSERT INTO login_failures (login, failures, last_failure_at, locked_until)
             VALUES ($1, 1, $2, 0)
             ON CONFLICT (login) DO UPDATE SET failures = login_failures.failures + 1,
                 last_failure_at = excluded.last_failure_at
             WHERE login_failures.locked_until <= excluded.last_failure_at
             RETURNING failures",
        )
        .bind(login)
        .bind(now)
        .fetch_optional(&mut *conn)
        .await?
    });
    let Some(failures) = claimed else {
        let locked: LoginFailures = on_tx!(&mut tx, conn => {
            sqlx::query_as("SELECT failures, locked_until FROM login_failures WHERE login = $1")
                .bind(login)
                .fetch_one(&mut *conn)
                .await?
        });
        tx.rollback().await?;
        return Ok(Some(locked));
    };
    on_tx!(&mut tx, conn => {
        sqlx::query("UPDATE login_failures SET locked_until = $1 WHERE login = $2")
            .bind(now + lockout_s(failures, free))
            .bind(login)
            .execute(&mut *conn)
            .await?;
    });
    tx.commit().await?;
    Ok(None)
}

/// Forgets the failed logins of `login` (after a successful one).
#[tracing::instrument(skip(db))]
pub async fn clear_login_failures(db: &Db, login: &str) -> Result<()> {
    on_pool!(db, pool => {
        sqlx::query("DELETE FROM login_failures WHERE login = $1")
            .bind(login)
            .execute(pool)
            .await?;
    });
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_failures_are_free_then_the_lockout_doubles_up_to_an_hour() {
        let lockouts: Vec<i64> = (1..=13).map(|n| lockout_s(n, FREE_FAILURES)).collect();
        assert_eq!(&lockouts[..4], &[0, 0, 0, 0]);
        assert_eq!(&lockouts[4..9], &[30, 60, 120, 240, 480]);
        assert_eq!(lockouts[12], MAX_LOCKOUT_S);
        assert_eq!(lockout_s(10_000, FREE_FAILURES), MAX_LOCKOUT_S);
        assert_eq!(lockout_s(49, FREE_FAILURES_PER_LOGIN), 0);
        assert_eq!(lockout_s(50, FREE_FAILURES_PER_LOGIN), FIRST_LOCKOUT_S);
    }
}
