//! What each transport option of a planned team costs, and the one to recommend: the cheapest
//! that finishes by the farm's picked-by time (issue 27; Peng's thesis is motivated by labour
//! cost and never prices it).
//!
//! **An option's cost** over its block time `h` hours (the Monte Carlo mean):
//! - the pickers: their piece pay for the block's kilograms, topped up as a team to the
//!   minimum wage for `pickers × h` hours (the day's top-up estimated at the team level, as the
//!   plans estimate theirs): `max(piece, pickers × minimum × h)`;
//! - the runners: `runners × runner wage × h` (a runner picks nothing);
//! - the robots: `robots × (cost per hour in use × h + cost per day hired)`.
//!
//! The cost per kg is the total over the block's kilograms. Costs are estimates in pence, kept
//! as `f64` and shown to the penny: no one is paid from them (the payroll is `crate::pay`).
//!
//! **The recommendation** is the cheapest option (by mean cost) among those whose mean finish
//! (picking start plus block time) is by the picked-by time, or every option when the farm set
//! none. Options whose cost intervals (the cost at the two ends of the block time's 95 %
//! interval) overlap the cheapest's are a tie, and a tie goes to the fewest carriers — robots
//! or runners — then the cheaper: nobody hires two robots to save a few pence inside the
//! noise. When no option finishes in time the fastest is recommended, and the reason says so.

use serde::Serialize;

/// The farm's transport costs, pence.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TransportCosts {
    /// A runner's wage an hour.
    pub runner_pence_per_h: f64,
    /// A robot's cost an hour in use.
    pub robot_pence_per_h: f64,
    /// A robot's cost a day hired.
    pub robot_pence_per_day: f64,
    /// When the fruit must be picked by, seconds after midnight; `None`: no deadline.
    pub picked_by_s: Option<u32>,
}

/// A dated row of the farm's transport costs (migration 0023, `transport_costs`): in force
/// from its date until the next row's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct TransportCostRule {
    /// The first day it applies.
    pub from: chrono::NaiveDate,
    /// A runner's wage an hour, pence; `None`: the minimum wage in force on the day.
    pub runner_pence_per_h: Option<i64>,
    /// A robot's cost an hour in use, pence.
    pub robot_pence_per_h: i64,
    /// A robot's cost a day hired, pence.
    pub robot_pence_per_day: i64,
    /// The farm's picked-by time, seconds after midnight; `None`: no deadline.
    pub picked_by_s: Option<u32>,
}

impl TransportCostRule {
    /// The costs of a day whose minimum wage is `minimum_pence_per_h`, on a field whose own
    /// picked-by time (if it has one) wins over the farm's.
    pub fn costs(
        &self,
        minimum_pence_per_h: f64,
        field_picked_by_s: Option<u32>,
    ) -> TransportCosts {
        TransportCosts {
            runner_pence_per_h: self
                .runner_pence_per_h
                .map_or(minimum_pence_per_h, |p| p as f64),
            robot_pence_per_h: self.robot_pence_per_h as f64,
            robot_pence_per_day: self.robot_pence_per_day as f64,
            picked_by_s: field_picked_by_s.or(self.picked_by_s),
        }
    }
}

/// Everything one team's day is priced with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Pricing {
    /// The transport costs in force.
    pub costs: TransportCosts,
    /// The pickers' pay.
    pub pay: PickerPay,
    /// When picking starts, seconds after midnight.
    pub start_s: u32,
    /// The block's kilograms.
    pub kg: f64,
}

impl Pricing {
    /// What `option` costs.
    pub fn cost(&self, option: &Candidate) -> Cost {
        cost(option, &self.costs, &self.pay, self.start_s, self.kg)
    }

    /// The option to recommend among `options`.
    pub fn recommend(&self, options: &[Candidate]) -> Option<Recommendation> {
        recommend(options, &self.costs, &self.pay, self.start_s)
    }
}

/// What the pickers are paid on the day, pence.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PickerPay {
    /// The minimum wage an hour in force on the day.
    pub minimum_pence_per_h: f64,
    /// The piece pay for the block's kilograms, whatever carries the trays.
    pub piece_pence: f64,
}

/// One transport option as the costs read it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    /// Members picking.
    pub pickers: usize,
    /// Members running.
    pub runners: usize,
    /// Robots.
    pub robots: usize,
    /// Mean block time, s.
    pub block_time_s: f64,
    /// Its 95 % interval, s.
    pub block_time_ci95_s: [f64; 2],
}

/// An option's cost.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Cost {
    /// The pickers' and runners' pay, pence.
    pub labour_pence: f64,
    /// The robots' cost, pence.
    pub robot_pence: f64,
    /// Labour and robots over the block's kilograms, pence.
    pub per_kg_pence: f64,
    /// When it finishes (picking start plus the mean block time), seconds after midnight.
    pub finishes_s: f64,
    /// Whether that is by the picked-by time; `None` when the farm set none.
    pub finishes_by_deadline: Option<bool>,
}

impl Cost {
    /// Labour and robots, pence.
    pub fn total_pence(&self) -> f64 {
        self.labour_pence + self.robot_pence
    }
}

fn total_at(
    option: &Candidate,
    block_time_s: f64,
    costs: &TransportCosts,
    pay: &PickerPay,
) -> (f64, f64) {
    let h = block_time_s / 3600.0;
    let pickers = pay
        .piece_pence
        .max(option.pickers as f64 * pay.minimum_pence_per_h * h);
    let runners = option.runners as f64 * costs.runner_pence_per_h * h;
    let robots = option.robots as f64 * (costs.robot_pence_per_h * h + costs.robot_pence_per_day);
    (pickers + runners, robots)
}

/// What `option` costs on a block of `kg` picked from `start_s` (seconds after midnight).
pub fn cost(
    option: &Candidate,
    costs: &TransportCosts,
    pay: &PickerPay,
    start_s: u32,
    kg: f64,
) -> Cost {
    let (labour_pence, robot_pence) = total_at(option, option.block_time_s, costs, pay);
    let finishes_s = f64::from(start_s) + option.block_time_s;
    Cost {
        labour_pence,
        robot_pence,
        per_kg_pence: (labour_pence + robot_pence) / kg.max(f64::MIN_POSITIVE),
        finishes_s,
        finishes_by_deadline: costs.picked_by_s.map(|by| finishes_s <= f64::from(by)),
    }
}

/// The recommended option, by index, and why (a sentence).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Recommendation {
    /// Its index among the options.
    pub index: usize,
    /// Why it was chosen.
    pub reason: String,
}

/// The option to recommend among `options` (none when there are none), as the module doc
/// says.
pub fn recommend(
    options: &[Candidate],
    costs: &TransportCosts,
    pay: &PickerPay,
    start_s: u32,
) -> Option<Recommendation> {
    let priced: Vec<Cost> = options
        .iter()
        .map(|o| cost(o, costs, pay, start_s, 1.0))
        .collect();
    let in_time: Vec<usize> = (0..options.len())
        .filter(|&i| priced[i].finishes_by_deadline != Some(false))
        .collect();
    if in_time.is_empty() {
        let fastest = (0..options.len())
            .min_by(|&a, &b| options[a].block_time_s.total_cmp(&options[b].block_time_s))?;
        return Some(Recommendation {
            index: fastest,
            reason: "no option finishes by the picked-by time: the fastest".into(),
        });
    }
    let cheapest = *in_time
        .iter()
        .min_by(|&&a, &&b| priced[a].total_pence().total_cmp(&priced[b].total_pence()))?;
    let interval = |i: usize| {
        let o = &options[i];
        let [lo, hi] = o.block_time_ci95_s;
        let at = |t: f64| {
            let (labour, robots) = total_at(o, t, costs, pay);
            labour + robots
        };
        (at(lo).min(at(hi)), at(lo).max(at(hi)))
    };
    let (_, cheapest_hi) = interval(cheapest);
    let carriers = |i: usize| options[i].robots + options[i].runners;
    let chosen = in_time
        .iter()
        .copied()
        .filter(|&i| interval(i).0 <= cheapest_hi)
        .min_by(|&a, &b| {
            carriers(a)
                .cmp(&carriers(b))
                .then(priced[a].total_pence().total_cmp(&priced[b].total_pence()))
        })
        .unwrap_or(cheapest);
    let deadline = if costs.picked_by_s.is_some() {
        "that finishes by the picked-by time"
    } else {
        "(no picked-by time is set)"
    };
    let reason = if chosen == cheapest {
        format!("the cheapest {deadline}")
    } else {
        format!(
            "as cheap as the cheapest {deadline} within the Monte Carlo interval, with fewer carriers"
        )
    };
    Some(Recommendation {
        index: chosen,
        reason,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const COSTS: TransportCosts = TransportCosts {
        runner_pence_per_h: 1271.0,
        robot_pence_per_h: 300.0,
        robot_pence_per_day: 4000.0,
        picked_by_s: Some(12 * 3600),
    };
    const PAY: PickerPay = PickerPay {
        minimum_pence_per_h: 1271.0,
        piece_pence: 30_000.0,
    };

    fn option(
        pickers: usize,
        runners: usize,
        robots: usize,
        hours: f64,
        spread_s: f64,
    ) -> Candidate {
        let t = hours * 3600.0;
        Candidate {
            pickers,
            runners,
            robots,
            block_time_s: t,
            block_time_ci95_s: [t - spread_s, t + spread_s],
        }
    }

    #[test]
    fn each_option_costs_its_pickers_topped_up_its_runners_and_its_robots() {
        // 20 pickers for 4 h at £12.71: £1,016.80 owed against £300.00 of piece pay, so the
        // pickers cost £1,016.80. 2 runners × 4 h × £12.71 = £101.68. 4 robots × (4 h × £3 +
        // £40) = £208.00. Over 600 kg: (1,016.80 + 101.68 + 208.00) / 600 = £2.2108 a kg. From
        // 6:00, done at 10:00, before noon.
        let c = cost(&option(20, 2, 4, 4.0, 0.0), &COSTS, &PAY, 6 * 3600, 600.0);
        assert!(
            (c.labour_pence - (101_680.0 + 10_168.0)).abs() < 1e-6,
            "{c:?}"
        );
        assert!((c.robot_pence - 20_800.0).abs() < 1e-6);
        assert!((c.per_kg_pence - (101_680.0 + 10_168.0 + 20_800.0) / 600.0).abs() < 1e-9);
        assert_eq!(
            (c.finishes_s, c.finishes_by_deadline),
            (36_000.0, Some(true))
        );
        // Piece pay above the minimum: the pickers cost their piece pay. 2 pickers for 1 h owe
        // £25.42 < £300.00.
        let fast = cost(&option(2, 0, 0, 1.0, 0.0), &COSTS, &PAY, 6 * 3600, 600.0);
        assert_eq!(fast.labour_pence, 30_000.0);
        // Past the deadline: 6:00 + 6.5 h is 12:30.
        let late = cost(&option(20, 0, 0, 6.5, 0.0), &COSTS, &PAY, 6 * 3600, 600.0);
        assert_eq!(late.finishes_by_deadline, Some(false));
    }

    #[test]
    fn the_cheapest_in_time_is_recommended_and_a_tie_goes_to_fewer_robots() {
        // Self-transport takes 6.5 h (late); 4 robots 4.0 h; 6 robots 3.9 h; 8 robots 3.9 h.
        // 4 robots: 20 × 4 × 1271 + 4 × (4 × 300 + 4000) = 101,680 + 20,800 = 122,480p.
        // 6 robots: 20 × 3.9 × 1271 + 6 × (3.9 × 300 + 4000) = 99,138 + 31,020 = 130,158p.
        let options = [
            option(20, 0, 0, 6.5, 60.0),
            option(20, 0, 4, 4.0, 60.0),
            option(20, 0, 6, 3.9, 60.0),
            option(20, 0, 8, 3.9, 60.0),
        ];
        let r = recommend(&options, &COSTS, &PAY, 6 * 3600).unwrap();
        assert_eq!(r.index, 1, "{r:?}");
        assert_eq!(r.reason, "the cheapest that finishes by the picked-by time");
        // 3 robots for 3.7 h ± 0.2 h: 94,054 + 3 × 5,110 = 109,384p, up to 114,648p at 3.9 h.
        // 2 robots for 4.0 h ± 0.2 h: 101,680 + 10,400 = 112,080p, down to 106,876p at 3.8 h.
        // The intervals overlap: a tie, which goes to the 2 robots though dearer by the mean.
        let close = [option(20, 0, 3, 3.7, 720.0), option(20, 0, 2, 4.0, 720.0)];
        let costs: Vec<f64> = close
            .iter()
            .map(|o| cost(o, &COSTS, &PAY, 6 * 3600, 1.0).total_pence())
            .collect();
        assert!(
            costs[0] < costs[1],
            "the 3 robots are cheaper by the mean: {costs:?}"
        );
        let r = recommend(&close, &COSTS, &PAY, 6 * 3600).unwrap();
        assert_eq!(
            r.index, 1,
            "a tie within the interval goes to 2 robots: {r:?}"
        );
        assert!(r.reason.contains("fewer carriers"));
        // Nothing finishes by 8:00: the fastest, said so.
        let early = TransportCosts {
            picked_by_s: Some(8 * 3600),
            ..COSTS
        };
        let r = recommend(&options, &early, &PAY, 6 * 3600).unwrap();
        assert_eq!(r.index, 2);
        assert!(
            r.reason
                .starts_with("no option finishes by the picked-by time")
        );
        assert_eq!(recommend(&[], &COSTS, &PAY, 0), None);
    }
}
