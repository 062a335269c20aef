//! Stored imports: what one file's import recorded (`ImportSummary`, `ImportRecord`, its
//! rejects), the history, and the finding of a file already imported by its bytes. Storing a
//! file is `writer`'s job ([`ImportWriter`]).

mod writer;

pub use writer::ImportWriter;

use importers::{Kind, ReadAs};
use serde::Serialize;

use crate::db::Db;
use crate::error::Result;
use crate::on_pool;

/// What is known of a file before its rows are read.
#[derive(Clone, Debug)]
pub struct NewImport {
    /// The file's name as the user gave it.
    pub file_name: String,
    /// The SHA-256 of the file's bytes, lower-case hex.
    pub sha256: String,
    /// The kind of records it holds.
    pub kind: Kind,
    /// Whether the file replaces the stored rows of the dates it covers.
    pub replace: bool,
    /// Who imports it, for the audit trail.
    pub actor: String,
}

/// A row that could not be read, with the reason shown to the user.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct StoredReject {
    /// The row number as a spreadsheet shows it (in CSV, the line it starts on).
    pub row: u64,
    /// The row's cells as text.
    #[serde(skip)]
    pub raw: String,
    /// Why it was rejected.
    pub reason: String,
}

/// The outcome of one file, as `harvest import --json` and the import API report it.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ImportSummary {
    /// The file's name.
    pub file: String,
    /// The kind of records it held.
    pub kind: Kind,
    /// The id of the import record, when one was stored.
    pub import_id: Option<i64>,
    /// Set when the same bytes had been imported before; nothing was read again.
    pub already_imported: bool,
    /// Data rows read (the header not counted).
    pub rows_read: u64,
    /// Rows stored.
    pub accepted: u64,
    /// Rows identical to ones already stored, skipped.
    pub duplicates: u64,
    /// Rows that could not be read; each is in `rejects`.
    pub rejected: u64,
    /// Stored rows a `--replace` import swapped out.
    pub replaced: u64,
    /// The rejected rows with their reasons.
    pub rejects: Vec<StoredReject>,
    /// How the file was read: its header row, encoding, date forms and weight unit (not
    /// kept: absent for a file already imported).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub read_as: Option<ReadAs>,
}

#[derive(sqlx::FromRow)]
struct ImportRow {
    id: i64,
    file_name: String,
    #[sqlx(try_from = "String")]
    kind: Kind,
    rows_read: i64,
    accepted: i64,
    duplicates: i64,
    rejected: i64,
    replaced: i64,
}

/// The latest finished import of a file with these bytes, if any.
#[tracing::instrument(skip(db))]
pub async fn find_by_sha256(db: &Db, sha256: &str) -> Result<Option<ImportSummary>> {
    let row: Option<ImportRow> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT id, file_name, kind, rows_read, accepted, duplicates, rejected, replaced
             FROM imports WHERE sha256 = $1 AND finished_at IS NOT NULL
             ORDER BY id DESC LIMIT 1",
        )
        .bind(sha256)
        .fetch_optional(pool)
        .await?
    });
    Ok(row.map(|row| ImportSummary {
        file: row.file_name,
        kind: row.kind,
        import_id: Some(row.id),
        already_imported: true,
        rows_read: row.rows_read as u64,
        accepted: row.accepted as u64,
        duplicates: row.duplicates as u64,
        rejected: row.rejected as u64,
        replaced: row.replaced as u64,
        rejects: Vec::new(),
        read_as: None,
    }))
}

/// One import as the history lists it.
#[derive(Clone, Debug, Serialize, sqlx::FromRow)]
pub struct ImportRecord {
    /// The import's id.
    pub id: i64,
    /// The file's name as the user gave it.
    pub file_name: String,
    /// The kind of records it held.
    #[sqlx(try_from = "String")]
    pub kind: Kind,
    /// Whether it replaced the stored rows of the dates it covered.
    pub replace: bool,
    /// Data rows read.
    pub rows_read: i64,
    /// Rows stored.
    pub accepted: i64,
    /// Rows identical to ones already stored.
    pub duplicates: i64,
    /// Rows rejected.
    pub rejected: i64,
    /// Stored rows it swapped out.
    pub replaced: i64,
    /// When it started, RFC 3339 in UTC.
    pub started_at: String,
}

const IMPORT_COLUMNS: &str = "id, file_name, kind, replace, rows_read, accepted, duplicates, \
                              rejected, replaced, started_at";

/// Up to `limit` finished imports, newest first; with `before`, only those older than that
/// import (the next page of the history).
#[tracing::instrument(skip(db))]
pub async fn history(db: &Db, before: Option<i64>, limit: i64) -> Result<Vec<ImportRecord>> {
    let sql = format!(
        "SELECT {IMPORT_COLUMNS} FROM imports WHERE finished_at IS NOT NULL AND id < $1
         ORDER BY id DESC LIMIT $2"
    );
    Ok(on_pool!(db, pool => {
        sqlx::query_as(sqlx::AssertSqlSafe(sql))
            .bind(before.unwrap_or(i64::MAX))
            .bind(limit)
            .fetch_all(pool)
            .await?
    }))
}

/// One import by id.
#[tracing::instrument(skip(db))]
pub async fn find_import(db: &Db, id: i64) -> Result<Option<ImportRecord>> {
    let sql = format!("SELECT {IMPORT_COLUMNS} FROM imports WHERE id = $1");
    Ok(on_pool!(db, pool => {
        sqlx::query_as(sqlx::AssertSqlSafe(sql))
            .bind(id)
            .fetch_optional(pool)
            .await?
    }))
}

/// The first `limit` rejected rows of an import, by row number.
#[tracing::instrument(skip(db))]
pub async fn rejects_of(db: &Db, import_id: i64, limit: i64) -> Result<Vec<StoredReject>> {
    let rows: Vec<(i64, String, String)> = on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT row_number, raw_row, reason FROM import_rejects
             WHERE import_id = $1 ORDER BY row_number LIMIT $2",
        )
        .bind(import_id)
        .bind(limit)
        .fetch_all(pool)
        .await?
    });
    Ok(rows
        .into_iter()
        .map(|(row, raw, reason)| StoredReject {
            row: row as u64,
            raw,
            reason,
        })
        .collect())
}
