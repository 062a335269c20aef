//! What a page of one long job shows under its form (the Season review, Robots for the
//! season): the kept result, the job's progress or failure, else the last result kept.

use crate::jobs::Status;

/// What the page shows of its job; `R` is the kept result.
pub(super) enum Shown<R> {
    /// The result of this form, kept.
    Result(R),
    /// The job is queued (`total` 0) or running.
    Progress { percent: u64, done: u64, total: u64 },
    /// The job failed, with why.
    Failed(String),
    /// Not run for this form (or its inputs changed since): the last result kept, if any.
    NotRun(Option<R>),
    /// The form was refused; nothing runs.
    Nothing,
}

impl<R> Shown<R> {
    /// The kept `result` of the form, else what its job's `status` says, else `NotRun`
    /// with what `last` gives (read only then).
    pub(super) async fn of<E>(
        result: Option<R>,
        status: Option<Status>,
        last: impl Future<Output = Result<Option<R>, E>>,
    ) -> Result<Self, E> {
        Ok(match (result, status) {
            (Some(result), _) => Shown::Result(result),
            (None, Some(Status::Failed { message })) => Shown::Failed(message),
            (None, Some(Status::Running { done, total })) => Shown::Progress {
                percent: Status::Running { done, total }.percent(),
                done,
                total,
            },
            (None, Some(Status::Queued)) => Shown::Progress {
                percent: 0,
                done: 0,
                total: 0,
            },
            (None, _) => Shown::NotRun(last.await?),
        })
    }

    /// Whether the page reloads itself (the job is under way).
    pub(super) fn running(&self) -> bool {
        matches!(self, Shown::Progress { .. })
    }
}
