//! `harvest backup` and `harvest restore`: a consistent, portable copy of the store, and back.

use std::fs::File;
use std::io::{BufReader, BufWriter, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;

use crate::db::backup::{self, Summary};
use crate::error::{Error, Result};

/// Options of `backup`.
#[derive(Debug, Args)]
pub struct BackupArgs {
    /// The file to write (written beside as FILE.partial, then renamed: never half a file),
    /// readable by its owner only.
    #[arg(long)]
    pub out: PathBuf,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Options of `restore`.
#[derive(Debug, Args)]
pub struct RestoreArgs {
    /// A file written by `harvest backup` (from either database backend).
    pub file: PathBuf,
    /// Replace everything the database holds (by default only an empty database is restored into).
    #[arg(long)]
    pub force: bool,
    /// Print a JSON summary instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The `--json` document of both commands.
#[derive(Serialize)]
struct Report<'a> {
    file: String,
    #[serde(flatten)]
    summary: &'a Summary,
    total_rows: u64,
}

fn spinner(message: &'static str) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(None, target);
    if let Ok(style) = ProgressStyle::with_template("{msg} {pos} rows ({per_sec})") {
        bar.set_style(style);
    }
    bar.set_message(message);
    bar
}

fn print(path: &Path, summary: &Summary, json: bool, verb: &str) -> Result<()> {
    if json {
        let report = Report {
            file: path.display().to_string(),
            summary,
            total_rows: summary.total_rows(),
        };
        super::json_line(&report)?;
    } else {
        outln!(
            "{verb} {} rows in {} tables ({}, migrations up to {}, taken {}): {}",
            summary.total_rows(),
            summary.rows.iter().filter(|(_, n)| *n > 0).count(),
            summary.header.backend,
            summary.header.migrations.last().copied().unwrap_or(0),
            summary.header.taken_at,
            path.display()
        );
    }
    Ok(())
}

/// Creates (or truncates) `path` readable and writable by its owner only (mode 0600 on
/// Unix), whatever the umask: a cron job's 0644 would let every local user read the hashes.
fn private_file(path: &Path) -> std::io::Result<File> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true).create(true).truncate(true);
    #[cfg(unix)]
    std::os::unix::fs::OpenOptionsExt::mode(&mut options, 0o600);
    let file = options.open(path)?;
    // A file that already existed keeps its mode through `open`: set it.
    #[cfg(unix)]
    std::fs::set_permissions(path, std::os::unix::fs::PermissionsExt::from_mode(0o600))?;
    Ok(file)
}

/// Writes the backup.
pub(super) async fn backup(database_url: &str, args: &BackupArgs) -> Result<ExitCode> {
    let db = super::connect(database_url).await?;
    let mut partial = args.out.clone().into_os_string();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    // Owner-only: a backup holds the password hashes and session tokens' hashes.
    let file = private_file(&partial).map_err(|e| Error::io(&partial, e))?;
    let mut out = BufWriter::new(file);
    let bar = spinner("backing up");
    let name = partial.display().to_string();
    let written = backup::write(&db, &mut out, &name, &|| bar.inc(1)).await;
    bar.finish_and_clear();
    db.close().await;
    let finished = written.and_then(|summary| {
        out.flush().map_err(|e| Error::io(&partial, e))?;
        out.get_ref()
            .sync_all()
            .map_err(|e| Error::io(&partial, e))?;
        std::fs::rename(&partial, &args.out).map_err(|e| Error::io(&args.out, e))?;
        Ok(summary)
    });
    let summary = match finished {
        Ok(summary) => summary,
        Err(error) => {
            let _ = std::fs::remove_file(&partial);
            return Err(error);
        }
    };
    print(&args.out, &summary, args.json, "Backed up")?;
    Ok(ExitCode::SUCCESS)
}

/// Checks the whole file, then restores it in one transaction. A file that is not a regular
/// file (a pipe: `restore /dev/stdin`, `restore <(zcat b.gz)`) cannot be read twice, so it is
/// first copied to a temporary file, which both reads then see.
pub(super) async fn restore(database_url: &str, args: &RestoreArgs) -> Result<ExitCode> {
    let name = args.file.display().to_string();
    let regular = std::fs::metadata(&args.file)
        .map_err(|e| Error::io(&args.file, e))?
        .is_file();
    let spooled = if regular {
        None
    } else {
        let mut copy =
            tempfile::NamedTempFile::new().map_err(|e| Error::io("a temporary file", e))?;
        let mut input = File::open(&args.file).map_err(|e| Error::io(&args.file, e))?;
        std::io::copy(&mut input, &mut copy).map_err(|e| Error::io(&args.file, e))?;
        Some(copy)
    };
    let path = spooled
        .as_ref()
        .map_or(args.file.as_path(), |copy| copy.path());
    let open = || {
        File::open(path)
            .map(BufReader::new)
            .map_err(|e| Error::io(path, e))
    };
    let summary = backup::verify(&name, open()?)?;
    let db = super::connect(database_url).await?;
    let bar = spinner("restoring");
    let restored = backup::restore(&db, &name, &summary, open()?, args.force, &|| bar.inc(1)).await;
    bar.finish_and_clear();
    db.close().await;
    restored?;
    print(&args.file, &summary, args.json, "Restored")?;
    Ok(ExitCode::SUCCESS)
}
