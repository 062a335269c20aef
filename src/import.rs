//! Importing files: `importers` reads them, [`crate::db::imports`] stores them. Shared by
//! `harvest import`, `harvest demo` and the web app's uploads.

use std::io::Read;
use std::path::{Path, PathBuf};

use importers::{FileError, FileProblem, Kind, ReadOptions, Record, Row, Rows};
use serde::Serialize;
use sha2::{Digest, Sha256};

use crate::db::Db;
use crate::db::imports::{ImportSummary, ImportWriter, NewImport, StoredReject, find_by_sha256};
use crate::error::Error;

/// How to import.
#[derive(Clone, Debug, Default)]
pub struct ImportOptions {
    /// How to read the files (kind, sheet, column map, date format, weight unit, week,
    /// encoding).
    pub read: ReadOptions,
    /// Replace the stored rows of the dates each file covers.
    pub replace: bool,
    /// Read and check everything, report the counts and how the files were read (header
    /// row, encoding, date forms, weight unit), store nothing.
    pub dry_run: bool,
    /// Who imports, for the audit trail: a user's login, or `cli:OSUSER`.
    pub actor: String,
}

/// Why a file was not imported at all. Nothing of it was stored.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The file could not be read as a table of one of the four kinds.
    #[error(transparent)]
    File(#[from] FileError),
    /// Storing it failed.
    #[error("{file}: {source}")]
    Store {
        /// The file's name.
        file: String,
        /// What went wrong.
        source: Error,
    },
}

impl ImportError {
    fn store(file: &str, source: impl Into<Error>) -> ImportError {
        ImportError::Store {
            file: file.to_owned(),
            source: source.into(),
        }
    }
}

/// One file's outcome, shaped as in `harvest import --json`: its summary, or why it failed
/// as a whole.
#[derive(Debug, Serialize)]
#[serde(untagged)]
pub enum FileReport {
    /// The file was read (some rows may have been rejected). Boxed: a summary with its
    /// rejects and what was guessed is much larger than a failure.
    Imported(Box<ImportSummary>),
    /// The file failed as a whole; nothing of it was stored.
    Failed {
        /// The file's name.
        file: String,
        /// Why, in one line.
        error: String,
    },
}

impl FileReport {
    /// The report of an import of the file `file`.
    pub fn new(file: String, outcome: Result<ImportSummary, ImportError>) -> FileReport {
        match outcome {
            Ok(summary) => FileReport::Imported(Box::new(summary)),
            Err(error) => FileReport::Failed {
                file,
                error: error.to_string(),
            },
        }
    }
}

/// How a file was read, one fact a line, for a report: everything for a dry run (the header
/// row, encoding, date forms, weight unit), only what needs a look for an import (a title
/// skipped above the header, an encoding assumed).
pub fn read_as_lines(summary: &ImportSummary, dry_run: bool) -> Vec<String> {
    match &summary.read_as {
        Some(read_as) if dry_run => read_as.lines(),
        Some(read_as) => read_as.notes(),
        None => Vec::new(),
    }
}

/// Rebuilds the stored worker model when any of `reports` stored or replaced rows (the model
/// follows every import).
pub async fn rebuild_model_after(
    db: &Db,
    reports: &[FileReport],
    options: &ImportOptions,
) -> Result<(), Error> {
    let changed = reports
        .iter()
        .any(|r| matches!(r, FileReport::Imported(s) if s.accepted + s.replaced > 0));
    if changed && !options.dry_run {
        crate::db::worker_model::rebuild(db).await?;
    }
    Ok(())
}

/// Imports one file from disk. `progress` is called now and then with the rows read so far.
pub async fn import_file(
    db: &Db,
    path: &Path,
    options: &ImportOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<ImportSummary, ImportError> {
    let name = file_name(path);
    let sha256 = sha256_of_file(path).map_err(|e| FileError {
        file: name.clone(),
        problem: FileProblem::Io(e),
    })?;
    let rows = importers::open(path, &options.read)?;
    store(db, rows, sha256, options, progress).await
}

/// Imports one file held in memory, such as an upload.
pub async fn import_bytes(
    db: &Db,
    file_name: &str,
    bytes: Vec<u8>,
    options: &ImportOptions,
) -> Result<ImportSummary, ImportError> {
    let sha256 = hex(&Sha256::digest(&bytes));
    let rows = importers::open_bytes(file_name, bytes, &options.read)?;
    store(db, rows, sha256, options, &|_| {}).await
}

/// The data files directly in `dir` (not its subfolders), in the order a nightly import
/// loads them: field maps and worker lists first, then the rest in the order of the date in
/// their names, then by name. Files that cannot be opened as a table come last, so that
/// importing them reports why.
pub fn data_files_in(dir: &Path, read: &ReadOptions) -> Result<Vec<PathBuf>, Error> {
    let entries = std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?;
    let mut files = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        let path = entry.path();
        let hidden = entry.file_name().to_string_lossy().starts_with('.');
        if path.is_file() && !hidden {
            let rank = importers::open(&path, read)
                .map(|rows| kind_rank(rows.kind()))
                .unwrap_or(Kind::ALL.len());
            files.push((rank, date_in_name(&file_name(&path)), path));
        }
    }
    files.sort();
    Ok(files.into_iter().map(|(_, _, path)| path).collect())
}

async fn store(
    db: &Db,
    mut rows: Rows,
    sha256: String,
    options: &ImportOptions,
    progress: &(dyn Fn(u64) + Sync),
) -> Result<ImportSummary, ImportError> {
    let file = rows.file_name().to_owned();
    let fail = |e: Error| ImportError::store(&file, e);
    if !options.replace
        && let Some(earlier) = find_by_sha256(db, &sha256).await.map_err(fail)?
    {
        return Ok(ImportSummary { file, ..earlier });
    }
    let new = NewImport {
        file_name: file.clone(),
        sha256,
        kind: rows.kind(),
        replace: options.replace,
        actor: options.actor.clone(),
    };
    let mut writer = ImportWriter::begin(db, new).await.map_err(fail)?;
    for (read, row) in (1u64..).zip(rows.by_ref()) {
        // An error part-way drops the writer, which rolls the whole file back.
        match row? {
            Row::Rejected(reject) => {
                let reject = StoredReject {
                    row: reject.row,
                    raw: reject.raw,
                    reason: reject.reason,
                };
                writer.reject(reject).await
            }
            Row::Accepted { row, record } => match record {
                Record::CheckIn(check_in) => writer.check_in(check_in).await,
                Record::YieldEstimate(estimate) => writer.yield_estimate(row, estimate).await,
                Record::Worker(entry) => writer.worker_list_entry(row, entry).await,
                Record::Field(field) => writer.field(field).await,
                Record::Timesheet(spell) => writer.timesheet(row, spell).await,
            },
        }
        .map_err(fail)?;
        if read % 10_000 == 0 {
            progress(read);
        }
    }
    let summary = writer.finish(options.dry_run).await.map_err(fail)?;
    Ok(ImportSummary {
        read_as: Some(rows.read_as()),
        ..summary
    })
}

fn kind_rank(kind: Kind) -> usize {
    Kind::ALL
        .iter()
        .position(|k| *k == kind)
        .unwrap_or(Kind::ALL.len())
}

/// The first `YYYY-MM-DD` or `YYYY-Www` in a file name, as sortable text (empty if none).
fn date_in_name(name: &str) -> String {
    let bytes = name.as_bytes();
    (0..bytes.len())
        .find_map(|start| {
            let rest = &name[start..];
            let digits = |range: std::ops::Range<usize>| {
                rest.get(range)
                    .is_some_and(|s| s.bytes().all(|b| b.is_ascii_digit()))
            };
            let iso_date = digits(0..4)
                && rest.get(4..5) == Some("-")
                && digits(5..7)
                && rest.get(7..8) == Some("-")
                && digits(8..10);
            let iso_week = digits(0..4) && rest.get(4..6) == Some("-W") && digits(6..8);
            if iso_date {
                Some(rest[..10].to_owned())
            } else if iso_week {
                Some(rest[..8].to_owned())
            } else {
                None
            }
        })
        .unwrap_or_default()
}

fn file_name(path: &Path) -> String {
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

fn sha256_of_file(path: &Path) -> std::io::Result<String> {
    let mut file = std::fs::File::open(path)?;
    let mut hasher = Sha256::new();
    let mut buffer = vec![0; 1 << 16];
    loop {
        let read = file.read(&mut buffer)?;
        if read == 0 {
            break;
        }
        hasher.update(&buffer[..read]);
    }
    Ok(hex(&hasher.finalize()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}
