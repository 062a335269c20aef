//! Stored background jobs (migration 0014): each job's state and progress, claimed by one
//! server process, so that every server on the database runs a key once and shows its
//! progress. The rules (when a claim may be taken over) are in `crate::jobs`; this module
//! only stores.

use crate::db::{Db, Now};
use crate::error::{Error, Result};
use crate::on_pool;

/// A planned team's background job, by what it computes: its key is
/// `{prefix}{plan id}/{team position}` (`runners/12/0`), so that the pages of a plan and of a
/// team find their jobs in the same query as their version (`plans::KeptState`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TeamJob {
    /// The team's runner split and field plan (`crate::team::jobs::run_split`).
    RunnerSplit,
    /// The team's transport comparison (`crate::team::jobs::run_transport`).
    Transport,
}

impl TeamJob {
    /// Every kind, as the team pages show them.
    pub const ALL: [TeamJob; 2] = [TeamJob::RunnerSplit, TeamJob::Transport];

    /// The start of every key of this kind.
    pub fn prefix(self) -> &'static str {
        match self {
            TeamJob::RunnerSplit => "runners/",
            TeamJob::Transport => "transport/",
        }
    }

    /// The start of the keys of this kind for every team of plan `plan_id`.
    pub fn plan_prefix(self, plan_id: i64) -> String {
        format!("{}{plan_id}/", self.prefix())
    }

    /// The key of this job for the team at `position` of plan `plan_id`.
    pub fn key(self, plan_id: i64, position: i32) -> String {
        format!("{}{position}", self.plan_prefix(plan_id))
    }
}

/// Where a stored job is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JobState {
    /// Claimed, waiting for a free slot on its server.
    Queued,
    /// Running on its server.
    Running,
    /// Done; its result is wherever the job stored it.
    Finished,
    /// Stopped with an error.
    Failed,
}

impl JobState {
    /// The stored name.
    pub fn as_str(self) -> &'static str {
        match self {
            JobState::Queued => "queued",
            JobState::Running => "running",
            JobState::Finished => "finished",
            JobState::Failed => "failed",
        }
    }

    fn parse(text: &str) -> Result<JobState> {
        Ok(match text {
            "queued" => JobState::Queued,
            "running" => JobState::Running,
            "finished" => JobState::Finished,
            "failed" => JobState::Failed,
            other => return Err(Error::Corrupt(format!("a job in state {other:?}"))),
        })
    }
}

/// A stored job.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StoredJob {
    /// Its key, e.g. `runners/12/3`.
    pub key: String,
    /// Where it is.
    pub state: JobState,
    /// Steps finished.
    pub done: u64,
    /// Steps in all (0 while unknown).
    pub total: u64,
    /// The server process that claimed it last.
    pub claimed_by: String,
    /// How many times the key was claimed (each claim is one run).
    pub claims: i64,
    /// The claimant's last sign of life, seconds since the Unix epoch.
    pub heartbeat_at: i64,
    /// Why it failed.
    pub error: Option<String>,
    /// When it was claimed, and once it runs, when it started running (RFC 3339).
    pub started_at: String,
}

#[derive(sqlx::FromRow)]
struct JobRow {
    key: String,
    state: String,
    done: i64,
    total: i64,
    claimed_by: String,
    claims: i64,
    heartbeat_at: i64,
    error: Option<String>,
    started_at: String,
}

impl TryFrom<JobRow> for StoredJob {
    type Error = Error;

    fn try_from(row: JobRow) -> Result<StoredJob> {
        Ok(StoredJob {
            state: JobState::parse(&row.state)?,
            key: row.key,
            done: u64::try_from(row.done).unwrap_or(0),
            total: u64::try_from(row.total).unwrap_or(0),
            claimed_by: row.claimed_by,
            claims: row.claims,
            heartbeat_at: row.heartbeat_at,
            error: row.error,
            started_at: row.started_at,
        })
    }
}

const COLUMNS: &str =
    "key, state, done, total, claimed_by, claims, heartbeat_at, error, started_at";

/// Claims `key` for `claimant` as a queued job: a new key, or one whose last run finished or
/// failed, or one whose claimant's heartbeat is older than `abandoned_before` (Unix seconds).
/// Returns whether the claim was taken. One statement, so that of two servers claiming at once
/// exactly one wins: on PostgreSQL the loser's upsert waits for the winner's row and then finds
/// its condition false.
#[tracing::instrument(skip(db))]
pub async fn claim(
    db: &Db,
    key: &str,
    claimant: &str,
    now: Now,
    abandoned_before: i64,
) -> Result<bool> {
    let claimed: Option<i64> = on_pool!(db, pool => {
        sqlx::query_scalar(
            "INSERT INTO jobs (key, state, done, total, claimed_by, claims, heartbeat_at,
                               error, started_at, finished_at)
             VALUES ($1, 'queued', 0, 0, $2, 1, $3, NULL, $4, NULL)
             ON CONFLICT (key) DO UPDATE SET
                 state = 'queued', done = 0, total = 0, claimed_by = excluded.claimed_by,
                 claims = jobs.claims + 1, heartbeat_at = excluded.heartbeat_at, error = NULL,
                 started_at = excluded.started_at, finished_at = NULL
             WHERE jobs.state IN ('finished', 'failed') OR jobs.heartbeat_at < $5
             RETURNING claims",
        )
        .bind(key)
        .bind(claimant)
        .bind(now.unix_s())
        .bind(now.text())
        .bind(abandoned_before)
        .fetch_optional(pool)
        .await?
    });
    Ok(claimed.is_some())
}

/// Writes the state and progress of a job `claimant` holds, as its heartbeat; with
/// [`JobState::Finished`] or [`JobState::Failed`] (and `error`) it ends the job. Returns false
/// when the claim is no longer `claimant`'s (another server took it over as abandoned), and
/// then writes nothing. The first write of [`JobState::Running`] sets `started_at` to now, so
/// that the time a job has run (and so the time it has left) leaves out its wait in the queue.
pub async fn report(
    db: &Db,
    key: &str,
    claimant: &str,
    state: JobState,
    (done, total): (u64, u64),
    error: Option<&str>,
    now: Now,
) -> Result<bool> {
    let finished_at = matches!(state, JobState::Finished | JobState::Failed).then(|| now.text());
    let done = i64::try_from(done).unwrap_or(i64::MAX);
    let total = i64::try_from(total).unwrap_or(i64::MAX);
    let written = on_pool!(db, pool => {
        sqlx::query(
            "UPDATE jobs SET state = $3, done = $4, total = $5, error = $6, heartbeat_at = $7,
                             finished_at = $8,
                             started_at = CASE WHEN state = 'queued' AND $3 = 'running'
                                               THEN $9 ELSE started_at END
             WHERE key = $1 AND claimed_by = $2 AND state IN ('queued', 'running')",
        )
        .bind(key)
        .bind(claimant)
        .bind(state.as_str())
        .bind(done)
        .bind(total)
        .bind(error)
        .bind(now.unix_s())
        .bind(finished_at)
        .bind(now.text())
        .execute(pool)
        .await?
        .rows_affected()
    });
    Ok(written > 0)
}

/// The job of `key`, if one was ever claimed.
pub async fn find(db: &Db, key: &str) -> Result<Option<StoredJob>> {
    let sql = sqlx::AssertSqlSafe(format!("SELECT {COLUMNS} FROM jobs WHERE key = $1"));
    let row: Option<JobRow> =
        on_pool!(db, pool => sqlx::query_as(sql).bind(key).fetch_optional(pool).await?);
    row.map(StoredJob::try_from).transpose()
}

/// The jobs of `keys` that were ever claimed, in one query.
pub async fn find_each(db: &Db, keys: &[String]) -> Result<Vec<StoredJob>> {
    if keys.is_empty() {
        return Ok(Vec::new());
    }
    let placeholders: Vec<String> = (1..=keys.len()).map(|i| format!("${i}")).collect();
    // Only placeholders are formatted in; the keys are bound.
    let sql = sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM jobs WHERE key IN ({})",
        placeholders.join(", ")
    ));
    let rows: Vec<JobRow> = on_pool!(db, pool => {
        let mut query = sqlx::query_as(sql);
        for key in keys {
            query = query.bind(key);
        }
        query.fetch_all(pool).await?
    });
    rows.into_iter().map(StoredJob::try_from).collect()
}

/// Every job whose key starts with `prefix`, by key.
pub async fn with_prefix(db: &Db, prefix: &str) -> Result<Vec<StoredJob>> {
    let length = i32::try_from(prefix.chars().count())
        .map_err(|_| Error::Invalid("a job key prefix that long".into()))?;
    // substr rather than LIKE: a key's `_` would be a LIKE wildcard.
    let sql = sqlx::AssertSqlSafe(format!(
        "SELECT {COLUMNS} FROM jobs WHERE substr(key, 1, $2) = $1 ORDER BY key"
    ));
    let rows: Vec<JobRow> = on_pool!(db, pool => {
        sqlx::query_as(sql).bind(prefix).bind(length).fetch_all(pool).await?
    });
    rows.into_iter().map(StoredJob::try_from).collect()
}
