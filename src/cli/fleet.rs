//! `harvest robots --season`: how many robots to hire for the season
//! ([`crate::team::fleet`]): each fleet size of `--robots` over every day from `--from` to
//! `--to` with a plan or check-ins, priced at the farm's transport costs (or the cost flags).

use std::process::ExitCode;

use serde::Serialize;

use super::robots::{RobotsArgs, clock, invalid, pounds, progress_bar, write};
use crate::db::days;
use crate::db::fleet::{self, Season};
use crate::error::Result;
use crate::format::hours;
use crate::team::costs::TransportCostRule;
use crate::team::fleet::{FleetOptions, FleetReport, MOST_FLEETS, MOST_ROBOTS, MOST_RUNS};

/// Fleet sizes compared unless `--robots` says.
pub const FLEETS: [usize; 8] = [0, 2, 4, 6, 8, 10, 12, 14];

/// The `--json` document.
#[derive(Serialize)]
struct Document<'a> {
    #[serde(flatten)]
    report: &'a FleetReport,
    days_without_teams: usize,
    team_days_left_out: usize,
    team_days_cut: usize,
}

/// The fleet sizes and runs `args` ask for, checked.
pub(crate) fn options(robots: &[usize], runs: Option<usize>, seed: u64) -> Result<FleetOptions> {
    let mut fleets = if robots.is_empty() {
        FLEETS.to_vec()
    } else {
        robots.to_vec()
    };
    fleets.sort_unstable();
    fleets.dedup();
    if fleets.len() > MOST_FLEETS {
        return Err(invalid(format!(
            "--robots: at most {MOST_FLEETS} fleet sizes, not {}",
            fleets.len()
        )));
    }
    if let Some(big) = fleets.iter().find(|&&f| f > MOST_ROBOTS) {
        return Err(invalid(format!(
            "--robots {big}: a fleet is at most {MOST_ROBOTS} robots"
        )));
    }
    let runs = runs.unwrap_or(1);
    if !(1..=MOST_RUNS).contains(&runs) {
        return Err(invalid(format!(
            "--runs must be from 1 to {MOST_RUNS} with --season, not {runs}"
        )));
    }
    Ok(FleetOptions { fleets, runs, seed })
}

/// The costs the flags give for every day, or `None` for the farm's dated ones.
fn flag_costs(args: &RobotsArgs) -> Result<Option<TransportCostRule>> {
    let (per_h, per_day) = match (args.robot_cost_per_h, args.robot_cost_per_day) {
        (Some(h), Some(d)) => (
            pounds("--robot-cost-per-h", h)?,
            pounds("--robot-cost-per-day", d)?,
        ),
        (None, None) if args.runner_wage.is_none() && args.picked_by.is_none() => return Ok(None),
        _ => {
            return Err(invalid(
                "with --season, give both --robot-cost-per-h and --robot-cost-per-day (with \
                 --picked-by if you like) to price every day, or none for the farm's",
            ));
        }
    };
    if args.runner_wage.is_some() {
        return Err(invalid(
            "--runner-wage: a season's fleet sizing has no runners",
        ));
    }
    Ok(Some(TransportCostRule {
        from: days::EARLIEST,
        runner_pence_per_h: None,
        robot_pence_per_h: per_h.round() as i64,
        robot_pence_per_day: per_day.round() as i64,
        picked_by_s: args.picked_by.as_deref().map(clock).transpose()?,
    }))
}

pub(super) async fn run(database_url: &str, args: &RobotsArgs) -> Result<ExitCode> {
    let options = options(&args.robots, args.runs, args.seed)?;
    let costs = flag_costs(args)?;
    let db = super::connect(database_url).await?;
    let from = args.from.unwrap_or(days::EARLIEST);
    let to = args.to.unwrap_or(days::LATEST);
    let Season {
        days,
        days_without_teams,
        team_days_left_out,
        team_days_cut,
    } = fleet::season(&db, from, to, costs).await?;
    db.close().await;
    let bar = progress_bar(crate::team::fleet::simulations(&days, &options) as u64);
    let report = tokio::task::spawn_blocking({
        let bar = bar.clone();
        move || crate::team::fleet::size(&days, &options, &|| bar.inc(1))
    })
    .await
    .map_err(|e| invalid(format!("the fleet sizing stopped: {e}")))?
    .map_err(invalid)?;
    bar.finish_and_clear();
    if let Some(path) = &args.svg {
        write(path, &crate::charts::fleet_svg(&report).map_err(invalid)?)?;
    }
    if args.json {
        super::json_line(&Document {
            report: &report,
            days_without_teams,
            team_days_left_out,
            team_days_cut,
        })?;
        return Ok(ExitCode::SUCCESS);
    }
    outln!(
        "Robots for the season {} to {}: {} days ({} with the farm's actual teams, the rest planned), {} team-days, {:.0} kg; {} run{} per team-day and robot count.",
        report.from,
        report.to,
        report.days,
        report.actual_days,
        report.team_days,
        report.kg,
        report.runs,
        if report.runs == 1 { "" } else { "s" },
    );
    if days_without_teams + team_days_left_out > 0 {
        outln!(
            "Left out: {days_without_teams} days with estimates but neither a plan nor check-ins, {team_days_left_out} team-days without a member or a mapped field."
        );
    }
    if team_days_cut > 0 {
        outln!(
            "{team_days_cut} team-days had more members than their largest field holds (two a furrow): a crew spread along their speeds was simulated there, the others work the team's other fields."
        );
    }
    outln!("{} simulations.", report.simulations);
    outln!();
    outln!(
        "{:>6} {:>9} {:>12} {:>11} {:>8} {:>9} {:>11}",
        "robots",
        "team h",
        "labour £",
        "robots £",
        "£ per kg",
        "late days",
        "mean finish"
    );
    for (i, row) in report.rows.iter().enumerate() {
        outln!(
            "{:>6} {:>9.1} {:>12.2} {:>11.2} {:>8.4} {:>9} {:>11}{}",
            row.robots,
            row.team_hours,
            row.labour_pence / 100.0,
            row.robot_pence / 100.0,
            row.per_kg_pence / 100.0,
            row.late_days.len(),
            hours(row.mean_finish_s),
            if i == report.recommended {
                "  ← recommended"
            } else {
                ""
            }
        );
    }
    let chosen = &report.rows[report.recommended];
    outln!();
    outln!(
        "Recommended: {} robot{}, {}.",
        chosen.robots,
        if chosen.robots == 1 { "" } else { "s" },
        report.reason
    );
    Ok(ExitCode::SUCCESS)
}
