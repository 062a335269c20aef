//! `harvest robots`: crop-transport robots, human runners and self-transport compared on a
//! block with the picker–robot model of crate `sim` (`sim::robots`; Seyyedhasani 2020, Peng
//! 2021). One row per policy × carriers × fill ratio, each the mean of Monte Carlo runs that
//! all see the same harvests (the same seeds).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use sim::robots::{
    Block, Carriers, CrewDistributions, Distribution, MsaSettings, PENG_2021_PICKERS, PlannedCrew,
    Policy, RobotsReport, RunSetup, Solver, monte_carlo, monte_carlo_planned, peng_2021_crew,
};

use crate::charts::{self, TransportLine};
use crate::error::{Error, Result};
use crate::pay::Pence;
use crate::team::costs::{Candidate, PickerPay, Pricing, TransportCosts};
use crate::team::transport::ROBOT_SPEED_M_PER_S;

/// A scheduling policy as `--policy` names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PolicyName {
    /// Every picker carries their own trays (no robots, no runners).
    Manual,
    /// Reactive: a request when the tray is full, scheduled by SRPT-CONVERT.
    Reactive,
    /// Predictive, scheduled by SRPT-CONVERT.
    Srpt,
    /// Predictive, scheduled by branch and bound.
    Bab,
    /// The multiple-scenario approach with request rejection.
    Msa,
}

impl std::fmt::Display for PolicyName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let value = self.to_possible_value().expect("every policy has a name");
        f.write_str(value.get_name())
    }
}

/// Options of `robots`.
#[derive(Debug, Args)]
pub struct RobotsArgs {
    /// Built-in scenario: peng-2021 (Peng 2021's 100-furrow block and 25-picker crew).
    #[arg(long, value_name = "NAME")]
    pub scenario: Option<String>,
    /// The team planned for this date (the published plan, else the latest draft), on its
    /// largest field: pickers' fill times from their modelled speeds and the tray weight.
    #[arg(long, value_name = "D", requires = "team")]
    pub plan_date: Option<NaiveDate>,
    /// The team leader whose planned team to compare (with --plan-date).
    #[arg(long, value_name = "LEADER", requires = "plan_date")]
    pub team: Option<String>,
    /// Policies, repeatable or comma-separated.
    #[arg(long, value_enum, ignore_case = true, value_delimiter = ',',
          default_values_t = [PolicyName::Manual, PolicyName::Srpt])]
    pub policy: Vec<PolicyName>,
    /// Robot counts to try [default: 4,5,6,8,10,12,14]; with --season, the fleet sizes
    /// (0 is no robot: everyone carries their own trays) [default: 0,2,4,6,8,10,12,14].
    #[arg(long, value_delimiter = ',')]
    pub robots: Vec<usize>,
    /// Runner counts to try, taken from the crew instead of robots (0 = none).
    #[arg(long, value_delimiter = ',', default_values_t = [0usize])]
    pub runners: Vec<usize>,
    /// Fill ratios at which a request enters (srpt, bab, msa; reactive is 1).
    #[arg(long, value_delimiter = ',', default_values_t = [0.8, 0.9, 0.95, 1.0])]
    pub fr: Vec<f64>,
    /// Robot speed on the headland and in the furrows, m/s.
    #[arg(long, value_name = "M_PER_S", default_value_t = ROBOT_SPEED_M_PER_S,
          conflicts_with_all = ["headland_speed", "furrow_speed"])]
    pub robot_speed: f64,
    /// Robot speed on the headland, m/s (with --furrow-speed; Peng Ch. 3: 0.4).
    #[arg(long, value_name = "M_PER_S", requires = "furrow_speed")]
    pub headland_speed: Option<f64>,
    /// Robot speed inside a furrow, m/s (with --headland-speed; Peng Ch. 3: 1.2).
    #[arg(long, value_name = "M_PER_S", requires = "headland_speed")]
    pub furrow_speed: Option<f64>,
    /// Crew size (pickers before any are taken as runners).
    #[arg(long, value_name = "N")]
    pub pickers: Option<usize>,
    /// A file replacing the crew's distributions, one per line:
    /// `NAME,constant,V`, `NAME,normal,MEAN,SD[,MIN,MAX]` or `NAME,histogram,LOW,HIGH,W1,W2,…`
    /// (equal-width bins), NAME one of pick_s, pick_speed_m_per_s, walk_speed_m_per_s,
    /// queue_s; `#` starts a comment.
    #[arg(long, value_name = "FILE")]
    pub distributions: Option<PathBuf>,
    /// MSA: p_e, a tray's prediction bias is U(±p_e · mean fill time).
    #[arg(long, value_name = "P", default_value_t = MsaSettings::PAPER.bias_fraction)]
    pub pe: f64,
    /// MSA: σ_e, the fill-time prediction's standard deviation, s.
    #[arg(long, value_name = "S", default_value_t = MsaSettings::PAPER.sigma_s)]
    pub sigma_e: f64,
    /// MSA: location noise l of the predicted full-tray point, U(±l), m.
    #[arg(long, value_name = "M", default_value_t = MsaSettings::PAPER.location_noise_m)]
    pub location_noise: f64,
    /// MSA: scenarios per decision.
    #[arg(long, value_name = "M", default_value_t = MsaSettings::PAPER.scenarios)]
    pub scenarios: usize,
    /// Monte Carlo runs per row [default: 100]; with --season, per team-day and robot count
    /// [default: 1].
    #[arg(long, value_name = "N")]
    pub runs: Option<usize>,
    /// First seed; run i of every row uses seed S + i (the same harvests for every row).
    #[arg(long, default_value_t = 1, value_name = "S")]
    pub seed: u64,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    /// Draw mean non-productive time against robots, one line per fill ratio, all-manual as
    /// a level line (Peng Fig. 14), as SVG; with --season, the cost per kg and the late days
    /// against the fleet size.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Size a robot fleet for the season instead: every day from --from to --to with a plan
    /// or check-ins, simulated with each fleet size of --robots shared between the day's
    /// teams, priced at the farm's transport costs (or the cost flags).
    #[arg(long, conflicts_with_all = ["scenario", "plan_date", "team", "policy", "runners", "fr"])]
    pub season: bool,
    /// With --season: the first day [default: the first with yield estimates].
    #[arg(long, value_name = "D", requires = "season")]
    pub from: Option<NaiveDate>,
    /// With --season: the last day [default: the last with yield estimates].
    #[arg(long, value_name = "D", requires = "season")]
    pub to: Option<NaiveDate>,
    /// A planned team only: a robot's cost an hour in use, in pounds [default: the transport
    /// costs in force on the date, set on Settings]. A planned team's rows are priced when
    /// the farm set transport costs or both robot costs are given here, and the cheapest
    /// that finishes in time is recommended.
    #[arg(long, value_name = "POUNDS")]
    pub robot_cost_per_h: Option<f64>,
    /// A robot's cost a day hired, in pounds [default: the farm's].
    #[arg(long, value_name = "POUNDS")]
    pub robot_cost_per_day: Option<f64>,
    /// A runner's wage an hour, in pounds [default: the farm's, else the minimum wage in force
    /// on the day].
    #[arg(long, value_name = "POUNDS")]
    pub runner_wage: Option<f64>,
    /// When the fruit must be picked by, `HH:MM` [default: the field's, else the farm's].
    #[arg(long, value_name = "HH:MM")]
    pub picked_by: Option<String>,
}

/// One row of the `--json` document.
#[derive(Debug, Serialize)]
struct Row {
    policy: &'static str,
    robots: usize,
    runners: usize,
    pickers: usize,
    fr: Option<f64>,
    runs: usize,
    mean_nonproductive_s: f64,
    ci95: [f64; 2],
    mean_wait_s: f64,
    efficiency: f64,
    efficiency_pooled: f64,
    trays: f64,
    trays_per_hour: f64,
    block_time_s: f64,
    rejected_pct: f64,
    relative_precision: f64,
    /// Branch and bound only: the share of its decisions searched to the end (proven
    /// optimal); the rest stopped at the node limit with the best schedule found.
    #[serde(skip_serializing_if = "Option::is_none")]
    proven_optimal_pct: Option<f64>,
    /// Priced rows only (`--robot-cost-per-h`): the pickers' and runners' pay, the robots'
    /// cost, their sum per kg (pounds) and whether the mean finish is by `--picked-by`.
    #[serde(skip_serializing_if = "Option::is_none")]
    labour_cost: Option<Pence>,
    #[serde(skip_serializing_if = "Option::is_none")]
    robot_cost: Option<Pence>,
    #[serde(skip_serializing_if = "Option::is_none")]
    cost_per_kg: Option<Pence>,
    #[serde(skip_serializing_if = "Option::is_none")]
    finishes_by_deadline: Option<bool>,
    #[serde(skip)]
    block_time_ci95_s: [f64; 2],
}

#[derive(Serialize)]
struct Document<'a> {
    results: &'a [Row],
    #[serde(skip_serializing_if = "Option::is_none")]
    recommended: Option<Recommended>,
}

/// The recommended row of a priced comparison.
#[derive(Debug, Serialize)]
struct Recommended {
    policy: &'static str,
    fr: Option<f64>,
    robots: usize,
    runners: usize,
    reason: String,
}

/// Whose harvest is run: the scenario's crew of equals (and its size), or a planned team's
/// pickers, each with their own fill time (`crate::team::transport`).
enum Crew {
    Equal(CrewDistributions, usize),
    Planned(PlannedCrew),
}

/// The block and crew of a planned team on its largest field, with a line saying which.
async fn planned_team(
    database_url: &str,
    date: NaiveDate,
    team: &str,
    args: &RobotsArgs,
) -> Result<(Block, Crew, String, Option<Pricing>)> {
    if args.pickers.is_some() {
        return Err(invalid(
            "--pickers is the scenario's crew size; a planned team has its own members",
        ));
    }
    let db = super::connect(database_url).await?;
    let planned = crate::db::plans::planned_team_field(&db, date, team).await?;
    let (status, planned) = planned.ok_or_else(|| {
        invalid(format!(
            "no plan for {date} has a team led by {team:?}: run `harvest plan --date {date}` first"
        ))
    })?;
    let rates = crate::db::settings::pay_rates_on(&db, date).await?;
    let start_s = crate::db::settings::picking_start_s(&db).await?;
    let kg = planned.estimated_yield_g as f64 / 1000.0;
    let stored_pricing =
        crate::db::transport_costs::pricing(&db, date, &planned.field_id, planned.fruit, kg)
            .await?;
    db.close().await;
    let block = crate::team::transport::block(&planned).map_err(invalid)?;
    let (mut crew, _) = crate::team::transport::crew(&planned, &block).map_err(invalid)?;
    if let Some(path) = &args.distributions {
        for picker in &mut crew.pickers {
            read_distributions(path, picker)?;
        }
    }
    let title = format!(
        "plan #{} ({status}) for {date}: {team}'s team on field {} ({} furrows of {} m)",
        planned.plan_id, planned.field_id, block.furrows, block.furrow_length_m
    );
    let pricing = price_with_flags(stored_pricing, &planned, &rates, start_s, args)?;
    Ok((block, Crew::Planned(crew), title, pricing))
}

/// The farm's pricing of the day (`stored`, when it set transport costs), with what the
/// flags override; `None` when neither the farm nor the flags give both robot costs.
fn price_with_flags(
    stored: Option<Pricing>,
    planned: &crate::team::PlannedTeamField,
    rates: &crate::planning::PayRates,
    start_s: u32,
    args: &RobotsArgs,
) -> Result<Option<Pricing>> {
    let minimum = rates.minimum_wage_per_h * 100.0;
    let mut pricing = match (stored, args.robot_cost_per_h, args.robot_cost_per_day) {
        (Some(stored), _, _) => stored,
        (None, Some(_), Some(_)) => {
            let kg = planned.estimated_yield_g as f64 / 1000.0;
            let rate = planned.fruit.map_or(0.0, |f| rates.rate_per_kg(f));
            Pricing {
                costs: TransportCosts {
                    runner_pence_per_h: minimum,
                    robot_pence_per_h: 0.0,
                    robot_pence_per_day: 0.0,
                    picked_by_s: None,
                },
                pay: PickerPay {
                    minimum_pence_per_h: minimum,
                    piece_pence: kg * rate * 100.0,
                },
                start_s,
                kg,
            }
        }
        (None, None, None) if args.runner_wage.is_none() && args.picked_by.is_none() => {
            return Ok(None);
        }
        (None, _, _) => {
            return Err(invalid(
                "no transport costs are set for the date: give both --robot-cost-per-h and \
                 --robot-cost-per-day, or set them on the Settings page",
            ));
        }
    };
    if let Some(per_h) = args.robot_cost_per_h {
        pricing.costs.robot_pence_per_h = pounds("--robot-cost-per-h", per_h)?;
    }
    if let Some(per_day) = args.robot_cost_per_day {
        pricing.costs.robot_pence_per_day = pounds("--robot-cost-per-day", per_day)?;
    }
    if let Some(wage) = args.runner_wage {
        pricing.costs.runner_pence_per_h = pounds("--runner-wage", wage)?;
    }
    if let Some(by) = &args.picked_by {
        pricing.costs.picked_by_s = Some(clock(by)?);
    }
    Ok(Some(pricing))
}

/// A cost flag's pounds as pence, from £0 to £10,000.
pub(super) fn pounds(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && (0.0..=10_000.0).contains(&value) {
        Ok(value * 100.0)
    } else {
        Err(invalid(format!(
            "{name} must be from £0 to £10,000, not {value}"
        )))
    }
}

/// Monte Carlo runs per row of a comparison unless `--runs` says.
const RUNS: usize = 100;

/// Runs the comparison and prints and draws what was asked for.
pub(super) async fn run(database_url: &str, args: &RobotsArgs) -> Result<ExitCode> {
    let priced = args.robot_cost_per_h.is_some()
        || args.robot_cost_per_day.is_some()
        || args.runner_wage.is_some()
        || args.picked_by.is_some();
    if priced && args.scenario.is_some() {
        return Err(invalid(
            "the cost flags price a planned team (--plan-date D --team L) or a season (--season), not a scenario",
        ));
    }
    let (block, crew, title, pricing) = match (
        args.scenario.as_deref(),
        args.plan_date,
        args.team.as_deref(),
    ) {
        (Some("peng-2021"), None, None) => {
            let mut crew = peng_2021_crew();
            if let Some(path) = &args.distributions {
                read_distributions(path, &mut crew)?;
            }
            let pickers = args.pickers.unwrap_or(PENG_2021_PICKERS);
            (
                Block::peng_2021(),
                Crew::Equal(crew, pickers),
                "peng-2021".to_owned(),
                None,
            )
        }
        (Some(other), None, None) => {
            return Err(invalid(format!("unknown scenario {other:?}: peng-2021")));
        }
        (None, Some(date), Some(team)) => planned_team(database_url, date, team, args).await?,
        _ => {
            return Err(invalid(
                "say what to compare: --scenario peng-2021, or --plan-date D --team LEADER",
            ));
        }
    };
    let pickers = match &crew {
        Crew::Equal(distributions, pickers) => {
            distributions.validate().map_err(invalid)?;
            *pickers
        }
        Crew::Planned(planned) => {
            planned.validate().map_err(invalid)?;
            planned.pickers.len()
        }
    };
    if pickers == 0 {
        return Err(invalid("--pickers must be at least 1"));
    }
    let runs = args.runs.unwrap_or(RUNS);
    if !(1..=sim::robots::MOST_RUNS).contains(&runs) {
        return Err(invalid(format!(
            "--runs must be from 1 to {}, not {runs}",
            sim::robots::MOST_RUNS,
        )));
    }
    let setups = setups(args, pickers)?;
    let bar = progress_bar((setups.len() * runs) as u64);
    let mut reports = Vec::with_capacity(setups.len());
    for setup in &setups {
        let step = || bar.inc(1);
        let report = match &crew {
            Crew::Equal(distributions, n) => {
                monte_carlo(&block, distributions, *n, setup, runs, args.seed, &step)
            }
            Crew::Planned(planned) => {
                monte_carlo_planned(&block, planned, setup, runs, args.seed, &step)
            }
        }
        .map_err(invalid)?;
        reports.push(report);
    }
    bar.finish_and_clear();
    let mut rows: Vec<Row> = reports.iter().map(|r| row(r, pickers)).collect();
    let recommended = pricing.as_ref().and_then(|p| price(&mut rows, p));
    if let Some(path) = &args.svg {
        write(path, &chart(&rows, args)?)?;
    }
    if args.json {
        super::json_line(&Document {
            results: &rows,
            recommended,
        })?;
    } else {
        print_text(&rows, args, pickers, &title);
        print_costs(&rows, recommended.as_ref());
    }
    Ok(ExitCode::SUCCESS)
}

/// Reads `HH:MM` as seconds after midnight.
pub(super) fn clock(text: &str) -> Result<u32> {
    let bad = || {
        invalid(format!(
            "--picked-by {text:?}: write hours:minutes, e.g. 11:30"
        ))
    };
    let (h, m) = text.trim().split_once(':').ok_or_else(bad)?;
    let (h, m): (u32, u32) = (h.parse().map_err(|_| bad())?, m.parse().map_err(|_| bad())?);
    if h < 24 && m < 60 && text.trim().len() <= 5 {
        Ok(h * 3600 + m * 60)
    } else {
        Err(bad())
    }
}

/// The priced rows' costs, and the recommendation, under the table.
fn print_costs(rows: &[Row], recommended: Option<&Recommended>) {
    let Some(recommended) = recommended else {
        return;
    };
    outln!();
    outln!(
        "{:<9} {:>5} {:>6} {:>5} {:>10} {:>10} {:>8} {:>8}",
        "policy",
        "FR",
        "robots",
        "run",
        "labour £",
        "robots £",
        "£/kg",
        "in time"
    );
    for r in rows {
        outln!(
            "{:<9} {:>5} {:>6} {:>5} {:>10} {:>10} {:>8} {:>8}",
            r.policy,
            r.fr_text(),
            r.robots,
            r.runners,
            r.labour_cost.map(|p| p.to_string()).unwrap_or_default(),
            r.robot_cost.map(|p| p.to_string()).unwrap_or_default(),
            r.cost_per_kg.map(|p| p.to_string()).unwrap_or_default(),
            match r.finishes_by_deadline {
                Some(true) => "yes",
                Some(false) => "no",
                None => "-",
            }
        );
    }
    outln!(
        "Recommended: {} with {} robots and {} runners{} — {}.",
        recommended.policy,
        recommended.robots,
        recommended.runners,
        recommended
            .fr
            .map_or(String::new(), |f| format!(" at FR {f}")),
        recommended.reason
    );
}

pub(super) fn invalid(message: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("robots: {message}"))
}

/// Every setup asked for: all-manual once; each other policy at each fill ratio (reactive at
/// 1) with each robot count and each non-zero runner count.
fn setups(args: &RobotsArgs, pickers: usize) -> Result<Vec<RunSetup>> {
    let (headland, furrow) = match (args.headland_speed, args.furrow_speed) {
        (Some(h), Some(f)) => (h, f),
        _ => (args.robot_speed, args.robot_speed),
    };
    let robots = if args.robots.is_empty() {
        vec![4, 5, 6, 8, 10, 12, 14]
    } else {
        args.robots.clone()
    };
    if robots.contains(&0) {
        return Err(invalid(
            "--robots 0: a harvest without robots is --policy manual (it is in the table by default), or --runners K",
        ));
    }
    let mut carriers: Vec<Carriers> = robots
        .iter()
        .map(|&count| Carriers::Robots {
            count,
            headland_speed_m_per_s: headland,
            furrow_speed_m_per_s: furrow,
        })
        .collect();
    carriers.extend(
        args.runners
            .iter()
            .filter(|&&n| n > 0)
            .map(|&count| Carriers::Runners { count }),
    );
    let mut out = Vec::new();
    for &name in &args.policy {
        let predictive = |solver| {
            args.fr
                .iter()
                .map(|&fill_ratio| Policy::Predictive { fill_ratio, solver })
                .collect()
        };
        let policies: Vec<Policy> = match name {
            PolicyName::Manual => vec![Policy::Manual],
            PolicyName::Reactive => vec![Policy::REACTIVE],
            PolicyName::Srpt => predictive(Solver::SrptConvert),
            PolicyName::Bab => predictive(Solver::BranchAndBound),
            PolicyName::Msa => args
                .fr
                .iter()
                .map(|&fill_ratio| {
                    Policy::Msa(MsaSettings {
                        fill_ratio,
                        scenarios: args.scenarios,
                        bias_fraction: args.pe,
                        sigma_s: args.sigma_e,
                        location_noise_m: args.location_noise,
                        ..MsaSettings::PAPER
                    })
                })
                .collect(),
        };
        for policy in policies {
            if policy == Policy::Manual {
                out.push(RunSetup::new(policy, Carriers::None));
                continue;
            }
            if carriers.is_empty() {
                return Err(invalid(format!(
                    "policy {name} needs robots or runners (--robots N or --runners K)"
                )));
            }
            for &c in &carriers {
                out.push(RunSetup::new(policy, c));
            }
        }
    }
    for setup in &out {
        setup.validate(pickers).map_err(invalid)?;
    }
    Ok(out)
}

fn row(report: &RobotsReport, crew: usize) -> Row {
    let setup = report.setup;
    Row {
        policy: setup.policy.name(),
        robots: setup.carriers.robots(),
        runners: setup.carriers.runners(),
        pickers: crew - setup.carriers.runners(),
        fr: setup.policy.fill_ratio(),
        runs: report.runs,
        mean_nonproductive_s: report.nonproductive_s.mean,
        ci95: report.nonproductive_s.ci95,
        mean_wait_s: report.wait_s.mean,
        efficiency: report.efficiency.mean,
        efficiency_pooled: report.efficiency_pooled.mean,
        trays: report.trays.mean,
        trays_per_hour: report.trays_per_hour.mean,
        block_time_s: report.block_time_s.mean,
        rejected_pct: report.rejected_pct.mean,
        relative_precision: report.relative_precision,
        proven_optimal_pct: report.proven_optimal_pct(),
        labour_cost: None,
        robot_cost: None,
        cost_per_kg: None,
        finishes_by_deadline: None,
        block_time_ci95_s: report.block_time_s.ci95,
    }
}

impl Row {
    /// The fill ratio as the text tables write it: `0.8`, or `-` for none.
    fn fr_text(&self) -> String {
        self.fr.map_or("-".into(), |f| format!("{f}"))
    }

    fn candidate(&self) -> Candidate {
        Candidate {
            pickers: self.pickers,
            runners: self.runners,
            robots: self.robots,
            block_time_s: self.block_time_s,
            block_time_ci95_s: self.block_time_ci95_s,
        }
    }
}

/// Prices every row and says which to recommend (`crate::team::costs`).
fn price(rows: &mut [Row], pricing: &Pricing) -> Option<Recommended> {
    let pence = |p: f64| Pence(p.round() as i64);
    for row in rows.iter_mut() {
        let c = pricing.cost(&row.candidate());
        row.labour_cost = Some(pence(c.labour_pence));
        row.robot_cost = Some(pence(c.robot_pence));
        row.cost_per_kg = Some(pence(c.per_kg_pence));
        row.finishes_by_deadline = c.finishes_by_deadline;
    }
    let candidates: Vec<Candidate> = rows.iter().map(Row::candidate).collect();
    let chosen = pricing.recommend(&candidates)?;
    let row = &rows[chosen.index];
    Some(Recommended {
        policy: row.policy,
        fr: row.fr,
        robots: row.robots,
        runners: row.runners,
        reason: chosen.reason,
    })
}

/// Reads a `--distributions` file into `crew`, naming the file and line of any problem.
fn read_distributions(path: &Path, crew: &mut CrewDistributions) -> Result<()> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let at = |m: String| invalid(format!("{}, line {}: {m}", path.display(), i + 1));
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let numbers: Vec<f64> = fields
            .iter()
            .skip(2)
            .map(|f| {
                f.parse::<f64>()
                    .map_err(|_| at(format!("{f:?} is not a number")))
            })
            .collect::<Result<_>>()?;
        let kind = fields.get(1).copied().unwrap_or("");
        let distribution = match (kind, numbers.as_slice()) {
            ("constant", [v]) => Distribution::Constant(*v),
            ("normal", [mean, sd]) => Distribution::Normal {
                mean: *mean,
                sd: *sd,
                min: f64::MIN_POSITIVE,
                max: f64::MAX,
            },
            ("normal", [mean, sd, min, max]) => Distribution::Normal {
                mean: *mean,
                sd: *sd,
                min: *min,
                max: *max,
            },
            ("histogram", [low, high, weights @ ..]) if !weights.is_empty() => {
                Distribution::Histogram {
                    low: *low,
                    high: *high,
                    weights: weights.to_vec(),
                }
            }
            _ => {
                return Err(at(format!(
                    "expected NAME,constant,V or NAME,normal,MEAN,SD[,MIN,MAX] or \
                     NAME,histogram,LOW,HIGH,W1,…; got {line:?}"
                )));
            }
        };
        distribution
            .validate(fields[0])
            .map_err(|e| at(e.to_string()))?;
        let slot = crew.by_name_mut(fields[0]).ok_or_else(|| {
            at(format!(
                "unknown parameter {:?}: pick_s, pick_speed_m_per_s, walk_speed_m_per_s or queue_s",
                fields[0]
            ))
        })?;
        *slot = distribution;
    }
    Ok(())
}

pub(super) fn progress_bar(len: u64) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(len), target);
    if let Ok(style) = ProgressStyle::with_template("harvesting [{bar:40}] {pos}/{len} runs {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// Peng's Fig. 14 from the robot rows of the deterministic policies (and MSA), one line per
/// policy and fill ratio, all-manual as the level line.
fn chart(rows: &[Row], args: &RobotsArgs) -> Result<String> {
    let mut lines: Vec<TransportLine> = Vec::new();
    for r in rows.iter().filter(|r| r.robots > 0) {
        let label = match r.fr {
            Some(fr) if r.policy == "reactive" => format!("reactive (FR = {fr})"),
            Some(fr) => format!("{} FR = {fr}", r.policy),
            None => r.policy.to_string(),
        };
        let line = match lines.iter_mut().find(|l| l.label == label) {
            Some(line) => line,
            None => {
                lines.push(TransportLine {
                    label,
                    points: Vec::new(),
                });
                lines.last_mut().expect("just pushed")
            }
        };
        line.points.push((r.robots, r.mean_nonproductive_s, r.ci95));
    }
    let manual = rows
        .iter()
        .find(|r| r.policy == "manual")
        .map(|r| r.mean_nonproductive_s);
    let speed = match (args.headland_speed, args.furrow_speed) {
        (Some(h), Some(f)) => format!("{h} m/s headland, {f} m/s furrows"),
        _ => format!("{} m/s", args.robot_speed),
    };
    charts::transport_svg(
        &lines,
        manual,
        &format!("Non-productive time per tray by robots ({speed})"),
    )
    .map_err(invalid)
}

pub(super) fn write(path: &Path, svg: &str) -> Result<()> {
    std::fs::write(path, svg).map_err(|e| Error::io(path, e))
}

fn print_text(rows: &[Row], args: &RobotsArgs, pickers: usize, title: &str) {
    outln!(
        "{title}: {pickers} pickers, {} runs per row (seeds {}…), 95 % intervals of the mean",
        args.runs.unwrap_or(RUNS),
        args.seed
    );
    outln!();
    outln!(
        "{:<9} {:>5} {:>6} {:>5} {:>9} {:>15} {:>7} {:>6} {:>6} {:>6} {:>8} {:>8} {:>6} {:>6}",
        "policy",
        "FR",
        "robots",
        "run",
        "nonprod s",
        "95 % interval",
        "wait s",
        "E_ff",
        "E pool",
        "trays",
        "trays/h",
        "block h",
        "rej %",
        "prec"
    );
    for r in rows {
        outln!(
            "{:<9} {:>5} {:>6} {:>5} {:>9.1} {:>15} {:>7.1} {:>6.3} {:>6.3} {:>6.0} {:>8.1} {:>8.2} {:>6.1} {:>5.1}%",
            r.policy,
            r.fr_text(),
            r.robots,
            r.runners,
            r.mean_nonproductive_s,
            format!("{:.1}–{:.1}", r.ci95[0], r.ci95[1]),
            r.mean_wait_s,
            r.efficiency,
            r.efficiency_pooled,
            r.trays,
            r.trays_per_hour,
            r.block_time_s / 3600.0,
            r.rejected_pct,
            100.0 * r.relative_precision
        );
    }
    for r in rows {
        if let Some(pct) = r.proven_optimal_pct {
            outln!(
                "branch and bound at FR {} with {} robots: {pct:.1} % of its decisions proven optimal (the rest stopped at the node limit with the best schedule found)",
                r.fr_text(),
                r.robots
            );
        }
    }
}
