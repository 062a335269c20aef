//! How a page shows the long jobs it started (a team's runner split, every team's splits, a
//! transport comparison, the Season review, Robots for the season), and follows them in place.
//!
//! While a job runs, the page shows a box ([`Following`]): what runs, a `<progress>` bar, the
//! steps done and the time left, and a "Refresh" link. `static/job.js` follows the box's jobs
//! (its `data-jobs`) from `GET /api/v1/jobs?key=…` once a second, moves the bar and the text,
//! and when a job ends fetches the page again and merges it into the page shown, so that the
//! result appears where the person is — their scroll position and what they typed kept — and
//! is announced through the page's `aria-live` region. No page reloads itself (WCAG 2.2.1);
//! without JavaScript the link does it. The route reads the jobs' rows, so it says the same
//! on every server sharing the database.

use axum::extract::{Query, State};
use axum::http::HeaderMap;
use axum::routing::get;
use axum::{Json, Router};
use serde::Serialize;

use super::AppState;
use super::error::{ApiError, WebError};
use super::language::Asked;
use crate::db::jobs::TeamJob;
use crate::db::users::{Role, User};
use crate::i18n::Lang;
use crate::jobs::{Followed, Status};

/// The most keys one look at `/api/v1/jobs` may name: a plan's teams, with room.
const MOST_KEYS: usize = 64;
/// The longest key it takes (a review's key is the longest the pages make, some 200 bytes).
const LONGEST_KEY: usize = 1024;

/// What the page shows of its job; `R` is the kept result.
pub(super) enum Shown<R> {
    /// The result of this form, kept.
    Result(R),
    /// The job is queued or running.
    Progress(Following),
    /// The job failed, with why.
    Failed(String),
    /// Not run for this form (or its inputs changed since): the last result kept, if any.
    NotRun(Option<R>),
    /// The form was refused; nothing runs.
    Nothing,
}

impl<R> Shown<R> {
    /// The kept `result` of the form, else what the job of `key` says (followed as `what`),
    /// else `NotRun` with what `last` gives (read only then).
    pub(super) async fn of<E: From<crate::error::Error>>(
        state: &AppState,
        key: &str,
        what: &'static str,
        result: Option<R>,
        last: impl Future<Output = Result<Option<R>, E>>,
    ) -> Result<Self, E> {
        if let Some(result) = result {
            return Ok(Shown::Result(result));
        }
        let job = followed(state, key).await?;
        // The pages that follow jobs this way are the manager's, in English.
        let view = JobView::new(Lang::english(), what.to_owned(), key.to_owned(), job);
        Ok(match view {
            JobView {
                failed: Some(message),
                ..
            } => Shown::Failed(message),
            JobView {
                running: Some(following),
                ..
            } => Shown::Progress(following),
            _ => Shown::NotRun(last.await?),
        })
    }
}

/// The box of jobs a page follows while they run.
#[derive(Debug)]
pub(super) struct Following {
    /// What runs, for a person: "Replaying the season".
    pub(super) what: String,
    /// The jobs' keys as a JSON array (the box's `data-jobs`).
    pub(super) keys: String,
    /// How far they have come, 0–100; `None` while unknown (the bar is indeterminate).
    pub(super) percent: Option<u64>,
    /// Steps done and time left: "14 of 40 runs, about 30 s left".
    pub(super) text: String,
}

impl Following {
    /// The box of `keys`, whose jobs are `jobs` (in order).
    fn new(lang: Lang, what: String, keys: &[String], jobs: &[Option<Followed>]) -> Following {
        let summary = Summary::of(lang, keys, jobs);
        Following {
            what,
            keys: serde_json::to_string(keys).unwrap_or_else(|_| "[]".to_owned()),
            percent: summary.percent,
            text: summary.text,
        }
    }

    /// The box of those of `keys` whose jobs are queued or running, if any is.
    pub(super) async fn active(
        state: &AppState,
        what: &'static str,
        keys: Vec<String>,
    ) -> Result<Option<Following>, crate::error::Error> {
        let jobs = state.jobs.followed(&keys).await?;
        let (keys, jobs): (Vec<String>, Vec<Option<Followed>>) = keys
            .into_iter()
            .zip(jobs)
            .filter(|(_, job)| job.as_ref().is_some_and(|j| j.status.is_active()))
            .unzip();
        let lang = Lang::english();
        Ok((!keys.is_empty()).then(|| Following::new(lang, what.to_owned(), &keys, &jobs)))
    }
}

/// A job shown beside its result (a team's runner split, its transport comparison): followed
/// while it runs, or why its last run failed.
pub(super) struct JobView {
    /// The job is queued or running.
    pub(super) running: Option<Following>,
    /// The last run failed with this.
    pub(super) failed: Option<String>,
}

impl JobView {
    /// The view of the job of `key` (`job` as read by [`followed`]), followed as `what`.
    pub(super) fn new(lang: Lang, what: String, key: String, job: Option<Followed>) -> JobView {
        match job.as_ref().map(|j| &j.status) {
            Some(Status::Failed { message }) => JobView {
                running: None,
                failed: Some(message.clone()),
            },
            Some(status) if status.is_active() => JobView {
                running: Some(Following::new(lang, what, &[key], &[job])),
                failed: None,
            },
            _ => JobView {
                running: None,
                failed: None,
            },
        }
    }
}

/// The job of `key`, if it was ever claimed, as a page following it shows it.
pub(super) async fn followed(
    state: &AppState,
    key: &str,
) -> Result<Option<Followed>, crate::error::Error> {
    Ok(state
        .jobs
        .followed(&[key.to_owned()])
        .await?
        .pop()
        .flatten())
}

/// What a box's jobs add up to.
#[derive(Debug, PartialEq, Serialize)]
struct Summary {
    /// Whether any is still queued or running.
    active: bool,
    percent: Option<u64>,
    text: String,
}

impl Summary {
    /// The summary of the jobs of `keys` (`jobs` in the same order; `None` never claimed),
    /// in `lang`.
    fn of(lang: Lang, keys: &[String], jobs: &[Option<Followed>]) -> Summary {
        let active = jobs.iter().flatten().any(|job| job.status.is_active());
        if let [job] = jobs {
            let unit = unit(&keys[0]);
            let percent = match job.as_ref().map(|j| &j.status) {
                Some(Status::Running { total, .. }) if *total > 0 => {
                    job.as_ref().map(|j| j.status.percent())
                }
                Some(Status::Finished | Status::Failed { .. }) => Some(100),
                _ => None,
            };
            return Summary {
                active,
                percent,
                text: one_text(lang, job.as_ref(), unit),
            };
        }
        let ended = jobs
            .iter()
            .flatten()
            .filter(|job| !job.status.is_active())
            .count();
        let waiting = jobs
            .iter()
            .flatten()
            .filter(|job| job.status == Status::Queued)
            .count();
        // Each job counts for an equal share of the bar, a running one for its steps done.
        let shares: f64 = jobs
            .iter()
            .flatten()
            .map(|job| match job.status {
                Status::Running { done, total } if total > 0 => done as f64 / total as f64,
                Status::Finished | Status::Failed { .. } => 1.0,
                _ => 0.0,
            })
            .sum();
        let finished = lang.msg("jobs-finished").arg("ended", ended);
        let mut text = finished.arg("count", jobs.len()).to_string();
        let running = keys.iter().zip(jobs).find_map(|(key, job)| {
            job.as_ref()
                .filter(|j| matches!(j.status, Status::Running { .. }))
                .map(|j| one_text(lang, Some(j), unit(key)))
        });
        if let Some(running) = running {
            text.push_str("; ");
            text.push_str(&lang.t1("jobs-now", "running", running));
        }
        if waiting > 0 {
            text.push_str("; ");
            text.push_str(&lang.t1("jobs-waiting", "count", waiting));
        }
        Summary {
            active,
            percent: (!jobs.is_empty()).then(|| (shares * 100.0 / jobs.len() as f64) as u64),
            text,
        }
    }
}

/// What one job's steps are called, by its key's kind (the `job-steps` message's `unit`).
fn unit(key: &str) -> &'static str {
    if key.starts_with("fleet/") {
        "team-day"
    } else if key.starts_with("review/") {
        "steps"
    } else {
        "runs"
    }
}

/// One job's progress in words.
fn one_text(lang: Lang, job: Option<&Followed>, unit: &str) -> String {
    let Some(job) = job else {
        return lang.t("job-not-started");
    };
    match &job.status {
        Status::Queued => lang.t("job-waiting"),
        Status::Running { total: 0, .. } => lang.t("job-starting"),
        Status::Running { done, total } => {
            let steps = lang
                .msg("job-steps")
                .arg("done", *done)
                .arg("total", *total);
            let steps = steps.arg("unit", unit).to_string();
            match job.left_s {
                Some(left_s) => {
                    let left = lang.msg("job-left").arg("steps", steps);
                    left.arg("left", left_text(lang, left_s)).to_string()
                }
                None => steps,
            }
        }
        Status::Finished => lang.t("job-finished"),
        Status::Failed { message } => lang.t1("job-failed", "why", message),
    }
}

/// A time left as a person says it: "about 25 s", "about 3 min", "about 1 h 10 min"
/// (rounded up, to 5 s under a minute).
fn left_text(lang: Lang, left_s: u64) -> String {
    if left_s < 60 {
        lang.t1("left-seconds", "count", (left_s.div_ceil(5) * 5).max(5))
    } else if left_s < 3600 {
        lang.t1("left-minutes", "count", left_s.div_ceil(60))
    } else {
        let minutes = left_s.div_ceil(60);
        let left = lang.msg("left-hours").arg("hours", minutes / 60);
        left.arg("minutes", minutes % 60).to_string()
    }
}

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/api/v1/jobs", get(api_jobs))
}

/// `GET /api/v1/jobs`'s answer.
#[derive(Serialize)]
struct JobsJson {
    #[serde(flatten)]
    summary: Summary,
    jobs: Vec<JobJson>,
}

/// One job: its key, and its state, steps and time left (only the key when never claimed).
#[derive(Serialize)]
struct JobJson {
    key: String,
    #[serde(flatten)]
    job: Option<Followed>,
}

/// `GET /api/v1/jobs?key=K&key=…`: the jobs of the keys, and what they add up to. A manager
/// may follow any job; a team leader only their own team's (its split and transport), by
/// session, as their page does.
async fn api_jobs(
    State(state): State<AppState>,
    headers: HeaderMap,
    asked: Asked,
    Query(pairs): Query<Vec<(String, String)>>,
) -> Result<Json<JobsJson>, ApiError> {
    let user = super::auth::session_user(&headers, &state)
        .await?
        .ok_or(WebError::Unauthorized)?;
    let mut keys: Vec<String> = Vec::new();
    for (name, key) in pairs {
        if name != "key" {
            return Err(crate::error::Error::Invalid(format!(
                "unknown parameter {name:?}; use key="
            ))
            .into());
        }
        if key.len() > LONGEST_KEY {
            return Err(crate::error::Error::Invalid(format!(
                "a job key is at most {LONGEST_KEY} bytes"
            ))
            .into());
        }
        if !keys.contains(&key) {
            keys.push(key);
        }
    }
    if keys.is_empty() || keys.len() > MOST_KEYS {
        return Err(
            crate::error::Error::Invalid(format!("name 1 to {MOST_KEYS} jobs, as key=…")).into(),
        );
    }
    for key in &keys {
        may_follow(&state, &user, key).await?;
    }
    let jobs = state.jobs.followed(&keys).await?;
    Ok(Json(JobsJson {
        summary: Summary::of(asked.lang(Some(&user)), &keys, &jobs),
        jobs: keys
            .into_iter()
            .zip(jobs)
            .map(|(key, job)| JobJson { key, job })
            .collect(),
    }))
}

/// Whether `user` may follow the job of `key`: a manager any; a team leader their own
/// team's, on its published plan.
async fn may_follow(state: &AppState, user: &User, key: &str) -> Result<(), WebError> {
    if user.role == Role::Manager {
        return Ok(());
    }
    let team = TeamJob::ALL.iter().find_map(|kind| {
        let (plan, position) = key.strip_prefix(kind.prefix())?.split_once('/')?;
        Some((plan.parse::<i64>().ok()?, position.parse::<i32>().ok()?))
    });
    match team {
        Some((plan_id, position)) => {
            let (status, leader) = crate::db::teams::team_leader_of(&state.db, plan_id, position)
                .await?
                .ok_or(WebError::NotFound)?;
            super::auth::may_see_team(user, status, &leader)
        }
        None => Err(WebError::Forbidden(
            "This is for managers; team leaders see their own team's plan.",
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn running(done: u64, total: u64, left_s: Option<u64>) -> Option<Followed> {
        Some(Followed {
            status: Status::Running { done, total },
            left_s,
        })
    }

    fn keys(n: usize) -> Vec<String> {
        (0..n).map(|i| format!("runners/1/{i}")).collect()
    }

    #[test]
    fn one_job_says_its_steps_and_time_left() {
        let summary = Summary::of(
            Lang::english(),
            &["review/x".to_owned()],
            &[running(14, 40, Some(31))],
        );
        assert_eq!(summary.text, "14 of 40 steps, about 35 s left");
        assert_eq!(summary.percent, Some(35));
        assert!(summary.active);
        let starting = Summary::of(Lang::english(), &keys(1), &[running(0, 0, None)]);
        assert_eq!(
            (starting.text.as_str(), starting.percent),
            ("starting", None)
        );
        let queued = Summary::of(
            Lang::english(),
            &keys(1),
            &[Some(Followed {
                status: Status::Queued,
                left_s: None,
            })],
        );
        assert_eq!(queued.text, "waiting for its turn");
        let done = Summary::of(
            Lang::english(),
            &keys(1),
            &[Some(Followed {
                status: Status::Finished,
                left_s: None,
            })],
        );
        assert!(!done.active);
        assert_eq!(done.percent, Some(100));
    }

    #[test]
    fn several_jobs_count_each_as_an_equal_share() {
        let finished = Some(Followed {
            status: Status::Finished,
            left_s: None,
        });
        let queued = Some(Followed {
            status: Status::Queued,
            left_s: None,
        });
        let summary = Summary::of(
            Lang::english(),
            &keys(4),
            &[finished, running(5, 10, Some(125)), queued.clone(), queued],
        );
        assert_eq!(
            summary.text,
            "1 of 4 finished; now 5 of 10 runs, about 3 min left; 2 waiting"
        );
        // (1 + 0.5 + 0 + 0) / 4.
        assert_eq!(summary.percent, Some(37));
        assert!(summary.active);
    }

    #[test]
    fn time_left_reads_as_a_person_says_it() {
        assert_eq!(left_text(Lang::english(), 0), "about 5 s");
        assert_eq!(left_text(Lang::english(), 59), "about 60 s");
        assert_eq!(left_text(Lang::english(), 60), "about 1 min");
        assert_eq!(left_text(Lang::english(), 61), "about 2 min");
        assert_eq!(left_text(Lang::english(), 4_000), "about 1 h 7 min");
    }
}
