//! Long work run in the background with visible progress: simulations, season replays.
//!
//! Jobs are keyed by a string such as `"runners/12/3"` and claimed in the database
//! (`db::jobs`, migration 0014), so that every server on one database sees the same jobs: a
//! key is claimed by one server process at a time, and starting a key that is queued or
//! running anywhere is a no-op. The claimant runs the job as a tokio task, at most
//! `concurrency` at a time per process (the rest wait their turn, queued), and writes its
//! [`Progress`] to the row at most every [`PROGRESS_EVERY`], and at least every
//! [`HEARTBEAT_EVERY`] as a sign of life. Pages read a job's [`Status`] from the row, so a page
//! on either server shows "3 of 14" and then the result, which the job keeps wherever it likes
//! (usually the database).
//!
//! The rule for a server that died with a job: a queued or running job whose heartbeat is
//! older than [`ABANDONED_AFTER_S`] is shown as failed ("the server running it stopped") and
//! may be claimed again by any server. Servers' clocks are compared here, which a minute's
//! margin makes safe for clocks kept by NTP. [`Jobs::wait_idle`] lets a graceful shutdown
//! finish the work this process claimed.

use std::collections::HashMap;
use std::future::Future;
use std::pin::pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use serde::Serialize;
use tokio::sync::{Semaphore, watch};

use crate::db::jobs::{self as stored, JobState, StoredJob};
use crate::db::{Db, now};
use crate::error::Result;

/// The most often a job's progress is written to its row.
pub const PROGRESS_EVERY: Duration = Duration::from_millis(250);
/// The least often a claimant writes its jobs' rows, progress or not (queued jobs too).
pub const HEARTBEAT_EVERY: Duration = Duration::from_secs(5);
/// How old a queued or running job's heartbeat must be for the job to count as abandoned:
/// twelve missed heartbeats.
pub const ABANDONED_AFTER_S: i64 = 60;

/// What a page says of a job whose claimant stopped beating.
const ABANDONED: &str = "the server running this job stopped before it finished; start it again";

/// How far a job has come: `done` of `total` steps. Shared with the job, updated from any
/// thread (a rayon sweep's callback, say).
#[derive(Debug, Default)]
pub struct Progress {
    done: AtomicU64,
    total: AtomicU64,
}

impl Progress {
    /// Sets how many steps the job has (it may learn this only once it has started).
    pub fn set_total(&self, total: u64) {
        self.total.store(total, Ordering::Relaxed);
    }

    /// Counts one more finished step.
    pub fn step(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
    }

    /// Sets the finished steps outright.
    pub fn set_done(&self, done: u64) {
        self.done.store(done, Ordering::Relaxed);
    }

    /// (done, total) now.
    pub fn get(&self) -> (u64, u64) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// Where a job is.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
#[serde(tag = "state", rename_all = "snake_case")]
pub enum Status {
    /// Waiting for a free slot.
    Queued,
    /// Running: `done` of `total` steps (total 0 while unknown).
    Running {
        /// Steps finished.
        done: u64,
        /// Steps in all.
        total: u64,
    },
    /// Finished; its result is wherever the job put it.
    Finished,
    /// Failed with this message.
    Failed {
        /// What went wrong, for the user.
        message: String,
    },
}

impl Status {
    /// Whether the job is still queued or running.
    pub fn is_active(&self) -> bool {
        matches!(self, Status::Queued | Status::Running { .. })
    }

    /// Finished steps as a percentage (0 while the total is unknown, 100 when finished).
    pub fn percent(&self) -> u64 {
        match self {
            Status::Running { done, total } if *total > 0 => done * 100 / total,
            Status::Finished => 100,
            _ => 0,
        }
    }

    /// The status a stored job shows at `now_s` (Unix seconds).
    fn of(job: StoredJob, now_s: i64) -> Status {
        let abandoned = job.heartbeat_at < now_s - ABANDONED_AFTER_S;
        match job.state {
            JobState::Queued | JobState::Running if abandoned => Status::Failed {
                message: ABANDONED.to_owned(),
            },
            JobState::Queued => Status::Queued,
            JobState::Running => Status::Running {
                done: job.done,
                total: job.total,
            },
            JobState::Finished => Status::Finished,
            JobState::Failed => Status::Failed {
                message: job.error.unwrap_or_default(),
            },
        }
    }
}

/// A job's [`Status`] with how long it has left, as a page following it shows them.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Followed {
    /// Where it is.
    #[serde(flatten)]
    pub status: Status,
    /// Seconds it has left at the pace it has run so far (since it left the queue); known
    /// once it has finished a step of a known total.
    pub left_s: Option<u64>,
}

impl Followed {
    /// What a page shows of `job` at `now_s` (Unix seconds).
    fn of(job: StoredJob, now_s: i64) -> Followed {
        let started_s = chrono::DateTime::parse_from_rfc3339(&job.started_at)
            .map(|at| at.timestamp())
            .ok();
        let status = Status::of(job, now_s);
        let left_s = match (&status, started_s) {
            (Status::Running { done, total }, Some(started_s)) if *done > 0 && total > done => {
                let ran_s = u64::try_from(now_s - started_s).unwrap_or(0);
                Some(ran_s.saturating_mul(total - done) / done)
            }
            _ => None,
        };
        Followed { status, left_s }
    }
}

/// The background jobs as this server process sees them. Cloning it shares it.
#[derive(Clone, Debug)]
pub struct Jobs {
    db: Db,
    /// This process's name in `jobs.claimed_by`.
    claimant: Arc<str>,
    slots: Arc<Semaphore>,
    /// How many jobs this process claimed and has not finished.
    claimed: Arc<watch::Sender<usize>>,
}

impl Jobs {
    /// The jobs of `db`, of which this process runs at most `concurrency` at once (at least
    /// one).
    pub fn new(db: Db, concurrency: usize) -> Jobs {
        Jobs {
            db,
            claimant: claimant_name().into(),
            slots: Arc::new(Semaphore::new(concurrency.max(1))),
            claimed: Arc::new(watch::Sender::new(0)),
        }
    }

    /// This process's name as a claimant (host, process id, a random part).
    pub fn claimant(&self) -> &str {
        &self.claimant
    }

    /// Claims `key` and runs `job` under it unless a job of that key is queued or running on
    /// any server (and not abandoned); returns whether this call started it. A finished or
    /// failed job of the same key is replaced. Must be called inside a tokio runtime.
    /// CPU-heavy work inside `job` belongs on `tokio::task::spawn_blocking` (or rayon), not
    /// on the async task itself.
    pub async fn start<F, Fut>(&self, key: impl Into<String>, job: F) -> Result<bool>
    where
        F: FnOnce(Arc<Progress>) -> Fut + Send + 'static,
        Fut: Future<Output = Result<(), String>> + Send + 'static,
    {
        let key = key.into();
        let at = now();
        let abandoned_before = at.unix_s() - ABANDONED_AFTER_S;
        if !stored::claim(&self.db, &key, &self.claimant, at, abandoned_before).await? {
            return Ok(false);
        }
        self.claimed.send_modify(|n| *n += 1);
        let jobs = self.clone();
        tokio::spawn(async move {
            let _claimed = Claimed(jobs.claimed.clone());
            jobs.run(&key, job).await;
        });
        Ok(true)
    }

    /// Runs a claimed job to its end: waits for a slot (beating), runs it (writing progress),
    /// and writes how it ended.
    async fn run<F, Fut>(&self, key: &str, job: F)
    where
        F: FnOnce(Arc<Progress>) -> Fut + Send + 'static,
        Fut: Future<Output = Result<(), String>> + Send + 'static,
    {
        let progress = Arc::new(Progress::default());
        let slot = self.slots.clone().acquire_owned();
        let Ok(_slot) = self.reporting(key, JobState::Queued, &progress, slot).await else {
            return;
        };
        // A panicking job is reported as failed rather than left "running" until abandoned.
        let task = tokio::spawn(job(progress.clone()));
        let outcome = self
            .reporting(key, JobState::Running, &progress, task)
            .await;
        let (state, error) = match outcome {
            Ok(Ok(())) => (JobState::Finished, None),
            Ok(Err(message)) => (JobState::Failed, Some(message)),
            Err(e) => {
                tracing::error!(job = %key, error = %e, "background job panicked");
                let message = "the job stopped unexpectedly; it has been logged";
                (JobState::Failed, Some(message.to_owned()))
            }
        };
        self.write(key, state, progress.get(), error.as_deref())
            .await;
    }

    /// Awaits `work` while writing the job's row as `state`: at once, then whenever its
    /// progress changed (at most every [`PROGRESS_EVERY`]) and at least every
    /// [`HEARTBEAT_EVERY`].
    async fn reporting<T>(
        &self,
        key: &str,
        state: JobState,
        progress: &Progress,
        work: impl Future<Output = T>,
    ) -> T {
        let mut work = pin!(work);
        let mut ticks = tokio::time::interval(PROGRESS_EVERY);
        ticks.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        let mut written: Option<((u64, u64), Instant)> = None;
        loop {
            tokio::select! {
                biased;
                out = &mut work => return out,
                _ = ticks.tick() => {
                    let now_progress = progress.get();
                    let due = written.is_none_or(|(last, at)| {
                        last != now_progress || at.elapsed() >= HEARTBEAT_EVERY
                    });
                    if due {
                        self.write(key, state, now_progress, None).await;
                        written = Some((now_progress, Instant::now()));
                    }
                }
            }
        }
    }

    /// Writes the job's row; a failure is logged (the job goes on, and its row shows it
    /// abandoned if the database stays away).
    async fn write(&self, key: &str, state: JobState, progress: (u64, u64), error: Option<&str>) {
        match stored::report(&self.db, key, &self.claimant, state, progress, error, now()).await {
            Ok(true) => {}
            Ok(false) => tracing::warn!(job = %key, "job claimed by another server meanwhile"),
            Err(e) => tracing::warn!(job = %key, error = %e, "job progress not written"),
        }
    }

    /// The status of the job of `key`, if one was ever claimed.
    pub async fn status(&self, key: &str) -> Result<Option<Status>> {
        let now_s = now().unix_s();
        Ok(stored::find(&self.db, key)
            .await?
            .map(|job| Status::of(job, now_s)))
    }

    /// The status of each job of `keys` that was ever claimed, by key (one query).
    pub async fn statuses_of(&self, keys: &[String]) -> Result<HashMap<String, Status>> {
        Ok(by_key(stored::find_each(&self.db, keys).await?))
    }

    /// The status of every job whose key starts with `prefix`, by key.
    pub async fn statuses(&self, prefix: &str) -> Result<HashMap<String, Status>> {
        Ok(by_key(stored::with_prefix(&self.db, prefix).await?))
    }

    /// Each job of `keys` as a page following it shows it, in the order of `keys` (`None`
    /// for a key never claimed), in one query.
    pub async fn followed(&self, keys: &[String]) -> Result<Vec<Option<Followed>>> {
        let now_s = now().unix_s();
        let mut found: HashMap<String, StoredJob> = stored::find_each(&self.db, keys)
            .await?
            .into_iter()
            .map(|job| (job.key.clone(), job))
            .collect();
        Ok(keys
            .iter()
            .map(|key| found.remove(key).map(|job| Followed::of(job, now_s)))
            .collect())
    }

    /// Waits until every job this process claimed has ended (for a graceful shutdown).
    pub async fn wait_idle(&self) {
        let mut claimed = self.claimed.subscribe();
        // The sender lives as long as `self`, so this cannot fail.
        let _ = claimed.wait_for(|n| *n == 0).await;
    }
}

/// Stored jobs' statuses now, by key.
fn by_key(jobs: Vec<StoredJob>) -> HashMap<String, Status> {
    let now_s = now().unix_s();
    jobs.into_iter()
        .map(|job| (job.key.clone(), Status::of(job, now_s)))
        .collect()
}

/// One claimed job of this process, counted until it is dropped (at its end, panic or not).
struct Claimed(Arc<watch::Sender<usize>>);

impl Drop for Claimed {
    fn drop(&mut self) {
        self.0.send_modify(|n| *n -= 1);
    }
}

/// A name for this process among the servers of one database: the host, the process id and
/// a random part (a process id is reused after a restart, and containers share them).
fn claimant_name() -> String {
    let host = std::env::var("HOSTNAME")
        .ok()
        .or_else(|| std::fs::read_to_string("/etc/hostname").ok())
        .map(|h| h.trim().to_owned())
        .filter(|h| !h.is_empty())
        .unwrap_or_else(|| "host".to_owned());
    format!(
        "{host}/{}/{:08x}",
        std::process::id(),
        rand::random::<u32>()
    )
}
