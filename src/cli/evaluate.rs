//! `harvest evaluate`: a season replay of every method against the farm's own teams (§4.3).

use std::process::ExitCode;

use chrono::NaiveDate;
use clap::{Args, ValueEnum};
use indicatif::ProgressBar;
use serde::Serialize;

use crate::error::Result;
use crate::planning::{DataMode, Method, Replay};
use crate::season::{self, ReplayRequest};

use super::pay::PayArgs;

/// Which data the replay may use (§4.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// The model from the whole season; the workers who actually came each day.
    Historic,
    /// Each day, the model from the data before it; the workers on that week's list.
    Live,
}

/// Options of `evaluate`.
#[derive(Debug, Args)]
pub struct EvaluateArgs {
    /// Historic (the whole season known) or live (each day only what was known the evening
    /// before).
    #[arg(long, value_enum, default_value_t = Mode::Historic)]
    pub mode: Mode,
    /// Methods to compare, comma-separated.
    #[arg(long, value_delimiter = ',', default_value = "actual,rr0,rr1,rr2,rr3,opt", value_parser = parse_method)]
    pub methods: Vec<Method>,
    /// First date to replay (default: the first with yield estimates).
    #[arg(long)]
    pub from: Option<NaiveDate>,
    /// Last date to replay (default: the last with yield estimates).
    #[arg(long)]
    pub to: Option<NaiveDate>,
    /// Seed of the k-means initialisation.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The pay rates of the top-up cost.
    #[command(flatten)]
    pub pay: PayArgs,
    /// How long opt may search each day at most, in milliseconds: a safety cap, so that its
    /// evaluations end each search and the rows are the same on every run.
    #[arg(long, value_name = "MS", default_value_t = crate::planning::REPLAY_BUDGET_MS)]
    pub opt_budget_ms: u64,
    /// Print one JSON document (per-day rows and the summary) instead of text.
    #[arg(long)]
    pub json: bool,
}

fn parse_method(text: &str) -> std::result::Result<Method, String> {
    Method::parse(text)
        .ok_or_else(|| format!("'{text}' is not a method: actual, rr0, rr1, rr2, rr3 or opt"))
}

/// Replays the season and prints the comparison.
pub(super) async fn run(database_url: &str, args: EvaluateArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let request = ReplayRequest {
        mode: match args.mode {
            Mode::Historic => DataMode::Historic,
            Mode::Live => DataMode::Live,
        },
        methods: args.methods,
        from: args.from,
        to: args.to,
        seed: args.seed,
        opt_budget: Some(std::time::Duration::from_millis(args.opt_budget_ms)),
    };
    let input = season::load(&db, &request).await?;
    db.close().await;
    let input = input.with_pay_rates(|stored| args.pay.over(stored))?;
    let bar = ProgressBar::new(input.steps());
    let result = input.run(&|| bar.inc(1))?;
    bar.finish_and_clear();
    if args.json {
        super::json_line(&result)?;
    } else {
        print_text(
            &result.replay,
            args.mode,
            result.from,
            result.to,
            result.days,
        );
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(replay: &Replay, mode: Mode, first: NaiveDate, last: NaiveDate, days: usize) {
    outln!("{mode:?} replay of {days} days, {first} to {last}: median [q1, q3] per method");
    let mut header = format!("{:<20}", "metric");
    for summary in &replay.summary {
        header.push_str(&format!(" {:>26}", summary.method.as_str()));
    }
    outln!("{header}   Kruskal–Wallis");
    for test in &replay.tests {
        let mut line = format!("{:<20}", test.metric.as_str());
        for summary in &replay.summary {
            let cell = summary
                .metrics
                .iter()
                .find(|m| m.metric == test.metric)
                .map_or_else(String::new, |m| {
                    let q = &m.quartiles;
                    format!("{:.1} [{:.1}, {:.1}]", q.median, q.q1, q.q3)
                });
            line.push_str(&format!(" {cell:>26}"));
        }
        outln!("{line}   H = {:.1}, p = {:.2e}", test.h, test.p);
    }
    for skipped in &replay.skipped {
        outln!(
            "skipped {} {}: {}",
            skipped.date,
            skipped.method,
            skipped.reason
        );
    }
}
