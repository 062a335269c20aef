//! A planned team on its largest field, as the simulator and the robots' model read it
//! ([`PlannedTeamField`]).

use chrono::NaiveDate;
use importers::Fruit;

use super::PlanStatus;
use crate::db::{Db, parse_stations, split_list};
use crate::error::{Error, Result};
use crate::on_pool;
use crate::team::{FieldMap, PlannedTeamField};

/// The team of `team_leader` in the date's plan (the published one, else the latest draft),
/// with its largest field by the yields the plan was made from, and the plan's status: what
/// `harvest simulate --plan-date D --team LEADER` simulates.
#[tracing::instrument(skip(db))]
pub async fn planned_team_field(
    db: &Db,
    date: NaiveDate,
    team_leader: &str,
) -> Result<Option<(PlanStatus, PlannedTeamField)>> {
    let team: Option<(i64, i32, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT p.id, t.position, p.status FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.team_leader = $2
             WHERE p.date = $1 AND p.status <> 'superseded'
             ORDER BY CASE p.status WHEN 'published' THEN 0 ELSE 1 END, p.id DESC LIMIT 1",
        )
        .bind(date)
        .bind(team_leader)
        .fetch_optional(pool)
        .await?
    });
    let Some((plan_id, position, status)) = team else {
        return Ok(None);
    };
    let status = PlanStatus::parse(&status)?;
    Ok(planned_team_at(db, plan_id, position)
        .await?
        .map(|planned| (status, planned)))
}

/// A field of a planned team as the simulator reads it.
#[derive(sqlx::FromRow)]
struct SimulatedFieldRow {
    fruit: Option<String>,
    rows: Option<i32>,
    row_length_m: Option<f64>,
    row_spacing_m: Option<f64>,
    stations: Option<String>,
    estimated_yield_g: i64,
}

impl SimulatedFieldRow {
    fn map(&self, field_id: &str) -> Result<Option<FieldMap>> {
        let (Some(rows), Some(row_length_m), Some(row_spacing_m), Some(stations)) = (
            self.rows,
            self.row_length_m,
            self.row_spacing_m,
            self.stations.as_deref(),
        ) else {
            return Ok(None);
        };
        Ok(Some(FieldMap {
            rows: usize::try_from(rows)
                .map_err(|_| Error::Corrupt(format!("field {field_id}: {rows} rows stored")))?,
            row_length_m,
            row_spacing_m,
            stations: parse_stations(stations)
                .map_err(|e| Error::Corrupt(format!("field {field_id}: {e}")))?,
        }))
    }
}

/// The team at `position` of plan `plan_id` with its largest field, as the simulator needs it.
#[tracing::instrument(skip(db))]
pub async fn planned_team_at(
    db: &Db,
    plan_id: i64,
    position: i32,
) -> Result<Option<PlannedTeamField>> {
    let found = on_pool!(db, pool => {
        let team: Option<(NaiveDate, String)> = sqlx::query_as(
            "SELECT p.date, t.fields FROM plans p
             JOIN plan_teams t ON t.plan_id = p.id AND t.position = $2
             WHERE p.id = $1",
        )
        .bind(plan_id)
        .bind(position)
        .fetch_optional(pool)
        .await?;
        let Some((date, fields)) = team else { return Ok(None) };
        let fields = split_list(&fields);
        let mut largest: Option<(&String, SimulatedFieldRow)> = None;
        for field_id in &fields {
            let row: SimulatedFieldRow = sqlx::query_as(
                "SELECT f.fruit, f.rows, f.row_length_m, f.row_spacing_m, f.stations,
                        COALESCE(pf.estimated_yield_g, y.estimated_yield_g, 0) AS estimated_yield_g
                 FROM fields f
                 LEFT JOIN plan_fields pf ON pf.field_id = f.id AND pf.plan_id = $3
                 LEFT JOIN yield_estimates y ON y.field_id = f.id AND y.date = $2
                 WHERE f.id = $1",
            )
            .bind(field_id)
            .bind(date)
            .bind(plan_id)
            .fetch_one(pool)
            .await?;
            if largest
                .as_ref()
                .is_none_or(|(_, best)| row.estimated_yield_g > best.estimated_yield_g)
            {
                largest = Some((field_id, row));
            }
        }
        let largest = largest.map(|(id, row)| (id.clone(), row));
        // The trays the worker model measured each member's speed at the field's fruit on
        // (0 where the speed is its level's): the weight of MSA's prior of their fill time.
        let fruit = largest.as_ref().and_then(|(_, row)| row.fruit.clone());
        let members: Vec<(String, f64, i32)> = sqlx::query_as(
            "SELECT m.worker_id, m.speed_g_per_s, COALESCE(s.trays_used, 0)
             FROM plan_members m
             LEFT JOIN worker_skills s ON s.worker_id = m.worker_id AND s.fruit = $3
             WHERE m.plan_id = $1 AND m.team_position = $2 ORDER BY m.worker_id",
        )
        .bind(plan_id)
        .bind(position)
        .bind(fruit)
        .fetch_all(pool)
        .await?;
        (fields, members, largest)
    });
    let (fields, members, largest) = found;
    let Some((field_id, row)) = largest else {
        return Ok(None);
    };
    let mut worker_ids = Vec::with_capacity(members.len());
    let mut speeds_g_per_s = Vec::with_capacity(members.len());
    let mut trays_measured = Vec::with_capacity(members.len());
    for (id, speed, trays) in members {
        worker_ids.push(id);
        speeds_g_per_s.push(speed);
        trays_measured.push(u32::try_from(trays).unwrap_or(0));
    }
    Ok(Some(PlannedTeamField {
        plan_id,
        position,
        map: row.map(&field_id)?,
        fruit: row.fruit.as_deref().and_then(Fruit::parse),
        fields,
        field_id,
        estimated_yield_g: row.estimated_yield_g,
        worker_ids,
        speeds_g_per_s,
        trays_measured,
    }))
}
