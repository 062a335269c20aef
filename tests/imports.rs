//! Storing imports on both backends: one transaction per file, duplicates skipped,
//! `--replace` swapping the covered dates, and every reject kept.

use chrono::NaiveDate;
use harvest::db::Db;
use harvest::db::imports::{ImportSummary, ImportWriter, NewImport, StoredReject};
use harvest::db::stats::table_counts;
use harvest::on_pool;
use importers::CheckIn;

use crate::db_test;

fn date(text: &str) -> NaiveDate {
    text.parse().expect("ISO date")
}

fn tray(worker: &str, field: &str, day: &str, time_s: u32, weight_g: u32) -> CheckIn {
    CheckIn {
        worker_id: worker.into(),
        field_id: field.into(),
        date: date(day),
        time_s,
        weight_g,
    }
}

fn new_import(name: &str, replace: bool) -> NewImport {
    NewImport {
        file_name: name.into(),
        sha256: format!("sha-of-{name}"),
        kind: importers::Kind::CheckIns,
        replace,
        actor: "test".into(),
    }
}

async fn store(db: &Db, import: NewImport, trays: &[CheckIn], dry_run: bool) -> ImportSummary {
    let mut writer = ImportWriter::begin(db, import).await.expect("begin");
    for check_in in trays {
        writer.check_in(check_in.clone()).await.expect("check-in");
    }
    writer.finish(dry_run).await.expect("finish")
}

async fn count(db: &Db, sql: &'static str) -> i64 {
    on_pool!(db, pool => sqlx::query_scalar(sql).fetch_one(pool).await.expect("count"))
}

db_test! {
    async fn importing_the_same_rows_twice_stores_them_once(test: TestDb) {
        let trays: Vec<_> = (0..2500)
            .map(|i| tray(&format!("W{}", i % 40), "F0", "2026-05-04", 21600 + i, 4000))
            .collect();

        let first = store(&test.db, new_import("day.csv", false), &trays, false).await;
        let second = store(&test.db, new_import("day-again.csv", false), &trays, false).await;

        assert_eq!((first.accepted, first.duplicates), (2500, 0));
        assert_eq!((second.accepted, second.duplicates), (0, 2500));
        assert_eq!(count(&test.db, "SELECT COUNT(*) FROM check_ins").await, 2500);
        assert_eq!(count(&test.db, "SELECT COUNT(*) FROM workers").await, 40);
    }
}

db_test! {
    async fn a_field_first_seen_in_check_ins_is_created_and_flagged(test: TestDb) {
        store(&test.db, new_import("day.csv", false), &[tray("001", "NEW", "2026-05-04", 30000, 3900)], false).await;

        let flagged = count(&test.db, "SELECT COUNT(*) FROM fields WHERE id = 'NEW' AND needs_review AND fruit IS NULL").await;
        assert_eq!(flagged, 1);
    }
}

db_test! {
    async fn replace_swaps_the_dates_the_file_covers_and_records_it(test: TestDb) {
        let original = [
            tray("001", "F0", "2026-05-04", 25000, 4000),
            tray("001", "F0", "2026-05-04", 26000, 4100),
            tray("002", "F0", "2026-05-05", 25000, 3900),
        ];
        store(&test.db, new_import("both-days.csv", false), &original, false).await;
        let corrected = [tray("001", "F0", "2026-05-04", 25000, 4050)];

        let summary = store(&test.db, new_import("corrected.csv", true), &corrected, false).await;

        assert_eq!((summary.accepted, summary.replaced), (1, 2));
        let rows: Vec<(String, i64)> = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT worker_id, weight_g FROM check_ins ORDER BY worker_id")
                .fetch_all(pool).await.expect("rows")
        });
        assert_eq!(rows, [("001".to_owned(), 4050), ("002".to_owned(), 3900)]);
        let recorded = count(&test.db, "SELECT rows FROM import_replacements").await;
        assert_eq!(recorded, 2);
    }
}

db_test! {
    async fn a_dry_run_reports_the_counts_and_stores_nothing(test: TestDb) {
        let before = table_counts(&test.db).await.expect("counts");

        let summary = store(&test.db, new_import("day.csv", false), &[tray("001", "F0", "2026-05-04", 25000, 4000)], true).await;

        assert_eq!(summary.accepted, 1);
        assert_eq!(summary.import_id, None);
        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
    }
}

db_test! {
    async fn an_import_dropped_before_finishing_leaves_nothing_behind(test: TestDb) {
        let before = table_counts(&test.db).await.expect("counts");
        let mut writer = ImportWriter::begin(&test.db, new_import("half.csv", false)).await.expect("begin");
        for i in 0..1500 {
            writer.check_in(tray("001", "F0", "2026-05-04", 20000 + i, 4000)).await.expect("row");
        }
        writer.reject(StoredReject { row: 9, raw: "x".into(), reason: "no worker id".into() }).await.expect("reject");

        drop(writer);

        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
    }
}

db_test! {
    async fn rejects_are_stored_with_row_number_and_reason(test: TestDb) {
        let mut writer = ImportWriter::begin(&test.db, new_import("bad.csv", false)).await.expect("begin");
        writer.reject(StoredReject { row: 3, raw: "001,F0,-400,2026-05-04,07:00".into(), reason: "weight -400 g is not positive".into() }).await.expect("reject");
        let summary = writer.finish(false).await.expect("finish");

        assert_eq!((summary.rows_read, summary.rejected), (1, 1));
        let stored: (i64, String, String) = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT row_number, raw_row, reason FROM import_rejects")
                .fetch_one(pool).await.expect("reject row")
        });
        assert_eq!(stored, (3, "001,F0,-400,2026-05-04,07:00".to_owned(), "weight -400 g is not positive".to_owned()));
    }
}
