//! The picker–robot model (sim::robots): hand-worked runs on tiny blocks, invariants of every
//! tray, common random numbers, and the peng-2021 calibration.

use sim::robots::{
    Block, CarriedBy, Carriers, CrewDistributions, Distribution, FillPrior, Harvest, MsaSettings,
    PENG_2021_PICKERS, Policy, RunMetrics, RunSetup, Solver, monte_carlo, peng_2021_crew, run,
    trays_per_picker,
};

/// One furrow 40 m long (the split at 20 m), a station on each headland opposite it.
fn one_furrow() -> Block {
    Block {
        furrows: 1,
        furrow_spacing_m: 2.0,
        furrow_length_m: 40.0,
        lower_stations_y_m: vec![1.0],
        upper_stations_y_m: vec![1.0],
        station_setback_m: 0.0,
    }
}

fn constant_crew(pick_s: f64, pick_speed: f64, walk_speed: f64, queue_s: f64) -> CrewDistributions {
    CrewDistributions {
        pick_s: Distribution::Constant(pick_s),
        pick_speed_m_per_s: Distribution::Constant(pick_speed),
        walk_speed_m_per_s: Distribution::Constant(walk_speed),
        queue_s: Distribution::Constant(queue_s),
        fill_prior: None,
    }
}

fn robots(count: usize, speed: f64) -> Carriers {
    Carriers::Robots {
        count,
        headland_speed_m_per_s: speed,
        furrow_speed_m_per_s: speed,
    }
}

#[test]
fn a_lone_manual_picker_walks_each_full_tray_out_and_back_as_worked_by_hand() {
    // 100 s per tray at 0.1 m/s: a tray every 10 m, so two per 20 m half-furrow, full at depth
    // 10 m and 0 m. Carrying one out and back at 1 m/s with 6 s at the station: 2 d + 6 s.
    let block = one_furrow();
    let crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    let harvest = Harvest::draw(&crew, 1, 20, 7);
    let out = run(
        &block,
        &harvest,
        &RunSetup::new(Policy::Manual, Carriers::None),
        7,
    )
    .unwrap();
    assert_eq!(out.trays.len(), 4, "{:?}", out.trays);
    let step = 0.5;
    for (tray, depth) in out.trays.iter().zip([10.0, 0.0, 10.0, 0.0]) {
        assert!(
            (tray.distance_m - depth).abs() < 2.0 * 0.1 * step,
            "{tray:?}"
        );
        assert!(
            (tray.productive_s() - 100.0).abs() <= step + 1e-9,
            "{tray:?}"
        );
        assert_eq!(tray.carried_by, CarriedBy::Picker);
        assert!(!tray.rejected);
    }
    // The first tray: full at 100 s, 10 m out, 6 s queue, 10 m back: 26 s (a step either way
    // for each of its three transitions).
    let first = out.trays[0];
    assert!((first.full_s - 100.0).abs() <= step + 1e-9);
    assert!(
        (first.nonproductive_s() - 26.0).abs() <= 3.0 * step + 1e-9,
        "{first:?}"
    );
    // The second fills at the furrow's end, on the headland: 0 m out, the queue, then the walk
    // to the upper section's split (20 m along the harvested half).
    let second = out.trays[1];
    assert!(
        (second.nonproductive_s() - (6.0 + 20.0)).abs() <= 3.0 * step + 1e-9,
        "{second:?}"
    );
}

#[test]
fn every_tray_is_accounted_for_and_time_adds_up() {
    let block = Block {
        furrows: 8,
        ..one_furrow()
    };
    let crew = peng_2021_crew();
    let harvest = Harvest::draw(&crew, 3, trays_per_picker(&block, &crew, 3), 11);
    for setup in [
        RunSetup::new(Policy::Manual, Carriers::None),
        RunSetup::new(Policy::REACTIVE, robots(1, 1.5)),
        RunSetup::new(
            Policy::Predictive {
                fill_ratio: 0.5,
                solver: Solver::SrptConvert,
            },
            robots(2, 1.5),
        ),
        RunSetup::new(Policy::Msa(MsaSettings::PAPER), robots(1, 0.5)),
        RunSetup::new(Policy::REACTIVE, Carriers::Runners { count: 1 }),
    ] {
        let out = run(&block, &harvest, &setup, 3).unwrap();
        assert!(!out.trays.is_empty());
        for t in &out.trays {
            assert!(t.started_s <= t.full_s && t.full_s <= t.resumed_s, "{t:?}");
            assert!(t.wait_s <= t.nonproductive_s() + 1e-9, "{t:?}");
            assert!(t.resumed_s <= out.block_time_s + 1e-9);
        }
        // No picker has two trays at once: a picker's trays follow one another.
        for p in 0..out.pickers {
            let mut mine: Vec<_> = out.trays.iter().filter(|t| t.picker == p).collect();
            mine.sort_by(|a, b| a.started_s.total_cmp(&b.started_s));
            for w in mine.windows(2) {
                assert!((w[1].started_s - w[0].resumed_s).abs() < 1e-9, "{w:?}");
            }
        }
        let manual = matches!(setup.policy, Policy::Manual);
        assert!(
            out.trays
                .iter()
                .all(|t| manual == (t.carried_by == CarriedBy::Picker) || t.rejected)
        );
        if !matches!(setup.policy, Policy::Msa(_)) {
            assert!(
                out.trays.iter().all(|t| !t.rejected),
                "{}",
                setup.policy.name()
            );
        }
        assert_eq!(out.pickers, 3 - setup.carriers.runners());
    }
}

#[test]
fn under_reactive_scheduling_no_picker_waits_less_than_the_robots_trip_out() {
    // A reactive request appears when the tray is full; the robot then leaves the station, so
    // the wait is at least D_i / v_r (less a step of rounding).
    let block = Block::peng_2021();
    let crew = peng_2021_crew();
    let harvest = Harvest::draw(&crew, 10, trays_per_picker(&block, &crew, 10), 5);
    let out = run(
        &block,
        &harvest,
        &RunSetup::new(Policy::REACTIVE, robots(4, 1.5)),
        5,
    )
    .unwrap();
    for t in out
        .trays
        .iter()
        .filter(|t| t.carried_by == CarriedBy::Carrier)
    {
        assert!(t.wait_s + 0.5 + 1e-9 >= t.distance_m / 1.5, "{t:?}");
    }
}

#[test]
fn every_policy_and_carrier_count_sees_the_same_harvest() {
    let crew = peng_2021_crew();
    let a = Harvest::draw(&crew, 25, 40, 9);
    let b = Harvest::draw(&crew, 25, 40, 9);
    assert_eq!(a, b);
    // A smaller crew (runners taken out) keeps the other pickers' draws.
    let c = Harvest::draw(&crew, 21, 40, 9);
    assert_eq!(&a.trays[..21], &c.trays[..]);
    assert_ne!(a, Harvest::draw(&crew, 25, 40, 10));
    // The all-manual trays depend on the harvest only: two runs are identical.
    let block = Block::peng_2021();
    let manual = RunSetup::new(Policy::Manual, Carriers::None);
    assert_eq!(
        run(&block, &a, &manual, 1).unwrap(),
        run(&block, &a, &manual, 2).unwrap()
    );
}

#[test]
fn bad_setups_are_refused_with_a_reason() {
    let block = one_furrow();
    let crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    let harvest = Harvest::draw(&crew, 2, 10, 1);
    for setup in [
        RunSetup::new(Policy::REACTIVE, Carriers::None),
        RunSetup::new(Policy::Manual, robots(2, 1.5)),
        RunSetup::new(Policy::REACTIVE, Carriers::Runners { count: 2 }),
        RunSetup::new(
            Policy::Predictive {
                fill_ratio: 1.5,
                solver: Solver::SrptConvert,
            },
            robots(1, 1.5),
        ),
        RunSetup::new(Policy::REACTIVE, robots(1, 0.0)),
    ] {
        assert!(run(&block, &harvest, &setup, 1).is_err(), "{setup:?}");
    }
}

#[test]
fn the_peng_2021_crew_is_calibrated_to_the_field_measurements() {
    // Peng Ch. 2: Δt_pick 275.5 s (the distribution's mean), all-manual ΔT_fe 84.5 s and
    // D̄ 39.74 m. Six runs: across runs the mean non-productive time varies by about 0.8 s
    // (sd), so its six-run mean is within ±1 s of 84.4 s (our 100-run figure) with room to
    // spare; ±2 s is asserted.
    let report = monte_carlo(
        &Block::peng_2021(),
        &peng_2021_crew(),
        PENG_2021_PICKERS,
        &RunSetup::new(Policy::Manual, Carriers::None),
        6,
        1,
        &|| {},
    )
    .unwrap();
    assert!(
        (report.nonproductive_s.mean - 84.5).abs() < 2.0,
        "{report:?}"
    );
    assert!((report.distance_m.mean - 39.7).abs() < 1.0, "{report:?}");
    // Peng: "approximately 360~400 trays" per block.
    assert!((360.0..=400.0).contains(&report.trays.mean), "{report:?}");
    assert!((peng_2021_crew().pick_s.mean() - 275.5).abs() < 1e-9);
}

#[test]
fn metrics_follow_their_equations() {
    let block = Block {
        furrows: 4,
        ..one_furrow()
    };
    let crew = peng_2021_crew();
    let harvest = Harvest::draw(&crew, 2, 40, 3);
    let out = run(
        &block,
        &harvest,
        &RunSetup::new(Policy::Manual, Carriers::None),
        3,
    )
    .unwrap();
    let m = RunMetrics::of(&out).unwrap();
    let eq20 = out
        .trays
        .iter()
        .map(|t| t.productive_s() / (t.productive_s() + t.nonproductive_s()))
        .sum::<f64>()
        / out.trays.len() as f64;
    let ef: f64 = out.trays.iter().map(|t| t.productive_s()).sum();
    let fe: f64 = out.trays.iter().map(|t| t.nonproductive_s()).sum();
    assert!((m.efficiency - eq20).abs() < 1e-12);
    assert!((m.efficiency_pooled - ef / (ef + fe)).abs() < 1e-12);
    assert!((m.trays_per_hour - out.trays.len() as f64 * 3600.0 / out.block_time_s).abs() < 1e-9);
    assert_eq!(m.mean_wait_s, 0.0);
}

#[test]
fn each_kind_of_mistake_is_refused_with_its_own_reason_and_fill_ratio_0_runs() {
    let block = Block {
        furrows: 4,
        ..one_furrow()
    };
    let crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    let harvest = Harvest::draw(&crew, 3, 10, 1);
    let reason = |setup: RunSetup| run(&block, &harvest, &setup, 1).unwrap_err().to_string();
    let predictive = |fill_ratio| Policy::Predictive {
        fill_ratio,
        solver: Solver::SrptConvert,
    };
    // The thesis sweeps the fill ratio from 0: every request then enters as its tray begins.
    let from_the_start = run(
        &block,
        &harvest,
        &RunSetup::new(predictive(0.0), robots(1, 1.5)),
        1,
    );
    assert!(from_the_start.is_ok_and(|out| !out.trays.is_empty()));
    assert!(
        reason(RunSetup::new(predictive(1.5), robots(1, 1.5)))
            .starts_with("invalid setting: the fill ratio must be from 0 to 1, not 1.5")
    );
    let noisy = MsaSettings {
        location_noise_m: -0.5,
        ..MsaSettings::PAPER
    };
    assert_eq!(
        reason(RunSetup::new(Policy::Msa(noisy), robots(1, 0.5))),
        "invalid setting: the location noise must be a number of 0 or more, not -0.5"
    );
    assert!(
        reason(RunSetup::new(Policy::REACTIVE, robots(1, 0.0)))
            .starts_with("invalid setting: robot speeds must be positive")
    );
    assert!(
        reason(RunSetup::new(Policy::REACTIVE, Carriers::None))
            .starts_with("unknown or undefined strategy: policy reactive needs robots or runners")
    );
    let manual = RunSetup::new(Policy::Manual, Carriers::None);
    for runs in [0, sim::robots::MOST_RUNS + 1] {
        let refused = monte_carlo(&block, &crew, 3, &manual, runs, 1, &|| {}).unwrap_err();
        assert_eq!(
            refused.to_string(),
            format!("invalid setting: the runs must be from 1 to 100000, not {runs}")
        );
    }
}

#[test]
fn a_crew_larger_than_the_blocks_furrows_starts_its_extra_pickers_in_the_upper_halves() {
    // Three pickers on two furrows: two in the lower halves, the third in an upper half, and
    // each of the three picks (before, the third was silently left out).
    let block = Block {
        furrows: 2,
        ..one_furrow()
    };
    let crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    let harvest = Harvest::draw(&crew, 3, trays_per_picker(&block, &crew, 3), 1);
    let manual = RunSetup::new(Policy::Manual, Carriers::None);
    let out = run(&block, &harvest, &manual, 1).unwrap();
    assert_eq!(out.pickers, 3);
    for p in 0..3 {
        assert!(
            out.trays.iter().any(|t| t.picker == p),
            "picker {p} picked nothing"
        );
    }
    // Five are more than one in each half of each furrow: refused, saying so.
    let five = Harvest::draw(&crew, 5, 10, 1);
    assert_eq!(
        run(&block, &five, &manual, 1).unwrap_err().to_string(),
        "invalid team: a crew of 5 pickers on a block of 2 furrows: at most two a furrow, one in each half"
    );
}

#[test]
fn branch_and_bound_says_how_many_of_its_decisions_it_proved_optimal() {
    // A few open requests at a time: every search ends, so every decision is proven.
    let block = Block {
        furrows: 4,
        ..one_furrow()
    };
    let crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    let harvest = Harvest::draw(&crew, 3, trays_per_picker(&block, &crew, 3), 1);
    let setup = |solver| {
        RunSetup::new(
            Policy::Predictive {
                fill_ratio: 0.8,
                solver,
            },
            robots(1, 1.5),
        )
    };
    let bab = run(&block, &harvest, &setup(Solver::BranchAndBound), 1).unwrap();
    assert!(bab.searches.decisions > 0);
    assert_eq!(bab.searches.proven, bab.searches.decisions);
    let report = monte_carlo(
        &block,
        &crew,
        3,
        &setup(Solver::BranchAndBound),
        2,
        1,
        &|| {},
    )
    .unwrap();
    assert_eq!(report.proven_optimal_pct(), Some(100.0));
    // SRPT-CONVERT is a heuristic: it makes no searches, and says nothing of proof.
    let srpt = monte_carlo(&block, &crew, 3, &setup(Solver::SrptConvert), 2, 1, &|| {}).unwrap();
    assert_eq!(srpt.searches.decisions, 0);
    assert_eq!(srpt.proven_optimal_pct(), None);
}

#[test]
fn under_the_exact_predictive_policies_pickers_always_wait_no_tray_is_carried() {
    // Before the fix, 0.04 % of trays filled at a furrow's end without a request (the stepped
    // walk reaching the end and the fill in one step) and were carried: about 30 of the
    // ~74 000 trays of these 200 runs. 200 is the fewest runs that expected 30 (a test that
    // could not pass by luck), well under a second.
    let block = Block::peng_2021();
    let crew = peng_2021_crew();
    let setup = RunSetup::new(
        Policy::Predictive {
            fill_ratio: 0.8,
            solver: Solver::SrptConvert,
        },
        robots(8, 1.5),
    );
    let report = monte_carlo(&block, &crew, PENG_2021_PICKERS, &setup, 200, 1, &|| {}).unwrap();
    assert_eq!(report.rejected_pct.mean, 0.0);
}

#[test]
fn two_pickers_reaching_the_station_together_the_second_waits_exactly_the_first_ones_service() {
    // Two furrows with the station on the headland between them: both pickers fill their
    // first tray at the same depth at the same instant and walk the same distance at the same
    // speed, so they reach the station in the same step. The first is served at once; the
    // second waits the first one's 8 s service, so its tray's non-productive time is 8 s longer.
    let block = Block {
        furrows: 2,
        furrow_spacing_m: 2.0,
        furrow_length_m: 40.0,
        lower_stations_y_m: vec![2.0],
        upper_stations_y_m: vec![2.0],
        station_setback_m: 0.0,
    };
    let crew = constant_crew(100.0, 0.1, 1.0, 8.0);
    let harvest = Harvest::draw(&crew, 2, 20, 1);
    let out = run(
        &block,
        &harvest,
        &RunSetup::new(Policy::Manual, Carriers::None),
        1,
    )
    .unwrap();
    let first = |p: usize| out.trays.iter().find(|t| t.picker == p).unwrap();
    let (a, b) = (first(0), first(1));
    assert_eq!(a.full_s, b.full_s);
    assert_eq!(a.station_wait_s, 0.0, "{a:?}");
    assert_eq!(b.station_wait_s, 8.0, "{b:?}");
    assert!((b.nonproductive_s() - a.nonproductive_s() - 8.0).abs() < 1e-9);
}

#[test]
fn more_pickers_at_one_station_wait_longer_in_its_line() {
    // Peng's block and crew by hand: every picker of a section delivers to its one active
    // station, so a larger crew makes a longer line.
    let station_wait = |pickers: usize| {
        monte_carlo(
            &Block::peng_2021(),
            &peng_2021_crew(),
            pickers,
            &RunSetup::new(Policy::Manual, Carriers::None),
            2,
            1,
            &|| {},
        )
        .unwrap()
        .station_wait_s
        .mean
    };
    let (few, peng, more) = (station_wait(5), station_wait(25), station_wait(40));
    assert!(few < peng && peng < more, "{few} {peng} {more}");
    assert!(more > peng + 1.0, "{peng} {more}");
}

#[test]
fn runs_with_the_station_line_and_the_msa_estimates_are_the_same_for_the_same_seed() {
    let block = Block {
        furrows: 12,
        ..Block::peng_2021()
    };
    let crew = peng_2021_crew();
    let harvest = Harvest::draw(&crew, 8, trays_per_picker(&block, &crew, 8), 4);
    let msa = RunSetup::new(Policy::Msa(MsaSettings::PAPER), robots(2, 1.0));
    let manual = RunSetup::new(Policy::Manual, Carriers::None);
    for setup in [manual, msa] {
        assert_eq!(
            run(&block, &harvest, &setup, 4).unwrap(),
            run(&block, &harvest, &setup, 4).unwrap(),
            "{setup:?}"
        );
    }
    // The prior reaches the scheduler: a very different one changes MSA's decisions.
    let mut misled = harvest.clone();
    misled.fill_priors = vec![
        FillPrior {
            mean_s: 900.0,
            sd_s: 20.0,
            trays: 50,
        };
        8
    ];
    assert_ne!(
        run(&block, &harvest, &msa, 4).unwrap(),
        run(&block, &misled, &msa, 4).unwrap()
    );
    // Without prediction error the load cells decide alone and the prior changes nothing.
    let perfect = RunSetup::new(
        Policy::Msa(MsaSettings {
            bias_fraction: 0.0,
            sigma_s: 0.0,
            location_noise_m: 0.0,
            scenarios: 1,
            ..MsaSettings::PAPER
        }),
        robots(2, 1.0),
    );
    assert_eq!(
        run(&block, &harvest, &perfect, 4).unwrap(),
        run(&block, &misled, &perfect, 4).unwrap()
    );
}

#[test]
fn a_fill_prior_that_makes_no_sense_is_refused() {
    let block = one_furrow();
    let mut crew = constant_crew(100.0, 0.1, 1.0, 6.0);
    crew.fill_prior = Some(FillPrior {
        mean_s: 100.0,
        sd_s: 10.0,
        trays: 0,
    });
    assert!(crew.validate().is_err());
    let mut harvest = Harvest::draw(&peng_2021_crew(), 1, 10, 1);
    harvest.fill_priors.clear();
    let setup = RunSetup::new(Policy::Manual, Carriers::None);
    assert!(run(&block, &harvest, &setup, 1).is_err());
}
