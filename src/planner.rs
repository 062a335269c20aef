//! A date's plan from the stored data and a manager's edits, shared by `harvest plan`, the
//! Plan pages and the plans API: check the edits against the evening's sheet and the week's
//! list, generate a draft (the chosen method plus every other method's metrics on the same
//! input), move a worker between a draft's teams and rescore it, publish.

use std::collections::{BTreeMap, BTreeSet};
use std::time::Duration;

use chrono::NaiveDate;

use crate::db::days::{self, FieldEstimate};
use crate::db::plans::{self, MethodMetrics, PlanBasis, PlanStatus, StoredPlan};
use crate::db::{Db, settings, worker_model};
use crate::error::{Error, Result};
use crate::format::hours;
use crate::planning::{
    Allocation, DataMode, FieldWork, Method, Metrics, PayRates, Plan, PlanOptions, SearchOutcome,
    TeamWork, plan_each, score,
};
use crate::workforce::WorkerModel;

/// The allocation methods a manager may plan with, in the paper's order.
pub const METHODS: [Method; 5] = [
    Method::Rr0,
    Method::Rr1,
    Method::Rr2,
    Method::Rr3,
    Method::Opt,
];

/// What a manager changed about the evening's sheet before generating.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Edits {
    /// The method to plan with; `None`: the method whose plan has the lowest execution time
    /// (the first in [`METHODS`] order on a tie).
    pub method: Option<Method>,
    /// Estimated yields (grams) replacing the sheet's, by field id.
    pub yields_g: BTreeMap<String, u64>,
    /// Team leaders replacing the sheet's, by field id.
    pub team_leaders: BTreeMap<String, String>,
    /// Workers of the week's list who will not come.
    pub absent: BTreeSet<String>,
}

impl Edits {
    /// No edits: the sheet as it is, planned with `method` (`None`: the fastest plan).
    pub fn new(method: Option<Method>) -> Edits {
        Edits {
            method,
            yields_g: BTreeMap::new(),
            team_leaders: BTreeMap::new(),
            absent: BTreeSet::new(),
        }
    }
}

/// Which input a problem is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ProblemAt {
    /// A field's estimated yield (or the field itself).
    Yield(String),
    /// A field's team leader.
    TeamLeader(String),
    /// The absences or the week's list.
    Absent,
    /// The method.
    Method,
    /// The day as a whole.
    Day,
}

/// Why the edits cannot be planned, said to the person who made them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    /// The input it is about.
    pub at: ProblemAt,
    /// What is wrong and what to do.
    pub message: String,
}

impl Problem {
    fn new(at: ProblemAt, message: impl Into<String>) -> Problem {
        Problem {
            at,
            message: message.into(),
        }
    }
}

/// What a date can be planned from: the evening's sheet and the week's list.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DayBasis {
    /// The picking date.
    pub date: NaiveDate,
    /// The date's yield estimates, by field id.
    pub fields: Vec<FieldEstimate>,
    /// The workers on the week's list marked available, sorted.
    pub listed: Vec<String>,
}

/// Reads what `date` can be planned from.
pub async fn day_basis(db: &Db, date: NaiveDate) -> Result<DayBasis> {
    Ok(DayBasis {
        date,
        fields: days::estimates(db, date).await?,
        listed: days::listed_workers(db, date).await?,
    })
}

impl DayBasis {
    /// The teams' work (fields grouped by their team leader, teams and fields sorted as
    /// [`days::team_work`] sorts them) and the available workers, or every problem found.
    pub fn input(
        &self,
        edits: &Edits,
    ) -> std::result::Result<(Vec<TeamWork>, Vec<String>), Vec<Problem>> {
        let date = self.date;
        let mut problems = Vec::new();
        if self.fields.is_empty() {
            problems.push(Problem::new(
                ProblemAt::Day,
                format!("no yield estimates for {date}: import yields_{date}.csv (on the Imports page or with harvest import) first"),
            ));
        }
        if edits.method == Some(Method::Actual) {
            problems.push(Problem::new(
                ProblemAt::Method,
                "the actual teams come from the check-ins; plan with rr0, rr1, rr2, rr3 or opt",
            ));
        }
        let known: BTreeSet<&str> = self.fields.iter().map(|f| f.field_id.as_str()).collect();
        for field in edits
            .yields_g
            .keys()
            .filter(|f| !known.contains(f.as_str()))
        {
            problems.push(Problem::new(
                ProblemAt::Yield(field.clone()),
                format!("field {field} has no yield estimate for {date}"),
            ));
        }
        for field in edits
            .team_leaders
            .keys()
            .filter(|f| !known.contains(f.as_str()))
        {
            problems.push(Problem::new(
                ProblemAt::TeamLeader(field.clone()),
                format!("field {field} has no yield estimate for {date}"),
            ));
        }
        let mut teams: BTreeMap<String, Vec<FieldWork>> = BTreeMap::new();
        for field in &self.fields {
            let id = &field.field_id;
            let Some(fruit) = field.fruit else {
                problems.push(Problem::new(
                    ProblemAt::Yield(id.clone()),
                    format!("field {id} has no fruit yet: import a field map that gives it"),
                ));
                continue;
            };
            let leader = edits
                .team_leaders
                .get(id)
                .map(|t| t.trim().to_owned())
                .or_else(|| field.team_leader.clone())
                .unwrap_or_default();
            if leader.is_empty() {
                problems.push(Problem::new(
                    ProblemAt::TeamLeader(id.clone()),
                    format!("field {id} is in no team: enter the team leader who picks it"),
                ));
                continue;
            }
            teams.entry(leader).or_default().push(FieldWork {
                field_id: id.clone(),
                fruit,
                estimated_yield_g: edits
                    .yields_g
                    .get(id)
                    .copied()
                    .unwrap_or(field.estimated_yield_g),
            });
        }
        if self.listed.is_empty() {
            problems.push(Problem::new(
                ProblemAt::Absent,
                format!(
                    "no workers are listed as available for the week of {}: import that week's worker list first",
                    days::week_start(date)
                ),
            ));
        }
        let listed: BTreeSet<&str> = self.listed.iter().map(String::as_str).collect();
        for worker in edits.absent.iter().filter(|w| !listed.contains(w.as_str())) {
            problems.push(Problem::new(
                ProblemAt::Absent,
                format!("{worker} is not on the week's worker list"),
            ));
        }
        let workers: Vec<String> = self
            .listed
            .iter()
            .filter(|w| !edits.absent.contains(*w))
            .cloned()
            .collect();
        if problems.is_empty() && workers.len() < teams.len() {
            problems.push(Problem::new(
                ProblemAt::Absent,
                format!(
                    "{} workers cannot staff {} teams",
                    workers.len(),
                    teams.len()
                ),
            ));
        }
        if !problems.is_empty() {
            return Err(problems);
        }
        let teams = TeamWork::by_team_leader(teams);
        Ok((teams, workers))
    }
}

/// A generated draft.
#[derive(Clone, Debug, PartialEq)]
pub struct Generated {
    /// The stored draft's id.
    pub plan_id: i64,
    /// The plan by the chosen method.
    pub plan: Plan,
    /// Every method's metrics on the same input, the chosen one included.
    pub comparison: Vec<MethodMetrics>,
}

/// The live worker model for planning `date`: only the check-ins before it (§4.1.1).
pub async fn model_for(db: &Db, date: NaiveDate) -> Result<WorkerModel> {
    worker_model::for_plan_date(db, date).await
}

fn options(pay: PayRates) -> PlanOptions {
    PlanOptions {
        mode: DataMode::Live,
        pay,
        ..PlanOptions::default()
    }
}

/// [`generate_at_rates`] at the farm's stored pay rates (`db::settings`).
pub async fn generate(
    db: &Db,
    basis: &DayBasis,
    edits: &Edits,
    opt_budget: Duration,
    actor: &str,
) -> Result<Generated> {
    let pay = settings::pay_rates_on(db, basis.date).await?;
    generate_at_rates(db, basis, edits, pay, opt_budget, actor).await
}

/// Plans `date` with `edits` (checked by [`DayBasis::input`] first) by every method, the
/// top-up cost at `pay`, `opt` searching for at most `opt_budget`, and stores the chosen
/// method's plan as the date's draft, with what it was planned from; the audit trail says
/// `actor` planned it.
pub async fn generate_at_rates(
    db: &Db,
    basis: &DayBasis,
    edits: &Edits,
    pay: PayRates,
    opt_budget: Duration,
    actor: &str,
) -> Result<Generated> {
    let (teams, workers) = basis.input(edits).map_err(|problems| {
        let messages: Vec<String> = problems.into_iter().map(|p| p.message).collect();
        Error::Invalid(messages.join("; "))
    })?;
    let date = basis.date;
    let model = model_for(db, date).await?;
    let options = PlanOptions {
        opt_budget: Some(opt_budget),
        ..options(pay)
    };
    // Five allocations, one a search of up to `opt_budget`, and a linear programme: off the
    // async workers.
    let planned = tokio::task::spawn_blocking(move || {
        plan_each(date, &METHODS, &teams, &workers, &model, &options)
            .into_iter()
            .collect::<std::result::Result<Vec<Plan>, _>>()
    })
    .await
    .map_err(|e| Error::Invalid(format!("planning stopped: {e}")))?
    .map_err(|e| Error::Invalid(format!("cannot plan {date}: {e}")))?;
    let comparison: Vec<MethodMetrics> = planned
        .iter()
        .map(|p| MethodMetrics {
            method: p.method,
            metrics: p.metrics,
            search: p.search,
        })
        .collect();
    let chosen = edits.method.unwrap_or_else(|| fastest(&comparison));
    let plan = planned
        .into_iter()
        .find(|p| p.method == chosen)
        .ok_or_else(|| Error::Invalid(format!("{chosen} is not an allocation method")))?;
    let absent: Vec<String> = edits.absent.iter().cloned().collect();
    let plan_id = plans::store_draft(
        db,
        &plan,
        PlanBasis {
            absent: &absent,
            comparison: &comparison,
        },
        actor,
    )
    .await?;
    Ok(Generated {
        plan_id,
        plan,
        comparison,
    })
}

/// The method whose plan has the lowest execution time; the first of them on a tie, so that
/// `opt` is chosen only when it beats RR3.
pub fn fastest(comparison: &[MethodMetrics]) -> Method {
    comparison
        .iter()
        .min_by(|a, b| {
            a.metrics
                .execution_time_s
                .total_cmp(&b.metrics.execution_time_s)
        })
        .map_or(Method::Rr3, |c| c.method)
}

/// Why the plan is by its method, in words, from every method's metrics as generated: the
/// lowest execution time, or a choice by hand; and what `opt`'s search did. `None` for plans
/// stored without the comparison.
pub fn method_note(method: Method, comparison: &[MethodMetrics]) -> Option<String> {
    let own = comparison.iter().find(|c| c.method == method)?;
    let name = |m: Method| m.as_str().to_uppercase();
    let best = fastest(comparison);
    let mut note = if best == method {
        let next = comparison
            .iter()
            .filter(|c| c.method != method)
            .min_by(|a, b| {
                a.metrics
                    .execution_time_s
                    .total_cmp(&b.metrics.execution_time_s)
            })
            .map_or_else(String::new, |c| {
                format!(
                    "; next {} {}",
                    name(c.method),
                    hours(c.metrics.execution_time_s)
                )
            });
        format!(
            "{} has the lowest execution time of the {} methods as generated ({}{next}).",
            name(method),
            comparison.len(),
            hours(own.metrics.execution_time_s)
        )
    } else {
        let fastest = comparison.iter().find(|c| c.method == best)?;
        format!(
            "{} was chosen by hand; {} has the lowest execution time as generated ({} against {}).",
            name(method),
            name(best),
            hours(fastest.metrics.execution_time_s),
            hours(own.metrics.execution_time_s)
        )
    };
    if let Some(search) = own.search {
        note.push(' ');
        note.push_str(&if search.stopped_early {
            "The search stopped at its budget (evaluations or time): a larger budget may find a faster plan."
                .to_owned()
        } else if search.proved_optimal {
            "Every allocation was searched: no plan of these workers is faster.".to_owned()
        } else {
            format!(
                "The search moved {} workers from RR3's teams, until no change helped or the plan was within {} of the best possible.",
                search.changes,
                gap_text(crate::planning::CLOSE_ENOUGH)
            )
        });
    }
    if let Some(quality) = quality(&own.metrics, own.search.as_ref()) {
        note.push(' ');
        note.push_str(&quality);
    }
    Some(note)
}

/// What is known of a plan's quality, in a sentence: proven optimal, or at most how far above
/// the best possible ([`Metrics::bound_s`], issue 28). `None` for a plan stored before the
/// bound was computed, or one that cannot finish.
pub fn quality(metrics: &Metrics, search: Option<&SearchOutcome>) -> Option<String> {
    if search.is_some_and(|s| s.proved_optimal) {
        return Some("Proven optimal: no allocation of these workers is faster.".to_owned());
    }
    let gap = metrics.gap_to_bound()?;
    Some(format!(
        "At most {} above the best possible (no allocation of these workers finishes before {}).",
        gap_text(gap),
        hours(metrics.bound_s?)
    ))
}

/// A gap to the bound as a percentage with two decimals, e.g. `0.42 %` (a no-break space
/// before the sign, so that a narrow column does not part them).
pub fn gap_text(gap: f64) -> String {
    format!("{:.2}\u{a0}%", 100.0 * gap)
}

/// Why a move was not made.
#[derive(Debug, thiserror::Error)]
pub enum MoveError {
    /// There is no such plan.
    #[error("there is no plan #{0}")]
    NoPlan(i64),
    /// The plan is published or superseded.
    #[error("plan #{0} is {1}: only a draft can be changed")]
    ReadOnly(i64, PlanStatus),
    /// The move makes no sense (unknown worker or team, same team, an emptied team).
    #[error("{0}")]
    Refused(String),
    /// The layers below failed.
    #[error(transparent)]
    App(#[from] Error),
}

/// [`move_worker_at_rates`] at the farm's stored pay rates on the plan's date (`db::settings`).
pub async fn move_worker(
    db: &Db,
    plan_id: i64,
    worker: &str,
    to_position: usize,
    actor: &str,
) -> std::result::Result<StoredPlan, MoveError> {
    move_worker_at_rates(db, plan_id, worker, to_position, None, actor).await
}

/// Moves `worker` of draft `plan_id` to the team at `to_position`, rescores the edited
/// allocation (metrics and lower bound, the top-up cost at `pay`, else at the stored rates on
/// the plan's date) with the live model and
/// stores it, keeping the metrics from before, recorded as done by `actor`. Returns the plan
/// as now stored.
pub async fn move_worker_at_rates(
    db: &Db,
    plan_id: i64,
    worker: &str,
    to_position: usize,
    pay: Option<PayRates>,
    actor: &str,
) -> std::result::Result<StoredPlan, MoveError> {
    let stored = plans::load(db, plan_id)
        .await?
        .ok_or(MoveError::NoPlan(plan_id))?;
    let pay = match pay {
        Some(pay) => pay,
        None => settings::pay_rates_on(db, stored.plan.date).await?,
    };
    if stored.status != PlanStatus::Draft {
        return Err(MoveError::ReadOnly(plan_id, stored.status));
    }
    let teams = &stored.plan.teams;
    let from = teams
        .iter()
        .position(|t| t.workers.iter().any(|w| w.worker_id == worker))
        .ok_or_else(|| MoveError::Refused(format!("{worker} is not in plan #{plan_id}")))?;
    let target = teams.get(to_position).ok_or_else(|| {
        MoveError::Refused(format!(
            "plan #{plan_id} has no team number {}",
            to_position + 1
        ))
    })?;
    if from == to_position {
        return Err(MoveError::Refused(format!(
            "{worker} is already in the team of {}",
            target.team_leader
        )));
    }
    if teams[from].workers.len() == 1 {
        return Err(MoveError::Refused(format!(
            "{worker} is the only member of the team of {}: a team cannot be left empty",
            teams[from].team_leader
        )));
    }
    let mut members: Vec<Vec<String>> = teams
        .iter()
        .map(|t| {
            t.workers
                .iter()
                .map(|w| w.worker_id.clone())
                .filter(|w| w != worker)
                .collect()
        })
        .collect();
    members[to_position].push(worker.to_owned());
    members[to_position].sort();
    let work: Vec<TeamWork> = teams
        .iter()
        .map(|t| TeamWork {
            team_leader: t.team_leader.clone(),
            fields: t.fields.clone(),
        })
        .collect();
    let rescored = rescore(db, &stored.plan, work, members, pay).await?;
    let description = format!(
        "{worker} from {} to {}",
        teams[from].team_leader, target.team_leader
    );
    if !plans::replace_draft_teams(
        db,
        plan_id,
        &rescored,
        &stored.plan.metrics,
        &description,
        actor,
    )
    .await?
    {
        // Published (or replaced) between the read and the write.
        return Err(MoveError::Refused(format!(
            "plan #{plan_id} changed meanwhile: it is no longer a draft"
        )));
    }
    plans::load(db, plan_id)
        .await?
        .ok_or(MoveError::NoPlan(plan_id))
}

/// `plan`'s day with the teams' work `work` and members `members`, scored by the live model
/// with the top-up at `pay` (metrics and lower bound), as `plan`'s method: a plan changed by
/// hand, or by a re-plan of the rest of the day (`crate::today`).
pub async fn rescore(
    db: &Db,
    plan: &Plan,
    work: Vec<TeamWork>,
    members: Vec<Vec<String>>,
    pay: PayRates,
) -> Result<Plan> {
    let (date, method) = (plan.date, plan.method);
    let model = model_for(db, date).await?;
    tokio::task::spawn_blocking(move || {
        score(
            date,
            method,
            &work,
            &Allocation { members },
            &model,
            &options(pay),
        )
    })
    .await
    .map_err(|e| Error::Invalid(format!("scoring stopped: {e}")))?
    .map_err(|e| Error::Invalid(format!("cannot score the changed plan: {e}")))
}

/// Kilograms as typed (`2100`, `2100.5`, `2 100`, `2100,5`) in whole grams; `None` for
/// anything that is not a finite number ≥ 0.
pub fn kilograms_to_grams(text: &str) -> Option<u64> {
    let cleaned: String = text
        .trim()
        .chars()
        .filter(|c| !c.is_whitespace())
        .map(|c| if c == ',' { '.' } else { c })
        .collect();
    let kg: f64 = cleaned.parse().ok()?;
    (0.0..1e12)
        .contains(&kg)
        .then(|| (kg * 1000.0).round() as u64)
}
