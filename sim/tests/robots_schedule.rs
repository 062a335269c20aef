//! The robots' schedulers (Peng 2021 Ch. 2 §4, Ch. 3 §2): exactness against brute force,
//! the bound chain, validity, and hand-worked cases.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sim::robots::schedule::{
    Assignment, Job, ScenarioJob, ScenarioPlan, branch_and_bound, branch_and_bound_limited,
    consensus, lower_bound, msa, scenario_cost_s, scenario_optimum, srlpt, srpt_convert,
};

const EPS: f64 = 1e-6;

/// Random jobs and availabilities. With `coarse` the times are multiples of 10 s, so ties
/// (equal releases, equal machine free times, jobs fitting exactly into gaps) are common:
/// those are where dominance rules go wrong.
fn instance(rng: &mut ChaCha8Rng, n: usize, m: usize, coarse: bool) -> (Vec<Job>, Vec<f64>) {
    let time = |rng: &mut ChaCha8Rng, hi: f64| {
        if coarse {
            10.0 * f64::from(rng.gen_range(0..=(hi / 10.0) as u32))
        } else {
            rng.gen_range(0.0..hi)
        }
    };
    let jobs = (0..n)
        .map(|id| Job {
            id: 100 + id,
            release_s: time(rng, 300.0),
            processing_s: 10.0 + time(rng, 150.0),
        })
        .collect();
    let available = (0..m)
        .map(|_| {
            if rng.gen_bool(0.5) {
                0.0
            } else {
                time(rng, 150.0)
            }
        })
        .collect();
    (jobs, available)
}

/// Min Σ C of `set` (indices) in some order on one machine free at `free_s`, each job as early
/// as possible: every order tried.
fn best_order(jobs: &[Job], set: &[usize], used: &mut [bool], free_s: f64) -> f64 {
    let mut best = f64::INFINITY;
    let mut any = false;
    for &i in set {
        if used[i] {
            continue;
        }
        any = true;
        used[i] = true;
        let done = jobs[i].release_s.max(free_s) + jobs[i].processing_s;
        best = best.min(done + best_order(jobs, set, used, done));
        used[i] = false;
    }
    if any { best } else { 0.0 }
}

/// The optimum by brute force: every split of the jobs among the machines (a DP over subsets
/// that tries each subset on each machine) and every order on each machine.
fn brute_force(jobs: &[Job], available: &[f64]) -> f64 {
    let n = jobs.len();
    let full = (1usize << n) - 1;
    let mut best_prev = vec![f64::INFINITY; full + 1];
    best_prev[0] = 0.0;
    for &free_s in available {
        let on_machine: Vec<f64> = (0..=full)
            .map(|mask| {
                let set: Vec<usize> = (0..n).filter(|i| mask >> i & 1 == 1).collect();
                best_order(jobs, &set, &mut vec![false; n], free_s)
            })
            .collect();
        let mut best = vec![f64::INFINITY; full + 1];
        for mask in 0..=full {
            // Every sub ⊆ mask as this machine's set, the rest on the earlier machines.
            let mut sub = mask;
            loop {
                best[mask] = best[mask].min(on_machine[sub] + best_prev[mask ^ sub]);
                if sub == 0 {
                    break;
                }
                sub = (sub - 1) & mask;
            }
        }
        best_prev = best;
    }
    best_prev[full]
}

#[test]
fn branch_and_bound_equals_brute_force_up_to_eight_requests() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    // 48 instances, half with coarse (tied) times; up to 8 jobs on 1–8 machines. Brute force
    // on 8 jobs and 8 machines is a few million steps, so the set stays small.
    for case in 0..48 {
        let n = 1 + case % 8;
        let m = 1 + rng.gen_range(0..8);
        let (jobs, available) = instance(&mut rng, n, m, case % 2 == 0);
        let exact = branch_and_bound(&jobs, &available);
        exact.check(&jobs, &available).expect("valid B&B schedule");
        let got = exact.sum_completion_s(&jobs);
        let want = brute_force(&jobs, &available);
        assert!(
            (got - want).abs() < EPS,
            "case {case}: B&B {got} ≠ brute force {want} for {jobs:?} on {available:?}"
        );
    }
}

#[test]
fn bound_below_branch_and_bound_below_srpt_convert() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for case in 0..200 {
        let n = rng.gen_range(0..=8);
        let m = rng.gen_range(1..=8);
        let (jobs, available) = instance(&mut rng, n, m, case % 2 == 0);
        let approx = srpt_convert(&jobs, &available);
        approx
            .check(&jobs, &available)
            .expect("valid SRPT-CONVERT schedule");
        let exact = branch_and_bound(&jobs, &available);
        exact.check(&jobs, &available).expect("valid B&B schedule");
        let bound = lower_bound(&jobs, &available);
        let (b, o, a) = (
            bound,
            exact.sum_completion_s(&jobs),
            approx.sum_completion_s(&jobs),
        );
        assert!(
            b <= o + EPS && o <= a + EPS,
            "case {case}: {b} ≤ {o} ≤ {a} fails"
        );
    }
}

#[test]
fn srpt_convert_is_valid_on_larger_sets() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    for case in 0..50 {
        let (jobs, available) = instance(&mut rng, 25, 1 + case % 14, case % 2 == 0);
        let schedule = srpt_convert(&jobs, &available);
        schedule.check(&jobs, &available).expect("valid schedule");
        assert!(lower_bound(&jobs, &available) <= schedule.sum_completion_s(&jobs) + EPS);
    }
}

fn job(id: usize, release_s: f64, processing_s: f64) -> Job {
    Job {
        id,
        release_s,
        processing_s,
    }
}

fn at(job: usize, machine: usize, start_s: f64) -> Assignment {
    Assignment {
        job,
        machine,
        start_s,
    }
}

#[test]
fn srpt_convert_hand_worked_two_free_robots() {
    // Two robots free now; J0 r 0 p 10, J1 r 0 p 4, J2 r 2 p 2.
    // Fast machine (speed 2): J1 runs 0–2 (4 / 2), J2 is released at 2 and runs 2–3, J0 runs
    // 3–8. Completion order J1, J2, J0; the relaxation's Σ C = 2 + 3 + 8 = 13.
    // SPT without releases on two machines: 2 | 4 | 2 + 10 → Σ C = 2 + 4 + 12 = 18 = the bound.
    // CONVERT: J1 on robot 0 at 0 (done 4), J2 on robot 1 at 2 (done 4), J0 on robot 0 (both
    // free at 4, the lower index) at 4 (done 14): Σ C = 22.
    // Optimum 20: J0 alone on one robot (10), J1 then J2 on the other (4, 6); any schedule
    // putting J0 after another job ends it at ≥ 14, so Σ C ≥ 14 + 4 + 4 = 22.
    let jobs = [job(0, 0.0, 10.0), job(1, 0.0, 4.0), job(2, 2.0, 2.0)];
    let available = [0.0, 0.0];
    let schedule = srpt_convert(&jobs, &available);
    assert_eq!(
        schedule.assignments,
        vec![at(1, 0, 0.0), at(2, 1, 2.0), at(0, 0, 4.0)]
    );
    assert_eq!(schedule.sum_completion_s(&jobs), 22.0);
    assert_eq!(lower_bound(&jobs, &available), 18.0);
    assert_eq!(
        branch_and_bound(&jobs, &available).sum_completion_s(&jobs),
        20.0
    );
}

#[test]
fn srpt_convert_hand_worked_with_a_busy_robot() {
    // Robot 1 is back at 30 s. J0 r 0 p 20, J1 r 5 p 10, J2 r 0 p 40.
    // Fast machine: speed 1 before 30, 2 after. J0 runs 0–5 (15 left); J1 (10 < 15) preempts
    // and runs 5–15; J0 runs 15–30; J2 runs at speed 2 from 30, done at 50.
    // Order J1, J0, J2; relaxation Σ C = 15 + 30 + 50 = 95 (> SPT's 10 | 20 | 50 = 80).
    // CONVERT: J1 on robot 0 at 5 (done 15); J0 on robot 0 (free 15 < 30) at 15 (done 35);
    // J2 on robot 1 at 30 (done 70). Σ C = 120, which is also optimal: J2 ends at ≥ 60 and at
    // ≥ 70 unless it takes robot 0 first, when the other two end at ≥ 40 + 60 = 100.
    let jobs = [job(0, 0.0, 20.0), job(1, 5.0, 10.0), job(2, 0.0, 40.0)];
    let available = [0.0, 30.0];
    let schedule = srpt_convert(&jobs, &available);
    assert_eq!(
        schedule.assignments,
        vec![at(1, 0, 5.0), at(0, 0, 15.0), at(2, 1, 30.0)]
    );
    assert_eq!(schedule.sum_completion_s(&jobs), 120.0);
    assert_eq!(lower_bound(&jobs, &available), 95.0);
    assert_eq!(
        branch_and_bound(&jobs, &available).sum_completion_s(&jobs),
        120.0
    );
}

#[test]
fn no_robots_schedules_nothing() {
    let jobs = [job(0, 0.0, 10.0)];
    assert!(srpt_convert(&jobs, &[]).assignments.is_empty());
    assert_eq!(lower_bound(&jobs, &[]), f64::INFINITY);
    assert!(!branch_and_bound_limited(&jobs, &[], 10).proven_optimal);
}

#[test]
fn node_limit_is_reported() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let (jobs, available) = instance(&mut rng, 8, 2, false);
    let cut = branch_and_bound_limited(&jobs, &available, 3);
    assert!(!cut.proven_optimal);
    assert_eq!(cut.nodes, 3);
    cut.schedule
        .check(&jobs, &available)
        .expect("the incumbent is valid");
    let full = branch_and_bound_limited(&jobs, &available, u64::MAX);
    assert!(full.proven_optimal);
    assert!(full.nodes > 3);
}

#[test]
fn check_rejects_infeasible_schedules() {
    let jobs = [job(0, 5.0, 10.0), job(1, 0.0, 10.0)];
    let available = [0.0, 20.0];
    let ok = |a: Vec<Assignment>| sim::robots::schedule::Schedule { assignments: a };
    assert!(
        ok(vec![at(1, 0, 0.0), at(0, 0, 10.0)])
            .check(&jobs, &available)
            .is_ok()
    );
    for bad in [
        vec![at(1, 0, 0.0)],                                 // job 0 missing
        vec![at(1, 0, 0.0), at(0, 0, 4.0)],                  // before release, and overlap
        vec![at(1, 0, 0.0), at(0, 0, 5.0)],                  // overlap
        vec![at(1, 1, 0.0), at(0, 0, 5.0)],                  // robot 1 not back yet
        vec![at(1, 2, 0.0), at(0, 0, 5.0)],                  // no robot 2
        vec![at(1, 0, 0.0), at(0, 0, 10.0), at(0, 1, 20.0)], // job 0 twice
        vec![at(1, 0, 0.0), at(0, 0, 10.0), at(7, 1, 20.0)], // unknown job
    ] {
        assert!(ok(bad.clone()).check(&jobs, &available).is_err(), "{bad:?}");
    }
}

/// A scenario request from its geometry: robot one-way Δt_u, fill Δt_f, picker one-way Δt_uP;
/// Δt_L = 5 s, Δt_UL = 15 s.
fn request(id: usize, full_s: f64, robot_way_s: f64, picker_way_s: f64, near: bool) -> ScenarioJob {
    ScenarioJob {
        job: job(
            id,
            (full_s - robot_way_s).max(0.0),
            2.0 * robot_way_s + 5.0 + 15.0,
        ),
        full_s,
        resume_delay_s: robot_way_s + 5.0,
        self_transport_s: 2.0 * picker_way_s + 15.0,
        near_row_end: near,
    }
}

#[test]
fn srlpt_rejection_hand_worked() {
    // One robot free now.
    // A: full 30, robot way 30 → release 0, p 80, resume 35; picker way 32.5 → carries in 80,
    //    done by 110.
    // B: full 20, robot way 20 → release 0, p 60, resume 25; picker way 17.5 → done by 70.
    // C: near the row end → rejected (carries in 2·2.5 + 15 = 20).
    // D: full 60, robot way 10 → release 50, p 40, resume 15; picker way 12.5 → done by 100.
    // At 0 the pool is {A, B}: A (longest) leaves at 0, picker resumes at 35 ≤ 110: served;
    // the robot is back at 80. At 80 the pool is {B, D}: B would resume at 105 > 70, rejected;
    // D would resume at 95 ≤ 100: served at 80.
    // Σ Δt_N = A (35 − 30) + D (95 − 60) + B 50 + C 20 = 110.
    let jobs = [
        request(0, 30.0, 30.0, 32.5, false),
        request(1, 20.0, 20.0, 17.5, false),
        request(2, 15.0, 5.0, 2.5, true),
        request(3, 60.0, 10.0, 12.5, false),
    ];
    let plan = srlpt(&jobs, &[0.0]);
    assert_eq!(
        plan.schedule.assignments,
        vec![at(0, 0, 0.0), at(3, 0, 80.0)]
    );
    assert_eq!(plan.rejected, vec![2, 1]);
    assert_eq!(scenario_cost_s(&jobs, &plan), 110.0);
    // Serving B first instead costs 130 or 120 (A or D then misses its self-transport time).
    let best = scenario_optimum(&jobs, &[0.0]).expect("small set");
    assert_eq!(scenario_cost_s(&jobs, &best), 110.0);
}

fn scenario(rng: &mut ChaCha8Rng, n: usize) -> Vec<ScenarioJob> {
    (0..n)
        .map(|id| {
            let robot_way_s = rng.gen_range(10.0..70.0);
            let picker_way_s = robot_way_s * rng.gen_range(0.8..3.0);
            request(
                id,
                rng.gen_range(0.0..300.0),
                robot_way_s,
                picker_way_s,
                rng.gen_bool(0.1),
            )
        })
        .collect()
}

/// Every request once, near-end ones rejected, the robot schedule feasible, and no request
/// served later than its picker could have carried it.
fn assert_valid_plan(jobs: &[ScenarioJob], available: &[f64], plan: &ScenarioPlan) {
    let served: Vec<_> = jobs
        .iter()
        .filter(|j| !plan.rejected.contains(&j.job.id))
        .map(|j| j.job)
        .collect();
    assert_eq!(served.len() + plan.rejected.len(), jobs.len(), "{plan:?}");
    plan.schedule
        .check(&served, available)
        .expect("valid robot schedule");
    for a in &plan.schedule.assignments {
        let j = jobs.iter().find(|j| j.job.id == a.job).expect("known job");
        assert!(!j.rejected_at(a.start_s), "{j:?} served at {}", a.start_s);
    }
}

#[test]
fn srlpt_valid_and_never_better_than_the_optimum() {
    let mut rng = ChaCha8Rng::seed_from_u64(15);
    // Small sets: the optimum enumerates every served subset and runs B&B on each.
    for case in 0..40 {
        let jobs = scenario(&mut rng, 1 + case % 7);
        let available: Vec<f64> = (0..1 + case % 3)
            .map(|_| rng.gen_range(0.0..60.0))
            .collect();
        let heuristic = srlpt(&jobs, &available);
        assert_valid_plan(&jobs, &available, &heuristic);
        let best = scenario_optimum(&jobs, &available).expect("small set");
        assert_valid_plan(&jobs, &available, &best);
        let (h, o) = (
            scenario_cost_s(&jobs, &heuristic),
            scenario_cost_s(&jobs, &best),
        );
        assert!(o <= h + EPS, "case {case}: optimum {o} > SRLPT {h}");
        // Brute force over served subsets agrees with the optimum.
        let mut want = f64::INFINITY;
        for mask in 0u32..(1 << jobs.len()) {
            let serve = |i: usize| mask >> i & 1 == 1 && !jobs[i].near_row_end;
            let robot: Vec<Job> = (0..jobs.len())
                .filter(|&i| serve(i))
                .map(|i| jobs[i].job)
                .collect();
            let mut cost = if robot.is_empty() {
                0.0
            } else {
                brute_force(&robot, &available)
            };
            for (i, j) in jobs.iter().enumerate() {
                cost += if serve(i) {
                    j.resume_delay_s - j.full_s - j.job.processing_s
                } else {
                    j.self_transport_s
                };
            }
            want = want.min(cost);
        }
        assert!(
            (o - want).abs() < EPS,
            "case {case}: optimum {o} ≠ brute force {want}"
        );
    }
}

#[test]
fn consensus_hand_worked() {
    // N = 3 requests, three plans.
    // Plan 1 serves 10, 11 and rejects 12: scores 3−1 = 2, 3−2 = 1, −1.
    // Plan 2 serves 11, 10, 12:             11: 2, 10: 1, 12: 0.
    // Plan 3 serves 11 and rejects 10, 12:  11: 2, 10: −1, 12: −1.
    // Totals: 11: 5, 10: 2, 12: −2 → order 11, 10; 12 is rejected.
    let plan = |served: &[usize], rejected: &[usize]| ScenarioPlan {
        schedule: sim::robots::schedule::Schedule {
            assignments: served
                .iter()
                .enumerate()
                .map(|(k, &id)| at(id, 0, 10.0 * k as f64))
                .collect(),
        },
        rejected: rejected.to_vec(),
    };
    let plans = [
        plan(&[10, 11], &[12]),
        plan(&[11, 10, 12], &[]),
        plan(&[11], &[10, 12]),
    ];
    let c = consensus(&plans, &[10, 11, 12]);
    assert_eq!(c.scores, vec![(11, 5), (10, 2), (12, -2)]);
    assert_eq!(c.order, vec![11, 10]);
    assert_eq!(c.rejected, vec![12]);
    // Ties keep the requests' order: one plan serving 20 only, one serving 21 only, N = 2:
    // both score 1 − 1 = 0.
    let c = consensus(&[plan(&[20], &[21]), plan(&[21], &[20])], &[21, 20]);
    assert_eq!(c.scores, vec![(21, 0), (20, 0)]);
    assert_eq!(c.order, vec![21, 20]);
}

#[test]
fn msa_of_identical_scenarios_is_their_plan() {
    // M copies of one scenario: every served request keeps its order (scores M·(N − O) fall
    // with O), every rejected one scores −M.
    let mut rng = ChaCha8Rng::seed_from_u64(16);
    for case in 0..20 {
        let jobs = scenario(&mut rng, 5 + case);
        let available = [0.0, 20.0, 45.0];
        let plan = srlpt(&jobs, &available);
        let c = msa(&vec![jobs.clone(); 7], &available);
        assert_eq!(c.order, plan.served().collect::<Vec<_>>());
        let mut rejected = plan.rejected.clone();
        let mut flagged = c.rejected.clone();
        rejected.sort_unstable();
        flagged.sort_unstable();
        assert_eq!(flagged, rejected);
    }
}
