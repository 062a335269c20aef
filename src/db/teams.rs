//! A plan's teams as the team pages, the team leader's page and the exports read them: a team
//! with its members, the team leaders' published plans, one row per member.

use chrono::NaiveDate;
use serde::Serialize;

use crate::db::jobs::TeamJob;
use crate::db::plans::{KeptState, KeptStateRow, PlanStatus, kept_state_columns};
use crate::db::{Db, split_list};
use crate::error::{Error, Result};
use crate::on_pool;

/// What a member does in the field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MemberRole {
    /// Picks fruit (and carries their own trays when the team has no runners).
    Picker,
    /// Carries the pickers' trays to the packing station.
    Runner,
}

impl MemberRole {
    /// The name stored and shown.
    pub fn as_str(self) -> &'static str {
        match self {
            MemberRole::Picker => "picker",
            MemberRole::Runner => "runner",
        }
    }

    /// The role stored as `text`; an unknown one is [`Error::Corrupt`].
    pub(crate) fn parse(text: &str) -> Result<MemberRole> {
        match text {
            "picker" => Ok(MemberRole::Picker),
            "runner" => Ok(MemberRole::Runner),
            other => Err(Error::Corrupt(format!("unknown member role {other:?}"))),
        }
    }
}

impl std::fmt::Display for MemberRole {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One member of a planned team.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Member {
    /// The worker's id.
    pub worker_id: String,
    /// The worker's display name, when the worker list gave one.
    pub name: Option<String>,
    /// Picker or runner.
    pub role: MemberRole,
    /// Expertise level at the team's fruit (−1 unknown, 0–5).
    pub fruit_level: i32,
    /// Modelled picking speed at the team's fruit, g/s.
    pub speed_g_per_s: f64,
}

#[derive(sqlx::FromRow)]
struct MemberRow {
    worker_id: String,
    name: Option<String>,
    role: String,
    fruit_level: i32,
    speed_g_per_s: f64,
}

impl MemberRow {
    fn member(self) -> Result<Member> {
        Ok(Member {
            role: MemberRole::parse(&self.role)?,
            worker_id: self.worker_id,
            name: self.name.filter(|n| !n.trim().is_empty()),
            fruit_level: self.fruit_level,
            speed_g_per_s: self.speed_g_per_s,
        })
    }
}

/// A plan's team as the team pages show it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanTeam {
    /// The plan.
    pub plan_id: i64,
    /// The plan's date.
    pub date: NaiveDate,
    /// Draft, published or superseded.
    pub status: PlanStatus,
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

#[derive(sqlx::FromRow)]
struct TeamRow {
    date: NaiveDate,
    status: String,
    team_leader: String,
    fields: String,
}

/// The status of plan `plan_id` and the team leader of its team at `position`, if there is
/// one: what deciding who may see the team needs, in one small query.
pub async fn team_leader_of(
    db: &Db,
    plan_id: i64,
    position: i32,
) -> Result<Option<(PlanStatus, String)>> {
    let found: Option<(String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.status, t.team_leader FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.position = $2 WHERE p.id = $1",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?
    });
    found
        .map(|(status, leader)| Ok((PlanStatus::parse(&status)?, leader)))
        .transpose()
}

/// The team at `position` of plan `plan_id`, with its members.
#[tracing::instrument(skip(db))]
pub async fn plan_team(db: &Db, plan_id: i64, position: i32) -> Result<Option<PlanTeam>> {
    let found = on_pool!(db, pool => {
        let team: Option<TeamRow> = sqlx::query_as(
            "SELECT p.date, p.status, t.team_leader, t.fields FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.position = $2 WHERE p.id = $1",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?;
        match team {
            Some(team) => {
                let members: Vec<MemberRow> = sqlx::query_as(
                    "SELECT m.worker_id, w.name, m.role, m.fruit_level, m.speed_g_per_s
                     FROM plan_members m LEFT JOIN workers w ON w.id = m.worker_id
                     WHERE m.plan_id = $1 AND m.team_position = $2
                     ORDER BY CASE m.role WHEN 'runner' THEN 0 ELSE 1 END, m.worker_id",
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
    let Some((team, members)) = found else {
        return Ok(None);
    };
    Ok(Some(PlanTeam {
        plan_id,
        date: team.date,
        status: PlanStatus::parse(&team.status)?,
        position,
        team_leader: team.team_leader,
        fields: split_list(&team.fields),
        members: members
            .into_iter()
            .map(MemberRow::member)
            .collect::<Result<_>>()?,
    }))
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

/// The published team a team leader's page shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LeaderPlan {
    /// The plan.
    pub plan_id: i64,
    /// The leader's team in it.
    pub position: i32,
    /// What the kept page of the team is checked against.
    pub kept: KeptState,
}

#[derive(sqlx::FromRow)]
struct LeaderPlanRow {
    plan_id: i64,
    position: i32,
    #[sqlx(flatten)]
    kept: KeptStateRow,
}

/// The published plan of `team_leader` to show: on `date` when given; otherwise `today`'s,
/// else the next upcoming one, else the latest — with its [`KeptState`] (the team's jobs of
/// every [`TeamJob`], as in [`crate::db::plans::team_kept_state`]) in one query: it runs on
/// every look at the page.
#[tracing::instrument(skip(db))]
pub async fn leader_plan(
    db: &Db,
    team_leader: &str,
    date: Option<NaiveDate>,
    today: NaiveDate,
) -> Result<Option<LeaderPlan>> {
    let [split, transport] = TeamJob::ALL;
    let row: Option<LeaderPlanRow> = on_pool!(db, pool => {
        match date {
            Some(date) => sqlx::query_as(concat!(
                "SELECT p.id AS plan_id, t.position, ",
                kept_state_columns!("j.key IN ($3 || p.id || '/' || t.position,
                                               $4 || p.id || '/' || t.position)"),
                " FROM plans p
                 JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $1
                 WHERE p.status = 'published' AND p.date = $2 ORDER BY p.id DESC LIMIT 1",
            ))
            .bind(team_leader)
            .bind(date)
            .bind(split.prefix())
            .bind(transport.prefix())
            .fetch_optional(pool)
            .await?,
            None => sqlx::query_as(concat!(
                "SELECT p.id AS plan_id, t.position, ",
                kept_state_columns!("j.key IN ($3 || p.id || '/' || t.position,
                                               $4 || p.id || '/' || t.position)"),
                " FROM plans p
                 JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $1
                 WHERE p.status = 'published'
                 ORDER BY CASE WHEN p.date >= $2 THEN 0 ELSE 1 END,
                          CASE WHEN p.date >= $2 THEN p.date END ASC,
                          p.date DESC, p.id DESC
                 LIMIT 1",
            ))
            .bind(team_leader)
            .bind(today)
            .bind(split.prefix())
            .bind(transport.prefix())
            .fetch_optional(pool)
            .await?,
        }
    });
    row.map(|row| {
        Ok(LeaderPlan {
            plan_id: row.plan_id,
            position: row.position,
            kept: KeptState::try_from(row.kept)?,
        })
    })
    .transpose()
}

/// A team of a published plan, for a manager's chooser.
#[derive(Clone, Debug, PartialEq, sqlx::FromRow)]
pub struct PublishedTeam {
    /// The plan's date.
    pub date: NaiveDate,
    /// The plan.
    pub plan_id: i64,
    /// The team's position in it.
    pub position: i32,
    /// Its team leader.
    pub team_leader: String,
}

/// The teams of published plans, latest date first.
#[tracing::instrument(skip(db))]
pub async fn published_teams(db: &Db, limit: i64) -> Result<Vec<PublishedTeam>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.date, p.id AS plan_id, t.position, t.team_leader FROM plans p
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
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExportRow {
    /// The plan's date.
    pub date: NaiveDate,
    /// The team leader.
    pub team_leader: String,
    /// The team's fields in picking order.
    pub fields: Vec<String>,
    /// The worker's id.
    pub worker_id: String,
    /// The worker's display name, when the worker list gave one.
    pub worker_name: Option<String>,
    /// Picker or runner.
    pub role: MemberRole,
    /// Expertise level at the team's fruit.
    pub level: i32,
    /// Modelled picking speed, g/s.
    pub speed_g_per_s: f64,
}

#[derive(sqlx::FromRow)]
struct ExportDbRow {
    date: NaiveDate,
    team_position: i32,
    team_leader: String,
    fields: String,
    #[sqlx(flatten)]
    member: MemberRow,
}

/// Every member of every team of a plan, by team then runners first then worker id; `None`
/// for an unknown plan. A team whose transport in use lets every member pick (robots or
/// self-transport, [`crate::team::transport::Transport::every_member_picks`]) has no runners here,
/// as on its pages, whatever its runner split marked.
#[tracing::instrument(skip(db))]
pub async fn export_rows(db: &Db, plan_id: i64) -> Result<Option<Vec<ExportRow>>> {
    let (exists, rows): (Option<i64>, Vec<ExportDbRow>) = on_pool!(db, pool => {
        let exists = sqlx::query_scalar("SELECT id FROM plans WHERE id = $1")
            .bind(plan_id)
            .fetch_optional(pool)
            .await?;
        let rows = sqlx::query_as(
            "SELECT p.date, t.position AS team_position, t.team_leader, t.fields, m.worker_id,
                    w.name, m.role, m.fruit_level,
                    m.speed_g_per_s
             FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id
             JOIN plan_members m ON m.plan_id = p.id AND m.team_position = t.position
             LEFT JOIN workers w ON w.id = m.worker_id
             WHERE p.id = $1
             ORDER BY t.position, CASE m.role WHEN 'runner' THEN 0 ELSE 1 END, m.worker_id",
        )
        .bind(plan_id)
        .fetch_all(pool)
        .await?;
        (exists, rows)
    });
    if exists.is_none() {
        return Ok(None);
    }
    let mut all_pick = std::collections::BTreeSet::new();
    for position in rows.iter().map(|row| row.team_position) {
        if !all_pick.contains(&position)
            && crate::db::transport::chosen(db, plan_id, position)
                .await?
                .is_some_and(|chosen| chosen.transport.every_member_picks())
        {
            all_pick.insert(position);
        }
    }
    let mut rows = rows
        .into_iter()
        .map(|row| {
            let mut member = row.member.member()?;
            if all_pick.contains(&row.team_position) {
                member.role = MemberRole::Picker;
            }
            Ok((
                row.team_position,
                ExportRow {
                    date: row.date,
                    team_leader: row.team_leader,
                    fields: split_list(&row.fields),
                    worker_id: member.worker_id,
                    worker_name: member.name,
                    role: member.role,
                    level: member.fruit_level,
                    speed_g_per_s: member.speed_g_per_s,
                },
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    // Runners first within a team (stable: worker ids stay in order).
    rows.sort_by_key(|(position, row)| (*position, row.role != MemberRole::Runner));
    Ok(Some(rows.into_iter().map(|(_, row)| row).collect()))
}
