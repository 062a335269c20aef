use super::*;
use crate::{Point, RunnerMechanism, Scenario, Simulator};

/// SSI by exhaustion: every round, every remaining (picker, task) bid evaluated exactly
/// against the runners' schedules of that round, the cheapest winning (ties: task order,
/// then picker order).
fn exhaustive_ssi(input: PlanInput<'_>, strategy: Strategy) -> Vec<Vec<usize>> {
    let mut planner = Planner::new(input, strategy);
    let order = task_order(input.patches);
    let mut taken = vec![false; order.len()];
    for _ in 0..order.len() {
        let mut best = (f64::INFINITY, usize::MAX, usize::MAX);
        for (rank, &k) in order.iter().enumerate() {
            if taken[rank] {
                continue;
            }
            for p in 0..input.pickers.len() {
                let cost = planner.bid(p, k, Pass::Evaluate).cost;
                if (cost, rank, p) < best {
                    best = (cost, rank, p);
                }
            }
        }
        planner.bid(best.2, order[best.1], Pass::Commit);
        taken[best.1] = true;
    }
    planner.tasks
}

#[test]
fn lazy_ssi_whilst_scheduling_osi_runners_agrees_with_exhaustive_ssi() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let strategy = Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi);
    for runners in 1..=5 {
        for seed in 1..=3 {
            let day = sim.day(runners, seed).unwrap();
            let input = PlanInput {
                field: sim.field(),
                patches: &day.patches,
                pickers: &day.pickers,
                runners: &day.runners,
                handover_s: sim.scenario().handover_s,
                reentry_penalty_s: sim.scenario().reentry_penalty_s,
            };
            assert_eq!(
                plan(input, strategy).picker_tasks,
                exhaustive_ssi(input, strategy),
                "{runners} runners, seed {seed}"
            );
        }
    }
}

#[test]
fn lazy_ssi_agrees_with_exhaustive_ssi_with_two_stations_and_mixed_walking_speeds() {
    // Both row ends have a station, runners walk at different speeds and trays are small,
    // so idle gaps in the runners' schedules and bids with two fills come into play; SSI
    // without waits (modes P and E) takes its tasks from the same lazy queues.
    let mut scenario = Scenario::small_field();
    scenario.field.stations = vec![Point::new(-1.5, 6.0), Point::new(26.5, 3.0)];
    scenario.capacity = crate::Capacity::Fruit(14);
    for (i, worker) in scenario.workers.iter_mut().enumerate() {
        worker.speed_m_per_s = [0.7, 1.3, 1.0, 1.6, 0.9, 1.2, 0.8][i];
    }
    let sim = Simulator::new(scenario).unwrap();
    let strategies = [
        Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi),
        Strategy::new(PickerMechanism::Ssi, RunnerMode::P, RunnerMechanism::Osi),
        Strategy::new(PickerMechanism::Ssi, RunnerMode::E, RunnerMechanism::Rr),
    ];
    for strategy in strategies {
        for runners in 1..=4 {
            for seed in 1..=2 {
                let day = sim.day(runners, seed).unwrap();
                let input = PlanInput {
                    field: sim.field(),
                    patches: &day.patches,
                    pickers: &day.pickers,
                    runners: &day.runners,
                    handover_s: sim.scenario().handover_s,
                    reentry_penalty_s: sim.scenario().reentry_penalty_s,
                };
                assert_eq!(
                    plan(input, strategy).picker_tasks,
                    exhaustive_ssi(input, strategy),
                    "{strategy}, {runners} runners, seed {seed}"
                );
            }
        }
    }
}

#[test]
fn planned_tasks_run_forward_in_time_and_the_last_picking_task_ends_the_day() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let strategy = Strategy::new(PickerMechanism::Ssi, RunnerMode::W, RunnerMechanism::Osi);
    let day = sim.day(2, 7).unwrap();
    let plan = sim.plan(&day, strategy);
    assert_eq!(plan.picker_task_times_s.len(), plan.picker_tasks.len());
    let mut latest: f64 = 0.0;
    for (tasks, times) in plan.picker_tasks.iter().zip(&plan.picker_task_times_s) {
        assert_eq!(tasks.len(), times.len());
        let mut previous_end = 0.0;
        for &(start, end) in times {
            assert!(
                start >= previous_end && end > start,
                "{start}..{end} after {previous_end}"
            );
            previous_end = end;
        }
        latest = latest.max(previous_end);
    }
    assert_eq!(latest, plan.planned_end_s);
    for (tasks, arrivals) in plan.runner_tasks.iter().zip(&plan.runner_arrivals_s) {
        assert_eq!(tasks.len(), arrivals.len());
        for (&(picker, fill), &arrive_s) in tasks.iter().zip(arrivals) {
            let planned = plan
                .fills
                .iter()
                .find(|f| f.picker == picker && f.fill == fill);
            // A runner may arrive early and wait, but the tray exists.
            assert!(planned.is_some() && arrive_s >= 0.0);
        }
        for pair in arrivals.windows(2) {
            assert!(
                pair[0] <= pair[1],
                "a runner's schedule runs forward: {pair:?}"
            );
        }
    }
}
