//! Helpers shared by the integration tests: a fresh database per test on either backend,
//! and running the `harvest` binary.

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::atomic::{AtomicU32, Ordering};

use harvest::db::Db;

pub mod browser;
pub mod servers;

/// Defines one async database test per backend: `NAME::sqlite` always, and `NAME::postgres`
/// when `TEST_DATABASE_URL` was set at build time (otherwise it is reported as ignored).
/// The body receives a fresh, migrated [`TestDb`].
#[macro_export]
macro_rules! db_test {
    ($(#[$meta:meta])* async fn $name:ident($db:ident: TestDb) $body:block) => {
        mod $name {
            #[allow(unused_imports)]
            use super::*;

            async fn body($db: $crate::util::TestDb) $body

            #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
            $(#[$meta])*
            async fn sqlite() {
                body($crate::util::TestDb::sqlite().await).await
            }

            #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
            #[cfg_attr(not(postgres_tests), ignore = "set TEST_DATABASE_URL to run on PostgreSQL")]
            $(#[$meta])*
            async fn postgres() {
                body($crate::util::TestDb::postgres().await).await
            }
        }
    };
}

/// Defines one async test that runs only on PostgreSQL (what SQLite cannot be: a database
/// shared by several server processes), reported as ignored without `TEST_DATABASE_URL` at
/// build time like the PostgreSQL half of [`db_test!`]. The body receives a fresh, migrated
/// [`TestDb`] in its own schema.
#[macro_export]
macro_rules! postgres_test {
    ($(#[$meta:meta])* async fn $name:ident($db:ident: TestDb) $body:block) => {
        #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
        #[cfg_attr(not(postgres_tests), ignore = "set TEST_DATABASE_URL to run on PostgreSQL")]
        $(#[$meta])*
        async fn $name() {
            let $db = $crate::util::TestDb::postgres().await;
            $body
        }
    };
}

/// A fresh, migrated database that is removed when the test ends: a temporary SQLite file,
/// or a new schema in the PostgreSQL database named by `TEST_DATABASE_URL`.
pub struct TestDb {
    /// The handle the application code uses.
    pub db: Db,
    /// A URL that reaches the same database, for running the binary against it.
    pub url: String,
    cleanup: Cleanup,
}

enum Cleanup {
    Sqlite(#[allow(dead_code)] tempfile::TempDir),
    Postgres { base_url: String, schema: String },
}

impl TestDb {
    /// A new SQLite database in a temporary folder.
    pub async fn sqlite() -> TestDb {
        TestDb::sqlite_unmigrated().await.migrated().await
    }

    /// A new SQLite database in a temporary folder, with no migration applied.
    pub async fn sqlite_unmigrated() -> TestDb {
        let dir = tempfile::tempdir().expect("temporary folder");
        let url = format!("sqlite://{}", dir.path().join("test.db").display());
        let db = Db::open(&url).await.expect("SQLite test database");
        TestDb {
            db,
            url,
            cleanup: Cleanup::Sqlite(dir),
        }
    }

    /// A new schema in the PostgreSQL database of `TEST_DATABASE_URL`. Panics when the
    /// variable is missing or the server is unreachable: a PostgreSQL test must never pass
    /// without PostgreSQL.
    pub async fn postgres() -> TestDb {
        TestDb::postgres_unmigrated().await.migrated().await
    }

    /// A new schema in the PostgreSQL database of `TEST_DATABASE_URL`, with no migration
    /// applied.
    pub async fn postgres_unmigrated() -> TestDb {
        let base_url = std::env::var("TEST_DATABASE_URL")
            .expect("TEST_DATABASE_URL must name the PostgreSQL test database");
        let schema = unique_name("t");
        let admin = Db::connect_postgres(base_url.parse().expect("TEST_DATABASE_URL"))
            .await
            .unwrap_or_else(|e| panic!("PostgreSQL at {base_url} is unreachable: {e}"));
        if let Db::Postgres(pool) = &admin {
            sqlx::query(sqlx::AssertSqlSafe(format!("CREATE SCHEMA {schema}")))
                .execute(pool)
                .await
                .expect("create test schema");
        }
        admin.close().await;
        let separator = if base_url.contains('?') { '&' } else { '?' };
        let url = format!("{base_url}{separator}options[search_path]={schema}");
        let db = Db::open(&url).await.expect("PostgreSQL test database");
        TestDb {
            db,
            url,
            cleanup: Cleanup::Postgres { base_url, schema },
        }
    }

    /// A second connection pool on the same database, as a second server process opens.
    pub async fn another_pool(&self) -> Db {
        Db::open(&self.url)
            .await
            .expect("a second pool on the test database")
    }

    async fn migrated(self) -> TestDb {
        self.db.migrate().await.expect("migrations apply");
        self
    }
}

impl TestDb {
    /// `sqlite` or `postgres`, for naming artefacts.
    pub fn backend(&self) -> &'static str {
        match self.cleanup {
            Cleanup::Sqlite(_) => "sqlite",
            Cleanup::Postgres { .. } => "postgres",
        }
    }
}

impl Drop for TestDb {
    fn drop(&mut self) {
        if let Cleanup::Postgres { base_url, schema } = &self.cleanup {
            let (base_url, schema) = (base_url.clone(), schema.clone());
            // Drop runs inside the test's runtime, which cannot block on itself: drop the
            // schema from a thread with a runtime of its own.
            let dropped = std::thread::spawn(move || {
                let runtime = tokio::runtime::Builder::new_current_thread()
                    .enable_all()
                    .build()
                    .expect("runtime");
                runtime.block_on(async {
                    let pool = sqlx::PgPool::connect(&base_url).await?;
                    sqlx::query(sqlx::AssertSqlSafe(format!(
                        "DROP SCHEMA IF EXISTS {schema} CASCADE"
                    )))
                    .execute(&pool)
                    .await?;
                    pool.close().await;
                    Ok::<_, sqlx::Error>(())
                })
            })
            .join();
            if let Ok(Err(error)) = dropped {
                eprintln!("could not drop test schema: {error}");
            }
        }
    }
}

/// A name no other test in any process uses at the same time.
pub fn unique_name(prefix: &str) -> String {
    static COUNTER: AtomicU32 = AtomicU32::new(0);
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    format!(
        "{prefix}_{}_{}_{nanos}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

/// The path of the built `harvest` binary.
pub fn harvest_bin() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_harvest"))
}

/// Runs `harvest` with the given arguments and database URL, waiting for it to finish.
pub fn harvest(database_url: &str, args: &[&str]) -> Output {
    std::process::Command::new(harvest_bin())
        .args(args)
        .env("DATABASE_URL", database_url)
        .env_remove("HARVEST_LOG")
        .output()
        .expect("run harvest")
}

/// Runs `harvest` on the test database, asserts that it succeeded and returns its stdout.
pub fn run_ok(test: &TestDb, args: &[&str]) -> String {
    let output = harvest(&test.url, args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "harvest {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Runs the built `harvest` binary with `args` in the folder `dir`.
pub fn harvest_in(dir: &Path, args: &[&str]) -> Output {
    std::process::Command::new(harvest_bin())
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the harvest binary runs")
}

/// Every file under `dir`, as paths relative to it, sorted.
pub fn files_under(dir: &Path) -> Vec<String> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<String>) {
        for entry in std::fs::read_dir(dir).expect("a readable folder") {
            let path = entry.expect("a folder entry").path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                let relative = path.strip_prefix(root).expect("under the root");
                out.push(relative.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    let mut out = Vec::new();
    walk(dir, dir, &mut out);
    out.sort();
    out
}

/// Writes `rows` valid check-ins of 2026-05-04 (500 workers, 7 fields) to `path`: a file big
/// enough that its import can be caught half-way.
pub fn write_big_check_ins(path: &Path, rows: u32) {
    use std::io::Write;
    let mut file = std::io::BufWriter::new(std::fs::File::create(path).expect("create"));
    file.write_all(b"WorkerID,FieldID,Weight,Date,Time\n")
        .expect("header");
    for i in 0..rows {
        let (worker, second) = (i % 500, 21_600 + i / 500);
        writeln!(
            file,
            "W{worker},F{},{},2026-05-04,{:02}:{:02}:{:02}",
            worker % 7,
            3500 + i % 1000,
            second / 3600,
            second / 60 % 60,
            second % 60
        )
        .expect("row");
    }
    file.flush().expect("flush");
}

/// Whether an import into `test` is writing check-ins now, uncommitted: SQLite's
/// write-ahead log has grown past 4 MB, or PostgreSQL shows the insert running.
pub async fn import_is_writing(test: &TestDb) -> bool {
    match &test.db {
        Db::Sqlite(_) => {
            let wal = test.url.trim_start_matches("sqlite://").to_owned() + "-wal";
            std::fs::metadata(wal).is_ok_and(|m| m.len() > 4 << 20)
        }
        Db::Postgres(pool) => {
            let rows: i64 = sqlx::query_scalar(
                "SELECT COUNT(*) FROM pg_stat_activity WHERE query LIKE 'INSERT INTO check_ins%' AND state <> 'idle'",
            )
            .fetch_one(pool)
            .await
            .expect("activity");
            rows > 0
        }
    }
}

/// Runs `harvest` on `database_url` with `envs` set and `stdin` as its standard input.
pub fn harvest_with_stdin(
    database_url: &str,
    envs: &[(&str, &str)],
    args: &[&str],
    stdin: &str,
) -> Output {
    use std::io::Write;
    let mut child = std::process::Command::new(harvest_bin())
        .args(args)
        .env("DATABASE_URL", database_url)
        .env_remove("HARVEST_LOG")
        .envs(envs.iter().copied())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("run harvest");
    let mut input = child.stdin.take().expect("stdin");
    input.write_all(stdin.as_bytes()).expect("write stdin");
    drop(input);
    child.wait_with_output().expect("harvest finishes")
}

/// Starts `harvest import FILE` into `test` and returns the running process once it is
/// writing ([`import_is_writing`]), its rows not yet committed.
pub async fn import_caught_writing(test: &TestDb, file: &Path) -> std::process::Child {
    let mut import = std::process::Command::new(harvest_bin())
        .args(["import", file.to_str().expect("UTF-8 path")])
        .env("DATABASE_URL", &test.url)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn harvest import");
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    while !import_is_writing(test).await {
        assert!(
            std::time::Instant::now() < deadline,
            "the import never started writing"
        );
        let finished = import.try_wait().expect("poll the import").is_some();
        assert!(!finished, "the import finished before it was seen writing");
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    import
}

/// The first three days of the sample season (2026-05-04 to 06, with the fields and the
/// week's workers) and the evening sheet of the fourth, imported: a small store quickly.
pub fn import_three_days(test: &TestDb) {
    let season = Path::new(env!("CARGO_MANIFEST_DIR")).join("sample_data/season");
    let dir = tempfile::tempdir().expect("temporary folder");
    for name in [
        "fields.csv",
        "workers_week_2026-W19.csv",
        "checkins_2026-05-04.csv",
        "checkins_2026-05-05.csv",
        "checkins_2026-05-06.csv",
        "yields_2026-05-07.csv",
    ] {
        std::fs::copy(season.join(name), dir.path().join(name)).expect("copy");
    }
    run_ok(test, &["import", dir.path().to_str().expect("path")]);
}

/// The sample season imported and the draft plan of `date` stored by `harvest plan` (which
/// stores `planning::plan` through `db::plans::store_draft`); returns the draft's id. The plan
/// is RR3's, so that its teams are the same on a loaded machine: `opt`, the default, stops at
/// a wall-clock cap, and the tests name teams by their sizes.
pub async fn sample_season_with_a_draft(test: &TestDb, date: &str) -> i64 {
    let season = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
    let import = harvest(&test.url, &["import", season]);
    assert_eq!(
        import.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&import.stderr)
    );
    let plan = harvest(&test.url, &["plan", "--date", date, "--method", "rr3"]);
    assert_eq!(
        plan.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plan.stderr)
    );
    harvest::on_pool!(&test.db, pool => sqlx::query_scalar("SELECT id FROM plans WHERE status = 'draft'")
        .fetch_one(pool).await.expect("the draft"))
}

/// Stores `count` finished, empty check-in imports named `checkins_2026-05-DD.csv` (DD from
/// 01), oldest first, for tests of the import history.
pub async fn add_empty_imports(db: &Db, count: u32) {
    for day in 1..=count {
        let new = harvest::db::imports::NewImport {
            file_name: format!("checkins_2026-05-{day:02}.csv"),
            sha256: format!("sha-{day}"),
            kind: importers::Kind::CheckIns,
            replace: false,
            actor: "test".into(),
        };
        harvest::db::imports::ImportWriter::begin(db, new)
            .await
            .expect("begin an import")
            .finish(false)
            .await
            .expect("finish the import");
    }
}

/// The picking days of the stored check-ins (of fields whose fruit is known), aggregated in
/// Rust by `workforce::picking_days`: no SQL aggregate and no kept table involved.
pub async fn pure_picking_days(test: &TestDb) -> Vec<harvest::workforce::PickingDay> {
    let raw: Vec<(String, String, chrono::NaiveDate, i32, i64)> = harvest::on_pool!(&test.db, pool => {
        sqlx::query_as(
            "SELECT c.worker_id, f.fruit, c.date, c.time_s, c.weight_g
             FROM check_ins c JOIN fields f ON f.id = c.field_id WHERE f.fruit IS NOT NULL",
        )
        .fetch_all(pool)
        .await
        .expect("raw check-ins")
    });
    let check_ins: Vec<harvest::workforce::FruitCheckIn> = raw
        .into_iter()
        .map(
            |(worker_id, fruit, date, time_s, weight_g)| harvest::workforce::FruitCheckIn {
                worker_id,
                fruit: importers::Fruit::parse(&fruit).expect("fruit"),
                date,
                time_s: time_s as u32,
                weight_g: weight_g as u32,
            },
        )
        .collect();
    harvest::workforce::picking_days(&check_ins)
}
