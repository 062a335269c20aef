use chrono::NaiveDate;
use importers::Fruit;

use super::*;

fn date() -> NaiveDate {
    NaiveDate::from_ymd_opt(2026, 7, 15).unwrap()
}

fn field(id: &str, kg: u64) -> FieldWork {
    FieldWork {
        field_id: id.into(),
        fruit: Fruit::Strawberry,
        estimated_yield_g: kg * 1000,
    }
}

fn scan(worker: &str, field: &str, clock: &str, kg: u32) -> CheckIn {
    let (h, m) = clock.split_once(':').unwrap();
    CheckIn {
        worker_id: worker.into(),
        field_id: field.into(),
        date: date(),
        time_s: h.parse::<u32>().unwrap() * 3600 + m.parse::<u32>().unwrap() * 60,
        weight_g: kg * 1000,
    }
}

fn at(clock: &str) -> u32 {
    scan("", "", clock, 0).time_s
}

fn teams() -> Vec<TeamPlan> {
    vec![
        TeamPlan {
            leader: "Ana Horvat".into(),
            fields: vec![field("A1", 100), field("A2", 20)],
            members: vec!["w1".into(), "w2".into(), "w3".into()],
            // 4 h of planned picking.
            ept_s: Some(4.0 * 3600.0),
        },
        TeamPlan {
            leader: "Dimitar Stan".into(),
            fields: vec![field("D1", 10)],
            members: vec!["w4".into()],
            ept_s: Some(3600.0),
        },
    ]
}

#[test]
fn a_teams_projected_finish_is_its_last_hours_rate_over_what_is_left() {
    // Ana's team, start 6:00, at 8:00: 24 kg before 7:00 and 36 kg from 7:00 to 8:00.
    // Picked 60 of 120 kg; the last hour's rate 36 kg/h; 60 kg left → 8:00 + 1:40 = 9:40.
    let scans = [
        scan("w1", "A1", "6:30", 12),
        scan("w2", "A1", "6:50", 12),
        scan("w1", "A1", "7:20", 12),
        scan("w2", "A1", "7:40", 12),
        scan("w1", "A1", "8:00", 12),
    ];
    let today = progress(&teams(), &[], &scans, at("6:00"), at("8:00"), &|id| {
        id.to_uppercase()
    });
    let ana = &today.teams[0];
    assert_eq!(ana.picked_kg, 60.0);
    assert_eq!(ana.remaining_kg, 60.0);
    assert_eq!(ana.rate_kg_per_h, 36.0);
    assert_eq!(ana.rate_since_start_kg_per_h, 30.0);
    assert_eq!(ana.planned_finish_s, Some(at("10:00")));
    assert_eq!(ana.projected_finish_s, Some(at("9:40")));
    // Who scanned, by name; w3 has not.
    let present: Vec<&str> = ana.present.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(present, ["W1", "W2"]);
    assert_eq!(ana.absent.len(), 1);
    assert_eq!(ana.absent[0].worker_id, "w3");
    // Dimitar's team has not scanned: no projection, everyone not scanned yet.
    let dimitar = &today.teams[1];
    assert_eq!(dimitar.projected_finish_s, None);
    assert_eq!(dimitar.remaining_kg, 10.0);
    // The workers' own day: w1's speed is 24 kg after the first tray over 1:30.
    let w1 = today
        .workers
        .iter()
        .find(|w| w.person.worker_id == "w1")
        .unwrap();
    assert_eq!(w1.trays, 3);
    assert!((w1.speed_today_g_per_s.unwrap() - 24_000.0 / 5_400.0).abs() < 1e-9);
    // The chart: the field's line starts at the picking start and climbs with the trays;
    // the plan's reaches A1's 100 kg at its share of the team's 4 h.
    let a1 = &today.lines[0];
    assert_eq!(a1.picked.first(), Some(&(at("6:00"), 0.0)));
    assert_eq!(a1.picked.last(), Some(&(at("8:00"), 60.0)));
    assert_eq!(
        a1.planned,
        Some([(at("6:00"), 0.0), (at("6:00") + 12_000, 100.0)])
    );
}

#[test]
fn a_field_that_yields_more_than_estimated_grows_its_estimate_and_never_has_negative_kg_left() {
    // Dimitar's 10 kg field has given 14 kg, 6 of them in the last hour: its estimate grows
    // to 20 kg with 6 kg left. A2 (20 kg) gave 25 kg, none in the last hour: finished.
    let scans = [
        scan("w4", "D1", "6:40", 4),
        scan("w4", "D1", "6:55", 4),
        scan("w4", "D1", "7:30", 6),
        scan("w1", "A2", "6:20", 25),
    ];
    let today = progress(&teams(), &[], &scans, at("6:00"), at("8:00"), &|id| {
        id.to_owned()
    });
    let d1 = today.fields.iter().find(|f| f.field_id == "D1").unwrap();
    assert!(d1.estimate_grew);
    assert_eq!(
        (d1.planned_kg, d1.estimated_kg, d1.picked_kg),
        (10.0, 20.0, 14.0)
    );
    assert_eq!(d1.remaining_kg, 6.0);
    let a2 = today.fields.iter().find(|f| f.field_id == "A2").unwrap();
    assert!(a2.estimate_grew);
    assert_eq!((a2.estimated_kg, a2.remaining_kg), (25.0, 0.0));
    for field in &today.fields {
        assert!(field.remaining_kg >= 0.0, "{field:?}");
    }
    // Dimitar's team at 6 kg/h over the last hour: 8:00 + 1:00.
    assert_eq!(today.teams[1].projected_finish_s, Some(at("9:00")));
}

#[test]
fn a_worker_counts_where_they_last_picked_and_one_sent_by_a_re_plan_where_they_were_sent() {
    // w4, planned for Dimitar, picked a tray on Ana's A1 at 7:30: Ana's now. w1, planned for
    // Ana, was sent to Dimitar's by a re-plan read at 7:45 and has not scanned since: his.
    // w2 was sent there too but scanned on A1 at 7:50, after: Ana's.
    let scans = [
        scan("w4", "D1", "6:40", 4),
        scan("w4", "A1", "7:30", 4),
        scan("w1", "A1", "7:40", 4),
        scan("w2", "A1", "7:50", 4),
    ];
    let sent = |w: &str| PlanMove {
        worker_id: w.into(),
        team_leader: "Dimitar Stan".into(),
        at_s: at("7:45"),
    };
    let today = progress(
        &teams(),
        &[sent("w1"), sent("w2")],
        &scans,
        at("6:00"),
        at("8:00"),
        &|id| id.to_owned(),
    );
    let ids =
        |people: &[Person]| -> Vec<String> { people.iter().map(|p| p.worker_id.clone()).collect() };
    assert_eq!(ids(&today.teams[0].present), ["w2", "w4"]);
    assert_eq!(ids(&today.teams[1].present), ["w1"]);
    assert_eq!(ids(&today.teams[1].sent_here), ["w1"]);
    assert!(today.teams[0].sent_here.is_empty());
    assert!(today.teams[1].absent.is_empty(), "w4 scanned: not absent");
    let team_of = |w: &str| {
        today
            .workers
            .iter()
            .find(|x| x.person.worker_id == w)
            .and_then(|x| x.team_leader.clone())
    };
    assert_eq!(team_of("w4").as_deref(), Some("Ana Horvat"));
    assert_eq!(team_of("w1").as_deref(), Some("Dimitar Stan"));
}

#[test]
fn only_the_scans_by_the_moment_asked_count() {
    let scans = [scan("w1", "A1", "6:30", 12), scan("w1", "A1", "9:30", 12)];
    let mut early: Vec<CheckIn> = scans.to_vec();
    early.retain(|c| c.time_s <= at("8:00"));
    let today = progress(&teams(), &[], &early, at("6:00"), at("8:00"), &|id| {
        id.to_owned()
    });
    assert_eq!(today.teams[0].picked_kg, 12.0);
    // The last hour (7:00–8:00) had no tray: the pace since the start, 6 kg/h.
    assert_eq!(today.teams[0].rate_kg_per_h, 0.0);
    assert_eq!(today.teams[0].rate_since_start_kg_per_h, 6.0);
    assert_eq!(
        today.teams[0].projected_finish_s,
        Some(at("8:00") + 18 * 3600)
    );
}

#[test]
fn a_re_plans_summary_names_the_moves_and_the_ends() {
    let replan = TodayReplan {
        move_minutes: 15,
        max_moves: 5,
        moves: vec![
            TodayMove {
                worker_id: "w1".into(),
                name: "Olena Popescu".into(),
                from: "Ana Horvat".into(),
                to: "Dimitar Stan".into(),
            },
            TodayMove {
                worker_id: "w2".into(),
                name: "Radu Wojcik".into(),
                from: "Ana Horvat".into(),
                to: "Dimitar Stan".into(),
            },
        ],
        finish_before_s: vec![],
        finish_after_s: vec![],
        end_before_s: Some(at("12:40")),
        end_after_s: Some(at("11:55")),
        stopped_early: false,
    };
    assert_eq!(
        replan.summary(),
        "Move Olena Popescu and Radu Wojcik from Ana Horvat's team to Dimitar Stan's: the day ends 11:55 instead of 12:40."
    );
    let none = TodayReplan {
        moves: vec![],
        end_after_s: Some(at("12:40")),
        ..replan
    };
    assert!(
        none.summary()
            .starts_with("No move brings the day's end forward"),
        "{}",
        none.summary()
    );
}
