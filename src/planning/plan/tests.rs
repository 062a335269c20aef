use importers::Fruit::{self, Blackberry, Raspberry, Strawberry};
use proptest::prelude::*;

use super::*;
use crate::planning::testing::{TableModel, ids, team};

fn date() -> NaiveDate {
    NaiveDate::from_ymd_opt(2021, 7, 1).unwrap()
}

/// Two strawberry teams and one raspberry team, and seven workers of mixed skills.
fn day() -> (Vec<TeamWork>, TableModel, Vec<String>) {
    let teams = vec![
        team("Ana", &[("S1", Strawberry, 40_000)]),
        team("Ben", &[("S2", Strawberry, 20_000)]),
        team("Cat", &[("R1", Raspberry, 30_000)]),
    ];
    let model = TableModel::new(0.8)
        .known("w1", Strawberry, 1.0, 0)
        .known("w2", Strawberry, 2.0, 1)
        .known("w3", Strawberry, 3.0, 2)
        .known("w4", Raspberry, 1.5, 0)
        .known("w5", Raspberry, 2.5, 1)
        .known("w6", Strawberry, 4.0, 3)
        .known("w6", Raspberry, 3.0, 2)
        .known("w7", Strawberry, 5.0, 4);
    (
        teams,
        model,
        ids(&["w1", "w2", "w3", "w4", "w5", "w6", "w7"]),
    )
}

#[test]
fn the_metrics_of_a_scored_allocation_match_a_hand_computation() {
    let (teams, model, _) = day();
    let allocation = Allocation {
        members: vec![ids(&["w1", "w7"]), ids(&["w2", "w4"]), ids(&["w5", "w6"])],
    };
    let plan = score(
        date(),
        Method::Actual,
        &teams,
        &allocation,
        &model,
        &PlanOptions::default(),
    )
    .unwrap();
    // Ana: 40 kg / (1 + 5) = 6 666.7 s. Ben: 20 kg / (2 + 0.8 default for w4) = 7 142.9 s.
    // Cat: 30 kg / (2.5 + 3) = 5 454.5 s.
    let epts: Vec<f64> = plan.teams.iter().map(|t| t.ept_s).collect();
    let want = [40_000.0 / 6.0, 20_000.0 / 2.8, 30_000.0 / 5.5];
    for (got, want) in epts.iter().zip(want) {
        assert!((got - want).abs() < 1e-6);
    }
    let m = plan.metrics;
    assert!((m.execution_time_s - want[1]).abs() < 1e-6);
    assert!((m.staff_time_s - 2.0 * (want[0] + want[1] + want[2])).abs() < 1e-6);
    assert!((m.max_min_ept_s - (want[1] - want[2])).abs() < 1e-6);
    // w4 is unknown at strawberry: 1 of the 6 placed workers.
    assert!((m.unskilled_pct - 100.0 / 6.0).abs() < 1e-9);
    // Levels: Ana {0, 4}, Ben {1, −1}, Cat {1, 2}: one bit each.
    assert!((m.mean_speed_entropy - 1.0).abs() < 1e-12);
    // The LP may split w6 between the fruits; it cannot do worse than this plan.
    assert!(m.lower_bound_s <= m.execution_time_s);
    // Top-up in Ben's team, by hand: ept 20 000 g ÷ 2.8 g/s = 7 142.857 s = 1.984 127 h,
    // owed 1.984 127 × £11.44 = £22.698 413 each. w4 picks 0.8 × 7 142.857 = 5 714.286 g
    // × £0.80/kg = £4.571 429 → topped up £18.126 984; w2 picks 14 285.714 g → £11.428 571
    // → £11.269 841. Together £29.396 825 (= 2 × £22.698 413 − 20 kg × £0.80). Every other
    // worker is checked the same way by the code; here we pin Ben's team by scoring it alone.
    let ben = [teams[1].clone()];
    let alone = Allocation {
        members: vec![ids(&["w2", "w4"])],
    };
    let ben_plan = score(
        date(),
        Method::Actual,
        &ben,
        &alone,
        &model,
        &PlanOptions::default(),
    )
    .unwrap();
    assert!((ben_plan.metrics.topup_cost - 29.396_825).abs() < 1e-6);
}

#[test]
fn a_team_of_several_fruits_sums_each_fields_time_at_that_fruits_speeds() {
    // One team: 6 kg strawberry then 3 kg blackberry. a: 2 and 1 g/s; b: 1 and 2 g/s.
    // ept = 6 000 / 3 + 3 000 / 3 = 3 000 s. Levels: a min(1, 0) = 0, b min(0, 1) = 0;
    // speeds shown are means over the two fruits: 1.5 each.
    let teams = [team(
        "Ana",
        &[("S1", Strawberry, 6_000), ("B1", Blackberry, 3_000)],
    )];
    let model = TableModel::new(0.5)
        .known("a", Strawberry, 2.0, 1)
        .known("a", Blackberry, 1.0, 0)
        .known("b", Strawberry, 1.0, 0)
        .known("b", Blackberry, 2.0, 1);
    let plan = plan(
        date(),
        Method::Rr3,
        &teams,
        &ids(&["a", "b"]),
        &model,
        &PlanOptions::default(),
    )
    .unwrap();
    assert!((plan.teams[0].ept_s - 3_000.0).abs() < 1e-9);
    let shown: Vec<(i8, f64)> = plan.teams[0]
        .workers
        .iter()
        .map(|w| (w.fruit_level, w.speed_g_per_s))
        .collect();
    assert_eq!(shown, vec![(0, 1.5), (0, 1.5)]);
    assert_eq!(plan.metrics.unskilled_pct, 0.0);
    // The LP does better: a picks strawberries all the time T, b picks the rest of the
    // strawberries (6 000 − 2T) and all blackberries (1 500 s): 7 500 − 2T ≤ T → T = 2 500 s.
    // The dual y_S = 1/3, y_B = 1/6 (a: 2/3 and 1/6 ≤ 2/3; b: 1/3 and 1/3 ≤ 1/3) gives
    // 6 000/3 + 3 000/6 = 2 500 too, so 2 500 s is optimal.
    assert!((plan.metrics.lower_bound_s - 2_500.0).abs() < 1e-6);
}

#[test]
fn a_worker_unknown_at_one_of_the_teams_fruits_counts_as_unskilled() {
    let teams = [team(
        "Ana",
        &[("S1", Strawberry, 6_000), ("R1", Raspberry, 3_000)],
    )];
    let model = TableModel::new(0.5).known("a", Strawberry, 2.0, 1);
    let plan = plan(
        date(),
        Method::Rr0,
        &teams,
        &ids(&["a"]),
        &model,
        &PlanOptions::default(),
    )
    .unwrap();
    assert_eq!(plan.teams[0].workers[0].fruit_level, -1);
    assert_eq!(plan.metrics.unskilled_pct, 100.0);
}

#[test]
fn the_methods_on_a_small_day_give_the_teams_worked_out_by_hand() {
    let (teams, model, workers) = day();
    let options = PlanOptions::default();
    let teams_of = |method| {
        allocate(method, &teams, &workers, &model, &options)
            .unwrap()
            .members
    };
    // Circle by yield: Ben (20 kg), Cat (30 kg), Ana (40 kg). Mean speed over strawberry and
    // raspberry (default 0.8): w1 0.9, w4 1.15, w2 1.4, w5 1.65, w3 1.9, w6 3.5, w7 2.9.
    // Slowest first: w1, w4, w2, w5, w3, w7, w6.
    // RR0: w1 Ben, w4 Cat, w2 Ana, w5 Ben, w3 Cat, w7 Ana, w6 Ben.
    assert_eq!(
        teams_of(Method::Rr0),
        vec![
            ids(&["w2", "w7"]),
            ids(&["w1", "w5", "w6"]),
            ids(&["w3", "w4"])
        ]
    );
    // RR1: w1 (strawberry) Ben → turn Cat; w4 (raspberry) Cat → turn Ana; w2 Ana → Ben;
    // w5 (raspberry) from Ben round to Cat → Ana; w3 Ana → Ben; w7 Ben → Cat; w6 (both) Cat.
    assert_eq!(
        teams_of(Method::Rr1),
        vec![
            ids(&["w2", "w3"]),
            ids(&["w1", "w7"]),
            ids(&["w4", "w5", "w6"])
        ]
    );
    // RR2 and RR3 by §3.2.2: take the pair of teams with the largest Δept, move from its
    // shorter team the worker the rule picks among those whose move reduces Δept, drop the
    // pair when no move helps or the shorter team has two or fewer workers. Speeds are
    // (strawberry, raspberry), 0.8 where unknown. Teams: Ana 40 kg S, Ben 20 kg S, Cat 30 kg R.
    //
    // RR2 from RR0: Ana {w2, w7} S 7.0 → 5 714.3 s; Ben {w1, w5, w6} S 5.8 → 3 448.3 s;
    // Cat {w3, w4} R 2.3 → 13 043.5 s. Widest pair Ben–Cat (9 595.2): moving w1 leaves
    // Ben 4 166.7 / Cat 9 677.4 (gap 5 510.8), w5 4 000.0 / 6 250.0 (2 250.0), w6 11 111.1 /
    // 5 660.4 (5 450.7); the largest reduction is w5 → Cat {w3, w4, w5} R 4.8 → 6 250 s,
    // Ben {w1, w6} S 5.0 → 4 000 s. Now every pair's shorter team has two workers (Ben–Cat:
    // Ben; Ana–Ben: Ben; Ana–Cat: Ana at 5 714.3 < 6 250): each pair is dropped.
    assert_eq!(
        teams_of(Method::Rr2),
        vec![
            ids(&["w2", "w7"]),
            ids(&["w1", "w6"]),
            ids(&["w3", "w4", "w5"])
        ]
    );
    // RR3 from RR1: Ana {w2, w3} S 5.0 → 8 000 s; Ben {w1, w7} S 6.0 → 3 333.3 s;
    // Cat {w4, w5, w6} R 7.0 → 4 285.7 s. Widest Ana–Ben (4 666.7): Ben has two, dropped.
    // Next Ana–Cat (3 714.3), moves from Cat to Ana: w4 Cat 5 454.5 / Ana 6 896.6 (gap
    // 1 442.0), w5 6 666.7 / 6 896.6 (229.9), w6 7 500.0 / 4 444.4 (3 055.6). All reduce;
    // w4 and w5 are unknown at strawberry, w6 knows it, so §3.2.2.2 picks w6 over the larger
    // reduction → Ana {w2, w3, w6} S 9.0 → 4 444.4 s, Cat {w4, w5} R 4.0 → 7 500 s.
    // Widest Ben–Cat (4 166.7): Ben has two, dropped. Ana–Cat (3 055.6), moves from Ana to
    // Cat: w2 5 714.3 / 6 250.0 (535.7), w3 6 666.7 / 6 250.0 (416.7), w6 8 000 / 4 285.7
    // (3 714.3, wider). Neither w2 nor w3 knows raspberry, and the fields' fruits differ
    // (no balancing, §3.2.2.3), so the larger reduction goes: w3 → Cat {w3, w4, w5}
    // R 4.8 → 6 250 s, Ana {w2, w6} S 6.0 → 6 666.7 s. Ana–Cat (416.7), moves from Cat:
    // w3 back (gap 3 055.6), w4 (Cat 9 090.9 / Ana 5 882.4), w5 (Cat 13 043.5): none
    // reduces it, dropped; the list is empty.
    assert_eq!(
        teams_of(Method::Rr3),
        vec![
            ids(&["w2", "w6"]),
            ids(&["w1", "w7"]),
            ids(&["w3", "w4", "w5"])
        ]
    );
}

#[test]
fn bad_days_are_refused_with_a_reason() {
    let (teams, model, workers) = day();
    let options = PlanOptions::default();
    let few = ids(&["w1", "w2"]);
    assert_eq!(
        allocate(Method::Rr0, &teams, &few, &model, &options),
        Err(PlanError::TooFewWorkers {
            workers: 2,
            teams: 3
        })
    );
    assert_eq!(
        allocate(Method::Rr0, &[], &workers, &model, &options),
        Err(PlanError::NoTeams)
    );
    let twice = ids(&["w1", "w2", "w1"]);
    assert_eq!(
        allocate(Method::Rr1, &teams, &twice, &model, &options),
        Err(PlanError::DuplicateWorker("w1".into()))
    );
    assert_eq!(
        allocate(Method::Actual, &teams, &workers, &model, &options),
        Err(PlanError::NotAnAllocationMethod(Method::Actual))
    );
    let shared = [
        teams[0].clone(),
        TeamWork {
            team_leader: "Zoe".into(),
            ..teams[0].clone()
        },
    ];
    assert_eq!(
        allocate(Method::Rr0, &shared, &workers, &model, &options),
        Err(PlanError::SharedField("S1".into()))
    );
    let leaderless = [TeamWork {
        team_leader: "Zoe".into(),
        fields: vec![],
    }];
    assert_eq!(
        allocate(Method::Rr0, &leaderless, &workers, &model, &options),
        Err(PlanError::TeamWithoutFields("Zoe".into()))
    );
    let allocation = Allocation {
        members: vec![ids(&["w1"])],
    };
    assert_eq!(
        score(
            date(),
            Method::Actual,
            &teams,
            &allocation,
            &model,
            &options
        ),
        Err(PlanError::AllocationShape { got: 1, want: 3 })
    );
}

#[test]
fn a_plan_serialises_with_the_json_names_of_the_cli() {
    let (teams, model, workers) = day();
    let plan = plan(
        date(),
        Method::Rr3,
        &teams,
        &workers,
        &model,
        &PlanOptions::default(),
    )
    .unwrap();
    let json = serde_json::to_value(&plan).unwrap();
    assert_eq!(json["date"], "2021-07-01");
    assert_eq!(json["method"], "rr3");
    let team = &json["teams"][0];
    for key in ["team_leader", "fields", "workers", "ept_s"] {
        assert!(team.get(key).is_some(), "{key}");
    }
    for key in ["worker", "fruit_level", "speed_g_per_s"] {
        assert!(team["workers"][0].get(key).is_some(), "{key}");
    }
    for key in [
        "execution_time_s",
        "staff_time_s",
        "unskilled_pct",
        "max_min_ept_s",
        "mean_speed_entropy",
        "lower_bound_s",
        "bound_s",
        "topup_cost",
    ] {
        assert!(json["metrics"][key].is_number(), "{key}");
    }
}

#[test]
fn method_names_round_trip() {
    for method in Method::ALL {
        assert_eq!(Method::parse(method.as_str()), Some(method));
    }
    assert_eq!(Method::parse(" RR3 "), Some(Method::Rr3));
    assert_eq!(Method::parse("rr4"), None);
}

/// A random day: 1–6 teams of 1–2 fields (yields up to 300 kg), 1–60 workers each knowing
/// each fruit with some chance (speed 0.3–9 g/s, level 0–5) or having just picked it.
fn random_day() -> impl Strategy<Value = (Vec<TeamWork>, TableModel, Vec<String>)> {
    let fruit = prop::sample::select(Fruit::ALL.to_vec());
    let teams = prop::collection::vec(prop::collection::vec((fruit, 1u64..300_000), 1..3), 1..7);
    let knowledge = prop_oneof![
        3 => (0.3f64..9.0, 0i8..6).prop_map(Some),
        1 => Just(None),
    ];
    let worker = (
        prop::collection::vec(knowledge, 4),
        prop::collection::vec(any::<bool>(), 4),
    );
    let workers = prop::collection::vec(worker, 1..60);
    (teams, workers, 0.1f64..0.3).prop_map(|(teams, workers, default_speed)| {
        let teams: Vec<TeamWork> = teams
            .iter()
            .enumerate()
            .map(|(t, fields)| TeamWork {
                team_leader: format!("T{t}"),
                fields: fields
                    .iter()
                    .enumerate()
                    .map(|(f, &(fruit, estimated_yield_g))| FieldWork {
                        field_id: format!("F{t}-{f}"),
                        fruit,
                        estimated_yield_g,
                    })
                    .collect(),
            })
            .collect();
        let mut model = TableModel::new(default_speed);
        let mut ids = Vec::new();
        for (w, (known, picked)) in workers.iter().enumerate() {
            let id = format!("w{w:02}");
            for ((fruit, entry), picked) in Fruit::ALL.iter().zip(known).zip(picked) {
                model = match entry {
                    Some((speed, level)) => model.known(&id, *fruit, *speed, *level),
                    None if *picked => model.picked_only(&id, *fruit),
                    None => model,
                };
            }
            ids.push(id);
        }
        (teams, model, ids)
    })
}

fn modes() -> impl Strategy<Value = DataMode> {
    prop_oneof![Just(DataMode::Historic), Just(DataMode::Live)]
}

proptest! {
    #[test]
    fn every_worker_is_placed_exactly_once_and_the_bound_holds(
        (teams, model, workers) in random_day(), mode in modes()
    ) {
        prop_assume!(workers.len() >= teams.len());
        let options = PlanOptions { mode, ..PlanOptions::default() };
        for method in [Method::Rr0, Method::Rr1, Method::Rr2, Method::Rr3] {
            let plan = plan(date(), method, &teams, &workers, &model, &options).unwrap();
            let mut placed: Vec<String> =
                plan.teams.iter().flat_map(|t| t.workers.iter().map(|w| w.worker_id.clone())).collect();
            placed.sort();
            prop_assert_eq!(&placed, &workers);
            let m = plan.metrics;
            prop_assert!(m.lower_bound_s <= m.execution_time_s * (1.0 + 1e-7) + 1e-6,
                "{method}: bound {} > execution {}", m.lower_bound_s, m.execution_time_s);
        }
    }

    #[test]
    fn rr1_puts_a_worker_who_knows_a_teams_fruits_on_such_a_team(
        (teams, model, workers) in random_day(), mode in modes()
    ) {
        prop_assume!(workers.len() >= teams.len());
        let options = PlanOptions { mode, ..PlanOptions::default() };
        let allocation = allocate(Method::Rr1, &teams, &workers, &model, &options).unwrap();
        let knows = |w: &str, t: &TeamWork| t.fields.iter().all(|f| model.skilled(w, f.fruit));
        for (team, members) in teams.iter().zip(&allocation.members) {
            for w in members {
                if teams.iter().any(|t| knows(w, t)) {
                    prop_assert!(knows(w, team), "{w} placed on {}", team.team_leader);
                }
            }
        }
    }

    #[test]
    fn smoothing_never_ends_wider_than_its_starting_round_robin(
        (teams, model, workers) in random_day(), mode in modes()
    ) {
        prop_assume!(workers.len() >= teams.len());
        let options = PlanOptions { mode, ..PlanOptions::default() };
        let run = |method| plan(date(), method, &teams, &workers, &model, &options).unwrap().metrics;
        let (rr0, rr1, rr2, rr3) = (run(Method::Rr0), run(Method::Rr1), run(Method::Rr2), run(Method::Rr3));
        prop_assert!(rr2.max_min_ept_s <= rr0.max_min_ept_s * (1.0 + 1e-9) || rr0.max_min_ept_s.is_infinite());
        prop_assert!(rr3.max_min_ept_s <= rr1.max_min_ept_s * (1.0 + 1e-9) || rr1.max_min_ept_s.is_infinite());
    }

    #[test]
    fn the_same_day_gives_the_same_plan_whatever_the_order_of_the_worker_list(
        (teams, model, workers) in random_day(), mode in modes()
    ) {
        prop_assume!(workers.len() >= teams.len());
        let options = PlanOptions { mode, ..PlanOptions::default() };
        let mut reversed = workers.clone();
        reversed.reverse();
        for method in [Method::Rr0, Method::Rr1, Method::Rr2, Method::Rr3] {
            let a = allocate(method, &teams, &workers, &model, &options).unwrap();
            let b = allocate(method, &teams, &reversed, &model, &options).unwrap();
            prop_assert_eq!(a, b);
        }
    }
}
