//! A portable copy of the whole store: every table's rows as JSON lines, read in one snapshot,
//! restorable into an empty database of either backend (SQLite → PostgreSQL is how a farm
//! grows into a group).
//!
//! The file: a header line (format, version, the migrations the database had, the backend, when
//! taken), one line per row (`{"t": table, "r": {column: value}}`, tables in dependency
//! order), and an end line with the row count of every table and the SHA-256 of every line
//! before it. A restore reads the whole file and checks the header, the counts and the hash
//! before it writes anything, then inserts every row in one transaction: a truncated, edited or
//! foreign file changes nothing.
//!
//! Rows are read as JSON by the database itself (`row_to_json` on PostgreSQL, `json_object` on
//! SQLite, reals printed with 17 significant digits so that they round-trip exactly) and
//! written back from JSON (`json_populate_recordset` / `json_each`), so the copy needs no
//! per-table code: [`TABLES`] lists the tables, and a test checks that it and [`CACHES`] list
//! every table the migrations create.

use std::collections::BTreeMap;
use std::io::{BufRead, Write};

use futures_util::TryStreamExt;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::db::{Backend, Db, SqlError};
use crate::error::{Error, Result};
use crate::on_pool;

/// Every stored table, parents before children (the order rows are written and restored in).
pub const TABLES: [&str; 34] = [
    "workers",
    "fields",
    "imports",
    "import_rejects",
    "import_replacements",
    "check_ins",
    "timesheet_spells",
    "worker_field_days",
    "yield_estimates",
    "availability",
    "users",
    "sessions",
    "api_tokens",
    "login_failures",
    "expertise_overrides",
    "worker_skills",
    "fruit_levels",
    "plans",
    "plan_teams",
    "plan_members",
    "plan_fields",
    "plan_absences",
    "plan_moves",
    "runner_splits",
    "settings",
    "minimum_wages",
    "piece_rates",
    "hours_corrections",
    "transport_costs",
    "field_picked_by",
    "transport_comparisons",
    "transport_choices",
    "audit_events",
    "jobs",
];

/// The tables of [`TABLES`] derived from others (`worker_field_days`, the check-ins'
/// aggregate): a backup writes none of their rows and a restore recomputes them from the
/// restored rows in its transaction, so a restored store's aggregate always matches its
/// check-ins (and the file stays as it was before the aggregate existed).
pub const DERIVED: [&str; 1] = ["worker_field_days"];

/// The tables of [`TABLES`] that the migrations fill with defaults (the UK minimum-wage table
/// and the default piece rates, migration 0022): a new database holds their rows and still
/// counts as empty, and a restore replaces them with the backup's.
pub const SEEDED: [&str; 2] = ["minimum_wages", "piece_rates"];

/// The tables left out of a backup altogether: the worker model's kept speed tallies and
/// their state (`db::speed_tallies`), a cache that a restore forgets (rebuilding the
/// aggregate tells it to) and the next model rebuild fills again; and the Season review's
/// finished results (`db::reviews`), which a restore deletes (their keys name the data of
/// the database they were computed on), and the fleet sizings likewise (`fleet_sizings`).
pub const CACHES: [&str; 4] = [
    "speed_tallies",
    "speed_tallies_state",
    "season_reviews",
    "fleet_sizings",
];

/// The `format` of the header line.
const FORMAT: &str = "harvest-backup";
/// The version of the file layout.
const VERSION: u32 = 1;
/// Rows inserted per statement on restore.
const BATCH_ROWS: usize = 500;

/// The first line of a backup.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// Always `harvest-backup`.
    pub format: String,
    /// The file layout's version.
    pub version: u32,
    /// The migrations the database had (their numbers): a restore needs the same.
    pub migrations: Vec<i64>,
    /// `sqlite` or `postgres`.
    pub backend: String,
    /// When the snapshot was taken, RFC 3339 UTC.
    pub taken_at: String,
}

/// One row line.
#[derive(Serialize, Deserialize)]
struct RowLine<'a> {
    t: &'a str,
    #[serde(borrow)]
    r: &'a serde_json::value::RawValue,
}

/// The last line.
#[derive(Serialize, Deserialize)]
struct EndLine {
    end: bool,
    rows: BTreeMap<String, u64>,
    sha256: String,
}

/// What a backup holds, or what a restore wrote.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// The header.
    pub header: Header,
    /// Rows per table, in [`TABLES`] order (tables without rows included).
    pub rows: Vec<(String, u64)>,
}

impl Summary {
    /// Rows in all tables.
    pub fn total_rows(&self) -> u64 {
        self.rows.iter().map(|(_, n)| n).sum()
    }
}

/// The migrations applied to `db`, by number.
async fn migrations(db: &Db) -> Result<Vec<i64>> {
    Ok(on_pool!(db, pool => {
        sqlx::query_scalar("SELECT version FROM _sqlx_migrations WHERE success ORDER BY version")
            .fetch_all(pool)
            .await?
    }))
}

/// The columns of `table` and whether each holds reals, as SQLite declares them.
async fn sqlite_columns(db: &Db, table: &str) -> Result<Vec<(String, bool)>> {
    let Db::Sqlite(pool) = db else {
        return Ok(Vec::new());
    };
    let rows: Vec<(String, String)> =
        sqlx::query_as("SELECT name, type FROM pragma_table_info($1) ORDER BY cid")
            .bind(table)
            .fetch_all(pool)
            .await?;
    Ok(rows
        .into_iter()
        .map(|(name, kind)| {
            let kind = kind.to_ascii_uppercase();
            let real = ["REAL", "FLOA", "DOUB"].iter().any(|k| kind.contains(k));
            (name, real)
        })
        .collect())
}

/// The SQL that reads `table`'s rows as JSON objects, one per row.
async fn select_json(db: &Db, table: &str) -> Result<String> {
    Ok(match db.backend() {
        Backend::Postgres => format!("SELECT row_to_json(t)::text FROM {table} t"),
        Backend::Sqlite => {
            let columns = sqlite_columns(db, table).await?;
            let pairs: Vec<String> = columns
                .iter()
                .map(|(name, real)| {
                    if *real {
                        // 17 significant digits: a double comes back bit for bit.
                        format!(
                            "'{name}', CASE WHEN \"{name}\" IS NULL THEN NULL \
                             ELSE printf('%!.17g', \"{name}\") END"
                        )
                    } else {
                        format!("'{name}', \"{name}\"")
                    }
                })
                .collect();
            format!(
                "SELECT json_object({}) FROM {table} ORDER BY rowid",
                pairs.join(", ")
            )
        }
    })
}

/// Writes a consistent copy of `db` to `out` (every table read in one read-only snapshot, so a
/// running import's transaction is in it whole or not at all), calling `on_row` after each row;
/// `name` names `out` in messages (a full disk says which file it stopped).
#[tracing::instrument(skip_all)]
pub async fn write(
    db: &Db,
    out: &mut impl Write,
    name: &str,
    on_row: &dyn Fn(),
) -> Result<Summary> {
    let header = Header {
        format: FORMAT.into(),
        version: VERSION,
        migrations: migrations(db).await?,
        backend: match db.backend() {
            Backend::Sqlite => "sqlite".into(),
            Backend::Postgres => "postgres".into(),
        },
        taken_at: super::now().text(),
    };
    let mut selects = Vec::with_capacity(TABLES.len());
    for table in TABLES {
        let select = if DERIVED.contains(&table) {
            None
        } else {
            Some(select_json(db, table).await?)
        };
        selects.push((table, select));
    }
    let mut hash = Sha256::new();
    let mut line = |out: &mut dyn Write, text: &str| -> Result<()> {
        hash.update(text.as_bytes());
        hash.update(b"\n");
        writeln!(out, "{text}").map_err(|e| Error::io(name, e))
    };
    line(out, &to_json(&header)?)?;
    let mut counts = Vec::with_capacity(TABLES.len());
    let mut tx = db.begin().await?;
    if let super::Tx::Postgres(transaction) = &mut tx {
        sqlx::query("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ READ ONLY")
            .execute(&mut **transaction)
            .await?;
    }
    for (table, select) in &selects {
        let mut rows = 0u64;
        let Some(select) = select else {
            counts.push(((*table).to_owned(), rows));
            continue;
        };
        let sql = sqlx::AssertSqlSafe(select.clone());
        crate::on_tx!(&mut tx, conn => {
            let mut stream = sqlx::query_scalar::<_, String>(sql).fetch(&mut *conn);
            while let Some(json) = stream.try_next().await? {
                let raw = serde_json::value::RawValue::from_string(json)
                    .map_err(|e| Error::Corrupt(format!("{table}: a row as JSON: {e}")))?;
                line(out, &to_json(&RowLine { t: table, r: &raw })?)?;
                rows += 1;
                on_row();
            }
        });
        counts.push(((*table).to_owned(), rows));
    }
    tx.rollback().await?;
    let end = EndLine {
        end: true,
        rows: counts.iter().cloned().collect(),
        sha256: hex(&hash.finalize()),
    };
    writeln!(out, "{}", to_json(&end)?).map_err(|e| Error::io(name, e))?;
    Ok(Summary {
        header,
        rows: counts,
    })
}

fn to_json<T: Serialize>(value: &T) -> Result<String> {
    serde_json::to_string(value).map_err(|e| Error::Corrupt(e.to_string()))
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Why a file is not a backup this program can restore, as one sentence.
fn refused(name: &str, why: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("{name}: {why}; nothing was restored"))
}

/// What one line of a backup is, once [`Checker::line`] has checked it.
enum Line<'a> {
    /// The header (the first line).
    Header,
    /// A row of one of [`TABLES`].
    Row(&'static str, RowLine<'a>),
    /// The end line: nothing may follow.
    End,
}

/// Checks a backup line by line — the header, every line's table and order, the row counts
/// and the hash — so that [`verify`] and [`restore`] read a file with the same rules, and a
/// restore knows that what it loaded is exactly what was checked.
struct Checker<'n> {
    name: &'n str,
    hash: Sha256,
    header: Option<Header>,
    counts: BTreeMap<&'static str, u64>,
    order: usize,
    line_number: usize,
    ended: bool,
}

impl<'n> Checker<'n> {
    fn new(name: &'n str) -> Checker<'n> {
        Checker {
            name,
            hash: Sha256::new(),
            header: None,
            counts: TABLES.iter().map(|t| (*t, 0)).collect(),
            order: 0,
            line_number: 0,
            ended: false,
        }
    }

    /// Checks the next line, `text`.
    fn line<'a>(&mut self, text: &'a str) -> Result<Line<'a>> {
        let name = self.name;
        self.line_number += 1;
        let line_number = self.line_number;
        if self.ended {
            return Err(refused(name, "has lines after its end"));
        }
        if self.header.is_none() {
            let header: Header = serde_json::from_str(text)
                .ok()
                .filter(|h: &Header| h.format == FORMAT)
                .ok_or_else(|| {
                    refused(
                        name,
                        "is not a harvest backup (its first line is not the header)",
                    )
                })?;
            if header.version != VERSION {
                return Err(refused(
                    name,
                    format!(
                        "is a backup of layout version {}; this harvest reads version {VERSION}",
                        header.version
                    ),
                ));
            }
            self.header = Some(header);
            self.add_to_hash(text);
            return Ok(Line::Header);
        }
        if let Ok(row) = serde_json::from_str::<RowLine<'_>>(text) {
            let Some(position) = TABLES.iter().position(|t| *t == row.t) else {
                return Err(refused(
                    name,
                    format!("line {line_number} names an unknown table {:?}", row.t),
                ));
            };
            if position < self.order {
                return Err(refused(
                    name,
                    format!("line {line_number}: table {} out of order", row.t),
                ));
            }
            self.order = position;
            *self.counts.entry(TABLES[position]).or_default() += 1;
            self.add_to_hash(text);
            return Ok(Line::Row(TABLES[position], row));
        }
        let end: EndLine = serde_json::from_str(text).map_err(|_| {
            refused(
                name,
                format!("line {line_number} is neither a row nor the end"),
            )
        })?;
        if end.sha256 != hex(&std::mem::take(&mut self.hash).finalize()) {
            return Err(refused(
                name,
                "was changed after it was written (its checksum does not match)",
            ));
        }
        let read: BTreeMap<String, u64> = self
            .counts
            .iter()
            .map(|(t, n)| ((*t).to_owned(), *n))
            .collect();
        if !end.end || end.rows != read {
            return Err(refused(
                name,
                "holds other row counts than its end line says",
            ));
        }
        self.ended = true;
        Ok(Line::End)
    }

    fn add_to_hash(&mut self, text: &str) {
        self.hash.update(text.as_bytes());
        self.hash.update(b"\n");
    }

    /// What the file holds, once its end line has been checked.
    fn finish(self) -> Result<Summary> {
        let Some(header) = self.header else {
            return Err(refused(self.name, "is empty"));
        };
        if !self.ended {
            return Err(refused(self.name, "is truncated (it has no end line)"));
        }
        Ok(Summary {
            header,
            rows: TABLES
                .iter()
                .map(|t| ((*t).to_owned(), self.counts[t]))
                .collect(),
        })
    }
}

/// The first column of `row` whose text holds a NUL character, if any.
fn column_with_nul(row: &RowLine<'_>) -> Option<String> {
    if !row.r.get().contains("\\u0000") {
        return None;
    }
    let columns: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(row.r.get()).ok()?;
    columns
        .into_iter()
        .find(|(_, value)| value.as_str().is_some_and(|text| text.contains('\0')))
        .map(|(column, _)| column)
}

/// Reads the lines of `input` for a [`Checker`], refusing a file that cannot be read.
fn read_lines<'a>(
    name: &'a str,
    input: impl BufRead + 'a,
) -> impl Iterator<Item = Result<String>> + 'a {
    input
        .lines()
        .map(move |line| line.map_err(|e| refused(name, format!("cannot be read ({e})"))))
}

/// Reads a whole backup and checks it — the header, every line's table, the row counts and
/// the hash — without writing anything. `name` names the file in messages.
pub fn verify(name: &str, input: impl BufRead) -> Result<Summary> {
    let mut checker = Checker::new(name);
    for text in read_lines(name, input) {
        checker.line(&text?)?;
    }
    checker.finish()
}

/// The rows stored in each of [`TABLES`], in its order.
pub async fn table_rows(db: &Db) -> Result<Vec<(String, u64)>> {
    let mut rows = Vec::with_capacity(TABLES.len());
    for table in TABLES {
        // The table name comes from the constant list, never from input.
        let sql = sqlx::AssertSqlSafe(format!("SELECT COUNT(*) FROM {table}"));
        let count: i64 = on_pool!(db, pool => sqlx::query_scalar(sql).fetch_one(pool).await?);
        rows.push((table.to_owned(), u64::try_from(count).unwrap_or(0)));
    }
    Ok(rows)
}

/// Rows stored in all of [`TABLES`] but the [`SEEDED`] ones: what makes a database not empty.
pub async fn stored_rows(db: &Db) -> Result<u64> {
    Ok(table_rows(db)
        .await?
        .iter()
        .filter(|(table, _)| !SEEDED.contains(&table.as_str()))
        .map(|(_, n)| n)
        .sum())
}

/// Restores a backup that [`verify`] accepted (`input` is the same file read again) into
/// `db`, in one transaction. `db` must have the backup's migrations and no rows but the
/// [`SEEDED`] defaults, which it replaces, unless `force`, which deletes every stored row
/// first (in the same transaction). The lines loaded
/// are checked again as they are read, and the transaction commits only when they are
/// exactly what [`verify`] accepted (`checked`): a file that changed, or a pipe that cannot
/// be read twice, changes nothing. A row that the database cannot store (PostgreSQL's text
/// holds no NUL character, which SQLite's does) is named by its line and table.
#[tracing::instrument(skip_all)]
pub async fn restore(
    db: &Db,
    name: &str,
    checked: &Summary,
    input: impl BufRead,
    force: bool,
    on_row: &dyn Fn(),
) -> Result<()> {
    let have = migrations(db).await?;
    if have != checked.header.migrations {
        return Err(refused(
            name,
            format!(
                "was taken with migrations {:?}, and this database has {:?}: restore it with the harvest that made it",
                checked.header.migrations, have
            ),
        ));
    }
    let stored = stored_rows(db).await?;
    if stored > 0 && !force {
        return Err(refused(
            name,
            format!(
                "the database is not empty ({stored} rows); restore into an empty one, or give --force to replace everything in it"
            ),
        ));
    }
    let mut tx = db.begin().await?;
    let emptied: &[&str] = if force { &TABLES } else { &SEEDED };
    for table in emptied.iter().rev() {
        let sql = sqlx::AssertSqlSafe(format!("DELETE FROM {table}"));
        crate::on_tx!(&mut tx, conn => {
            sqlx::query(sql).execute(&mut *conn).await?;
        });
    }
    let mut inserts: BTreeMap<&str, String> = BTreeMap::new();
    for table in TABLES.iter().filter(|t| !DERIVED.contains(t)) {
        inserts.insert(table, insert_json(db, table).await?);
    }
    let mut batch: Vec<String> = Vec::with_capacity(BATCH_ROWS);
    let mut batch_table: Option<&'static str> = None;
    let mut checker = Checker::new(name);
    for text in read_lines(name, input) {
        let text = text?;
        let Line::Row(table, row) = checker.line(&text)? else {
            continue;
        };
        if db.backend() == Backend::Postgres
            && let Some(column) = column_with_nul(&row)
        {
            return Err(refused(
                name,
                format!(
                    "line {} ({table}, column {column}) holds a NUL character, which PostgreSQL cannot store; remove it from the source database",
                    checker.line_number
                ),
            ));
        }
        if DERIVED.contains(&table) {
            // Recomputed below from the restored rows, never taken from the file.
            on_row();
            continue;
        }
        if batch_table != Some(table) || batch.len() == BATCH_ROWS {
            if let Some(previous) = batch_table {
                insert_batch(&mut tx, &inserts[previous], &batch).await?;
            }
            batch.clear();
            batch_table = Some(table);
        }
        batch.push(row.r.get().to_owned());
        on_row();
    }
    if checker.finish()? != *checked {
        return Err(refused(
            name,
            "is not the file that was checked (it changed, or could not be read twice)",
        ));
    }
    if let Some(table) = batch_table {
        insert_batch(&mut tx, &inserts[table], &batch).await?;
    }
    super::field_days::rebuild_in(&mut tx).await?;
    super::speed_tallies::changed_from(&mut tx, None).await?;
    crate::on_tx!(&mut tx, conn => {
        sqlx::query("DELETE FROM season_reviews").execute(&mut *conn).await?;
        sqlx::query("DELETE FROM fleet_sizings").execute(&mut *conn).await?;
    });
    if let super::Tx::Postgres(transaction) = &mut tx {
        // Serial ids continue after the restored rows.
        let serials: Vec<(String, String)> = sqlx::query_as(
            "SELECT table_name::text, column_name::text FROM information_schema.columns
             WHERE table_schema = current_schema() AND column_default LIKE 'nextval(%'",
        )
        .fetch_all(&mut **transaction)
        .await?;
        for (table, column) in serials {
            let sql = sqlx::AssertSqlSafe(format!(
                "SELECT setval(pg_get_serial_sequence('{table}', '{column}'),
                               GREATEST(COALESCE(MAX({column}), 0), 1), MAX({column}) IS NOT NULL)
                 FROM {table}"
            ));
            sqlx::query(sql).execute(&mut **transaction).await?;
        }
    }
    tx.commit().await
}

/// The SQL that inserts a JSON array of `table`'s rows.
async fn insert_json(db: &Db, table: &str) -> Result<String> {
    Ok(match db.backend() {
        Backend::Postgres => {
            format!(
                "INSERT INTO {table} SELECT * FROM json_populate_recordset(NULL::{table}, $1::json)"
            )
        }
        Backend::Sqlite => {
            let columns = sqlite_columns(db, table).await?;
            let names: Vec<String> = columns.iter().map(|(n, _)| format!("\"{n}\"")).collect();
            let values: Vec<String> = columns
                .iter()
                .map(|(n, _)| format!("json_extract(value, '$.{n}')"))
                .collect();
            format!(
                "INSERT INTO {table} ({}) SELECT {} FROM json_each($1)",
                names.join(", "),
                values.join(", ")
            )
        }
    })
}

async fn insert_batch(tx: &mut super::Tx, sql: &str, rows: &[String]) -> Result<()> {
    if rows.is_empty() {
        return Ok(());
    }
    let array = format!("[{}]", rows.join(","));
    let sql = sqlx::AssertSqlSafe(sql.to_owned());
    let done: std::result::Result<_, SqlError> = crate::on_tx!(tx, conn => {
        sqlx::query(sql).bind(array).execute(&mut *conn).await.map(|_| ())
    });
    done.map_err(|e| {
        Error::Invalid(format!(
            "a row could not be restored: {e}; nothing was restored"
        ))
    })
}

/// The tables the migrations created, by name (for the test that [`TABLES`] and [`CACHES`]
/// list them all).
pub async fn created_tables(db: &Db) -> Result<Vec<String>> {
    let mut names: Vec<String> = match db {
        Db::Sqlite(pool) => {
            sqlx::query_scalar(
                "SELECT name FROM sqlite_master WHERE type = 'table'
                 AND name NOT LIKE 'sqlite_%' AND name <> '_sqlx_migrations'",
            )
            .fetch_all(pool)
            .await?
        }
        Db::Postgres(pool) => {
            sqlx::query_scalar(
                "SELECT table_name::text FROM information_schema.tables
                 WHERE table_schema = current_schema() AND table_type = 'BASE TABLE'
                 AND table_name <> '_sqlx_migrations'",
            )
            .fetch_all(pool)
            .await?
        }
    };
    names.sort();
    Ok(names)
}
