//! `harvest import`.

use std::path::PathBuf;
use std::process::ExitCode;

use chrono::NaiveDate;
use clap::Args;
use importers::{Kind, ReadOptions, TextEncoding, WeightUnit};
use indicatif::{ProgressBar, ProgressStyle};

use crate::error::{Error, Result};
use crate::import::{
    FileReport, ImportOptions, data_files_in, import_file, read_as_lines, rebuild_model_after,
};

/// Options of `import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// Files to import, or folders whose files (not subfolders) are imported: field maps and
    /// worker lists first, then the rest in date order.
    #[arg(required = true, value_name = "FILE_OR_DIR")]
    pub paths: Vec<PathBuf>,
    /// What the files hold (check_ins, yield_estimates, workers, fields); detected from the
    /// headers when not given.
    #[arg(long, value_parser = parse_kind)]
    pub kind: Option<Kind>,
    /// Replace the stored rows of the dates (or weeks) each file covers.
    #[arg(long)]
    pub replace: bool,
    /// Read and check everything and report what would happen — the header row chosen, the
    /// encoding, the date forms and weight unit, the first rejects; store nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// The sheet of a workbook to read (default: the first).
    #[arg(long)]
    pub sheet: Option<String>,
    /// Use their header for one of our columns, e.g. `--map worker_id=Badge` (repeatable).
    #[arg(long = "map", value_name = "COLUMN=HEADER", value_parser = parse_mapping)]
    pub column_map: Vec<(String, String)>,
    /// A chrono format for dates that are neither ISO nor DD/MM/YYYY, e.g. `%m/%d/%Y`.
    #[arg(long)]
    pub date_format: Option<String>,
    /// Unit of weights whose header names none: g, kg or lb.
    #[arg(long, value_parser = parse_weight_unit)]
    pub weight_unit: Option<WeightUnit>,
    /// The week a worker list is for (any day of it), when the file does not say.
    #[arg(long)]
    pub week: Option<NaiveDate>,
    /// The text encoding of CSV files: utf-8, utf-16, utf-16be, windows-1250, windows-1251,
    /// windows-1252 or iso-8859-2. A byte order mark wins; without either, UTF-8 when the
    /// file is valid UTF-8, else Windows-1252 (the report says it was assumed).
    #[arg(long, value_parser = parse_encoding)]
    pub encoding: Option<TextEncoding>,
    /// Print one JSON document instead of text.
    #[arg(long)]
    pub json: bool,
}

fn parse_kind(text: &str) -> std::result::Result<Kind, String> {
    Kind::parse(text).ok_or_else(|| {
        format!("'{text}' is not a kind: check_ins, yield_estimates, workers, fields or timesheets")
    })
}

fn parse_weight_unit(text: &str) -> std::result::Result<WeightUnit, String> {
    WeightUnit::parse(text).ok_or_else(|| format!("'{text}' is not a weight unit: g, kg or lb"))
}

fn parse_encoding(text: &str) -> std::result::Result<TextEncoding, String> {
    text.parse()
        .map_err(|e: importers::UnknownName| e.to_string())
}

fn parse_mapping(text: &str) -> std::result::Result<(String, String), String> {
    text.split_once('=')
        .map(|(ours, theirs)| (ours.trim().to_owned(), theirs.trim().to_owned()))
        .filter(|(ours, theirs)| !ours.is_empty() && !theirs.is_empty())
        .ok_or_else(|| format!("'{text}' is not COLUMN=HEADER"))
}

/// Runs the command: exit 0 when every file was read (even with rejected rows), 1 when a
/// file failed as a whole.
pub(super) async fn run(database_url: &str, args: ImportArgs) -> Result<ExitCode> {
    let options = ImportOptions {
        read: ReadOptions {
            kind: args.kind,
            sheet: args.sheet,
            column_map: args.column_map,
            date_format: args.date_format,
            weight_unit: args.weight_unit,
            week_start: args.week,
            encoding: args.encoding,
        },
        replace: args.replace,
        dry_run: args.dry_run,
        actor: super::cli_actor(),
    };
    let mut files = Vec::new();
    for path in &args.paths {
        if path.is_dir() {
            files.extend(data_files_in(path, &options.read)?);
        } else if path.exists() {
            files.push(path.clone());
        } else {
            return Err(Error::Invalid(format!(
                "{}: no such file or folder",
                path.display()
            )));
        }
    }
    let db = super::connect(database_url).await?;
    let bar = ProgressBar::new(files.len() as u64).with_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} files  {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let mut reports = Vec::with_capacity(files.len());
    for path in &files {
        bar.set_message(path.display().to_string());
        let progress = |rows: u64| bar.set_message(format!("{}: {rows} rows", path.display()));
        let outcome = import_file(&db, path, &options, &progress).await;
        let report = FileReport::new(path.display().to_string(), outcome);
        if !args.json {
            bar.suspend(|| print_report(&report, options.dry_run));
        }
        reports.push(report);
        bar.inc(1);
    }
    bar.finish_and_clear();
    rebuild_model_after(&db, &reports, &options).await?;
    db.close().await;
    if args.json {
        let json = serde_json::json!({ "files": reports });
        outln!("{json}");
    }
    let failed = reports
        .iter()
        .any(|r| matches!(r, FileReport::Failed { .. }));
    Ok(if failed {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// Rejected rows a dry run lists in text; `--json` has them all.
const REJECTS_IN_DRY_RUN: usize = 10;

fn print_report(report: &FileReport, dry_run: bool) {
    match report {
        FileReport::Failed { error, .. } => eprintln!("{error}"),
        FileReport::Imported(summary) if summary.already_imported => outln!(
            "{}: already imported (import #{}); nothing changed",
            summary.file,
            summary.import_id.unwrap_or_default()
        ),
        FileReport::Imported(summary) => {
            let verb = if dry_run { "would accept" } else { "accepted" };
            let replaced = if summary.replaced > 0 {
                format!(", {} replaced", summary.replaced)
            } else {
                String::new()
            };
            outln!(
                "{}: {} rows of {} read, {} {verb}, {} duplicates, {} rejected{replaced}",
                summary.file,
                summary.rows_read,
                summary.kind,
                summary.accepted,
                summary.duplicates,
                summary.rejected
            );
            for line in read_as_lines(summary, dry_run) {
                outln!("  {line}");
            }
            let shown = if dry_run {
                REJECTS_IN_DRY_RUN
            } else {
                usize::MAX
            };
            for reject in summary.rejects.iter().take(shown) {
                outln!("  row {}: {}", reject.row, reject.reason);
            }
            if summary.rejects.len() > shown {
                outln!(
                    "  … and {} more rejected rows (all of them with --json)",
                    summary.rejects.len() - shown
                );
            }
            if dry_run {
                outln!("  nothing was stored (dry run)");
            }
        }
    }
}
