//! A planned team's tray transport compared (issue #11): self-transport (every picker carries
//! their own trays), k of the team as runners, or r crop-transport robots, each with the
//! robots' furrow model of `sim::robots` on the team's largest field of the day.
//!
//! How a farm's field and team become the model's block and crew (the papers give a block and
//! a crew of equals; these are our choices):
//! - **Furrows** are the field's aisles, the walkways between beds and the two outer ones
//!   (rows + 1, [`sim::robots::Block::from_field`]), as long as the rows, as far apart as the
//!   row spacing. A picker in a furrow picks the beds on both sides of it.
//! - **Split line** at mid-length (Peng Ch. 2 §2): the lower half is picked first toward the
//!   headland at the start of the rows, then the upper half toward the other end.
//! - **Stations**: the field map's packing stations stand before the start of the rows, so
//!   they serve the lower section at their own place across the field; the upper section uses
//!   stations at the same places on the far headland (Peng moves the stations with the crew).
//!   They stand as far out on the headland as the map puts them (its `along` before the rows).
//! - **Fill time** of a picker's tray: the tray weight `sim::TRAY_G` over their modelled speed
//!   (g/s), varying from tray to tray by a normal with a coefficient of variation of
//!   [`FILL_CV`] (the papers give the crew's spread, not one picker's). MSA's prior of it
//!   (Peng Ch. 3: estimated from the picker's earlier trays) is that mean and spread counted
//!   as the trays the model measured the speed on, at most [`MOST_PRIOR_TRAYS`]; a speed the
//!   model did not measure (the level's default) gets `sim`'s default weight.
//! - **Picking walk speed**: their speed over the field's yield per metre of furrow (the
//!   estimated yield spread evenly over every furrow), so that a tray covers
//!   `TRAY_G` ÷ (yield per metre) of furrow and the block holds the day's yield.
//! - **Walking with a tray and the station's queue**: Peng's calibrated crew
//!   ([`sim::robots::peng_2021_crew`]); the farm's data has no walking speeds.
//! - **Runners** are the slowest members (the runner split's rule, `sim`'s `split_team`),
//!   scheduled like robots at the crew's walking speed.

use serde::{Deserialize, Serialize};
use sim::robots::{
    Block, Carriers, CrewDistributions, Distribution, FillPrior, PlannedCrew, Policy, RobotsReport,
    RunSetup, Solver, monte_carlo_planned, peng_2021_crew,
};

use super::costs::{Candidate, Pricing};
use super::{PlannedTeamField, TeamError};

/// A picker's tray-to-tray spread of fill time, as a coefficient of variation: our choice
/// (Peng's crew spread, 70 s of 275.5 s, mixes pickers; one picker is steadier).
pub const FILL_CV: f64 = 0.15;

/// The most trays MSA's prior of a picker's fill time counts as (Peng Ch. 3: the picker's own
/// earlier trays). The model's speed comes from a whole season's trays, but a day's fill times
/// drift with the crop: capped so that the day's own trays still move the estimate.
pub const MOST_PRIOR_TRAYS: u32 = 30;

/// Robot counts compared, kept to those no larger than the team.
pub const ROBOT_COUNTS: [usize; 4] = [2, 4, 6, 8];

/// Runner counts tried when the team has no stored runner split (the best is kept).
pub const RUNNER_COUNTS: [usize; 3] = [1, 2, 3];

/// Robot speed on the headland and in the furrows, m/s (Peng Ch. 2 §7.3).
pub const ROBOT_SPEED_M_PER_S: f64 = 1.5;

/// The fill ratio at which a request enters (Peng Ch. 2 §7.3: FR 0.8 is the best at 1.5 m/s).
pub const FILL_RATIO: f64 = 0.8;

/// The policy every carrier option is scheduled by: deterministic predictive, SRPT-CONVERT.
pub fn policy() -> Policy {
    Policy::Predictive {
        fill_ratio: FILL_RATIO,
        solver: Solver::SrptConvert,
    }
}

/// The block of a planned team's largest field.
pub fn block(planned: &PlannedTeamField) -> Result<Block, TeamError> {
    let geometry = planned.geometry()?;
    let mut block = Block::from_field(&geometry).map_err(planned.refused())?;
    let stations = &geometry.stations;
    if !stations.is_empty() {
        // The map puts the stations `along` metres before the rows (negative) or beyond them.
        let out = |x: f64| {
            if x <= 0.0 {
                -x
            } else {
                (x - geometry.row_length_m).max(0.0)
            }
        };
        block.station_setback_m =
            stations.iter().map(|s| out(s.x_m)).sum::<f64>() / stations.len() as f64;
    }
    Ok(block)
}

/// The crew of a planned team, fastest first (so the last k are the slowest, the runners).
/// Returns the crew and the worker ids in crew order.
pub fn crew(
    planned: &PlannedTeamField,
    block: &Block,
) -> Result<(PlannedCrew, Vec<String>), TeamError> {
    if planned.speeds_g_per_s.is_empty() {
        return Err(TeamError::NoMembers);
    }
    let furrow_m = block.furrows as f64 * block.furrow_length_m;
    let yield_g_per_m = planned.estimated_yield_g as f64 / furrow_m;
    if yield_g_per_m.is_nan() || yield_g_per_m <= 0.0 {
        return Err(TeamError::NoYield {
            field_id: planned.field_id.clone(),
        });
    }
    let mut order: Vec<usize> = (0..planned.speeds_g_per_s.len()).collect();
    // Fastest first; on equal speeds the later worker is later, as the runner split takes them.
    order.sort_by(|&a, &b| planned.speeds_g_per_s[b].total_cmp(&planned.speeds_g_per_s[a]));
    let base = peng_2021_crew();
    let mut pickers = Vec::with_capacity(order.len());
    for &i in &order {
        let speed = planned.speeds_g_per_s[i];
        if !(speed > 0.0 && speed.is_finite()) {
            return Err(TeamError::NoSpeed {
                worker_id: planned.worker_ids[i].clone(),
            });
        }
        let fill_s = sim::TRAY_G / speed;
        let trays = planned.trays_measured.get(i).copied().unwrap_or(0);
        pickers.push(CrewDistributions {
            fill_prior: (trays > 0).then(|| FillPrior {
                mean_s: fill_s,
                sd_s: FILL_CV * fill_s,
                trays: trays.min(MOST_PRIOR_TRAYS) as usize,
            }),
            pick_s: Distribution::Normal {
                mean: fill_s,
                sd: FILL_CV * fill_s,
                min: 0.5 * fill_s,
                max: 1.5 * fill_s,
            },
            pick_speed_m_per_s: Distribution::Constant(speed / yield_g_per_m),
            ..base.clone()
        });
    }
    let ids = order
        .iter()
        .map(|&i| planned.worker_ids[i].clone())
        .collect();
    Ok((PlannedCrew { pickers }, ids))
}

/// Who carries the trays in one option of the comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Transport {
    /// Every picker carries their own trays.
    SelfTransport,
    /// This many of the team run.
    Runners(usize),
    /// This many robots.
    Robots(usize),
}

impl Transport {
    /// `self-transport`, `2 runners`, `4 robots`.
    pub fn label(&self) -> String {
        match self {
            Transport::SelfTransport => "self-transport".into(),
            Transport::Runners(1) => "1 runner".into(),
            Transport::Runners(k) => format!("{k} runners"),
            Transport::Robots(1) => "1 robot".into(),
            Transport::Robots(r) => format!("{r} robots"),
        }
    }

    /// The kind as stored (`transport_choices.kind`, migration 0016) and in forms:
    /// `self_transport`, `runners` or `robots`.
    pub fn kind(&self) -> &'static str {
        match self {
            Transport::SelfTransport => "self_transport",
            Transport::Runners(_) => "runners",
            Transport::Robots(_) => "robots",
        }
    }

    /// How many runners or robots carry; 0 for self-transport.
    pub fn carrier_count(&self) -> usize {
        match *self {
            Transport::SelfTransport => 0,
            Transport::Runners(count) | Transport::Robots(count) => count,
        }
    }

    /// The transport of a stored or posted [`Transport::kind`] and count; `None` when they do
    /// not make one (an unknown kind, runners or robots without a count, self-transport with
    /// one).
    pub fn from_kind(kind: &str, carriers: usize) -> Option<Transport> {
        match (kind, carriers) {
            ("self_transport", 0) => Some(Transport::SelfTransport),
            ("runners", count) if count > 0 => Some(Transport::Runners(count)),
            ("robots", count) if count > 0 => Some(Transport::Robots(count)),
            _ => None,
        }
    }

    /// Whether every member of the team picks with this transport.
    ///
    /// This is the rule of the team pages (the team leader's, the manager's, the print page):
    /// with **runners** chosen — or with no comparison run, when the runner split is the plan —
    /// the page is the runner split's: its runners run the trays and have pickups, the others
    /// pick. With **robots** or **self-transport** chosen nobody runs: every member is a
    /// picker, the page names no runners and shows no pickups, and says "N robots carry the
    /// trays" or "each picker carries their own trays".
    pub fn every_member_picks(&self) -> bool {
        !matches!(self, Transport::Runners(_))
    }

    fn carriers(&self) -> Carriers {
        match *self {
            Transport::SelfTransport => Carriers::None,
            Transport::Runners(count) => Carriers::Runners { count },
            Transport::Robots(count) => Carriers::Robots {
                count,
                headland_speed_m_per_s: ROBOT_SPEED_M_PER_S,
                furrow_speed_m_per_s: ROBOT_SPEED_M_PER_S,
            },
        }
    }

    /// How the robots' model runs this option: self-transport by hand, runners and robots
    /// by [`policy`].
    pub fn setup(&self) -> RunSetup {
        let policy = match self {
            Transport::SelfTransport => Policy::Manual,
            _ => policy(),
        };
        RunSetup::new(policy, self.carriers())
    }
}

/// One option's Monte Carlo means (each with its 95 % interval where a manager reads it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransportRow {
    /// Who carries.
    pub transport: Transport,
    /// Members picking.
    pub pickers: usize,
    /// Crew trays per hour (Peng Ch. 3 Eq. 37): full trays over the block time.
    pub trays_per_hour: f64,
    /// Its 95 % interval.
    pub trays_per_hour_ci95: [f64; 2],
    /// Time to pick the block, s.
    pub block_time_s: f64,
    /// Its 95 % interval.
    pub block_time_ci95_s: [f64; 2],
    /// Mean non-productive time per tray, s.
    pub mean_nonproductive_s: f64,
    /// Mean wait for a carrier, s.
    pub mean_wait_s: f64,
    /// Full trays.
    pub trays: f64,
}

impl TransportRow {
    /// The option as [`crate::team::costs`] prices it.
    pub fn candidate(&self) -> Candidate {
        let (runners, robots) = match self.transport {
            Transport::SelfTransport => (0, 0),
            Transport::Runners(k) => (k, 0),
            Transport::Robots(r) => (0, r),
        };
        Candidate {
            pickers: self.pickers,
            runners,
            robots,
            block_time_s: self.block_time_s,
            block_time_ci95_s: self.block_time_ci95_s,
        }
    }

    fn of(transport: Transport, pickers: usize, report: &RobotsReport) -> Self {
        TransportRow {
            transport,
            pickers,
            trays_per_hour: report.trays_per_hour.mean,
            trays_per_hour_ci95: report.trays_per_hour.ci95,
            block_time_s: report.block_time_s.mean,
            block_time_ci95_s: report.block_time_s.ci95,
            mean_nonproductive_s: report.nonproductive_s.mean,
            mean_wait_s: report.wait_s.mean,
            trays: report.trays.mean,
        }
    }
}

/// A planned team's comparison: self-transport, the runner split, each robot count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Comparison {
    /// The field simulated.
    pub field_id: String,
    /// The members it was computed for, sorted.
    pub members: Vec<String>,
    /// Self-transport first, then the runners, then robots by count.
    pub rows: Vec<TransportRow>,
    /// Where the runner count came from: the stored split, or the best tried.
    pub runners_from_split: bool,
    /// Monte Carlo runs per option.
    pub runs: usize,
    /// First seed (run i of every option uses seed + i: the same harvests).
    pub first_seed: u64,
    /// The simulated field's fruit, which its pickers' piece rate is of.
    #[serde(default)]
    pub fruit: Option<importers::Fruit>,
    /// The simulated field's estimated kilograms, which the options are priced over (0 in a
    /// comparison stored before issue 27: it is then not priced until run again).
    #[serde(default)]
    pub kg: f64,
}

impl Comparison {
    /// The option to use unless a manager chose: with `pricing`, the recommendation
    /// ([`crate::team::costs`]: the cheapest that finishes in time, ties to fewer carriers);
    /// without, the fastest. Its index and the reason.
    pub fn recommended(&self, pricing: Option<&Pricing>) -> Option<(usize, String)> {
        if let Some(pricing) = pricing {
            let candidates: Vec<Candidate> =
                self.rows.iter().map(TransportRow::candidate).collect();
            return pricing.recommend(&candidates).map(|r| (r.index, r.reason));
        }
        let fastest = (0..self.rows.len()).min_by(|&a, &b| {
            self.rows[a]
                .block_time_s
                .total_cmp(&self.rows[b].block_time_s)
        })?;
        Some((fastest, "the fastest (no transport costs are set)".into()))
    }

    /// The option that picks the block soonest (the highest crew trays per hour).
    pub fn best(&self) -> Option<&TransportRow> {
        self.rows
            .iter()
            .min_by(|a, b| a.block_time_s.total_cmp(&b.block_time_s))
    }
}

/// What to compare.
#[derive(Clone, Debug, PartialEq)]
pub struct CompareOptions {
    /// Runners from the team's stored split; `None` tries [`RUNNER_COUNTS`] and keeps the best.
    pub runners: Option<usize>,
    /// Robot counts (those larger than the team are left out).
    pub robots: Vec<usize>,
    /// Monte Carlo runs per option.
    pub runs: usize,
    /// First seed.
    pub first_seed: u64,
}

impl CompareOptions {
    /// The options to run for a team of `team` members, runners' candidates first.
    fn transports(&self, team: usize) -> (Vec<usize>, Vec<usize>) {
        let runners: Vec<usize> = match self.runners {
            Some(k) => vec![k],
            None => RUNNER_COUNTS.to_vec(),
        };
        let runners = runners.into_iter().filter(|&k| k > 0 && k < team).collect();
        let robots = self
            .robots
            .iter()
            .copied()
            .filter(|&r| r > 0 && r <= team)
            .collect();
        (runners, robots)
    }

    /// How many Monte Carlo runs the comparison makes for a team of `team` (for progress).
    pub fn total_runs(&self, team: usize) -> usize {
        let (runners, robots) = self.transports(team);
        (1 + runners.len() + robots.len()) * self.runs
    }
}

/// Compares the transport options for `planned`; `progress` is called once per run. The error
/// is one sentence for a person.
pub fn compare(
    planned: &PlannedTeamField,
    options: &CompareOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<Comparison, TeamError> {
    let block = block(planned)?;
    let (crew, _) = crew(planned, &block)?;
    let team = crew.pickers.len();
    let (runner_counts, robot_counts) = options.transports(team);
    let run = |transport: Transport| -> Result<TransportRow, TeamError> {
        let report = monte_carlo_planned(
            &block,
            &crew,
            &transport.setup(),
            options.runs,
            options.first_seed,
            progress,
        )
        .map_err(planned.refused())?;
        let pickers = team - transport.carriers().runners();
        Ok(TransportRow::of(transport, pickers, &report))
    };
    let mut rows = vec![run(Transport::SelfTransport)?];
    let mut best_runners: Option<TransportRow> = None;
    for k in runner_counts {
        let row = run(Transport::Runners(k))?;
        if best_runners
            .as_ref()
            .is_none_or(|best| row.block_time_s < best.block_time_s)
        {
            best_runners = Some(row);
        }
    }
    rows.extend(best_runners);
    for r in robot_counts {
        rows.push(run(Transport::Robots(r))?);
    }
    let mut members = planned.worker_ids.clone();
    members.sort();
    Ok(Comparison {
        field_id: planned.field_id.clone(),
        members,
        rows,
        runners_from_split: options.runners.is_some(),
        runs: options.runs,
        first_seed: options.first_seed,
        fruit: planned.fruit,
        kg: planned.estimated_yield_g as f64 / 1000.0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::team::{FieldMap, Station};

    /// A 5-picker team on a 12-row, 40 m field with one station before the rows.
    fn small_team() -> PlannedTeamField {
        PlannedTeamField {
            plan_id: 1,
            position: 0,
            fields: vec!["F1".into()],
            field_id: "F1".into(),
            fruit: Some(importers::Fruit::Strawberry),
            map: Some(FieldMap {
                rows: 12,
                row_length_m: 40.0,
                row_spacing_m: 1.5,
                stations: vec![Station {
                    across_m: 9.0,
                    along_m: -4.0,
                }],
            }),
            estimated_yield_g: 13 * 40 * 200,
            worker_ids: ["w5", "w1", "w3", "w2", "w4"].map(String::from).to_vec(),
            speeds_g_per_s: vec![1.0, 3.0, 2.0, 2.5, 1.5],
            trays_measured: vec![40, 12, 0, 5, 7],
        }
    }

    #[test]
    fn the_field_maps_onto_a_block_of_aisles_with_its_stations_on_both_headlands() {
        let block = block(&small_team()).unwrap();
        assert_eq!(block.furrows, 13);
        assert_eq!(block.furrow_length_m, 40.0);
        // The station at 9 m across is beside aisle 6 (y = 9 m), i.e. furrow 5 at (5 + ½) · 1.5.
        assert_eq!(block.lower_stations_y_m, vec![8.25]);
        assert_eq!(block.upper_stations_y_m, vec![8.25]);
        assert_eq!(block.station_setback_m, 4.0);
    }

    #[test]
    fn pickers_fill_a_tray_in_its_weight_over_their_speed_and_the_slowest_come_last() {
        let team = small_team();
        let block = block(&team).unwrap();
        let (crew, ids) = crew(&team, &block).unwrap();
        assert_eq!(ids, ["w1", "w2", "w3", "w4", "w5"]);
        assert_eq!(crew.pickers[0].pick_s.mean(), sim::TRAY_G / 3.0);
        // MSA's prior: the modelled fill time, counted as the trays the speed was measured on
        // (w1: 12), at most MOST_PRIOR_TRAYS (w5: 40 → 30); w3's speed was not measured.
        let prior = |i: usize| crew.pickers[i].fill_prior.map(|p| (p.mean_s, p.trays));
        assert_eq!(prior(0), Some((sim::TRAY_G / 3.0, 12)));
        assert_eq!(prior(4), Some((sim::TRAY_G / 1.0, 30)));
        assert_eq!(prior(2), None);
        let sd = crew.pickers[0].fill_prior.map_or(0.0, |p| p.sd_s);
        assert!((sd - FILL_CV * sim::TRAY_G / 3.0).abs() < 1e-9, "{sd}");
        // 200 g per metre of furrow: a 3 g/s picker walks 1.5 cm/s, a tray is 20 m.
        assert_eq!(
            crew.pickers[0].pick_speed_m_per_s,
            Distribution::Constant(0.015)
        );
        let mut zero = team.clone();
        zero.estimated_yield_g = 0;
        assert!(
            super::crew(&zero, &block)
                .unwrap_err()
                .to_string()
                .contains("no estimated yield")
        );
    }

    #[test]
    fn the_comparison_has_self_transport_the_best_runner_count_and_robots_up_to_the_team() {
        // Two runs per option: the test checks the table's shape, not its figures.
        let options = CompareOptions {
            runners: None,
            robots: ROBOT_COUNTS.to_vec(),
            runs: 2,
            first_seed: 1,
        };
        let comparison = compare(&small_team(), &options, &|| {}).unwrap();
        let kinds: Vec<Transport> = comparison.rows.iter().map(|r| r.transport).collect();
        assert_eq!(kinds[0], Transport::SelfTransport);
        assert!(matches!(kinds[1], Transport::Runners(1..=3)));
        assert_eq!(kinds[2..], [Transport::Robots(2), Transport::Robots(4)]);
        if let Transport::Runners(k) = kinds[1] {
            assert_eq!(comparison.rows[1].pickers, 5 - k);
        }
        let best = comparison.best().unwrap();
        assert!(
            comparison
                .rows
                .iter()
                .all(|r| r.block_time_s >= best.block_time_s)
        );
        assert!(comparison.rows.iter().all(|r| r.trays > 0.0));
    }
}
