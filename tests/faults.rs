//! The faults a farm's server meets, with the real binary on real databases: a restore
//! killed half way, the database connection lost in the middle of an import and of a
//! publish, a full disk under an import and a backup, and a storm of logins while the
//! nightly import and the plan page run. Each checks that nothing is lost or half-written.
//!
//! PostgreSQL's restart is met as its clients meet it: the server ends their connection
//! (`pg_terminate_backend`, what a restart does to every session). Restarting the shared
//! test server itself would break every other test running beside these.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use harvest::db::backup;
use harvest::db::users::{self, Login, Role};
use harvest::on_pool;
use reqwest::StatusCode;
use serde_json::Value;

use crate::util::{
    TestDb, harvest, harvest_bin, import_is_writing, import_three_days, run_ok, write_big_check_ins,
};
use crate::{db_test, postgres_test};

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
const DATE: &str = "2026-05-07";

/// Fails when `child` has ended, or a minute after `since` (a bound on a broken test, not a
/// timing assertion), while a test waits for it to reach `what`; then waits 20 ms.
async fn still_before(child: &mut std::process::Child, what: &str, since: Instant) {
    assert!(
        since.elapsed() < Duration::from_secs(60),
        "never saw {what}"
    );
    let finished = child.try_wait().expect("poll the process").is_some();
    assert!(!finished, "the process finished before {what}");
    tokio::time::sleep(Duration::from_millis(20)).await;
}

db_test! {
    async fn a_restore_killed_half_way_leaves_the_database_as_it_was_and_a_rerun_restores_it_whole(test: TestDb) {
        // The backup: a store big enough that its restore is caught writing.
        let source = TestDb::sqlite().await;
        let dir = tempfile::tempdir().expect("temporary folder");
        let big = dir.path().join("big.csv");
        write_big_check_ins(&big, 300_000);
        run_ok(&source, &["import", big.to_str().expect("path")]);
        let file = dir.path().join("farm.backup");
        run_ok(&source, &["backup", "--out", file.to_str().expect("path")]);
        // The farm's own data, which the killed restore must not touch.
        import_three_days(&test);
        let before = backup::table_rows(&test.db).await.expect("rows");

        let mut restore = Command::new(harvest_bin())
            .args(["restore", file.to_str().expect("path"), "--force"])
            .env("DATABASE_URL", &test.url)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("spawn harvest restore");
        let since = Instant::now();
        while !restore_is_writing(&test).await {
            still_before(&mut restore, "the restore writing", since).await;
        }
        restore.kill().expect("kill -9");
        restore.wait().expect("reap");

        assert_eq!(backup::table_rows(&test.db).await.expect("rows"), before, "the killed restore left a trace");
        run_ok(&test, &["restore", file.to_str().expect("path"), "--force"]);
        assert_eq!(
            backup::table_rows(&test.db).await.expect("rows"),
            backup::table_rows(&source.db).await.expect("rows")
        );
    }
}

/// Whether a restore into `test` is writing now, uncommitted: SQLite's write-ahead log has
/// grown past 4 MB, or a PostgreSQL session holds this schema's check-ins (deleted by
/// `--force`, or being inserted), as [`import_is_writing`] cannot tell apart from other
/// tests' imports on the same server.
async fn restore_is_writing(test: &TestDb) -> bool {
    match test.db {
        harvest::db::Db::Sqlite(_) => import_is_writing(test).await,
        harvest::db::Db::Postgres(_) => !holders_of(test, "check_ins", false).await.is_empty(),
    }
}

/// The backends (other than this one) that hold a lock on `table` of this test's schema
/// (`waiting`: that wait for one).
async fn holders_of(test: &TestDb, table: &str, waiting: bool) -> Vec<i32> {
    on_pool!(&test.db, pool => {
        sqlx::query_scalar(
            "SELECT DISTINCT l.pid FROM pg_locks l
             WHERE l.relation = to_regclass(current_schema() || '.' || $1)
               AND l.pid <> pg_backend_pid() AND l.granted = NOT $2",
        )
        .bind(table)
        .bind(waiting)
        .fetch_all(pool)
        .await
        .expect("pg_locks")
    })
}

/// Starts `harvest ARGS` on `test`, waits until its session holds (`waiting`: waits for) a
/// lock on `table`, and ends that session as a server restart would; returns the process,
/// its standard error piped.
async fn caught(test: &TestDb, args: &[&str], table: &str, waiting: bool) -> std::process::Child {
    let mut child = Command::new(harvest_bin())
        .args(args)
        .env("DATABASE_URL", &test.url)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn harvest");
    let since = Instant::now();
    let sessions = loop {
        let found = holders_of(test, table, waiting).await;
        if !found.is_empty() {
            break found;
        }
        still_before(&mut child, &format!("harvest {args:?} at {table}"), since).await;
    };
    for pid in sessions {
        let ended: bool = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT pg_terminate_backend($1)").bind(pid).fetch_one(pool).await.expect("terminate")
        });
        assert!(ended, "backend {pid} was not ended");
    }
    child
}

async fn check_ins(test: &TestDb) -> i64 {
    on_pool!(&test.db, pool => {
        sqlx::query_scalar("SELECT COUNT(*) FROM check_ins").fetch_one(pool).await.expect("count")
    })
}

postgres_test! {
    async fn an_import_whose_connection_is_lost_stores_nothing_and_its_rerun_stores_the_file_once(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let big = dir.path().join("big.csv");
        write_big_check_ins(&big, 300_000);
        let before = backup::table_rows(&test.db).await.expect("rows");

        let import = caught(&test, &["import", big.to_str().expect("path")], "check_ins", false).await;
        let output = import.wait_with_output().expect("the import ends");

        assert_ne!(output.status.code(), Some(0), "the import said it succeeded");
        assert!(!output.stderr.is_empty(), "the import failed without a word");
        assert_eq!(backup::table_rows(&test.db).await.expect("rows"), before, "half an import was kept");
        let rerun: Value = serde_json::from_str(&run_ok(&test, &["import", "--json", big.to_str().expect("path")])).expect("JSON");
        assert_eq!(rerun["files"][0]["accepted"], 300_000, "{rerun}");
        assert_eq!(check_ins(&test).await, 300_000);
        let again: Value = serde_json::from_str(&run_ok(&test, &["import", "--json", big.to_str().expect("path")])).expect("JSON");
        assert_eq!(again["files"][0]["already_imported"], true, "{again}");
        assert_eq!(check_ins(&test).await, 300_000, "the file was stored twice");
    }
}

postgres_test! {
    async fn a_publish_whose_connection_is_lost_publishes_nothing_and_a_retry_publishes_once(test: TestDb) {
        import_three_days(&test);
        run_ok(&test, &["plan", "--date", DATE, "--method", "rr3"]);
        let status = |test: &TestDb| {
            let db = test.db.clone();
            async move {
                on_pool!(&db, pool => {
                    sqlx::query_as::<_, (String, i64)>("SELECT status, COUNT(*) FROM plans GROUP BY status ORDER BY status")
                        .fetch_all(pool).await.expect("plans")
                })
            }
        };
        let drafted = status(&test).await;
        // The publish's last statement, its audit event, waits behind this lock, so that it
        // is caught with its updates made and not committed.
        let blocker = test.another_pool().await;
        let harvest::db::Db::Postgres(blocker) = blocker else { unreachable!("a PostgreSQL test") };
        let mut lock = blocker.begin().await.expect("begin");
        sqlx::query("LOCK TABLE audit_events IN EXCLUSIVE MODE").execute(&mut *lock).await.expect("lock");

        let publish = caught(&test, &["plan", "--date", DATE, "--publish"], "audit_events", true).await;
        let output = publish.wait_with_output().expect("the publish ends");
        lock.rollback().await.expect("unlock");

        assert_ne!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        assert_eq!(status(&test).await, drafted, "a half publish was kept");
        run_ok(&test, &["plan", "--date", DATE, "--publish"]);
        assert_eq!(status(&test).await, [("published".to_owned(), 1)]);
    }
}

/// Runs `script` (sh) in a mount namespace of its own with a `size`-byte tmpfs at `$DISK`,
/// so that the disk fills without touching the machine's; what the script needs to keep it
/// copies out of `$DISK` (which vanishes with the namespace). Returns its output.
fn on_a_small_disk(size: u64, script: &str, envs: &[(&str, &str)]) -> std::process::Output {
    let disk = tempfile::tempdir().expect("a mount point");
    let wrapped = format!("mount -t tmpfs -o size={size} tmpfs \"$DISK\" || exit 90\n{script}");
    let output = Command::new("unshare")
        .args(["--mount", "--map-root-user", "sh", "-c", &wrapped])
        .env("DISK", disk.path())
        .env("HARVEST", harvest_bin())
        .env_remove("HARVEST_LOG")
        .envs(envs.iter().copied())
        .output()
        .expect("unshare (util-linux) runs");
    assert_ne!(
        output.status.code(),
        Some(90),
        "cannot mount a small tmpfs in a namespace of its own (needs root, or unprivileged user namespaces): {}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_import_and_a_backup_on_a_full_disk_fail_clearly_and_leave_nothing_half_written() {
    let test = TestDb::sqlite().await;
    import_three_days(&test);
    let before = backup::table_rows(&test.db).await.expect("rows");
    let db_file = test.url.trim_start_matches("sqlite://").to_owned();
    // Closing the last connection checkpoints the write-ahead log into the file.
    test.db.close().await;
    let size = std::fs::metadata(&db_file).expect("the database").len();
    let work = tempfile::tempdir().expect("temporary folder");
    let big = work.path().join("big.csv");
    write_big_check_ins(&big, 300_000);
    let out = tempfile::tempdir().expect("a folder for the database after");
    let path = |p: &Path| p.to_str().expect("UTF-8 path").to_owned();

    // The database on a disk with 2 MB to spare: the import's 300,000 rows do not fit.
    let import = on_a_small_disk(
        size + (2 << 20),
        r#"cp "$DB" "$DISK/farm.db" || exit 91
           "$HARVEST" --database-url "sqlite://$DISK/farm.db" import "$BIG"; echo "import=$?"
           cp "$DISK"/farm.db* "$OUT""#,
        &[
            ("DB", &db_file),
            ("BIG", &path(&big)),
            ("OUT", &path(out.path())),
        ],
    );
    let (stdout, stderr) = (
        String::from_utf8_lossy(&import.stdout),
        String::from_utf8_lossy(&import.stderr),
    );
    assert!(stdout.contains("import=1"), "{stdout}\n{stderr}");
    assert!(
        stderr.contains("disk is full"),
        "the import does not say the disk is full: {stderr}"
    );
    let copy = harvest::db::Db::open(&format!("sqlite://{}/farm.db", out.path().display()))
        .await
        .expect("the database after");
    assert_eq!(
        backup::table_rows(&copy).await.expect("rows"),
        before,
        "the full disk changed the store"
    );
    copy.close().await;

    // A backup onto a disk of 64 kB: it cannot be written whole, and no part of it is left.
    let backup = on_a_small_disk(
        64 << 10,
        r#""$HARVEST" --database-url "sqlite://$DB" backup --out "$DISK/farm.backup"; echo "backup=$?"
           ls -a "$DISK""#,
        &[("DB", &db_file)],
    );
    let (stdout, stderr) = (
        String::from_utf8_lossy(&backup.stdout),
        String::from_utf8_lossy(&backup.stderr),
    );
    assert!(stdout.contains("backup=1"), "{stdout}\n{stderr}");
    assert!(stderr.contains("No space left on device"), "{stderr}");
    assert!(
        !stdout.contains("farm.backup"),
        "a partial backup was left: {stdout}"
    );
}

/// The server's peak resident memory, from `/proc`.
fn peak_memory_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).expect("/proc status");
    status
        .lines()
        .find_map(|line| line.strip_prefix("VmHWM:"))
        .and_then(|rest| rest.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("VmHWM")
}

db_test! {
    async fn a_login_storm_during_the_nightly_import_leaves_the_pages_answering_and_memory_bounded(test: TestDb) {
        import_three_days(&test);
        run_ok(&test, &["plan", "--date", DATE, "--method", "rr3"]);
        let listed: Value = serde_json::from_str(&run_ok(&test, &["plan", "--list", "--json"])).expect("JSON");
        let plan_id = listed[0]["id"].as_i64().expect("a plan id");
        let hash = users::hash_password("the manager's password").expect("hash");
        let login = Login::parse("boss").expect("login");
        let new = users::NewUser { login: &login, role: Role::Manager, team_leader: None, language: None };
        users::create_user(&test.db, new, &hash, harvest::db::now().unix_s(), "test").await.expect("user");
        let (mut server, base) = crate::util::servers::harvest_serve(&test.url, Stdio::null());
        let manager = reqwest::Client::builder().cookie_store(true).redirect(reqwest::redirect::Policy::none()).build().expect("client");
        let logged_in = manager
            .post(format!("{base}/login"))
            .header("Origin", &base)
            .form(&[("login", "boss"), ("password", "the manager's password"), ("next", "")])
            .send()
            .await
            .expect("log in");
        assert_eq!(logged_in.status(), StatusCode::SEE_OTHER);

        // 300 logins at once with made-up names, as the probe sent them, from 150 addresses
        // (loopback's 127.0.1.x), so that the per-address limit lets every one through to
        // the hash slots.
        let storm: Vec<_> = (0..300)
            .map(|i| {
                let address = std::net::IpAddr::from([127, 0, 1, 1 + (i % 150) as u8]);
                let client = reqwest::Client::builder().local_address(address).build().expect("client");
                let (url, origin) = (format!("{base}/login"), base.clone());
                tokio::spawn(async move {
                    let login = format!("intruder{i}");
                    client
                        .post(url)
                        .header("Origin", origin)
                        .form(&[("login", login.as_str()), ("password", "guess"), ("next", "")])
                        .send()
                        .await
                        .map(|r| r.status())
                })
            })
            .collect();
        let nightly = Path::new(SEASON).join("checkins_2026-05-07.csv");
        let import = tokio::task::spawn_blocking({
            let url = test.url.clone();
            move || harvest(&url, &["import", nightly.to_str().expect("path")])
        });
        // The manager's pages, asked one after another for as long as the storm lasts.
        let (mut statuses, mut plan_waits, mut health_waits) = (Vec::new(), Vec::new(), Vec::new());
        while plan_waits.len() < 10 || storm.iter().any(|login| !login.is_finished()) {
            let asked = Instant::now();
            let plan = manager.get(format!("{base}/plans/{plan_id}")).send().await.expect("the plan page");
            plan_waits.push(asked.elapsed());
            let asked = Instant::now();
            let health = manager.get(format!("{base}/healthz")).send().await.expect("/healthz");
            health_waits.push(asked.elapsed());
            statuses.push((plan.status(), health.status()));
        }
        let mut answers = Vec::new();
        for login in storm {
            answers.push(login.await.expect("a login task").expect("an answer"));
        }
        let import = import.await.expect("the import task");
        let peak_kb = peak_memory_kb(server.id());
        server.kill().expect("stop the server");
        server.wait().expect("reap");

        // Reported for RELIABILITY.md (run with --no-capture); never asserted on.
        let busy = answers.iter().filter(|s| **s == StatusCode::SERVICE_UNAVAILABLE).count();
        let p99 = |waits: &mut Vec<Duration>| {
            waits.sort();
            waits[(waits.len() * 99).div_ceil(100) - 1]
        };
        eprintln!(
            "storm on {}: peak {} MB, {busy} of 300 logins told 503; p99 of {} plan pages {:?}, of /healthz {:?}",
            test.backend(),
            peak_kb / 1024,
            plan_waits.len(),
            p99(&mut plan_waits),
            p99(&mut health_waits)
        );
        assert_eq!(import.status.code(), Some(0), "{}", String::from_utf8_lossy(&import.stderr));
        assert!(statuses.iter().all(|&(plan, health)| plan == StatusCode::OK && health == StatusCode::OK), "{statuses:?}");
        assert!(
            answers.iter().all(|s| [StatusCode::UNAUTHORIZED, StatusCode::SERVICE_UNAVAILABLE, StatusCode::TOO_MANY_REQUESTS].contains(s)),
            "{answers:?}"
        );
        assert!(peak_kb < 300 * 1024, "the server peaked at {} MB", peak_kb / 1024);
    }
}
