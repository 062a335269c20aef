use importers::Fruit;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::*;
use crate::planning::testing::{TableModel, ids, team};

const S: Fruit = Fruit::Strawberry;
const R: Fruit = Fruit::Raspberry;

#[test]
fn a_team_far_behind_gets_the_fewest_helpers_that_bring_the_end_forward_most() {
    // Ana's team has 36 kg left at 2 × 5 g/s: 3,600 s. Dimitar's has 4 kg at 2 × 5 g/s:
    // 400 s. Moving d1 (cost 900 s): Ana's (36,000 + 5·900) ÷ 15 = 2,700 s, Dimitar's
    // 4,000 ÷ 5 = 800 s; the end 3,600 → 2,700. Moving d2 as well: Ana's
    // (36,000 + 9,000) ÷ 20 = 2,250 s but Dimitar's never finishes.
    let teams = [
        team("Ana", &[("a", S, 36_000)]),
        team("Dimitar", &[("d", S, 4_000)]),
    ];
    let members = [ids(&["a1", "a2"]), ids(&["d1", "d2"])];
    let model = TableModel::new(5.0);
    let replan = replan(&teams, &members, &model, &[], 900.0, 10);
    assert_eq!(replan.moves.len(), 1, "{replan:?}");
    assert_eq!((replan.moves[0].from, replan.moves[0].to), (1, 0));
    assert!((replan.end_before_s() - 3_600.0).abs() < 1e-9);
    assert!((replan.end_after_s() - 2_700.0).abs() < 1e-9, "{replan:?}");
    assert!((replan.finish_after_s[1] - 800.0).abs() < 1e-9);
}

#[test]
fn a_slow_fields_pace_slows_its_movers_too() {
    // Ana's field picks at half the model's pace: 36 kg at 2 × 5 × 0.5 g/s is 7,200 s. d1
    // moving there picks at 2.5 g/s after the walk: (36,000 + 2.5·900) ÷ 7.5 = 5,100 s, and
    // Dimitar's 4 kg at 5 g/s is 800 s.
    let teams = [
        team("Ana", &[("a", S, 36_000)]),
        team("Dimitar", &[("d", S, 4_000)]),
    ];
    let members = [ids(&["a1", "a2"]), ids(&["d1", "d2"])];
    let replan = replan(
        &teams,
        &members,
        &TableModel::new(5.0),
        &[0.5, 1.0],
        900.0,
        10,
    );
    assert!((replan.end_before_s() - 7_200.0).abs() < 1e-9, "{replan:?}");
    assert_eq!(replan.moves.len(), 1, "{replan:?}");
    assert!((replan.end_after_s() - 5_100.0).abs() < 1e-9, "{replan:?}");
}

#[test]
fn a_mover_who_would_arrive_after_the_team_finishes_is_not_sent() {
    // Ana's team finishes in 600 s alone, before a mover (900 s walk) could pick anything.
    let teams = [
        team("Ana", &[("a", S, 6_000)]),
        team("Dimitar", &[("d", S, 1_000)]),
    ];
    let members = [ids(&["a1", "a2"]), ids(&["d1", "d2"])];
    let replan = replan(&teams, &members, &TableModel::new(5.0), &[], 900.0, 10);
    assert!(replan.moves.is_empty(), "{replan:?}");
    assert_eq!(replan.finish_before_s, replan.finish_after_s);
}

#[test]
fn no_moves_allowed_proposes_nothing() {
    let teams = [
        team("Ana", &[("a", S, 36_000)]),
        team("Dimitar", &[("d", S, 4_000)]),
    ];
    let members = [ids(&["a1", "a2"]), ids(&["d1", "d2"])];
    let replan = replan(&teams, &members, &TableModel::new(5.0), &[], 900.0, 0);
    assert!(replan.moves.is_empty());
    assert_eq!(replan.end_before_s(), replan.end_after_s());
}

#[test]
fn a_gain_under_a_minute_proposes_nothing() {
    // Moving d1 would bring the end from 3,600 s to 3,570 s at most: not worth a walk.
    let teams = [
        team("Ana", &[("a", S, 36_000)]),
        team("Dimitar", &[("d", S, 34_000)]),
    ];
    let members = [ids(&["a1", "a2"]), ids(&["d1", "d2"])];
    let replan = replan(&teams, &members, &TableModel::new(5.0), &[], 900.0, 10);
    assert!(replan.moves.is_empty(), "{replan:?}");
}

#[test]
fn a_team_with_nothing_left_lends_all_but_one_and_a_team_without_pickers_is_staffed() {
    // Dimitar's fields are done; Ana's team has nobody picking 10 kg.
    let teams = [
        team("Ana", &[("a", R, 10_000)]),
        team("Dimitar", &[("d", S, 0)]),
    ];
    let members = [Vec::new(), ids(&["d1", "d2", "d3"])];
    let model = TableModel::new(2.0);
    let replan = replan(&teams, &members, &model, &[], 600.0, 10);
    assert!(replan.end_before_s().is_infinite());
    assert_eq!(replan.moves.len(), 2, "{replan:?}");
    // Two arrive after 600 s and pick 10 kg at 4 g/s: 600 + 2,500 s; one stays.
    assert!((replan.end_after_s() - 3_100.0).abs() < 1e-9, "{replan:?}");
    assert_eq!(replan.finish_after_s[1], 0.0);
}

#[test]
fn a_mover_at_another_fruit_picks_at_their_speed_there() {
    // r1 is fast at raspberries but slow at strawberries: moving them to the strawberry
    // team helps less than their raspberry speed would suggest, and is costed at 1 g/s.
    let teams = [
        team("Ana", &[("a", S, 20_000)]),
        team("Radu", &[("r", R, 1_000)]),
    ];
    let members = [ids(&["a1"]), ids(&["r1", "r2"])];
    let model = TableModel::new(5.0)
        .known("r1", R, 4.0, 3)
        .known("r1", S, 1.0, 0)
        .known("r2", R, 4.0, 3)
        .known("r2", S, 1.0, 0);
    let replan = replan(&teams, &members, &model, &[], 300.0, 10);
    // Ana's alone: 20,000 ÷ 5 = 4,000 s. With r1: (20,000 + 300) ÷ 6 = 3,383 s; with both:
    // (20,000 + 600) ÷ 7 = 2,943 s, and Radu's team never finishes. So one moves.
    assert_eq!(replan.moves.len(), 1, "{replan:?}");
    assert!(
        (replan.end_after_s() - 20_300.0 / 6.0).abs() < 1e-6,
        "{replan:?}"
    );
}

/// Every allocation of a small day that empties no team: per number of moved workers, the
/// best end.
fn exhaustive(
    teams: &[TeamWork],
    members: &[Vec<String>],
    model: &TableModel,
    cost_s: f64,
) -> Vec<f64> {
    let workers: Vec<&String> = members.iter().flatten().collect();
    let origin: Vec<usize> = members
        .iter()
        .enumerate()
        .flat_map(|(t, m)| std::iter::repeat_n(t, m.len()))
        .collect();
    let n = teams.len();
    let mut best = vec![f64::INFINITY; workers.len() + 1];
    for code in 0..n.pow(workers.len() as u32) {
        let mut rest = code;
        let mut to: Vec<usize> = Vec::new();
        for _ in &workers {
            to.push(rest % n);
            rest /= n;
        }
        // No team with members is left without (the re-plan's rule, as a move by hand's).
        if (0..n).any(|t| !members[t].is_empty() && !to.contains(&t)) {
            continue;
        }
        // The end of this allocation, written out for one fruit: the stayers pick from now,
        // the movers after the walk, unless the stayers are done first.
        let mut end: f64 = 0.0;
        for (t, work) in teams.iter().enumerate() {
            let left: f64 = work.fields.iter().map(|f| f.estimated_yield_g as f64).sum();
            if left <= 0.0 {
                continue;
            }
            let fruit = work.fields[0].fruit;
            let (mut stay, mut come) = (0.0, 0.0);
            for (w, &at) in to.iter().enumerate() {
                if at == t {
                    let speed = model.speed_g_per_s(workers[w], fruit);
                    if origin[w] == t {
                        stay += speed;
                    } else {
                        come += speed;
                    }
                }
            }
            let alone = if stay > 0.0 {
                left / stay
            } else {
                f64::INFINITY
            };
            let finish = if come <= 0.0 || alone <= cost_s {
                alone
            } else {
                (left + come * cost_s) / (stay + come)
            };
            end = end.max(finish);
        }
        let moves = to.iter().zip(&origin).filter(|(a, o)| a != o).count();
        best[moves] = best[moves].min(end);
    }
    best
}

#[test]
fn a_re_plan_of_a_small_day_takes_the_fewest_moves_for_its_end_and_comes_close_to_the_best() {
    // 300 seeded days of 3 teams and 5–7 workers of one fruit, 3^7 allocations each at most,
    // against every allocation. The search is a local one (see the module doc), so it is not
    // always the best: measured, it found the best end (within the minute a move must earn)
    // on 274 of the 293 days with a gain, at worst 13.8 % later than the best, and proposed more moves than its end needs on 1
    // day of 300. The bounds below are those figures with a little room.
    let mut rng = ChaCha8Rng::seed_from_u64(31);
    let (mut gains, mut best_found, mut more_moves_than_needed) = (0, 0, 0);
    let mut worst_gap: f64 = 0.0;
    for _ in 0..300 {
        let workers = rng.gen_range(5..=7);
        let teams: Vec<TeamWork> = (0..3)
            .map(|t| {
                let leader = format!("T{t}");
                team(
                    &leader,
                    &[(&format!("f{t}"), S, rng.gen_range(0..60) * 1_000)],
                )
            })
            .collect();
        let mut members = vec![Vec::new(); 3];
        let mut model = TableModel::new(1.0);
        for w in 0..workers {
            let id = format!("w{w}");
            model = model.known(&id, S, rng.gen_range(2.0..8.0), 2);
            members[rng.gen_range(0..3)].push(id);
        }
        let cost_s = rng.gen_range(0.0..1_800.0);
        let found = replan(&teams, &members, &model, &[], cost_s, usize::MAX);
        let by_moves = exhaustive(&teams, &members, &model, cost_s);
        let before = found.end_before_s();
        assert_eq!(before, by_moves[0]);
        let best_end = by_moves.iter().copied().fold(f64::INFINITY, f64::min);
        let after = found.end_after_s();
        assert!(after <= before, "{found:?}");
        // The fewest moves for the end it reaches: no fewer moves reach it.
        let k = found.moves.len();
        if by_moves[..k].iter().any(|&end| end <= after + SAME_S) {
            more_moves_than_needed += 1;
        }
        if before - best_end < MIN_GAIN_S && !(before.is_infinite() && best_end.is_finite()) {
            assert!(found.moves.is_empty(), "{found:?}");
            continue;
        }
        gains += 1;
        if after <= best_end + MIN_GAIN_S {
            best_found += 1;
        }
        let gap = after / best_end - 1.0;
        worst_gap = worst_gap.max(gap);
        assert!(
            gap <= 0.15,
            "best end {best_end} s by exhaustive search, the re-plan's {after} s: {teams:?} {members:?} {found:?}"
        );
    }
    assert!(gains > 50, "only {gains} days had a gain to find");
    assert!(
        best_found * 100 >= gains * 85 && more_moves_than_needed <= 2,
        "the best end on {best_found} of {gains} days; more moves than needed on {more_moves_than_needed}"
    );
    eprintln!(
        "the best end on {best_found} of {gains} days; the worst {:.2} % later; more moves than needed for its end on {more_moves_than_needed}",
        100.0 * worst_gap
    );
}

#[test]
fn a_re_plan_never_ends_later_than_none() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    // 60 days: a property of every day, not a rate; each day restarts the search 36 times.
    for _ in 0..60 {
        let teams: Vec<TeamWork> = (0..4)
            .map(|t| {
                let fields = [
                    (format!("f{t}a"), S, rng.gen_range(0..40) * 1_000),
                    (format!("f{t}b"), R, rng.gen_range(0..20) * 1_000),
                ];
                let fields: Vec<(&str, Fruit, u64)> = fields
                    .iter()
                    .map(|(f, fr, g)| (f.as_str(), *fr, *g))
                    .collect();
                team(&format!("T{t}"), &fields)
            })
            .collect();
        let mut members = vec![Vec::new(); 4];
        let mut model = TableModel::new(1.5);
        for w in 0..12 {
            let id = format!("w{w:02}");
            model = model.known(&id, S, rng.gen_range(1.0..8.0), 2).known(
                &id,
                R,
                rng.gen_range(0.5..4.0),
                2,
            );
            members[rng.gen_range(0..4)].push(id);
        }
        let max_moves = rng.gen_range(0..5);
        let found = replan(&teams, &members, &model, &[], 900.0, max_moves);
        assert!(
            found.end_after_s() <= found.end_before_s() + SAME_S,
            "{found:?}"
        );
        assert!(found.moves.len() <= max_moves);
    }
}
