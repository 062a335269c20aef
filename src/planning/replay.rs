//! A season replay: every method on every day, summarised per method and tested (§4.3, §5.1).

use chrono::NaiveDate;
use rayon::prelude::*;
use serde::Serialize;

use super::stats::{Quartiles, kruskal_wallis, quartiles};
use super::{
    FieldDay, Method, Metrics, ObservedMetrics, PayRates, Plan, PlanError, PlanOptions,
    SearchOutcome, SpeedModel, TeamWork, actual_teams_of, plan_each_and_score,
};

/// One day of the season as the replay sees it.
///
/// *Historic* (§4.3): `model` is one model of the whole season and `workers` are those who
/// came (e.g. from [`super::ActualTeams::allocation`]). *Live*: `model` is built from data
/// before `date` and `workers` is that week's list, some of whom did not come.
#[derive(Clone, Debug)]
pub struct ReplayDay<'m, M: SpeedModel + ?Sized> {
    /// The picking date.
    pub date: NaiveDate,
    /// The teams' work (fields and estimated yields per team leader).
    pub teams: Vec<TeamWork>,
    /// The workers the methods allocate.
    pub workers: Vec<String>,
    /// The day's check-ins aggregated per worker and field ([`super::field_days`]), from
    /// which the actual teams are recovered.
    pub field_days: Vec<FieldDay>,
    /// The model that scores every method of the day.
    pub model: &'m M,
    /// The day's pay rates for the top-up cost (those in force on its date); `None`: the
    /// options'.
    pub pay: Option<PayRates>,
}

/// A metric of [`Metrics`], for summaries and tests.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Metric {
    /// [`Metrics::execution_time_s`].
    ExecutionTimeS,
    /// [`Metrics::staff_time_s`].
    StaffTimeS,
    /// [`Metrics::unskilled_pct`].
    UnskilledPct,
    /// [`Metrics::max_min_ept_s`].
    MaxMinEptS,
    /// [`Metrics::mean_speed_entropy`].
    MeanSpeedEntropy,
    /// [`Metrics::lower_bound_s`].
    LowerBoundS,
    /// [`Metrics::topup_cost`].
    TopupCost,
    /// [`Metrics::gap_to_bound`] as a percentage (days without a finite bound are left out).
    GapToBoundPct,
}

impl Metric {
    /// Every metric, in the order of [`Metrics`].
    pub const ALL: [Metric; 8] = [
        Metric::ExecutionTimeS,
        Metric::StaffTimeS,
        Metric::UnskilledPct,
        Metric::MaxMinEptS,
        Metric::MeanSpeedEntropy,
        Metric::LowerBoundS,
        Metric::TopupCost,
        Metric::GapToBoundPct,
    ];

    /// The metric's JSON name.
    pub fn as_str(self) -> &'static str {
        match self {
            Metric::ExecutionTimeS => "execution_time_s",
            Metric::StaffTimeS => "staff_time_s",
            Metric::UnskilledPct => "unskilled_pct",
            Metric::MaxMinEptS => "max_min_ept_s",
            Metric::MeanSpeedEntropy => "mean_speed_entropy",
            Metric::LowerBoundS => "lower_bound_s",
            Metric::TopupCost => "topup_cost",
            Metric::GapToBoundPct => "gap_to_bound_pct",
        }
    }

    /// The metric's value in `metrics`; NaN for a gap without a bound.
    pub fn of(self, metrics: &Metrics) -> f64 {
        match self {
            Metric::ExecutionTimeS => metrics.execution_time_s,
            Metric::StaffTimeS => metrics.staff_time_s,
            Metric::UnskilledPct => metrics.unskilled_pct,
            Metric::MaxMinEptS => metrics.max_min_ept_s,
            Metric::MeanSpeedEntropy => metrics.mean_speed_entropy,
            Metric::LowerBoundS => metrics.lower_bound_s,
            Metric::TopupCost => metrics.topup_cost,
            Metric::GapToBoundPct => metrics.gap_to_bound().map_or(f64::NAN, |g| 100.0 * g),
        }
    }
}

/// One method on one day.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ReplayRow {
    /// The date.
    pub date: NaiveDate,
    /// The method.
    pub method: Method,
    /// The metrics from the day's model.
    pub metrics: Metrics,
    /// For the actual teams, the metrics on the clock.
    pub observed: Option<ObservedMetrics>,
    /// For `opt`, what its search did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchOutcome>,
}

/// A method that could not be run on a day, and why.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SkippedDay {
    /// The date.
    pub date: NaiveDate,
    /// The method.
    pub method: Method,
    /// Why, in words.
    pub reason: String,
}

/// One metric's quartiles for one method.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MetricQuartiles {
    /// The metric.
    pub metric: Metric,
    /// Its quartiles over the days.
    #[serde(flatten)]
    pub quartiles: Quartiles,
}

/// One method's summary over the season.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MethodSummary {
    /// The method.
    pub method: Method,
    /// One entry per metric with at least one day.
    pub metrics: Vec<MetricQuartiles>,
}

/// The Kruskal–Wallis test of one metric across the methods.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct KruskalWallis {
    /// The metric.
    pub metric: Metric,
    /// The H statistic (tie-corrected).
    pub h: f64,
    /// The p-value (χ² with `df` degrees of freedom).
    pub p: f64,
    /// Degrees of freedom: methods − 1.
    pub df: usize,
}

/// The whole replay.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Replay {
    /// Per day and method, in date then method order.
    pub rows: Vec<ReplayRow>,
    /// Days a method could not be run.
    pub skipped: Vec<SkippedDay>,
    /// Per method, in the order asked.
    pub summary: Vec<MethodSummary>,
    /// Per metric, across the methods.
    pub tests: Vec<KruskalWallis>,
}

/// Runs `methods` on every day and summarises them.
///
/// The actual teams are recovered from each day's check-ins and scored by the same model;
/// the methods allocate the day's `workers`. A method that cannot run on a day (say, fewer
/// workers than teams) is listed in `skipped` and left out of that day's rows.
///
/// Days are independent, so they run in parallel (rayon); the rows keep date then method
/// order. The allocation methods of a day share one lower bound ([`plan_each`]).
pub fn replay<M: SpeedModel + Sync + ?Sized>(
    days: &[ReplayDay<'_, M>],
    methods: &[Method],
    options: &PlanOptions,
) -> Replay {
    let outcomes: Vec<_> = days
        .par_iter()
        .flat_map_iter(|day| replay_day(day, methods, options))
        .collect();
    let mut rows = Vec::new();
    let mut skipped = Vec::new();
    for (date, method, outcome) in outcomes {
        match outcome {
            Ok(row) => rows.push(row),
            Err(error) => skipped.push(SkippedDay {
                date,
                method,
                reason: error.to_string(),
            }),
        }
    }
    let sample = |method: Method, metric: Metric| -> Vec<f64> {
        rows.iter()
            .filter(|r| r.method == method)
            .map(|r| metric.of(&r.metrics))
            .filter(|v| !v.is_nan())
            .collect()
    };
    let summary = methods
        .iter()
        .map(|&method| MethodSummary {
            method,
            metrics: Metric::ALL
                .iter()
                .filter_map(|&metric| {
                    Some(MetricQuartiles {
                        metric,
                        quartiles: quartiles(&sample(method, metric))?,
                    })
                })
                .collect(),
        })
        .collect();
    let tests = Metric::ALL
        .iter()
        .filter_map(|&metric| {
            let groups: Vec<Vec<f64>> = methods.iter().map(|&m| sample(m, metric)).collect();
            let (h, p) = kruskal_wallis(&groups)?;
            Some(KruskalWallis {
                metric,
                h,
                p,
                df: groups.iter().filter(|g| !g.is_empty()).count() - 1,
            })
        })
        .collect();
    Replay {
        rows,
        skipped,
        summary,
        tests,
    }
}

/// Every method on one day, in the order of `methods`.
fn replay_day<M: SpeedModel + ?Sized>(
    day: &ReplayDay<'_, M>,
    methods: &[Method],
    options: &PlanOptions,
) -> Vec<(NaiveDate, Method, Result<ReplayRow, PlanError>)> {
    let day_options;
    let options = match &day.pay {
        Some(pay) => {
            day_options = PlanOptions {
                pay: pay.clone(),
                ..options.clone()
            };
            &day_options
        }
        None => options,
    };
    let allocating: Vec<Method> = methods
        .iter()
        .copied()
        .filter(|&m| m != Method::Actual)
        .collect();
    // The farm's own teams are scored against the day's relaxation too: relaxing once.
    let actual = methods
        .contains(&Method::Actual)
        .then(|| actual_teams_of(&day.teams, &day.field_days));
    let (planned, actual_plan) = plan_each_and_score(
        day.date,
        &allocating,
        &day.teams,
        &day.workers,
        day.model,
        options,
        actual.as_ref().map(|a| (Method::Actual, &a.allocation)),
    );
    let mut planned = planned.into_iter();
    let actual_plan = actual_plan.zip(actual.map(|a| a.observed));
    let row = |method: Method, plan: Plan, observed: Option<ObservedMetrics>| ReplayRow {
        date: day.date,
        method,
        metrics: plan.metrics,
        observed,
        search: plan.search,
    };
    methods
        .iter()
        .map(|&method| {
            let outcome = if method == Method::Actual {
                match actual_plan.clone() {
                    Some((scored, observed)) => {
                        scored.map(|scored| row(method, scored, Some(observed)))
                    }
                    None => Err(PlanError::NotAnAllocationMethod(method)),
                }
            } else {
                planned
                    .next()
                    .unwrap_or(Err(PlanError::NotAnAllocationMethod(method)))
                    .map(|scored| row(method, scored, None))
            };
            (day.date, method, outcome)
        })
        .collect()
}

#[cfg(test)]
mod tests;
