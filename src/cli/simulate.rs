//! `harvest simulate`: sweeps the runner share of a team in its field with the in-field
//! simulator (crate `sim`) and recommends the split.
//!
//! A planned team (`--plan-date D --team LEADER`) is simulated on its largest field of the
//! day, from the field map's geometry, the day's estimated yield and the members' modelled
//! speeds stored with the plan.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use sim::{
    PickerMechanism, Recommendation, RunRecord, RunnerMechanism, RunnerMode, Scenario, Simulator,
    Strategy, SweepPoint, SweepReport, default_runner_counts, runner_counts_for_shares,
    share_range, sweep_past_edges, sweep_with_progress,
};

use crate::charts;
use crate::error::{Error, Result};
use crate::team::PlannedTeamField;

/// Options of `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Built-in scenario: small-field (the paper's 7-worker research field) or large-field
    /// (its 102-worker commercial field).
    #[arg(long, value_name = "NAME")]
    pub scenario: Option<String>,
    /// Simulate the team planned for this date (by `harvest plan`; the published plan, else
    /// the latest draft), on its largest field.
    #[arg(long, value_name = "D")]
    pub plan_date: Option<NaiveDate>,
    /// The team leader whose planned team to simulate (with --plan-date).
    #[arg(long, value_name = "LEADER")]
    pub team: Option<String>,
    /// Runner shares to try, FROM:TO:STEP (e.g. 0.1:0.75:0.05), swept as given. Default: every
    /// integer split for teams up to 15, every count from 1 to 75 % of the team up to 40,
    /// otherwise 10 % to 75 % in 5 % steps; and when the best is at either end, further
    /// counts beyond it until the time rises.
    #[arg(long, value_name = "FROM:TO:STEP")]
    pub runner_shares: Option<String>,
    /// Picking task allocation: rr, osi or ssi.
    #[arg(long, default_value = "ssi", value_name = "rr|osi|ssi")]
    pub picker: String,
    /// When runners are scheduled: w (whilst scheduling picking), p (after) or e (during
    /// execution).
    #[arg(long, default_value = "w", value_name = "w|p|e")]
    pub runner_mode: String,
    /// Transport task allocation: rr or osi (ssi is osi in modes W and E, and undefined in P).
    #[arg(long, default_value = "osi", value_name = "rr|osi")]
    pub runner: String,
    /// Compare the paper's nine combinations (RR/OSI/SSI × W/P/E) with the --runner mechanism,
    /// instead of the one strategy given.
    #[arg(long)]
    pub all_strategies: bool,
    /// Number of seeds (patch layouts and start positions) per split.
    #[arg(long, default_value_t = 20, value_name = "N")]
    pub seeds: u64,
    /// First seed; the seeds are S, S+1, …, S+N−1.
    #[arg(long, default_value_t = 1, value_name = "S")]
    pub seed: u64,
    /// Mean weight of one fruit in grams, for a planned team (default by fruit: strawberry
    /// 15, raspberry 4, blackberry 6, cherry 8).
    #[arg(long, value_name = "G")]
    pub fruit_weight_g: Option<f64>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
    /// Draw the field at the start of the day with the recommended split (SVG).
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Draw execution time against runner share with its 95 % band (SVG).
    #[arg(long, value_name = "FILE")]
    pub sweep_svg: Option<PathBuf>,
    /// With --plan-date: store the recommendation, its chart and the team's field plan with
    /// the plan, as the web's "Simulate runner split" does (a draft's members get their roles).
    #[arg(long)]
    pub store: bool,
}

/// The scenario of a planned team on its largest field of the day.
async fn planned_team(
    database_url: &str,
    date: NaiveDate,
    team: &str,
    args: &SimulateArgs,
) -> Result<(Scenario, PlannedTeamField)> {
    let db = super::connect(database_url).await?;
    let planned = crate::db::plans::planned_team_field(&db, date, team).await?;
    db.close().await;
    let (status, planned) = planned.ok_or_else(|| {
        invalid(format!(
            "no plan for {date} has a team led by {team:?}: run `harvest plan --date {date}` first"
        ))
    })?;
    if !args.json {
        outln!(
            "Plan #{} ({}) for {date}: {team}'s {} workers on field {} ({} kg estimated; the team picks {})",
            planned.plan_id,
            status,
            planned.speeds_g_per_s.len(),
            planned.field_id,
            planned.estimated_yield_g / 1000,
            planned.fields.join(", ")
        );
    }
    let scenario = crate::team::split::scenario(&planned, args.fruit_weight_g).map_err(invalid)?;
    Ok((scenario, planned))
}

/// The `--json` document.
#[derive(Serialize)]
struct Report<'a> {
    runs: &'a [RunRecord],
    recommendation: &'a Recommendation,
    field_plan: FieldPlanMeasures,
}

/// How followable the recommendation's field plan (first seed) is, per picker, fastest first.
#[derive(Serialize)]
struct FieldPlanMeasures {
    /// The seed of the plan.
    seed: u64,
    /// Times each picker walks back into an aisle already worked in and left.
    aisle_reentries: Vec<u32>,
    /// Lines on each picker's sheet: the start and each move to another aisle.
    stints: Vec<usize>,
}

impl FieldPlanMeasures {
    fn of(plan: &crate::team::field_plan::FieldPlan) -> Self {
        Self {
            seed: plan.seed,
            aisle_reentries: plan
                .pickers
                .iter()
                .map(|p| p.aisle_reentries().unwrap_or(0))
                .collect(),
            stints: plan.pickers.iter().map(|p| p.stints().len()).collect(),
        }
    }

    fn line(&self) -> String {
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let max = |v: &[f64]| v.iter().copied().fold(0.0, f64::max);
        let reentries: Vec<f64> = self.aisle_reentries.iter().map(|&n| f64::from(n)).collect();
        let stints: Vec<f64> = self.stints.iter().map(|&n| n as f64).collect();
        format!(
            "Field plan at the recommendation (seed {}): per picker {:.1} aisle re-entries \
             (most {:.0}) and {:.1} lines on the sheet (most {:.0}).",
            self.seed,
            mean(&reentries),
            max(&reentries),
            mean(&stints),
            max(&stints)
        )
    }
}

/// Runs the sweep and prints and draws what was asked for.
pub(super) async fn run(database_url: &str, args: &SimulateArgs) -> Result<ExitCode> {
    let (scenario, planned) = match (
        args.scenario.as_deref(),
        args.plan_date,
        args.team.as_deref(),
    ) {
        (Some("small-field"), None, None) => (Scenario::small_field(), None),
        (Some("large-field"), None, None) => (Scenario::large_field(), None),
        (Some(other), None, None) => {
            return Err(invalid(format!(
                "unknown scenario {other:?}: small-field or large-field"
            )));
        }
        (None, Some(date), Some(team)) => {
            let (scenario, planned) = planned_team(database_url, date, team, args).await?;
            (scenario, Some(planned))
        }
        _ => {
            return Err(invalid(
                "say what to simulate: --scenario small-field|large-field, or --plan-date D --team LEADER",
            ));
        }
    };
    if args.store && planned.is_none() {
        return Err(invalid(
            "--store keeps a planned team's split: give --plan-date D --team LEADER",
        ));
    }
    let strategies = strategies(args)?;
    if args.seeds == 0 {
        return Err(invalid("--seeds must be at least 1"));
    }
    let seeds: Vec<u64> = (0..args.seeds).map(|i| args.seed.wrapping_add(i)).collect();
    let sim = Simulator::new(scenario).map_err(invalid)?;
    let bar = progress_bar();
    // The shares asked for are swept as given; the default counts go past an edge.
    let report = match &args.runner_shares {
        Some(text) => {
            let counts = runner_counts_for_shares(sim.team_size(), &parse_shares(text)?);
            bar.set_length((strategies.len() * counts.len() * seeds.len()) as u64);
            sweep_with_progress(&sim, &counts, &strategies, &seeds, &|| bar.inc(1))
        }
        None => sweep_past_edges(
            &sim,
            &default_runner_counts(sim.team_size()),
            &strategies,
            &seeds,
            &|runs| bar.set_length(runs as u64),
            &|| bar.inc(1),
        ),
    }
    .map_err(invalid)?;
    bar.finish_and_clear();
    if let Some(planned) = planned.as_ref().filter(|_| args.store) {
        let db = super::connect(database_url).await?;
        let split = crate::team::jobs::store_split(&db, planned, &sim, &report, &seeds).await?;
        db.close().await;
        if !args.json {
            outln!(
                "Stored with plan #{} (team {}): {} runners ({}).",
                planned.plan_id,
                planned.position,
                split.runners,
                split.plan.runner_ids().join(", ")
            );
        }
    }
    if let Some(path) = &args.svg {
        write(path, &field_chart(&sim, &report, seeds[0])?)?;
    }
    if let Some(path) = &args.sweep_svg {
        let svg = charts::sweep_svg(&report.points, &report.recommendation).map_err(invalid)?;
        write(path, &svg)?;
    }
    let worker_ids = match &planned {
        Some(planned) => planned.worker_ids.clone(),
        None => (1..=sim.team_size()).map(|i| format!("W{i:03}")).collect(),
    };
    let field_id = planned.as_ref().map_or("scenario", |p| p.field_id.as_str());
    let plan = crate::team::field_plan::recommended_field_plan(
        &sim,
        field_id,
        &worker_ids,
        &report,
        seeds[0],
    )
    .map_err(invalid)?;
    let measures = FieldPlanMeasures::of(&plan);
    if args.json {
        super::json_line(&Report {
            runs: &report.runs,
            recommendation: &report.recommendation,
            field_plan: measures,
        })?;
    } else {
        print_text(&sim, &report, seeds.len(), strategies.len());
        outln!();
        outln!("{}", measures.line());
    }
    Ok(ExitCode::SUCCESS)
}

fn invalid(message: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("simulate: {message}"))
}

/// The strategies asked for; P-SSI and unknown names are refused in one line.
fn strategies(args: &SimulateArgs) -> Result<Vec<Strategy>> {
    let runner: RunnerMechanism = args.runner.parse().map_err(|e: sim::SimError| {
        if args.runner_mode.eq_ignore_ascii_case("p") {
            invalid(format!(
                "P-{} is not defined: in mode P a runner's tasks must follow the order pickers \
                 fill up (§3.3.4); use --runner rr or osi",
                args.runner.to_ascii_uppercase()
            ))
        } else {
            invalid(e.to_string())
        }
    })?;
    if args.all_strategies {
        return Ok(Strategy::nine(runner));
    }
    let picker: PickerMechanism = args.picker.parse().map_err(invalid)?;
    let mode: RunnerMode = args.runner_mode.parse().map_err(invalid)?;
    Ok(vec![Strategy::new(picker, mode, runner)])
}

/// `FROM:TO:STEP` as shares, each within (0, 1).
fn parse_shares(text: &str) -> Result<Vec<f64>> {
    let bad = || {
        invalid(format!(
            "--runner-shares {text:?} should be FROM:TO:STEP with 0 < FROM ≤ TO < 1 and STEP > 0, \
             e.g. 0.1:0.75:0.05"
        ))
    };
    let parts: Vec<f64> = text
        .split(':')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| bad())?;
    let &[from, to, step] = parts.as_slice() else {
        return Err(bad());
    };
    if !(from > 0.0 && from <= to && to < 1.0 && step > 0.0) {
        return Err(bad());
    }
    Ok(share_range(from, to, step))
}

fn progress_bar() -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(0), target);
    if let Ok(style) = ProgressStyle::with_template("simulating [{bar:40}] {pos}/{len} runs {eta}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// The field at the start of the day of the first seed, split and strategy as recommended.
fn field_chart(sim: &Simulator, report: &SweepReport, seed: u64) -> Result<String> {
    let r = &report.recommendation;
    let strategy = Strategy::new(r.picker_mechanism, r.runner_mode, r.runner_mechanism);
    let day = sim.day(r.runners, seed).map_err(invalid)?;
    let plan = sim.plan(&day, strategy);
    let snapshot = sim.execution(&day, &plan, strategy).snapshot();
    let title = format!(
        "{}: {} pickers, {} runners, {strategy}, seed {seed}",
        sim.scenario().name,
        r.pickers,
        r.runners
    );
    charts::field_svg(&sim.layout(), &snapshot, &title).map_err(invalid)
}

fn write(path: &Path, svg: &str) -> Result<()> {
    std::fs::write(path, svg).map_err(|e| Error::io(path, e))
}

fn print_text(sim: &Simulator, report: &SweepReport, seeds: usize, strategies: usize) {
    let r = &report.recommendation;
    let best = Strategy::new(r.picker_mechanism, r.runner_mode, r.runner_mechanism);
    let which = if strategies > 1 {
        format!("{strategies} strategies, the best {best}")
    } else {
        format!("strategy {best}")
    };
    outln!(
        "{}: {} workers, {seeds} seeds per split, {which}",
        sim.scenario().name,
        sim.team_size()
    );
    outln!();
    print_header("share", "");
    for point in report.points.iter().filter(|p| p.strategy() == best) {
        let share = format!(
            "{:.0} % ({}/{})",
            point.runner_share * 100.0,
            point.runners,
            point.runners + point.pickers
        );
        print_row(&share, point, "");
    }
    outln!(
        "(re-entries: times a picker walks back into an aisle already worked and left, per picker)"
    );
    outln!();
    outln!(
        "Recommended: {} runners and {} pickers ({:.0} % runners), execution time {:.0} s \
         (95 % interval {:.0}–{:.0} s) with {best}.",
        r.runners,
        r.pickers,
        r.runner_share * 100.0,
        r.execution_time_s,
        r.ci95[0],
        r.ci95[1]
    );
    if let Some(advice) = r.advice() {
        outln!("{advice}");
    }
    if r.not_significantly_different.is_empty() {
        outln!("Its neighbouring splits are significantly slower (Welch's t-test, 5 %).");
    } else {
        let shares: Vec<String> = r
            .not_significantly_different
            .iter()
            .map(|s| format!("{:.0} %", s * 100.0))
            .collect();
        outln!(
            "Not significantly different (Welch's t-test, 5 %): {} runners.",
            shares.join(" and ")
        );
    }
    let at_best: Vec<&SweepPoint> = report
        .points
        .iter()
        .filter(|p| p.runners == r.runners)
        .collect();
    let Some(winner) = at_best.iter().find(|p| p.strategy() == best) else {
        return;
    };
    if at_best.len() > 1 {
        outln!();
        outln!(
            "Strategies at {} runners (execution time against {best}, Welch's t-test, 5 %):",
            r.runners
        );
        print_header("strategy", "vs best");
        for point in &at_best {
            let verdict = if point.strategy() == best {
                "best"
            } else if point
                .execution_time_s
                .differs_from(&winner.execution_time_s)
            {
                "slower"
            } else {
                "not different"
            };
            print_row(&point.strategy().to_string(), point, verdict);
        }
    }
}

fn print_header(first: &str, last: &str) {
    outln!(
        "{first:<14} {:>11} {:>17} {:>8} {:>8} {:>10}  {last}",
        "mean exec s",
        "95 % interval s",
        "wait s",
        "max-min",
        "re-entries"
    );
}

fn print_row(label: &str, point: &SweepPoint, last: &str) {
    let e = &point.execution_time_s;
    outln!(
        "{label:<14} {:>11.0} {:>17} {:>8.0} {:>8.0} {:>10.1}  {last}",
        e.mean,
        format!("{:.0}–{:.0}", e.ci95[0], e.ci95[1]),
        point.wait_time_s.mean,
        point.max_min_fruit_picked.mean,
        point.aisle_reentries_per_picker.mean
    );
}
