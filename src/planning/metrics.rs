//! The day's metrics of a plan (§4.2) and the minimum-wage top-up.

use std::collections::BTreeMap;

use importers::Fruit;
use serde::{Deserialize, Serialize};

use super::roster::{Roster, field_time_s};
use super::smoothing::gap;

/// Pay rules for the top-up cost.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PayRates {
    /// The hourly minimum wage, in pounds.
    pub minimum_wage_per_h: f64,
    /// The piece rate per kilogram of each fruit, in pounds, indexed by [`Fruit::index`].
    pub piece_rate_per_kg: [f64; 4],
}

/// The UK National Living Wage (workers aged 21 and over) from 1 April 2024, in pounds per
/// hour: the default minimum wage; a farm sets its own (`harvest plan --minimum-wage-per-h`,
/// the Settings page).
pub const UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01: f64 = 11.44;

impl Default for PayRates {
    /// [`UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01`] and illustrative piece rates set so that a
    /// picker of typical speed earns about that wage: strawberry £0.80/kg (≈ 4 g/s), raspberry
    /// £2.00/kg (≈ 1.6 g/s), blackberry £1.80/kg (≈ 1.8 g/s), cherry £1.10/kg (≈ 3 g/s).
    fn default() -> Self {
        Self {
            minimum_wage_per_h: UK_NATIONAL_LIVING_WAGE_FROM_2024_04_01,
            piece_rate_per_kg: [0.80, 2.00, 1.80, 1.10],
        }
    }
}

impl PayRates {
    /// The piece rate of a fruit per kilogram.
    pub fn rate_per_kg(&self, fruit: Fruit) -> f64 {
        self.piece_rate_per_kg[fruit.index()]
    }

    /// What is wrong with these rates, if anything: the wage must be a positive number of
    /// pounds per hour and each piece rate a number of pounds per kilogram, zero or more.
    pub fn problem(&self) -> Option<String> {
        if !(self.minimum_wage_per_h.is_finite() && self.minimum_wage_per_h > 0.0) {
            return Some(format!(
                "the minimum wage must be more than £0 per hour, not {}",
                self.minimum_wage_per_h
            ));
        }
        Fruit::ALL
            .into_iter()
            .find(|&fruit| !(self.rate_per_kg(fruit).is_finite() && self.rate_per_kg(fruit) >= 0.0))
            .map(|fruit| {
                format!(
                    "the {fruit} piece rate must be £0 per kg or more, not {}",
                    self.rate_per_kg(fruit)
                )
            })
    }
}

/// The five metrics of §4.2, the LP lower bound and the top-up cost of one day's plan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// The longest team ept, in seconds.
    pub execution_time_s: f64,
    /// Σ over teams of team size × team ept, in seconds.
    pub staff_time_s: f64,
    /// The percentage of workers at level −1 for their team's work.
    pub unskilled_pct: f64,
    /// The longest minus the shortest team ept, in seconds.
    pub max_min_ept_s: f64,
    /// The mean over staffed teams of the Shannon entropy (bits) of the members' levels.
    pub mean_speed_entropy: f64,
    /// The paper's LP bound: the least execution time if every worker could split their time
    /// across the day's fields freely, ignoring teams, in seconds (§4.2).
    pub lower_bound_s: f64,
    /// The best possible: no allocation of the day's workers that staffs every team finishes
    /// sooner than this, in seconds ([`super::bound`], issue 28). `None` in plans stored
    /// before it was computed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bound_s: Option<f64>,
    /// The expected minimum-wage top-up over all workers, in pounds.
    pub topup_cost: f64,
}

impl Metrics {
    /// How far the execution time is above the best possible, as a fraction (0.01 is 1 %):
    /// the plan is at most this far from the best allocation. `None` without a bound, or
    /// when nothing can finish.
    pub fn gap_to_bound(&self) -> Option<f64> {
        let bound = self.bound_s?;
        if !(self.execution_time_s.is_finite() && bound.is_finite()) {
            return None;
        }
        Some(if bound > 0.0 {
            (self.execution_time_s / bound - 1.0).max(0.0)
        } else {
            0.0
        })
    }
}

/// The day's two lower bounds on the execution time, in seconds: the paper's LP and the best
/// possible.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Bounds {
    pub lp_s: f64,
    pub best_s: f64,
}

/// The metrics of `members` on the roster, given the day's lower bounds.
pub(super) fn metrics(
    roster: &Roster,
    members: &[Vec<usize>],
    bounds: Bounds,
    pay: &PayRates,
) -> Metrics {
    let epts: Vec<f64> = members
        .iter()
        .enumerate()
        .map(|(team, m)| roster.ept_s(team, &roster.speed_sums(m)))
        .collect();
    let longest = epts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let shortest = epts.iter().copied().fold(f64::INFINITY, f64::min);
    let workers: usize = members.iter().map(Vec::len).sum();
    let unskilled = members
        .iter()
        .enumerate()
        .flat_map(|(team, m)| m.iter().map(move |&w| (w, team)))
        .filter(|&(w, team)| !roster.skilled(w, team))
        .count();
    let staffed: Vec<f64> = members
        .iter()
        .enumerate()
        .filter(|(_, m)| !m.is_empty())
        .map(|(team, m)| level_entropy_bits(m.iter().map(|&w| roster.team_level(w, team))))
        .collect();
    Metrics {
        execution_time_s: longest,
        staff_time_s: members
            .iter()
            .zip(&epts)
            .filter(|(m, _)| !m.is_empty())
            .map(|(m, ept)| m.len() as f64 * ept)
            .sum(),
        unskilled_pct: percentage(unskilled, workers),
        max_min_ept_s: gap(longest, shortest),
        mean_speed_entropy: mean(&staffed),
        lower_bound_s: bounds.lp_s,
        bound_s: Some(bounds.best_s),
        topup_cost: topup_cost(roster, members, pay),
    }
}

/// The Shannon entropy in bits of a team's expertise levels (§4.2 "picking speed entropy").
///
/// Binning: one bin per level, −1 (unknown) to 5 with the paper's six clusters, i.e. 7 bins;
/// since a worker's modelled speed is their level's centre, the levels are exactly the distinct
/// modelled speeds at a fruit. A team of one level has entropy 0; seven equal bins give
/// log2 7 ≈ 2.81 bits.
pub(super) fn level_entropy_bits(levels: impl IntoIterator<Item = i8>) -> f64 {
    let mut counts: BTreeMap<i8, usize> = BTreeMap::new();
    for level in levels {
        *counts.entry(level).or_default() += 1;
    }
    let total: usize = counts.values().sum();
    counts
        .values()
        .map(|&n| {
            let p = n as f64 / total as f64;
            -p * p.log2()
        })
        .sum()
}

/// The expected minimum-wage top-up: each worker works their team's ept and picks, at each
/// of the team's fruits, their share (speed ÷ team speed) of that fruit's yield, paid at the
/// fruit's piece rate; a worker earning less than the minimum wage for those hours is topped
/// up to it.
fn topup_cost(roster: &Roster, members: &[Vec<usize>], pay: &PayRates) -> f64 {
    let mut total = 0.0;
    for (team, m) in members.iter().enumerate() {
        let sums = roster.speed_sums(m);
        let hours = roster.ept_s(team, &sums) / 3_600.0;
        for &worker in m {
            let earnings: f64 = roster
                .team_fruits(team)
                .iter()
                .map(|&fruit| {
                    let speed = roster.speed(worker, fruit);
                    let picked_g = if speed > 0.0 {
                        speed * field_time_s(roster.yield_g(team, fruit), sums[fruit.index()])
                    } else {
                        0.0
                    };
                    picked_g / 1_000.0 * pay.rate_per_kg(fruit)
                })
                .sum();
            total += (pay.minimum_wage_per_h * hours - earnings).max(0.0);
        }
    }
    total
}

fn percentage(part: usize, whole: usize) -> f64 {
    if whole == 0 {
        0.0
    } else {
        100.0 * part as f64 / whole as f64
    }
}

fn mean(values: &[f64]) -> f64 {
    if values.is_empty() {
        0.0
    } else {
        values.iter().sum::<f64>() / values.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entropy_is_zero_for_one_level_and_one_bit_for_two_equal_halves() {
        assert_eq!(level_entropy_bits([3, 3, 3]), 0.0);
        assert!((level_entropy_bits([-1, 2, -1, 2]) - 1.0).abs() < 1e-12);
        let seven = level_entropy_bits(-1..=5);
        assert!((seven - 7f64.log2()).abs() < 1e-12);
    }
}
