//! The people who log in: users with argon2 password hashes (`passwords`), their sessions
//! (`sessions`) and API tokens (`tokens`), and the failed logins that slow down password
//! guessing (`lockouts`).
//!
//! Session and API tokens are 32 random bytes from the operating system; only their SHA-256
//! is stored, so a copy of the database lets nobody in. Instants are whole seconds since the
//! Unix epoch (UTC), passed in by the caller so that expiry and lockouts can be tested
//! without waiting.

mod lockouts;
mod passwords;
mod sessions;
mod tokens;

pub use lockouts::{
    FIRST_LOCKOUT_S, FREE_FAILURES, FREE_FAILURES_PER_LOGIN, LoginFailures, MAX_LOCKOUT_S,
    claim_login_attempt, clear_login_failures, lockout_s, login_failures,
};
pub use passwords::{
    SHORTEST_PASSWORD, check_password_strength, generate_password, hash_password, verify_password,
};
pub use sessions::{
    LAST_SEEN_RESOLUTION_S, SESSION_IDLE_S, SESSION_LIFETIME_S, SessionLimits, create_session,
    delete_session, session_user,
};
pub use tokens::{
    ApiTokenListing, api_token_user, create_api_token, list_api_tokens, revoke_api_token,
};

use serde::Serialize;
use tokens::token_hash;

use crate::db::audit::{self, Action, NewEvent};
use crate::db::{Db, SqlError, unique_or};
use crate::error::{Error, Result};
use crate::{on_pool, on_tx};

/// What a user may do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Role {
    /// Everything: imports, workers, plans, publishing.
    Manager,
    /// Reads the published plans of their own team.
    TeamLeader,
}

impl Role {
    /// The name stored in the database and used on the command line.
    pub fn as_str(self) -> &'static str {
        match self {
            Role::Manager => "manager",
            Role::TeamLeader => "team_leader",
        }
    }

    /// Reads a role name (`manager` or `team_leader`, `team-leader` accepted).
    pub fn parse(text: &str) -> Option<Role> {
        match text.trim().to_ascii_lowercase().replace('-', "_").as_str() {
            "manager" => Some(Role::Manager),
            "team_leader" => Some(Role::TeamLeader),
            _ => None,
        }
    }
}

/// A login name: 1–64 characters of letters, digits and `. _ @ -`, stored in lower case so
/// that `Anna` and `anna` are one person.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Login(String);

impl Login {
    /// Checks and normalises a login name typed by a person.
    pub fn parse(text: &str) -> Result<Login> {
        let login = text.trim().to_lowercase();
        let allowed = |c: char| c.is_ascii_alphanumeric() || "._@-".contains(c);
        if login.is_empty() {
            Err(Error::Invalid("enter a login".into()))
        } else if login.chars().count() > 64 {
            Err(Error::Invalid("a login has at most 64 characters".into()))
        } else if !login.chars().all(allowed) {
            Err(Error::Invalid(
                "a login has only letters, digits and . _ @ -".into(),
            ))
        } else {
            Ok(Login(login))
        }
    }

    /// The normalised login.
    pub fn as_str(&self) -> &str {
        &self.0
    }
}

/// A person who logs in.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct User {
    /// The user's id.
    pub id: i64,
    /// Their login name.
    pub login: String,
    /// What they may do.
    pub role: Role,
    /// For a team leader, the team-leader name as the farm's files write it.
    pub team_leader: Option<String>,
    /// Their language's code ([`crate::i18n::Lang::code`]), if they chose one; else their
    /// browser's is used.
    pub language: Option<String>,
}

/// One line of `harvest user list` and of the People page.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct UserListing {
    /// The user.
    #[serde(flatten)]
    pub user: User,
    /// How many API tokens they hold.
    pub api_tokens: i64,
    /// When they last logged in (seconds since the epoch), if ever.
    pub last_login_at: Option<i64>,
    /// When the login was disabled, if it was: it can no longer log in.
    pub disabled_at: Option<i64>,
}

#[derive(sqlx::FromRow)]
struct UserRow {
    id: i64,
    login: String,
    role: String,
    team_leader: Option<String>,
    language: Option<String>,
}

impl UserRow {
    fn into_user(self) -> Result<User> {
        Ok(User {
            id: self.id,
            role: Role::parse(&self.role).ok_or_else(|| {
                Error::Corrupt(format!("user {}: unknown role {:?}", self.login, self.role))
            })?,
            login: self.login,
            team_leader: self.team_leader,
            language: self.language,
        })
    }
}

/// Who a new login is for.
#[derive(Clone, Copy, Debug)]
pub struct NewUser<'a> {
    /// The login.
    pub login: &'a Login,
    /// What they may do.
    pub role: Role,
    /// A team leader's name as the farm's files write it (a manager has none).
    pub team_leader: Option<&'a str>,
    /// Their language, if chosen ([`language_setting`] reads it).
    pub language: Option<&'a str>,
}

/// Creates a user with an already hashed password, recording that `actor` did. A team
/// leader must have a team-leader name and a manager must not; a language must be one we
/// have.
#[tracing::instrument(skip(db, password_hash))]
pub async fn create_user(
    db: &Db,
    new: NewUser<'_>,
    password_hash: &str,
    now: i64,
    actor: &str,
) -> Result<User> {
    let NewUser {
        login,
        role,
        team_leader,
        language,
    } = new;
    let language = language_setting(language)?;
    let team_leader = team_leader.map(str::trim).filter(|name| !name.is_empty());
    match (role, team_leader) {
        (Role::TeamLeader, None) => {
            return Err(Error::Invalid(
                "a team leader needs --team-leader NAME, as the farm's files write it".into(),
            ));
        }
        (Role::Manager, Some(_)) => {
            return Err(Error::Invalid(
                "a manager sees every team; --team-leader is only for team leaders".into(),
            ));
        }
        _ => {}
    }
    // The unique key on login decides, not a look first: two adding the same login at once
    // cannot both succeed.
    let mut tx = db.begin().await?;
    let inserted: std::result::Result<i64, SqlError> = on_tx!(&mut tx, conn => {
        sqlx::query_scalar(
            "INSERT INTO users (login, password_hash, role, team_leader, language, created_at)
             VALUES ($1, $2, $3, $4, $5, $6) RETURNING id",
        )
        .bind(login.as_str())
        .bind(password_hash)
        .bind(role.as_str())
        .bind(team_leader)
        .bind(language)
        .bind(now)
        .fetch_one(&mut *conn)
        .await
    });
    let id = unique_or(inserted, || {
        format!("there is already a user {}", login.as_str())
    })?;
    let team = team_leader.map_or_else(String::new, |name| format!(" for the team of {name}"));
    let event = NewEvent {
        login: actor,
        action: Action::UserAdd,
        subject: user_subject(login.as_str()),
        detail: format!("added {} {}{team}", role.as_str(), login.as_str()),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(User {
        id,
        login: login.as_str().to_owned(),
        role,
        team_leader: team_leader.map(str::to_owned),
        language: language.map(str::to_owned),
    })
}

/// A language as a person chose it (`ru`, `pl-PL`, `PL`), as stored: the code of the file we
/// have for it; nothing for empty (their browser's); an error naming the languages we have
/// for any other.
pub fn language_setting(chosen: Option<&str>) -> Result<Option<&'static str>> {
    let Some(chosen) = chosen.map(str::trim).filter(|c| !c.is_empty()) else {
        return Ok(None);
    };
    crate::i18n::Lang::find(chosen)
        .map(|lang| Some(lang.code()))
        .ok_or_else(|| {
            let codes: Vec<&str> = crate::i18n::Lang::offered().map(|l| l.code()).collect();
            Error::Invalid(format!(
                "there is no language {chosen:?}; the languages are {}",
                codes.join(", ")
            ))
        })
}

/// Sets the language of `login` (`None`: their browser's), recorded as done by `actor`.
#[tracing::instrument(skip(db))]
pub async fn set_language(
    db: &Db,
    login: &Login,
    language: Option<&str>,
    actor: &str,
) -> Result<User> {
    let user = user_by_login(db, login).await?;
    let language = language_setting(language)?;
    if user.language.as_deref() == language {
        return Ok(user);
    }
    let event = NewEvent {
        login: actor,
        action: Action::UserLanguage,
        subject: user_subject(&user.login),
        detail: format!(
            "set the language of {} to {} (was {})",
            user.login,
            language.unwrap_or("the browser's"),
            user.language.as_deref().unwrap_or("the browser's")
        ),
    };
    let sql = "UPDATE users SET language = $2 WHERE id = $1";
    store_with_event(db, sql, user.id, language, &event).await?;
    Ok(User {
        language: language.map(str::to_owned),
        ..user
    })
}

/// The subject of audit events about the login `login`.
pub fn user_subject(login: &str) -> String {
    format!("user:{login}")
}

/// The user with this login and their password hash, unless the login is disabled.
#[tracing::instrument(skip(db))]
pub async fn find_user(db: &Db, login: &Login) -> Result<Option<(User, String)>> {
    #[derive(sqlx::FromRow)]
    struct Row {
        #[sqlx(flatten)]
        user: UserRow,
        password_hash: String,
    }
    let row: Option<Row> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT id, login, role, team_leader, language, password_hash FROM users
             WHERE login = $1 AND disabled_at IS NULL",
        )
        .bind(login.as_str())
        .fetch_optional(pool)
        .await?
    });
    row.map(|row| Ok((row.user.into_user()?, row.password_hash)))
        .transpose()
}

/// Every user, by login, with how many API tokens each holds.
#[tracing::instrument(skip(db))]
pub async fn list_users(db: &Db) -> Result<Vec<UserListing>> {
    #[derive(sqlx::FromRow)]
    struct Row {
        #[sqlx(flatten)]
        user: UserRow,
        api_tokens: i64,
        last_login_at: Option<i64>,
        disabled_at: Option<i64>,
    }
    let rows: Vec<Row> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT u.id, u.login, u.role, u.team_leader, u.language, u.last_login_at, u.disabled_at,
                    (SELECT COUNT(*) FROM api_tokens t WHERE t.user_id = u.id) AS api_tokens
             FROM users u ORDER BY u.login",
        )
        .fetch_all(pool)
        .await?
    });
    rows.into_iter()
        .map(|row| {
            Ok(UserListing {
                user: row.user.into_user()?,
                api_tokens: row.api_tokens,
                last_login_at: row.last_login_at,
                disabled_at: row.disabled_at,
            })
        })
        .collect()
}

/// A login as a command or the People page names it, disabled or not.
async fn user_by_login(db: &Db, login: &Login) -> Result<User> {
    let row: Option<UserRow> = on_pool!(db, pool => {
        sqlx::query_as("SELECT id, login, role, team_leader, language FROM users WHERE login = $1")
            .bind(login.as_str())
            .fetch_optional(pool)
            .await?
    });
    row.ok_or_else(|| Error::Invalid(format!("there is no user {}", login.as_str())))?
        .into_user()
}

/// Sets the password of `login` to `password_hash` and ends the login's sessions but
/// `keep_session` (the session of the person changing their own password), recording that
/// `actor` did. Returns the user and how many sessions were ended.
#[tracing::instrument(skip(db, password_hash, keep_session))]
pub async fn change_password(
    db: &Db,
    login: &Login,
    password_hash: &str,
    keep_session: Option<&str>,
    actor: &str,
) -> Result<(User, u64)> {
    let user = user_by_login(db, login).await?;
    let kept = keep_session.map(token_hash).unwrap_or_default();
    let mut tx = db.begin().await?;
    let ended = on_tx!(&mut tx, conn => {
        sqlx::query("UPDATE users SET password_hash = $2 WHERE id = $1")
            .bind(user.id)
            .bind(password_hash)
            .execute(&mut *conn)
            .await?;
        sqlx::query("DELETE FROM sessions WHERE user_id = $1 AND token_sha256 <> $2")
            .bind(user.id)
            .bind(&kept)
            .execute(&mut *conn)
            .await?
            .rows_affected()
    });
    let event = NewEvent {
        login: actor,
        action: Action::UserPassword,
        subject: user_subject(&user.login),
        detail: format!(
            "changed the password of {}; {ended} other session(s) ended",
            user.login
        ),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok((user, ended))
}

/// Disables `login` at `now`: it can no longer log in, its sessions end and its API tokens
/// are revoked; recorded as done by `actor`. Disabling a disabled login changes nothing.
/// Returns the user.
#[tracing::instrument(skip(db))]
pub async fn disable_user(db: &Db, login: &Login, now: i64, actor: &str) -> Result<User> {
    let user = user_by_login(db, login).await?;
    let mut tx = db.begin().await?;
    let (disabled, sessions, tokens) = on_tx!(&mut tx, conn => {
        let disabled = sqlx::query(
            "UPDATE users SET disabled_at = $2 WHERE id = $1 AND disabled_at IS NULL",
        )
        .bind(user.id)
        .bind(now)
        .execute(&mut *conn)
        .await?
        .rows_affected();
        let sessions = sqlx::query("DELETE FROM sessions WHERE user_id = $1")
            .bind(user.id)
            .execute(&mut *conn)
            .await?
            .rows_affected();
        let tokens = sqlx::query("DELETE FROM api_tokens WHERE user_id = $1")
            .bind(user.id)
            .execute(&mut *conn)
            .await?
            .rows_affected();
        (disabled, sessions, tokens)
    });
    if disabled == 1 {
        let event = NewEvent {
            login: actor,
            action: Action::UserDisable,
            subject: user_subject(&user.login),
            detail: format!(
                "disabled {}; {sessions} session(s) ended, {tokens} API token(s) revoked",
                user.login
            ),
        };
        audit::record_in(&mut tx, &event).await?;
    }
    tx.commit().await?;
    Ok(user)
}

/// Enables the disabled `login` again with the new password `password_hash` (a new one:
/// whatever got the login disabled may have been its old password), recorded as done by
/// `actor`. Its sessions and API tokens stay ended: any token it holds now (one made on a
/// server that had not yet heard of the disable) is revoked in the same transaction.
/// Enabling a login that is not disabled is refused, so that the People page's stale button
/// cannot reset someone's password.
#[tracing::instrument(skip(db, password_hash))]
pub async fn enable_user(db: &Db, login: &Login, password_hash: &str, actor: &str) -> Result<User> {
    let user = user_by_login(db, login).await?;
    let mut tx = db.begin().await?;
    let (enabled, tokens) = on_tx!(&mut tx, conn => {
        let enabled = sqlx::query(
            "UPDATE users SET disabled_at = NULL, password_hash = $2
             WHERE id = $1 AND disabled_at IS NOT NULL",
        )
        .bind(user.id)
        .bind(password_hash)
        .execute(&mut *conn)
        .await?
        .rows_affected();
        let tokens = if enabled == 1 {
            sqlx::query("DELETE FROM api_tokens WHERE user_id = $1")
                .bind(user.id)
                .execute(&mut *conn)
                .await?
                .rows_affected()
        } else {
            0
        };
        (enabled, tokens)
    });
    if enabled != 1 {
        return Err(Error::Invalid(format!("{} is not disabled", user.login)));
    }
    let revoked = if tokens > 0 {
        format!("; {tokens} API token(s) made while it was disabled revoked")
    } else {
        String::new()
    };
    let event = NewEvent {
        login: actor,
        action: Action::UserEnable,
        subject: user_subject(&user.login),
        detail: format!("enabled {} again, with a new password{revoked}", user.login),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(user)
}

/// Links the team leader `login` to the team-leader name `team_leader` (as the farm's files
/// and the plans write it), recorded as done by `actor`. A manager has no team.
#[tracing::instrument(skip(db))]
pub async fn set_team_leader(
    db: &Db,
    login: &Login,
    team_leader: &str,
    actor: &str,
) -> Result<User> {
    let user = user_by_login(db, login).await?;
    let name = team_leader.trim();
    if user.role != Role::TeamLeader {
        return Err(Error::Invalid(format!(
            "{} is a manager, who sees every team; only a team leader is linked to a team",
            user.login
        )));
    }
    if name.is_empty() {
        return Err(Error::Invalid(
            "enter the team leader's name as the farm's files write it".into(),
        ));
    }
    let event = NewEvent {
        login: actor,
        action: Action::UserTeam,
        subject: user_subject(&user.login),
        detail: format!(
            "linked {} to the team of {name} (was {})",
            user.login,
            user.team_leader.as_deref().unwrap_or("none")
        ),
    };
    let sql = "UPDATE users SET team_leader = $2 WHERE id = $1";
    store_with_event(db, sql, user.id, Some(name), &event).await?;
    Ok(User {
        team_leader: Some(name.to_owned()),
        ..user
    })
}

/// Runs `sql`, an `UPDATE` of one setting of the user `id` to `value` (`$1`, `$2`), and
/// records its audit `event`, in one transaction: both happen or neither.
async fn store_with_event(
    db: &Db,
    sql: &'static str,
    id: i64,
    value: Option<&str>,
    event: &NewEvent<'_>,
) -> Result<()> {
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query(sql)
            .bind(id)
            .bind(value)
            .execute(&mut *conn)
            .await?;
    });
    audit::record_in(&mut tx, event).await?;
    tx.commit().await?;
    Ok(())
}

/// The languages team leaders chose, by their team-leader name (logins not disabled, with a
/// language set): what each team's printed sheet is printed in.
#[tracing::instrument(skip(db))]
pub async fn team_leader_languages(db: &Db) -> Result<std::collections::HashMap<String, String>> {
    let rows: Vec<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT team_leader, language FROM users
             WHERE team_leader IS NOT NULL AND language IS NOT NULL AND disabled_at IS NULL
             ORDER BY id",
        )
        .fetch_all(pool)
        .await?
    });
    Ok(rows.into_iter().collect())
}

/// The team-leader names the farm's data knows (plans, yield estimates, fields), sorted:
/// what a team leader's login can be linked to.
#[tracing::instrument(skip(db))]
pub async fn known_team_leaders(db: &Db) -> Result<Vec<String>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT team_leader FROM plan_teams
             UNION SELECT team_leader FROM yield_estimates WHERE team_leader IS NOT NULL
             UNION SELECT team_leader FROM fields WHERE team_leader IS NOT NULL
             ORDER BY 1",
        )
        .fetch_all(pool)
        .await?
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn logins_are_trimmed_lower_cased_and_checked() {
        assert_eq!(Login::parse("  Anna.B ").expect("login").as_str(), "anna.b");
        assert!(Login::parse("").is_err());
        assert!(Login::parse("anna b").is_err());
        assert!(Login::parse(&"a".repeat(65)).is_err());
    }

    #[test]
    fn role_names_read_back() {
        for role in [Role::Manager, Role::TeamLeader] {
            assert_eq!(Role::parse(role.as_str()), Some(role));
        }
        assert_eq!(Role::parse("Team-Leader"), Some(Role::TeamLeader));
        assert_eq!(Role::parse("admin"), None);
    }
}
