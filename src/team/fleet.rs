//! How many crop-transport robots to hire for a season (issue 27): for each fleet size, every
//! day of the season is simulated with the fleet shared between that day's teams, and priced.
//! A farm hires a fleet for the season, not robots per team per day.
//!
//! **A day's teams** are the farm's actual teams on a day with check-ins, else the date's plan
//! (published, else the latest draft): `db::fleet` reads them. Each team is simulated on its
//! largest mapped field, as the transport comparison does ([`super::transport`]).
//!
//! **Sharing the fleet** ([`share`]): a day's robots go to its teams in proportion to each
//! team's trays per hour (the sum of its members' modelled speeds over the tray weight), the
//! rate at which it needs trays carried, by largest remainder (ties to the team listed first),
//! and no team gets more robots than it has members: what one cannot use goes to the others.
//! A team with no robot carries its own trays (self-transport, Peng's all-manual baseline);
//! runners are left out here, since a farm that hires robots does not also pull pickers off.
//! A team whose share of robots would make it slower than carrying its own trays (one robot
//! for thirty pickers, who wait for it) carries its own: its robots stand idle that day but
//! are paid for as hired. Without that rule a small fleet spread thin is worse than none.
//!
//! **Costs**: a team's pickers are paid their piece pay, topped up as a team to the minimum for
//! the block time ([`super::costs`]); the fleet is hired every day of the range that has
//! teams (`fleet × cost a day`) and costs its hourly rate for each robot's hours in use (the
//! team's block time). A day is **late** when any of its teams finishes after its field's (or
//! the farm's) picked-by time.
//!
//! **Runs**: each team-day is simulated `runs` times (default 1) with seeds from the season's
//! seed, the day and the team, the same for every fleet size (common random numbers: the
//! differences between fleets are not noise of different harvests). A season sums hundreds of
//! team-days, so one run each gives its totals to well under a per cent; a team-day that gets
//! the same robots under two fleet sizes is simulated once.
//!
//! **The recommendation** is the cheapest fleet (by cost per kg) with no late day; when every
//! fleet has late days, the fleet with the fewest, then the cheapest, said so. Ties go to the
//! smaller fleet.

use std::collections::BTreeMap;

use chrono::NaiveDate;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use sim::robots::{RunSetup, monte_carlo_planned};

use super::costs::{Candidate, PickerPay, TransportCosts, cost};
use super::transport::{Transport, block, crew};
use super::{PlannedTeamField, TeamError};

/// One team's day as the fleet sizing reads it.
#[derive(Clone, Debug, PartialEq)]
pub struct FleetTeam {
    /// The team on its largest mapped field (plan id and position 0 for an actual team).
    pub team: PlannedTeamField,
    /// The team leader, who names the team.
    pub team_leader: String,
    /// The pickers' pay for the field's kilograms.
    pub pay: PickerPay,
    /// The transport costs of the day, with the field's picked-by time.
    pub costs: TransportCosts,
}

impl FleetTeam {
    /// Keeps at most as many members as the field's block holds (two a furrow, one in each
    /// half: `sim::robots`), chosen evenly along the team's speed order so that the crew keeps
    /// its mix; the others work the team's other fields, which are not simulated. Returns
    /// whether any was left out.
    pub fn fit_to_field(&mut self) -> Result<bool, TeamError> {
        let most = 2 * block(&self.team)?.furrows;
        let n = self.team.worker_ids.len();
        if n <= most {
            return Ok(false);
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&a, &b| self.team.speeds_g_per_s[b].total_cmp(&self.team.speeds_g_per_s[a]));
        // The k-th of `most` kept is the one at (k + ½) · n / most along the order.
        let mut kept: Vec<usize> = (0..most)
            .map(|k| order[((2 * k + 1) * n) / (2 * most)])
            .collect();
        kept.sort_unstable();
        self.team.worker_ids = kept
            .iter()
            .map(|&i| self.team.worker_ids[i].clone())
            .collect();
        self.team.speeds_g_per_s = kept.iter().map(|&i| self.team.speeds_g_per_s[i]).collect();
        self.team.trays_measured = kept
            .iter()
            .map(|&i| self.team.trays_measured.get(i).copied().unwrap_or(0))
            .collect();
        Ok(true)
    }
}

/// One day of the season.
#[derive(Clone, Debug, PartialEq)]
pub struct FleetDay {
    /// The date.
    pub date: NaiveDate,
    /// Whether its teams are the farm's actual ones (else the plan's).
    pub actual: bool,
    /// When picking starts, seconds after midnight.
    pub start_s: u32,
    /// Its teams.
    pub teams: Vec<FleetTeam>,
}

/// What to run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FleetOptions {
    /// Fleet sizes, ascending, without repeats.
    pub fleets: Vec<usize>,
    /// Monte Carlo runs per team-day and robot count.
    pub runs: usize,
    /// The season's seed.
    pub seed: u64,
}

/// The most fleet sizes one sizing compares.
pub const MOST_FLEETS: usize = 16;

/// The largest fleet.
pub const MOST_ROBOTS: usize = 500;

/// The most runs per team-day.
pub const MOST_RUNS: usize = 20;

/// One fleet size over the season.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FleetRow {
    /// Robots hired.
    pub robots: usize,
    /// Σ over team-days of the block time, hours.
    pub team_hours: f64,
    /// Σ over team-days of pickers × block time, hours.
    pub picker_hours: f64,
    /// Σ over team-days of robots in use × block time, hours.
    pub robot_hours: f64,
    /// The pickers' pay, pence.
    pub labour_pence: f64,
    /// The robots' hire and hours, pence.
    pub robot_pence: f64,
    /// Both over the season's kilograms, pence.
    pub per_kg_pence: f64,
    /// The days with a team finishing after its picked-by time.
    pub late_days: Vec<NaiveDate>,
    /// The mean over days of the day's last finish, seconds after midnight.
    pub mean_finish_s: f64,
}

impl FleetRow {
    /// Labour and robots, pence.
    pub fn total_pence(&self) -> f64 {
        self.labour_pence + self.robot_pence
    }
}

/// A season's fleet sizing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FleetReport {
    /// The first and last day simulated.
    pub from: NaiveDate,
    /// The last day.
    pub to: NaiveDate,
    /// Days simulated, and of them with actual teams.
    pub days: usize,
    /// Of them, the days whose teams are the farm's actual ones.
    pub actual_days: usize,
    /// Team-days simulated.
    pub team_days: usize,
    /// The season's kilograms on the simulated fields.
    pub kg: f64,
    /// Runs per team-day.
    pub runs: usize,
    /// Simulations run (team-days × distinct robot counts × runs).
    pub simulations: usize,
    /// One row per fleet size, ascending.
    pub rows: Vec<FleetRow>,
    /// The recommended row's index.
    pub recommended: usize,
    /// Why.
    pub reason: String,
}

/// The robots each team gets of a `fleet` shared in proportion to `demand` (trays per hour),
/// each at most its `cap`, as the module doc says.
pub fn share(fleet: usize, demand: &[f64], caps: &[usize]) -> Vec<usize> {
    let mut given = vec![0usize; demand.len()];
    let mut left = fleet.min(caps.iter().sum());
    // Each round shares what is left among the teams not yet at their cap; a team whose share
    // passes its cap gets its cap, and the rest goes round again.
    while left > 0 {
        let open: Vec<usize> = (0..demand.len()).filter(|&i| given[i] < caps[i]).collect();
        let total: f64 = open.iter().map(|&i| demand[i].max(0.0)).sum();
        if open.is_empty() {
            break;
        }
        let quota = |i: usize| {
            if total > 0.0 {
                left as f64 * demand[i].max(0.0) / total
            } else {
                left as f64 / open.len() as f64
            }
        };
        let mut whole: Vec<(usize, usize, f64)> = open
            .iter()
            .map(|&i| {
                let q = quota(i);
                let room = caps[i] - given[i];
                ((q.floor() as usize).min(room), i, q - q.floor())
            })
            .collect();
        let mut handed: usize = whole.iter().map(|w| w.0).sum();
        // The remainders, largest first; ties to the team listed first.
        whole.sort_by(|a, b| b.2.total_cmp(&a.2).then(a.1.cmp(&b.1)));
        for w in &mut whole {
            if handed == left {
                break;
            }
            if w.0 < caps[w.1] - given[w.1] {
                w.0 += 1;
                handed += 1;
            }
        }
        if handed == 0 {
            break;
        }
        for (n, i, _) in whole {
            given[i] += n;
        }
        left -= handed;
    }
    given
}

/// A team's trays per hour: the sum of its members' speeds over the tray weight.
fn demand(team: &FleetTeam) -> f64 {
    team.team.speeds_g_per_s.iter().sum::<f64>() * 3600.0 / sim::TRAY_G
}

/// A team-day's simulated block time at `robots`, seconds: mean and 95 % interval.
fn simulate(
    team: &FleetTeam,
    robots: usize,
    runs: usize,
    seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<[f64; 3], TeamError> {
    let block = block(&team.team)?;
    let (crew, _) = crew(&team.team, &block)?;
    let transport = if robots == 0 {
        Transport::SelfTransport
    } else {
        Transport::Robots(robots)
    };
    let setup: RunSetup = transport.setup();
    let report = monte_carlo_planned(&block, &crew, &setup, runs, seed, progress)
        .map_err(team.team.refused())?;
    let [lo, hi] = report.block_time_s.ci95;
    Ok([report.block_time_s.mean, lo, hi])
}

/// How many simulations [`size`] runs (for progress): team-days × distinct robot counts × runs.
pub fn simulations(days: &[FleetDay], options: &FleetOptions) -> usize {
    shares(days, options).len() * options.runs
}

/// Every (day, team, robots) the fleets need, and the robots per fleet, day and team.
fn shares(days: &[FleetDay], options: &FleetOptions) -> BTreeMap<(usize, usize, usize), ()> {
    let mut needed = BTreeMap::new();
    for (d, day) in days.iter().enumerate() {
        let demands: Vec<f64> = day.teams.iter().map(demand).collect();
        let caps: Vec<usize> = day.teams.iter().map(|t| t.team.worker_ids.len()).collect();
        for &fleet in &options.fleets {
            for (t, r) in share(fleet, &demands, &caps).into_iter().enumerate() {
                needed.insert((d, t, r), ());
                needed.insert((d, t, 0), ());
            }
        }
    }
    needed
}

/// Sizes the fleet over `days` (in date order), calling `progress` once per simulation run;
/// both cores busy (rayon). The error is one sentence for a person.
pub fn size(
    days: &[FleetDay],
    options: &FleetOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<FleetReport, TeamError> {
    let (Some(first), Some(last)) = (days.first(), days.last()) else {
        return Err(TeamError::NoDays);
    };
    let needed: Vec<(usize, usize, usize)> = shares(days, options).into_keys().collect();
    let simulated: BTreeMap<(usize, usize, usize), [f64; 3]> = needed
        .par_iter()
        .map(|&(d, t, r)| {
            // Seeds apart by more than the runs, so no two team-days share a harvest; the
            // same for every robot count (common random numbers).
            let team_day = (d as u64) * 1000 + t as u64;
            let seed = options.seed.wrapping_add(team_day * MOST_RUNS as u64);
            let time = simulate(&days[d].teams[t], r, options.runs, seed, progress)?;
            Ok(((d, t, r), time))
        })
        .collect::<Result<_, TeamError>>()?;
    let kg: f64 = days
        .iter()
        .flat_map(|day| &day.teams)
        .map(|team| team.team.estimated_yield_g as f64 / 1000.0)
        .sum();
    let mut rows = Vec::with_capacity(options.fleets.len());
    for &fleet in &options.fleets {
        let mut row = FleetRow {
            robots: fleet,
            team_hours: 0.0,
            picker_hours: 0.0,
            robot_hours: 0.0,
            labour_pence: 0.0,
            robot_pence: 0.0,
            per_kg_pence: 0.0,
            late_days: Vec::new(),
            mean_finish_s: 0.0,
        };
        for (d, day) in days.iter().enumerate() {
            let demands: Vec<f64> = day.teams.iter().map(demand).collect();
            let caps: Vec<usize> = day.teams.iter().map(|t| t.team.worker_ids.len()).collect();
            let mut late = false;
            let mut last_finish = f64::from(day.start_s);
            for (t, r) in share(fleet, &demands, &caps).into_iter().enumerate() {
                let team = &day.teams[t];
                let by_hand = simulated[&(d, t, 0)];
                let with_robots = simulated[&(d, t, r)];
                let (r, [mean, lo, hi]) = if with_robots[0] < by_hand[0] {
                    (r, with_robots)
                } else {
                    (0, by_hand)
                };
                let pickers = team.team.worker_ids.len();
                let option = Candidate {
                    pickers,
                    runners: 0,
                    robots: r,
                    block_time_s: mean,
                    block_time_ci95_s: [lo, hi],
                };
                // The day's hire is counted once for the whole fleet below, not per team.
                let hourly = TransportCosts {
                    robot_pence_per_day: 0.0,
                    ..team.costs
                };
                let c = cost(&option, &hourly, &team.pay, day.start_s, 1.0);
                row.team_hours += mean / 3600.0;
                row.picker_hours += pickers as f64 * mean / 3600.0;
                row.robot_hours += r as f64 * mean / 3600.0;
                row.labour_pence += c.labour_pence;
                row.robot_pence += c.robot_pence;
                late |= c.finishes_by_deadline == Some(false);
                last_finish = last_finish.max(c.finishes_s);
            }
            if let Some(team) = day.teams.first() {
                row.robot_pence += fleet as f64 * team.costs.robot_pence_per_day;
            }
            if late {
                row.late_days.push(day.date);
            }
            row.mean_finish_s += last_finish / days.len() as f64;
        }
        row.per_kg_pence = row.total_pence() / kg.max(f64::MIN_POSITIVE);
        rows.push(row);
    }
    let (recommended, reason) = recommend(&rows);
    Ok(FleetReport {
        from: first.date,
        to: last.date,
        days: days.len(),
        actual_days: days.iter().filter(|d| d.actual).count(),
        team_days: days.iter().map(|d| d.teams.len()).sum(),
        kg,
        runs: options.runs,
        simulations: needed.len() * options.runs,
        rows,
        recommended,
        reason,
    })
}

/// The recommended row, as the module doc says, and why.
fn recommend(rows: &[FleetRow]) -> (usize, String) {
    let fewest_late = rows.iter().map(|r| r.late_days.len()).min().unwrap_or(0);
    let best = (0..rows.len())
        .filter(|&i| rows[i].late_days.len() == fewest_late)
        .min_by(|&a, &b| {
            rows[a]
                .per_kg_pence
                .total_cmp(&rows[b].per_kg_pence)
                .then(rows[a].robots.cmp(&rows[b].robots))
        })
        .unwrap_or(0);
    let reason = if fewest_late == 0 {
        "the cheapest per kg with every day picked by its picked-by time".to_owned()
    } else {
        format!(
            "every fleet has late days: the cheapest per kg of those with the fewest ({fewest_late})"
        )
    };
    (best, reason)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fleet_is_shared_in_proportion_to_trays_per_hour_by_largest_remainder() {
        // 10 robots for demands 30, 20, 10: quotas 5, 3.33, 1.67 → 5, 3, 2 (the larger remainder).
        assert_eq!(share(10, &[30.0, 20.0, 10.0], &[50, 50, 50]), [5, 3, 2]);
        // 3 robots for equal demands: the remainders tie and go to the teams listed first.
        assert_eq!(share(3, &[1.0, 1.0, 1.0, 1.0], &[9, 9, 9, 9]), [1, 1, 1, 0]);
        // A team of 2 cannot use more than 2: the rest goes to the others in proportion.
        // 12 for 60, 20, 20 with caps 2, 50, 50: 2, then 10 for 20:20 → 5, 5.
        assert_eq!(share(12, &[60.0, 20.0, 20.0], &[2, 50, 50]), [2, 5, 5]);
        // More robots than members: every team at its cap.
        assert_eq!(share(100, &[1.0, 2.0], &[3, 4]), [3, 4]);
        assert_eq!(share(0, &[1.0, 2.0], &[3, 4]), [0, 0]);
        assert_eq!(share(5, &[], &[]), Vec::<usize>::new());
        // No demand at all: shared equally.
        assert_eq!(share(4, &[0.0, 0.0], &[9, 9]), [2, 2]);
        // Every share sums to the fleet (or to the caps).
        for fleet in 0..40 {
            let given = share(fleet, &[7.3, 2.1, 11.9, 0.4], &[5, 9, 12, 3]);
            assert_eq!(
                given.iter().sum::<usize>(),
                fleet.min(29),
                "{fleet}: {given:?}"
            );
            assert!(given.iter().zip([5, 9, 12, 3]).all(|(g, c)| *g <= c));
        }
    }

    fn row(robots: usize, per_kg: f64, late: usize) -> FleetRow {
        FleetRow {
            robots,
            team_hours: 0.0,
            picker_hours: 0.0,
            robot_hours: 0.0,
            labour_pence: 0.0,
            robot_pence: 0.0,
            per_kg_pence: per_kg,
            late_days: vec![NaiveDate::MIN; late],
            mean_finish_s: 0.0,
        }
    }

    #[test]
    fn a_team_too_big_for_its_field_keeps_a_crew_spread_along_its_speeds() {
        // 3 rows: 4 furrows, 8 pickers at most; 10 members at speeds 10, 9, …, 1.
        let team = PlannedTeamField {
            plan_id: 0,
            position: 0,
            fields: vec!["F".into()],
            field_id: "F".into(),
            fruit: Some(importers::Fruit::Strawberry),
            map: Some(crate::team::FieldMap {
                rows: 3,
                row_length_m: 50.0,
                row_spacing_m: 1.5,
                stations: vec![crate::team::Station {
                    across_m: 3.0,
                    along_m: -3.0,
                }],
            }),
            estimated_yield_g: 400_000,
            worker_ids: (1..=10).map(|i| format!("w{i:02}")).collect(),
            speeds_g_per_s: (1..=10).map(f64::from).collect(),
            trays_measured: vec![0; 10],
        };
        let mut fleet_team = FleetTeam {
            team,
            team_leader: "L".into(),
            pay: PickerPay {
                minimum_pence_per_h: 1271.0,
                piece_pence: 0.0,
            },
            costs: TransportCosts {
                runner_pence_per_h: 1271.0,
                robot_pence_per_h: 0.0,
                robot_pence_per_day: 0.0,
                picked_by_s: None,
            },
        };
        assert!(fleet_team.fit_to_field().unwrap());
        // Positions (2k + 1) · 10 / 16 of the order 10, 9, …, 1: 0, 1, 3, 4, 5, 6, 8, 9.
        let kept: Vec<f64> = fleet_team.team.speeds_g_per_s.clone();
        assert_eq!(kept, [1.0, 2.0, 4.0, 5.0, 6.0, 7.0, 9.0, 10.0]);
        assert_eq!(fleet_team.team.worker_ids.len(), 8);
        assert!(!fleet_team.fit_to_field().unwrap(), "it fits now");
    }

    #[test]
    fn the_recommended_fleet_is_the_cheapest_with_no_late_day_else_the_fewest_late() {
        let rows = [
            row(0, 90.0, 3),
            row(4, 95.0, 0),
            row(8, 93.0, 0),
            row(12, 99.0, 0),
        ];
        let (i, reason) = recommend(&rows);
        assert_eq!((i, rows[i].robots), (2, 8));
        assert!(
            reason.starts_with("the cheapest per kg with every day"),
            "{reason}"
        );
        let late = [row(0, 90.0, 5), row(4, 95.0, 2), row(8, 93.0, 2)];
        let (i, reason) = recommend(&late);
        assert_eq!(late[i].robots, 8);
        assert!(reason.contains("fewest (2)"), "{reason}");
        // Equal cost: the smaller fleet.
        let (i, _) = recommend(&[row(0, 90.0, 0), row(2, 90.0, 0)]);
        assert_eq!(i, 0);
    }
}
