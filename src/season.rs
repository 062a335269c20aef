//! A season replay from the stored data (`harvest evaluate` and the Season review page): read
//! the teams' work, each worker's trays per field and day (`worker_field_days`), picking days
//! and weekly lists from the database, then fit the
//! models and replay every method with `planning::replay`.
//!
//! Reading ([`load`]) is async and quick; the replay itself ([`SeasonInput::run`]) is CPU work
//! for seconds, which the web layer runs on a blocking thread and the CLI under a progress bar.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use rayon::prelude::*;
use serde::Serialize;

use crate::db::{Db, days, field_days, picking_days::picking_days, settings, worker_model};
use crate::error::{Error, Result};
use crate::planning::{
    DataMode, FieldDay, Method, PayRates, PlanOptions, Replay, ReplayDay, TeamWork, replay,
};
use crate::workforce::{
    LevelOverride, MeasuredSpeed, PickingDay, SpeedTallies, WorkerModel, WorkerModelParams,
    measure_speeds,
};

/// What to replay.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReplayRequest {
    /// Historic (the whole season known) or live (each day what was known the evening before).
    pub mode: DataMode,
    /// The methods to compare.
    pub methods: Vec<Method>,
    /// First date (default: the first with yield estimates).
    pub from: Option<NaiveDate>,
    /// Last date (default: the last with yield estimates).
    pub to: Option<NaiveDate>,
    /// Seed of the k-means initialisation.
    pub seed: u64,
    /// How long `opt` may search each day (`None`: [`crate::planning::DEFAULT_BUDGET`]).
    pub opt_budget: Option<std::time::Duration>,
}

/// The stored data a replay needs, read and ready to run.
#[derive(Clone, Debug)]
pub struct SeasonInput {
    request: ReplayRequest,
    teams: BTreeMap<NaiveDate, Vec<TeamWork>>,
    /// Per date, each worker's trays on each field (`worker_field_days`): the actual teams.
    field_days: BTreeMap<NaiveDate, Vec<FieldDay>>,
    picking_days: Vec<PickingDay>,
    overrides: Vec<LevelOverride>,
    /// The workers the methods allocate, per date of `teams`.
    workers: Vec<Vec<String>>,
    /// The pay rates of the top-up cost per date of `teams`: the farm's in force that day
    /// unless replaced.
    pay: Vec<PayRates>,
}

/// A finished replay with the dates it covered.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeasonReplay {
    /// The data mode.
    pub mode: DataMode,
    /// The first date replayed.
    pub from: NaiveDate,
    /// The last date replayed.
    pub to: NaiveDate,
    /// How many dates were replayed.
    #[serde(skip)]
    pub days: usize,
    /// Rows, summary and tests.
    #[serde(flatten)]
    pub replay: Replay,
}

/// Reads what `request` needs. A range without yield estimates is [`Error::Invalid`].
#[tracing::instrument(skip(db))]
pub async fn load(db: &Db, request: &ReplayRequest) -> Result<SeasonInput> {
    let from = request.from.unwrap_or(days::EARLIEST);
    let to = request.to.unwrap_or(days::LATEST);
    let teams = days::team_work(db, from, to).await?;
    let (Some(first), Some(last)) = (teams.keys().next().copied(), teams.keys().last().copied())
    else {
        return Err(Error::Invalid(
            "no yield estimates in that range: nothing to replay".into(),
        ));
    };
    let field_days = field_days::field_days(db, first, last).await?;
    let picking_days = picking_days(db, None).await?;
    let overrides = worker_model::overrides(db).await?;
    let mut workers = Vec::with_capacity(teams.len());
    let mut pay = Vec::with_capacity(teams.len());
    let rules = settings::pay_rules(db).await?;
    for date in teams.keys() {
        pay.push(settings::rates_on(db, &rules, *date).await?);
        workers.push(match request.mode {
            DataMode::Historic => workers_who_came(field_days.get(date).map_or(&[], |d| d)),
            DataMode::Live => days::listed_workers(db, *date).await?,
        });
    }
    Ok(SeasonInput {
        request: request.clone(),
        teams,
        field_days,
        picking_days,
        overrides,
        workers,
        pay,
    })
}

/// The workers who checked in at least one tray on `days`' date, sorted: who came.
fn workers_who_came(days: &[FieldDay]) -> Vec<String> {
    let mut workers: Vec<String> = days.iter().map(|d| d.worker_id.clone()).collect();
    workers.sort();
    workers.dedup();
    workers
}

impl SeasonInput {
    /// Replays with each day's pay rates replaced by what `replace` makes of them (a
    /// command's flags); the first it refuses is the error.
    pub fn with_pay_rates(
        self,
        replace: impl Fn(&PayRates) -> Result<PayRates>,
    ) -> Result<SeasonInput> {
        let pay = self.pay.iter().map(replace).collect::<Result<_>>()?;
        Ok(SeasonInput { pay, ..self })
    }

    /// The steps [`SeasonInput::run`] reports: one per model fitted, and the replay.
    pub fn steps(&self) -> u64 {
        match self.request.mode {
            DataMode::Historic => 2,
            DataMode::Live => self.teams.len() as u64 + 1,
        }
    }

    /// Fits the models (live: one a day from the days before it) and replays every method,
    /// calling `step` after each of [`SeasonInput::steps`] steps. CPU-bound for seconds.
    pub fn run(self, step: &(dyn Fn() + Sync)) -> Result<SeasonReplay> {
        let SeasonInput {
            request,
            teams,
            mut field_days,
            picking_days,
            overrides,
            workers,
            pay,
        } = self;
        let params = WorkerModelParams::new().seed(request.seed);
        let fit = |measured: &[MeasuredSpeed]| {
            let model = params
                .fit_measured(measured, &overrides)
                .map_err(|e| Error::Invalid(e.to_string()));
            step();
            model
        };
        let models: Vec<WorkerModel> = match request.mode {
            DataMode::Historic => vec![fit(&measure_speeds(&picking_days))?],
            DataMode::Live => {
                // One model a day from the days before it: the speeds measured on a prefix of
                // the days in date order. The tallies are carried from one date to the next
                // (each day added once, in the order a fit of the prefix adds them, so the
                // sums are the same to the bit); the clusterings are independent.
                live_measured(picking_days, teams.keys().copied())
                    .par_iter()
                    .map(|measured| fit(measured))
                    .collect::<Result<_>>()?
            }
        };
        let (from, to) = match (teams.keys().next(), teams.keys().last()) {
            (Some(first), Some(last)) => (*first, *last),
            _ => return Err(Error::Invalid("nothing to replay".into())),
        };
        let replay_days: Vec<ReplayDay<'_, WorkerModel>> = teams
            .into_iter()
            .zip(workers)
            .zip(pay)
            .enumerate()
            .map(|(i, (((date, teams), workers), pay))| ReplayDay {
                date,
                pay: Some(pay),
                teams,
                workers,
                field_days: field_days.remove(&date).unwrap_or_default(),
                model: &models[if request.mode == DataMode::Live { i } else { 0 }],
            })
            .collect();
        let options = PlanOptions {
            mode: request.mode,
            opt_budget: request.opt_budget,
            opt_evaluations: Some(crate::planning::REPLAY_EVALUATIONS),
            ..PlanOptions::default()
        };
        let result = replay(&replay_days, &request.methods, &options);
        step();
        Ok(SeasonReplay {
            mode: request.mode,
            from,
            to,
            days: replay_days.len(),
            replay: result,
        })
    }
}

/// For each of `dates` (ascending), the speeds measured on the picking days before it: what
/// [`measure_speeds`] gives for that prefix of the days in date order, without measuring
/// every prefix again. The tallies are carried from one date to the next, each day added once
/// in the order a measure of the prefix adds it, so the sums are the same to the bit.
fn live_measured(
    mut days: Vec<PickingDay>,
    dates: impl IntoIterator<Item = NaiveDate>,
) -> Vec<Vec<MeasuredSpeed>> {
    days.sort_by_key(|d| d.date);
    let mut tallies = SpeedTallies::default();
    let mut added = days.iter().peekable();
    dates
        .into_iter()
        .map(|date| {
            while let Some(day) = added.next_if(|d| d.date < date) {
                tallies.add(day);
            }
            tallies.measured()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use importers::Fruit;
    use proptest::prelude::*;

    use super::*;

    proptest! {
        #[test]
        fn the_carried_tallies_measure_each_prefix_exactly_as_from_scratch(
            raw in prop::collection::vec(
                (0u8..6, 0usize..4, 0u32..30, 0u32..12, 0u32..40_000, 0u32..20_000, 0u64..200_000),
                0..200,
            ),
            cuts in prop::collection::btree_set(0u32..32, 0..12),
        ) {
            let start = NaiveDate::from_ymd_opt(2026, 5, 1).expect("date");
            // Sorted by worker, fruit and date, as the database gives them.
            let mut days: Vec<PickingDay> = raw
                .iter()
                .map(|&(worker, fruit, day, trays, first, len, after)| PickingDay {
                    worker_id: format!("w{worker}"),
                    fruit: Fruit::ALL[fruit],
                    date: start + chrono::Duration::days(i64::from(day)),
                    trays,
                    first_time_s: first,
                    last_time_s: first + len,
                    weight_after_first_g: after,
                })
                .collect();
            days.sort_by(|a, b| (&a.worker_id, a.fruit, a.date).cmp(&(&b.worker_id, b.fruit, b.date)));
            let dates: Vec<NaiveDate> =
                cuts.iter().map(|&d| start + chrono::Duration::days(i64::from(d))).collect();
            let carried = live_measured(days.clone(), dates.iter().copied());
            let mut by_date = days;
            by_date.sort_by_key(|d| d.date);
            for (date, carried) in dates.iter().zip(&carried) {
                let prefix = &by_date[..by_date.partition_point(|d| d.date < *date)];
                // PartialEq on f64 is bit-for-bit here (no NaN): the same sums in the same order.
                prop_assert_eq!(carried, &measure_speeds(prefix));
            }
        }
    }
}
