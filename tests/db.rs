//! The schema on both backends: migrations apply, constraints hold.

use harvest::db::Db;
use harvest::db::stats::{TABLES, table_counts};
use harvest::on_pool;

use crate::db_test;
use crate::util::TestDb;

db_test! {
    async fn a_fresh_database_has_every_table_and_no_rows(test: TestDb) {
        let counts = table_counts(&test.db).await.expect("counts");
        let tables: Vec<_> = counts.iter().map(|count| count.table).collect();
        assert_eq!(tables, TABLES);
        assert!(counts.iter().all(|count| count.rows == 0), "{counts:?}");
    }
}

db_test! {
    async fn migrating_twice_changes_nothing(test: TestDb) {
        test.db.migrate().await.expect("second migration run");
        let again = Db::connect(&test.url).await.expect("reconnect");
        again.close().await;
        assert_eq!(table_counts(&test.db).await.expect("counts").len(), TABLES.len());
    }
}

db_test! {
    async fn a_check_in_for_an_unknown_worker_is_refused(test: TestDb) {
        let result = on_pool!(&test.db, pool => {
            sqlx::query(
                "INSERT INTO imports (file_name, sha256, kind, started_at) VALUES ('f.csv', 'x', 'check_ins', 'now')",
            )
            .execute(pool)
            .await
            .expect("import row");
            sqlx::query("INSERT INTO fields (id) VALUES ('F1')").execute(pool).await.expect("field");
            sqlx::query(
                "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
                 VALUES ('nobody', 'F1', '2026-05-04', 25200, 4000, (SELECT id FROM imports))",
            )
            .execute(pool)
            .await
            .map(|_| ())
        });
        let error = result.expect_err("foreign key must refuse an unknown worker");
        let message = error.to_string().to_lowercase();
        assert!(message.contains("foreign key"), "{message}");
    }
}

/// One import, workers 001 and 002 and field F0, and one tray of 001's on F0.
const ONE_TRAY: [&str; 5] = [
    "INSERT INTO imports (file_name, sha256, kind, started_at) VALUES ('f.csv', 'x', 'check_ins', 'now')",
    "INSERT INTO workers (id) VALUES ('001'), ('002')",
    "INSERT INTO fields (id, fruit) VALUES ('F0', 'strawberry')",
    "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
     VALUES ('001', 'F0', '2020-05-04', 27404, 4000, (SELECT id FROM imports))",
    "UPDATE workers SET name = 'Ana' WHERE id = '001'",
];

db_test! {
    async fn a_check_in_names_a_known_worker_field_and_import_and_they_stay(test: TestDb) {
        // Every statement that would leave a check-in naming what does not exist, whether
        // it adds the tray, changes it, or takes away what it names (PostgreSQL checks these
        // per statement, SQLite per row: the same refusals).
        let refused = [
            "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
             VALUES ('001', 'nowhere', '2020-05-04', 27405, 4000, (SELECT id FROM imports))",
            "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
             VALUES ('001', 'F0', '2020-05-04', 27406, 4000, (SELECT id FROM imports) + 1)",
            "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
             SELECT id, 'F0', '2020-05-05', 27407, 4000, (SELECT id FROM imports)
             FROM (SELECT '002' AS id UNION ALL SELECT 'nobody') w",
            "UPDATE check_ins SET worker_id = 'nobody'",
            "DELETE FROM workers WHERE id = '001'",
            "UPDATE workers SET id = '003' WHERE id = '001'",
            "DELETE FROM fields",
            "DELETE FROM imports",
        ];
        let (errors, trays, workers) = on_pool!(&test.db, pool => {
            for sql in ONE_TRAY {
                sqlx::query(sql).execute(pool).await.expect(sql);
            }
            let mut errors = Vec::new();
            for sql in refused {
                let result = sqlx::query(sql).execute(pool).await;
                errors.push((sql, result.map(|done| done.rows_affected()).map_err(|e| e.to_string())));
            }
            // What is not named may go; a worker's other columns may change.
            sqlx::query("DELETE FROM workers WHERE id = '002'").execute(pool).await.expect("002 has no tray");
            let trays: Vec<(String, String)> = sqlx::query_as("SELECT worker_id, field_id FROM check_ins")
                .fetch_all(pool).await.expect("trays");
            let workers: Vec<(String, Option<String>)> = sqlx::query_as("SELECT id, name FROM workers")
                .fetch_all(pool).await.expect("workers");
            (errors, trays, workers)
        });
        for (sql, result) in errors {
            let message = result.expect_err(sql).to_lowercase();
            assert!(message.contains("foreign key"), "{sql}: {message}");
        }
        assert_eq!(trays, [("001".to_owned(), "F0".to_owned())]);
        assert_eq!(workers, [("001".to_owned(), Some("Ana".to_owned()))]);
    }
}

db_test! {
    async fn the_same_tray_cannot_be_stored_twice(test: TestDb) {
        let second = on_pool!(&test.db, pool => {
            for sql in [
                "INSERT INTO imports (file_name, sha256, kind, started_at) VALUES ('f.csv', 'x', 'check_ins', 'now')",
                "INSERT INTO workers (id) VALUES ('001')",
                "INSERT INTO fields (id, fruit) VALUES ('F0', 'strawberry')",
            ] {
                sqlx::query(sql).execute(pool).await.expect("arrange");
            }
            let insert = "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
                          VALUES ('001', 'F0', '2020-05-04', 27404, 4000, (SELECT id FROM imports))";
            sqlx::query(insert).execute(pool).await.expect("first tray");
            sqlx::query(insert).execute(pool).await.map(|_| ())
        });
        assert!(second.is_err(), "an identical tray record was stored twice");
    }
}

#[tokio::test]
async fn sqlite_runs_in_wal_mode_with_foreign_keys_on() {
    let test = TestDb::sqlite().await;
    let Db::Sqlite(pool) = &test.db else {
        unreachable!("TestDb::sqlite gives SQLite")
    };
    let mode: String = sqlx::query_scalar("PRAGMA journal_mode")
        .fetch_one(pool)
        .await
        .expect("journal mode");
    let foreign_keys: i64 = sqlx::query_scalar("PRAGMA foreign_keys")
        .fetch_one(pool)
        .await
        .expect("foreign keys");
    assert_eq!(mode, "wal");
    assert_eq!(foreign_keys, 1);
}
