//! `worker_field_days`, the check-ins aggregated per worker, field and date (migration 0015):
//! what the worker model fits on (`db::picking_days` groups it by fruit) and what the season
//! replay recovers the farm's actual teams from, so that neither reads every check-in.
//!
//! The table is derived. Whatever changes `check_ins` brings the keys it touched up to date in
//! the same transaction, so the table always equals a full aggregate (`rebuild_in`): a `--replace`
//! deletes its dates' rows ([`forget_date`]) before the file's trays land; the trays stored are
//! added to their keys' rows ([`merge`], [`merge_staged`]: counts and sums add, first and last
//! times are a min and a max, so adding is exact), and keys whose stored trays cannot be told
//! from the duplicates skipped are recomputed from the check-ins ([`refresh`]); a restore
//! rebuilds the whole table ([`rebuild_in`]).
//!
//! On PostgreSQL, two imports at once that touch the same key, one of them recomputing it,
//! may make one of them fail on the key (and store nothing); neither leaves a wrong sum.

use std::collections::{BTreeMap, HashMap, HashSet};

use chrono::NaiveDate;

use crate::db::{Db, Tx};
use crate::error::{Error, Result};
use crate::on_tx;
use crate::planning::FieldDay;

/// Weights stay below this many grams (the importers reject trays over 50 kg), so
/// `time_s * TIME_KEY + weight_g` orders trays by time, then weight, and `MIN` of it names
/// the first tray of a day with its weight — one pass of plain aggregation, no window. The
/// migration's backfill writes the same number.
pub(crate) const TIME_KEY: i64 = 100_000;

/// The aggregate of a set of check-ins `c`, one row per worker, field and date.
const AGGREGATE: &str = "SELECT c.worker_id, c.field_id, c.date, COUNT(*),
       MIN(c.time_s), MAX(c.time_s), CAST(SUM(c.weight_g) AS BIGINT),
       MIN(CAST(c.time_s AS BIGINT) * 100000 + c.weight_g)";

const INSERT: &str = "INSERT INTO worker_field_days
    (worker_id, field_id, date, trays, first_time_s, last_time_s, weight_g, first_tray_key) ";

/// A worker, field and date whose check-ins changed.
pub(crate) type Key = (String, String, NaiveDate);

/// New check-ins of one key, summed: the columns of its row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Sums {
    trays: i64,
    first_time_s: i32,
    last_time_s: i32,
    weight_g: i64,
    first_tray_key: i64,
}

impl Sums {
    /// One tray's sums.
    pub(crate) fn of(time_s: u32, weight_g: u32) -> Sums {
        Sums {
            trays: 1,
            first_time_s: time_s as i32,
            last_time_s: time_s as i32,
            weight_g: i64::from(weight_g),
            first_tray_key: i64::from(time_s) * TIME_KEY + i64::from(weight_g),
        }
    }

    /// Adds one more tray.
    pub(crate) fn add(&mut self, time_s: u32, weight_g: u32) {
        self.join(&Sums::of(time_s, weight_g));
    }

    /// Adds other trays of the same key.
    pub(crate) fn join(&mut self, other: &Sums) {
        self.trays += other.trays;
        self.first_time_s = self.first_time_s.min(other.first_time_s);
        self.last_time_s = self.last_time_s.max(other.last_time_s);
        self.weight_g += other.weight_g;
        self.first_tray_key = self.first_tray_key.min(other.first_tray_key);
    }
}

/// Adds the sums of newly stored check-ins to their keys' rows (inserted when new). Exact as
/// long as each tray is added once and none of them was counted before (SQLite; PostgreSQL
/// does the same in SQL from its staging table, [`merge_staged`]).
pub(crate) async fn merge(tx: &mut Tx, sums: &HashMap<Key, Sums>) -> Result<()> {
    let rows: Vec<(&Key, &Sums)> = sums.iter().collect();
    // 8 values a row: 500 rows stay inside both backends' parameter limits.
    for chunk in rows.chunks(500) {
        on_tx!(&mut *tx, conn => {
            let mut insert = sqlx::QueryBuilder::new(INSERT);
            insert.push_values(chunk, |mut row, ((worker, field, date), sums)| {
                row.push_bind(worker)
                    .push_bind(field)
                    .push_bind(*date)
                    .push_bind(sums.trays)
                    .push_bind(sums.first_time_s)
                    .push_bind(sums.last_time_s)
                    .push_bind(sums.weight_g)
                    .push_bind(sums.first_tray_key);
            });
            insert.push(MERGE_CONFLICT);
            insert.build().execute(conn).await?;
        });
    }
    Ok(())
}

/// How a row of new trays joins its key's stored row (`excluded`: the new trays).
const MERGE_CONFLICT: &str = " ON CONFLICT (date, worker_id, field_id) DO UPDATE SET
    trays = worker_field_days.trays + excluded.trays,
    first_time_s = CASE WHEN excluded.first_time_s < worker_field_days.first_time_s
                   THEN excluded.first_time_s ELSE worker_field_days.first_time_s END,
    last_time_s = CASE WHEN excluded.last_time_s > worker_field_days.last_time_s
                  THEN excluded.last_time_s ELSE worker_field_days.last_time_s END,
    weight_g = worker_field_days.weight_g + excluded.weight_g,
    first_tray_key = CASE WHEN excluded.first_tray_key < worker_field_days.first_tray_key
                     THEN excluded.first_tray_key ELSE worker_field_days.first_tray_key END";

/// PostgreSQL, after the staged check-ins (the temporary `staged_check_ins`) went into
/// `check_ins`: when every one of them was stored (`all_stored`), their sums are added to their
/// keys' rows; otherwise (some were duplicates, and which is not known) their keys are
/// recomputed from the check-ins.
pub(crate) async fn merge_staged(tx: &mut Tx, all_stored: bool) -> Result<()> {
    let Tx::Postgres(tx) = tx else {
        return Ok(());
    };
    if all_stored {
        let sql = format!(
            "{INSERT}{AGGREGATE} FROM staged_check_ins c
             GROUP BY c.date, c.worker_id, c.field_id {MERGE_CONFLICT}"
        );
        sqlx::query(sqlx::AssertSqlSafe(sql))
            .persistent(false)
            .execute(&mut **tx)
            .await?;
        return Ok(());
    }
    let keys = "(SELECT DISTINCT date, worker_id, field_id FROM staged_check_ins) AS t";
    let delete = format!(
        "DELETE FROM worker_field_days d USING {keys}
         WHERE d.date = t.date AND d.worker_id = t.worker_id AND d.field_id = t.field_id"
    );
    sqlx::query(sqlx::AssertSqlSafe(delete))
        .persistent(false)
        .execute(&mut **tx)
        .await?;
    let insert = format!(
        "{INSERT}{AGGREGATE} FROM {keys} JOIN check_ins c
           ON c.date = t.date AND c.worker_id = t.worker_id AND c.field_id = t.field_id
         GROUP BY c.date, c.worker_id, c.field_id"
    );
    sqlx::query(sqlx::AssertSqlSafe(insert))
        .persistent(false)
        .execute(&mut **tx)
        .await?;
    Ok(())
}

/// Recomputes the aggregate of `keys` from the check-ins stored now: their rows are deleted
/// and the keys that still have check-ins inserted again.
pub(crate) async fn refresh(tx: &mut Tx, keys: &HashSet<Key>) -> Result<()> {
    if keys.is_empty() {
        return Ok(());
    }
    match tx {
        Tx::Sqlite(tx) => {
            // The keys as one JSON array of [worker, field, date]; the check-ins are found by
            // their identity index (date, worker_id, field_id, …).
            let json = serde_json::to_string(
                &keys
                    .iter()
                    .map(|(w, f, d)| (w, f, d.to_string()))
                    .collect::<Vec<_>>(),
            )
            .map_err(|e| crate::error::Error::Corrupt(e.to_string()))?;
            sqlx::query(
                "CREATE TEMP TABLE IF NOT EXISTS touched_keys
                     (date TEXT NOT NULL, worker_id TEXT NOT NULL, field_id TEXT NOT NULL)",
            )
            .execute(&mut **tx)
            .await?;
            sqlx::query("DELETE FROM temp.touched_keys")
                .execute(&mut **tx)
                .await?;
            sqlx::query(
                "INSERT INTO temp.touched_keys (date, worker_id, field_id)
                 SELECT value ->> 2, value ->> 0, value ->> 1 FROM json_each($1)",
            )
            .bind(json)
            .execute(&mut **tx)
            .await?;
            sqlx::query(
                "DELETE FROM worker_field_days WHERE (date, worker_id, field_id) IN
                     (SELECT date, worker_id, field_id FROM temp.touched_keys)",
            )
            .execute(&mut **tx)
            .await?;
            let sql = format!(
                "{INSERT}{AGGREGATE}
                 FROM temp.touched_keys t CROSS JOIN check_ins c
                 WHERE c.date = t.date AND c.worker_id = t.worker_id AND c.field_id = t.field_id
                 GROUP BY c.date, c.worker_id, c.field_id"
            );
            sqlx::query(sqlx::AssertSqlSafe(sql))
                .execute(&mut **tx)
                .await?;
            sqlx::query("DELETE FROM temp.touched_keys")
                .execute(&mut **tx)
                .await?;
        }
        Tx::Postgres(tx) => {
            let mut workers = Vec::with_capacity(keys.len());
            let mut fields = Vec::with_capacity(keys.len());
            let mut dates = Vec::with_capacity(keys.len());
            for (worker, field, date) in keys {
                workers.push(worker.as_str());
                fields.push(field.as_str());
                dates.push(*date);
            }
            sqlx::query(
                "DELETE FROM worker_field_days d
                 USING UNNEST($1::text[], $2::text[], $3::date[]) AS t (worker_id, field_id, date)
                 WHERE d.date = t.date AND d.worker_id = t.worker_id AND d.field_id = t.field_id",
            )
            .bind(&workers)
            .bind(&fields)
            .bind(&dates)
            .execute(&mut **tx)
            .await?;
            let sql = format!(
                "{INSERT}{AGGREGATE}
                 FROM UNNEST($1::text[], $2::text[], $3::date[]) AS t (worker_id, field_id, date)
                 JOIN check_ins c
                   ON c.date = t.date AND c.worker_id = t.worker_id AND c.field_id = t.field_id
                 GROUP BY c.date, c.worker_id, c.field_id"
            );
            sqlx::query(sqlx::AssertSqlSafe(sql))
                .bind(&workers)
                .bind(&fields)
                .bind(&dates)
                .execute(&mut **tx)
                .await?;
        }
    }
    Ok(())
}

/// Deletes the aggregate of `date` (its check-ins were all deleted).
pub(crate) async fn forget_date(tx: &mut Tx, date: NaiveDate) -> Result<()> {
    on_tx!(tx, conn => {
        sqlx::query("DELETE FROM worker_field_days WHERE date = $1")
            .bind(date)
            .execute(conn)
            .await?;
    });
    Ok(())
}

/// Recomputes the whole table from every stored check-in (a restore; the equality test). The
/// caller forgets the speed tallies kept from it (`speed_tallies::changed_from`), as an
/// import does.
pub(crate) async fn rebuild_in(tx: &mut Tx) -> Result<()> {
    let sql =
        format!("{INSERT}{AGGREGATE} FROM check_ins c GROUP BY c.date, c.worker_id, c.field_id");
    on_tx!(tx, conn => {
        sqlx::query("DELETE FROM worker_field_days").execute(&mut *conn).await?;
        sqlx::query(sqlx::AssertSqlSafe(sql)).execute(&mut *conn).await?;
    });
    Ok(())
}

/// The rows of `worker_field_days` packed into a few texts per date, so that a season's
/// 190,000 rows cross the driver as 180 (handing rows over one by one was half of the
/// model's time, BENCHMARKS.md): per column, the date's values joined by commas, and the ids
/// joined with nothing between them, cut apart by their lengths in characters (so any
/// character in an id is safe). Every aggregate of a group takes its rows in the same order,
/// so the lists line up. Dates from `$1` to `$2` (inclusive) and before `$3` (when not null),
/// of the worker `$4` (everyone when empty).
const PACKED: &str = "
    SELECT date,
           string_agg(CAST(trays AS TEXT), ','), string_agg(CAST(first_time_s AS TEXT), ','),
           string_agg(CAST(last_time_s AS TEXT), ','), string_agg(CAST(weight_g AS TEXT), ','),
           string_agg(CAST(first_tray_key AS TEXT), ','),
           string_agg(CAST(length(worker_id) AS TEXT), ','),
           string_agg(CAST(length(field_id) AS TEXT), ','),
           string_agg(worker_id, ''), string_agg(field_id, '')
    FROM worker_field_days
    WHERE date >= $1 AND date <= $2 AND ($3 IS NULL OR date < $3) AND ($4 = '' OR worker_id = $4)
    GROUP BY date ORDER BY date";

/// One date's rows as [`PACKED`] gives them: seven lists of numbers (trays, first and last
/// time, weight, first tray's key, the worker's and the field's id length) and the ids.
type PackedDate = (
    NaiveDate,
    String,
    String,
    String,
    String,
    String,
    String,
    String,
    String,
    String,
);

/// One row of `worker_field_days` as [`packed`] reads it, its ids borrowed from the texts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct PackedRow<'a> {
    pub(crate) worker_id: &'a str,
    pub(crate) field_id: &'a str,
    pub(crate) trays: i64,
    pub(crate) first_time_s: i64,
    pub(crate) last_time_s: i64,
    pub(crate) weight_g: i64,
    pub(crate) first_tray_key: i64,
}

/// The dates' packed rows ([`PACKED`]): dates from `from` to `to` (inclusive) and before
/// `before` (when given), of `worker_id` (everyone when empty), in date order; read them with
/// [`Packed::rows`].
pub(crate) async fn packed(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
    before: Option<NaiveDate>,
    worker_id: &str,
) -> Result<Vec<Packed>> {
    let rows: Vec<PackedDate> = crate::on_pool!(db, pool => {
        sqlx::query_as(PACKED)
            .bind(from)
            .bind(to)
            .bind(before)
            .bind(worker_id)
            .fetch_all(pool)
            .await?
    });
    Ok(rows
        .into_iter()
        .map(
            |(date, trays, first, last, weight, key, worker_len, field_len, workers, fields)| {
                Packed {
                    date,
                    numbers: [trays, first, last, weight, key, worker_len, field_len],
                    workers,
                    fields,
                }
            },
        )
        .collect())
}

/// One date of `worker_field_days`, packed ([`PACKED`]).
pub(crate) struct Packed {
    /// The date.
    pub(crate) date: NaiveDate,
    /// The comma-separated columns: trays, first and last time, weight, first tray's key,
    /// and the lengths of the worker's and the field's id.
    numbers: [String; 7],
    /// The workers' ids, one after the other.
    workers: String,
    /// The fields' ids, one after the other.
    fields: String,
}

impl Packed {
    /// The date's rows, in the order the texts give them.
    pub(crate) fn rows(&self) -> Result<Vec<PackedRow<'_>>> {
        let corrupt = || {
            Error::Corrupt(format!(
                "the packed rows of worker_field_days on {}",
                self.date
            ))
        };
        let mut columns = self.numbers.each_ref().map(|text| text.split(','));
        let (mut workers, mut fields) = (self.workers.as_str(), self.fields.as_str());
        let mut rows = Vec::new();
        loop {
            let mut numbers = [0i64; 7];
            let mut ended = 0;
            for (number, column) in numbers.iter_mut().zip(&mut columns) {
                match column.next() {
                    Some(text) => *number = text.parse().map_err(|_| corrupt())?,
                    None => ended += 1,
                }
            }
            match ended {
                0 => {}
                7 => break,
                _ => return Err(corrupt()),
            }
            let [
                trays,
                first_time_s,
                last_time_s,
                weight_g,
                first_tray_key,
                worker,
                field,
            ] = numbers;
            let (worker_id, rest) = split_chars(workers, worker).ok_or_else(corrupt)?;
            let (field_id, rest_fields) = split_chars(fields, field).ok_or_else(corrupt)?;
            (workers, fields) = (rest, rest_fields);
            rows.push(PackedRow {
                worker_id,
                field_id,
                trays,
                first_time_s,
                last_time_s,
                weight_g,
                first_tray_key,
            });
        }
        if !workers.is_empty() || !fields.is_empty() {
            return Err(corrupt());
        }
        Ok(rows)
    }
}

/// `text` split after its first `chars` characters; `None` when it is shorter.
fn split_chars(text: &str, chars: i64) -> Option<(&str, &str)> {
    let chars = usize::try_from(chars).ok()?;
    let at = if text.is_char_boundary(chars) && text.as_bytes()[..chars].is_ascii() {
        chars
    } else {
        match text.char_indices().nth(chars) {
            Some((at, _)) => at,
            None if text.chars().count() == chars => text.len(),
            None => return None,
        }
    };
    Some(text.split_at(at))
}

/// Every worker's day on each field from `from` to `to` (inclusive), by date, sorted by
/// worker then field: the farm's actual teams as the season replay recovers them.
#[tracing::instrument(skip(db))]
pub async fn field_days(
    db: &Db,
    from: NaiveDate,
    to: NaiveDate,
) -> Result<BTreeMap<NaiveDate, Vec<FieldDay>>> {
    let mut days = BTreeMap::new();
    for packed in packed(db, from, to, None, "").await? {
        let date = packed.date;
        let mut rows = packed.rows()?;
        // Sorted by worker then field (the table's key order), whatever order the text has.
        rows.sort_unstable_by(|a, b| (a.worker_id, a.field_id).cmp(&(b.worker_id, b.field_id)));
        days.insert(
            date,
            rows.into_iter()
                .map(|row| FieldDay {
                    worker_id: row.worker_id.to_owned(),
                    field_id: row.field_id.to_owned(),
                    trays: row.trays as u32,
                    first_time_s: row.first_time_s as u32,
                    last_time_s: row.last_time_s as u32,
                })
                .collect(),
        );
    }
    Ok(days)
}

/// A row of the table: worker, field, date, trays, first and last time, weight, first tray's
/// key.
pub type StoredRow = (String, String, NaiveDate, i64, i64, i64, i64, i64);

/// The whole table as stored, sorted (for the test that the maintained table equals a
/// rebuild): worker, field, date, trays, first and last time, weight, first tray's key.
pub async fn all_rows(
    db: &Db,
) -> Result<Vec<(String, String, NaiveDate, i64, i64, i64, i64, i64)>> {
    let mut rows: Vec<StoredRow> = crate::on_pool!(db, pool => {
        sqlx::query_as(
            "SELECT worker_id, field_id, date, CAST(trays AS BIGINT),
                        CAST(first_time_s AS BIGINT), CAST(last_time_s AS BIGINT),
                        CAST(weight_g AS BIGINT), CAST(first_tray_key AS BIGINT)
                 FROM worker_field_days",
        )
        .fetch_all(pool)
        .await?
    });
    rows.sort();
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn packed(numbers: [&str; 7], workers: &str, fields: &str) -> Packed {
        Packed {
            date: NaiveDate::from_ymd_opt(2026, 5, 4).expect("date"),
            numbers: numbers.map(str::to_owned),
            workers: workers.to_owned(),
            fields: fields.to_owned(),
        }
    }

    #[test]
    fn packed_rows_come_apart_by_their_ids_lengths_whatever_the_ids_hold() {
        let date = packed(
            [
                "3,1",
                "100,7",
                "200,7",
                "9000,500",
                "10003000,700500",
                "4,2",
                "3,1",
            ],
            "wé,1w;",
            "F;1\u{1F353}",
        );
        let rows = date.rows().expect("rows");
        assert_eq!(
            rows,
            vec![
                PackedRow {
                    worker_id: "wé,1",
                    field_id: "F;1",
                    trays: 3,
                    first_time_s: 100,
                    last_time_s: 200,
                    weight_g: 9000,
                    first_tray_key: 10_003_000,
                },
                PackedRow {
                    worker_id: "w;",
                    field_id: "\u{1F353}",
                    trays: 1,
                    first_time_s: 7,
                    last_time_s: 7,
                    weight_g: 500,
                    first_tray_key: 700_500,
                },
            ]
        );
    }

    #[test]
    fn packed_rows_that_do_not_line_up_are_corrupt() {
        let short_column = packed(["3,1", "1", "2,2", "9,9", "1,1", "1,1", "1,1"], "ab", "cd");
        assert!(matches!(short_column.rows(), Err(Error::Corrupt(_))));
        let ids_left_over = packed(["3", "1", "2", "9", "1", "1", "1"], "ab", "c");
        assert!(matches!(ids_left_over.rows(), Err(Error::Corrupt(_))));
        let ids_too_short = packed(["3", "1", "2", "9", "1", "3", "1"], "ab", "c");
        assert!(matches!(ids_too_short.rows(), Err(Error::Corrupt(_))));
    }
}
