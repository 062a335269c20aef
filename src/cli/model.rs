//! `harvest model`.

use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;
use importers::Fruit;
use serde::Serialize;

use crate::db::worker_model;
use crate::error::Result;
use crate::workforce::{FruitClusters, WorkerFruitDetail, WorkerModelParams};

/// Options of `model`.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Live mode: use only check-ins before this date (planning it from what is known the
    /// evening before). Without it, every check-in is used.
    #[arg(long)]
    pub as_of: Option<NaiveDate>,
    /// Show one fruit only.
    #[arg(long, value_parser = parse_fruit)]
    pub fruit: Option<Fruit>,
    /// Number of expertise levels (k-means clusters) per fruit.
    #[arg(long, default_value_t = 6)]
    pub levels: usize,
    /// Speed of an unknown worker–fruit pair as a fraction of the level-0 centre.
    #[arg(long, default_value_t = 0.8)]
    pub default_factor: f64,
    /// Seed of the k-means initialisation.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Set a manager's level before printing: `WORKER:FRUIT:LEVEL` (level 0–5), repeatable.
    /// The level wins over the data and survives rebuilds; the stored model is rebuilt.
    #[arg(long, value_name = "WORKER:FRUIT:LEVEL", value_parser = parse_set_level)]
    pub set_level: Vec<(String, Fruit, i8)>,
    /// Remove a manager's level (the data decides again): `WORKER:FRUIT`, repeatable.
    #[arg(long, value_name = "WORKER:FRUIT", value_parser = parse_clear_level)]
    pub clear_level: Vec<(String, Fruit)>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

fn parse_clear_level(text: &str) -> std::result::Result<(String, Fruit), String> {
    let (worker, fruit) = text
        .rsplit_once(':')
        .ok_or_else(|| format!("'{text}' is not WORKER:FRUIT"))?;
    Ok((worker.to_owned(), parse_fruit(fruit)?))
}

fn parse_set_level(text: &str) -> std::result::Result<(String, Fruit, i8), String> {
    let (pair, level) = text
        .rsplit_once(':')
        .ok_or_else(|| format!("'{text}' is not WORKER:FRUIT:LEVEL"))?;
    let (worker, fruit) = parse_clear_level(pair)?;
    let highest = worker_model::highest_level();
    let level = level
        .parse::<i8>()
        .ok()
        .filter(|l| (0..=highest).contains(l))
        .ok_or_else(|| format!("'{level}' is not a level from 0 to {highest}"))?;
    Ok((worker, fruit, level))
}

fn parse_fruit(text: &str) -> std::result::Result<Fruit, String> {
    Fruit::parse(text).ok_or_else(|| {
        format!("'{text}' is not a fruit: strawberry, raspberry, blackberry or cherry")
    })
}

#[derive(Serialize)]
struct Report<'a> {
    as_of: Option<NaiveDate>,
    fruits: Vec<&'a FruitClusters>,
    workers: Vec<&'a WorkerFruitDetail>,
}

/// Builds the model from the stored check-ins and prints it.
pub(super) async fn run(database_url: &str, args: ModelArgs) -> Result<ExitCode> {
    let params = WorkerModelParams::new()
        .levels(args.levels)
        .default_factor(args.default_factor)
        .seed(args.seed);
    let db = super::connect(database_url).await?;
    let actor = super::cli_actor();
    for (worker, fruit, level) in &args.set_level {
        worker_model::change_override(&db, worker, *fruit, Some(*level), &actor).await?;
    }
    for (worker, fruit) in &args.clear_level {
        worker_model::change_override(&db, worker, *fruit, None, &actor).await?;
    }
    let model = worker_model::build(&db, &params, args.as_of).await?;
    db.close().await;
    let wanted = |fruit: Fruit| args.fruit.is_none_or(|f| f == fruit);
    let report = Report {
        as_of: args.as_of,
        fruits: model.fruits().iter().filter(|c| wanted(c.fruit)).collect(),
        workers: model.details().iter().filter(|d| wanted(d.fruit)).collect(),
    };
    if args.json {
        super::json_line(&report)?;
    } else {
        print_text(&report);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(report: &Report) {
    for clusters in &report.fruits {
        let levels: Vec<String> = clusters
            .centres_g_per_s
            .iter()
            .zip(&clusters.sizes)
            .enumerate()
            .map(|(level, (centre, size))| format!("{level}: {centre:.2} g/s ({size})"))
            .collect();
        if levels.is_empty() {
            outln!("{}: no measured speeds yet", clusters.fruit);
        } else {
            outln!(
                "{}: levels {}; unknown (-1): {:.2} g/s",
                clusters.fruit,
                levels.join(", "),
                clusters.default_speed_g_per_s
            );
        }
    }
    outln!();
    outln!(
        "{:<12} {:<11} {:>5} {:>10} {:>10} {:>5} {:>6}",
        "worker",
        "fruit",
        "level",
        "speed g/s",
        "measured",
        "days",
        "trays"
    );
    for detail in &report.workers {
        let measured = detail
            .measured_speed_g_per_s
            .map_or_else(|| "-".to_owned(), |s| format!("{s:.2}"));
        let overridden = if detail.overridden {
            " (set by manager)"
        } else {
            ""
        };
        outln!(
            "{:<12} {:<11} {:>5} {:>10.2} {:>10} {:>5} {:>6}{overridden}",
            detail.worker_id,
            detail.fruit.as_str(),
            detail.level,
            detail.speed_g_per_s,
            measured,
            detail.days_used,
            detail.trays_used
        );
    }
}
