//! The database: one [`Db`] handle over SQLite (the embedded default) or PostgreSQL, chosen
//! by the URL. Migrations live in `migrations/sqlite` and `migrations/postgres` and are
//! applied on connect. Shared SQL is written once with `$1` placeholders, which both
//! backends accept, and run on either pool through [`on_pool!`].

use std::str::FromStr;
use std::time::Duration;

use tracing::log::LevelFilter;

use sqlx::ConnectOptions;
use sqlx::postgres::{PgConnectOptions, PgPool, PgPoolOptions};
use sqlx::sqlite::{SqliteConnectOptions, SqliteJournalMode, SqlitePool, SqlitePoolOptions};

use crate::error::{Error, Result};

pub mod audit;
pub mod backup;
pub mod days;
mod edited_foundation;
pub mod field_days;
pub mod fleet;
pub mod imports;
pub mod jobs;
pub mod names;
pub mod overview;
pub mod pay;
pub mod picking_days;
pub mod plans;
pub mod reviews;
pub mod runner_splits;
pub mod settings;
pub mod speed_tallies;
pub mod stats;
pub mod teams;
pub mod transport;
pub mod transport_costs;
pub mod users;
pub mod worker_model;

/// The database driver's error, named here so that only `db` speaks sqlx.
pub use sqlx::Error as SqlError;
/// The migrator's error.
pub use sqlx::migrate::MigrateError;

impl From<SqlError> for Error {
    /// A column the application cannot read (an unknown stored name) is stored data gone bad,
    /// [`Error::Corrupt`]; every other driver error is the database's.
    fn from(error: SqlError) -> Self {
        match error {
            SqlError::ColumnDecode { .. } => Error::Corrupt(error.to_string()),
            other => Error::Database(Box::new(other)),
        }
    }
}

impl From<MigrateError> for Error {
    fn from(error: MigrateError) -> Self {
        Error::Migrate(Box::new(error))
    }
}

/// The one clock of the store. Instants are stored two ways, each for a reason (ARCHITECTURE.md,
/// "Two databases"): RFC 3339 UTC text where people read them (imports, plans, splits, level
/// overrides), whole seconds since the Unix epoch where SQL compares them with a moment
/// (sessions, API tokens, login lockouts).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Now(chrono::DateTime<chrono::Utc>);

impl Now {
    /// RFC 3339 UTC to the second, e.g. `2026-06-05T18:04:11Z`.
    pub fn text(self) -> String {
        self.0.to_rfc3339_opts(chrono::SecondsFormat::Secs, true)
    }

    /// RFC 3339 UTC to the millisecond, for rows ordered by it that may come within a second
    /// of each other (imports).
    pub fn text_ms(self) -> String {
        self.0.to_rfc3339_opts(chrono::SecondsFormat::Millis, true)
    }

    /// Whole seconds since the Unix epoch.
    pub fn unix_s(self) -> i64 {
        self.0.timestamp()
    }
}

/// The time now.
pub fn now() -> Now {
    Now(chrono::Utc::now())
}

/// The result of a write, with a unique-key violation turned into [`Error::Invalid`] with
/// `message` (the key decides, so two writers at once cannot both pass a look-first check).
fn unique_or<T>(
    result: std::result::Result<T, SqlError>,
    message: impl FnOnce() -> String,
) -> Result<T> {
    match result {
        Err(SqlError::Database(e)) if e.is_unique_violation() => Err(Error::Invalid(message())),
        other => Ok(other?),
    }
}

/// The separator of the lists stored in one text column (a team's fields, a split's members,
/// a field's stations).
const LIST_SEPARATOR: char = ';';

/// A stored list as its items (empty items, from an empty column, dropped).
fn split_list(text: &str) -> Vec<String> {
    text.split(LIST_SEPARATOR)
        .filter(|item| !item.is_empty())
        .map(str::to_owned)
        .collect()
}

/// Items as a stored list.
fn join_list<S: AsRef<str>>(items: &[S]) -> String {
    let mut text = String::new();
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            text.push(LIST_SEPARATOR);
        }
        text.push_str(item.as_ref());
    }
    text
}

/// A field's stored stations, `x:y;x:y` as the field map writes them (x across the rows,
/// y along them).
fn parse_stations(text: &str) -> std::result::Result<Vec<crate::team::Station>, String> {
    split_list(text)
        .iter()
        .map(|pair| {
            pair.split_once(':')
                .and_then(|(x, y)| {
                    Some(crate::team::Station {
                        across_m: x.trim().parse().ok()?,
                        along_m: y.trim().parse().ok()?,
                    })
                })
                .ok_or_else(|| format!("station {pair:?} is not x:y"))
        })
        .collect()
}

/// Stations as stored.
fn join_stations(stations: &[(f64, f64)]) -> String {
    join_list(
        &stations
            .iter()
            .map(|(x, y)| format!("{x}:{y}"))
            .collect::<Vec<_>>(),
    )
}

/// A connection pool to one of the two supported backends.
#[derive(Clone, Debug)]
pub enum Db {
    /// An SQLite file (WAL mode, foreign keys on, busy timeout set).
    Sqlite(SqlitePool),
    /// A PostgreSQL server.
    Postgres(PgPool),
}

/// Runs the same expression on whichever pool `db` holds; the expression is compiled once
/// per backend, so it may use backend-specific types as long as it type-checks for both.
#[macro_export]
macro_rules! on_pool {
    ($db:expr, $pool:ident => $body:expr) => {
        match $db {
            $crate::db::Db::Sqlite($pool) => $body,
            $crate::db::Db::Postgres($pool) => $body,
        }
    };
}

/// An open transaction on either backend; dropped without [`Tx::commit`], it rolls back.
#[derive(Debug)]
pub enum Tx {
    /// A transaction on an SQLite connection.
    Sqlite(sqlx::Transaction<'static, sqlx::Sqlite>),
    /// A transaction on a PostgreSQL connection.
    Postgres(sqlx::Transaction<'static, sqlx::Postgres>),
}

/// Like [`on_pool!`] for a [`Tx`]: `$conn` is the transaction's connection.
#[macro_export]
macro_rules! on_tx {
    ($tx:expr, $conn:ident => $body:expr) => {
        match $tx {
            $crate::db::Tx::Sqlite(transaction) => {
                let $conn = &mut **transaction;
                $body
            }
            $crate::db::Tx::Postgres(transaction) => {
                let $conn = &mut **transaction;
                $body
            }
        }
    };
}

impl Tx {
    /// Makes every change of the transaction durable.
    pub async fn commit(self) -> Result<()> {
        match self {
            Tx::Sqlite(transaction) => transaction.commit().await?,
            Tx::Postgres(transaction) => transaction.commit().await?,
        }
        Ok(())
    }

    /// Undoes every change of the transaction.
    pub async fn rollback(self) -> Result<()> {
        match self {
            Tx::Sqlite(transaction) => transaction.rollback().await?,
            Tx::Postgres(transaction) => transaction.rollback().await?,
        }
        Ok(())
    }
}

/// Which backend a URL names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// `sqlite://…` or `sqlite:…`
    Sqlite,
    /// `postgres://…` or `postgresql://…`
    Postgres,
}

impl Backend {
    /// Reads the backend from a database URL.
    pub fn of_url(url: &str) -> Result<Backend> {
        if url.starts_with("sqlite:") {
            Ok(Backend::Sqlite)
        } else if url.starts_with("postgres://") || url.starts_with("postgresql://") {
            Ok(Backend::Postgres)
        } else {
            Err(Error::UnsupportedDatabase(url.to_owned()))
        }
    }
}

static SQLITE_MIGRATIONS: sqlx::migrate::Migrator = sqlx::migrate!("./migrations/sqlite");
static POSTGRES_MIGRATIONS: sqlx::migrate::Migrator = sqlx::migrate!("./migrations/postgres");

impl Db {
    /// Connects to `url` (creating an SQLite file if it does not exist) and applies every
    /// pending migration.
    #[tracing::instrument]
    pub async fn connect(url: &str) -> Result<Db> {
        let db = Db::open(url).await?;
        db.migrate().await?;
        Ok(db)
    }

    /// Connects to `url` like [`Db::connect`], without migrating.
    pub async fn open(url: &str) -> Result<Db> {
        Ok(match Backend::of_url(url)? {
            Backend::Sqlite => {
                let options = SqliteConnectOptions::from_str(url)?
                    .create_if_missing(true)
                    .journal_mode(SqliteJournalMode::Wal)
                    .synchronous(sqlx::sqlite::SqliteSynchronous::Normal)
                    .foreign_keys(true)
                    .busy_timeout(Duration::from_secs(10))
                    // 64 MiB of page cache per connection: a night's import touches the
                    // check-in index all over, and a small cache makes that I/O-bound.
                    .pragma("cache_size", "-65536")
                    // A season replay reads millions of rows on purpose: not a warning.
                    .log_slow_statements(LevelFilter::Debug, Duration::from_secs(1));
                Db::connect_sqlite(options).await?
            }
            Backend::Postgres => {
                let options = PgConnectOptions::from_str(url)?
                    .log_slow_statements(LevelFilter::Debug, Duration::from_secs(1));
                Db::connect_postgres(options).await?
            }
        })
    }

    /// Opens an SQLite pool with the given options, without migrating.
    pub async fn connect_sqlite(options: SqliteConnectOptions) -> Result<Db> {
        let pool = SqlitePoolOptions::new()
            .max_connections(8)
            .connect_with(options)
            .await?;
        Ok(Db::Sqlite(pool))
    }

    /// Opens a PostgreSQL pool with the given options, without migrating.
    pub async fn connect_postgres(options: PgConnectOptions) -> Result<Db> {
        let pool = PgPoolOptions::new()
            .max_connections(16)
            .acquire_timeout(Duration::from_secs(10))
            .connect_with(options)
            .await?;
        Ok(Db::Postgres(pool))
    }

    /// Applies the migrations of this backend that have not been applied yet.
    pub async fn migrate(&self) -> Result<()> {
        match self {
            Db::Sqlite(pool) => {
                edited_foundation::accept(self, &SQLITE_MIGRATIONS).await?;
                SQLITE_MIGRATIONS.run(pool).await?
            }
            Db::Postgres(pool) => {
                edited_foundation::accept(self, &POSTGRES_MIGRATIONS).await?;
                POSTGRES_MIGRATIONS.run(pool).await?
            }
        }
        Ok(())
    }

    /// Starts a transaction.
    pub async fn begin(&self) -> Result<Tx> {
        Ok(match self {
            Db::Sqlite(pool) => Tx::Sqlite(pool.begin().await?),
            Db::Postgres(pool) => Tx::Postgres(pool.begin().await?),
        })
    }

    /// The backend behind this handle.
    pub fn backend(&self) -> Backend {
        match self {
            Db::Sqlite(_) => Backend::Sqlite,
            Db::Postgres(_) => Backend::Postgres,
        }
    }

    /// The last migration applied, read from the migrator's table: a query that needs the
    /// database up and migrated (the health check's).
    pub async fn migration_level(&self) -> Result<i64> {
        Ok(on_pool!(self, pool => {
            sqlx::query_scalar(
                "SELECT COALESCE(MAX(version), 0) FROM _sqlx_migrations WHERE success",
            )
            .fetch_one(pool)
            .await?
        }))
    }

    /// Closes every connection, waiting for running queries to finish.
    pub async fn close(&self) {
        on_pool!(self, pool => pool.close().await)
    }
}
