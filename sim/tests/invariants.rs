//! Invariants that must hold on any field, team and strategy.

use proptest::prelude::*;
use sim::{
    Capacity, Crop, FieldGeometry, Point, RowCount, Scenario, Simulator, Strategy as Allocation,
    Worker,
};

#[derive(Debug, Clone)]
struct Case {
    scenario: Scenario,
    runners: usize,
    strategy: Allocation,
    seed: u64,
}

fn case() -> impl Strategy<Value = Case> {
    (
        1usize..=3,
        8.0f64..30.0,
        1.5f64..2.5,
        2.0f64..4.0,
        0.0f64..1.0,
        1.0f64..5.0,
    )
        .prop_flat_map(|(rows, length, spacing, headland, station_y, patch)| {
            (
                Just((rows, length, spacing, headland, station_y, patch)),
                prop::collection::vec((0u32..80, 0u32..30), rows),
                prop::collection::vec(2.0f64..9.0, 2..=6),
                10.0f64..20.0,
                5u32..=40,
                0usize..18,
                any::<u64>(),
                0.3f64..1.0,
            )
        })
        .prop_flat_map(
            |(geo, counts, speeds, weight, capacity, strategy, seed, factor)| {
                let n = speeds.len();
                (
                    Just((
                        geo, counts, speeds, weight, capacity, strategy, seed, factor,
                    )),
                    1..n,
                )
            },
        )
        .prop_map(
            |((geo, counts, speeds, weight, capacity, strategy, seed, factor), runners)| {
                let (rows, length, spacing, headland, station_y, patch) = geo;
                Case {
                    scenario: Scenario {
                        name: "random".into(),
                        field: FieldGeometry {
                            rows,
                            row_length_m: length,
                            row_spacing_m: spacing,
                            headland_m: headland,
                            stations: vec![Point::new(
                                -headland / 2.0,
                                station_y * rows as f64 * spacing,
                            )],
                        },
                        crop: Crop::RowCounts(
                            counts
                                .into_iter()
                                .map(|(unoccluded, occluded)| RowCount {
                                    unoccluded,
                                    occluded,
                                })
                                .collect(),
                        ),
                        fruit_weight_g: weight,
                        patch_length_m: patch,
                        occluded_speed_factor: factor,
                        capacity: Capacity::Fruit(capacity),
                        handover_s: 3.0,
                        step_s: 1.0,
                        reentry_penalty_s: sim::REENTRY_PENALTY_S,
                        workers: speeds
                            .into_iter()
                            .map(|g| Worker {
                                picking_speed_g_per_s: g,
                                speed_m_per_s: 1.0,
                            })
                            .collect(),
                    },
                    runners,
                    strategy: Allocation::all()[strategy],
                    seed,
                }
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_fruit_is_picked_once_within_capacity_and_no_wait_is_negative(c in case()) {
        let sim = Simulator::new(c.scenario.clone()).unwrap();
        let day = sim.day(c.runners, c.seed).unwrap();
        let plan = sim.plan(&day, c.strategy);
        let execution = sim.execution(&day, &plan, c.strategy);
        let m = execution.run().unwrap();

        // Each patch with fruit is one picker's task, exactly once; empty patches no one's.
        let mut owners = vec![0; day.patches.len()];
        for tasks in &plan.picker_tasks {
            for &k in tasks {
                owners[k] += 1;
            }
        }
        for (k, p) in day.patches.iter().enumerate() {
            prop_assert_eq!(owners[k], usize::from(p.ripe() > 0), "patch {}", k);
        }
        let available: u64 = day.patches.iter().map(|p| u64::from(p.ripe())).sum();
        prop_assert_eq!(m.fruit_available, available);
        prop_assert_eq!(m.fruit_picked, available);
        prop_assert_eq!(m.pickers.iter().map(|p| p.fruit_picked).sum::<u64>(), available);

        let longest_picking = m.pickers.iter().map(|p| p.picking_time_s).fold(0.0, f64::max);
        prop_assert!(m.execution_time_s + 1e-9 >= longest_picking, "{} < {}", m.execution_time_s, longest_picking);
        for (i, p) in m.pickers.iter().enumerate() {
            let spec = &day.pickers[i];
            prop_assert!(p.max_held_fruit <= spec.capacity_fruit);
            prop_assert!(p.wait_time_s >= f64::from(p.fills) * 3.0 - 1e-9, "every fill waits at least the handover");
            // Pure picking time is exactly u/s_u + o/s_o over the picker's patches.
            let pure: f64 = plan.picker_tasks[i].iter().map(|&k| spec.picking_time_s(day.patches[k].unoccluded, day.patches[k].occluded)).sum();
            prop_assert!((p.picking_time_s - pure).abs() <= 1e-6 * pure.max(1.0), "{} vs {}", p.picking_time_s, pure);
            prop_assert!(p.efficiency >= 0.0 && p.efficiency <= 1.0 + 1e-9);
        }
        prop_assert!(m.wait_time_s >= 0.0);
        let trays: u32 = m.pickers.iter().map(|p| p.fills).sum();
        prop_assert_eq!(m.runners.iter().map(|r| r.delivered).sum::<u32>(), trays, "every full tray reaches a station");
    }
}
