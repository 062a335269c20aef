//! `harvest sample-data`: writes a synthetic, realistic season of farm files.

use std::io::IsTerminal;
use std::process::ExitCode;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use super::SampleDataArgs;
use crate::error::{Error, Result};
use crate::sample_data::{self, FileKind, SeasonParams, WriteSummary};

pub(super) fn run(args: &SampleDataArgs) -> Result<ExitCode> {
    let params = SeasonParams {
        seed: args.seed,
        workers: args.workers,
        fields: args.fields,
        team_leaders: args.team_leaders,
        days: args.days,
        start: args.start,
        xlsx_weeks: args.xlsx_weeks,
    };
    params
        .validate()
        .map_err(|error| Error::Invalid(format!("sample-data: {error}")))?;
    if !args.force && folder_has_files(&args.out) {
        return Err(Error::Invalid(format!(
            "sample-data: {} already has files; choose an empty folder or pass --force",
            args.out.display()
        )));
    }
    let started = Instant::now();
    let bar = progress_bar(params.days as u64, "generating");
    let season =
        sample_data::generate_with_progress(&params, &mut |days| bar.set_position(days as u64))
            .map_err(|error| Error::Invalid(format!("sample-data: {error}")))?;
    bar.set_length(sample_data::file_count(&season) as u64);
    bar.set_position(0);
    bar.set_message("writing");
    let summary = sample_data::write_season(&season, &args.out, &mut |_| bar.inc(1))
        .map_err(|error| Error::Invalid(format!("sample-data: {error}")))?;
    bar.finish_and_clear();
    let report = Report::new(args, &summary, started.elapsed().as_secs_f64());
    if args.json {
        let json = serde_json::to_string_pretty(&report)
            .map_err(|error| Error::Invalid(format!("sample-data: {error}")))?;
        outln!("{json}");
    } else {
        print!("{}", text(&report, &summary));
    }
    Ok(ExitCode::SUCCESS)
}

fn folder_has_files(dir: &std::path::Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut entries| entries.next().is_some())
}

/// A bar on stderr when it is a terminal; hidden otherwise (scripts, tests, CI).
fn progress_bar(len: u64, message: &'static str) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(len), target);
    if let Ok(style) = ProgressStyle::with_template("{msg:>10} [{bar:40}] {pos}/{len}") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(message);
    bar
}

/// What was written, for a person (text) or a script (`--json`).
#[derive(Debug, Serialize)]
struct Report<'a> {
    out: String,
    seed: u64,
    files_written: usize,
    bytes: u64,
    seconds: f64,
    rows: Rows,
    files: &'a [sample_data::WrittenFile],
}

/// Data rows per kind of file.
#[derive(Debug, Serialize)]
struct Rows {
    fields: usize,
    check_ins: usize,
    check_ins_xlsx: usize,
    yield_estimates: usize,
    worker_lists: usize,
    timesheets: usize,
    truth: usize,
}

impl<'a> Report<'a> {
    fn new(args: &SampleDataArgs, summary: &'a WriteSummary, seconds: f64) -> Self {
        Report {
            out: args.out.display().to_string(),
            seed: args.seed,
            files_written: summary.files.len(),
            bytes: summary.bytes(),
            seconds: (seconds * 1000.0).round() / 1000.0,
            rows: Rows {
                fields: summary.rows(FileKind::Fields),
                check_ins: summary.rows(FileKind::CheckIns),
                check_ins_xlsx: summary.rows(FileKind::CheckInsXlsx),
                yield_estimates: summary.rows(FileKind::YieldEstimates),
                worker_lists: summary.rows(FileKind::WorkerList),
                timesheets: summary.rows(FileKind::Timesheets),
                truth: summary.rows(FileKind::Truth),
            },
            files: &summary.files,
        }
    }
}

/// The text summary: one line per kind of file (the check-in CSVs include the last day's
/// morning push).
fn text(report: &Report, summary: &WriteSummary) -> String {
    let mut text = format!(
        "Wrote a season (seed {}) to {}: {} files, {:.1} MB in {:.1} s\n",
        report.seed,
        report.out,
        report.files_written,
        report.bytes as f64 / 1e6,
        report.seconds
    );
    for (what, kind) in [
        ("fields.csv", FileKind::Fields),
        ("check-in CSVs (per day + morning)", FileKind::CheckIns),
        ("checkins.xlsx", FileKind::CheckInsXlsx),
        ("yield sheets", FileKind::YieldEstimates),
        ("weekly worker lists", FileKind::WorkerList),
        ("timesheets (one per day)", FileKind::Timesheets),
        ("truth/ files", FileKind::Truth),
    ] {
        let (files, rows) = (summary.count(kind), summary.rows(kind));
        text.push_str(&format!("  {what:<33} {files:>4} files {rows:>10} rows\n"));
    }
    text
}
