//! A season's days as the fleet sizing reads them ([`crate::team::fleet`]): on a day with
//! check-ins, the farm's actual teams (recovered as the season replay does) at the stored
//! worker model's speeds; on a day without, the date's plan (published, else the latest draft)
//! at the speeds it was planned with. Each team on its largest mapped field, priced at the pay
//! rules and transport costs in force that day, with the field's own picked-by time if it has
//! one.
//!
//! The actual days use the model as stored now, which knows those days' own trays: a sizing
//! of the past in hindsight, as the season review's historic mode is.

use std::collections::{BTreeMap, HashMap};

use super::{Db, days, field_days, parse_stations, settings, transport_costs, worker_model};
use crate::error::{Error, Result};
use crate::on_pool;
use crate::planning::actual_teams_of;
use crate::team::costs::{PickerPay, TransportCostRule};
use crate::team::fleet::{FleetDay, FleetTeam};
use crate::team::{FieldMap, PlannedTeamField};
use crate::workforce::WorkerModelParams;
use chrono::NaiveDate;

/// The season's days, and what was left out of them.
#[derive(Clone, Debug, PartialEq)]
pub struct Season {
    /// The days with teams to simulate, in date order.
    pub days: Vec<FleetDay>,
    /// Days with estimates but neither check-ins nor a plan.
    pub days_without_teams: usize,
    /// Team-days left out: no member, or no field of theirs has a map.
    pub team_days_left_out: usize,
    /// Team-days with more members than their largest field holds, simulated with a crew
    /// that fits ([`FleetTeam::fit_to_field`]).
    pub team_days_cut: usize,
}

/// A team's members: worker id, and the planned speed on a planned day (`None`: the model's).
type Members = Vec<(String, Option<f64>)>;

type FieldRow = (
    String,
    Option<i32>,
    Option<f64>,
    Option<f64>,
    Option<String>,
);

/// The days from `from` to `to` with teams. With `costs`, every day is priced at it (a
/// command's flags); without, at the farm's transport costs in force each day, and a day with
/// none in force is [`Error::Invalid`], naming it.
#[tracing::instrument(skip(db))]
pub async fn season(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
    costs: Option<TransportCostRule>,
) -> Result<Season> {
    let work = days::team_work(db, from, to).await?;
    let (Some(first), Some(last)) = (work.keys().next().copied(), work.keys().last().copied())
    else {
        return Err(Error::Invalid(format!(
            "no yield estimates from {from} to {to}: no day to simulate"
        )));
    };
    let mut actual = field_days::field_days(db, first, last).await?;
    let (fields, plans): (Vec<FieldRow>, Vec<(i64, NaiveDate, String)>) = on_pool!(db, pool => {
        let fields = sqlx::query_as(
            "SELECT id, rows, row_length_m, row_spacing_m, stations FROM fields",
        )
        .fetch_all(pool)
        .await?;
        let plans = sqlx::query_as(
            "SELECT id, date, status FROM plans
             WHERE date >= $1 AND date <= $2 AND status <> 'superseded' ORDER BY date, id",
        )
        .bind(first)
        .bind(last)
        .fetch_all(pool)
        .await?;
        (fields, plans)
    });
    let mut maps: HashMap<String, FieldMap> = HashMap::new();
    for (id, rows, length, spacing, stations) in fields {
        if let (Some(rows), Some(row_length_m), Some(row_spacing_m), Some(stations)) =
            (rows, length, spacing, stations)
        {
            let map = FieldMap {
                rows: usize::try_from(rows)
                    .map_err(|_| Error::Corrupt(format!("field {id}: {rows} rows stored")))?,
                row_length_m,
                row_spacing_m,
                stations: parse_stations(&stations)
                    .map_err(|e| Error::Corrupt(format!("field {id}: {e}")))?,
            };
            maps.insert(id, map);
        }
    }
    // Per date, the plan to read: the published one, else the latest draft.
    let mut chosen: BTreeMap<NaiveDate, (i64, bool)> = BTreeMap::new();
    for (id, date, status) in plans {
        let published = status == "published";
        let keep = chosen
            .get(&date)
            .is_none_or(|&(_, was_published)| published || !was_published);
        if keep {
            chosen.insert(date, (id, published));
        }
    }
    // Only the plans of days without check-ins are read: the others' teams are the actual.
    let unpicked = chosen
        .iter()
        .filter(|(date, _)| actual.get(*date).is_none_or(|days| days.is_empty()))
        .map(|(_, &(id, _))| id)
        .collect();
    let planned = plan_members(db, unpicked).await?;
    let model = worker_model::stored(db, &WorkerModelParams::new()).await?;
    let rules = transport_costs::rules(db).await?;
    let picked_by: HashMap<String, u32> = transport_costs::fields(db)
        .await?
        .into_iter()
        .filter_map(|f| Some((f.field_id, f.picked_by_s?)))
        .collect();
    let pay_rules = settings::pay_rules(db).await?;
    let start_s = settings::picking_start_s(db).await?;
    let mut season = Season {
        days: Vec::new(),
        days_without_teams: 0,
        team_days_left_out: 0,
        team_days_cut: 0,
    };
    for (date, teams) in work {
        // Members and speeds per team, aligned with `teams`.
        let (is_actual, members): (bool, Vec<Members>) = match actual.remove(&date) {
            Some(field_days) if !field_days.is_empty() => {
                let allocation = actual_teams_of(&teams, &field_days).allocation;
                let members = allocation
                    .members
                    .into_iter()
                    .map(|ids| ids.into_iter().map(|id| (id, None)).collect())
                    .collect();
                (true, members)
            }
            _ => match chosen.get(&date).and_then(|(id, _)| planned.get(id)) {
                Some(by_leader) => (
                    false,
                    teams
                        .iter()
                        .map(|team| {
                            by_leader
                                .get(&team.team_leader)
                                .map(|m| m.iter().map(|(id, s)| (id.clone(), Some(*s))).collect())
                                .unwrap_or_default()
                        })
                        .collect(),
                ),
                None => {
                    season.days_without_teams += 1;
                    continue;
                }
            },
        };
        let rule = match costs.or_else(|| transport_costs::rule_on(&rules, date).copied()) {
            Some(rule) => rule,
            None => {
                return Err(Error::Invalid(format!(
                    "no transport costs are in force on {date}: add them on the Settings page \
                     (Transport costs), or give --robot-cost-per-h and --robot-cost-per-day"
                )));
            }
        };
        let rates = settings::rates_on(db, &pay_rules, date).await?;
        let minimum = rates.minimum_wage_per_h * 100.0;
        let mut fleet_teams = Vec::new();
        for (position, (team, members)) in teams.iter().zip(members).enumerate() {
            let largest = team
                .fields
                .iter()
                .filter(|f| maps.contains_key(&f.field_id) && f.estimated_yield_g > 0)
                .max_by_key(|f| f.estimated_yield_g);
            let Some(field) = largest.filter(|_| !members.is_empty()) else {
                season.team_days_left_out += 1;
                continue;
            };
            let speed = |id: &str, planned: Option<f64>| {
                planned.unwrap_or_else(|| {
                    model
                        .as_ref()
                        .map_or(0.0, |m| m.speed_g_per_s(id, field.fruit))
                })
            };
            let trays = |id: &str| {
                model
                    .as_ref()
                    .and_then(|m| m.detail(id, field.fruit))
                    .map_or(0, |d| d.trays_used)
            };
            let mut worker_ids = Vec::with_capacity(members.len());
            let mut speeds_g_per_s = Vec::with_capacity(members.len());
            let mut trays_measured = Vec::with_capacity(members.len());
            for (id, planned) in members {
                speeds_g_per_s.push(speed(&id, planned));
                trays_measured.push(trays(&id));
                worker_ids.push(id);
            }
            let kg = field.estimated_yield_g as f64 / 1000.0;
            let mut fleet_team = FleetTeam {
                team: PlannedTeamField {
                    plan_id: 0,
                    position: position as i32,
                    fields: team.fields.iter().map(|f| f.field_id.clone()).collect(),
                    field_id: field.field_id.clone(),
                    fruit: Some(field.fruit),
                    map: maps.get(&field.field_id).cloned(),
                    estimated_yield_g: field.estimated_yield_g as i64,
                    worker_ids,
                    speeds_g_per_s,
                    trays_measured,
                },
                team_leader: team.team_leader.clone(),
                pay: PickerPay {
                    minimum_pence_per_h: minimum,
                    piece_pence: kg * rates.rate_per_kg(field.fruit) * 100.0,
                },
                costs: rule.costs(minimum, picked_by.get(&field.field_id).copied()),
            };
            if fleet_team
                .fit_to_field()
                .map_err(|e| Error::Invalid(e.to_string()))?
            {
                season.team_days_cut += 1;
            }
            fleet_teams.push(fleet_team);
        }
        if fleet_teams.is_empty() {
            season.days_without_teams += 1;
            continue;
        }
        season.days.push(FleetDay {
            date,
            actual: is_actual,
            start_s,
            teams: fleet_teams,
        });
    }
    Ok(season)
}

/// The members of each plan, by team leader: worker id and planned speed.
async fn plan_members(
    db: &Db,
    plan_ids: Vec<i64>,
) -> Result<HashMap<i64, HashMap<String, Vec<(String, f64)>>>> {
    let mut plans: HashMap<i64, HashMap<String, Vec<(String, f64)>>> = HashMap::new();
    for id in plan_ids {
        let rows: Vec<(String, String, f64)> = on_pool!(db, pool => {
            sqlx::query_as(
                "SELECT t.team_leader, m.worker_id, m.speed_g_per_s
                 FROM plan_members m
                 JOIN plan_teams t ON t.plan_id = m.plan_id AND t.position = m.team_position
                 WHERE m.plan_id = $1 ORDER BY t.position, m.worker_id",
            )
            .bind(id)
            .fetch_all(pool)
            .await?
        });
        let by_leader = plans.entry(id).or_default();
        for (leader, worker, speed) in rows {
            by_leader.entry(leader).or_default().push((worker, speed));
        }
    }
    Ok(plans)
}

/// What a fleet sizing read of the plans and the costs, as one text: the plans' ids and
/// versions, the transport costs and each field's picked-by time. With the data version and
/// the pay rules it names a sizing (`web::fleet`): any change, a new sizing.
#[tracing::instrument(skip(db))]
pub async fn inputs_version(db: &Db) -> Result<String> {
    let plans: (Option<i64>, Option<i64>) = on_pool!(db, pool => {
        sqlx::query_as("SELECT MAX(id), CAST(SUM(version) AS BIGINT) FROM plans")
            .fetch_one(pool)
            .await?
    });
    let rules = transport_costs::rules(db).await?;
    let picked_by: Vec<(String, Option<u32>)> = transport_costs::fields(db)
        .await?
        .into_iter()
        .filter(|f| f.picked_by_s.is_some())
        .map(|f| (f.field_id, f.picked_by_s))
        .collect();
    Ok(format!("{plans:?}/{rules:?}/{picked_by:?}"))
}
