//! The public surface others call: JSON names, seeds, splits, strategies, snapshots.

use sim::{
    PickerMechanism, RunnerMechanism, RunnerMode, Scenario, SimError, Simulator, Strategy,
    default_runner_counts, runner_counts_for_shares, share_range, sweep,
};

fn keys(value: &serde_json::Value) -> Vec<String> {
    let mut keys: Vec<String> = value
        .as_object()
        .expect("an object")
        .keys()
        .cloned()
        .collect();
    keys.sort();
    keys
}

fn sorted(names: &[&str]) -> Vec<String> {
    let mut v: Vec<String> = names.iter().map(|s| s.to_string()).collect();
    v.sort();
    v
}

#[test]
fn run_records_and_recommendations_carry_the_cli_json_names() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let report = sweep(&sim, &[3, 4], &[Strategy::PAPER_BEST], &[1, 2]).unwrap();
    let run = serde_json::to_value(&report.runs[0]).unwrap();
    assert_eq!(
        keys(&run),
        sorted(&[
            "runner_share",
            "pickers",
            "runners",
            "picker_mechanism",
            "runner_mode",
            "runner_mechanism",
            "seed",
            "execution_time_s",
            "wait_time_s",
            "max_min_fruit_picked",
            "fruit_picked",
            "fruit_available",
            "aisle_reentries_per_picker",
        ])
    );
    assert_eq!(run["picker_mechanism"], "ssi");
    assert_eq!(run["runner_mode"], "w");
    assert_eq!(run["runner_mechanism"], "osi");
    let rec = serde_json::to_value(&report.recommendation).unwrap();
    for key in [
        "runner_share",
        "runners",
        "pickers",
        "execution_time_s",
        "ci95",
        "edge",
    ] {
        assert!(rec.get(key).is_some(), "recommendation lacks {key}");
    }
    assert_eq!(rec["ci95"].as_array().map(Vec::len), Some(2));
}

#[test]
fn the_same_seed_gives_the_same_day_and_another_seed_another_layout() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let a = sim.run(3, Strategy::PAPER_BEST, 7).unwrap();
    let b = sim.run(3, Strategy::PAPER_BEST, 7).unwrap();
    assert_eq!(a, b);
    let layout = |seed| {
        sim.day(3, seed)
            .unwrap()
            .patches
            .iter()
            .map(|p| p.ripe())
            .collect::<Vec<_>>()
    };
    assert_ne!(layout(7), layout(8));
    // The layout does not depend on the split (common random numbers across shares).
    assert_eq!(
        sim.day(2, 7).unwrap().patches,
        sim.day(5, 7).unwrap().patches
    );
}

#[test]
fn the_slowest_pickers_become_runners() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let day = sim.day(4, 1).unwrap();
    let speed = |w: usize| sim.scenario().workers[w].picking_speed_g_per_s;
    let slowest_picker = day
        .pickers
        .iter()
        .map(|p| speed(p.worker))
        .fold(f64::INFINITY, f64::min);
    let fastest_runner = day
        .runners
        .iter()
        .map(|r| speed(r.worker))
        .fold(0.0, f64::max);
    assert!(fastest_runner <= slowest_picker);
    assert_eq!((day.pickers.len(), day.runners.len()), (3, 4));
    let ranks: Vec<f64> = day.pickers.iter().map(|p| p.rank_speed()).collect();
    assert!(
        ranks.windows(2).all(|w| w[0] >= w[1]),
        "pickers fastest first: {ranks:?}"
    );
}

#[test]
fn small_teams_sweep_every_split_and_large_ones_ten_to_seventy_five_percent() {
    assert_eq!(default_runner_counts(7), vec![1, 2, 3, 4, 5, 6]);
    let large = default_runner_counts(102);
    assert_eq!(large.len(), 14);
    assert_eq!((large[0], large[13]), (10, 77));
    assert_eq!(share_range(0.1, 0.75, 0.05).len(), 14);
    assert_eq!(
        runner_counts_for_shares(10, &[0.0, 0.5, 1.0]),
        vec![1, 5, 9]
    );
}

#[test]
fn a_team_needs_a_picker_and_a_runner() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    assert!(matches!(
        sim.run(0, Strategy::PAPER_BEST, 1),
        Err(SimError::InvalidTeam(_))
    ));
    assert!(matches!(
        sim.run(7, Strategy::PAPER_BEST, 1),
        Err(SimError::InvalidTeam(_))
    ));
}

#[test]
fn there_are_eighteen_strategies_and_p_ssi_is_not_one_of_them() {
    let all = Strategy::all();
    assert_eq!(all.len(), 18);
    assert_eq!(Strategy::PAPER_BEST.to_string(), "SSI_W-OSI");
    assert!(matches!(
        "ssi".parse::<RunnerMechanism>(),
        Err(SimError::InvalidStrategy(_))
    ));
    assert_eq!(
        "OSI".parse::<PickerMechanism>().unwrap(),
        PickerMechanism::Osi
    );
    assert_eq!("e".parse::<RunnerMode>().unwrap(), RunnerMode::E);
}

#[test]
fn snapshots_show_every_agent_and_fruit_disappearing_as_the_day_goes_on() {
    let sim = Simulator::new(Scenario::small_field()).unwrap();
    let day = sim.day(3, 2).unwrap();
    let plan = sim.plan(&day, Strategy::PAPER_BEST);
    let mut execution = sim.execution(&day, &plan, Strategy::PAPER_BEST);
    let ripe = |s: &sim::Snapshot| s.patches.iter().map(|p| u64::from(p.ripe)).sum::<u64>();
    let start = execution.snapshot();
    assert_eq!((start.pickers.len(), start.runners.len()), (4, 3));
    assert_eq!(start.patches.len(), day.patches.len());
    for _ in 0..600 {
        execution.step().unwrap();
    }
    let later = execution.snapshot();
    assert!((later.time_s - 600.0).abs() < 1e-9);
    assert!(ripe(&later) < ripe(&start));
    let layout = sim.layout();
    let inside = |p: &sim::Point| {
        p.x_m >= -layout.headland_m - 1.0
            && p.x_m <= layout.length_m
            && p.y_m >= -1.0
            && p.y_m <= layout.width_m + 1.0
    };
    assert!(
        later.pickers.iter().chain(&later.runners).all(inside),
        "{later:?}"
    );
    assert_eq!(layout.beds.len(), 8);
}

#[test]
fn a_custom_field_and_team_runs_end_to_end() {
    let field = sim::FieldGeometry {
        rows: 6,
        row_length_m: 40.0,
        row_spacing_m: 1.6,
        headland_m: 4.0,
        stations: vec![sim::Point::new(-2.0, 4.8)],
    };
    let scenario =
        Scenario::custom(field, 120_000.0, 14.0, &[6.0, 5.0, 4.5, 4.0, 3.0, 2.5]).unwrap();
    let sim = Simulator::new(scenario).unwrap();
    let out = sim.run(2, Strategy::PAPER_BEST, 3).unwrap();
    assert_eq!(
        out.record.fruit_available,
        (120_000.0f64 / 14.0).round() as u64
    );
    assert_eq!(out.record.fruit_picked, out.record.fruit_available);
    assert_eq!((out.record.pickers, out.record.runners), (4, 2));
}

#[test]
fn the_nine_combinations_cross_every_picker_mechanism_with_every_mode_for_one_runner_mechanism() {
    for runner in [RunnerMechanism::Osi, RunnerMechanism::Rr] {
        let nine = Strategy::nine(runner);
        assert_eq!(nine.len(), 9);
        assert!(nine.iter().all(|s| s.runner_mechanism == runner));
        let mut pairs: Vec<_> = nine
            .iter()
            .map(|s| (s.picker_mechanism, s.runner_mode))
            .collect();
        pairs.dedup();
        assert_eq!(pairs.len(), 9, "{nine:?}");
    }
    assert!(Strategy::nine(RunnerMechanism::Osi).contains(&Strategy::PAPER_BEST));
}

#[test]
fn every_strategy_reads_back_from_the_papers_notation_and_a_bad_one_says_why() {
    for strategy in Strategy::all() {
        let text = strategy.to_string();
        assert_eq!(text.parse::<Strategy>(), Ok(strategy), "{text}");
        assert_eq!(
            text.to_lowercase().parse::<Strategy>(),
            Ok(strategy),
            "{text}"
        );
    }
    for bad in ["SSI", "SSI_W", "SSI_X-OSI", "XYZ_W-OSI", "SSI_W-SSI", ""] {
        assert!(
            matches!(bad.parse::<Strategy>(), Err(SimError::InvalidStrategy(_))),
            "{bad}"
        );
    }
}
