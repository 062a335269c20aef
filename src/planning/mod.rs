//! Team allocation (RR0–RR3, and `opt`: RR3 optimised) and the plan metrics (Harman & Sklar 2022 §3.2, §4.2), the
//! farm's own teams from its check-ins, and a season replay comparing them (§4.3, §5.1).
//!
//! Everything here is plain data in, plain data out: [`allocate`] puts every available
//! worker in one team, [`score`] measures any allocation with the same worker model,
//! [`plan`] does both, [`actual_teams`] recovers the teams the farm deployed, and [`replay`]
//! runs all of that over a season with the statistics of §4.2.
//!
//! Where the paper leaves a choice open, these are ours (each documented where it is made):
//! - A team's work is all fields of one team leader, picked one after another by the whole
//!   team: its ept is Σ over fields of yield ÷ the team's summed speed at that field's fruit
//!   (§3.2 Eq. 1, §4.1.1). A worker is skilled for a team when they have a known speed at
//!   every fruit it picks; their level there is the lowest, their speed the mean (§3.2.2.2).
//! - Round robin orders workers by mean speed over the day's fruits (§3.2.1.1); the repaired
//!   deal continues the circle after the team it chose (Algorithm 1, §3.2.1.2).
//! - RR0 on historic data skips a team whose fruit the worker never picked (§4.3); RR1 on
//!   historic data prefers skilled, then picked, then any team.
//! - Smoothing accepts a move only if the pair's Δept shrinks and neither team leaves the
//!   pair's previous ept range, so the day's max−min ept never grows (§3.2.2.1); moves are
//!   bounded by [`PlanOptions::max_moves`].
//! - Entropy is over expertise levels −1..5 as 7 bins, in bits (§4.2).

mod actual;
mod bound;
mod input;
mod lower_bound;
mod metrics;
mod optimise;
mod plan;
mod replan;
mod replay;
mod roster;
mod round_robin;
mod smoothing;
mod stats;

pub use actual::{
    ActualTeams, FieldDay, ObservedMetrics, actual_teams, actual_teams_of, field_days,
};
pub use bound::best_possible_s;
pub use input::{DataMode, FieldWork, SpeedModel, TeamWork};
pub use metrics::{Metrics, PayRates, UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01};
pub use optimise::{
    CLOSE_ENOUGH, DEFAULT_BUDGET, DEFAULT_BUDGET_MS, DEFAULT_EVALUATIONS, EXHAUSTIVE_LIMIT,
    IDLE_KICKS, MOST_BRANCHED_WORKERS, MOST_PROOF_NODES, REPLAY_BUDGET_MS, REPLAY_EVALUATIONS,
    SearchOutcome, relaxed_bound_s,
};
pub use plan::{
    Allocation, Method, Plan, PlanOptions, PlannedTeam, PlannedWorker, allocate, plan, plan_each,
    plan_each_and_score, score,
};
pub use replan::{MIN_GAIN_S, MOST_EVALUATIONS, Move, Replan, replan};
pub use replay::{
    KruskalWallis, MethodSummary, Metric, MetricQuartiles, Replay, ReplayDay, ReplayRow,
    SkippedDay, replay,
};
pub use stats::{Quartiles, kruskal_wallis, quartiles};

/// Why a day cannot be planned or scored.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// There is no team to put workers in.
    #[error("there are no teams to plan")]
    NoTeams,
    /// A team has no field to pick.
    #[error("team {0} has no fields")]
    TeamWithoutFields(String),
    /// Two teams have the same team leader.
    #[error("team leader {0} leads two teams")]
    DuplicateTeam(String),
    /// A field is in two teams.
    #[error("field {0} is in two teams")]
    SharedField(String),
    /// A worker is listed twice.
    #[error("worker {0} is listed twice")]
    DuplicateWorker(String),
    /// Fewer workers than teams: some team would have nobody.
    #[error("{workers} workers cannot staff {teams} teams")]
    TooFewWorkers {
        /// The available workers.
        workers: usize,
        /// The teams.
        teams: usize,
    },
    /// An allocation does not have one member list per team.
    #[error("the allocation has {got} teams, the day has {want}")]
    AllocationShape {
        /// Member lists given.
        got: usize,
        /// Teams of the day.
        want: usize,
    },
    /// The actual teams come from check-ins, not from an allocation method.
    #[error("the actual teams come from the check-ins ({0}), not from allocate")]
    NotAnAllocationMethod(Method),
    /// The lower-bound linear programme failed.
    #[error("the lower-bound linear programme failed: {0}")]
    LowerBound(String),
}

#[cfg(test)]
mod testing;
