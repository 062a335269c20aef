//! Stored plans: a day's teams by one method, a draft until a manager publishes it.

use chrono::{NaiveDate, SecondsFormat, Utc};
use sqlx::QueryBuilder;

use crate::db::Db;
use crate::error::{Error, Result};
use crate::planning::Plan;
use crate::{on_pool, on_tx};

/// Stores `plan` as the draft of its date, replacing an earlier draft of that date (a
/// published plan stays). Returns the new plan's id.
#[tracing::instrument(skip(db, plan), fields(date = %plan.date, method = %plan.method))]
pub async fn store_draft(db: &Db, plan: &Plan) -> Result<i64> {
    let metrics =
        serde_json::to_string(&plan.metrics).map_err(|e| Error::Invalid(e.to_string()))?;
    let created_at = Utc::now().to_rfc3339_opts(SecondsFormat::Secs, true);
    let mut tx = db.begin().await?;
    let plan_id: i64 = on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM plans WHERE date = $1 AND status = 'draft'")
            .bind(plan.date)
            .execute(&mut *conn)
            .await?;
        let plan_id: i64 = sqlx::query_scalar(
            "INSERT INTO plans (date, method, status, created_at, metrics)
             VALUES ($1, $2, 'draft', $3, $4) RETURNING id",
        )
        .bind(plan.date)
        .bind(plan.method.as_str())
        .bind(&created_at)
        .bind(&metrics)
        .fetch_one(&mut *conn)
        .await?;
        for (position, team) in plan.teams.iter().enumerate() {
            let fields: Vec<&str> = team.fields.iter().map(|f| f.field_id.as_str()).collect();
            sqlx::query(
                "INSERT INTO plan_teams (plan_id, position, team_leader, fields, ept_s)
                 VALUES ($1, $2, $3, $4, $5)",
            )
            .bind(plan_id)
            .bind(position as i32)
            .bind(&team.team_leader)
            .bind(fields.join(";"))
            .bind(team.ept_s)
            .execute(&mut *conn)
            .await?;
            // 6 values a row: 1,000 rows stay inside both backends' parameter limits.
            for chunk in team.workers.chunks(1000) {
                let mut insert = QueryBuilder::new(
                    "INSERT INTO plan_members (plan_id, team_position, worker_id, fruit_level, speed_g_per_s) ",
                );
                insert.push_values(chunk, |mut row, worker| {
                    row.push_bind(plan_id)
                        .push_bind(position as i32)
                        .push_bind(&worker.worker)
                        .push_bind(i32::from(worker.fruit_level))
                        .push_bind(worker.speed_g_per_s);
                });
                insert.build().execute(&mut *conn).await?;
            }
        }
        plan_id
    });
    tx.commit().await?;
    Ok(plan_id)
}

/// A planned team as the simulator needs it: its field to simulate and its workers' speeds.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedTeamField {
    /// The plan it comes from.
    pub plan_id: i64,
    /// The team's position in the plan.
    pub position: i32,
    /// `draft` or `published`.
    pub status: String,
    /// Every field of the team, in picking order.
    pub fields: Vec<String>,
    /// The field simulated: the team's field with the largest estimated yield.
    pub field_id: String,
    /// Its fruit, as stored.
    pub fruit: Option<String>,
    /// Its geometry, when the field map gave it: rows, row length m, row spacing m, stations.
    pub geometry: Option<(i32, f64, f64, String)>,
    /// Its estimated yield for the date, in grams.
    pub estimated_yield_g: i64,
    /// The members' worker ids, sorted.
    pub worker_ids: Vec<String>,
    /// The members' modelled speeds at the team's fruit, in g/s, beside `worker_ids`.
    pub speeds_g_per_s: Vec<f64>,
}

/// The team of `team_leader` in the date's plan (the published one, else the latest draft),
/// with its largest field: what `harvest simulate --plan-date D --team LEADER` simulates.
#[tracing::instrument(skip(db))]
pub async fn planned_team_field(
    db: &Db,
    date: NaiveDate,
    team_leader: &str,
) -> Result<Option<PlannedTeamField>> {
    let team: Option<(i64, i32)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.id, t.position FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $2
             WHERE p.date = $1
             ORDER BY CASE p.status WHEN 'published' THEN 0 ELSE 1 END, p.id DESC LIMIT 1",
        )
        .bind(date)
        .bind(team_leader)
        .fetch_optional(pool)
        .await?
    });
    match team {
        Some((plan_id, position)) => planned_team_at(db, plan_id, position).await,
        None => Ok(None),
    }
}

/// The team at `position` of plan `plan_id` with its largest field, as the simulator needs it.
#[tracing::instrument(skip(db))]
pub async fn planned_team_at(
    db: &Db,
    plan_id: i64,
    position: i32,
) -> Result<Option<PlannedTeamField>> {
    type FieldRow = (
        Option<String>,
        Option<i32>,
        Option<f64>,
        Option<f64>,
        Option<String>,
        i64,
    );
    let found = on_pool!(db, pool => {
        let team: Option<(String, NaiveDate, String)> = sqlx::query_as(
            "SELECT p.status, p.date, t.fields FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.position = $2
             WHERE p.id = $1",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?;
        let Some((status, date, fields)) = team else { return Ok(None) };
        let members: Vec<(String, f64)> = sqlx::query_as(
            "SELECT worker_id, speed_g_per_s FROM plan_members
             WHERE plan_id = $1 AND team_position = $2 ORDER BY worker_id",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_all(pool)
        .await?;
        let mut largest: Option<(String, FieldRow)> = None;
        for field_id in fields.split(';').filter(|f| !f.is_empty()) {
            let row: FieldRow = sqlx::query_as(
                "SELECT f.fruit, f.rows, f.row_length_m, f.row_spacing_m, f.stations, y.estimated_yield_g
                 FROM fields f JOIN yield_estimates y ON y.field_id = f.id AND y.date = $2
                 WHERE f.id = $1",
            )
            .bind(field_id)
            .bind(date)
            .fetch_one(pool)
            .await?;
            if largest.as_ref().is_none_or(|(_, best)| row.5 > best.5) {
                largest = Some((field_id.to_owned(), row));
            }
        }
        (status, fields, members, largest)
    });
    let (status, fields, members, largest) = found;
    let Some((field_id, (fruit, rows, length, spacing, stations, estimated_yield_g))) = largest
    else {
        return Ok(None);
    };
    let geometry = match (rows, length, spacing, stations) {
        (Some(rows), Some(length), Some(spacing), Some(stations)) => {
            Some((rows, length, spacing, stations))
        }
        _ => None,
    };
    let (worker_ids, speeds_g_per_s) = members.into_iter().unzip();
    Ok(Some(PlannedTeamField {
        plan_id,
        position,
        status,
        fields: fields.split(';').map(str::to_owned).collect(),
        field_id,
        fruit,
        geometry,
        estimated_yield_g,
        worker_ids,
        speeds_g_per_s,
    }))
}
