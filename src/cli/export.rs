//! `harvest export --date D`: the date's published plan as CSV or XLSX, one row per member.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;

use crate::db::teams;
use crate::error::{Error, Result};
use crate::export;

/// Options of `export`.
#[derive(Debug, Args)]
pub struct ExportArgs {
    /// The date whose published plan to export.
    #[arg(long, value_name = "D")]
    pub date: NaiveDate,
    /// csv or xlsx.
    #[arg(long, default_value = "csv", value_name = "csv|xlsx")]
    pub format: String,
    /// Write to this file instead of standard output (an XLSX always needs a file).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// Writes the export and says where it went (on standard error, when writing a file).
pub(super) async fn run(database_url: &str, args: &ExportArgs) -> Result<ExitCode> {
    let invalid = |message: String| Error::Invalid(format!("export: {message}"));
    let xlsx = match args.format.to_ascii_lowercase().as_str() {
        "csv" => false,
        "xlsx" => true,
        other => return Err(invalid(format!("unknown format {other:?}: csv or xlsx"))),
    };
    if xlsx && args.out.is_none() {
        return Err(invalid("an XLSX export needs --out FILE".into()));
    }
    let db = super::connect(database_url).await?;
    let plan_id = teams::published_plan_on(&db, args.date).await?;
    let Some(plan_id) = plan_id else {
        db.close().await;
        return Err(invalid(format!(
            "no plan for {} has been published; publish it first",
            args.date
        )));
    };
    let rows = teams::export_rows(&db, plan_id).await?.unwrap_or_default();
    db.close().await;
    let bytes = if xlsx {
        export::to_xlsx(&rows)?
    } else {
        export::to_csv(&rows)?
    };
    match &args.out {
        Some(path) => {
            std::fs::write(path, &bytes).map_err(|e| Error::io(path, e))?;
            eprintln!(
                "harvest export: plan #{plan_id} of {}: {} members written to {}",
                args.date,
                rows.len(),
                path.display()
            );
        }
        None => {
            // A closed pipe (`| head`) ends the output quietly.
            let _ = std::io::stdout().lock().write_all(&bytes);
        }
    }
    Ok(ExitCode::SUCCESS)
}
