//! Each allocation mechanism pinned on a tiny field where the right answer is worked by hand.
//!
//! The field is one 100 m bed with 1 m cells (see `util::line_field`); everyone walks 1 m/s.

use sim::{
    Patch, PickerMechanism as PM, Plan, PlanInput, RunnerMechanism as RM, RunnerMode as Mode,
    Strategy, plan,
};

use crate::util::{line_field, picker, runner};

fn patch(field: &sim::Field, x_m: f64, fruit: u32) -> Patch {
    Patch {
        row: 0,
        pick_cell: field.aisle_cell(0, x_m),
        position: sim::Point::new(x_m, 0.5),
        unoccluded: fruit,
        occluded: 0,
    }
}

/// Picker A (1 fruit/s) at 0 m, picker B (0.5 fruit/s) at 90 m, no tray ever fills.
/// Patches: P0 30 fruit at 10 m, P1 20 fruit at 12 m, P2 10 fruit at 88 m.
fn two_pickers(mechanism: PM) -> Plan {
    let field = line_field();
    let patches = [
        patch(&field, 10.0, 30),
        patch(&field, 12.0, 20),
        patch(&field, 88.0, 10),
    ];
    let pickers = [
        picker(&field, 0, 0.0, 1.0, 1_000),
        picker(&field, 1, 90.0, 0.5, 1_000),
    ];
    let runners = [runner(2, field.stations()[0])];
    let input = PlanInput {
        field: &field,
        patches: &patches,
        pickers: &pickers,
        runners: &runners,
        handover_s: 2.0,
        reentry_penalty_s: 0.0,
    };
    plan(input, Strategy::new(mechanism, Mode::W, RM::Osi))
}

#[test]
fn round_robin_deals_tasks_most_fruit_first_to_pickers_fastest_first_in_turn() {
    let plan = two_pickers(PM::Rr);
    // Sorted tasks P0, P1, P2 go to A, B, A.
    assert_eq!(plan.picker_tasks, vec![vec![0, 2], vec![1]]);
    // A: 10 m + 30 s, then 78 m + 10 s = 128 s; B: 78 m + 40 s = 118 s.
    assert!(
        (plan.planned_end_s - 128.0).abs() < 1e-9,
        "{}",
        plan.planned_end_s
    );
}

#[test]
fn ordered_single_item_auctions_tasks_in_order_to_the_cheapest_bid() {
    let plan = two_pickers(PM::Osi);
    // P0: A 40 s vs B 140 s → A. P1: A 40 + 2 + 20 = 62 s vs B 78 + 40 = 118 s → A.
    // P2: A 62 + 76 + 10 = 148 s vs B 2 + 20 = 22 s → B.
    assert_eq!(plan.picker_tasks, vec![vec![0, 1], vec![2]]);
    assert!(
        (plan.planned_end_s - 62.0).abs() < 1e-9,
        "{}",
        plan.planned_end_s
    );
}

#[test]
fn sequential_single_item_takes_the_cheapest_bid_of_all_each_round() {
    let plan = two_pickers(PM::Ssi);
    // Round 1: B-P2 = 22 s is the cheapest of all six bids. Round 2: A-P1 = 12 + 20 = 32 s.
    // Round 3: A-P0 = 32 + 2 + 30 = 64 s beats B-P0 = 22 + 78 + 60 = 160 s.
    assert_eq!(plan.picker_tasks, vec![vec![1, 0], vec![2]]);
    assert!(
        (plan.planned_end_s - 64.0).abs() < 1e-9,
        "{}",
        plan.planned_end_s
    );
}

/// One picker (1 fruit/s, 10-fruit tray) standing on a 25-fruit patch at 20 m, so it fills at
/// 10 s of picking and again 10 s later. Runner 0 waits at the station (21 m away), runner 1
/// stands 1 m from the patch; handover 2 s.
fn transport(mode: Mode, mechanism: RM) -> Plan {
    let field = line_field();
    let patches = [patch(&field, 20.0, 25)];
    let pickers = [picker(&field, 0, 20.0, 1.0, 10)];
    let runners = [
        runner(1, field.stations()[0]),
        runner(2, field.aisle_cell(0, 19.0)),
    ];
    let input = PlanInput {
        field: &field,
        patches: &patches,
        pickers: &pickers,
        runners: &runners,
        handover_s: 2.0,
        reentry_penalty_s: 0.0,
    };
    plan(input, Strategy::new(PM::Osi, mode, mechanism))
}

fn required(plan: &Plan) -> Vec<f64> {
    plan.fills.iter().map(|f| f.required_s).collect()
}

#[test]
fn w_osi_gives_each_full_tray_to_the_runner_who_makes_the_picker_wait_least() {
    let plan = transport(Mode::W, RM::Osi);
    // Fill 1 at 10 s: runner 1 is there on time (delay = 2 s handover) against runner 0 arriving
    // at 21 s. Picker resumes at 12 s, fills again at 22 s: runner 1 is back at the station only
    // at 10 + 2 + 21 = 33 s, runner 0 can be there at 22 s → runner 0. Picker ends 24 + 5 = 29 s.
    assert_eq!(plan.runner_tasks, vec![vec![(0, 2)], vec![(0, 1)]]);
    assert_eq!(required(&plan), vec![10.0, 22.0]);
    assert!(
        (plan.planned_end_s - 29.0).abs() < 1e-9,
        "{}",
        plan.planned_end_s
    );
}

#[test]
fn w_rr_gives_full_trays_to_runners_in_turn_and_the_picker_bids_include_the_wait() {
    let plan = transport(Mode::W, RM::Rr);
    // Fill 1 at 10 s to runner 0, there at 21 s: resume at 23 s. Fill 2 at 33 s to runner 1,
    // there on time: resume at 35 s, end 40 s.
    assert_eq!(plan.runner_tasks, vec![vec![(0, 1)], vec![(0, 2)]]);
    assert_eq!(required(&plan), vec![10.0, 33.0]);
    assert!(
        (plan.planned_end_s - 40.0).abs() < 1e-9,
        "{}",
        plan.planned_end_s
    );
}

#[test]
fn p_modes_schedule_runners_afterwards_and_push_each_delay_into_the_later_tasks() {
    // The picking bids ignore runners: fills at 10 s and 20 s, end at 25 s before delays.
    let osi = transport(Mode::P, RM::Osi);
    // Fill 1 → runner 1 (delay 2 s), so fill 2 is needed at 22 s → runner 0 (delay 2 s).
    assert_eq!(osi.runner_tasks, vec![vec![(0, 2)], vec![(0, 1)]]);
    assert_eq!(required(&osi), vec![10.0, 22.0]);
    assert!(
        (osi.planned_end_s - 29.0).abs() < 1e-9,
        "{}",
        osi.planned_end_s
    );
    let rr = transport(Mode::P, RM::Rr);
    // Fill 1 → runner 0 (arrives 21 s: delay 13 s), fill 2 at 33 s → runner 1 (delay 2 s).
    assert_eq!(rr.runner_tasks, vec![vec![(0, 1)], vec![(0, 2)]]);
    assert_eq!(required(&rr), vec![10.0, 33.0]);
    assert!(
        (rr.planned_end_s - 40.0).abs() < 1e-9,
        "{}",
        rr.planned_end_s
    );
}

#[test]
fn e_mode_leaves_runners_unscheduled_until_execution() {
    let plan = transport(Mode::E, RM::Osi);
    assert!(plan.runner_tasks.iter().all(Vec::is_empty));
    assert_eq!(
        required(&plan),
        vec![10.0, 20.0],
        "bids include no waits in E"
    );
}

#[test]
fn a_bid_waits_for_a_runner_only_when_runner_scheduling_interweaves() {
    let w = transport(Mode::W, RM::Osi);
    let e = transport(Mode::E, RM::Osi);
    assert!(
        w.planned_end_s > e.planned_end_s,
        "W {} vs E {}",
        w.planned_end_s,
        e.planned_end_s
    );
    assert!((e.planned_end_s - 25.0).abs() < 1e-9);
}

#[test]
fn executing_the_tiny_w_osi_plan_on_the_grid_takes_the_planned_time() {
    // In a straight aisle the grid path is the Euclidean proxy, so execution matches the plan.
    let field = line_field();
    let patches = [patch(&field, 20.0, 25)];
    let pickers = [picker(&field, 0, 20.0, 1.0, 10)];
    let runners = [
        runner(1, field.stations()[0]),
        runner(2, field.aisle_cell(0, 19.0)),
    ];
    let strategy = Strategy::new(PM::Osi, Mode::W, RM::Osi);
    let input = PlanInput {
        field: &field,
        patches: &patches,
        pickers: &pickers,
        runners: &runners,
        handover_s: 2.0,
        reentry_penalty_s: 0.0,
    };
    let plan = plan(input, strategy);
    let metrics = sim::Execution::new(
        sim::ExecutionInput {
            field: &field,
            patches: &patches,
            pickers: &pickers,
            runners: &runners,
            strategy,
            handover_s: 2.0,
            step_s: 1.0,
        },
        &plan,
    )
    .run()
    .unwrap();
    assert!(
        (metrics.execution_time_s - 29.0).abs() < 1e-9,
        "{}",
        metrics.execution_time_s
    );
    // Waits are the two handovers only: 2 s + 2 s.
    assert!(
        (metrics.wait_time_s - 4.0).abs() < 1e-9,
        "{}",
        metrics.wait_time_s
    );
    assert_eq!(
        metrics
            .runners
            .iter()
            .map(|r| r.delivered)
            .collect::<Vec<_>>(),
        vec![1, 1]
    );
}

/// Plain SSI / OSI without waits (modes P and E): the cheapest bid by brute force, a bid being
/// the picker's finish plus the scenario's re-entry penalty for a patch in an aisle it left.
fn brute_force(sim: &sim::Simulator, day: &sim::Day, sequential: bool) -> Vec<Vec<usize>> {
    let field = sim.field();
    let penalty_s = sim.scenario().reentry_penalty_s;
    let aisle = |k: usize| field.aisle_of(day.patches[k].pick_cell);
    // Per picker: the aisles of its tasks so far.
    let mut visited: Vec<Vec<Option<usize>>> = vec![Vec::new(); day.pickers.len()];
    let mut order: Vec<usize> = (0..day.patches.len())
        .filter(|&k| day.patches[k].ripe() > 0)
        .collect();
    order.sort_by(|&a, &b| {
        day.patches[b]
            .ripe()
            .cmp(&day.patches[a].ripe())
            .then(a.cmp(&b))
    });
    let mut state: Vec<(f64, sim::Cell)> = day.pickers.iter().map(|p| (0.0, p.start)).collect();
    let mut tasks = vec![Vec::new(); day.pickers.len()];
    let cost = |state: &[(f64, sim::Cell)], p: usize, k: usize| {
        let (end, cell) = state[p];
        let patch = &day.patches[k];
        end + field.proxy_distance_m(cell, patch.pick_cell) / day.pickers[p].speed_m_per_s
            + day.pickers[p].picking_time_s(patch.unoccluded, patch.occluded)
    };
    let mut left = order.clone();
    while !left.is_empty() {
        let candidates: Vec<usize> = if sequential {
            (0..left.len()).collect()
        } else {
            vec![0]
        };
        let mut best = (f64::INFINITY, usize::MAX, usize::MAX);
        for &i in &candidates {
            for (p, seen) in visited.iter().enumerate() {
                let here = aisle(left[i]);
                let gone = seen.last() != Some(&here) && seen.contains(&here);
                let c = cost(&state, p, left[i]) + if gone { penalty_s } else { 0.0 };
                if (c, i, p) < best {
                    best = (c, i, p);
                }
            }
        }
        let (_, i, p) = best;
        let k = left.remove(i);
        state[p] = (cost(&state, p, k), day.patches[k].pick_cell);
        visited[p].push(aisle(k));
        tasks[p].push(k);
    }
    tasks
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]

    #[test]
    fn lazy_ssi_and_osi_agree_with_brute_force_auctions(seed in 0u64..1_000_000, runners in 1usize..=6, mode in 0usize..2) {
        let sim = sim::Simulator::new(sim::Scenario::small_field()).unwrap();
        let day = sim.day(runners, seed).unwrap();
        let mode = [Mode::P, Mode::E][mode];
        let ssi = sim.plan(&day, Strategy::new(PM::Ssi, mode, RM::Osi));
        proptest::prop_assert_eq!(ssi.picker_tasks, brute_force(&sim, &day, true));
        let osi = sim.plan(&day, Strategy::new(PM::Osi, mode, RM::Osi));
        proptest::prop_assert_eq!(osi.picker_tasks, brute_force(&sim, &day, false));
    }
}
