//! Storing one imported file: its import record, its rejects and its rows, all in one
//! transaction, so that a crash or kill part-way leaves nothing of the file behind.
//!
//! Identical rows are recognised (by the tables' natural keys) and counted as duplicates, so
//! a re-run changes nothing. With `replace`, the stored rows of every date (or week) the file
//! covers are deleted before its first row of that date lands, and the deletion is recorded in
//! `import_replacements`.
//!
//! Check-ins also keep `worker_field_days` (`db::field_days`) in the same transaction: the
//! trays a file stored are added to their worker × field × date rows (a `--replace` first
//! deletes its dates' rows), so the aggregate never differs from the check-ins. On PostgreSQL the file's check-ins are first copied (`COPY … FROM STDIN`) into a
//! temporary staging table and then inserted with one `INSERT … SELECT`, 20,000 rows at a time.
//!
//! One job in one file (about 680 lines): every part of [`ImportWriter`] writes into the one
//! transaction of one file and keeps its counts, its replaced dates and its aggregate sums;
//! apart, those would be passed between files row by row.

use std::collections::{BTreeMap, HashMap, HashSet};

use chrono::NaiveDate;
use importers::{
    CheckIn, FieldRecord, LONGEST_SPELL_S, TimesheetSpell, WorkerListEntry, YieldEstimate,
};
use sqlx::QueryBuilder;

use super::{ImportSummary, NewImport, StoredReject};
use crate::db::audit::{self, Action, NewEvent};
use crate::db::field_days::{self, Key, Sums};
use crate::db::speed_tallies;
use crate::db::{Db, Tx};
use crate::error::Result;
use crate::on_tx;

/// Rows buffered before one multi-row insert: 1,000 rows × 6 values stays well inside both
/// backends' limit on bound parameters.
const BATCH_ROWS: usize = 1000;

/// Check-ins buffered before one `COPY` into the staging table (PostgreSQL).
const COPY_ROWS: usize = 20_000;

/// One file being stored. Feed it rows, then [`ImportWriter::finish`] commits (or, for a dry
/// run, rolls back) everything at once. Dropping it without finishing stores nothing.
pub struct ImportWriter {
    tx: Tx,
    import_id: i64,
    replace: bool,
    actor: String,
    summary: ImportSummary,
    known_workers: HashSet<String>,
    known_fields: HashSet<String>,
    replaced: BTreeMap<NaiveDate, u64>,
    check_ins: Vec<CheckIn>,
    /// Rows buffered before a flush: [`BATCH_ROWS`], or [`COPY_ROWS`] on PostgreSQL.
    batch_rows: usize,
    /// SQLite: the sums of the check-ins stored, per key, added to `worker_field_days` at the
    /// end …
    new_sums: HashMap<Key, Sums>,
    /// … but for the keys of a batch whose stored rows could not be told apart from its
    /// duplicates, recomputed from the check-ins instead.
    touched: HashSet<Key>,
    /// Whether the staging table exists (PostgreSQL) …
    staging: bool,
    /// … and the check-ins of the batch copied into it.
    staged: u64,
    /// The earliest date whose check-ins were written or replaced …
    earliest_check_in: Option<NaiveDate>,
    /// … and whether a field's fruit changed: what the kept speed tallies must forget
    /// (`db::speed_tallies`).
    fruit_changed: bool,
}

impl ImportWriter {
    /// Opens the transaction and records the import.
    #[tracing::instrument(skip(db))]
    pub async fn begin(db: &Db, new: NewImport) -> Result<ImportWriter> {
        let mut tx = db.begin().await?;
        let started_at = crate::db::now().text_ms();
        let import_id: i64 = on_tx!(&mut tx, conn => {
            sqlx::query_scalar(
                "INSERT INTO imports (file_name, sha256, kind, replace, started_at)
                 VALUES ($1, $2, $3, $4, $5) RETURNING id",
            )
            .bind(&new.file_name)
            .bind(&new.sha256)
            .bind(new.kind.as_str())
            .bind(new.replace)
            .bind(&started_at)
            .fetch_one(conn)
            .await?
        });
        Ok(ImportWriter {
            tx,
            import_id,
            replace: new.replace,
            actor: new.actor,
            summary: ImportSummary {
                file: new.file_name,
                kind: new.kind,
                import_id: Some(import_id),
                already_imported: false,
                rows_read: 0,
                accepted: 0,
                duplicates: 0,
                rejected: 0,
                replaced: 0,
                rejects: Vec::new(),
                read_as: None,
            },
            known_workers: HashSet::new(),
            known_fields: HashSet::new(),
            replaced: BTreeMap::new(),
            batch_rows: match db {
                Db::Sqlite(_) => BATCH_ROWS,
                Db::Postgres(_) => COPY_ROWS,
            },
            check_ins: Vec::new(),
            new_sums: HashMap::new(),
            touched: HashSet::new(),
            staging: false,
            staged: 0,
            earliest_check_in: None,
            fruit_changed: false,
        })
    }

    /// Records a row that could not be read.
    pub async fn reject(&mut self, reject: StoredReject) -> Result<()> {
        self.summary.rows_read += 1;
        self.summary.rejected += 1;
        on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO import_rejects (import_id, row_number, raw_row, reason)
                 VALUES ($1, $2, $3, $4)",
            )
            .bind(self.import_id)
            .bind(reject.row as i64)
            .bind(&reject.raw)
            .bind(&reject.reason)
            .execute(conn)
            .await?;
        });
        self.summary.rejects.push(reject);
        Ok(())
    }

    /// Buffers one tray check-in; rows are written a batch at a time.
    pub async fn check_in(&mut self, check_in: CheckIn) -> Result<()> {
        self.summary.rows_read += 1;
        self.check_ins.push(check_in);
        if self.check_ins.len() >= self.batch_rows {
            self.flush_check_ins().await?;
        }
        Ok(())
    }

    async fn flush_check_ins(&mut self) -> Result<()> {
        if self.check_ins.is_empty() {
            return Ok(());
        }
        let batch = std::mem::take(&mut self.check_ins);
        self.earliest_check_in = batch
            .iter()
            .map(|c| c.date)
            .chain(self.earliest_check_in)
            .min();
        let new_workers = unseen(&mut self.known_workers, batch.iter().map(|c| &c.worker_id));
        let new_fields = unseen(&mut self.known_fields, batch.iter().map(|c| &c.field_id));
        self.ensure("INSERT INTO workers (id) ", &new_workers)
            .await?;
        self.ensure("INSERT INTO fields (id) ", &new_fields).await?;
        if self.replace {
            for date in batch.iter().map(|c| c.date) {
                if !self.replaced.contains_key(&date) {
                    self.replace_date(date, "DELETE FROM check_ins WHERE date = $1")
                        .await?;
                    field_days::forget_date(&mut self.tx, date).await?;
                }
            }
        }
        let import_id = self.import_id;
        match &mut self.tx {
            // SQLite: one multi-row VALUES statement, prepared once per batch size (sqlx keeps
            // it), in the import's one transaction.
            Tx::Sqlite(tx) => {
                // A batch holds a few dates: each is written as text once (as sqlx writes a
                // date, `YYYY-MM-DD`), not once per row.
                let mut dates: Vec<(NaiveDate, String)> = Vec::new();
                for check_in in &batch {
                    if !dates.iter().any(|(d, _)| *d == check_in.date) {
                        dates.push((check_in.date, check_in.date.format("%F").to_string()));
                    }
                }
                let text_of = |date: NaiveDate| {
                    dates
                        .iter()
                        .find(|(d, _)| *d == date)
                        .map_or("", |(_, text)| text.as_str())
                };
                let mut insert = QueryBuilder::new(
                    "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id) ",
                );
                insert.push_values(&batch, |mut row, check_in| {
                    row.push_bind(&check_in.worker_id)
                        .push_bind(&check_in.field_id)
                        .push_bind(text_of(check_in.date))
                        .push_bind(check_in.time_s as i32)
                        .push_bind(i64::from(check_in.weight_g))
                        .push_bind(import_id);
                });
                insert.push(" ON CONFLICT DO NOTHING");
                let done = insert.build().execute(&mut **tx).await?;
                let stored = done.rows_affected();
                self.summary.accepted += stored;
                self.summary.duplicates += batch.len() as u64 - stored;
                if stored == batch.len() as u64 {
                    add_sums(&mut self.new_sums, &batch);
                } else if stored > 0 {
                    // Some rows were duplicates. The stored ones took the rowids after the
                    // largest stored before (SQLite's rule without AUTOINCREMENT), so they are
                    // the `stored` ids up to the last insert's: read back and summed. Should
                    // that range not hold exactly them, their keys are recomputed instead.
                    let last = done.last_insert_rowid();
                    let rows: Vec<(String, String, NaiveDate, i32, i64)> = sqlx::query_as(
                        "SELECT worker_id, field_id, date, time_s, weight_g FROM check_ins
                         WHERE id > $1 AND id <= $2 AND import_id = $3 ORDER BY id",
                    )
                    .bind(last - stored as i64)
                    .bind(last)
                    .bind(import_id)
                    .fetch_all(&mut **tx)
                    .await?;
                    if rows.len() as u64 == stored {
                        let rows: Vec<CheckIn> = rows
                            .into_iter()
                            .map(|(worker_id, field_id, date, time_s, weight_g)| CheckIn {
                                worker_id,
                                field_id,
                                date,
                                time_s: time_s as u32,
                                weight_g: weight_g as u32,
                            })
                            .collect();
                        add_sums(&mut self.new_sums, &rows);
                    } else {
                        for check_in in &batch {
                            self.touched.insert((
                                check_in.worker_id.clone(),
                                check_in.field_id.clone(),
                                check_in.date,
                            ));
                        }
                    }
                }
            }
            // PostgreSQL: the batch is copied into the staging table (text format), then goes
            // into check_ins in one statement ([`ImportWriter::store_staged`]).
            Tx::Postgres(tx) => {
                if !self.staging {
                    self.staging = true;
                    sqlx::query(
                        "CREATE TEMP TABLE IF NOT EXISTS staged_check_ins (
                             worker_id TEXT NOT NULL, field_id TEXT NOT NULL, date DATE NOT NULL,
                             time_s INTEGER NOT NULL, weight_g BIGINT NOT NULL
                         ) ON COMMIT DROP",
                    )
                    .persistent(false)
                    .execute(&mut **tx)
                    .await?;
                }
                let mut text = String::with_capacity(batch.len() * 40);
                for check_in in &batch {
                    use std::fmt::Write as _;
                    copy_text(&mut text, &check_in.worker_id);
                    text.push('\t');
                    copy_text(&mut text, &check_in.field_id);
                    let _ = writeln!(
                        text,
                        "\t{}\t{}\t{}",
                        check_in.date, check_in.time_s, check_in.weight_g
                    );
                }
                let mut copy = tx
                    .copy_in_raw(
                        "COPY staged_check_ins (worker_id, field_id, date, time_s, weight_g) FROM STDIN",
                    )
                    .await?;
                copy.send(text.into_bytes()).await?;
                self.staged = copy.finish().await?;
                self.store_staged().await?;
            }
        }
        self.check_ins = batch;
        self.check_ins.clear();
        Ok(())
    }

    /// Moves the staged batch (PostgreSQL) into check_ins in one statement and brings
    /// `worker_field_days` up to date with it; identical rows (stored before, or twice in the
    /// file) are counted as duplicates. The statement's trigger checks that the batch's
    /// workers, fields and import exist, once for the batch (migration 0017).
    async fn store_staged(&mut self) -> Result<()> {
        let Tx::Postgres(tx) = &mut self.tx else {
            return Ok(());
        };
        if self.staged == 0 {
            return Ok(());
        }
        let stored = sqlx::query(
            "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
             SELECT worker_id, field_id, date, time_s, weight_g, $1 FROM staged_check_ins
             ON CONFLICT DO NOTHING",
        )
        .persistent(false)
        .bind(self.import_id)
        .execute(&mut **tx)
        .await?
        .rows_affected();
        field_days::merge_staged(&mut self.tx, stored == self.staged).await?;
        let Tx::Postgres(tx) = &mut self.tx else {
            return Ok(());
        };
        sqlx::query("TRUNCATE staged_check_ins")
            .persistent(false)
            .execute(&mut **tx)
            .await?;
        self.summary.accepted += stored;
        self.summary.duplicates += self.staged - stored;
        self.staged = 0;
        Ok(())
    }

    /// Stores the estimate, or counts it as a duplicate when the same one is stored; a
    /// different estimate for the same field and date is a reject unless replacing.
    pub async fn yield_estimate(&mut self, row: u64, estimate: YieldEstimate) -> Result<()> {
        let new_fields = unseen(&mut self.known_fields, [&estimate.field_id]);
        self.ensure("INSERT INTO fields (id) ", &new_fields).await?;
        if self.replace {
            self.replace_date(estimate.date, "DELETE FROM yield_estimates WHERE date = $1")
                .await?;
        }
        let import_id = self.import_id;
        let stored = on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO yield_estimates (date, field_id, estimated_yield_g, team_leader, import_id)
                 VALUES ($1, $2, $3, $4, $5) ON CONFLICT DO NOTHING",
            )
            .bind(estimate.date)
            .bind(&estimate.field_id)
            .bind(estimate.estimated_yield_g as i64)
            .bind(&estimate.team_leader)
            .bind(import_id)
            .execute(&mut *conn)
            .await?
            .rows_affected()
        });
        if stored == 1 {
            self.summary.rows_read += 1;
            self.summary.accepted += 1;
            return Ok(());
        }
        let existing: (i64, Option<String>) = on_tx!(&mut self.tx, conn => {
            sqlx::query_as(
                "SELECT estimated_yield_g, team_leader FROM yield_estimates
                 WHERE date = $1 AND field_id = $2",
            )
            .bind(estimate.date)
            .bind(&estimate.field_id)
            .fetch_one(conn)
            .await?
        });
        let identical = existing
            == (
                estimate.estimated_yield_g as i64,
                estimate.team_leader.clone(),
            );
        self.already_stored(row, identical, || {
            format!(
                "field {} already has a different estimate for {} ({} kg); import with --replace to swap it",
                estimate.field_id,
                estimate.date,
                existing.0 as f64 / 1000.0
            )
        })
        .await
    }

    /// Stores one line of a weekly worker list (creating or naming the worker).
    pub async fn worker_list_entry(&mut self, row: u64, entry: WorkerListEntry) -> Result<()> {
        on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO workers (id, name) VALUES ($1, $2)
                 ON CONFLICT (id) DO UPDATE SET name = COALESCE(excluded.name, workers.name)",
            )
            .bind(&entry.worker_id)
            .bind(&entry.name)
            .execute(conn)
            .await?;
        });
        self.known_workers.insert(entry.worker_id.clone());
        if self.replace {
            self.replace_date(
                entry.week_start,
                "DELETE FROM availability WHERE week_start = $1",
            )
            .await?;
        }
        let import_id = self.import_id;
        let stored = on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO availability (worker_id, week_start, available, import_id)
                 VALUES ($1, $2, $3, $4) ON CONFLICT DO NOTHING",
            )
            .bind(&entry.worker_id)
            .bind(entry.week_start)
            .bind(entry.available)
            .bind(import_id)
            .execute(conn)
            .await?
            .rows_affected()
        });
        if stored == 1 {
            self.summary.rows_read += 1;
            self.summary.accepted += 1;
            return Ok(());
        }
        let available: bool = on_tx!(&mut self.tx, conn => {
            sqlx::query_scalar(
                "SELECT available FROM availability WHERE worker_id = $1 AND week_start = $2",
            )
            .bind(&entry.worker_id)
            .bind(entry.week_start)
            .fetch_one(conn)
            .await?
        });
        self.already_stored(row, available == entry.available, || {
            let listed = if available { "available" } else { "unavailable" };
            format!(
                "worker {} is already listed as {listed} for the week of {}; import with --replace to swap the list",
                entry.worker_id, entry.week_start
            )
        })
        .await
    }

    /// Counts a row whose key was already stored: a duplicate when the stored row is
    /// identical, otherwise a reject with `reason` (a different value needs `--replace`).
    /// Stores one spell of a time clock's export. Refused row by row with the reason: a
    /// worker the farm's lists do not know, a spell overlapping one stored for the same worker
    /// and day (from this file or an earlier one; an identical one is a duplicate), and a day
    /// that would pass [`LONGEST_SPELL_S`]. With `replace`, the date's stored spells go first.
    pub async fn timesheet(&mut self, row: u64, spell: TimesheetSpell) -> Result<()> {
        let refused = |reason: String| StoredReject {
            row,
            raw: String::new(),
            reason,
        };
        if !self.known_workers.contains(&spell.worker_id) {
            let known: bool = on_tx!(&mut self.tx, conn => {
                sqlx::query_scalar("SELECT EXISTS (SELECT 1 FROM workers WHERE id = $1)")
                    .bind(&spell.worker_id)
                    .fetch_one(conn)
                    .await?
            });
            if !known {
                let reason = format!(
                    "worker {} is on no worker list or check-in: import the worker list first",
                    spell.worker_id
                );
                return self.reject(refused(reason)).await;
            }
            self.known_workers.insert(spell.worker_id.clone());
        }
        if self.replace {
            self.replace_date(spell.date, "DELETE FROM timesheet_spells WHERE date = $1")
                .await?;
        }
        let stored: Vec<(i32, i32, i32)> = on_tx!(&mut self.tx, conn => {
            sqlx::query_as(
                "SELECT clock_in_s, clock_out_s, break_min FROM timesheet_spells
                 WHERE worker_id = $1 AND date = $2 ORDER BY clock_in_s",
            )
            .bind(&spell.worker_id)
            .bind(spell.date)
            .fetch_all(conn)
            .await?
        });
        let stored: Vec<(u32, u32, u32)> = stored
            .into_iter()
            .map(|(i, o, b)| (i as u32, o as u32, b as u32))
            .collect();
        let this = (spell.clock_in_s, spell.clock_out_s, spell.break_min);
        if stored.contains(&this) {
            return self.already_stored(row, true, String::new).await;
        }
        let clock = |s: u32| format!("{}:{:02}", s / 3600, s / 60 % 60);
        if let Some(&(i, o, _)) = stored
            .iter()
            .find(|&&(i, o, _)| i < spell.clock_out_s && spell.clock_in_s < o)
        {
            let reason = format!(
                "worker {}'s spell from {} to {} on {} overlaps the one stored from {} to {}; \
                 import with --replace to swap the day's spells",
                spell.worker_id,
                clock(spell.clock_in_s),
                clock(spell.clock_out_s),
                spell.date,
                clock(i),
                clock(o)
            );
            return self.reject(refused(reason)).await;
        }
        let day_s: u32 = stored.iter().map(|&(i, o, _)| o - i).sum::<u32>()
            + (spell.clock_out_s - spell.clock_in_s);
        if day_s > LONGEST_SPELL_S {
            let reason = format!(
                "worker {}'s day on {} would be {} long with the spell from {} to {}, more than 16 hours",
                spell.worker_id,
                spell.date,
                clock(day_s),
                clock(spell.clock_in_s),
                clock(spell.clock_out_s)
            );
            return self.reject(refused(reason)).await;
        }
        let import_id = self.import_id;
        on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO timesheet_spells
                     (worker_id, date, clock_in_s, clock_out_s, break_min, import_id)
                 VALUES ($1, $2, $3, $4, $5, $6)",
            )
            .bind(&spell.worker_id)
            .bind(spell.date)
            .bind(spell.clock_in_s as i32)
            .bind(spell.clock_out_s as i32)
            .bind(spell.break_min as i32)
            .bind(import_id)
            .execute(conn)
            .await?;
        });
        self.summary.rows_read += 1;
        self.summary.accepted += 1;
        Ok(())
    }

    async fn already_stored(
        &mut self,
        row: u64,
        identical: bool,
        reason: impl FnOnce() -> String,
    ) -> Result<()> {
        if identical {
            self.summary.rows_read += 1;
            self.summary.duplicates += 1;
            return Ok(());
        }
        let reject = StoredReject {
            row,
            raw: String::new(),
            reason: reason(),
        };
        self.reject(reject).await
    }

    /// Stores a field of the field map: new fields are added, known ones updated (a field
    /// first seen in check-ins gets its fruit and stops needing review); an unchanged field
    /// counts as a duplicate.
    pub async fn field(&mut self, field: FieldRecord) -> Result<()> {
        self.summary.rows_read += 1;
        self.known_fields.insert(field.id.clone());
        let stations = crate::db::join_stations(&field.stations);
        type Stored = (
            Option<String>,
            Option<String>,
            Option<String>,
            Option<i32>,
            Option<f64>,
            Option<f64>,
            Option<String>,
            bool,
        );
        let wanted: Stored = (
            field.name.clone(),
            Some(field.fruit.as_str().to_owned()),
            field.team_leader.clone(),
            Some(field.rows as i32),
            Some(field.row_length_m),
            Some(field.row_spacing_m),
            Some(stations),
            false,
        );
        let existing: Option<Stored> = on_tx!(&mut self.tx, conn => {
            sqlx::query_as(
                "SELECT name, fruit, team_leader, rows, row_length_m, row_spacing_m, stations, needs_review
                 FROM fields WHERE id = $1",
            )
            .bind(&field.id)
            .fetch_optional(conn)
            .await?
        });
        if existing.as_ref() == Some(&wanted) {
            self.summary.duplicates += 1;
            return Ok(());
        }
        // A known field's trays count for its new fruit (or for a fruit at last).
        self.fruit_changed |= existing.is_some_and(|existing| existing.1 != wanted.1);
        on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "INSERT INTO fields (id, name, fruit, team_leader, rows, row_length_m, row_spacing_m, stations, needs_review)
                 VALUES ($1, $2, $3, $4, $5, $6, $7, $8, FALSE)
                 ON CONFLICT (id) DO UPDATE SET name = excluded.name, fruit = excluded.fruit,
                     team_leader = excluded.team_leader, rows = excluded.rows,
                     row_length_m = excluded.row_length_m, row_spacing_m = excluded.row_spacing_m,
                     stations = excluded.stations, needs_review = FALSE",
            )
            .bind(&field.id)
            .bind(&wanted.0)
            .bind(&wanted.1)
            .bind(&wanted.2)
            .bind(wanted.3)
            .bind(wanted.4)
            .bind(wanted.5)
            .bind(&wanted.6)
            .execute(conn)
            .await?;
        });
        self.summary.accepted += 1;
        Ok(())
    }

    /// Writes what is buffered, completes the import record and commits — or, for a dry run,
    /// rolls everything back and reports what would have happened.
    pub async fn finish(mut self, dry_run: bool) -> Result<ImportSummary> {
        self.flush_check_ins().await?;
        if !dry_run {
            let touched = std::mem::take(&mut self.touched);
            let mut new_sums = std::mem::take(&mut self.new_sums);
            new_sums.retain(|key, _| !touched.contains(key));
            field_days::merge(&mut self.tx, &new_sums).await?;
            field_days::refresh(&mut self.tx, &touched).await?;
            let stored = self.summary.accepted + self.summary.replaced > 0;
            if self.fruit_changed {
                speed_tallies::changed_from(&mut self.tx, None).await?;
            } else if let Some(earliest) = self.earliest_check_in.filter(|_| stored) {
                speed_tallies::changed_from(&mut self.tx, Some(earliest)).await?;
            }
        }
        let import_id = self.import_id;
        for (date, rows) in &self.replaced {
            on_tx!(&mut self.tx, conn => {
                sqlx::query("INSERT INTO import_replacements (import_id, date, rows) VALUES ($1, $2, $3)")
                    .bind(import_id)
                    .bind(*date)
                    .bind(*rows as i64)
                    .execute(conn)
                    .await?;
            });
        }
        let summary = &self.summary;
        on_tx!(&mut self.tx, conn => {
            sqlx::query(
                "UPDATE imports SET rows_read = $1, accepted = $2, duplicates = $3, rejected = $4,
                     replaced = $5, finished_at = $6 WHERE id = $7",
            )
            .bind(summary.rows_read as i64)
            .bind(summary.accepted as i64)
            .bind(summary.duplicates as i64)
            .bind(summary.rejected as i64)
            .bind(summary.replaced as i64)
            .bind(crate::db::now().text_ms())
            .bind(import_id)
            .execute(conn)
            .await?;
        });
        if !dry_run {
            let replaced = if self.replace {
                format!(", {} stored rows replaced", summary.replaced)
            } else {
                String::new()
            };
            let event = NewEvent {
                login: &self.actor,
                action: if self.replace {
                    Action::Replace
                } else {
                    Action::Import
                },
                subject: audit::import_subject(import_id),
                detail: format!(
                    "{} ({}): {} rows read, {} stored, {} duplicates, {} rejected{replaced}",
                    summary.file,
                    summary.kind,
                    summary.rows_read,
                    summary.accepted,
                    summary.duplicates,
                    summary.rejected
                ),
            };
            audit::record_in(&mut self.tx, &event).await?;
        }
        let mut summary = self.summary;
        if dry_run {
            self.tx.rollback().await?;
            summary.import_id = None;
        } else {
            self.tx.commit().await?;
        }
        Ok(summary)
    }

    /// Deletes the stored rows of `date` the first time the file mentions it (replace mode).
    async fn replace_date(&mut self, date: NaiveDate, delete: &'static str) -> Result<()> {
        if self.replaced.contains_key(&date) {
            return Ok(());
        }
        let deleted = on_tx!(&mut self.tx, conn => {
            sqlx::query(delete).bind(date).execute(conn).await?.rows_affected()
        });
        self.replaced.insert(date, deleted);
        self.summary.replaced += deleted;
        Ok(())
    }

    /// Creates the workers (new employees) or fields the database does not know yet; `insert`
    /// names the table and its id column. A field created so has no fruit and is flagged for
    /// review (the column's default): its rows are kept and count for speeds once someone sets
    /// the fruit.
    async fn ensure(&mut self, insert: &'static str, ids: &[String]) -> Result<()> {
        for chunk in ids.chunks(BATCH_ROWS) {
            on_tx!(&mut self.tx, conn => {
                let mut query = QueryBuilder::new(insert);
                query.push_values(chunk, |mut row, id| {
                    row.push_bind(id);
                });
                query.push(" ON CONFLICT (id) DO NOTHING");
                query.build().execute(conn).await?;
            });
        }
        Ok(())
    }
}

/// Adds every check-in of `batch` (all of them stored) to the sums of its key; a run of one
/// key's rows costs one look-up.
fn add_sums(sums: &mut HashMap<Key, Sums>, batch: &[CheckIn]) {
    let mut rest = batch;
    while let Some((first, _)) = rest.split_first() {
        let run = rest
            .iter()
            .take_while(|c| {
                c.date == first.date
                    && c.worker_id == first.worker_id
                    && c.field_id == first.field_id
            })
            .count();
        let key = (first.worker_id.clone(), first.field_id.clone(), first.date);
        let mut run_sums = Sums::of(first.time_s, first.weight_g);
        for check_in in &rest[1..run] {
            run_sums.add(check_in.time_s, check_in.weight_g);
        }
        sums.entry(key)
            .and_modify(|s| s.join(&run_sums))
            .or_insert(run_sums);
        rest = &rest[run..];
    }
}

/// `text` as a field of `COPY`'s text format (backslash, tab and line breaks escaped).
fn copy_text(out: &mut String, text: &str) {
    for c in text.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '\t' => out.push_str("\\t"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            c => out.push(c),
        }
    }
}

/// The ids not seen before in this file, each once; they are marked as seen.
fn unseen<'a>(
    seen: &mut HashSet<String>,
    ids: impl IntoIterator<Item = &'a String>,
) -> Vec<String> {
    let mut new = Vec::new();
    for id in ids {
        if !seen.contains(id) {
            seen.insert(id.clone());
            new.push(id.clone());
        }
    }
    new
}
