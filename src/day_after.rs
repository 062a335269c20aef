//! The day after (issue 26): what each team and worker really did on a date against the plan.
//! Per team, the planned finish (the picking start plus the plan's ept) and the actual one
//! (the last scan on its fields), planned and picked kg, who was planned and who came, who
//! picked for another team than planned; per field, the planned and picked kg; per worker,
//! trays, kg, hours, kg per hour and their pay for the day (`crate::payroll`, the farm's
//! assessment over the day); the plan's predicted top-up beside the actual; the labour cost
//! per kg of each team and field.
//!
//! **What the plan said** is the date's published plan, else its draft; without either the
//! teams are the field map's (each field's team leader) and nothing is "planned".
//!
//! **Cost per kg** apportions each worker's pay for the day to the fields they scanned trays
//! on, by kilograms; a worker with no trays (a runner) is apportioned to their planned team's
//! fields by what each field yielded (one planned nowhere, with no trays, to no field: their
//! pay is in the totals only). It is an apportionment for comparing teams and fields,
//! not a payment: the payroll's lines are the money.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use chrono::NaiveDate;
use serde::Serialize;

use crate::db::pay::Correction;
use crate::db::plans::{self, PlanStatus};
use crate::db::{Db, days, names, settings, teams};
use crate::error::Result;
use crate::pay::{PayPeriod, Pence};
use crate::payroll::{self, PayrollRow, Totals};
use crate::planning::FieldWork;

/// A worker as the page names them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Person {
    /// Their id.
    pub worker_id: String,
    /// Their name (else the id).
    pub name: String,
}

/// The plan a day is held against.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanRef {
    /// Its id.
    pub plan_id: i64,
    /// Published or draft.
    pub status: PlanStatus,
    /// The top-up it predicted, pounds.
    pub predicted_topup: f64,
}

/// One team's day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeamDay {
    /// The team leader.
    pub team_leader: String,
    /// When the plan said it would finish, seconds after midnight.
    pub planned_finish_s: Option<u32>,
    /// The last scan on its fields.
    pub actual_finish_s: Option<u32>,
    /// The plan's yield estimates of its fields, kg.
    pub planned_kg: f64,
    /// Picked on its fields, kg.
    pub picked_kg: f64,
    /// Planned members.
    pub planned: usize,
    /// Planned members who came (scanned a tray or clocked in).
    pub came: usize,
    /// Planned members who did not come.
    pub absent: Vec<Person>,
    /// Who picked on its fields though planned elsewhere (or not planned).
    pub joined: Vec<Person>,
    /// The labour cost apportioned to it, pence (see the module doc).
    pub cost_pence: f64,
    /// That cost per kg picked, pence.
    pub cost_per_kg_pence: Option<f64>,
}

/// One field's day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldDay {
    /// The field.
    pub field_id: String,
    /// Its team leader.
    pub team_leader: String,
    /// The estimate, kg.
    pub planned_kg: f64,
    /// Picked, kg.
    pub picked_kg: f64,
    /// Trays scanned.
    pub trays: u64,
    /// The labour cost apportioned to it, pence.
    pub cost_pence: f64,
    /// That cost per kg picked, pence.
    pub cost_per_kg_pence: Option<f64>,
}

/// One worker's day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkerRow {
    /// Their pay for the day: hours, kg, trays, piece pay, top-up, total.
    #[serde(flatten)]
    pub pay: PayrollRow,
    /// The team the plan put them in.
    pub planned_team: Option<String>,
    /// The team whose fields took most of their trays.
    pub picked_for: Option<String>,
    /// Kilograms an hour.
    pub kg_per_h: Option<f64>,
    /// The manager's correction of their hours, if any.
    pub correction: Option<Correction>,
}

impl WorkerRow {
    /// Trays of every fruit.
    pub fn trays(&self) -> u64 {
        self.pay.trays.values().sum()
    }

    /// Kilograms of every fruit.
    pub fn kg(&self) -> f64 {
        self.pay.kg.values().sum()
    }

    /// Whether they picked for another team than planned.
    pub fn moved(&self) -> bool {
        matches!((&self.planned_team, &self.picked_for), (Some(a), Some(b)) if a != b)
    }
}

/// A date's day after.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DayAfter {
    /// The date.
    pub date: NaiveDate,
    /// The plan it is held against.
    pub plan: Option<PlanRef>,
    /// When picking starts, seconds after midnight.
    pub picking_start_s: u32,
    /// Each team, in the plan's order.
    pub teams: Vec<TeamDay>,
    /// Each field, by team then field.
    pub fields: Vec<FieldDay>,
    /// Each worker who came, by id.
    pub workers: Vec<WorkerRow>,
    /// The sums of the workers' pay.
    pub totals: Totals,
}

/// The team plan as the day reads it (the day after, and the day as it goes: `crate::today`):
/// per team leader, fields with their estimates, the members, and the planned finish.
pub(crate) struct Planned {
    /// The plan, if the date has one.
    pub plan: Option<PlanRef>,
    /// Its teams, else the field map's.
    pub teams: Vec<TeamPlan>,
    /// The re-plan moves in effect with it (`crate::today`).
    pub moves: Vec<plans::PlanMove>,
}

/// A team as planned: its fields with their estimates, its members and its ept.
pub(crate) struct TeamPlan {
    /// The team leader.
    pub leader: String,
    /// Its fields, in the order they are picked.
    pub fields: Vec<FieldWork>,
    /// Its members (none without a plan).
    pub members: Vec<String>,
    /// Its estimated picking time (none without a plan).
    pub ept_s: Option<f64>,
}

/// What `date` is held against: its published plan, else its draft, else the field map's
/// teams.
pub(crate) async fn planned(db: &Db, date: NaiveDate) -> Result<Planned> {
    let id = match teams::published_plan_on(db, date).await? {
        Some(id) => Some(id),
        None => plans::draft_of(db, date).await?,
    };
    if let Some(stored) = match id {
        Some(id) => plans::load(db, id).await?,
        None => None,
    } {
        return Ok(Planned {
            moves: plans::moves_of(db, stored.id).await?,
            plan: Some(PlanRef {
                plan_id: stored.id,
                status: stored.status,
                predicted_topup: stored.plan.metrics.topup_cost,
            }),
            teams: stored
                .plan
                .teams
                .iter()
                .map(|t| TeamPlan {
                    leader: t.team_leader.clone(),
                    fields: t.fields.clone(),
                    members: t.workers.iter().map(|w| w.worker_id.clone()).collect(),
                    ept_s: Some(t.ept_s),
                })
                .collect(),
        });
    }
    let work = days::team_work(db, date, date).await?;
    Ok(Planned {
        plan: None,
        moves: Vec::new(),
        teams: work
            .into_values()
            .flatten()
            .map(|t| TeamPlan {
                fields: t.fields,
                leader: t.team_leader,
                members: Vec::new(),
                ept_s: None,
            })
            .collect(),
    })
}

/// The day after of `date`: see the module doc.
pub async fn load(db: &Db, date: NaiveDate) -> Result<DayAfter> {
    let Planned {
        plan,
        teams: planned,
        ..
    } = planned(db, date).await?;
    let picking_start_s = settings::picking_start_s(db).await?;
    let mut rules = settings::pay_rules(db).await?;
    rules.period = PayPeriod::Day;
    let payroll = payroll::load(db, date, date, &rules, None).await?;
    let check_ins = days::check_ins(db, date, date)
        .await?
        .remove(&date)
        .unwrap_or_default();
    let names = names::worker_names(db).await?;
    let corrections: HashMap<String, Correction> = crate::db::pay::corrections(db, date, date)
        .await?
        .into_iter()
        .map(|c| (c.worker_id.clone(), c))
        .collect();

    let leader_of_field: HashMap<&str, &str> = planned
        .iter()
        .flat_map(|t| {
            t.fields
                .iter()
                .map(|f| (f.field_id.as_str(), t.leader.as_str()))
        })
        .collect();
    let planned_team: HashMap<&str, &str> = planned
        .iter()
        .flat_map(|t| t.members.iter().map(|m| (m.as_str(), t.leader.as_str())))
        .collect();
    // Per worker and field: grams; per field: grams, trays, last scan.
    let mut grams: BTreeMap<&str, BTreeMap<&str, u64>> = BTreeMap::new();
    let mut field_picked: HashMap<&str, (u64, u64, u32)> = HashMap::new();
    for c in &check_ins {
        *grams
            .entry(c.worker_id.as_str())
            .or_default()
            .entry(c.field_id.as_str())
            .or_default() += u64::from(c.weight_g);
        let field = field_picked.entry(c.field_id.as_str()).or_default();
        field.0 += u64::from(c.weight_g);
        field.1 += 1;
        field.2 = field.2.max(c.time_s);
    }
    let picked_for = |worker: &str| -> Option<String> {
        let mut by_team: BTreeMap<&str, u64> = BTreeMap::new();
        for (field, g) in grams.get(worker)? {
            *by_team
                .entry(leader_of_field.get(field).copied().unwrap_or(""))
                .or_default() += g;
        }
        by_team
            .into_iter()
            .filter(|(leader, _)| !leader.is_empty())
            .max_by_key(|&(_, g)| g)
            .map(|(leader, _)| leader.to_owned())
    };

    // Each worker's pay apportioned to fields (see the module doc).
    let mut field_cost: HashMap<&str, f64> = HashMap::new();
    let mut team_extra: HashMap<&str, f64> = HashMap::new();
    for row in &payroll.workers {
        let total = row.total.0 as f64;
        match grams.get(row.worker_id.as_str()) {
            Some(by_field) => {
                let sum: u64 = by_field.values().sum();
                for (field, g) in by_field {
                    *field_cost.entry(field).or_default() += total * *g as f64 / sum as f64;
                }
            }
            None => {
                let Some(&leader) = planned_team.get(row.worker_id.as_str()) else {
                    continue;
                };
                let fields: Vec<(&str, u64)> = planned
                    .iter()
                    .filter(|t| t.leader == leader)
                    .flat_map(|t| t.fields.iter())
                    .map(|f| {
                        let id = f.field_id.as_str();
                        (id, field_picked.get(id).map_or(0, |p| p.0))
                    })
                    .collect();
                let sum: u64 = fields.iter().map(|f| f.1).sum();
                if sum == 0 {
                    *team_extra.entry(leader).or_default() += total;
                } else {
                    for (field, g) in fields {
                        *field_cost.entry(field).or_default() += total * g as f64 / sum as f64;
                    }
                }
            }
        }
    }
    let per_kg = |cost: f64, g: u64| (g > 0).then(|| cost / (g as f64 / 1000.0));

    let came: BTreeSet<&str> = payroll
        .workers
        .iter()
        .map(|w| w.worker_id.as_str())
        .collect();
    let person = |id: &str| Person {
        worker_id: id.to_owned(),
        name: names.of(id).to_owned(),
    };
    let mut fields = Vec::new();
    let mut team_days = Vec::new();
    for TeamPlan {
        leader,
        fields: team_fields,
        members,
        ept_s,
    } in &planned
    {
        let mut team_g = 0;
        let mut team_cost = team_extra.get(leader.as_str()).copied().unwrap_or(0.0);
        let mut last: Option<u32> = None;
        for FieldWork {
            field_id: field,
            estimated_yield_g: estimate_g,
            ..
        } in team_fields
        {
            let (g, trays, last_s) = field_picked
                .get(field.as_str())
                .copied()
                .unwrap_or_default();
            let cost = field_cost.get(field.as_str()).copied().unwrap_or(0.0);
            team_g += g;
            team_cost += cost;
            if trays > 0 {
                last = last.max(Some(last_s));
            }
            fields.push(FieldDay {
                field_id: field.clone(),
                team_leader: leader.clone(),
                planned_kg: *estimate_g as f64 / 1000.0,
                picked_kg: g as f64 / 1000.0,
                trays,
                cost_pence: cost,
                cost_per_kg_pence: per_kg(cost, g),
            });
        }
        let joined: Vec<Person> = grams
            .keys()
            .filter(|w| picked_for(w).as_deref() == Some(leader.as_str()))
            .filter(|w| planned_team.get(*w).copied() != Some(leader.as_str()))
            .map(|w| person(w))
            .collect();
        team_days.push(TeamDay {
            team_leader: leader.clone(),
            planned_finish_s: ept_s.map(|ept| picking_start_s + ept.round() as u32),
            actual_finish_s: last,
            planned_kg: team_fields.iter().map(|f| f.estimated_yield_g).sum::<u64>() as f64
                / 1000.0,
            picked_kg: team_g as f64 / 1000.0,
            planned: members.len(),
            came: members.iter().filter(|m| came.contains(m.as_str())).count(),
            absent: members
                .iter()
                .filter(|m| !came.contains(m.as_str()))
                .map(|m| person(m))
                .collect(),
            joined,
            cost_pence: team_cost,
            cost_per_kg_pence: per_kg(team_cost, team_g),
        });
    }
    let workers = payroll
        .workers
        .into_iter()
        .map(|pay| {
            let kg: f64 = pay.kg.values().sum();
            WorkerRow {
                planned_team: planned_team
                    .get(pay.worker_id.as_str())
                    .map(|s| (*s).to_owned()),
                picked_for: picked_for(&pay.worker_id),
                kg_per_h: (pay.hours > 0.0 && kg > 0.0).then(|| kg / pay.hours),
                correction: corrections.get(&pay.worker_id).cloned(),
                pay,
            }
        })
        .collect();
    Ok(DayAfter {
        date,
        plan,
        picking_start_s,
        teams: team_days,
        fields,
        workers,
        totals: payroll.totals,
    })
}

impl DayAfter {
    /// The actual top-up of the day.
    pub fn topup(&self) -> Pence {
        self.totals.topup
    }

    /// The workers who picked for another team than planned.
    pub fn moved(&self) -> impl Iterator<Item = &WorkerRow> {
        self.workers.iter().filter(|w| w.moved())
    }
}
