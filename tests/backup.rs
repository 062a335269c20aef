//! `harvest backup` and `harvest restore` as a farm's admin runs them: while the app works,
//! across backends, and against files that are not whole.

use std::path::Path;

use harvest::db::backup;
use harvest::db::plans;
use serde_json::Value;

use crate::db_test;
use crate::util::{
    TestDb, harvest, harvest_with_stdin, import_caught_writing, import_three_days, run_ok,
    write_big_check_ins,
};

const DATE: &str = "2026-05-07";

/// Three days of the sample season, the evening sheet of the fourth, its plan published, and a
/// manager: a store with rows in most tables.
fn a_small_season(test: &TestDb) -> i64 {
    import_three_days(test);
    run_ok(test, &["plan", "--date", DATE]);
    run_ok(test, &["plan", "--date", DATE, "--publish"]);
    let output = std::process::Command::new(crate::util::harvest_bin())
        .args([
            "user",
            "add",
            "--login",
            "boss",
            "--role",
            "manager",
            "--password-stdin",
        ])
        .env("DATABASE_URL", &test.url)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .spawn()
        .and_then(|mut child| {
            use std::io::Write;
            child
                .stdin
                .take()
                .expect("stdin")
                .write_all(b"a long password\n")?;
            child.wait_with_output()
        })
        .expect("harvest user add");
    assert!(output.status.success(), "user add");
    let listed: Value =
        serde_json::from_str(&run_ok(test, &["plan", "--list", "--json"])).expect("JSON");
    listed[0]["id"].as_i64().expect("a plan id")
}

/// [`a_small_season`] backed up to `farm.backup` in a new folder: the folder and the file's text.
fn a_small_season_backed_up(test: &TestDb) -> (tempfile::TempDir, String) {
    a_small_season(test);
    let dir = tempfile::tempdir().expect("temporary folder");
    let file = dir.path().join("farm.backup");
    run_ok(test, &["backup", "--out", file.to_str().expect("path")]);
    let whole = std::fs::read_to_string(&file).expect("the backup");
    (dir, whole)
}

/// A fresh database of the other backend (SQLite when PostgreSQL is not configured).
async fn other_backend(test: &TestDb) -> TestDb {
    if test.backend() == "sqlite" && std::env::var("TEST_DATABASE_URL").is_ok() {
        TestDb::postgres().await
    } else {
        TestDb::sqlite().await
    }
}

fn json_of(output: &std::process::Output) -> Value {
    serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(&output.stderr)))
}

db_test! {
    async fn a_backup_restored_into_the_other_backend_serves_the_same_plans(test: TestDb) {
        let plan_id = a_small_season(&test);
        // A compared team and the farm's transport costs: restoring the costs fires the
        // triggers that bump compared plans' versions (migration 0023), which must not stop
        // the restore or change what it restores.
        let comparison = harvest::team::transport::Comparison {
            field_id: "F01".into(),
            members: vec![],
            rows: vec![harvest::team::transport::TransportRow {
                transport: harvest::team::transport::Transport::SelfTransport,
                pickers: 5,
                trays_per_hour: 10.0,
                trays_per_hour_ci95: [9.0, 11.0],
                block_time_s: 3600.0,
                block_time_ci95_s: [3500.0, 3700.0],
                mean_nonproductive_s: 60.0,
                mean_wait_s: 0.0,
                trays: 10.0,
            }],
            runners_from_split: false,
            runs: 2,
            first_seed: 1,
            fruit: None,
            kg: 40.0,
        };
        harvest::db::transport::store(&test.db, plan_id, 0, &comparison, "<svg></svg>").await.expect("a comparison");
        let rule = harvest::team::costs::TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: Some(1300),
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: Some(12 * 3600),
        };
        harvest::db::transport_costs::set_rule(&test.db, &rule, "test").await.expect("costs");
        let field = harvest::db::transport_costs::fields(&test.db).await.expect("fields")[0].field_id.clone();
        harvest::db::transport_costs::set_field_picked_by(&test.db, &field, Some(11 * 3600), "test").await.expect("picked by");
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = dir.path().join("farm.backup");
        let file = file.to_str().expect("path");

        let backed_up = json_of(&harvest(&test.url, &["backup", "--out", file, "--json"]));
        let target = other_backend(&test).await;
        let restored = json_of(&harvest(&target.url, &["restore", file, "--json"]));

        assert_eq!(backed_up["rows"], restored["rows"]);
        assert!(backed_up["total_rows"].as_u64().expect("rows") > 1000, "{backed_up}");
        assert!(!Path::new(&format!("{file}.partial")).exists(), "no partial file is left");
        assert_eq!(
            backup::table_rows(&target.db).await.expect("rows"),
            backup::table_rows(&test.db).await.expect("rows")
        );
        let original = plans::load(&test.db, plan_id).await.expect("read").expect("the plan");
        let copy = plans::load(&target.db, plan_id).await.expect("read").expect("the plan");
        assert_eq!(serde_json::to_value(&copy).expect("JSON"), serde_json::to_value(&original).expect("JSON"));
        assert_eq!(harvest::db::transport_costs::rules(&target.db).await.expect("rules"), vec![rule]);
        assert_eq!(
            harvest::db::transport_costs::fields(&target.db).await.expect("fields"),
            harvest::db::transport_costs::fields(&test.db).await.expect("fields")
        );
        // The copy is a working store: its ids go on after the restored ones, and its
        // checks (the same plan shown) pass.
        let shown = run_ok(&target, &["plan", "--show", &plan_id.to_string(), "--json"]);
        assert_eq!(serde_json::from_str::<Value>(&shown).expect("JSON")["plan_id"], plan_id);
        run_ok(&target, &["plan", "--date", "2026-05-07"]);
        let listed: Value = serde_json::from_str(&run_ok(&target, &["plan", "--list", "--json"])).expect("JSON");
        assert!(listed[0]["id"].as_i64().expect("id") > plan_id, "{listed}");

        // Restoring over data needs --force, and then replaces it.
        let refused = harvest(&target.url, &["restore", file]);
        assert_eq!(refused.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&refused.stderr).contains("not empty"), "{}", String::from_utf8_lossy(&refused.stderr));
        run_ok(&target, &["restore", file, "--force"]);
        let listed: Value = serde_json::from_str(&run_ok(&target, &["plan", "--list", "--json"])).expect("JSON");
        assert_eq!(listed.as_array().expect("plans").len(), 1, "{listed}");
    }
}

db_test! {
    async fn a_truncated_edited_or_foreign_file_is_refused_and_changes_nothing(test: TestDb) {
        let (dir, whole) = a_small_season_backed_up(&test);
        let target = TestDb::sqlite().await;
        run_ok(&target, &["user", "list"]);

        let cases = [
            ("truncated", whole[..whole.len() / 2].to_owned(), "truncated"),
            ("edited", whole.replacen("{\"t\":\"workers\"", "{\"t\": \"workers\"", 1), "checksum"),
            ("foreign", "WorkerID,FieldID,Weight\nW1,F1,300\n".to_owned(), "not a harvest backup"),
            ("empty", String::new(), "empty"),
        ];
        for (name, text, said) in cases {
            let path = dir.path().join(name);
            std::fs::write(&path, &text).expect("write");
            let output = harvest(&target.url, &["restore", path.to_str().expect("path")]);
            let stderr = String::from_utf8_lossy(&output.stderr);
            assert_eq!(output.status.code(), Some(1), "{name}: {stderr}");
            assert!(stderr.contains(said) && stderr.contains("nothing was restored"), "{name}: {stderr}");
            assert_eq!(backup::stored_rows(&target.db).await.expect("rows"), 0, "{name}");
        }
    }
}

db_test! {
    async fn a_backup_taken_while_an_import_runs_holds_it_whole_or_not_at_all(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let big = dir.path().join("big.csv");
        // Big enough that the import is still writing when the backup starts.
        write_big_check_ins(&big, 300_000);
        let mut import = import_caught_writing(&test, &big).await;
        let file = dir.path().join("during.backup");
        let backed_up = json_of(&harvest(&test.url, &["backup", "--out", file.to_str().expect("path"), "--json"]));
        assert!(import.wait().expect("wait").success(), "the import finished");

        let rows = |table: &str| {
            backed_up["rows"].as_array().expect("rows").iter()
                .find(|r| r[0] == table).and_then(|r| r[1].as_u64()).expect("a count")
        };
        // The import is one transaction: all its check-ins and its record, or none.
        match rows("imports") {
            0 => assert_eq!(rows("check_ins"), 0),
            1 => assert_eq!(rows("check_ins"), 300_000),
            n => panic!("{n} imports"),
        }
        let target = TestDb::sqlite().await;
        let restored = json_of(&harvest(&target.url, &["restore", file.to_str().expect("path"), "--json"]));
        assert_eq!(restored["rows"], backed_up["rows"]);
    }
}

db_test! {
    async fn every_table_the_migrations_create_is_backed_up(test: TestDb) {
        let mut listed: Vec<String> =
            backup::TABLES.iter().chain(&backup::CACHES).map(|t| (*t).to_owned()).collect();
        listed.sort();
        assert_eq!(backup::created_tables(&test.db).await.expect("tables"), listed);
    }
}

db_test! {
    async fn a_backup_piped_in_is_restored_whole_and_a_file_that_changes_after_its_check_changes_nothing(test: TestDb) {
        let (_dir, whole) = a_small_season_backed_up(&test);
        let target = TestDb::sqlite().await;

        // `cat farm.backup | harvest restore /dev/stdin`: a pipe cannot be read twice.
        let piped = harvest_with_stdin(&target.url, &[], &["restore", "/dev/stdin", "--json"], &whole);
        assert_eq!(piped.status.code(), Some(0), "{}", String::from_utf8_lossy(&piped.stderr));
        assert_eq!(
            backup::table_rows(&target.db).await.expect("rows"),
            backup::table_rows(&test.db).await.expect("rows")
        );
        let again = harvest_with_stdin(&target.url, &[], &["restore", "/dev/stdin", "--force"], &whole);
        assert_eq!(again.status.code(), Some(0), "{}", String::from_utf8_lossy(&again.stderr));
        assert_eq!(
            backup::table_rows(&target.db).await.expect("rows"),
            backup::table_rows(&test.db).await.expect("rows")
        );

        // The second read is checked too: a load of anything but what was checked (half of
        // it, nothing, another backup) rolls back, and the store keeps what it had.
        let checked = backup::verify("farm.backup", whole.as_bytes()).expect("a good backup");
        let before = backup::table_rows(&target.db).await.expect("rows");
        let edited = whole.replacen("{\"t\":\"workers\"", "{\"t\": \"workers\"", 1);
        for (name, second_read) in [("half", &whole[..whole.len() / 2]), ("nothing", ""), ("edited", edited.as_str())] {
            let error = backup::restore(&target.db, "farm.backup", &checked, second_read.as_bytes(), true, &|| {})
                .await
                .expect_err(name);
            assert!(error.to_string().contains("nothing was restored"), "{name}: {error}");
            assert_eq!(backup::table_rows(&target.db).await.expect("rows"), before, "{name}");
        }
    }
}

crate::postgres_test! {
    async fn a_sqlite_store_with_a_nul_in_a_name_is_refused_by_postgres_naming_the_line_and_column(test: TestDb) {
        let source = TestDb::sqlite().await;
        a_small_season(&source);
        harvest::on_pool!(&source.db, pool => {
            sqlx::query("UPDATE workers SET name = 'Ana' || char(0) || 'Horvat' WHERE rowid = (SELECT MIN(rowid) FROM workers)")
                .execute(pool)
                .await
                .expect("a NUL in a name");
        });
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = dir.path().join("farm.backup");
        run_ok(&source, &["backup", "--out", file.to_str().expect("path")]);

        let output = harvest(&test.url, &["restore", file.to_str().expect("path")]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(stderr.contains("line 2 (workers, column name) holds a NUL character"), "{stderr}");
        assert!(stderr.contains("nothing was restored"), "{stderr}");
        assert_eq!(backup::stored_rows(&test.db).await.expect("rows"), 0);
    }
}
