//! A recommended split is never a boundary of what was tried, unless nothing lies beyond it
//! (issue 12): the sweep goes past an edge until the time rises, and says when it could not.

use sim::{
    Edge, FieldGeometry, Point, Scenario, Simulator, Strategy, SweepReport, default_runner_counts,
    sweep_past_edges, sweep_with_progress,
};

/// A team of `workers` with picking speeds spread evenly over `speeds_g_per_s`, each with
/// `kg_each` of the day's yield, on `rows` rows of `row_length_m` with the station in the
/// middle of the near headland, and trays of `tray_g`.
fn team(
    rows: usize,
    row_length_m: f64,
    speeds_g_per_s: (f64, f64),
    workers: usize,
    kg_each: f64,
    tray_g: f64,
) -> Simulator {
    let field = FieldGeometry {
        rows,
        row_length_m,
        row_spacing_m: 1.5,
        headland_m: 3.0,
        stations: vec![Point::new(-1.5, rows as f64 * 0.75)],
    };
    let (slowest, fastest) = speeds_g_per_s;
    let speeds: Vec<f64> = (0..workers)
        .map(|i| slowest + (fastest - slowest) * i as f64 / (workers - 1) as f64)
        .collect();
    let yield_g = kg_each * 1_000.0 * workers as f64;
    let mut scenario = Scenario::custom(field, yield_g, 15.0, &speeds).unwrap();
    scenario.capacity = sim::Capacity::Grams(tray_g);
    Simulator::new(scenario).unwrap()
}

/// Slow pickers on a short field: a tray takes half an hour or more to fill and a runner's
/// trip well under a minute, so one runner keeps every picker going and each extra runner is
/// a picker lost.
fn one_runner_is_enough(workers: usize) -> Simulator {
    if workers <= 10 {
        team(4, 20.0, (2.0, 2.0), workers, 12.0, 4_000.0)
    } else {
        // Enough patches for every picker, and speeds spread so trays do not all fill at once.
        team(20, 30.0, (0.4, 0.9), workers, 5.0, 4_000.0)
    }
}

// Three seeds: the differences between splits here are whole picker-shares of the day (tens
// of per cent), far beyond the seed-to-seed spread.
const SEEDS: [u64; 3] = [1, 2, 3];

fn swept(sim: &Simulator) -> SweepReport {
    let counts = default_runner_counts(sim.team_size());
    sweep_past_edges(
        sim,
        &counts,
        &[Strategy::PAPER_BEST],
        &SEEDS,
        &|_| {},
        &|| {},
    )
    .unwrap()
}

fn mean_at(report: &SweepReport, runners: usize) -> f64 {
    report
        .points
        .iter()
        .find(|p| p.runners == runners)
        .map(|p| p.execution_time_s.mean)
        .unwrap_or_else(|| panic!("no point at {runners} runners"))
}

#[test]
fn teams_up_to_forty_try_every_runner_count_from_one() {
    assert_eq!(default_runner_counts(7), vec![1, 2, 3, 4, 5, 6]);
    assert_eq!(default_runner_counts(17), (1..=13).collect::<Vec<_>>());
    assert_eq!(default_runner_counts(40), (1..=30).collect::<Vec<_>>());
    let large = default_runner_counts(41);
    assert_eq!((large[0], *large.last().unwrap()), (4, 31));
}

#[test]
fn a_team_whose_best_split_is_one_runner_is_told_so_and_to_compare_with_self_transport() {
    let sim = one_runner_is_enough(6);
    let report = swept(&sim);

    let best = &report.recommendation;
    assert_eq!(best.runners, 1, "{:?}", report.points);
    // By the sweep's own numbers: every other split tried is slower.
    for point in report.points.iter().filter(|p| p.runners > 1) {
        assert!(
            point.execution_time_s.mean > mean_at(&report, 1),
            "{point:?}"
        );
    }
    assert_eq!(best.edge, Edge::Fewest);
    assert!(
        best.advice()
            .unwrap()
            .contains("compare with self-transport")
    );
    let json = serde_json::to_value(best).unwrap();
    assert_eq!(json["edge"], "fewest");
}

#[test]
fn a_large_team_whose_best_is_below_the_share_grid_is_swept_down_to_one_runner() {
    let sim = one_runner_is_enough(44);
    let grid = default_runner_counts(44);
    assert_eq!(grid[0], 4);
    let report = swept(&sim);

    let tried: Vec<usize> = report.points.iter().map(|p| p.runners).collect();
    assert_eq!(
        &tried[..2],
        &[1, 4],
        "a grid step (3) below 4 is 1: {tried:?}"
    );
    assert_eq!(report.recommendation.runners, 1);
    assert_eq!(report.recommendation.edge, Edge::Fewest);
    assert!(mean_at(&report, 1) < mean_at(&report, 4));
}

#[test]
fn a_large_team_whose_best_is_above_the_share_grid_is_swept_up_until_the_time_rises() {
    // Fast pickers, 300 g punnets and 300 m rows: a runner's trip takes longer than a picker
    // takes to fill several punnets, so most of the team should run.
    let sim = team(2, 300.0, (12.0, 12.0), 44, 1.0, 300.0);
    let grid = default_runner_counts(44);
    let top = *grid.last().unwrap();

    let report = swept(&sim);

    let best = &report.recommendation;
    assert!(best.runners > top, "{:?}", report.points);
    assert_eq!(best.edge, Edge::Inside, "{:?}", report.points);
    let beyond = report.points.iter().map(|p| p.runners).max().unwrap();
    assert!(beyond > best.runners && mean_at(&report, beyond) > best.execution_time_s);
}

#[test]
fn an_explicit_list_is_not_extended_but_its_edge_is_reported() {
    let sim = one_runner_is_enough(6);
    let report =
        sweep_with_progress(&sim, &[2, 3], &[Strategy::PAPER_BEST], &SEEDS, &|| {}).unwrap();
    assert_eq!(report.points.len(), 2);
    assert_eq!(report.recommendation.runners, 2);
    assert_eq!(report.recommendation.edge, Edge::Fewest);
    assert!(
        !report
            .recommendation
            .advice()
            .unwrap()
            .contains("self-transport")
    );
}
