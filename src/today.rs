//! The day as it goes (issue 31): the day after's morning twin. From the check-ins pushed so
//! far, per field the estimate, the kg picked and what remains; per team who has scanned and
//! who has not, its rate over the last hour and since the start, the planned finish and the
//! projected one; per worker their trays against their modelled speed; and a re-plan of the
//! rest of the day (`planning::replan`).
//!
//! The choices, where the issue leaves them open:
//! - **The day so far** is every check-in of the date scanned at or before `at`; without an
//!   `at`, up to the latest scan stored (the day as far as the packhouse has pushed it).
//! - **What a field has left** is its estimate less what was picked. A field picked past its
//!   estimate has shown the estimate low: if it was scanned in the last hour it is taken to
//!   have another last hour's worth left (its estimate grows to what was picked plus that, and
//!   the field says so); if not, it is taken as finished.
//! - **A team** is the plan's (published, else draft, else the field map's, as the day after
//!   reads it). A worker who has scanned picks for the team whose field took their latest
//!   tray (where they are, whatever the plan said), else for their team in the plan; one an
//!   accepted re-plan sent elsewhere counts for the team they were sent to until they scan a
//!   tray after the moment it was read at (`db::plans::PlanMove`). Who has not scanned is
//!   "not scanned yet": absent, late, or running trays (runners do not scan).
//! - **Rates.** The last hour is the hour up to `at` (the time since the picking start when
//!   that is shorter); the projected finish is `at` plus what the team has left at its last
//!   hour's rate (its rate since the start when the last hour had no tray).
//! - **The re-plan's speeds** are the model's own update: the live model refitted with today's
//!   trays so far added as one more picking day (`workforce::SpeedTallies::add`, then the same
//!   6-level k-means), so the speeds are what tomorrow's model would say were the day to stop
//!   at `at`. Its projected ends are at those speeds, so they may differ from the teams'
//!   projected finishes at their observed rates.

use std::collections::{BTreeMap, HashMap};

use chrono::NaiveDate;
use serde::Serialize;

use crate::day_after::{self, PlanRef, TeamPlan};
use crate::db::plans::PlanMove;
use crate::db::{Db, days, names, settings, speed_tallies, worker_model};
use crate::error::{Error, Result};
use crate::format::hours;
use crate::planning::{self, FieldWork, TeamWork};
use crate::workforce::{FruitCheckIn, WorkerModel, WorkerModelParams, picking_days};
use importers::CheckIn;

/// One hour, the window of a team's recent rate.
pub const LAST_HOUR_S: u32 = 3600;

/// The chart's lines keep one point per this many seconds of the day.
const LINE_STEP_S: u32 = 300;

/// A worker as the page names them.
pub use crate::day_after::Person;

/// One field's day so far.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldToday {
    /// The field.
    pub field_id: String,
    /// The team leader whose team picks it.
    pub team_leader: String,
    /// The estimate, kg: the plan's, grown where the field yields more (see the module doc).
    pub estimated_kg: f64,
    /// The plan's estimate, kg, before any growth.
    pub planned_kg: f64,
    /// Whether the estimate grew because the field yields more than estimated.
    pub estimate_grew: bool,
    /// Picked so far, kg.
    pub picked_kg: f64,
    /// What remains, kg (never negative).
    pub remaining_kg: f64,
    /// Trays scanned so far.
    pub trays: u64,
}

/// One team's day so far.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeamToday {
    /// The team leader.
    pub team_leader: String,
    /// Who picks for it now, having scanned a tray today.
    pub present: Vec<Person>,
    /// Of them, who an accepted re-plan sent here and has not scanned since (walking over).
    pub sent_here: Vec<Person>,
    /// Planned members who have not scanned a tray yet (absent, late, or running).
    pub absent: Vec<Person>,
    /// Kilograms an hour over the last hour.
    pub rate_kg_per_h: f64,
    /// Kilograms an hour since the picking start.
    pub rate_since_start_kg_per_h: f64,
    /// Picked on its fields so far, kg.
    pub picked_kg: f64,
    /// What its fields have left, kg.
    pub remaining_kg: f64,
    /// When the plan said it would finish, seconds after midnight.
    pub planned_finish_s: Option<u32>,
    /// When it will finish at its observed rate, seconds after midnight (its last tray when
    /// done; `None` with work left and no tray yet).
    pub projected_finish_s: Option<u32>,
}

/// One worker's day so far.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorkerToday {
    /// Who.
    #[serde(flatten)]
    pub person: Person,
    /// The team they pick for now (see the module doc).
    pub team_leader: Option<String>,
    /// The field of their latest tray.
    pub last_field_id: String,
    /// Trays so far.
    pub trays: u64,
    /// Kilograms so far.
    pub kg: f64,
    /// Their speed today (§3.1's rule over today's trays so far), g/s.
    pub speed_today_g_per_s: Option<f64>,
    /// The live model's speed at their latest tray's fruit, g/s.
    pub modelled_g_per_s: Option<f64>,
}

/// Picked kilograms against time on one field: the chart's line, and the plan's.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FieldLine {
    /// The field.
    pub field_id: String,
    /// (seconds after midnight, kg picked by then) from the picking start, at the last tray of
    /// each five minutes with one.
    pub picked: Vec<(u32, f64)>,
    /// The plan's line: from the picking start to the team's planned finish, picking the
    /// field's estimate at the team's planned pace (its share of the team's ept).
    pub planned: Option<[(u32, f64); 2]>,
}

/// A date's day so far.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Today {
    /// The date.
    pub date: NaiveDate,
    /// The moment it is read at, seconds after midnight.
    pub at_s: u32,
    /// The plan it is held against.
    pub plan: Option<PlanRef>,
    /// When picking starts, seconds after midnight.
    pub picking_start_s: u32,
    /// Each field, by team then field.
    pub fields: Vec<FieldToday>,
    /// Each team, in the plan's order.
    pub teams: Vec<TeamToday>,
    /// Each worker who has scanned, by id.
    pub workers: Vec<WorkerToday>,
    /// Picked kg against time per field.
    pub lines: Vec<FieldLine>,
}

/// One move of a re-plan, by team leader.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TodayMove {
    /// The worker.
    pub worker_id: String,
    /// Their name (else the id).
    pub name: String,
    /// The team leader they pick for now.
    pub from: String,
    /// The team leader they should go to.
    pub to: String,
}

/// A re-plan of the rest of the day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TodayReplan {
    /// The minutes a move was costed at.
    pub move_minutes: u32,
    /// The most moves allowed.
    pub max_moves: usize,
    /// The moves, by worker id.
    pub moves: Vec<TodayMove>,
    /// Each team's finish without moves at the updated speeds, seconds after midnight
    /// (`None`: never, nobody picking its fruit).
    pub finish_before_s: Vec<Option<u32>>,
    /// Each team's finish with the moves.
    pub finish_after_s: Vec<Option<u32>>,
    /// The day's end without moves.
    pub end_before_s: Option<u32>,
    /// The day's end with the moves.
    pub end_after_s: Option<u32>,
    /// Whether the search stopped at its budget (`planning::MOST_EVALUATIONS`).
    pub stopped_early: bool,
}

impl TodayReplan {
    /// What it proposes, in a sentence.
    pub fn summary(&self) -> String {
        let clock = |s: Option<u32>| s.map_or_else(|| "never".to_owned(), clock);
        if self.moves.is_empty() {
            return format!(
                "No move brings the day's end forward by a minute or more (a move costs {} min): it ends {} as the teams are.",
                self.move_minutes,
                clock(self.end_before_s)
            );
        }
        // Two movers of one name are told apart by their ids.
        let mut named: HashMap<&str, usize> = HashMap::new();
        for m in &self.moves {
            *named.entry(m.name.as_str()).or_default() += 1;
        }
        let mut groups: BTreeMap<(&str, &str), Vec<String>> = BTreeMap::new();
        for m in &self.moves {
            let who = if named[m.name.as_str()] > 1 {
                format!("{} ({})", m.name, m.worker_id)
            } else {
                m.name.clone()
            };
            groups
                .entry((m.from.as_str(), m.to.as_str()))
                .or_default()
                .push(who);
        }
        let parts: Vec<String> = groups
            .iter()
            .map(|((from, to), names)| {
                let names = match names.split_last() {
                    Some((last, [])) => last.clone(),
                    Some((last, rest)) => format!("{} and {last}", rest.join(", ")),
                    None => String::new(),
                };
                format!("{names} from {from}'s team to {to}'s")
            })
            .collect();
        let cut = if self.stopped_early {
            " The search stopped at its budget: fewer moves or a later look may find more."
        } else {
            ""
        };
        format!(
            "Move {}: the day ends {} instead of {}.{cut}",
            parts.join("; "),
            clock(self.end_after_s),
            clock(self.end_before_s)
        )
    }
}

/// The day so far as one JSON document (`harvest today --json`, `GET /api/v1/today/{date}`):
/// the fields, the teams, the moves and the day's projected ends. Without a re-plan there are
/// no moves and both ends are the latest team's projected finish at its observed rate; with
/// one, the re-plan's ends at the speeds updated with today's trays.
#[derive(Serialize)]
pub struct Report<'a> {
    date: NaiveDate,
    at: String,
    plan_id: Option<i64>,
    fields: Vec<ReportField<'a>>,
    teams: Vec<ReportTeam<'a>>,
    moves: Vec<ReportMove<'a>>,
    projected_end_before: Option<String>,
    projected_end_after: Option<String>,
    replan: Option<&'a TodayReplan>,
    accepted: Option<&'a Accepted>,
}

#[derive(Serialize)]
struct ReportField<'a> {
    field_id: &'a str,
    team_leader: &'a str,
    estimated_kg: f64,
    estimate_grew: bool,
    picked_kg: f64,
    remaining_kg: f64,
}

#[derive(Serialize)]
struct ReportTeam<'a> {
    team_leader: &'a str,
    present: Vec<&'a str>,
    absent: Vec<&'a str>,
    rate_kg_per_h: f64,
    rate_since_start_kg_per_h: f64,
    planned_finish: Option<String>,
    projected_finish: Option<String>,
}

#[derive(Serialize)]
struct ReportMove<'a> {
    worker_id: &'a str,
    from: &'a str,
    to: &'a str,
}

impl<'a> Report<'a> {
    /// The report of `day`, with its re-plan and what accepting it did when there were.
    pub fn of(
        day: &'a Today,
        replan: Option<&'a TodayReplan>,
        accepted: Option<&'a Accepted>,
    ) -> Report<'a> {
        let (before, after) = match replan {
            Some(r) => (r.end_before_s, r.end_after_s),
            None => (day.observed_end_s(), day.observed_end_s()),
        };
        let at = |s: Option<u32>| s.map(clock);
        Report {
            date: day.date,
            at: clock(day.at_s),
            plan_id: day.plan.as_ref().map(|p| p.plan_id),
            fields: day
                .fields
                .iter()
                .map(|f| ReportField {
                    field_id: &f.field_id,
                    team_leader: &f.team_leader,
                    estimated_kg: f.estimated_kg,
                    estimate_grew: f.estimate_grew,
                    picked_kg: f.picked_kg,
                    remaining_kg: f.remaining_kg,
                })
                .collect(),
            teams: day
                .teams
                .iter()
                .map(|t| ReportTeam {
                    team_leader: &t.team_leader,
                    present: t.present.iter().map(|p| p.worker_id.as_str()).collect(),
                    absent: t.absent.iter().map(|p| p.worker_id.as_str()).collect(),
                    rate_kg_per_h: t.rate_kg_per_h,
                    rate_since_start_kg_per_h: t.rate_since_start_kg_per_h,
                    planned_finish: at(t.planned_finish_s),
                    projected_finish: at(t.projected_finish_s),
                })
                .collect(),
            moves: replan.map_or_else(Vec::new, |r| {
                r.moves
                    .iter()
                    .map(|m| ReportMove {
                        worker_id: &m.worker_id,
                        from: &m.from,
                        to: &m.to,
                    })
                    .collect()
            }),
            projected_end_before: at(before),
            projected_end_after: at(after),
            replan,
            accepted,
        }
    }
}

impl Today {
    /// The latest team's projected finish at its observed rate; `None` while a team with work
    /// left has no tray yet.
    pub fn observed_end_s(&self) -> Option<u32> {
        self.teams
            .iter()
            .map(|t| t.projected_finish_s)
            .try_fold(0, |end, s| s.map(|s| end.max(s)))
    }
}

/// Seconds after midnight as a clock time, `11:55`.
pub fn clock(seconds_after_midnight: u32) -> String {
    hours(f64::from(seconds_after_midnight))
}

/// The day so far of `date` at `at_s` (seconds after midnight; `None`: up to the latest scan
/// stored): see the module doc.
pub async fn load(db: &Db, date: NaiveDate, at_s: Option<u32>) -> Result<Today> {
    let planned = day_after::planned(db, date).await?;
    let picking_start_s = settings::picking_start_s(db).await?;
    let mut check_ins = days::check_ins(db, date, date)
        .await?
        .remove(&date)
        .unwrap_or_default();
    let at_s = at_s.unwrap_or_else(|| {
        check_ins
            .iter()
            .map(|c| c.time_s)
            .max()
            .unwrap_or(picking_start_s)
    });
    if at_s >= 86_400 {
        return Err(Error::Invalid(format!(
            "{at_s} s after midnight is not a time of the day"
        )));
    }
    check_ins.retain(|c| c.time_s <= at_s);
    let names = names::worker_names(db).await?;
    let model = worker_model::for_plan_date(db, date).await?;
    let mut today = progress(
        &planned.teams,
        &planned.moves,
        &check_ins,
        picking_start_s,
        at_s,
        &|id| names.of(id).to_owned(),
    );
    today.date = date;
    today.plan = planned.plan;
    let fruit_of = fruits(&planned.teams);
    for worker in &mut today.workers {
        let fruit = fruit_of.get(worker.last_field_id.as_str()).copied();
        worker.modelled_g_per_s = fruit.map(|f| model.speed_g_per_s(&worker.person.worker_id, f));
    }
    Ok(today)
}

fn fruits(teams: &[TeamPlan]) -> HashMap<&str, importers::Fruit> {
    teams
        .iter()
        .flat_map(|t| t.fields.iter().map(|f| (f.field_id.as_str(), f.fruit)))
        .collect()
}

/// The day so far from `teams` as planned and the `check_ins` scanned by `at_s`; pure (the
/// modelled speeds and the date are the caller's to fill in).
pub(crate) fn progress(
    teams: &[TeamPlan],
    moves: &[PlanMove],
    check_ins: &[CheckIn],
    picking_start_s: u32,
    at_s: u32,
    name_of: &dyn Fn(&str) -> String,
) -> Today {
    let person = |id: &str| Person {
        worker_id: id.to_owned(),
        name: name_of(id),
    };
    let leader_of_field: HashMap<&str, usize> = teams
        .iter()
        .enumerate()
        .flat_map(|(t, team)| team.fields.iter().map(move |f| (f.field_id.as_str(), t)))
        .collect();
    let recent_from = at_s
        .saturating_sub(LAST_HOUR_S)
        .max(picking_start_s.min(at_s));
    // Per field: grams, trays, grams in the last hour, the trays' (time, grams).
    #[derive(Default)]
    struct Picked {
        grams: u64,
        trays: u64,
        recent_g: u64,
        scans: Vec<(u32, u64)>,
    }
    let mut by_field: HashMap<&str, Picked> = HashMap::new();
    // Per worker: (latest scan time, its field), trays, grams.
    let mut by_worker: BTreeMap<&str, ((u32, &str), u64, u64)> = BTreeMap::new();
    for c in check_ins {
        let field = by_field.entry(c.field_id.as_str()).or_default();
        field.grams += u64::from(c.weight_g);
        field.trays += 1;
        if c.time_s > recent_from {
            field.recent_g += u64::from(c.weight_g);
        }
        field.scans.push((c.time_s, u64::from(c.weight_g)));
        let worker = by_worker.entry(c.worker_id.as_str()).or_insert((
            (c.time_s, c.field_id.as_str()),
            0,
            0,
        ));
        if (c.time_s, c.field_id.as_str()) > worker.0 {
            worker.0 = (c.time_s, c.field_id.as_str());
        }
        worker.1 += 1;
        worker.2 += u64::from(c.weight_g);
    }
    let planned_in: HashMap<&str, usize> = teams
        .iter()
        .enumerate()
        .flat_map(|(t, team)| team.members.iter().map(move |m| (m.as_str(), t)))
        .collect();
    let sent: HashMap<&str, (usize, u32)> = moves
        .iter()
        .filter_map(|m| {
            let team = teams.iter().position(|t| t.leader == m.team_leader)?;
            Some((m.worker_id.as_str(), (team, m.at_s)))
        })
        .collect();
    // Per worker: the team they pick for now, and whether a re-plan sent them there and they
    // have not scanned since.
    let team_now: BTreeMap<&str, (Option<usize>, bool)> = by_worker
        .iter()
        .map(|(w, ((last_s, field), ..))| {
            if let Some(&(team, at_s)) = sent.get(w)
                && *last_s <= at_s
            {
                return (*w, (Some(team), true));
            }
            let team = leader_of_field
                .get(field)
                .or_else(|| planned_in.get(w))
                .copied();
            (*w, (team, false))
        })
        .collect();
    let kg = |g: u64| g as f64 / 1000.0;
    let elapsed_h = f64::from(at_s.saturating_sub(picking_start_s)) / 3600.0;
    let recent_h = f64::from(at_s - recent_from) / 3600.0;
    let mut fields = Vec::new();
    let mut lines = Vec::new();
    let mut team_days = Vec::new();
    for (t, team) in teams.iter().enumerate() {
        let (mut picked_g, mut remaining_g, mut recent_g) = (0u64, 0u64, 0u64);
        let mut last_scan: Option<u32> = None;
        let team_estimate_g: u64 = team.fields.iter().map(|f| f.estimated_yield_g).sum();
        for field in &team.fields {
            let empty = Picked::default();
            let got = by_field.get(field.field_id.as_str()).unwrap_or(&empty);
            let planned_g = field.estimated_yield_g;
            let estimate_g = if got.grams >= planned_g && got.grams > 0 {
                got.grams + got.recent_g
            } else {
                planned_g
            };
            let left_g = estimate_g - got.grams.min(estimate_g);
            picked_g += got.grams;
            remaining_g += left_g;
            recent_g += got.recent_g;
            last_scan = last_scan.max(got.scans.iter().map(|s| s.0).max());
            fields.push(FieldToday {
                field_id: field.field_id.clone(),
                team_leader: team.leader.clone(),
                estimated_kg: kg(estimate_g),
                planned_kg: kg(planned_g),
                estimate_grew: estimate_g > planned_g,
                picked_kg: kg(got.grams),
                remaining_kg: kg(left_g),
                trays: got.trays,
            });
            let mut scans = got.scans.clone();
            scans.sort_unstable();
            // One point per tray would be thousands a field by noon: the kg picked at the last
            // tray of each few minutes draws the same line.
            let mut picked = vec![(picking_start_s.min(at_s), 0.0)];
            let mut sum = 0;
            for (i, &(time, g)) in scans.iter().enumerate() {
                sum += g;
                let last_of_its_span = scans
                    .get(i + 1)
                    .is_none_or(|next| next.0 / LINE_STEP_S != time / LINE_STEP_S);
                if last_of_its_span {
                    picked.push((time, kg(sum)));
                }
            }
            let planned = team
                .ept_s
                .filter(|e| e.is_finite() && team_estimate_g > 0)
                .map(|ept| {
                    let end = picking_start_s
                        + (ept * planned_g as f64 / team_estimate_g as f64).round() as u32;
                    [(picking_start_s, 0.0), (end, kg(planned_g))]
                });
            lines.push(FieldLine {
                field_id: field.field_id.clone(),
                picked,
                planned,
            });
        }
        let rate_since_start = if elapsed_h > 0.0 {
            kg(picked_g) / elapsed_h
        } else {
            0.0
        };
        let rate_last_hour = if recent_h > 0.0 {
            kg(recent_g) / recent_h
        } else {
            0.0
        };
        let pace = if rate_last_hour > 0.0 {
            rate_last_hour
        } else {
            rate_since_start
        };
        let projected_finish_s = if remaining_g == 0 {
            last_scan.or(Some(at_s))
        } else if pace > 0.0 {
            Some(at_s + (kg(remaining_g) / pace * 3600.0).round() as u32)
        } else {
            None
        };
        let present: Vec<Person> = team_now
            .iter()
            .filter(|(_, (team, _))| *team == Some(t))
            .map(|(w, _)| person(w))
            .collect();
        let sent_here: Vec<Person> = team_now
            .iter()
            .filter(|(_, (team, sent))| *team == Some(t) && *sent)
            .map(|(w, _)| person(w))
            .collect();
        let absent: Vec<Person> = team
            .members
            .iter()
            .filter(|m| !by_worker.contains_key(m.as_str()))
            .map(|m| person(m))
            .collect();
        team_days.push(TeamToday {
            team_leader: team.leader.clone(),
            present,
            sent_here,
            absent,
            rate_kg_per_h: rate_last_hour,
            rate_since_start_kg_per_h: rate_since_start,
            picked_kg: kg(picked_g),
            remaining_kg: kg(remaining_g),
            planned_finish_s: team
                .ept_s
                .filter(|e| e.is_finite())
                .map(|ept| picking_start_s + ept.round() as u32),
            projected_finish_s,
        });
    }
    let fruit_of = fruits(teams);
    let fruit_check_ins: Vec<FruitCheckIn> = check_ins
        .iter()
        .filter_map(|c| {
            Some(FruitCheckIn {
                worker_id: c.worker_id.clone(),
                fruit: *fruit_of.get(c.field_id.as_str())?,
                date: c.date,
                time_s: c.time_s,
                weight_g: c.weight_g,
            })
        })
        .collect();
    let mut speed_today: HashMap<String, f64> = HashMap::new();
    for day in picking_days(&fruit_check_ins) {
        if let Some(speed) = day.speed_g_per_s() {
            speed_today.insert(day.worker_id.clone(), speed);
        }
    }
    let workers = by_worker
        .iter()
        .map(|(w, ((_, field), trays, grams))| WorkerToday {
            person: person(w),
            last_field_id: (*field).to_owned(),
            team_leader: team_now[w].0.map(|t| teams[t].leader.clone()),
            trays: *trays,
            kg: kg(*grams),
            speed_today_g_per_s: speed_today.get(*w).copied(),
            modelled_g_per_s: None,
        })
        .collect();
    Today {
        date: NaiveDate::MIN,
        at_s,
        plan: None,
        picking_start_s,
        fields,
        teams: team_days,
        workers,
        lines,
    }
}

/// The live model for `date` with the day's trays by `today.at_s` added as one more picking
/// day: the model's own update (see the module doc).
async fn updated_model(db: &Db, today: &Today, teams: &[TeamPlan]) -> Result<WorkerModel> {
    let mut tallies = speed_tallies::tallies(db, Some(today.date)).await?;
    let fruit_of = fruits(teams);
    let check_ins: Vec<FruitCheckIn> = days::check_ins(db, today.date, today.date)
        .await?
        .remove(&today.date)
        .unwrap_or_default()
        .into_iter()
        .filter(|c| c.time_s <= today.at_s)
        .filter_map(|c| {
            Some(FruitCheckIn {
                fruit: *fruit_of.get(c.field_id.as_str())?,
                worker_id: c.worker_id,
                date: c.date,
                time_s: c.time_s,
                weight_g: c.weight_g,
            })
        })
        .collect();
    for day in picking_days(&check_ins) {
        tallies.add(&day);
    }
    let overrides = worker_model::overrides(db).await?;
    WorkerModelParams::new()
        .fit_measured(&tallies.measured(), &overrides)
        .map_err(|e| Error::Invalid(e.to_string()))
}

/// The pace of a team's fields today: its observed rate (the last hour's, else since the
/// start) over the summed modelled speeds of those picking there (not those a re-plan just
/// sent, who have not picked there yet), at the fruit of its first field with fruit left;
/// between a third and three times; 1 without a rate or a speed to compare. It carries what
/// the model cannot know — a thin crop, heat, a long walk to the station — to everyone who
/// picks there, movers too, and makes the re-plan's finish without moves the team's projected
/// finish.
fn pace(team: &TeamToday, work: &TeamWork, model: &WorkerModel) -> f64 {
    let observed_kg_per_h = if team.rate_kg_per_h > 0.0 {
        team.rate_kg_per_h
    } else {
        team.rate_since_start_kg_per_h
    };
    let Some(fruit) = work
        .fields
        .iter()
        .find(|f| f.estimated_yield_g > 0)
        .or(work.fields.first())
        .map(|f| f.fruit)
    else {
        return 1.0;
    };
    let modelled_g_per_s: f64 = team
        .present
        .iter()
        .filter(|p| !team.sent_here.contains(p))
        .map(|p| model.speed_g_per_s(&p.worker_id, fruit))
        .sum();
    if observed_kg_per_h > 0.0 && modelled_g_per_s > 0.0 {
        (observed_kg_per_h / 3.6 / modelled_g_per_s).clamp(1.0 / 3.0, 3.0)
    } else {
        1.0
    }
}

/// Re-plans the rest of `today`: the remaining kg per field, the workers present in the teams
/// they pick for now, their speeds updated with today's trays, each move costing
/// `move_minutes`, at most `max_moves` of them (`planning::replan`).
pub async fn replan(
    db: &Db,
    today: &Today,
    move_minutes: u32,
    max_moves: usize,
) -> Result<TodayReplan> {
    let planned = day_after::planned(db, today.date).await?;
    let model = updated_model(db, today, &planned.teams).await?;
    let remaining: HashMap<&str, f64> = today
        .fields
        .iter()
        .map(|f| (f.field_id.as_str(), f.remaining_kg))
        .collect();
    let work: Vec<TeamWork> = planned
        .teams
        .iter()
        .map(|t| TeamWork {
            team_leader: t.leader.clone(),
            fields: t
                .fields
                .iter()
                .map(|f| FieldWork {
                    estimated_yield_g: (remaining.get(f.field_id.as_str()).copied().unwrap_or(0.0)
                        * 1000.0)
                        .round() as u64,
                    ..f.clone()
                })
                .collect(),
        })
        .collect();
    let members: Vec<Vec<String>> = today
        .teams
        .iter()
        .map(|t| t.present.iter().map(|p| p.worker_id.clone()).collect())
        .collect();
    let pace: Vec<f64> = today
        .teams
        .iter()
        .zip(&work)
        .map(|(team, work)| pace(team, work, &model))
        .collect();
    let move_cost_s = f64::from(move_minutes) * 60.0;
    let found = tokio::task::spawn_blocking(move || {
        planning::replan(&work, &members, &model, &pace, move_cost_s, max_moves)
    })
    .await
    .map_err(|e| Error::Invalid(format!("re-planning stopped: {e}")))?;
    let at = |s: f64| s.is_finite().then(|| today.at_s + s.round() as u32);
    let names: BTreeMap<&str, &str> = today
        .workers
        .iter()
        .map(|w| (w.person.worker_id.as_str(), w.person.name.as_str()))
        .collect();
    let leader = |t: usize| today.teams[t].team_leader.clone();
    Ok(TodayReplan {
        move_minutes,
        max_moves,
        moves: found
            .moves
            .iter()
            .map(|m| TodayMove {
                name: names
                    .get(m.worker_id.as_str())
                    .map_or_else(|| m.worker_id.clone(), |n| (*n).to_owned()),
                worker_id: m.worker_id.clone(),
                from: leader(m.from),
                to: leader(m.to),
            })
            .collect(),
        finish_before_s: found.finish_before_s.iter().map(|&s| at(s)).collect(),
        finish_after_s: found.finish_after_s.iter().map(|&s| at(s)).collect(),
        end_before_s: at(found.end_before_s()),
        end_after_s: at(found.end_after_s()),
        stopped_early: found.stopped_early,
    })
}

/// The most moves one re-plan may propose or one acceptance make: more than a farm sends
/// across its fields at once.
pub const MOST_MOVES: usize = 200;

/// What accepting a re-plan did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Accepted {
    /// The new published version.
    pub plan_id: i64,
    /// The version it replaced (kept, superseded).
    pub superseded: i64,
    /// What moved, in words (as the audit trail has it).
    pub detail: String,
}

/// Accepts `moves` (worker id, the team leader they go to) on `date`'s published plan: a new
/// published version with the moved workers in their new teams and the fields' estimates as
/// grown by the day so far (`today`), rescored; the earlier version is kept, superseded, and
/// the audit trail records it as `actor`'s. All of it or nothing: a move naming a team not in
/// the plan, or a worker neither in it nor scanned today, changes nothing and says which.
pub async fn accept(
    db: &Db,
    today: &Today,
    moves: &[(String, String)],
    actor: &str,
) -> Result<Accepted> {
    let date = today.date;
    if moves.is_empty() {
        return Err(Error::Invalid("there are no moves to accept".into()));
    }
    if moves.len() > MOST_MOVES {
        return Err(Error::Invalid(format!(
            "{} moves at once is more than the {MOST_MOVES} a re-plan may make",
            moves.len()
        )));
    }
    let plan_id = crate::db::teams::published_plan_on(db, date)
        .await?
        .ok_or_else(|| {
            Error::Invalid(format!(
                "{date} has no published plan: publish the day's plan before re-planning it"
            ))
        })?;
    let stored = crate::db::plans::load(db, plan_id)
        .await?
        .ok_or_else(|| Error::Conflict(format!("plan #{plan_id} is gone")))?;
    let teams = &stored.plan.teams;
    let mut members: Vec<Vec<String>> = teams
        .iter()
        .map(|t| t.workers.iter().map(|w| w.worker_id.clone()).collect())
        .collect();
    let scanned: std::collections::BTreeSet<&str> = today
        .workers
        .iter()
        .map(|w| w.person.worker_id.as_str())
        .collect();
    let name_of: HashMap<&str, &str> = today
        .workers
        .iter()
        .map(|w| (w.person.worker_id.as_str(), w.person.name.as_str()))
        .collect();
    let mut said = Vec::new();
    for (worker, to) in moves {
        let target = teams
            .iter()
            .position(|t| &t.team_leader == to)
            .ok_or_else(|| {
                Error::Invalid(format!(
                    "plan #{plan_id} has no team of {to}: nothing was changed"
                ))
            })?;
        let from = members.iter().position(|m| m.contains(worker));
        if from.is_none() && !scanned.contains(worker.as_str()) {
            return Err(Error::Invalid(format!(
                "{worker} is neither in plan #{plan_id} nor scanned on {date}: nothing was changed"
            )));
        }
        if from == Some(target) {
            continue;
        }
        if let Some(from) = from {
            members[from].retain(|m| m != worker);
        }
        members[target].push(worker.clone());
        let name = name_of.get(worker.as_str()).copied().unwrap_or(worker);
        said.push(format!(
            "{name} ({worker}) from {} to {to}",
            from.map_or("no team", |f| teams[f].team_leader.as_str())
        ));
    }
    if said.is_empty() {
        return Err(Error::Invalid(
            "every worker is in that team already: nothing was changed".into(),
        ));
    }
    if let Some(empty) = members.iter().position(Vec::is_empty) {
        return Err(Error::Invalid(format!(
            "the moves leave the team of {} empty: nothing was changed",
            teams[empty].team_leader
        )));
    }
    for team in &mut members {
        team.sort();
    }
    let grown: HashMap<&str, f64> = today
        .fields
        .iter()
        .map(|f| (f.field_id.as_str(), f.estimated_kg))
        .collect();
    let work: Vec<TeamWork> = teams
        .iter()
        .map(|t| TeamWork {
            team_leader: t.team_leader.clone(),
            fields: t
                .fields
                .iter()
                .map(|f| FieldWork {
                    estimated_yield_g: grown
                        .get(f.field_id.as_str())
                        .map_or(f.estimated_yield_g, |kg| {
                            f.estimated_yield_g.max((kg * 1000.0).round() as u64)
                        }),
                    ..f.clone()
                })
                .collect(),
        })
        .collect();
    let pay = settings::pay_rates_on(db, date).await?;
    let plan = crate::planner::rescore(db, &stored.plan, work, members, pay).await?;
    let detail = format!("moved {}", said.join("; "));
    // The earlier re-plans' moves still in effect, and these.
    let mut in_effect: Vec<PlanMove> = crate::db::plans::moves_of(db, plan_id)
        .await?
        .into_iter()
        .filter(|m| !moves.iter().any(|(w, _)| *w == m.worker_id))
        .collect();
    in_effect.extend(moves.iter().map(|(worker_id, to)| PlanMove {
        worker_id: worker_id.clone(),
        team_leader: to.clone(),
        at_s: today.at_s,
    }));
    let new_id =
        crate::db::plans::publish_replan(db, &stored, &plan, &in_effect, &detail, actor).await?;
    Ok(Accepted {
        plan_id: new_id,
        superseded: plan_id,
        detail,
    })
}

#[cfg(test)]
mod tests;
