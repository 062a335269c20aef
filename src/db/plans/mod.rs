//! Stored plans: a day's teams by one method, a draft until a manager publishes it. A plan
//! keeps what it was planned from (the fields with their yields and team leaders, the
//! absences), every method's metrics on the same input, and the metrics before its last
//! hand move; publishing it supersedes the date's earlier published plan. What the pages kept
//! in memory are checked against is in `kept`; a planned team as the simulator reads it in
//! `simulated`.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use importers::Fruit;
use serde::{Deserialize, Serialize};
use sqlx::QueryBuilder;

use crate::db::audit::{self, Action, NewEvent};
use crate::db::{Db, join_list, split_list};
use crate::error::{Error, Result};
use crate::planning::{
    FieldWork, Method, Metrics, Plan, PlannedTeam, PlannedWorker, SearchOutcome,
};
use crate::{on_pool, on_tx};

mod kept;
mod simulated;

pub use kept::{KeptState, plan_kept_state, team_kept_state, version};
pub(crate) use kept::{KeptStateRow, kept_state_columns};
pub use simulated::{planned_team_at, planned_team_field};

/// Where a stored plan stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PlanStatus {
    /// Being prepared: a manager may move workers; one per date.
    Draft,
    /// The date's plan, read-only; team leaders see it. One per date.
    Published,
    /// Was published, until a later plan of its date was published. Read-only.
    Superseded,
}

impl PlanStatus {
    /// The name stored and shown.
    pub fn as_str(self) -> &'static str {
        match self {
            PlanStatus::Draft => "draft",
            PlanStatus::Published => "published",
            PlanStatus::Superseded => "superseded",
        }
    }

    /// The status stored as `text`; an unknown one is [`Error::Corrupt`].
    pub(crate) fn parse(text: &str) -> Result<PlanStatus> {
        match text {
            "draft" => Ok(PlanStatus::Draft),
            "published" => Ok(PlanStatus::Published),
            "superseded" => Ok(PlanStatus::Superseded),
            other => Err(Error::Corrupt(format!("unknown plan status {other:?}"))),
        }
    }
}

impl std::fmt::Display for PlanStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One method's metrics on a plan's input, for the side-by-side comparison.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct MethodMetrics {
    /// The allocation method.
    pub method: Method,
    /// Its metrics on the same fields, yields and workers.
    pub metrics: Metrics,
    /// What `opt`'s search did (absent for the other methods and in plans stored before).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchOutcome>,
}

/// What a draft was planned from, beyond its teams (which carry the fields, their edited
/// yields and team leaders).
#[derive(Clone, Copy, Debug, Default)]
pub struct PlanBasis<'a> {
    /// The workers on the week's list marked absent for the date.
    pub absent: &'a [String],
    /// Every method's metrics on the same input.
    pub comparison: &'a [MethodMetrics],
}

/// A stored plan, as it was stored: nothing is recomputed when it is read. Its JSON is
/// `harvest plan --json`'s: `plan_id`, `status`, the plan's fields, then what it came from.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StoredPlan {
    /// Its id.
    #[serde(rename = "plan_id")]
    pub id: i64,
    /// Draft, published or superseded.
    pub status: PlanStatus,
    /// When it was generated (RFC 3339, UTC).
    pub created_at: String,
    /// When it was published (RFC 3339, UTC).
    pub published_at: Option<String>,
    /// The teams, with their fields (edited yields), members and ept, and the metrics.
    #[serde(flatten)]
    pub plan: Plan,
    /// Every method's metrics on the same input (empty for plans stored before they were kept).
    pub comparison: Vec<MethodMetrics>,
    /// The metrics before the last hand move.
    pub previous_metrics: Option<Metrics>,
    /// What the last hand move was, e.g. `W017 to Ivana Horvat`.
    pub last_move: Option<String>,
    /// The workers marked absent.
    pub absent: Vec<String>,
}

/// A plan in a list.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanListing {
    /// Its id.
    pub id: i64,
    /// The picking date.
    pub date: NaiveDate,
    /// The method it was generated with.
    pub method: Method,
    /// Draft, published or superseded.
    pub status: PlanStatus,
    /// When it was generated (RFC 3339, UTC).
    pub created_at: String,
    /// When it was published.
    pub published_at: Option<String>,
    /// Its execution time, in seconds.
    pub execution_time_s: f64,
    /// Whether a manager moved workers by hand after it was generated.
    pub edited: bool,
}

/// What publishing a plan did.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Publication {
    /// The plan, now the date's published plan.
    pub plan_id: i64,
    /// The date's plan published before, now superseded.
    pub superseded: Option<i64>,
    /// Whether it was published already (nothing changed).
    pub already: bool,
}

fn json_text<T: Serialize + ?Sized>(value: &T) -> Result<String> {
    serde_json::to_string(value).map_err(|e| Error::Corrupt(e.to_string()))
}

fn from_json<T: for<'de> Deserialize<'de>>(text: &str) -> Result<T> {
    serde_json::from_str(text).map_err(|e| Error::Corrupt(format!("a stored plan's JSON: {e}")))
}

/// Inserts a plan's teams and members (and, with `fields`, its fields) on `$conn`.
macro_rules! insert_teams {
    ($conn:expr, $plan_id:expr, $plan:expr, fields: $fields:expr) => {
        for (position, team) in $plan.teams.iter().enumerate() {
            let field_ids: Vec<&str> = team.fields.iter().map(|f| f.field_id.as_str()).collect();
            sqlx::query(
                "INSERT INTO plan_teams (plan_id, position, team_leader, fields, ept_s)
                 VALUES ($1, $2, $3, $4, $5)",
            )
            .bind($plan_id)
            .bind(position as i32)
            .bind(&team.team_leader)
            .bind(join_list(&field_ids))
            .bind(team.ept_s)
            .execute(&mut *$conn)
            .await?;
            if $fields {
                for field in &team.fields {
                    sqlx::query(
                        "INSERT INTO plan_fields (plan_id, field_id, fruit, team_leader, estimated_yield_g)
                         VALUES ($1, $2, $3, $4, $5)",
                    )
                    .bind($plan_id)
                    .bind(&field.field_id)
                    .bind(field.fruit.as_str())
                    .bind(&team.team_leader)
                    .bind(field.estimated_yield_g as i64)
                    .execute(&mut *$conn)
                    .await?;
                }
            }
            // 6 values a row: 1,000 rows stay inside both backends' parameter limits.
            for chunk in team.workers.chunks(1000) {
                let mut insert = QueryBuilder::new(
                    "INSERT INTO plan_members (plan_id, team_position, worker_id, fruit_level, speed_g_per_s) ",
                );
                insert.push_values(chunk, |mut row, worker| {
                    row.push_bind($plan_id)
                        .push_bind(position as i32)
                        .push_bind(&worker.worker_id)
                        .push_bind(i32::from(worker.fruit_level))
                        .push_bind(worker.speed_g_per_s);
                });
                insert.build().execute(&mut *$conn).await?;
            }
        }
    };
}

/// Stores `plan` as the draft of its date, replacing an earlier draft of that date (a
/// published plan stays), with what it was planned from, recording that `actor` planned it.
/// Returns the new plan's id.
#[tracing::instrument(skip(db, plan, basis), fields(date = %plan.date, method = %plan.method))]
pub async fn store_draft(db: &Db, plan: &Plan, basis: PlanBasis<'_>, actor: &str) -> Result<i64> {
    let metrics = json_text(&plan.metrics)?;
    let comparison = json_text(basis.comparison)?;
    let created_at = super::now().text();
    let mut tx = db.begin().await?;
    let plan_id: i64 = on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM plans WHERE date = $1 AND status = 'draft'")
            .bind(plan.date)
            .execute(&mut *conn)
            .await?;
        let plan_id: i64 = sqlx::query_scalar(
            "INSERT INTO plans (date, method, status, created_at, metrics, comparison)
             VALUES ($1, $2, 'draft', $3, $4, $5) RETURNING id",
        )
        .bind(plan.date)
        .bind(plan.method.as_str())
        .bind(&created_at)
        .bind(&metrics)
        .bind(&comparison)
        .fetch_one(&mut *conn)
        .await?;
        insert_teams!(conn, plan_id, plan, fields: true);
        for worker in basis.absent {
            sqlx::query("INSERT INTO plan_absences (plan_id, worker_id) VALUES ($1, $2)")
                .bind(plan_id)
                .bind(worker)
                .execute(&mut *conn)
                .await?;
        }
        plan_id
    });
    let workers: usize = plan.teams.iter().map(|team| team.workers.len()).sum();
    let event = NewEvent {
        login: actor,
        action: Action::Plan,
        subject: audit::plan_subject(plan_id),
        detail: format!(
            "planned {} with {}: {} teams, {workers} workers, {} absent",
            plan.date,
            plan.method,
            plan.teams.len(),
            basis.absent.len()
        ),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(plan_id)
}

/// Replaces the teams of draft `plan_id` with `plan` (the same fields, workers moved by hand,
/// rescored), keeping `previous` as the metrics before the move and `last_move` as what it
/// was, recorded as done by `actor`. Returns false, changing nothing, when the plan is not a
/// draft (or does not exist).
#[tracing::instrument(skip(db, plan, previous))]
pub async fn replace_draft_teams(
    db: &Db,
    plan_id: i64,
    plan: &Plan,
    previous: &Metrics,
    last_move: &str,
    actor: &str,
) -> Result<bool> {
    let metrics = json_text(&plan.metrics)?;
    let previous = json_text(previous)?;
    let mut tx = db.begin().await?;
    let updated = on_tx!(&mut tx, conn => {
        let updated = sqlx::query(
            "UPDATE plans SET metrics = $2, previous_metrics = $3, last_move = $4
             WHERE id = $1 AND status = 'draft'",
        )
        .bind(plan_id)
        .bind(&metrics)
        .bind(&previous)
        .bind(last_move)
        .execute(&mut *conn)
        .await?
        .rows_affected();
        if updated == 1 {
            sqlx::query("DELETE FROM plan_members WHERE plan_id = $1")
                .bind(plan_id)
                .execute(&mut *conn)
                .await?;
            sqlx::query("DELETE FROM plan_teams WHERE plan_id = $1")
                .bind(plan_id)
                .execute(&mut *conn)
                .await?;
            insert_teams!(conn, plan_id, plan, fields: false);
        }
        updated == 1
    });
    if updated {
        let event = NewEvent {
            login: actor,
            action: Action::Move,
            subject: audit::plan_subject(plan_id),
            detail: format!("moved {last_move}"),
        };
        audit::record_in(&mut tx, &event).await?;
        tx.commit().await?;
    } else {
        tx.rollback().await?;
    }
    Ok(updated)
}

/// Makes `plan_id` its date's published plan; the date's plan published before becomes
/// superseded. A published plan stays as it is; a superseded one cannot be published again
/// (generate a new draft instead). `None` when there is no such plan. Recorded as done by
/// `actor` (unless it was published already).
#[tracing::instrument(skip(db))]
pub async fn publish(db: &Db, plan_id: i64, actor: &str) -> Result<Option<Publication>> {
    let published_at = super::now().text();
    let mut tx = db.begin().await?;
    let outcome = on_tx!(&mut tx, conn => {
        let found: Option<(NaiveDate, String)> =
            sqlx::query_as("SELECT date, status FROM plans WHERE id = $1")
                .bind(plan_id)
                .fetch_optional(&mut *conn)
                .await?;
        match found {
            None => None,
            Some((date, status)) => match PlanStatus::parse(&status)? {
                PlanStatus::Published => Some((date, Publication { plan_id, superseded: None, already: true })),
                PlanStatus::Superseded => {
                    return Err(Error::Conflict(format!(
                        "plan #{plan_id} was superseded by a later plan of {date} and stays read-only; \
                         generate a new draft to change the day"
                    )));
                }
                PlanStatus::Draft => {
                    let superseded: Option<i64> = sqlx::query_scalar(
                        "UPDATE plans SET status = 'superseded'
                         WHERE date = $1 AND status = 'published' RETURNING id",
                    )
                    .bind(date)
                    .fetch_optional(&mut *conn)
                    .await?;
                    sqlx::query("UPDATE plans SET status = 'published', published_at = $2 WHERE id = $1")
                        .bind(plan_id)
                        .bind(&published_at)
                        .execute(&mut *conn)
                        .await?;
                    Some((date, Publication { plan_id, superseded, already: false }))
                }
            },
        }
    });
    let outcome = match outcome {
        Some((_, publication)) if publication.already => Some(publication),
        Some((date, publication)) => {
            let superseded = publication
                .superseded
                .map_or_else(String::new, |old| format!("; plan #{old} superseded"));
            let event = NewEvent {
                login: actor,
                action: Action::Publish,
                subject: audit::plan_subject(plan_id),
                detail: format!("published plan #{plan_id} of {date}{superseded}"),
            };
            audit::record_in(&mut tx, &event).await?;
            Some(publication)
        }
        None => None,
    };
    tx.commit().await?;
    Ok(outcome)
}

/// A worker a re-plan of the rest of a day moved, kept with the version it published: they
/// count for `team_leader`'s team until they scan a tray after `at_s` (`crate::today`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct PlanMove {
    /// The worker.
    pub worker_id: String,
    /// The team leader they were sent to.
    pub team_leader: String,
    /// The moment of the day the re-plan was read at, seconds after midnight.
    pub at_s: u32,
}

/// The moves in effect with plan `plan_id` (a re-plan's version), by worker.
#[tracing::instrument(skip(db))]
pub async fn moves_of(db: &Db, plan_id: i64) -> Result<Vec<PlanMove>> {
    let rows: Vec<(String, String, i32)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT worker_id, team_leader, at_s FROM plan_moves WHERE plan_id = $1 ORDER BY worker_id",
        )
        .bind(plan_id)
        .fetch_all(pool)
        .await?
    });
    rows.into_iter()
        .map(|(worker_id, team_leader, at_s)| {
            Ok(PlanMove {
                worker_id,
                team_leader,
                at_s: u32::try_from(at_s)
                    .map_err(|_| Error::Corrupt(format!("a plan move at {at_s} s")))?,
            })
        })
        .collect()
}

/// Publishes `plan` as a new version of its date in place of `published`, which becomes
/// superseded (kept, as every earlier publication is), with `published`'s basis (absences
/// and comparison) and `moves` in effect (the re-plan's, and the earlier ones it carries);
/// the audit trail records `detail` as a re-plan by `actor`. All of it or
/// nothing: [`Error::Conflict`] when `published_id` is no longer the date's published plan.
/// Returns the new plan's id. The date's draft, if any, stays.
#[tracing::instrument(skip(db, plan, published), fields(date = %plan.date))]
pub async fn publish_replan(
    db: &Db,
    published: &StoredPlan,
    plan: &Plan,
    moves: &[PlanMove],
    detail: &str,
    actor: &str,
) -> Result<i64> {
    let metrics = json_text(&plan.metrics)?;
    let comparison = json_text(&published.comparison)?;
    let previous = json_text(&published.plan.metrics)?;
    let now = super::now().text();
    let old = published.id;
    let mut tx = db.begin().await?;
    let plan_id: i64 = on_tx!(&mut tx, conn => {
        let superseded = sqlx::query(
            "UPDATE plans SET status = 'superseded' WHERE id = $1 AND status = 'published'",
        )
        .bind(old)
        .execute(&mut *conn)
        .await?
        .rows_affected();
        if superseded != 1 {
            return Err(Error::Conflict(format!(
                "plan #{old} of {} is no longer the published plan: open the day again",
                plan.date
            )));
        }
        let plan_id: i64 = sqlx::query_scalar(
            "INSERT INTO plans (date, method, status, created_at, published_at, metrics, comparison,
                                previous_metrics, last_move)
             VALUES ($1, $2, 'published', $3, $3, $4, $5, $6, $7) RETURNING id",
        )
        .bind(plan.date)
        .bind(plan.method.as_str())
        .bind(&now)
        .bind(&metrics)
        .bind(&comparison)
        .bind(&previous)
        .bind(detail)
        .fetch_one(&mut *conn)
        .await?;
        insert_teams!(conn, plan_id, plan, fields: true);
        for worker in &published.absent {
            sqlx::query("INSERT INTO plan_absences (plan_id, worker_id) VALUES ($1, $2)")
                .bind(plan_id)
                .bind(worker)
                .execute(&mut *conn)
                .await?;
        }
        for moved in moves {
            sqlx::query(
                "INSERT INTO plan_moves (plan_id, worker_id, team_leader, at_s) VALUES ($1, $2, $3, $4)",
            )
            .bind(plan_id)
            .bind(&moved.worker_id)
            .bind(&moved.team_leader)
            .bind(moved.at_s as i32)
            .execute(&mut *conn)
            .await?;
        }
        plan_id
    });
    let event = NewEvent {
        login: actor,
        action: Action::Replan,
        subject: audit::plan_subject(plan_id),
        detail: format!(
            "re-planned {} (plan #{old} superseded): {detail}",
            plan.date
        ),
    };
    audit::record_in(&mut tx, &event).await?;
    tx.commit().await?;
    Ok(plan_id)
}

/// The id of `date`'s draft, if it has one.
#[tracing::instrument(skip(db))]
pub async fn draft_of(db: &Db, date: NaiveDate) -> Result<Option<i64>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar("SELECT id FROM plans WHERE date = $1 AND status = 'draft'")
            .bind(date)
            .fetch_optional(pool)
            .await?
    }))
}

/// The plans of `date` (every date when `None`), newest first, at most `limit`.
#[tracing::instrument(skip(db))]
pub async fn list(db: &Db, date: Option<NaiveDate>, limit: i64) -> Result<Vec<PlanListing>> {
    let rows: Vec<PlanRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT id, date, method, status, created_at, published_at, metrics, comparison,
                    previous_metrics, last_move
             FROM plans WHERE ($1 IS NULL OR date = $1) ORDER BY date DESC, id DESC LIMIT $2",
        )
        .bind(date)
        .bind(limit)
        .fetch_all(pool)
        .await?
    });
    rows.into_iter()
        .map(|row| {
            let metrics: Metrics = from_json(&row.metrics)?;
            Ok(PlanListing {
                id: row.id,
                date: row.date,
                method: parse_method(&row.method)?,
                status: PlanStatus::parse(&row.status)?,
                created_at: row.created_at,
                published_at: row.published_at,
                execution_time_s: metrics.execution_time_s,
                edited: row.last_move.is_some(),
            })
        })
        .collect()
}

fn parse_method(text: &str) -> Result<Method> {
    Method::parse(text).ok_or_else(|| Error::Corrupt(format!("unknown method {text:?}")))
}

#[derive(sqlx::FromRow)]
struct PlanRow {
    id: i64,
    date: NaiveDate,
    method: String,
    status: String,
    created_at: String,
    published_at: Option<String>,
    metrics: String,
    comparison: String,
    previous_metrics: Option<String>,
    last_move: Option<String>,
}

type StoredParts = (
    PlanRow,
    Vec<(i32, String, String, f64)>,
    Vec<(i32, String, i32, f64)>,
    Vec<(String, Option<String>, Option<i64>)>,
    Vec<String>,
);

/// The stored plan `plan_id` with its teams, members, fields and absences, as stored.
#[tracing::instrument(skip(db))]
pub async fn load(db: &Db, plan_id: i64) -> Result<Option<StoredPlan>> {
    let parts: Option<StoredParts> = on_pool!(db, pool => {
        let row: Option<PlanRow> = sqlx::query_as(
            "SELECT id, date, method, status, created_at, published_at, metrics, comparison,
                    previous_metrics, last_move
             FROM plans WHERE id = $1",
        )
        .bind(plan_id)
        .fetch_optional(pool)
        .await?;
        match row {
            None => None,
            Some(row) => {
                let teams = sqlx::query_as(
                    "SELECT position, team_leader, fields, ept_s FROM plan_teams
                     WHERE plan_id = $1 ORDER BY position",
                )
                .bind(plan_id)
                .fetch_all(pool)
                .await?;
                let members = sqlx::query_as(
                    "SELECT team_position, worker_id, fruit_level, speed_g_per_s FROM plan_members
                     WHERE plan_id = $1 ORDER BY team_position, worker_id",
                )
                .bind(plan_id)
                .fetch_all(pool)
                .await?;
                // Plans stored before their fields were kept read the date's estimates.
                let fields = sqlx::query_as(
                    "SELECT f.id, COALESCE(pf.fruit, f.fruit),
                            COALESCE(pf.estimated_yield_g, y.estimated_yield_g)
                     FROM fields f
                     LEFT JOIN plan_fields pf ON pf.field_id = f.id AND pf.plan_id = $1
                     LEFT JOIN yield_estimates y ON y.field_id = f.id AND y.date = $2
                     WHERE pf.field_id IS NOT NULL OR y.field_id IS NOT NULL",
                )
                .bind(plan_id)
                .bind(row.date)
                .fetch_all(pool)
                .await?;
                let absent = sqlx::query_scalar(
                    "SELECT worker_id FROM plan_absences WHERE plan_id = $1 ORDER BY worker_id",
                )
                .bind(plan_id)
                .fetch_all(pool)
                .await?;
                Some((row, teams, members, fields, absent))
            }
        }
    });
    let Some((row, teams, members, fields, absent)) = parts else {
        return Ok(None);
    };
    let fields: BTreeMap<String, (Option<String>, Option<i64>)> = fields
        .into_iter()
        .map(|(id, fruit, yield_g)| (id, (fruit, yield_g)))
        .collect();
    let mut planned: Vec<PlannedTeam> = teams
        .into_iter()
        .map(|(_, team_leader, field_ids, ept_s)| {
            let fields = split_list(&field_ids)
                .iter()
                .map(|id| field_work(id, fields.get(id)))
                .collect::<Result<Vec<_>>>()?;
            Ok(PlannedTeam {
                team_leader,
                fields,
                workers: Vec::new(),
                ept_s,
            })
        })
        .collect::<Result<_>>()?;
    for (position, worker, fruit_level, speed_g_per_s) in members {
        let team = usize::try_from(position)
            .ok()
            .and_then(|p| planned.get_mut(p))
            .ok_or_else(|| {
                Error::Corrupt(format!("plan #{plan_id}: member {worker} of no team"))
            })?;
        team.workers.push(PlannedWorker {
            worker_id: worker,
            fruit_level: i8::try_from(fruit_level).unwrap_or(i8::MAX),
            speed_g_per_s,
        });
    }
    let comparison: Vec<MethodMetrics> = from_json(&row.comparison)?;
    let method = parse_method(&row.method)?;
    Ok(Some(StoredPlan {
        id: plan_id,
        status: PlanStatus::parse(&row.status)?,
        created_at: row.created_at,
        published_at: row.published_at,
        plan: Plan {
            date: row.date,
            method,
            teams: planned,
            metrics: from_json(&row.metrics)?,
            // The search of the plan as generated; a hand move keeps it (the page says so).
            search: comparison
                .iter()
                .find(|c| c.method == method)
                .and_then(|c| c.search),
        },
        comparison,
        previous_metrics: row.previous_metrics.as_deref().map(from_json).transpose()?,
        last_move: row.last_move,
        absent,
    }))
}

fn field_work(id: &str, stored: Option<&(Option<String>, Option<i64>)>) -> Result<FieldWork> {
    let (fruit, yield_g) = stored.cloned().unwrap_or((None, None));
    Ok(FieldWork {
        field_id: id.to_owned(),
        fruit: fruit
            .as_deref()
            .and_then(Fruit::parse)
            .ok_or_else(|| Error::Corrupt(format!("field {id} of a stored plan has no fruit")))?,
        estimated_yield_g: yield_g.unwrap_or(0).max(0) as u64,
    })
}
