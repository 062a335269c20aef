//! How good `opt`'s plans are, and how much of that the plan can prove (issue 28), on days a
//! second generator writes: different in shape from `harvest sample-data` and from the
//! `planning` bench. Three farms:
//!
//! - *mixed*: 300 workers in 12 teams, two thirds of them picking two or three fruits;
//! - *newcomers*: the same farm with a third of each day's crew new (no data at any fruit, at
//!   the model's default speed) and many workers known at one fruit only;
//! - *small*: 40 workers in 4 teams, the size at which one worker is a large part of a team.
//!
//! Each farm's model is fitted from a season of history (picking days at speeds drawn per
//! worker and fruit around a worker's own pace); each planned day has its own fields, yields
//! and crew. Every day is planned with `opt` at its default evaluation budget (the wall-clock
//! cap far away, so that the figures are the same on every run) and its stated gap to the
//! best possible is printed, with the median, the worst and the days proven optimal.
//!
//! Run: `cargo bench --bench plan_quality` (release; a few seconds a farm). The figures are in
//! RESULTS.md. A plan below its bound would be a bug: the run stops on one.

use std::time::{Duration, Instant};

use chrono::NaiveDate;
use harvest::planning::{FieldWork, Method, PlanOptions, TeamWork, plan};
use harvest::workforce::{PickingDay, WorkerModel, WorkerModelParams};
use importers::Fruit;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A farm's shape.
struct Farm {
    name: &'static str,
    workers: usize,
    teams: usize,
    /// The share of teams that pick more than one fruit.
    mixed: f64,
    /// The share of each day's crew with no data at all.
    newcomers: f64,
    /// The chance a known worker has data at each further fruit beyond their first.
    further_fruit: f64,
    days: usize,
}

const FARMS: [Farm; 3] = [
    Farm {
        name: "mixed",
        workers: 300,
        teams: 12,
        mixed: 0.67,
        newcomers: 0.05,
        further_fruit: 0.5,
        days: 30,
    },
    Farm {
        name: "newcomers",
        workers: 300,
        teams: 12,
        mixed: 0.67,
        newcomers: 0.33,
        further_fruit: 0.15,
        days: 30,
    },
    Farm {
        name: "small",
        workers: 40,
        teams: 4,
        mixed: 0.5,
        newcomers: 0.1,
        further_fruit: 0.4,
        days: 30,
    },
];

/// The history: each known worker's picking days at the fruits they know, at a speed around
/// their own pace times the fruit's (raspberries and blackberries are slow, cherries quick).
fn history(rng: &mut ChaCha8Rng, farm: &Farm, ids: &[String]) -> Vec<PickingDay> {
    let fruit_pace = [4.0, 1.6, 1.8, 3.0];
    let mut days = Vec::new();
    for id in ids {
        let pace: f64 = rng.gen_range(0.5..1.6);
        let first = rng.gen_range(0..4);
        for (i, fruit) in Fruit::ALL.into_iter().enumerate() {
            if i != first && !rng.gen_bool(farm.further_fruit) {
                continue;
            }
            for d in 0..rng.gen_range(3..12) {
                let speed = pace * fruit_pace[i] * rng.gen_range(0.8..1.2);
                let duration_s: u32 = rng.gen_range(10_000..28_000);
                days.push(PickingDay {
                    worker_id: id.clone(),
                    fruit,
                    date: NaiveDate::from_ymd_opt(2025, 6, 1).unwrap() + chrono::Days::new(d),
                    trays: rng.gen_range(5..40),
                    first_time_s: 21_600,
                    last_time_s: 21_600 + duration_s,
                    weight_after_first_g: (speed * f64::from(duration_s)) as u64,
                });
            }
        }
    }
    days
}

/// One day's teams: each team leader's fields, a mixed team's of two or three fruits.
fn teams(rng: &mut ChaCha8Rng, farm: &Farm, crew: usize) -> Vec<TeamWork> {
    // About five hours of picking for the crew at a middling pace.
    let kg_per_worker = rng.gen_range(40.0..70.0);
    let total_g = kg_per_worker * 1_000.0 * crew as f64;
    let shares: Vec<f64> = (0..farm.teams).map(|_| rng.gen_range(0.3..1.7)).collect();
    let share_sum: f64 = shares.iter().sum();
    (0..farm.teams)
        .map(|t| {
            let fruits = if rng.gen_bool(farm.mixed) {
                rng.gen_range(2..=3)
            } else {
                1
            };
            let first = rng.gen_range(0..4);
            let fields = (0..fruits)
                .map(|f| {
                    let fruit = Fruit::ALL[(first + f) % 4];
                    let slow = matches!(fruit, Fruit::Raspberry | Fruit::Blackberry);
                    let part = total_g * shares[t] / share_sum / fruits as f64;
                    FieldWork {
                        field_id: format!("F{t:02}{f}"),
                        fruit,
                        estimated_yield_g: (part * if slow { 0.5 } else { 1.0 }) as u64,
                    }
                })
                .collect();
            TeamWork {
                team_leader: format!("TL{t:02}"),
                fields,
            }
        })
        .collect()
}

/// One planned day: its teams' work and its crew.
type Day = (Vec<TeamWork>, Vec<String>);

fn farm_days(farm: &Farm, seed: u64) -> (WorkerModel, Vec<Day>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let known: Vec<String> = (0..farm.workers).map(|w| format!("K{w:04}")).collect();
    let model = WorkerModelParams::new()
        .seed(seed)
        .fit(&history(&mut rng, farm, &known), &[])
        .expect("a model");
    let days = (0..farm.days)
        .map(|d| {
            let present = (farm.workers as f64 * rng.gen_range(0.7..1.0)) as usize;
            let newcomers = (present as f64 * farm.newcomers).round() as usize;
            let mut crew: Vec<String> = known.clone();
            for i in (1..crew.len()).rev() {
                crew.swap(i, rng.gen_range(0..=i));
            }
            crew.truncate(present - newcomers);
            crew.extend((0..newcomers).map(|n| format!("N{d:02}{n:03}")));
            crew.sort();
            (teams(&mut rng, farm, crew.len()), crew)
        })
        .collect();
    (model, days)
}

fn main() {
    let options = PlanOptions {
        opt_budget: Some(Duration::from_secs(60)),
        ..PlanOptions::default()
    };
    let date = NaiveDate::from_ymd_opt(2026, 7, 1).unwrap();
    println!(
        "farm       | days | median gap % | worst gap % | ≤ 1 % | proven optimal | RR3 median gap % | ms a plan"
    );
    for (f, farm) in FARMS.iter().enumerate() {
        let (model, days) = farm_days(farm, 28 + f as u64);
        let mut gaps = Vec::new();
        let mut rr3_gaps = Vec::new();
        let mut proven = 0;
        let start = Instant::now();
        for (teams, crew) in &days {
            let opt = plan(date, Method::Opt, teams, crew, &model, &options).expect("a plan");
            let search = opt.search.expect("opt's search");
            let bound = opt.metrics.bound_s.expect("a bound");
            assert!(
                bound <= opt.metrics.execution_time_s * (1.0 + 1e-9),
                "{}: the bound {bound} is above the plan {}",
                farm.name,
                opt.metrics.execution_time_s
            );
            proven += usize::from(search.proved_optimal);
            gaps.push(100.0 * search.gap_to_bound.expect("a gap"));
            let rr3 = plan(date, Method::Rr3, teams, crew, &model, &options).expect("a plan");
            rr3_gaps.push(100.0 * rr3.metrics.gap_to_bound().expect("a gap"));
        }
        let per_plan = start.elapsed().as_secs_f64() * 1e3 / days.len() as f64;
        let within = gaps.iter().filter(|&&g| g <= 1.0).count();
        println!(
            "{:<10} | {:>4} | {:>12.3} | {:>11.3} | {:>5} | {:>14} | {:>16.2} | {:>9.0}",
            farm.name,
            days.len(),
            median(&mut gaps.clone()),
            gaps.iter().copied().fold(0.0, f64::max),
            within,
            proven,
            median(&mut rr3_gaps),
            per_plan
        );
    }
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n == 0 {
        return f64::NAN;
    }
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}
