//! The public entry points: allocate workers with a method, score an allocation, plan a day.

use std::time::Duration;

use chrono::NaiveDate;
use serde::{Deserialize, Serialize};

use super::bound::{Relaxation, relax};
use super::lower_bound::lower_bound_s;
use super::metrics::{Bounds, Metrics, PayRates, metrics};
use super::optimise::{Budget, DEFAULT_BUDGET, DEFAULT_EVALUATIONS, SearchOutcome, optimise};
use super::roster::Roster;
use super::round_robin::{Preference, deal};
use super::smoothing::{CandidateRule, smooth};
use super::{DataMode, FieldWork, PlanError, SpeedModel, TeamWork};

/// Where a day's teams come from: the farm's own, one of the four variants (§4.3), or RR3
/// optimised (issue 13).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The teams the farm deployed, from its check-ins.
    Actual,
    /// Standard round robin (§3.2.1.1).
    Rr0,
    /// Repaired round robin (§3.2.1.2).
    Rr1,
    /// RR0 then Δept-smoothing, moving the candidate that reduces Δept most (§3.2.2.1).
    Rr2,
    /// RR1 then smoothing with the repaired (§3.2.2.2) and balanced (§3.2.2.3) choice.
    Rr3,
    /// RR3's teams improved by a search for the lowest execution time (not in the paper; see
    /// `optimise`).
    Opt,
}

impl Method {
    /// Every method, in the paper's order, then ours.
    pub const ALL: [Method; 6] = [
        Method::Actual,
        Method::Rr0,
        Method::Rr1,
        Method::Rr2,
        Method::Rr3,
        Method::Opt,
    ];

    /// The lower-case name used on the command line and in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Actual => "actual",
            Method::Rr0 => "rr0",
            Method::Rr1 => "rr1",
            Method::Rr2 => "rr2",
            Method::Rr3 => "rr3",
            Method::Opt => "opt",
        }
    }

    /// Reads a method name, case-insensitively.
    pub fn parse(text: &str) -> Option<Method> {
        let name = text.trim().to_ascii_lowercase();
        Method::ALL.into_iter().find(|m| m.as_str() == name)
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Settings of planning and scoring.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PlanOptions {
    /// Historic or live data (changes RR0, §4.3).
    pub mode: DataMode,
    /// Pay rules for the top-up cost.
    pub pay: PayRates,
    /// The most workers smoothing may move; `None` means workers × teams, enough for every
    /// worker to change team once per other team.
    pub max_moves: Option<usize>,
    /// How long `opt` may search; `None` means [`DEFAULT_BUDGET`]. A safety cap: it cuts the search short
    /// (the plan then says it stopped early) only on a slow or overloaded machine.
    pub opt_budget: Option<Duration>,
    /// How many evaluations `opt` may make; `None` means [`DEFAULT_EVALUATIONS`]. The search
    /// stops there at the latest (and says it stopped early), so the plan is the same every
    /// run unless the wall-clock cap cut it first.
    pub opt_evaluations: Option<u64>,
}

/// Who is in which team: `members[i]` are the workers of the day's `teams[i]`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Allocation {
    /// Worker ids per team, each list sorted.
    pub members: Vec<Vec<String>>,
}

/// One worker in a planned team.
///
/// In JSON the id is `worker_id`, as everywhere else; the key `worker` it had before (the
/// same value) is written too for one release, for the farms' scripts that read it
/// (README, "The plans API"), and is then dropped.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedWorker {
    /// The worker's id.
    pub worker_id: String,
    /// The expertise level at the team's fruit (the lowest when the team picks several).
    pub fruit_level: i8,
    /// The modelled speed at the team's fruit (the mean when the team picks several), g/s.
    pub speed_g_per_s: f64,
}

impl Serialize for PlannedWorker {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut worker = serializer.serialize_struct("PlannedWorker", 4)?;
        worker.serialize_field("worker_id", &self.worker_id)?;
        worker.serialize_field("worker", &self.worker_id)?;
        worker.serialize_field("fruit_level", &self.fruit_level)?;
        worker.serialize_field("speed_g_per_s", &self.speed_g_per_s)?;
        worker.end()
    }
}

/// One team of a plan.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlannedTeam {
    /// The team leader.
    pub team_leader: String,
    /// The fields the team picks.
    pub fields: Vec<FieldWork>,
    /// The members, by id.
    pub workers: Vec<PlannedWorker>,
    /// The team's estimated picking time, in seconds (Eq. 1 summed over its fields).
    pub ept_s: f64,
}

/// A scored day: the teams and their metrics.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// The picking date.
    pub date: NaiveDate,
    /// Where the teams came from.
    pub method: Method,
    /// The teams, in the order given.
    pub teams: Vec<PlannedTeam>,
    /// The metrics of §4.2, all from the same model.
    pub metrics: Metrics,
    /// What `opt`'s search did (none for the other methods).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchOutcome>,
}

/// Puts every one of `workers` in exactly one of `teams` with `method` (RR0–RR3).
pub fn allocate<M: SpeedModel + ?Sized>(
    method: Method,
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
    options: &PlanOptions,
) -> Result<Allocation, PlanError> {
    let roster = Roster::new(teams, workers.iter().map(String::as_str), model)?;
    // `opt` starts from the relaxation and stops at its bound; the others do not read it.
    let (relaxation, rr3_members) = if method == Method::Opt {
        // Its bound only stops the search here: the LP bound is left out.
        day_relaxation(&roster, options, 0.0)
    } else {
        (Relaxation::none(), None)
    };
    let (members, _) = allocate_on(
        &roster,
        method,
        &relaxation,
        rr3_members.as_deref(),
        options,
    )?;
    Ok(allocation_of(&roster, &members))
}

/// Allocates with `method` and scores the result.
pub fn plan<M: SpeedModel + ?Sized>(
    date: NaiveDate,
    method: Method,
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
    options: &PlanOptions,
) -> Result<Plan, PlanError> {
    plan_each(date, &[method], teams, workers, model, options)
        .pop()
        .expect("one plan per method")
}

/// Plans the day by each of `methods` (RR0–RR3, `opt`), as [`plan`] does one by one but with
/// one pair of lower bounds for them all (they depend only on the day's workers and fields);
/// one result per method, in order.
pub fn plan_each<M: SpeedModel + ?Sized>(
    date: NaiveDate,
    methods: &[Method],
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
    options: &PlanOptions,
) -> Vec<Result<Plan, PlanError>> {
    plan_each_and_score(date, methods, teams, workers, model, options, None).0
}

/// [`plan_each`], and `scored` — another allocation of the day's teams with its method (the
/// farm's own, of the workers who came) — scored against the same relaxation's weights
/// ([`Relaxation::bound_for`]) instead of relaxing the day again; as [`score`] when the
/// day's workers cannot be planned.
#[allow(clippy::type_complexity)]
pub fn plan_each_and_score<M: SpeedModel + ?Sized>(
    date: NaiveDate,
    methods: &[Method],
    teams: &[TeamWork],
    workers: &[String],
    model: &M,
    options: &PlanOptions,
    scored_too: Option<(Method, &Allocation)>,
) -> (
    Vec<Result<Plan, PlanError>>,
    Option<Result<Plan, PlanError>>,
) {
    let day = Roster::new(teams, workers.iter().map(String::as_str), model).and_then(|roster| {
        let lp_s = lower_bound_s(&roster)?;
        let (relaxation, rr3_members) = day_relaxation(&roster, options, lp_s);
        Ok((lp_s, relaxation, rr3_members, roster))
    });
    let (lp_s, relaxation, rr3_members, roster) = match day {
        Ok(day) => day,
        Err(error) => {
            let other = scored_too
                .map(|(method, allocation)| score(date, method, teams, allocation, model, options));
            return (methods.iter().map(|_| Err(error.clone())).collect(), other);
        }
    };
    let plans = methods
        .iter()
        .map(|&method| {
            let (members, search) = allocate_on(
                &roster,
                method,
                &relaxation,
                rr3_members.as_deref(),
                options,
            )?;
            Ok(Plan {
                search,
                ..scored(
                    date,
                    method,
                    &roster,
                    &members,
                    lp_s,
                    &relaxation,
                    &options.pay,
                )
            })
        })
        .collect();
    let other = scored_too.map(|(method, allocation)| {
        let (roster, members) = allocation_roster(teams, allocation, model)?;
        let lp_s = lower_bound_s(&roster)?;
        Ok(scored(
            date,
            method,
            &roster,
            &members,
            lp_s,
            &relaxation,
            &options.pay,
        ))
    });
    (plans, other)
}

/// Scores any allocation of the day (the farm's own, or one edited by hand) with the model.
/// The lower bound is over the allocation's workers.
pub fn score<M: SpeedModel + ?Sized>(
    date: NaiveDate,
    method: Method,
    teams: &[TeamWork],
    allocation: &Allocation,
    model: &M,
    options: &PlanOptions,
) -> Result<Plan, PlanError> {
    let (roster, members) = allocation_roster(teams, allocation, model)?;
    score_on(date, method, &roster, &members, options)
}

/// The roster of an allocation's workers, and its members as indices.
fn allocation_roster<'a, M: SpeedModel + ?Sized>(
    teams: &'a [TeamWork],
    allocation: &'a Allocation,
    model: &M,
) -> Result<(Roster<'a>, Vec<Vec<usize>>), PlanError> {
    if allocation.members.len() != teams.len() {
        return Err(PlanError::AllocationShape {
            got: allocation.members.len(),
            want: teams.len(),
        });
    }
    let workers = allocation.members.iter().flatten().map(String::as_str);
    let roster = Roster::new(teams, workers, model)?;
    let members = allocation
        .members
        .iter()
        .map(|team| team.iter().filter_map(|w| roster.worker_index(w)).collect())
        .collect();
    Ok((roster, members))
}

/// The members of each team by `method`, and what `opt`'s search did; `opt` starts from the
/// day's `relaxation` and stops at its bound; `rr3_members` are RR3's teams when already
/// dealt (the relaxation's limit needs them), else they are dealt here.
fn allocate_on(
    roster: &Roster,
    method: Method,
    relaxation: &Relaxation,
    rr3_members: Option<&[Vec<usize>]>,
    options: &PlanOptions,
) -> Result<(Vec<Vec<usize>>, Option<SearchOutcome>), PlanError> {
    let (workers, teams) = (roster.workers.len(), roster.teams.len());
    if workers < teams {
        return Err(PlanError::TooFewWorkers { workers, teams });
    }
    let members = match method {
        Method::Actual => return Err(PlanError::NotAnAllocationMethod(method)),
        Method::Rr0 => deal(roster, historic(options)),
        Method::Rr1 => deal(roster, &repaired(options)),
        Method::Rr2 => {
            let mut members = deal(roster, historic(options));
            smooth(
                roster,
                &mut members,
                CandidateRule::MostReduction,
                max_moves(roster, options),
            );
            members
        }
        Method::Rr3 | Method::Opt => {
            let mut members = rr3_members.map_or_else(|| rr3(roster, options), <[_]>::to_vec);
            if method == Method::Opt {
                let unskilled = opt_limit(roster, &members);
                let budget = Budget {
                    wall: options.opt_budget.unwrap_or(DEFAULT_BUDGET),
                    evaluations: options.opt_evaluations.unwrap_or(DEFAULT_EVALUATIONS),
                };
                let search = optimise(roster, &mut members, unskilled, relaxation, budget);
                return Ok((members, Some(search)));
            }
            members
        }
    };
    Ok((members, None))
}

/// RR0's preferences: on historic data, teams whose fruit the worker picked (§4.3).
fn historic(options: &PlanOptions) -> &'static [Preference] {
    match options.mode {
        DataMode::Historic => &[Preference::Picked],
        DataMode::Live => &[],
    }
}

/// The repaired deal's preferences: skilled, then (historic) picked (§3.2.1.2).
fn repaired(options: &PlanOptions) -> Vec<Preference> {
    std::iter::once(Preference::Skilled)
        .chain(historic(options).iter().copied())
        .collect()
}

/// The most moves smoothing may make.
fn max_moves(roster: &Roster, options: &PlanOptions) -> usize {
    options
        .max_moves
        .unwrap_or(roster.workers.len() * roster.teams.len())
}

/// RR3's teams: the repaired deal, then the repaired and balanced smoothing (§3.2.2.3).
fn rr3(roster: &Roster, options: &PlanOptions) -> Vec<Vec<usize>> {
    let mut members = deal(roster, &repaired(options));
    smooth(
        roster,
        &mut members,
        CandidateRule::RepairedBalanced,
        max_moves(roster, options),
    );
    members
}

/// The most workers `opt` may place on teams whose fruits they have no data for: as many as
/// RR3's `members` do. A team RR3 left empty (a tiny day) never finishes: staffing it may
/// take a worker new to its fruit, so each such team allows one more.
fn opt_limit(roster: &Roster, members: &[Vec<usize>]) -> usize {
    let empty = members.iter().filter(|m| m.is_empty()).count();
    unskilled_count(roster, members) + empty
}

/// The day relaxed under `opt`'s rules ([`opt_limit`] of RR3's teams; no team empty): its
/// bound holds for every plan that keeps them, and, without the limit's price, for every
/// allocation ([`Relaxation::bound_for`]). A day too small to deal is relaxed without the
/// limit. The day's LP bound `lp_s` holds for every allocation too, so the bound is at
/// least that. Also RR3's teams, dealt for the limit.
fn day_relaxation(
    roster: &Roster,
    options: &PlanOptions,
    lp_s: f64,
) -> (Relaxation, Option<Vec<Vec<usize>>>) {
    let rr3_members = (roster.workers.len() >= roster.teams.len()).then(|| rr3(roster, options));
    let limit = rr3_members.as_ref().map(|m| opt_limit(roster, m));
    let mut relaxation = relax(roster, limit);
    relaxation.bound_s = relaxation.bound_s.max(lp_s);
    (relaxation, rr3_members)
}

/// Workers on a team whose fruits they have no data for.
fn unskilled_count(roster: &Roster, members: &[Vec<usize>]) -> usize {
    members
        .iter()
        .enumerate()
        .map(|(team, m)| m.iter().filter(|&&w| !roster.skilled(w, team)).count())
        .sum()
}

fn allocation_of(roster: &Roster, members: &[Vec<usize>]) -> Allocation {
    Allocation {
        members: members
            .iter()
            .map(|team| team.iter().map(|&w| roster.workers[w].to_owned()).collect())
            .collect(),
    }
}

fn score_on(
    date: NaiveDate,
    method: Method,
    roster: &Roster,
    members: &[Vec<usize>],
    options: &PlanOptions,
) -> Result<Plan, PlanError> {
    let lp_s = lower_bound_s(roster)?;
    let (relaxation, _) = day_relaxation(roster, options, lp_s);
    Ok(scored(
        date,
        method,
        roster,
        members,
        lp_s,
        &relaxation,
        &options.pay,
    ))
}

/// The plan of `members` with the day's LP bound and relaxation already computed.
fn scored(
    date: NaiveDate,
    method: Method,
    roster: &Roster,
    members: &[Vec<usize>],
    lp_s: f64,
    relaxation: &Relaxation,
    pay: &PayRates,
) -> Plan {
    // The LP bound holds for every allocation too: where the relaxation's weights without
    // the limit's price give less (a plan that breaks `opt`'s limit), it is the better bound.
    let bounds = Bounds {
        lp_s,
        best_s: relaxation.bound_for(roster, members).max(lp_s),
    };
    let teams = roster
        .teams
        .iter()
        .zip(members)
        .enumerate()
        .map(|(team, (work, m))| PlannedTeam {
            team_leader: work.team_leader.clone(),
            fields: work.fields.clone(),
            workers: m
                .iter()
                .map(|&w| PlannedWorker {
                    worker_id: roster.workers[w].to_owned(),
                    fruit_level: roster.team_level(w, team),
                    speed_g_per_s: roster.team_speed(w, team),
                })
                .collect(),
            ept_s: roster.ept_s(team, &roster.speed_sums(m)),
        })
        .collect();
    Plan {
        date,
        method,
        teams,
        metrics: metrics(roster, members, bounds, pay),
        search: None,
    }
}

#[cfg(test)]
mod tests;
