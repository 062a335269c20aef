//! Migrations are never edited once applied: every file matches the checksum recorded in
//! `migrations/checksums.txt`, and a database made from any `0001_foundation.sql` that was
//! ever applied (the original and the two in-place edits 0008 replaced) migrates to the
//! schema of a fresh database, keeping its rows.

use std::collections::BTreeMap;
use std::path::Path;

use harvest::db::Db;
use harvest::on_pool;
use sha2::{Digest, Sha384};
use sqlx::migrate::{Migration, MigrationType, Migrator};
use sqlx::{AssertSqlSafe, SqlSafeStr};

use crate::util::TestDb;

const MIGRATIONS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/migrations");

static SQLITE: Migrator = sqlx::migrate!("./migrations/sqlite");
static POSTGRES: Migrator = sqlx::migrate!("./migrations/postgres");

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

#[test]
fn every_migration_file_matches_the_checksum_recorded_for_it() {
    let listed: BTreeMap<String, String> =
        std::fs::read_to_string(Path::new(MIGRATIONS).join("checksums.txt"))
            .expect("migrations/checksums.txt")
            .lines()
            .map(|line| {
                let (checksum, file) = line
                    .split_once("  ")
                    .expect("`sha384sum` lines: CHECKSUM  FILE");
                (file.to_owned(), checksum.to_owned())
            })
            .collect();
    let mut found = BTreeMap::new();
    for (dialect, migrator) in [("sqlite", &SQLITE), ("postgres", &POSTGRES)] {
        let mut files: Vec<_> = std::fs::read_dir(Path::new(MIGRATIONS).join(dialect))
            .expect("a migrations folder")
            .map(|entry| {
                entry
                    .expect("a folder entry")
                    .file_name()
                    .to_string_lossy()
                    .into_owned()
            })
            .collect();
        files.sort();
        assert_eq!(
            files.len(),
            migrator.iter().count(),
            "{dialect}: one migration per file"
        );
        for (file, migration) in files.iter().zip(migrator.iter()) {
            let text =
                std::fs::read(Path::new(MIGRATIONS).join(dialect).join(file)).expect("a migration");
            let checksum = hex(&Sha384::digest(&text));
            // The list holds what sqlx checks: the SHA-384 of the file as it is.
            assert_eq!(checksum, hex(&migration.checksum), "{dialect}/{file}");
            found.insert(format!("{dialect}/{file}"), checksum);
        }
    }
    for (file, checksum) in &found {
        match listed.get(file) {
            None => {
                panic!("{file} has no line in migrations/checksums.txt (see migrations/README.md)")
            }
            Some(listed) => assert_eq!(
                listed, checksum,
                "{file} was edited after it was recorded: an applied migration is never edited, add a new one"
            ),
        }
    }
    let missing: Vec<_> = listed
        .keys()
        .filter(|file| !found.contains_key(*file))
        .collect();
    assert!(
        missing.is_empty(),
        "listed but not in migrations/: {missing:?}"
    );
}

fn today(backend: &str) -> &'static Migrator {
    if backend == "sqlite" {
        &SQLITE
    } else {
        &POSTGRES
    }
}

/// The first seven migrations as a database made from `foundation` (a 0001's text) ran them.
fn made_with(backend: &str, foundation: String) -> Migrator {
    let mut migrations = vec![Migration::new(
        1,
        "foundation".into(),
        MigrationType::Simple,
        AssertSqlSafe(foundation).into_sql_str(),
        false,
    )];
    migrations.extend(
        today(backend)
            .iter()
            .filter(|m| (2..=7).contains(&m.version))
            .cloned(),
    );
    Migrator::with_migrations(migrations)
}

/// Every 0001 a database may have applied, by name: the original (today's file) and the two
/// in-place edits, rebuilt from it byte for byte (`src/db/edited_foundation.rs` accepts
/// exactly their checksums, so a wrong rebuild fails the test).
fn foundations(backend: &str) -> [(&'static str, String); 3] {
    let original = today(backend)
        .iter()
        .find(|m| m.version == 1)
        .expect("migration 1")
        .sql
        .as_str()
        .to_owned();
    // ab33a57 dropped the check-ins' per-worker index.
    let after_ab33a57 = original.replace(
        "CREATE INDEX check_ins_worker ON check_ins (worker_id, date);\n",
        "",
    );
    // 45a021d made a field need review until a field map describes it.
    let after_45a021d = after_ab33a57.replace(
        "    -- Set when the field was created from a check-in and needs a person to fill it in.\n    \
         needs_review    BOOLEAN NOT NULL DEFAULT FALSE\n",
        "    -- Set until a field map describes the field (one first seen in check-ins or yield\n    \
         -- estimates needs a person to fill it in); the field import clears it.\n    \
         needs_review    BOOLEAN NOT NULL DEFAULT TRUE\n",
    );
    assert!(
        original != after_ab33a57 && after_ab33a57 != after_45a021d,
        "{backend}: an edit did not apply"
    );
    [
        ("original", original),
        ("after ab33a57", after_ab33a57),
        ("after 45a021d", after_45a021d),
    ]
}

/// The schema as text to compare: tables' and indexes' definitions (SQLite), or every
/// column with its type, default and nullability and every index's name (PostgreSQL).
async fn schema(db: &Db) -> Vec<String> {
    match db {
        Db::Sqlite(pool) => sqlx::query_scalar(
            "SELECT type || ' ' || name || ': ' || COALESCE(sql, '') FROM sqlite_master
             WHERE name NOT LIKE 'sqlite_%' AND name <> '_sqlx_migrations' ORDER BY type, name",
        )
        .fetch_all(pool)
        .await
        .expect("SQLite schema"),
        Db::Postgres(pool) => sqlx::query_scalar(
            "SELECT table_name || '.' || column_name || ' ' || data_type || ' ' || is_nullable
                    || ' ' || COALESCE(column_default, '')
             FROM information_schema.columns
             WHERE table_schema = current_schema() AND table_name <> '_sqlx_migrations'
             UNION ALL
             SELECT 'index ' || indexname FROM pg_indexes WHERE schemaname = current_schema()
             ORDER BY 1",
        )
        .fetch_all(pool)
        .await
        .expect("PostgreSQL schema"),
    }
}

async fn execute(db: &Db, sql: &'static str) -> Result<(), sqlx::Error> {
    on_pool!(db, pool => sqlx::query(sql).execute(pool).await.map(|_| ()))
}

async fn scalar(db: &Db, sql: &'static str) -> i64 {
    on_pool!(db, pool => sqlx::query_scalar(sql).fetch_one(pool).await.expect(sql))
}

async fn every_past_foundation_migrates_to_the_schema_of_a_fresh_database(
    backend: &str,
    fresh: TestDb,
    unmigrated: impl AsyncFn() -> TestDb,
) {
    let want = schema(&fresh.db).await;
    assert!(want.iter().any(|line| line.contains("fields")), "{want:?}");
    for (name, foundation) in foundations(backend) {
        let old = unmigrated().await;
        on_pool!(&old.db, pool => made_with(backend, foundation).run(pool).await)
            .unwrap_or_else(|e| panic!("{backend}, 0001 {name}: the old migrations: {e}"));
        for sql in [
            "INSERT INTO imports (file_name, sha256, kind, started_at) VALUES ('f.csv', 'x', 'check_ins', '2026-12-14T03:00:00Z')",
            "INSERT INTO workers (id) VALUES ('001')",
            "INSERT INTO fields (id, fruit, needs_review) VALUES ('F0', 'strawberry', FALSE)",
            "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
             VALUES ('001', 'F0', '2026-05-04', 27404, 4000, (SELECT id FROM imports))",
        ] {
            execute(&old.db, sql).await.expect(sql);
        }

        old.db
            .migrate()
            .await
            .unwrap_or_else(|e| panic!("{backend}, 0001 {name}: migrating today: {e}"));

        assert_eq!(schema(&old.db).await, want, "{backend}, 0001 {name}");
        let kept = "SELECT COUNT(*) FROM check_ins JOIN fields ON fields.id = check_ins.field_id
                    WHERE fields.fruit = 'strawberry' AND NOT fields.needs_review";
        assert_eq!(
            scalar(&old.db, kept).await,
            1,
            "{backend}, 0001 {name}: the rows stay"
        );
        execute(&old.db, "INSERT INTO fields (id) VALUES ('NEW')")
            .await
            .expect("a new field");
        let flagged = "SELECT COUNT(*) FROM fields WHERE id = 'NEW' AND needs_review";
        assert_eq!(
            scalar(&old.db, flagged).await,
            1,
            "{backend}, 0001 {name}: a new field needs review"
        );
        let unknown_field = "INSERT INTO check_ins (worker_id, field_id, date, time_s, weight_g, import_id)
                             VALUES ('001', 'nowhere', '2026-05-04', 27500, 4000, (SELECT id FROM imports))";
        assert!(
            execute(&old.db, unknown_field).await.is_err(),
            "{backend}, 0001 {name}: the check-ins' foreign key to fields holds"
        );
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_past_foundation_migrates_on_sqlite() {
    every_past_foundation_migrates_to_the_schema_of_a_fresh_database(
        "sqlite",
        TestDb::sqlite().await,
        TestDb::sqlite_unmigrated,
    )
    .await;
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[cfg_attr(
    not(postgres_tests),
    ignore = "set TEST_DATABASE_URL to run on PostgreSQL"
)]
async fn every_past_foundation_migrates_on_postgres() {
    every_past_foundation_migrates_to_the_schema_of_a_fresh_database(
        "postgres",
        TestDb::postgres().await,
        TestDb::postgres_unmigrated,
    )
    .await;
}
