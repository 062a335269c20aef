use importers::CheckIn;
use importers::Fruit::{Raspberry, Strawberry};

use super::*;
use crate::planning::field_days;
use crate::planning::testing::{TableModel, ids, team};

fn date(day: u32) -> NaiveDate {
    NaiveDate::from_ymd_opt(2021, 7, day).unwrap()
}

fn tray(worker: &str, field: &str, day: u32, time_s: u32) -> CheckIn {
    CheckIn {
        worker_id: worker.into(),
        field_id: field.into(),
        date: date(day),
        time_s,
        weight_g: 4_000,
    }
}

fn model() -> TableModel {
    TableModel::new(0.5)
        .known("a", Strawberry, 2.0, 1)
        .known("b", Strawberry, 1.0, 0)
        .known("c", Raspberry, 1.0, 0)
        .known("d", Raspberry, 2.0, 1)
        .known("e", Strawberry, 3.0, 2)
}

fn season(model: &TableModel) -> Vec<ReplayDay<'_, TableModel>> {
    let teams = vec![
        team("Ana", &[("S1", Strawberry, 30_000)]),
        team("Ben", &[("R1", Raspberry, 10_000)]),
    ];
    let check_ins = |day| {
        vec![
            tray("a", "S1", day, 28_000),
            tray("a", "S1", day, 31_000),
            tray("b", "R1", day, 28_500),
            tray("e", "S1", day, 29_000),
            tray("c", "R1", day, 30_000),
            tray("d", "R1", day, 32_000),
        ]
    };
    vec![
        ReplayDay {
            pay: None,
            date: date(1),
            teams: teams.clone(),
            workers: ids(&["a", "b", "c", "d", "e"]),
            field_days: field_days(date(1), &check_ins(1)),
            model,
        },
        ReplayDay {
            pay: None,
            date: date(2),
            teams: teams.clone(),
            workers: ids(&["a", "b", "c", "d", "e"]),
            field_days: field_days(date(2), &check_ins(2)),
            model,
        },
        ReplayDay {
            pay: None,
            date: date(3),
            teams,
            workers: ids(&["a"]),
            field_days: field_days(date(3), &check_ins(3)),
            model,
        },
    ]
}

#[test]
fn a_replay_scores_every_method_on_every_day_and_skips_what_cannot_run() {
    let model = model();
    let days = season(&model);
    let methods = Method::ALL;
    let replay = replay(&days, &methods, &PlanOptions::default());
    // Days 1 and 2: every method; day 3: one worker for two teams, so only Actual.
    assert_eq!(replay.rows.len(), 2 * methods.len() + 1);
    assert_eq!(replay.skipped.len(), methods.len() - 1);
    assert!(
        replay
            .skipped
            .iter()
            .all(|s| s.date == date(3) && s.method != Method::Actual)
    );
    assert!(
        replay.skipped[0]
            .reason
            .contains("1 workers cannot staff 2 teams")
    );
    // Actual rows carry the observed times: first check-in 28 000, last 32 000.
    let actual = replay
        .rows
        .iter()
        .find(|r| r.method == Method::Actual)
        .unwrap();
    assert_eq!(actual.observed.unwrap().execution_time_s, 4_000.0);
    assert!(
        replay
            .rows
            .iter()
            .filter(|r| r.method != Method::Actual)
            .all(|r| r.observed.is_none())
    );
    // The summary has each method with each metric; Actual over three days, the others two.
    assert_eq!(replay.summary.len(), methods.len());
    for summary in &replay.summary {
        assert_eq!(summary.metrics.len(), Metric::ALL.len());
        let n = if summary.method == Method::Actual {
            3
        } else {
            2
        };
        assert!(summary.metrics.iter().all(|m| m.quartiles.n == n));
    }
    assert_eq!(replay.tests.len(), Metric::ALL.len());
    // Kruskal–Wallis by hand. Days 1 and 2 are alike and Actual's day 3 has the same trays, so
    // each method has one value on all its days: N = 3 + 5 × 2 = 13 values (Actual and five
    // methods), and every value's rank equals its group's mean rank (also where two methods,
    // say RR3 and OPT, tie with each other). With the tie correction
    // H = (N − 1) · Σ nᵢ (R̄ᵢ − R̄)² ÷ Σ (rⱼ − R̄)², both sums are then the same, so H = N − 1
    // = 12 for every metric on which the methods differ, and p = P(χ²₅ > 12)
    // = erfc(√6) + √(2/π) e^−6 (√12 + 12^1.5 ⁄ 3) = 0.034 788. The lower bound is one value for
    // every method: all tied, H = 0, p = 1.
    for test in &replay.tests {
        let (h, p) = match test.metric {
            Metric::LowerBoundS => (0.0, 1.0),
            _ => (12.0, 0.034_788),
        };
        assert_eq!(test.df, methods.len() - 1);
        assert!((test.h - h).abs() < 1e-9, "{test:?}");
        assert!((test.p - p).abs() < 1e-6, "{test:?}");
    }
}

#[test]
fn the_actual_teams_are_scored_by_the_same_model_as_the_methods() {
    let model = model();
    let days = season(&model);
    let replay = replay(&days[..1], &[Method::Actual], &PlanOptions::default());
    // Actual: Ana {a, e} picks 30 kg at 5 g/s → 6 000 s; Ben {b, c, d}: b is unknown at
    // raspberry (0.5) → 10 kg at 3.5 g/s → 2 857.1 s.
    let metrics = replay.rows[0].metrics;
    assert!((metrics.execution_time_s - 6_000.0).abs() < 1e-9);
    assert!((metrics.unskilled_pct - 20.0).abs() < 1e-9);
}

#[test]
fn metric_names_are_the_json_names_of_the_metrics() {
    let model = model();
    let days = season(&model);
    let replay = replay(&days[..1], &[Method::Rr1], &PlanOptions::default());
    let json = serde_json::to_value(replay.rows[0].metrics).unwrap();
    for metric in Metric::ALL {
        if metric == Metric::GapToBoundPct {
            // Derived: how far the execution time is above the best possible.
            let (time, bound) = (
                json["execution_time_s"].as_f64().unwrap(),
                json["bound_s"].as_f64().unwrap(),
            );
            let gap = metric.of(&replay.rows[0].metrics);
            assert!(
                (gap - 100.0 * (time / bound - 1.0).max(0.0)).abs() < 1e-9,
                "{gap}"
            );
            continue;
        }
        assert_eq!(
            json[metric.as_str()].as_f64(),
            Some(metric.of(&replay.rows[0].metrics))
        );
    }
}
