//! Benchmarks of the speed targets on the large commercial field (102 workers):
//! one day (< 200 ms), a full sweep of 14 shares × 20 seeds (< 10 s on two cores), and the
//! paper's nine strategy combinations × 14 shares × 10 seeds (< 1 min).
//!
//! `cargo bench -p sim -- day` runs the quick ones (`-- ssi_repricing` the auction alone); the sweeps take ten samples each, so a full
//! `cargo bench -p sim` takes several minutes.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use sim::{RunnerMechanism, Scenario, Simulator, Strategy, default_runner_counts, sweep};

/// The paper's recommended split for the large field, 30 % of 102.
const RUNNERS: usize = 31;

fn day(c: &mut Criterion) {
    let sim = Simulator::new(Scenario::large_field()).expect("built-in scenario");
    let mut group = c.benchmark_group("large_field_day");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    // Warm: the field (and its cache of station paths) is built once, as in a sweep.
    group.bench_function("ssi_w_osi_warm", |b| {
        b.iter(|| black_box(sim.run(RUNNERS, Strategy::PAPER_BEST, 1)))
    });
    // Cold: building the field and finding every path from scratch, as for a single request.
    group.bench_function("ssi_w_osi_cold", |b| {
        b.iter(|| {
            let sim = Simulator::new(Scenario::large_field()).expect("built-in scenario");
            black_box(sim.run(RUNNERS, Strategy::PAPER_BEST, 1))
        })
    });
    group.finish();
}

/// SSI's auction alone (plan, no execution) on the large field, where a sweep spends most of
/// its time (issue 14): with 10 runners every assigned tray changes the waits of almost every
/// bid, and the auction re-prices bids again and again; with 31 the waits rarely bind and
/// the time goes to re-bounding the winner's bids after each task.
fn ssi_repricing(c: &mut Criterion) {
    let sim = Simulator::new(Scenario::large_field()).expect("built-in scenario");
    let mut group = c.benchmark_group("ssi_repricing");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for runners in [10, RUNNERS] {
        let day = sim.day(runners, 1).expect("a valid split");
        group.bench_function(format!("large_field_plan_{runners}_runners"), |b| {
            b.iter(|| black_box(sim.plan(&day, Strategy::PAPER_BEST)))
        });
    }
    group.finish();
}

fn sweeps(c: &mut Criterion) {
    let sim = Simulator::new(Scenario::large_field()).expect("built-in scenario");
    let counts = default_runner_counts(sim.team_size());
    let mut group = c.benchmark_group("large_field_sweep");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(1));
    let seeds: Vec<u64> = (1..=20).collect();
    group.bench_function("14_shares_x_20_seeds", |b| {
        b.iter(|| black_box(sweep(&sim, &counts, &[Strategy::PAPER_BEST], &seeds)))
    });
    let seeds: Vec<u64> = (1..=10).collect();
    let nine = Strategy::nine(RunnerMechanism::Osi);
    group.bench_function("9_strategies_x_14_shares_x_10_seeds", |b| {
        b.iter(|| black_box(sweep(&sim, &counts, &nine, &seeds)))
    });
    group.finish();
}

/// One MSA decision of Peng Ch. 3: 50 scenarios of 25 open requests (sampling included), 8
/// robots, 0.4 / 1.2 m/s; and branch and bound on 8 requests.
fn robot_decisions(c: &mut Criterion) {
    use rand::SeedableRng;
    use sim::robots::schedule::{Job, branch_and_bound, srpt_convert};
    use sim::robots::{Block, MsaContext, MsaSettings, OpenRequest, Section, msa_decision};
    let block = Block::peng_2021();
    let ctx = MsaContext {
        block: &block,
        stations: [
            block.active_station(Section::Lower, 20.0),
            block.active_station(Section::Upper, 20.0),
        ],
        headland_speed_m_per_s: 0.4,
        furrow_speed_m_per_s: 1.2,
        self_speed_m_per_s: 1.06,
        load_s: 5.0,
        unload_s: 8.0,
    };
    let requests: Vec<OpenRequest> = (0..25)
        .map(|i| OpenRequest {
            id: i,
            mean_fill_s: 10.0 + 8.0 * i as f64,
            sd_fill_s: 30.0,
            picker_at: block.place(Section::Lower, i, 50.0 - (i % 5) as f64 * 8.0),
            pick_speed_m_per_s: 0.095,
        })
        .collect();
    let available = [0.0, 0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut group = c.benchmark_group("robots");
    group.bench_function("msa_decision_50_scenarios_25_requests", |b| {
        b.iter(|| msa_decision(&ctx, &requests, &available, &MsaSettings::PAPER, &mut rng))
    });
    let jobs: Vec<Job> = (0..8)
        .map(|i| Job {
            id: i,
            release_s: 15.0 * i as f64,
            processing_s: 60.0 + 7.0 * ((i * 5) % 8) as f64,
        })
        .collect();
    let machines = [0.0, 20.0, 45.0, 80.0, 0.0, 10.0, 70.0, 100.0];
    group.bench_function("branch_and_bound_8_requests_8_robots", |b| {
        b.iter(|| branch_and_bound(&jobs, &machines))
    });
    group.bench_function("srpt_convert_8_requests_8_robots", |b| {
        b.iter(|| srpt_convert(&jobs, &machines))
    });
    group.finish();
}

criterion_group!(benches, day, ssi_repricing, sweeps, robot_decisions);
criterion_main!(benches);
