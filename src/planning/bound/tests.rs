use importers::Fruit;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{bound_s, relax};
use crate::planning::lower_bound::lower_bound_s;
use crate::planning::roster::Roster;
use crate::planning::testing::{TableModel, team};
use crate::planning::{TeamWork, relaxed_bound_s};

/// A random small day written for these tests: one to four teams of one to three fields of
/// any fruit (some with no yield), and workers known at a random subset of the fruits, at
/// speeds drawn from a few levels (as the model gives them) or freely.
fn random_day(rng: &mut ChaCha8Rng, teams: usize, workers: usize) -> (Vec<TeamWork>, TableModel) {
    let work: Vec<TeamWork> = (0..teams)
        .map(|t| {
            let fields: Vec<(String, Fruit, u64)> = (0..rng.gen_range(1..=3))
                .map(|f| {
                    let yield_g = if rng.gen_bool(0.1) {
                        0
                    } else {
                        rng.gen_range(1_000..200_000)
                    };
                    (format!("F{t}{f}"), Fruit::ALL[rng.gen_range(0..4)], yield_g)
                })
                .collect();
            let fields: Vec<(&str, Fruit, u64)> = fields
                .iter()
                .map(|(i, f, y)| (i.as_str(), *f, *y))
                .collect();
            team(&format!("L{t}"), &fields)
        })
        .collect();
    let levels = rng.gen_bool(0.5);
    let mut model = TableModel::new(rng.gen_range(0.2..1.0));
    for w in 0..workers {
        for fruit in Fruit::ALL {
            if rng.gen_bool(0.6) {
                let speed = if levels {
                    [1.0, 2.0, 3.5][rng.gen_range(0..3)]
                } else {
                    rng.gen_range(0.5..6.0)
                };
                model = model.known(&format!("W{w}"), fruit, speed, 1);
            }
        }
    }
    (work, model)
}

fn workers(n: usize) -> Vec<String> {
    (0..n).map(|w| format!("W{w}")).collect()
}

/// The least execution time over every allocation that leaves no team with yield empty and
/// places at most `limit` workers on teams whose fruits they have no data for, by
/// enumeration.
fn exhaustive_s(roster: &Roster, limit: usize) -> f64 {
    let (teams, workers) = (roster.teams.len(), roster.workers.len());
    let has_yield: Vec<bool> = (0..teams)
        .map(|t| {
            roster
                .team_fruits(t)
                .iter()
                .any(|&f| roster.yield_g(t, f) > 0.0)
        })
        .collect();
    let mut best = f64::INFINITY;
    let mut team_of = vec![0usize; workers];
    loop {
        let mut members = vec![Vec::new(); teams];
        for (w, &t) in team_of.iter().enumerate() {
            members[t].push(w);
        }
        let unskilled = team_of
            .iter()
            .enumerate()
            .filter(|&(w, &t)| !roster.skilled(w, t))
            .count();
        if unskilled <= limit && (0..teams).all(|t| !has_yield[t] || !members[t].is_empty()) {
            let longest = (0..teams)
                .map(|t| roster.ept_s(t, &roster.speed_sums(&members[t])))
                .fold(0.0, f64::max);
            best = best.min(longest);
        }
        // The next allocation, counting in base `teams`.
        let mut i = 0;
        loop {
            if i == workers {
                return best;
            }
            team_of[i] += 1;
            if team_of[i] < teams {
                break;
            }
            team_of[i] = 0;
            i += 1;
        }
    }
}

#[test]
fn the_bound_is_never_above_the_best_allocation_on_hundreds_of_small_days() {
    let mut rng = ChaCha8Rng::seed_from_u64(28);
    let mut tight = 0;
    let days = 400;
    for day in 0..days {
        let teams = rng.gen_range(1..=4);
        let count = rng.gen_range(teams..=(teams + 5).min(8));
        let (work, model) = random_day(&mut rng, teams, count);
        let ids = workers(count);
        let roster = Roster::new(&work, ids.iter().map(String::as_str), &model).unwrap();
        let bound = bound_s(&roster);
        let best = exhaustive_s(&roster, count);
        assert!(
            bound <= best * (1.0 + 1e-9) + 1e-9,
            "day {day}: the bound {bound} is above the best allocation {best}"
        );
        // With a limit on workers new to their team's fruits: a bound on the allocations
        // that keep it, and, without its price, on every allocation.
        let limit = rng.gen_range(0..=count);
        let ruled = relax(&roster, Some(limit));
        let best_ruled = exhaustive_s(&roster, limit);
        assert!(
            ruled.bound_s <= best_ruled * (1.0 + 1e-9) + 1e-9,
            "day {day}: the bound {} with at most {limit} is above the best such {best_ruled}",
            ruled.bound_s
        );
        let anyone: Vec<Vec<usize>> = {
            // Everyone in the team they are least skilled for: as many newcomers as can be.
            let mut members = vec![Vec::new(); teams];
            for w in 0..count {
                let t = (0..teams)
                    .find(|&t| !roster.skilled(w, t))
                    .unwrap_or(w % teams);
                members[t].push(w);
            }
            members
        };
        let free = ruled.bound_for(&roster, &anyone);
        assert!(
            free <= best * (1.0 + 1e-9) + 1e-9,
            "day {day}: {free} above {best}"
        );
        if bound >= best * (1.0 - 1e-3) {
            tight += 1;
        }
    }
    // Not a vacuous bound: on a quarter of these tiny days (one to nine workers) it is the
    // optimum to 0.1 % (128 of 400 when written). Elsewhere one worker is a large part of a
    // team and the best split of their time lies well under any allocation; on such days
    // `opt`'s branch and bound proves the optimum instead.
    assert!(tight * 4 > days, "only {tight} of {days} days within 0.1 %");
}

#[test]
fn on_larger_days_the_bound_is_at_least_the_older_bounds() {
    let mut rng = ChaCha8Rng::seed_from_u64(280);
    for day in 0..30 {
        let teams = rng.gen_range(2..=6);
        let count = rng.gen_range(10 * teams..=30 * teams);
        let (work, model) = random_day(&mut rng, teams, count);
        let ids = workers(count);
        let roster = Roster::new(&work, ids.iter().map(String::as_str), &model).unwrap();
        let bound = bound_s(&roster);
        let lp = lower_bound_s(&roster).unwrap();
        let relaxed = relaxed_bound_s(&work, &ids, &model).unwrap();
        // The best bound is at least both; the ascent's fixed steps stop up to 0.2 % short of
        // it on these days (0.15 % at worst when written, against 3,000 steps).
        assert!(
            bound >= lp * (1.0 - 2e-3) && bound >= relaxed * (1.0 - 2e-3),
            "day {day}: {bound} under the LP bound {lp} or the relaxation {relaxed}"
        );
    }
}

#[test]
fn one_team_is_bounded_by_everyone_in_it_and_nothing_to_pick_by_zero() {
    let work = vec![team(
        "Ana",
        &[
            ("A", Fruit::Strawberry, 60_000),
            ("B", Fruit::Raspberry, 20_000),
        ],
    )];
    let model = TableModel::new(0.5)
        .known("W0", Fruit::Strawberry, 3.0, 3)
        .known("W0", Fruit::Raspberry, 1.0, 1)
        .known("W1", Fruit::Strawberry, 2.0, 2);
    let ids = workers(2);
    let roster = Roster::new(&work, ids.iter().map(String::as_str), &model).unwrap();
    // Both in the one team: 60 kg at 5 g/s and 20 kg at 1.5 g/s.
    let everyone = 60_000.0 / 5.0 + 20_000.0 / 1.5;
    assert!((bound_s(&roster) - everyone).abs() <= 1e-6 * everyone);

    let empty = vec![team("Ana", &[("A", Fruit::Strawberry, 0)])];
    let roster = Roster::new(&empty, ids.iter().map(String::as_str), &model).unwrap();
    assert_eq!(bound_s(&roster), 0.0);

    let unpicked = vec![team("Ana", &[("A", Fruit::Cherry, 1_000)])];
    let slow = TableModel::new(0.0).known("W0", Fruit::Strawberry, 3.0, 3);
    let roster = Roster::new(&unpicked, ["W0"], &slow).unwrap();
    assert_eq!(bound_s(&roster), f64::INFINITY);
}
