//! `harvest status`: the season at a glance, as the web app's overview shows it.

use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;

use crate::db::overview::{Overview, overview};
use crate::error::Result;

/// Options of `status`.
#[derive(Debug, Args)]
pub struct StatusArgs {
    /// The date taken as today for the plan status (default: the machine's date).
    #[arg(long)]
    pub today: Option<NaiveDate>,
    /// Print one JSON document (the same facts as `GET /api/v1/stats`, without the table
    /// counts) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Reads the overview and prints it.
pub(super) async fn run(database_url: &str, args: StatusArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let today = args
        .today
        .unwrap_or_else(|| chrono::Local::now().date_naive());
    let facts = overview(&db, today).await?;
    db.close().await;
    if args.json {
        super::json_line(&facts)?;
    } else {
        print_text(&facts);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(o: &Overview) {
    match &o.last_import {
        Some(i) => outln!(
            "last import: #{} {} ({}), {}: {} accepted, {} already stored, {} rejected",
            i.id,
            i.file_name,
            i.kind,
            i.started_at,
            i.accepted,
            i.duplicates,
            i.rejected
        ),
        None => outln!("last import: nothing imported yet"),
    }
    outln!("workers: {}", o.workers);
    outln!("fields: {}", o.fields);
    match (o.first_date, o.last_date) {
        (Some(first), Some(last)) => {
            outln!("days of data: {} ({first} to {last})", o.days_of_data)
        }
        _ => outln!("days of data: 0"),
    }
    outln!("today's plan ({}): {}", o.today.date, o.today.status);
    outln!(
        "tomorrow's plan ({}): {}",
        o.tomorrow.date,
        o.tomorrow.status
    );
    match &o.latest_plan {
        Some(plan) => outln!("latest planned date: {} ({})", plan.date, plan.status),
        None => outln!("latest planned date: no plans yet"),
    }
    for field in &o.fields_to_review {
        let why = if field.fruit_unknown {
            "its fruit is unknown"
        } else {
            "no field map describes it yet"
        };
        outln!("warning: field {}: {why}", field.field_id);
    }
    for import in &o.rejects_waiting {
        outln!(
            "warning: import #{} {}: {} rejected rows waiting",
            import.import_id,
            import.file_name,
            import.rejected
        );
    }
    if let Some(week) = o.listed_week {
        for worker in &o.workers_without_data {
            outln!("warning: worker {worker} is on the list of the week of {week} but has no data");
        }
    }
}
