//! Long work run in the background with visible progress: simulations, season replays.
//!
//! A [`Jobs`] registry runs each job as a tokio task, at most `concurrency` at a time (the
//! rest wait their turn), keyed by a string such as `"runners/12/3"` so that starting a job
//! that is already queued or running is a no-op. A job reports progress through its
//! [`Progress`] and keeps its result wherever it likes (usually the database); the registry
//! keeps only its [`Status`], so a page can show "3 of 14" and then the result. The web layer
//! polls [`Jobs::status`]; [`Jobs::wait_idle`] lets a graceful shutdown finish the work.

use std::collections::HashMap;
use std::future::Future;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use serde::Serialize;
use tokio::sync::Semaphore;
use tokio::task::JoinSet;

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
}

#[derive(Debug)]
enum Entry {
    Queued,
    Running(Arc<Progress>),
    Finished,
    Failed(String),
}

/// The registry of background jobs. Cloning it shares the registry.
#[derive(Clone, Debug)]
pub struct Jobs {
    entries: Arc<Mutex<HashMap<String, Entry>>>,
    slots: Arc<Semaphore>,
    tasks: Arc<tokio::sync::Mutex<JoinSet<()>>>,
}

impl Jobs {
    /// A registry that runs at most `concurrency` jobs at once (at least one).
    pub fn new(concurrency: usize) -> Jobs {
        Jobs {
            entries: Arc::default(),
            slots: Arc::new(Semaphore::new(concurrency.max(1))),
            tasks: Arc::default(),
        }
    }

    /// Starts `job` under `key` unless a job of that key is queued or running; returns whether
    /// it was started. A finished or failed job of the same key is replaced. Must be called
    /// inside a tokio runtime. CPU-heavy work inside `job` belongs on
    /// `tokio::task::spawn_blocking` (or rayon), not on the async task itself.
    pub fn start<F, Fut>(&self, key: impl Into<String>, job: F) -> bool
    where
        F: FnOnce(Arc<Progress>) -> Fut + Send + 'static,
        Fut: Future<Output = Result<(), String>> + Send + 'static,
    {
        let key = key.into();
        let progress = Arc::new(Progress::default());
        {
            let mut entries = self.lock();
            if matches!(entries.get(&key), Some(Entry::Queued | Entry::Running(_))) {
                return false;
            }
            entries.insert(key.clone(), Entry::Queued);
        }
        let jobs = self.clone();
        let task = async move {
            let Ok(_slot) = jobs.slots.clone().acquire_owned().await else {
                return;
            };
            jobs.set(&key, Entry::Running(progress.clone()));
            // A panicking job is reported as failed rather than left "running" for ever.
            let outcome = tokio::spawn(job(progress)).await;
            let entry = match outcome {
                Ok(Ok(())) => Entry::Finished,
                Ok(Err(message)) => Entry::Failed(message),
                Err(e) => {
                    tracing::error!(job = %key, error = %e, "background job panicked");
                    Entry::Failed("the job stopped unexpectedly; it has been logged".into())
                }
            };
            jobs.set(&key, entry);
        };
        let tasks = self.tasks.clone();
        tokio::spawn(async move {
            let mut tasks = tasks.lock().await;
            // Reap finished tasks so that the set does not grow for ever.
            while tasks.try_join_next().is_some() {}
            tasks.spawn(task);
        });
        true
    }

    /// The status of the job of `key`, if one was started since the server started.
    pub fn status(&self, key: &str) -> Option<Status> {
        self.lock().get(key).map(|entry| match entry {
            Entry::Queued => Status::Queued,
            Entry::Running(progress) => {
                let (done, total) = progress.get();
                Status::Running { done, total }
            }
            Entry::Finished => Status::Finished,
            Entry::Failed(message) => Status::Failed {
                message: message.clone(),
            },
        })
    }

    /// Whether a job whose key starts with `prefix` is queued, running or has failed: a page
    /// that shows those jobs cannot be kept, for their state lives here, not in the database.
    pub fn any_unfinished(&self, prefix: &str) -> bool {
        self.lock()
            .iter()
            .any(|(key, entry)| key.starts_with(prefix) && !matches!(entry, Entry::Finished))
    }

    /// Waits until every job started so far has finished (for a graceful shutdown).
    pub async fn wait_idle(&self) {
        loop {
            let mut tasks = self.tasks.lock().await;
            if tasks.join_next().await.is_none() {
                drop(tasks);
                // A start() may still be handing its task over; give it a moment.
                tokio::task::yield_now().await;
                if self.tasks.lock().await.is_empty() && !self.any_active() {
                    return;
                }
            }
        }
    }

    fn any_active(&self) -> bool {
        self.lock()
            .values()
            .any(|entry| matches!(entry, Entry::Queued | Entry::Running(_)))
    }

    fn set(&self, key: &str, entry: Entry) {
        self.lock().insert(key.to_owned(), entry);
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<String, Entry>> {
        self.entries.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_job_reports_progress_then_finishes() {
        let jobs = Jobs::new(1);
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        assert!(jobs.start("a", |progress| async move {
            progress.set_total(4);
            progress.step();
            wait.await.ok();
            Ok(())
        }));
        let mut status = jobs.status("a");
        while status == Some(Status::Queued)
            || status == Some(Status::Running { done: 0, total: 0 })
        {
            tokio::task::yield_now().await;
            status = jobs.status("a");
        }
        assert_eq!(status, Some(Status::Running { done: 1, total: 4 }));
        assert_eq!(status.unwrap().percent(), 25);
        assert!(jobs.any_unfinished("a") && !jobs.any_unfinished("b"));
        go.send(()).unwrap();
        jobs.wait_idle().await;
        assert_eq!(jobs.status("a"), Some(Status::Finished));
        assert!(!jobs.any_unfinished("a"));
    }

    #[tokio::test]
    async fn starting_a_running_key_again_does_nothing() {
        let jobs = Jobs::new(2);
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        assert!(jobs.start("same", |_| async move {
            wait.await.ok();
            Ok(())
        }));
        assert!(!jobs.start("same", |_| async { Err("must not run".into()) }));
        go.send(()).unwrap();
        jobs.wait_idle().await;
        assert_eq!(jobs.status("same"), Some(Status::Finished));
        assert!(jobs.start("same", |_| async { Err("bad seed".into()) }));
        jobs.wait_idle().await;
        assert_eq!(
            jobs.status("same"),
            Some(Status::Failed {
                message: "bad seed".into()
            })
        );
        assert!(jobs.any_unfinished("sa"), "a failed job is shown, not kept");
    }

    #[tokio::test]
    async fn jobs_beyond_the_concurrency_wait_their_turn() {
        let jobs = Jobs::new(1);
        let (go, wait) = tokio::sync::oneshot::channel::<()>();
        jobs.start("first", |_| async move {
            wait.await.ok();
            Ok(())
        });
        jobs.start("second", |_| async { Ok(()) });
        while jobs.status("first") == Some(Status::Queued) {
            tokio::task::yield_now().await;
        }
        for _ in 0..100 {
            tokio::task::yield_now().await;
        }
        assert_eq!(jobs.status("second"), Some(Status::Queued));
        go.send(()).unwrap();
        jobs.wait_idle().await;
        assert_eq!(jobs.status("second"), Some(Status::Finished));
    }

    #[tokio::test]
    async fn a_panicking_job_is_reported_as_failed() {
        let jobs = Jobs::new(1);
        jobs.start("boom", |_| async { panic!("a bug") });
        jobs.wait_idle().await;
        assert!(matches!(jobs.status("boom"), Some(Status::Failed { .. })));
        assert_eq!(jobs.status("never"), None);
    }
}
