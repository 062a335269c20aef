//! Two `harvest serve` processes on one database, as a farm group runs them behind a proxy:
//! each server has its own pool, background jobs and in-memory caches, and shares only the
//! database.

use harvest::web::WebConfig;

use crate::util::TestDb;
use crate::web::TestApp;

/// Two servers on `test`'s database, each on a pool of its own.
pub async fn two_servers(test: &TestDb) -> [TestApp; 2] {
    [server(test).await, server(test).await]
}

/// One more server on `test`'s database, on a pool of its own.
pub async fn server(test: &TestDb) -> TestApp {
    TestApp::spawn_on(test.another_pool().await, WebConfig::default()).await
}

/// Starts the real `harvest serve` on an OS-chosen port of 127.0.0.1 against `database_url`,
/// at its default log level, with its stderr going to `stderr`; returns the process and the
/// base URL its first line announces.
pub fn harvest_serve(
    database_url: &str,
    stderr: std::process::Stdio,
) -> (std::process::Child, String) {
    let mut server = std::process::Command::new(crate::util::harvest_bin())
        .args(["serve", "--bind", "127.0.0.1:0"])
        .env("DATABASE_URL", database_url)
        .env_remove("HARVEST_LOG")
        .stdout(std::process::Stdio::piped())
        .stderr(stderr)
        .spawn()
        .expect("spawn harvest serve");
    let mut banner = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(server.stdout.take().expect("stdout")),
        &mut banner,
    )
    .expect("the serving line");
    let base = banner
        .split_whitespace()
        .find(|word| word.starts_with("http://"))
        .unwrap_or_else(|| panic!("no address in {banner:?}"))
        .trim_end_matches('/')
        .to_owned();
    (server, base)
}
