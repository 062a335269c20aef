use std::time::Duration;

use chrono::NaiveDate;
use importers::Fruit::{self, Raspberry, Strawberry};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::planning::testing::{TableModel, team};
use crate::planning::{Method, Plan, PlanOptions, SpeedModel, TeamWork, plan};

fn date() -> NaiveDate {
    NaiveDate::from_ymd_opt(2021, 7, 1).unwrap()
}

/// A random day: `teams` teams of one or two fields (strawberry, raspberry or both), and
/// `workers` workers each known at a random subset of the two fruits (the others unknown, at
/// the default speed).
fn day(seed: u64, teams: usize, workers: usize) -> (Vec<TeamWork>, TableModel, Vec<String>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let fruits = [Strawberry, Raspberry];
    let work: Vec<TeamWork> = (0..teams)
        .map(|t| {
            let fields: Vec<(String, Fruit, u64)> = (0..rng.gen_range(1..=2))
                .map(|f| {
                    (
                        format!("F{t}{f}"),
                        fruits[rng.gen_range(0..2)],
                        rng.gen_range(5_000..60_000),
                    )
                })
                .collect();
            let fields: Vec<(&str, Fruit, u64)> = fields
                .iter()
                .map(|(i, f, y)| (i.as_str(), *f, *y))
                .collect();
            team(&format!("L{t}"), &fields)
        })
        .collect();
    let mut model = TableModel::new(0.8);
    let ids: Vec<String> = (0..workers).map(|w| format!("W{w:02}")).collect();
    for id in &ids {
        for fruit in fruits {
            if rng.gen_bool(0.7) {
                model = model.known(id, fruit, rng.gen_range(1.0..5.0), rng.gen_range(0..=5));
            }
        }
    }
    (work, model, ids)
}

fn options() -> PlanOptions {
    PlanOptions {
        // Far more than these small days need: the search always finishes.
        opt_budget: Some(Duration::from_secs(600)),
        ..PlanOptions::default()
    }
}

fn planned(method: Method, day: &(Vec<TeamWork>, TableModel, Vec<String>)) -> Plan {
    plan(date(), method, &day.0, &day.2, &day.1, &options()).unwrap()
}

/// Every allocation of the day with no empty team and at most `unskilled_limit` workers on a
/// fruit they have no data for: the least longest ept (Eq. 1 written out again: Σ over a
/// team's fruits of yield ÷ summed speed), and the least max − min ept among the allocations
/// that reach it.
fn enumerated_optimum(
    day: &(Vec<TeamWork>, TableModel, Vec<String>),
    unskilled_limit: usize,
) -> (f64, f64) {
    let (teams, model, workers) = day;
    let fruits = [Strawberry, Raspberry];
    // Per team, the yield of each of the two fruits; per worker, the speeds and whether
    // they are skilled for each team.
    let yields: Vec<[f64; 2]> = teams
        .iter()
        .map(|t| {
            fruits.map(|fruit| {
                t.fields
                    .iter()
                    .filter(|f| f.fruit == fruit)
                    .map(|f| f.estimated_yield_g as f64)
                    .sum()
            })
        })
        .collect();
    let speeds: Vec<[f64; 2]> = workers
        .iter()
        .map(|w| fruits.map(|fruit| model.speed_g_per_s(w, fruit)))
        .collect();
    let skilled: Vec<Vec<bool>> = workers
        .iter()
        .map(|w| {
            teams
                .iter()
                .map(|t| t.fields.iter().all(|f| model.skilled(w, f.fruit)))
                .collect()
        })
        .collect();
    let (n, k) = (workers.len(), teams.len());
    let mut best = (f64::MAX, f64::MAX);
    let mut keys = Vec::new();
    for code in 0..k.pow(n as u32) {
        let mut rest = code;
        let mut sums = vec![[0.0; 2]; k];
        let mut sizes = vec![0; k];
        let mut unskilled = 0;
        for w in 0..n {
            let t = rest % k;
            rest /= k;
            sums[t][0] += speeds[w][0];
            sums[t][1] += speeds[w][1];
            sizes[t] += 1;
            unskilled += usize::from(!skilled[w][t]);
        }
        if unskilled > unskilled_limit || sizes.contains(&0) {
            continue;
        }
        let epts: Vec<f64> = (0..k)
            .map(|t| {
                (0..2)
                    .filter(|&f| yields[t][f] > 0.0)
                    .map(|f| yields[t][f] / sums[t][f])
                    .sum()
            })
            .collect();
        let longest = epts.iter().copied().fold(f64::MIN, f64::max);
        let shortest = epts.iter().copied().fold(f64::MAX, f64::min);
        best.0 = best.0.min(longest);
        keys.push((longest, longest - shortest));
    }
    best.1 = keys
        .iter()
        .filter(|key| key.0 <= best.0 * (1.0 + 1e-9))
        .map(|key| key.1)
        .fold(f64::MAX, f64::min);
    best
}

fn unskilled_count(plan: &Plan) -> usize {
    plan.teams
        .iter()
        .flat_map(|t| &t.workers)
        .filter(|w| w.fruit_level < 0)
        .count()
}

#[test]
fn on_small_days_opt_is_the_optimum_of_an_exhaustive_enumeration() {
    // Sizes up to the 12 workers in 3 teams; the largest enumerations (3^12 = 531,441
    // allocations) are the slow part, so few of them.
    let sizes = [
        (1, 3),
        (2, 2),
        (2, 5),
        (2, 9),
        (3, 3),
        (3, 6),
        (3, 8),
        (3, 10),
        (2, 12),
        (3, 12),
    ];
    for (seed, &(teams, workers)) in sizes.iter().enumerate() {
        for round in 0..3 {
            let day = day(seed as u64 * 10 + round, teams, workers);
            let rr3 = planned(Method::Rr3, &day);
            let opt = planned(Method::Opt, &day);
            // RR3's count, and one more for each team it left empty (see `allocate_on`).
            let empty = rr3.teams.iter().filter(|t| t.workers.is_empty()).count();
            let limit = unskilled_count(&rr3) + empty;
            let (best, spread) = enumerated_optimum(&day, limit);
            let got = &opt.metrics;
            let what = format!("{teams} teams, {workers} workers, round {round}");
            assert!(
                (got.execution_time_s - best).abs() <= 1e-9 * best,
                "{what}: opt {} vs optimum {best}",
                got.execution_time_s
            );
            assert!(
                (got.max_min_ept_s - spread).abs() <= 1e-6 * best,
                "{what}: opt's max − min {} vs {spread}",
                got.max_min_ept_s
            );
            assert!(unskilled_count(&opt) <= limit, "{what}");
            assert!(opt.teams.iter().all(|t| !t.workers.is_empty()), "{what}");
            let search = opt.search.expect("opt reports its search");
            assert!(search.proved_optimal && !search.stopped_early, "{what}");
        }
    }
}

#[test]
fn opt_lies_between_the_lower_bound_and_rr3_and_keeps_rr3s_rules() {
    for seed in 0..12 {
        let teams = 2 + seed as usize % 5;
        let day = day(100 + seed, teams, 10 * teams + seed as usize);
        let rr3 = planned(Method::Rr3, &day);
        let opt = planned(Method::Opt, &day);
        let (bound, opt_s, rr3_s) = (
            opt.metrics.lower_bound_s,
            opt.metrics.execution_time_s,
            rr3.metrics.execution_time_s,
        );
        assert!(bound.is_finite() && opt_s.is_finite() && rr3_s.is_finite());
        assert!(
            bound <= opt_s * (1.0 + 1e-9),
            "seed {seed}: {bound} > {opt_s}"
        );
        assert!(opt_s <= rr3_s, "seed {seed}: opt {opt_s} > rr3 {rr3_s}");
        let empty = rr3.teams.iter().filter(|t| t.workers.is_empty()).count();
        assert!(
            unskilled_count(&opt) <= unskilled_count(&rr3) + empty,
            "seed {seed}"
        );
        assert!(
            opt.teams.iter().all(|t| !t.workers.is_empty()),
            "seed {seed}"
        );
        let placed: usize = opt.teams.iter().map(|t| t.workers.len()).sum();
        assert_eq!(placed, day.2.len(), "seed {seed}");
        // The same input gives the same plan.
        assert_eq!(planned(Method::Opt, &day), opt, "seed {seed}");
    }
}

#[test]
fn with_no_time_opt_keeps_rr3s_teams_and_says_it_stopped_early() {
    let day = day(7, 4, 40);
    let rr3 = planned(Method::Rr3, &day);
    let options = PlanOptions {
        opt_budget: Some(Duration::ZERO),
        ..PlanOptions::default()
    };
    let opt = plan(date(), Method::Opt, &day.0, &day.2, &day.1, &options).unwrap();
    let search = opt.search.expect("opt reports its search");
    assert!(search.stopped_early && !search.proved_optimal);
    assert_eq!(search.changes, 0);
    let members = |p: &Plan| -> Vec<Vec<String>> {
        p.teams
            .iter()
            .map(|t| t.workers.iter().map(|w| w.worker_id.clone()).collect())
            .collect()
    };
    assert_eq!(members(&opt), members(&rr3));
}

#[test]
fn an_evaluation_budget_cuts_the_search_the_same_way_every_run() {
    let day = day(11, 5, 70);
    let rr3 = planned(Method::Rr3, &day);
    let finished = planned(Method::Opt, &day);
    let total = finished.search.expect("search").evaluations;
    assert!(total > 0);
    // A third of the work the finished search did, with all the time in the world: the cut
    // falls at the same evaluation in every run, so the plans are equal.
    let cut = PlanOptions {
        opt_evaluations: Some(total / 3),
        ..options()
    };
    let first = plan(date(), Method::Opt, &day.0, &day.2, &day.1, &cut).unwrap();
    let second = plan(date(), Method::Opt, &day.0, &day.2, &day.1, &cut).unwrap();
    assert_eq!(first, second);
    let search = first.search.expect("search");
    assert!(search.stopped_early && !search.proved_optimal, "{search:?}");
    assert!(search.evaluations >= total / 3, "{search:?}");
    assert!(first.metrics.execution_time_s <= rr3.metrics.execution_time_s);
    assert!(finished.metrics.execution_time_s <= first.metrics.execution_time_s);

    let none = PlanOptions {
        opt_evaluations: Some(0),
        ..options()
    };
    let unsearched = plan(date(), Method::Opt, &day.0, &day.2, &day.1, &none).unwrap();
    assert_eq!(unsearched.teams, rr3.teams);
    assert_eq!(unsearched.search.expect("search").changes, 0);
}

#[test]
fn the_relaxed_start_keeps_the_rules_and_is_left_out_on_days_too_large() {
    use super::super::roster::Roster;
    use super::relaxed::{MOST_PAIRS, relaxed_start};

    let mut relaxed = 0;
    for seed in 0..20 {
        let teams = 2 + seed as usize % 6;
        let day = day(300 + seed, teams, 6 * teams + seed as usize);
        let roster = Roster::new(&day.0, day.2.iter().map(String::as_str), &day.1).unwrap();
        // The search's limit (RR3's count, see `allocate_on`), and a looser one.
        let rr3 = planned(Method::Rr3, &day);
        let empty = rr3.teams.iter().filter(|t| t.workers.is_empty()).count();
        let rr3_limit = unskilled_count(&rr3) + empty;
        for limit in [rr3_limit, rr3_limit + 5] {
            let Some(start) = relaxed_start(&roster, limit) else {
                continue;
            };
            relaxed += 1;
            assert_eq!(start.len(), day.2.len(), "seed {seed}: a team per worker");
            for team in 0..teams {
                assert!(start.contains(&team), "seed {seed}: team {team} is empty");
            }
            let new_to_fruit = (0..start.len())
                .filter(|&w| !roster.skilled(w, start[w]))
                .count();
            assert!(
                new_to_fruit <= limit,
                "seed {seed}: {new_to_fruit} > {limit}"
            );
            assert_eq!(
                relaxed_start(&roster, limit),
                Some(start),
                "seed {seed}: the same start"
            );
        }
    }
    // Rounding can break a rule (then the search starts from RR3 alone); the repair kept
    // them on every one of these days.
    assert_eq!(relaxed, 40, "starts given");

    let large = day(7, 10, MOST_PAIRS / 10 + 1);
    let roster = Roster::new(&large.0, large.2.iter().map(String::as_str), &large.1).unwrap();
    assert_eq!(relaxed_start(&roster, 1_000), None);
}

#[test]
fn the_relaxed_bound_is_the_lp_bound_on_single_fruit_days_and_below_every_plan() {
    use super::super::roster::Roster;
    use super::relaxed::relaxed_bound_s;

    for seed in 0..8 {
        // Small enough for the exhaustive stage: the optimum is known.
        let teams = 2 + seed as usize % 2;
        let mut day = day(500 + seed, teams, 4 * teams);
        let roster = Roster::new(&day.0, day.2.iter().map(String::as_str), &day.1).unwrap();
        let relaxed = relaxed_bound_s(&roster, None).expect("a bound");
        // No plan does better than the relaxation: the exhaustive optimum is above it.
        let opt = planned(Method::Opt, &day);
        assert!(opt.search.expect("search").proved_optimal, "seed {seed}");
        assert!(
            relaxed <= opt.metrics.execution_time_s * (1.0 + 1e-9),
            "seed {seed}: {relaxed} > {}",
            opt.metrics.execution_time_s
        );

        // Each team on one field: the two relaxations are the same programme.
        for team in &mut day.0 {
            team.fields.truncate(1);
        }
        let roster = Roster::new(&day.0, day.2.iter().map(String::as_str), &day.1).unwrap();
        let relaxed = relaxed_bound_s(&roster, None).expect("a bound");
        let paper = planned(Method::Rr3, &day).metrics.lower_bound_s;
        assert!(
            (relaxed - paper).abs() <= 1e-6 * paper,
            "seed {seed}: {relaxed} against {paper}"
        );
    }
}
