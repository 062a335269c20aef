//! Where the web's password hashes run: a few threads of their own, one job each at a time.
//!
//! An argon2 hash takes 19 MiB and tens of milliseconds. Run on tokio's blocking pool, a storm
//! of logins hashed on as many threads as there were requests (up to 512), and each thread's
//! allocator kept its 19 MiB afterwards: 300 logins took the server from 17 MB to 8.6 GB.
//! Here at most [`super::WebConfig::hash_slots`] hashes run at once, always on the same
//! threads, so the memory they hold is bounded by the slots; a request that finds no slot
//! free within [`super::WebConfig::hash_wait`] is told to come back (503).

use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use tokio::sync::{OwnedSemaphorePermit, Semaphore};

type Job = Box<dyn FnOnce() + Send>;

/// The hashing threads and their free slots.
#[derive(Clone, Debug)]
pub(super) struct Hasher {
    jobs: SyncSender<Job>,
    slots: Arc<Semaphore>,
    wait: Duration,
}

impl Hasher {
    /// `threads` threads (at least one), a job waiting at most `wait` for one of them.
    pub(super) fn new(threads: usize, wait: Duration) -> Hasher {
        let threads = threads.max(1);
        let (jobs, queue) = sync_channel::<Job>(threads);
        let queue = Arc::new(Mutex::new(queue));
        for i in 0..threads {
            let queue = queue.clone();
            // A thread that cannot start leaves fewer; the slots still bound the work.
            let _ = std::thread::Builder::new()
                .name(format!("password-hash-{i}"))
                .spawn(move || work(&queue));
        }
        Hasher {
            jobs,
            slots: Arc::new(Semaphore::new(threads)),
            wait,
        }
    }

    /// A free hashing thread, or `None` when none came free within the wait.
    pub(super) async fn slot(&self) -> Option<Slot> {
        let slot = self.slots.clone().acquire_owned();
        let permit = tokio::time::timeout(self.wait, slot).await.ok()?.ok()?;
        Some(Slot {
            jobs: self.jobs.clone(),
            permit,
        })
    }

    /// How long a job waits for a slot.
    pub(super) fn wait(&self) -> Duration {
        self.wait
    }
}

/// A hashing thread held for one job.
pub(super) struct Slot {
    jobs: SyncSender<Job>,
    permit: OwnedSemaphorePermit,
}

impl Slot {
    /// Runs `hash` on the thread and returns what it returns (`None` if the threads are
    /// gone), freeing the slot when it is done.
    pub(super) async fn run<T: Send + 'static>(
        self,
        hash: impl FnOnce() -> T + Send + 'static,
    ) -> Option<T> {
        let (done, result) = tokio::sync::oneshot::channel();
        let permit = self.permit;
        let job: Job = Box::new(move || {
            let _ = done.send(hash());
            drop(permit);
        });
        // Never blocks: a slot is held, and the queue has a place per slot.
        self.jobs.send(job).ok()?;
        result.await.ok()
    }
}

/// A hashing thread: runs jobs until every [`Hasher`] is dropped.
fn work(queue: &Mutex<Receiver<Job>>) {
    loop {
        let job = queue.lock().unwrap_or_else(PoisonError::into_inner).recv();
        match job {
            Ok(job) => job(),
            Err(_) => return,
        }
    }
}
