//! RR3 for 600 workers and 40 fields in 20 teams (issue 4: under 20 ms), and `opt` on the
//! same day (issue 13: within 1 % of the lower bound in 200 ms), with the curves of its gap
//! to the bound against its evaluation budget and against its wall-clock cap printed first;
//! and the re-plan of the rest of that day (issue 31: under 1 s).

use std::time::{Duration, Instant};

use chrono::NaiveDate;
use criterion::{Criterion, criterion_group, criterion_main};
use harvest::planning::{
    FieldWork, Method, PlanOptions, TeamWork, allocate, best_possible_s, plan, relaxed_bound_s,
    replan,
};
use harvest::workforce::{PickingDay, WorkerModel, WorkerModelParams};
use importers::Fruit;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A model of 600 workers, each with data on one to three fruits.
fn model(rng: &mut ChaCha8Rng) -> (WorkerModel, Vec<String>) {
    let date = NaiveDate::from_ymd_opt(2021, 6, 1).unwrap();
    let mut days = Vec::new();
    let workers: Vec<String> = (0..600).map(|w| format!("W{w:04}")).collect();
    for worker in &workers {
        for fruit in Fruit::ALL {
            if rng.gen_bool(0.5) {
                let duration_s = 20_000;
                days.push(PickingDay {
                    worker_id: worker.clone(),
                    fruit,
                    date,
                    trays: 8,
                    first_time_s: 25_000,
                    last_time_s: 25_000 + duration_s,
                    weight_after_first_g: (rng.gen_range(0.8..6.0) * f64::from(duration_s)) as u64,
                });
            }
        }
    }
    (WorkerModelParams::new().fit(&days, &[]).unwrap(), workers)
}

/// 20 team leaders with two fields each, mostly strawberry and raspberry.
fn teams(rng: &mut ChaCha8Rng) -> Vec<TeamWork> {
    (0..20)
        .map(|t| TeamWork {
            team_leader: format!("TL{t:02}"),
            fields: (0..2)
                .map(|f| FieldWork {
                    field_id: format!("F{t:02}{f}"),
                    fruit: Fruit::ALL[[0, 0, 1, 1, 2, 3][(t + f) % 6]],
                    estimated_yield_g: rng.gen_range(200_000..2_000_000),
                })
                .collect(),
        })
        .collect()
}

fn rr3(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let (model, workers) = model(&mut rng);
    let teams = teams(&mut rng);
    let options = PlanOptions::default();
    let date = NaiveDate::from_ymd_opt(2021, 6, 2).unwrap();
    let mut group = c.benchmark_group("planning");
    group.bench_function("rr3 allocate, 600 workers, 40 fields, 20 teams", |b| {
        b.iter(|| allocate(Method::Rr3, &teams, &workers, &model, &options).unwrap())
    });
    group.bench_function("rr3 plan with metrics and LP bound, same day", |b| {
        b.iter(|| plan(date, Method::Rr3, &teams, &workers, &model, &options).unwrap())
    });
    group.finish();
}

fn opt(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let (model, workers) = model(&mut rng);
    let teams = teams(&mut rng);
    let date = NaiveDate::from_ymd_opt(2021, 6, 2).unwrap();
    let budget = |wall_ms: u64, evaluations: Option<u64>| PlanOptions {
        opt_budget: Some(Duration::from_millis(wall_ms)),
        opt_evaluations: evaluations,
        ..PlanOptions::default()
    };
    let rr3 = plan(
        date,
        Method::Rr3,
        &teams,
        &workers,
        &model,
        &budget(0, None),
    )
    .unwrap();
    let bound = rr3.metrics.lower_bound_s;
    let gap = |s: f64| 100.0 * (s / bound - 1.0);
    eprintln!(
        "opt's gap to the LP bound ({bound:.0} s) against its budget; RR3's gap {:.2} %",
        gap(rr3.metrics.execution_time_s)
    );
    let start = Instant::now();
    let relaxed = relaxed_bound_s(&teams, &workers, &model).unwrap();
    eprintln!(
        "the relaxation that keeps workers in teams: {relaxed:.0} s, {:.2} % above the LP bound ({:.0} ms)",
        gap(relaxed),
        start.elapsed().as_secs_f64() * 1e3
    );
    let start = Instant::now();
    let best = best_possible_s(&teams, &workers, &model).unwrap();
    eprintln!(
        "the best possible (issue 28): {best:.0} s, {:.2} % above the LP bound ({:.1} ms)",
        gap(best),
        start.elapsed().as_secs_f64() * 1e3
    );
    let row = |label: String, options: &PlanOptions| {
        let start = Instant::now();
        let opt = plan(date, Method::Opt, &teams, &workers, &model, options).unwrap();
        let wall = start.elapsed().as_secs_f64() * 1e3;
        let search = opt.search.unwrap();
        eprintln!(
            "{label:>14} | {wall:>7.1} | {:>5.2} | {:>6.3} | {:>11} | {:>7} | {}",
            gap(opt.metrics.execution_time_s),
            100.0 * opt.metrics.gap_to_bound().unwrap_or(f64::NAN),
            search.evaluations,
            search.changes,
            search.stopped_early
        );
    };
    // The deterministic budget, with a wall-clock cap far away.
    eprintln!(
        "   evaluations | wall ms | gap % | to best % | evaluations | changes | stopped early"
    );
    for evaluations in [
        10_000,
        30_000,
        100_000,
        300_000,
        1_000_000,
        3_000_000,
        10_000_000,
        20_000_000,
        50_000_000,
        200_000_000,
    ] {
        row(evaluations.to_string(), &budget(60_000, Some(evaluations)));
    }
    // The wall-clock cap alone (the gap depends on the machine and its load).
    eprintln!(
        "     budget ms | wall ms | gap % | to best % | evaluations | changes | stopped early"
    );
    for ms in [1, 2, 5, 10, 20, 50, 100, 200, 500, 2000] {
        row(format!("{ms} ms"), &budget(ms, Some(u64::MAX)));
    }
    let options = PlanOptions::default();
    let mut group = c.benchmark_group("planning");
    group.sample_size(10);
    group.bench_function(
        "opt allocate, 600 workers, 40 fields, 20 teams, default budget",
        |b| b.iter(|| allocate(Method::Opt, &teams, &workers, &model, &options).unwrap()),
    );
    group.finish();
}

/// The same day at mid-morning: RR3's teams, each field with 10–90 % of its estimate left,
/// so that some teams are nearly done and others far behind; re-planned with up to 20 moves
/// of 15 minutes.
fn rest_of_the_day(c: &mut Criterion) {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let (model, workers) = model(&mut rng);
    let teams = teams(&mut rng);
    let members = allocate(
        Method::Rr3,
        &teams,
        &workers,
        &model,
        &PlanOptions::default(),
    )
    .unwrap()
    .members;
    let left: Vec<TeamWork> = teams
        .iter()
        .map(|t| TeamWork {
            team_leader: t.team_leader.clone(),
            fields: t
                .fields
                .iter()
                .map(|f| FieldWork {
                    estimated_yield_g: (f.estimated_yield_g as f64 * rng.gen_range(0.1..0.9))
                        as u64,
                    ..f.clone()
                })
                .collect(),
        })
        .collect();
    let found = replan(&left, &members, &model, &[], 900.0, 20);
    println!(
        "re-plan of the rest of the day: {} moves, the end {:.0} s → {:.0} s from now",
        found.moves.len(),
        found.end_before_s(),
        found.end_after_s()
    );
    let mut group = c.benchmark_group("planning");
    group.sample_size(10);
    group.bench_function(
        "re-plan the rest of the day, 600 workers, 20 teams, 20 moves",
        |b| b.iter(|| replan(&left, &members, &model, &[], 900.0, 20)),
    );
    group.finish();
}

criterion_group!(benches, rr3, opt, rest_of_the_day);
criterion_main!(benches);
