//! The people who log in: users with argon2 password hashes, their sessions and API tokens,
//! and the failed logins that slow down password guessing.
//!
//! Session and API tokens are 32 random bytes from the operating system; only their SHA-256
//! is stored, so a copy of the database lets nobody in. Instants are whole seconds since the
//! Unix epoch (UTC), passed in by the caller so that expiry and lockouts can be tested
//! without waiting.

use argon2::password_hash::{self, Output, ParamsString, PasswordHash, SaltString};
use argon2::{Algorithm, Argon2, Params, Version};
use rand::rngs::OsRng;
use rand::{Rng, RngCore};
use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::db::audit::{self, Action, NewEvent};
use crate::db::{Db, SqlError, unique_or};
use crate::error::{Error, Result};
use crate::{on_pool, on_tx};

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
        })
    }
}

thread_local! {
    /// argon2's working memory (19 MiB at the default cost), kept by each thread that hashes
    /// and reused. Allocated and freed for every hash, glibc's allocator kept most of each:
    /// ten logins in a row took a server to 200 MB, where with the memory kept it stays at
    /// one block per hashing thread (`web::hashing` runs them on a few threads).
    static BLOCKS: std::cell::RefCell<Vec<argon2::Block>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs argon2 (`hasher`) on `password` and `salt` into `out`, in this thread's kept memory.
fn argon2_into(
    hasher: &Argon2<'_>,
    password: &[u8],
    salt: &[u8],
    out: &mut [u8],
    params: &Params,
) -> argon2::Result<()> {
    BLOCKS.with_borrow_mut(|blocks| {
        let needed = params.block_count();
        if blocks.len() < needed {
            blocks.resize(needed, argon2::Block::new());
        }
        hasher.hash_password_into_with_memory(password, salt, out, &mut blocks[..needed])
    })
}

/// Hashes a password with argon2id and a fresh random salt (PHC string format). Slow on
/// purpose (tens of milliseconds): call it off the async worker threads.
pub fn hash_password(password: &str) -> Result<String> {
    let failed =
        |e: &dyn std::fmt::Display| Error::Invalid(format!("cannot hash the password: {e}"));
    let salt = SaltString::generate(&mut OsRng);
    let params = Params::default();
    let hasher = Argon2::default();
    let mut salt_bytes = [0u8; 64];
    let salt_bytes = salt.decode_b64(&mut salt_bytes).map_err(|e| failed(&e))?;
    let hash = Output::init_with(Params::DEFAULT_OUTPUT_LEN, |out| {
        argon2_into(&hasher, password.as_bytes(), salt_bytes, out, &params)
            .map_err(password_hash::Error::from)
    })
    .map_err(|e| failed(&e))?;
    let phc = PasswordHash {
        algorithm: Algorithm::Argon2id.ident(),
        version: Some(Version::V0x13.into()),
        params: ParamsString::try_from(&params).map_err(|e| failed(&e))?,
        salt: Some(salt.as_salt()),
        hash: Some(hash),
    };
    Ok(phc.to_string())
}

/// Whether `password` matches a hash made by [`hash_password`] (or any argon2 PHC string).
/// As slow as hashing; the comparison takes the same time wherever the hashes differ.
pub fn verify_password(hash: &str, password: &str) -> bool {
    let check = || -> Option<bool> {
        let parsed = PasswordHash::new(hash).ok()?;
        let expected = parsed.hash?;
        let algorithm = Algorithm::try_from(parsed.algorithm).ok()?;
        let version = parsed
            .version
            .map_or(Some(Version::default()), |v| Version::try_from(v).ok())?;
        let params = Params::try_from(&parsed).ok()?;
        let hasher = Argon2::new(algorithm, version, params.clone());
        let mut salt = [0u8; 64];
        let salt = parsed.salt?.decode_b64(&mut salt).ok()?;
        let computed = Output::init_with(expected.len(), |out| {
            argon2_into(&hasher, password.as_bytes(), salt, out, &params)
                .map_err(password_hash::Error::from)
        })
        .ok()?;
        // `Output`'s equality is constant-time.
        Some(computed == expected)
    };
    check().unwrap_or(false)
}

/// Checks a password chosen by a person: at least 10 characters.
pub fn check_password_strength(password: &str) -> Result<()> {
    if password.chars().count() < 10 {
        return Err(Error::Invalid(
            "a password has at least 10 characters".into(),
        ));
    }
    Ok(())
}

/// A random password of 20 letters and digits (about 115 bits), without look-alikes such as
/// `l`, `1`, `O` and `0`, so that it can be read out and typed on a phone.
pub fn generate_password() -> String {
    const ALPHABET: &[u8] = b"abcdefghijkmnpqrstuvwxyzABCDEFGHJKLMNPQRSTUVWXYZ23456789";
    let mut rng = OsRng;
    (0..20)
        .map(|_| char::from(ALPHABET[rng.gen_range(0..ALPHABET.len())]))
        .collect()
}

/// A new random secret token: 32 bytes from the operating system, as hex.
fn new_token() -> String {
    let mut bytes = [0u8; 32];
    OsRng.fill_bytes(&mut bytes);
    hex(&bytes)
}

/// The stored form of a token.
fn token_hash(token: &str) -> String {
    hex(&Sha256::digest(token.as_bytes()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Creates a user with an already hashed password, recording that `actor` did. A team
/// leader must have a team-leader name and a manager must not.
#[tracing::instrument(skip(db, password_hash))]
pub async fn create_user(
    db: &Db,
    login: &Login,
    role: Role,
    team_leader: Option<&str>,
    password_hash: &str,
    now: i64,
    actor: &str,
) -> Result<User> {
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
            "INSERT INTO users (login, password_hash, role, team_leader, created_at)
             VALUES ($1, $2, $3, $4, $5) RETURNING id",
        )
        .bind(login.as_str())
        .bind(password_hash)
        .bind(role.as_str())
        .bind(team_leader)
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
            "SELECT id, login, role, team_leader, password_hash FROM users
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
            "SELECT u.id, u.login, u.role, u.team_leader, u.last_login_at, u.disabled_at,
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
            "SELECT u.id, u.login, u.role, u.team_leader, s.expires_at, s.last_seen_at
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

/// A login as a command or the People page names it, disabled or not.
async fn user_by_login(db: &Db, login: &Login) -> Result<User> {
    let row: Option<UserRow> = on_pool!(db, pool => {
        sqlx::query_as("SELECT id, login, role, team_leader FROM users WHERE login = $1")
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
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query("UPDATE users SET team_leader = $2 WHERE id = $1")
            .bind(user.id)
            .bind(name)
            .execute(&mut *conn)
            .await?;
    });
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
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(User {
        team_leader: Some(name.to_owned()),
        ..user
    })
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
            "SELECT u.id, u.login, u.role, u.team_leader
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

    #[test]
    fn a_hashed_password_verifies_and_a_different_one_does_not() {
        let hash = hash_password("correct horse battery").expect("hash");
        assert!(hash.starts_with("$argon2id$"), "{hash}");
        assert!(verify_password(&hash, "correct horse battery"));
        assert!(!verify_password(&hash, "correct horse battery "));
        assert!(!verify_password("not a hash", "correct horse battery"));
    }

    #[test]
    fn hashes_stored_before_the_kept_memory_verify_and_ours_read_as_the_crates() {
        use argon2::password_hash::{PasswordHasher, PasswordVerifier};
        let salt = SaltString::generate(&mut OsRng);
        let theirs = Argon2::default()
            .hash_password(b"correct horse battery", &salt)
            .expect("hash")
            .to_string();
        assert!(verify_password(&theirs, "correct horse battery"));
        assert!(!verify_password(&theirs, "correct horse batter"));
        let ours = hash_password("correct horse battery").expect("hash");
        let parsed = PasswordHash::new(&ours).expect("PHC");
        assert!(
            Argon2::default()
                .verify_password(b"correct horse battery", &parsed)
                .is_ok()
        );
    }

    #[test]
    fn generated_passwords_are_long_differ_and_pass_the_strength_check() {
        let (a, b) = (generate_password(), generate_password());
        assert_ne!(a, b);
        assert_eq!(a.chars().count(), 20);
        assert!(check_password_strength(&a).is_ok());
        assert!(check_password_strength("short").is_err());
    }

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
