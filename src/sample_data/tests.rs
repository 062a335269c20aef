//! Properties of a generated season: it must look like a farm (issue 2, item 4), and the
//! paper's speed estimate (Harman & Sklar 2022 §3.1) must recover the latent speeds.

use std::collections::BTreeMap;
use std::sync::LazyLock;

use importers::Fruit;

use super::*;

/// The default season (seed 1), generated once for all tests.
static SEASON: LazyLock<Season> =
    LazyLock::new(|| generate(&SeasonParams::default()).expect("default parameters are valid"));

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        (values[n / 2 - 1] + values[n / 2]) / 2.0
    }
}

/// Scans of each worker on each field and day, in time order.
fn scans_by_worker_field_day(season: &Season) -> BTreeMap<(u32, u32, usize), Vec<TrayScan>> {
    let mut groups: BTreeMap<(u32, u32, usize), Vec<TrayScan>> = BTreeMap::new();
    for (d, day) in season.days.iter().enumerate() {
        for scan in &day.check_ins {
            groups
                .entry((scan.worker, scan.field, d))
                .or_default()
                .push(*scan);
        }
    }
    groups
}

#[test]
fn the_same_seed_gives_the_same_season_and_another_seed_another() {
    let params = SeasonParams {
        workers: 40,
        fields: 6,
        team_leaders: 3,
        days: 10,
        ..SeasonParams::default()
    };
    let a = generate(&params).unwrap();
    assert_eq!(a, generate(&params).unwrap());
    let b = generate(&SeasonParams { seed: 2, ..params }).unwrap();
    assert_ne!(a.days, b.days);
}

#[test]
fn invalid_parameters_are_refused_before_generating() {
    let params = SeasonParams {
        fields: 3,
        team_leaders: 4,
        ..SeasonParams::default()
    };
    assert!(matches!(
        generate(&params),
        Err(ParamsError::FewerFieldsThanLeaders { .. })
    ));
}

#[test]
fn the_default_season_has_its_size_and_every_fruit() {
    let season = &*SEASON;
    assert_eq!(season.workers.len(), 150);
    assert_eq!(season.fields.len(), 16);
    assert_eq!(season.team_leaders.len(), 8);
    assert_eq!(season.days.len(), 120);
    for fruit in Fruit::ALL {
        assert!(
            season.fields.iter().any(|f| f.record.fruit == fruit),
            "{fruit}"
        );
    }
    let growing: Vec<_> = season
        .fields
        .iter()
        .filter_map(|f| f.crop.growing())
        .collect();
    assert!(growing.contains(&Growing::Tabletop) && growing.contains(&Growing::Ground));
    for (l, _) in season.team_leaders.iter().enumerate() {
        assert!(season.fields.iter().any(|f| f.team_leader == l));
    }
}

#[test]
fn no_shows_happen_but_most_expected_workers_come() {
    let season = &*SEASON;
    let (mut expected, mut missing) = (0, 0);
    for (d, day) in season.days.iter().enumerate() {
        for a in &day.attendance {
            if a.expected && season.workers[a.worker].employed_on(d) {
                expected += 1;
                missing += usize::from(!a.came);
            }
            assert!(!a.came || a.expected, "only expected workers come");
        }
    }
    let rate = missing as f64 / expected as f64;
    assert!((0.02..0.12).contains(&rate), "no-show rate {rate}");
}

#[test]
fn some_worker_fruit_pairs_are_unknown_and_never_picked() {
    let season = &*SEASON;
    let unknown = season
        .workers
        .iter()
        .flat_map(|w| w.speed_g_per_s.iter())
        .filter(|s| s.is_none())
        .count();
    assert!(unknown > season.workers.len(), "{unknown} unknown pairs");
    for day in &season.days {
        for scan in &day.check_ins {
            let worker = &season.workers[scan.worker as usize];
            assert!(worker.picks(season.fields[scan.field as usize].crop));
        }
    }
}

#[test]
fn latent_speeds_spread_log_normally_and_strawberries_lie_between_2_and_8_g_per_s() {
    let season = &*SEASON;
    let speeds = |fruit: Fruit| -> Vec<f64> {
        season
            .workers
            .iter()
            .filter_map(|w| w.speed_g_per_s[fruit.index()])
            .collect()
    };
    let straw = speeds(Fruit::Strawberry);
    let in_range = straw.iter().filter(|s| (2.0..8.0).contains(*s)).count();
    assert!(in_range as f64 > 0.9 * straw.len() as f64);
    let m = |fruit| median(speeds(fruit));
    assert!(m(Fruit::Raspberry) < m(Fruit::Cherry));
    assert!(m(Fruit::Blackberry) < m(Fruit::Cherry));
    assert!(m(Fruit::Cherry) < m(Fruit::Strawberry));
    // Tabletop pickers are faster than ground pickers.
    let by = |growing| {
        median(
            season
                .workers
                .iter()
                .filter(|w| w.strawberry_growing == Some(growing))
                .filter_map(|w| w.speed_g_per_s[Fruit::Strawberry.index()])
                .collect(),
        )
    };
    assert!(by(Growing::Tabletop) > 1.2 * by(Growing::Ground));
}

#[test]
fn yields_carry_estimation_error() {
    let season = &*SEASON;
    let errors: Vec<f64> = season
        .days
        .iter()
        .flat_map(|d| &d.yields)
        .filter(|y| y.actual_yield_g > 50_000)
        .map(|y| (y.estimate.estimated_yield_g as f64 / y.actual_yield_g as f64).ln())
        .collect();
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    let sd = (errors.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / errors.len() as f64).sqrt();
    assert!((0.12..0.25).contains(&sd), "log error sd {sd}");
    assert!((-0.02..0.08).contains(&mean), "log error mean {mean}");
    assert!(errors.iter().all(|e| *e != 0.0));
}

#[test]
fn full_trays_vary_around_4000_g_and_last_trays_may_be_part_full() {
    let season = &*SEASON;
    let mut full = Vec::new();
    let mut part = 0;
    for scans in scans_by_worker_field_day(season).values() {
        let (last, rest) = scans.split_last().unwrap();
        full.extend(rest.iter().map(|s| f64::from(s.weight_g)));
        part += usize::from(last.weight_g < 3600);
    }
    let mean = full.iter().sum::<f64>() / full.len() as f64;
    let sd = (full.iter().map(|w| (w - mean).powi(2)).sum::<f64>() / full.len() as f64).sqrt();
    assert!((3950.0..4050.0).contains(&mean), "mean tray {mean} g");
    assert!((60.0..200.0).contains(&sd), "tray sd {sd} g");
    assert!(full.iter().all(|w| (3600.0..=4500.0).contains(w)));
    assert!(part > 1000, "{part} part-full last trays");
}

#[test]
fn new_workers_join_some_leave_and_nobody_picks_outside_employment() {
    let season = &*SEASON;
    let joiners = season.workers.iter().filter(|w| w.start_day > 0).count();
    let leavers = season
        .workers
        .iter()
        .filter(|w| w.leave_day.is_some())
        .count();
    assert!(joiners >= 10, "{joiners} joiners");
    assert!(leavers >= 3, "{leavers} leavers");
    for (d, day) in season.days.iter().enumerate() {
        for scan in &day.check_ins {
            assert!(season.workers[scan.worker as usize].employed_on(d));
        }
    }
    // A leaver stays on the week's list, so the days after they go count as missing.
    let missed_after_leaving = season.days.iter().enumerate().any(|(d, day)| {
        day.attendance.iter().any(|a| {
            a.expected && !a.came && season.workers[a.worker].leave_day.is_some_and(|l| l < d)
        })
    });
    assert!(missed_after_leaving);
}

#[test]
fn teams_pick_one_to_three_of_their_leaders_fields_and_fields_rest_between_picks() {
    let season = &*SEASON;
    let mut per_team = [0usize; 4];
    let mut picked_days = vec![0usize; season.fields.len()];
    for day in &season.days {
        for team in &day.teams {
            assert!((1..=3).contains(&team.fields.len()));
            per_team[team.fields.len()] += 1;
            for &f in &team.fields {
                assert_eq!(season.fields[f].team_leader, team.team_leader);
                picked_days[f] += 1;
            }
        }
    }
    assert!(per_team[1] > 0 && per_team[2] > 0, "{per_team:?}");
    assert!(
        picked_days.iter().any(|&n| n < season.days.len() / 2 + 10),
        "some field is not picked every day: {picked_days:?}"
    );
}

#[test]
fn teams_form_by_habit_mostly_from_home_workers() {
    let season = &*SEASON;
    let (mut members, mut home) = (0, 0);
    for team in season.days.iter().flat_map(|d| &d.teams) {
        members += team.workers.len();
        home += team
            .workers
            .iter()
            .filter(|&&w| season.workers[w].home_leader == team.team_leader)
            .count();
    }
    let share = home as f64 / members as f64;
    assert!((0.8..0.99).contains(&share), "home share {share}");
}

#[test]
fn shifts_start_around_six_and_first_trays_follow_within_the_hour() {
    let season = &*SEASON;
    for day in &season.days {
        for team in &day.teams {
            assert!(
                (21_000..=22_800).contains(&team.start_s),
                "{}",
                team.start_s
            );
            let first = day
                .check_ins
                .iter()
                .filter(|s| team.workers.contains(&(s.worker as usize)))
                .map(|s| s.time_s)
                .min();
            if let Some(first) = first {
                assert!(first > team.start_s && first < team.start_s + 3600);
            }
        }
    }
}

#[test]
fn check_ins_stop_when_the_field_yield_is_picked_within_rounding() {
    let season = &*SEASON;
    let mut compared = 0;
    for day in &season.days {
        for y in &day.yields {
            let scanned: u64 = day
                .check_ins
                .iter()
                .filter(|s| s.field as usize == y.field)
                .map(|s| u64::from(s.weight_g))
                .sum();
            assert_eq!(scanned, y.picked_g);
            let team = day.teams.iter().find(|t| t.fields.contains(&y.field));
            if let Some(team) = team.filter(|t| t.end_s < 72_000) {
                assert!(
                    y.picked_g.abs_diff(y.actual_yield_g) <= team.workers.len() as u64,
                    "picked {} of {}",
                    y.picked_g,
                    y.actual_yield_g
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 500);
}

#[test]
fn a_pickers_scans_on_a_day_go_forward_in_time() {
    let season = &*SEASON;
    for day in &season.days {
        assert!(day.check_ins.windows(2).all(|w| w[0].time_s <= w[1].time_s));
    }
}

#[test]
fn weekly_lists_cover_every_iso_week_and_name_everyone_who_picks() {
    let season = &*SEASON;
    for day in &season.days {
        let list = season
            .weekly_lists
            .iter()
            .find(|l| l.week == chrono::Datelike::iso_week(&day.date))
            .expect("a list for every week");
        for a in day.attendance.iter().filter(|a| a.came) {
            let id = &season.workers[a.worker].id;
            assert!(
                list.entries
                    .iter()
                    .any(|e| &e.worker_id == id && e.available)
            );
        }
    }
    let unavailable = season
        .weekly_lists
        .iter()
        .flat_map(|l| &l.entries)
        .filter(|e| !e.available)
        .count();
    assert!(unavailable > 0);
}

/// The paper's estimate (§3.1, as DESIGN.md's worker model states it): per worker, fruit
/// and date with at least two trays, the weight checked in after the first check-in ÷
/// (last − first check-in time); per worker and fruit, the mean over dates.
fn estimated_speeds(season: &Season) -> BTreeMap<(String, Fruit), Vec<f64>> {
    let fruit_of: BTreeMap<String, Fruit> = season
        .fields
        .iter()
        .map(|f| (f.record.id.clone(), f.record.fruit))
        .collect();
    let mut trays: BTreeMap<(String, Fruit, chrono::NaiveDate), Vec<(u32, u32)>> = BTreeMap::new();
    for check_in in season.check_ins() {
        trays
            .entry((
                check_in.worker_id,
                fruit_of[&check_in.field_id],
                check_in.date,
            ))
            .or_default()
            .push((check_in.time_s, check_in.weight_g));
    }
    let mut per_date: BTreeMap<(String, Fruit), Vec<f64>> = BTreeMap::new();
    for ((worker, fruit, _), mut day) in trays {
        if day.len() < 2 {
            continue;
        }
        day.sort_unstable();
        let weight: u32 = day[1..].iter().map(|&(_, w)| w).sum();
        let seconds = day[day.len() - 1].0 - day[0].0;
        per_date
            .entry((worker, fruit))
            .or_default()
            .push(f64::from(weight) / f64::from(seconds));
    }
    per_date
}

#[test]
fn the_papers_speed_estimate_recovers_latent_speeds_for_workers_with_five_days() {
    let season = &*SEASON;
    let truth: BTreeMap<&str, &Worker> =
        season.workers.iter().map(|w| (w.id.as_str(), w)).collect();
    let errors: Vec<f64> = estimated_speeds(season)
        .into_iter()
        .filter(|(_, dates)| dates.len() >= 5)
        .map(|((worker, fruit), dates)| {
            let estimate = dates.iter().sum::<f64>() / dates.len() as f64;
            let latent = truth[worker.as_str()].speed_g_per_s[fruit.index()]
                .expect("check-ins only for fruits the worker picks");
            estimate / latent - 1.0
        })
        .collect();
    assert!(errors.len() >= 100, "{} worker-fruit pairs", errors.len());
    let signed = median(errors.clone());
    let absolute = median(errors.iter().map(|e| e.abs()).collect());
    assert!(signed.abs() < 0.03, "median signed error {signed}");
    assert!(absolute < 0.10, "median absolute error {absolute}");
}

#[test]
fn a_season_written_twice_gives_the_same_bytes_and_the_xlsx_holds_its_weeks() {
    let params = SeasonParams {
        workers: 30,
        fields: 5,
        team_leaders: 2,
        days: 15,
        xlsx_weeks: 1,
        ..SeasonParams::default()
    };
    let season = generate(&params).unwrap();
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let mut seen = 0;
    let summary = write_season(&season, a.path(), &mut |_| seen += 1).unwrap();
    write_season(&season, b.path(), &mut |_| {}).unwrap();
    assert_eq!(seen, summary.files.len());
    assert_eq!(summary.files.len(), file_count(&season));
    for file in &summary.files {
        let one = std::fs::read(a.path().join(&file.path)).unwrap();
        let two = std::fs::read(b.path().join(&file.path)).unwrap();
        assert!(one == two, "{} differs", file.path);
        assert_eq!(one.len() as u64, file.bytes);
    }
    let first_week: usize = season.days[..6].iter().map(|d| d.check_ins.len()).sum();
    assert_eq!(summary.rows(FileKind::CheckInsXlsx), first_week);
    let last = season.days.last().unwrap();
    let morning = last
        .check_ins
        .iter()
        .filter(|s| s.time_s <= MORNING_PUSH_UNTIL_S)
        .count();
    assert_eq!(
        summary.rows(FileKind::CheckIns),
        season.check_in_count() + morning
    );
    // A file a day, and the last day's morning push.
    assert_eq!(summary.count(FileKind::CheckIns), 16);
    assert_eq!(summary.count(FileKind::YieldEstimates), 15);
    let fields = std::fs::read_to_string(a.path().join("fields.csv")).unwrap();
    assert!(
        fields.starts_with("FieldID,Name,Fruit,TeamLeader,Rows,RowLengthM,RowSpacingM,Stations\n")
    );
    assert_eq!(fields.lines().count(), 6);
}

#[test]
fn the_timesheets_cover_every_workers_scans_with_a_few_missing_and_one_clock_out_forgotten() {
    let params = SeasonParams {
        workers: 60,
        fields: 5,
        team_leaders: 3,
        days: 6,
        xlsx_weeks: 0,
        ..SeasonParams::default()
    };
    let season = generate(&params).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let summary = write_season(&season, dir.path(), &mut |_| {}).unwrap();
    assert_eq!(summary.count(FileKind::Timesheets), 6);
    let (mut forgotten, mut missing, mut two_spells) = (0, 0, 0);
    for day in &season.days {
        let path = dir.path().join(format!("timesheet_{}.csv", day.date));
        let rows = importers::open(&path, &importers::ReadOptions::default()).unwrap();
        assert_eq!(rows.kind(), importers::Kind::Timesheets);
        let mut spells: BTreeMap<String, Vec<importers::TimesheetSpell>> = BTreeMap::new();
        for row in rows {
            match row.unwrap() {
                importers::Row::Accepted {
                    record: importers::Record::Timesheet(spell),
                    ..
                } => {
                    spells
                        .entry(spell.worker_id.clone())
                        .or_default()
                        .push(spell);
                }
                importers::Row::Accepted { record, .. } => panic!("not a spell: {record:?}"),
                importers::Row::Rejected(reject) => {
                    assert!(reject.reason.starts_with("no clock-out"), "{reject:?}");
                    forgotten += 1;
                }
            }
        }
        let mut scans: BTreeMap<&str, (u32, u32)> = BTreeMap::new();
        for scan in &day.check_ins {
            let id = season.workers[scan.worker as usize].id.as_str();
            let span = scans.entry(id).or_insert((scan.time_s, scan.time_s));
            *span = (span.0.min(scan.time_s), span.1.max(scan.time_s));
        }
        for (worker, (first, last)) in scans {
            let Some(day_spells) = spells.get(worker) else {
                missing += 1;
                continue;
            };
            two_spells += usize::from(day_spells.len() == 2);
            assert!(
                day_spells[0].clock_in_s <= first,
                "{worker} clocks in after a scan"
            );
            assert!(
                day_spells.last().unwrap().clock_out_s >= last,
                "{worker} clocks out before a scan"
            );
            assert!(day_spells.iter().map(|s| s.paid_s()).sum::<u32>() <= 16 * 3600);
        }
    }
    assert_eq!(forgotten, 1, "one forgotten clock-out in the season");
    assert!(
        (6..60).contains(&missing),
        "a few workers without a timesheet: {missing}"
    );
    assert!(two_spells > 0, "some workers clock out for lunch");
}

/// The check-ins of a written check-in file as the import reads them (their natural keys),
/// with its text lines (header first).
fn read_check_ins(path: &std::path::Path) -> (Vec<importers::CheckIn>, Vec<String>) {
    let rows = importers::open(path, &importers::ReadOptions::default()).unwrap();
    assert_eq!(rows.kind(), importers::Kind::CheckIns);
    let check_ins = rows
        .map(|row| match row.unwrap() {
            importers::Row::Accepted {
                record: importers::Record::CheckIn(check_in),
                ..
            } => check_in,
            other => panic!("not a check-in: {other:?}"),
        })
        .collect();
    let text = std::fs::read_to_string(path).unwrap();
    (check_ins, text.lines().map(str::to_owned).collect())
}

#[test]
fn the_last_days_morning_push_is_its_full_file_up_to_ten_oclock() {
    let params = SeasonParams {
        workers: 40,
        fields: 6,
        team_leaders: 3,
        days: 8,
        xlsx_weeks: 0,
        ..SeasonParams::default()
    };
    let season = generate(&params).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let summary = write_season(&season, dir.path(), &mut |_| {}).unwrap();
    let date = season.days.last().unwrap().date;
    let name = format!("checkins_{date}_morning.csv");
    let mornings: Vec<&WrittenFile> = summary
        .files
        .iter()
        .filter(|f| f.path.ends_with("_morning.csv"))
        .collect();
    assert_eq!(mornings.len(), 1, "one morning push, of the last day");
    assert_eq!(mornings[0].path, name);
    assert_eq!(mornings[0].kind, FileKind::CheckIns);

    let (day, day_lines) = read_check_ins(&dir.path().join(format!("checkins_{date}.csv")));
    let (morning, morning_lines) = read_check_ins(&dir.path().join(&name));
    assert_eq!(mornings[0].rows, morning.len());
    // The same header, then the full day's lines up to and including 10:00:00, verbatim.
    assert_eq!(morning_lines[0], day_lines[0]);
    let up_to_ten: Vec<&String> = day_lines[1..]
        .iter()
        .filter(|line| line.rsplit(',').next().unwrap() <= "10:00:00")
        .collect();
    assert_eq!(morning_lines[1..].iter().collect::<Vec<_>>(), up_to_ten);
    // As the import reads them: the full day's check-ins up to 10:00, by natural key (date,
    // worker, field, time, weight), so importing the full day afterwards finds them stored.
    let expected: Vec<&importers::CheckIn> = day
        .iter()
        .filter(|c| c.time_s <= MORNING_PUSH_UNTIL_S)
        .collect();
    assert_eq!(morning.iter().collect::<Vec<_>>(), expected);
    assert!(
        !morning.is_empty() && morning.len() < day.len(),
        "a day under way: {} of {} check-ins by 10:00",
        morning.len(),
        day.len()
    );
    assert!(morning.iter().all(|c| c.date == date));
}
