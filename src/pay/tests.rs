//! Hand-worked cases, each figure worked out in its comment.

use super::*;

const STRAWBERRY_80P: [i64; 4] = [80, 200, 180, 110];

fn date(y: i32, m: u32, d: u32) -> NaiveDate {
    NaiveDate::from_ymd_opt(y, m, d).unwrap()
}

fn hm(h: u32, m: u32) -> u32 {
    h * 3600 + m * 60
}

/// `kg` of strawberries in 4 kg trays (the last one partial), scanned a minute apart from `from_s`.
fn strawberries(kg: u32, from_s: u32) -> Vec<Tray> {
    let mut left_g = kg * 1000;
    let mut trays = Vec::new();
    while left_g > 0 {
        let weight_g = left_g.min(4000);
        left_g -= weight_g;
        trays.push(Tray {
            time_s: from_s + 60 * trays.len() as u32,
            fruit: Fruit::Strawberry,
            weight_g,
        });
    }
    trays
}

fn day(date: NaiveDate, spells: Vec<Spell>, trays: Vec<Tray>) -> WorkerDay {
    WorkerDay {
        worker_id: "W1".into(),
        date,
        spells,
        trays,
        corrected_paid_s: None,
    }
}

fn spell(start_s: u32, end_s: u32, break_min: u32) -> Spell {
    Spell {
        start_s,
        end_s,
        break_s: break_min * 60,
    }
}

fn rules(period: PayPeriod, assessment: Assessment) -> PayRules {
    PayRules {
        period,
        assessment,
        ..PayRules::uk(STRAWBERRY_80P)
    }
}

#[test]
fn six_and_a_half_hours_less_a_half_hour_break_and_40_kg_at_80p_are_topped_up_to_the_minimum() {
    // 2025-06-09, a Monday: £12.21 an hour. Paid 6:00 (6:30 less 0:30); 40 kg × £0.80 = £32.00;
    // the minimum 6 × £12.21 = £73.26; the top-up £73.26 − £32.00 = £41.26.
    let monday = day(
        date(2025, 6, 9),
        vec![spell(hm(6, 0), hm(12, 30), 30)],
        strawberries(40, hm(7, 0)),
    );
    let lines = pay(&[monday], &rules(PayPeriod::Day, Assessment::Day), hm(6, 0)).unwrap();
    let line = &lines[0];
    assert_eq!(line.paid_s, 6 * 3600);
    assert!(!line.hours_estimated);
    assert_eq!(
        line.picked[&Fruit::Strawberry],
        Picked {
            weight_g: 40_000,
            trays: 10,
            piece_pay: Pence(3200),
            paid_s: 6 * 3600,
        }
    );
    assert_eq!(line.piece_pay, Pence(3200));
    assert_eq!(line.minimum_pay, Pence(7326));
    assert_eq!(line.topup, Pence(4126));
    assert_eq!(line.total, Pence(7326));
    assert_eq!(line.total.to_string(), "73.26");
}

#[test]
fn over_a_week_with_a_better_day_the_rule_decides_the_top_up() {
    // Monday as above (short by £41.26); Tuesday 6:00 paid and 100 kg: £80.00, over the
    // £73.26 minimum. By day: £41.26. Over the week: £146.52 − £112.00 = £34.52. By spell, as by
    // day (one spell a day).
    let days = [
        day(
            date(2025, 6, 9),
            vec![spell(hm(6, 0), hm(12, 30), 30)],
            strawberries(40, hm(7, 0)),
        ),
        day(
            date(2025, 6, 10),
            vec![spell(hm(6, 0), hm(12, 30), 30)],
            strawberries(100, hm(6, 30)),
        ),
    ];
    let week = PayPeriod::Week(Weekday::Mon);
    let by_day = &pay(&days, &rules(week, Assessment::Day), hm(6, 0)).unwrap()[0];
    let by_week = &pay(&days, &rules(week, Assessment::Period), hm(6, 0)).unwrap()[0];
    assert_eq!(by_day.period_start, date(2025, 6, 9));
    assert_eq!(
        (by_day.piece_pay, by_day.minimum_pay),
        (Pence(11_200), Pence(14_652))
    );
    assert_eq!((by_day.topup, by_day.total), (Pence(4126), Pence(15_326)));
    assert_eq!((by_week.topup, by_week.total), (Pence(3452), Pence(14_652)));
    assert_eq!(
        by_day.topup_by_assessment,
        [
            (Assessment::Spell, Pence(4126)),
            (Assessment::Day, Pence(4126)),
            (Assessment::Period, Pence(3452))
        ]
        .into()
    );
    // Daily periods: two lines, the second with nothing to top up.
    let daily = pay(&days, &rules(PayPeriod::Day, Assessment::Day), hm(6, 0)).unwrap();
    assert_eq!(
        daily.iter().map(|l| l.topup).collect::<Vec<_>>(),
        [Pence(4126), Pence(0)]
    );
}

#[test]
fn by_spell_a_slow_spell_is_topped_up_though_the_day_makes_the_minimum() {
    // 2025-06-09: 6:00–9:00 with 5 kg (£4.00 against 3 × £12.21 = £36.63: short by £32.63),
    // 9:30–12:30 with 95 kg (£76.00 against £36.63). The day: £80.00 against £73.26, nothing.
    let mut trays = strawberries(5, hm(7, 0));
    trays.extend(strawberries(95, hm(10, 0)));
    let monday = day(
        date(2025, 6, 9),
        vec![
            spell(hm(6, 0), hm(9, 0), 0),
            spell(hm(9, 30), hm(12, 30), 0),
        ],
        trays,
    );
    let line = &pay(
        &[monday],
        &rules(PayPeriod::Day, Assessment::Spell),
        hm(6, 0),
    )
    .unwrap()[0];
    assert_eq!(line.topup, Pence(3263));
    assert_eq!(line.topup_by_assessment[&Assessment::Day], Pence(0));
    assert_eq!(line.total, Pence(8000 + 3263));
}

#[test]
fn a_rate_change_on_the_first_of_april_applies_from_that_day_inside_a_week() {
    // Week from Monday 2025-03-31: Monday at £11.44, Tuesday 1 April at £12.21; 8 h a day, no
    // trays (a runner): 8 × 11.44 + 8 × 12.21 = 91.52 + 97.68 = £189.20, all of it top-up.
    let days = [
        day(
            date(2025, 3, 31),
            vec![spell(hm(6, 0), hm(14, 0), 0)],
            vec![],
        ),
        day(
            date(2025, 4, 1),
            vec![spell(hm(6, 0), hm(14, 0), 0)],
            vec![],
        ),
    ];
    let line = &pay(
        &days,
        &rules(PayPeriod::Week(Weekday::Mon), Assessment::Period),
        hm(6, 0),
    )
    .unwrap()[0];
    assert_eq!(line.minimum_pay, Pence(18_920));
    assert_eq!(
        (line.piece_pay, line.topup, line.total),
        (Pence(0), Pence(18_920), Pence(18_920))
    );
}

#[test]
fn a_day_without_a_timesheet_is_estimated_from_its_trays_and_marked() {
    // Trays at 7:00, 7:30, 8:00 and 9:00: the median gap is 30 min, so from 6:30 (after the
    // 6:00 picking start) to 9:00, 2:30 paid. A worker whose first tray is at 6:10 starts at 6:00.
    let trays = |times: &[u32]| {
        times
            .iter()
            .map(|&time_s| Tray {
                time_s,
                fruit: Fruit::Strawberry,
                weight_g: 4000,
            })
            .collect()
    };
    let late = day(
        date(2025, 6, 9),
        vec![],
        trays(&[hm(7, 0), hm(7, 30), hm(8, 0), hm(9, 0)]),
    );
    let early = day(date(2025, 6, 10), vec![], trays(&[hm(6, 10), hm(6, 40)]));
    let lines = pay(
        &[late, early],
        &rules(PayPeriod::Day, Assessment::Day),
        hm(6, 0),
    )
    .unwrap();
    assert_eq!(lines[0].paid_s, 2 * 3600 + 1800);
    assert!(lines[0].hours_estimated);
    assert_eq!(lines[1].paid_s, 40 * 60);
}

#[test]
fn every_line_rounds_once_half_a_penny_up_and_money_reads_as_pounds() {
    // 7 minutes at £12.21: 142.45p → £1.42; 7.5 minutes: 152.625p → £1.53.
    assert_eq!(Exact::time(7 * 60, 1221).rounded(), Pence(142));
    assert_eq!(Exact::time(450, 1221).rounded(), Pence(153));
    // 1,234 g at £0.85/kg: 104.89p → £1.05.
    assert_eq!(Exact::piece(1234, 85).rounded(), Pence(105));
    assert_eq!(Pence(5).to_string(), "0.05");
    assert_eq!(Pence(-250).to_string(), "-2.50");
    assert_eq!(serde_json::to_string(&Pence(3200)).unwrap(), "\"32.00\"");
}

#[test]
fn a_day_before_the_minimum_wage_table_is_refused_and_weeks_start_where_asked() {
    let old = day(date(2023, 6, 1), vec![spell(hm(6, 0), hm(7, 0), 0)], vec![]);
    assert_eq!(
        pay(&[old], &rules(PayPeriod::Day, Assessment::Day), 0),
        Err(PayError::NoMinimumWage(date(2023, 6, 1)))
    );
    assert_eq!(
        PayPeriod::Week(Weekday::Sat).start_of(date(2026, 6, 5)),
        date(2026, 5, 30)
    );
    assert_eq!(
        PayPeriod::Week(Weekday::Fri).start_of(date(2026, 6, 5)),
        date(2026, 6, 5)
    );
    assert_eq!(
        PayRules::uk(STRAWBERRY_80P).minimum_on(date(2026, 6, 5)),
        Some(1271)
    );
}

#[test]
fn a_correction_replaces_the_clocked_hours_and_is_marked() {
    // The clock says 6:00–12:30 less 0:30 (6 h); the manager corrects it to 7 h (a forgotten
    // half hour at each end): 7 × £12.21 = £85.47 against 40 kg × £0.80 = £32.00, topped up by
    // £53.47. By spell the corrected day is one spell, so the same.
    let mut monday = day(
        date(2025, 6, 9),
        vec![spell(hm(6, 0), hm(12, 30), 30)],
        strawberries(40, hm(7, 0)),
    );
    monday.corrected_paid_s = Some(7 * 3600);
    let line = &pay(
        &[monday],
        &rules(PayPeriod::Day, Assessment::Spell),
        hm(6, 0),
    )
    .unwrap()[0];
    assert_eq!(line.paid_s, 7 * 3600);
    assert!(line.hours_corrected && !line.hours_estimated);
    assert_eq!(
        (line.piece_pay, line.minimum_pay, line.topup),
        (Pence(3200), Pence(8547), Pence(5347))
    );
    // A correction also stands in for a day the scans alone would have estimated.
    let mut unclocked = day(date(2025, 6, 10), vec![], strawberries(8, hm(7, 0)));
    unclocked.corrected_paid_s = Some(3600);
    let line = &pay(
        &[unclocked],
        &rules(PayPeriod::Day, Assessment::Day),
        hm(6, 0),
    )
    .unwrap()[0];
    assert!(line.hours_corrected && !line.hours_estimated);
    assert_eq!(line.paid_s, 3600);
}

#[test]
fn rates_per_tray_and_per_punnet_pay_each_tray_whatever_it_weighs() {
    // 40 kg in ten trays. At £3.00 a tray: £30.00. At 35p a punnet, eight punnets a tray:
    // 10 × 8 × £0.35 = £28.00. Per kg the same trays at 80p give £32.00 (the first case).
    let monday = day(
        date(2025, 6, 9),
        vec![spell(hm(6, 0), hm(12, 30), 30)],
        strawberries(40, hm(7, 0)),
    );
    let paid_at = |per: PieceUnit, pence: i64| {
        let mut rules = rules(PayPeriod::Day, Assessment::Day);
        rules.piece_rates = vec![(
            date(2025, 1, 1),
            Fruit::Strawberry,
            PieceRate { pence, per },
        )];
        pay(std::slice::from_ref(&monday), &rules, hm(6, 0)).unwrap()[0].piece_pay
    };
    assert_eq!(paid_at(PieceUnit::Tray, 300), Pence(3000));
    assert_eq!(paid_at(PieceUnit::Punnet(8), 35), Pence(2800));
    assert_eq!(paid_at(PieceUnit::Kg, 80), Pence(3200));
    // Read per kg at 4 kg a tray, as a plan's estimate does: £3.00 a tray is £0.75 a kg.
    let tray = PieceRate {
        pence: 300,
        per: PieceUnit::Tray,
    };
    assert!((tray.pounds_per_kg(4000.0) - 0.75).abs() < 1e-12);
    assert_eq!(tray.to_string(), "£3.00 per tray");
}

#[test]
fn a_piece_rate_that_changes_inside_a_week_pays_each_day_at_its_own_and_none_before_the_first() {
    // From Wednesday 2025-06-11 strawberries pay 90p a kg: Tuesday's 40 kg at 80p (£32.00),
    // Wednesday's 40 kg at 90p (£36.00), £68.00 for the week.
    let days = [
        day(
            date(2025, 6, 10),
            vec![spell(hm(6, 0), hm(12, 0), 0)],
            strawberries(40, hm(7, 0)),
        ),
        day(
            date(2025, 6, 11),
            vec![spell(hm(6, 0), hm(12, 0), 0)],
            strawberries(40, hm(7, 0)),
        ),
    ];
    let mut rules = rules(PayPeriod::Week(Weekday::Mon), Assessment::Period);
    rules
        .piece_rates
        .push((date(2025, 6, 11), Fruit::Strawberry, PieceRate::per_kg(90)));
    assert_eq!(
        pay(&days, &rules, hm(6, 0)).unwrap()[0].piece_pay,
        Pence(6800)
    );
    rules.piece_rates = vec![(date(2025, 6, 11), Fruit::Strawberry, PieceRate::per_kg(90))];
    assert_eq!(
        pay(&days, &rules, hm(6, 0)),
        Err(PayError::NoPieceRate(date(2025, 6, 10), Fruit::Strawberry))
    );
}

#[test]
fn a_mixed_day_shares_its_hours_by_fill_time_and_fairness_is_the_average_workers_hour() {
    // W1, 2025-06-09, 6 h paid: strawberry trays at 7:00, 7:30, 8:00 (the first counts the
    // median gap, 30 min: 90 min in all), cherry trays at 9:30 and 10:00 (90 and 30 min):
    // strawberries 90 of 210 fill minutes → 6 h × 3/7 = 9 257 s, cherries the other 12 343 s.
    let tray = |time_s, fruit, weight_g| Tray {
        time_s,
        fruit,
        weight_g,
    };
    let trays = vec![
        tray(hm(7, 0), Fruit::Strawberry, 4000),
        tray(hm(7, 30), Fruit::Strawberry, 4000),
        tray(hm(8, 0), Fruit::Strawberry, 4000),
        tray(hm(9, 30), Fruit::Cherry, 5000),
        tray(hm(10, 0), Fruit::Cherry, 5000),
    ];
    let monday = day(
        date(2025, 6, 9),
        vec![spell(hm(6, 0), hm(12, 30), 30)],
        trays,
    );
    let mut rules = rules(PayPeriod::Day, Assessment::Day);
    rules.fair_pct = 120;
    let lines = pay(&[monday], &rules, hm(6, 0)).unwrap();
    let picked = &lines[0].picked;
    assert_eq!(picked[&Fruit::Strawberry].paid_s, 21_600 * 3 / 7);
    assert_eq!(
        picked[&Fruit::Strawberry].paid_s + picked[&Fruit::Cherry].paid_s,
        21_600
    );
    // Strawberries: 12 kg × 80p = £9.60 over 9 257 s = £3.73 an hour. Cherries: 10 kg × £1.10
    // = £11.00 over 12 343 s = £3.21 an hour. Fair is 120 % × £12.21 = £14.65: neither is.
    assert_eq!(picked[&Fruit::Cherry].piece_pay, Pence(1100));
    let fair = fairness(&lines, rules.fair_pct);
    assert_eq!(fair.len(), 2);
    assert_eq!(
        (fair[0].fruit, fair[0].earns_per_h, fair[0].fair_per_h),
        (Fruit::Strawberry, Pence(373), Pence(1465))
    );
    assert_eq!(
        (fair[1].fruit, fair[1].earns_per_h),
        (Fruit::Cherry, Pence(321))
    );
    assert!(!fair[0].fair && !fair[1].fair);
}
