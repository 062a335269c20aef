//! Stored runner splits (migration 0006) and what the team pages and exports read: a
//! plan's team with its members, the team leaders' published plans, one row per member.

use chrono::{NaiveDate, SecondsFormat, Utc};

use crate::db::{Db, plans};
use crate::error::{Error, Result};
use crate::runner_split::SplitResult;
use crate::{on_pool, on_tx};

/// A stored split.
#[derive(Clone, Debug, PartialEq, sqlx::FromRow)]
pub struct StoredSplit {
    /// The members it was computed for, `;`-separated.
    pub members: String,
    /// The recommended strategy.
    pub strategy: String,
    /// First seed.
    pub first_seed: i64,
    /// Number of seeds per split.
    pub seed_count: i32,
    /// Recommended runners.
    pub runners: i32,
    /// Their share of the team.
    pub runner_share: f64,
    /// JSON: points and recommendation.
    pub report: String,
    /// SVG.
    pub sweep_svg: String,
    /// JSON: [`crate::runner_split::FieldPlan`].
    pub field_plan: String,
    /// When, RFC 3339.
    pub computed_at: String,
}

/// Stores (or replaces) the split of a plan's team and sets its members' roles to the split's
/// (unless the plan is superseded): a draft's publish carries who runs, and a split computed
/// after publishing (a team leader's first look, say) reaches the exports too.
#[tracing::instrument(skip(db, split))]
pub async fn store(db: &Db, plan_id: i64, position: i32, split: &SplitResult) -> Result<()> {
    let field_plan =
        serde_json::to_string(&split.plan).map_err(|e| Error::Invalid(e.to_string()))?;
    let computed_at = Utc::now().to_rfc3339_opts(SecondsFormat::Secs, true);
    let mut tx = db.begin().await?;
    on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM runner_splits WHERE plan_id = $1 AND team_position = $2")
            .bind(plan_id)
            .bind(position)
            .execute(&mut *conn)
            .await?;
        sqlx::query(
            "INSERT INTO runner_splits (plan_id, team_position, members, strategy, first_seed,
                 seed_count, runners, runner_share, report, sweep_svg, field_plan, computed_at)
             VALUES ($1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $12)",
        )
        .bind(plan_id)
        .bind(position)
        .bind(split.members.join(";"))
        .bind(&split.plan.strategy)
        .bind(split.seeds.0 as i64)
        .bind(split.seeds.1 as i32)
        .bind(split.runners as i32)
        .bind(split.runner_share)
        .bind(&split.report_json)
        .bind(&split.sweep_svg)
        .bind(&field_plan)
        .bind(&computed_at)
        .execute(&mut *conn)
        .await?;
        let status: String = sqlx::query_scalar("SELECT status FROM plans WHERE id = $1")
            .bind(plan_id)
            .fetch_one(&mut *conn)
            .await?;
        if status != "superseded" {
            sqlx::query(
                "UPDATE plan_members SET role = 'picker' WHERE plan_id = $1 AND team_position = $2",
            )
            .bind(plan_id)
            .bind(position)
            .execute(&mut *conn)
            .await?;
            for runner in split.plan.runner_ids() {
                sqlx::query(
                    "UPDATE plan_members SET role = 'runner'
                     WHERE plan_id = $1 AND team_position = $2 AND worker_id = $3",
                )
                .bind(plan_id)
                .bind(position)
                .bind(runner)
                .execute(&mut *conn)
                .await?;
            }
        }
    });
    tx.commit().await?;
    Ok(())
}

/// What of a stored split to read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detail {
    /// Everything.
    Full,
    /// Without the sweep's report and chart (left empty): the team leader's page, read often.
    FieldPlan,
}

/// The stored split of a plan's team.
#[tracing::instrument(skip(db))]
pub async fn find(
    db: &Db,
    plan_id: i64,
    position: i32,
    detail: Detail,
) -> Result<Option<StoredSplit>> {
    let sql = match detail {
        Detail::Full => {
            "SELECT members, strategy, first_seed, seed_count, runners, runner_share, report,
                    sweep_svg, field_plan, computed_at
             FROM runner_splits WHERE plan_id = $1 AND team_position = $2"
        }
        Detail::FieldPlan => {
            "SELECT members, strategy, first_seed, seed_count, runners, runner_share,
                    '' AS report, '' AS sweep_svg, field_plan, computed_at
             FROM runner_splits WHERE plan_id = $1 AND team_position = $2"
        }
    };
    Ok(on_pool!(db, pool => {
        sqlx::query_as(sql)
            .bind(plan_id)
            .bind(position)
            .fetch_optional(pool)
            .await?
    }))
}

/// What the plan page reads of a team's stored split on every view: no chart, no report, no
/// field plan (what it needs of that, the finish and who runs, it keeps per `members` and
/// `computed_at`).
#[derive(Clone, Debug, PartialEq, sqlx::FromRow)]
pub struct SplitSummary {
    /// The team's position in the plan.
    pub position: i32,
    /// The members it was computed for, sorted, `;`-separated.
    pub members: String,
    /// Recommended runners.
    pub runners: i32,
    /// Their share of the team.
    pub runner_share: f64,
    /// When, RFC 3339.
    pub computed_at: String,
}

/// The stored split summaries of every team of a plan, by position, in one query.
#[tracing::instrument(skip(db))]
pub async fn summaries(db: &Db, plan_id: i64) -> Result<Vec<SplitSummary>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT team_position AS position, members, runners, runner_share, computed_at
             FROM runner_splits WHERE plan_id = $1 ORDER BY team_position",
        )
        .bind(plan_id)
        .fetch_all(pool)
        .await?
    }))
}

/// One member of a planned team.
#[derive(Clone, Debug, PartialEq, serde::Serialize, sqlx::FromRow)]
pub struct Member {
    /// The worker's id.
    pub worker_id: String,
    /// `picker` or `runner`.
    pub role: String,
    /// Expertise level at the team's fruit (−1 unknown, 0–5).
    pub fruit_level: i32,
    /// Modelled picking speed at the team's fruit, g/s.
    pub speed_g_per_s: f64,
}

/// A plan's team as the team pages show it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PlanTeam {
    /// The plan.
    pub plan_id: i64,
    /// The plan's date.
    pub date: NaiveDate,
    /// `draft` or `published`.
    pub status: String,
    /// The team's position in the plan.
    pub position: i32,
    /// Its team leader.
    pub team_leader: String,
    /// Its fields in picking order.
    pub fields: Vec<String>,
    /// Its members, runners first, then by worker id.
    pub members: Vec<Member>,
}

impl PlanTeam {
    /// The members' worker ids, sorted (what a stored split is compared with).
    pub fn member_ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = self.members.iter().map(|m| m.worker_id.clone()).collect();
        ids.sort_unstable();
        ids
    }
}

/// The team at `position` of plan `plan_id`, with its members.
#[tracing::instrument(skip(db))]
pub async fn plan_team(db: &Db, plan_id: i64, position: i32) -> Result<Option<PlanTeam>> {
    let found = on_pool!(db, pool => {
        let team: Option<(NaiveDate, String, String, String)> = sqlx::query_as(
            "SELECT p.date, p.status, t.team_leader, t.fields FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.position = $2 WHERE p.id = $1",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?;
        match team {
            Some(team) => {
                let members: Vec<Member> = sqlx::query_as(
                    "SELECT worker_id, role, fruit_level, speed_g_per_s FROM plan_members
                     WHERE plan_id = $1 AND team_position = $2
                     ORDER BY CASE role WHEN 'runner' THEN 0 ELSE 1 END, worker_id",
                )
                .bind(plan_id)
                .bind(position)
                .fetch_all(pool)
                .await?;
                Some((team, members))
            }
            None => None,
        }
    });
    Ok(
        found.map(|((date, status, team_leader, fields), members)| PlanTeam {
            plan_id,
            date,
            status,
            position,
            team_leader,
            fields: split_fields(&fields),
            members,
        }),
    )
}

/// The positions of a plan's teams, in order (empty for an unknown plan).
#[tracing::instrument(skip(db))]
pub async fn team_positions(db: &Db, plan_id: i64) -> Result<Vec<i32>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar("SELECT position FROM plan_teams WHERE plan_id = $1 ORDER BY position")
            .bind(plan_id)
            .fetch_all(pool)
            .await?
    }))
}

/// The published plan of `team_leader` to show: on `date` when given; otherwise `today`'s,
/// else the next upcoming one, else the latest. Returns (plan id, team position, the plan's
/// version as [`plans::version`] reads it), in one query: it runs on every look at the page.
#[tracing::instrument(skip(db))]
pub async fn leader_plan(
    db: &Db,
    team_leader: &str,
    date: Option<NaiveDate>,
    today: NaiveDate,
) -> Result<Option<(i64, i32, Option<i64>)>> {
    let row: Option<(i64, i32, i64, bool)> = on_pool!(db, pool => {
        match date {
            Some(date) => sqlx::query_as(
                "SELECT p.id, t.position, p.version, EXISTS (SELECT 1 FROM plan_fields f WHERE f.plan_id = p.id)
                 FROM plans p
                 JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $1
                 WHERE p.status = 'published' AND p.date = $2 ORDER BY p.id DESC LIMIT 1",
            )
            .bind(team_leader)
            .bind(date)
            .fetch_optional(pool)
            .await?,
            None => sqlx::query_as(
                "SELECT p.id, t.position, p.version, EXISTS (SELECT 1 FROM plan_fields f WHERE f.plan_id = p.id)
                 FROM plans p
                 JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $1
                 WHERE p.status = 'published'
                 ORDER BY CASE WHEN p.date >= $2 THEN 0 ELSE 1 END,
                          CASE WHEN p.date >= $2 THEN p.date END ASC,
                          p.date DESC, p.id DESC
                 LIMIT 1",
            )
            .bind(team_leader)
            .bind(today)
            .fetch_optional(pool)
            .await?,
        }
    });
    Ok(row.map(|(plan_id, position, version, has_fields)| {
        (
            plan_id,
            position,
            plans::cacheable_version(version, has_fields),
        )
    }))
}

/// The team leaders with a team in a published plan, for a manager's chooser: (date, plan id,
/// position, team leader), latest date first.
#[tracing::instrument(skip(db))]
pub async fn published_teams(db: &Db, limit: i64) -> Result<Vec<(NaiveDate, i64, i32, String)>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.date, p.id, t.position, t.team_leader FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id
             WHERE p.status = 'published'
             ORDER BY p.date DESC, t.position LIMIT $1",
        )
        .bind(limit)
        .fetch_all(pool)
        .await?
    }))
}

/// The published plan of a date.
#[tracing::instrument(skip(db))]
pub async fn published_plan_on(db: &Db, date: NaiveDate) -> Result<Option<i64>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar(
            "SELECT id FROM plans WHERE date = $1 AND status = 'published' ORDER BY id DESC LIMIT 1",
        )
        .bind(date)
        .fetch_optional(pool)
        .await?
    }))
}

/// One row of a plan's export: a member of a team.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ExportRow {
    /// The plan's date.
    pub date: NaiveDate,
    /// The team leader.
    pub team_leader: String,
    /// The team's fields in picking order, `;`-separated.
    pub fields: String,
    /// The worker's id.
    pub worker_id: String,
    /// `picker` or `runner`.
    pub role: String,
    /// Expertise level at the team's fruit.
    pub level: i32,
    /// Modelled picking speed, g/s.
    pub speed_g_per_s: f64,
}

/// Every member of every team of a plan, by team then runners first then worker id; `None`
/// for an unknown plan.
#[tracing::instrument(skip(db))]
pub async fn export_rows(db: &Db, plan_id: i64) -> Result<Option<Vec<ExportRow>>> {
    type Row = (NaiveDate, String, String, String, String, i32, f64);
    let (exists, rows): (Option<i64>, Vec<Row>) = on_pool!(db, pool => {
        let exists = sqlx::query_scalar("SELECT id FROM plans WHERE id = $1")
            .bind(plan_id)
            .fetch_optional(pool)
            .await?;
        let rows = sqlx::query_as(
            "SELECT p.date, t.team_leader, t.fields, m.worker_id, m.role, m.fruit_level,
                    m.speed_g_per_s
             FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id
             JOIN plan_members m ON m.plan_id = p.id AND m.team_position = t.position
             WHERE p.id = $1
             ORDER BY t.position, CASE m.role WHEN 'runner' THEN 0 ELSE 1 END, m.worker_id",
        )
        .bind(plan_id)
        .fetch_all(pool)
        .await?;
        (exists, rows)
    });
    Ok(exists.map(|_| {
        rows.into_iter()
            .map(
                |(date, team_leader, fields, worker_id, role, level, speed_g_per_s)| ExportRow {
                    date,
                    team_leader,
                    fields,
                    worker_id,
                    role,
                    level,
                    speed_g_per_s,
                },
            )
            .collect()
    }))
}

fn split_fields(fields: &str) -> Vec<String> {
    fields
        .split(';')
        .filter(|f| !f.is_empty())
        .map(str::to_owned)
        .collect()
}
