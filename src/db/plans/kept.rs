//! What a plan's pages kept in memory are checked against on every look: the plan's version,
//! the farm's picking start and whether the page's jobs are finished, in one query.

use crate::db::jobs::TeamJob;
use crate::db::{Db, settings};
use crate::error::{Error, Result};
use crate::on_pool;

/// The version of plan `plan_id`, which every change of the plan or of its teams, members,
/// fields, absences and runner splits bumps (triggers of migration 0007); `None` when there
/// is no such plan, or when the plan is older than its stored fields (it shows the date's
/// yield estimates, which change without a bump) and must not be cached.
#[tracing::instrument(skip(db))]
pub async fn version(db: &Db, plan_id: i64) -> Result<Option<i64>> {
    let row: Option<(i64, bool)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT version, EXISTS (SELECT 1 FROM plan_fields WHERE plan_id = $1)
             FROM plans WHERE id = $1",
        )
        .bind(plan_id)
        .fetch_optional(pool)
        .await?
    });
    Ok(row.and_then(|(version, has_fields)| cacheable_version(version, has_fields)))
}

/// A plan's version when pages of it may be kept by it: a plan stored before its fields were
/// kept shows the date's yield estimates, which change without a bump.
pub(crate) fn cacheable_version(version: i64, has_fields: bool) -> Option<i64> {
    has_fields.then_some(version)
}

/// What a page of a plan kept in memory is checked against on every look, read in one query
/// (it runs on every request for a kept page: see `web::page_cache`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeptState {
    /// The plan's version as [`version`] reads it (`None`: its pages are not to be kept).
    pub version: Option<i64>,
    /// When the farm's picking day starts ([`settings::picking_start_s`]): a team page's clock
    /// times come from it.
    pub picking_start_s: u32,
    /// Whether every job the page shows is finished (or was never started): a queued,
    /// running or failed job's progress is not in the version, so the page is not kept then.
    pub jobs_finished: bool,
}

/// The columns a [`KeptStateRow`] query selects, for plan `p` and (`$…` binds of) the job
/// keys it names in `jobs`' condition.
macro_rules! kept_state_columns {
    ($jobs:literal) => {
        concat!(
            "p.version, EXISTS (SELECT 1 FROM plan_fields f WHERE f.plan_id = p.id) AS has_fields,
             (SELECT s.picking_start_s FROM settings s WHERE s.id = 1) AS picking_start_s,
             NOT EXISTS (SELECT 1 FROM jobs j WHERE j.state <> 'finished' AND ",
            $jobs,
            ") AS jobs_finished"
        )
    };
}
pub(crate) use kept_state_columns;

/// A [`KeptState`] as its query reads it.
#[derive(sqlx::FromRow)]
pub(crate) struct KeptStateRow {
    version: i64,
    has_fields: bool,
    picking_start_s: Option<i32>,
    jobs_finished: bool,
}

impl TryFrom<KeptStateRow> for KeptState {
    type Error = Error;

    fn try_from(row: KeptStateRow) -> Result<KeptState> {
        Ok(KeptState {
            version: cacheable_version(row.version, row.has_fields),
            picking_start_s: settings::picking_start_from(row.picking_start_s)?,
            jobs_finished: row.jobs_finished,
        })
    }
}

/// Plan `plan_id`'s [`KeptState`] for its plan page, which shows the `job`s of every team
/// (`None`: no such plan).
#[tracing::instrument(skip(db))]
pub async fn plan_kept_state(db: &Db, plan_id: i64, job: TeamJob) -> Result<Option<KeptState>> {
    let row: Option<KeptStateRow> = on_pool!(db, pool => {
        sqlx::query_as(concat!(
            "SELECT ",
            kept_state_columns!("substr(j.key, 1, length($2 || p.id || '/')) = $2 || p.id || '/'"),
            " FROM plans p WHERE p.id = $1"
        ))
        .bind(plan_id)
        .bind(job.prefix())
        .fetch_optional(pool)
        .await?
    });
    row.map(KeptState::try_from).transpose()
}

/// The [`KeptState`] of team `position`'s page of plan `plan_id`, which shows every
/// [`TeamJob`] of the team (`None`: no such plan).
#[tracing::instrument(skip(db))]
pub async fn team_kept_state(db: &Db, plan_id: i64, position: i32) -> Result<Option<KeptState>> {
    let [split, transport] = TeamJob::ALL;
    let row: Option<KeptStateRow> = on_pool!(db, pool => {
        sqlx::query_as(concat!(
            "SELECT ",
            kept_state_columns!("j.key IN ($3 || p.id || '/' || $2, $4 || p.id || '/' || $2)"),
            " FROM plans p WHERE p.id = $1"
        ))
        .bind(plan_id)
        .bind(position)
        .bind(split.prefix())
        .bind(transport.prefix())
        .fetch_optional(pool)
        .await?
    });
    row.map(KeptState::try_from).transpose()
}
