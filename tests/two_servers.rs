//! Two `harvest serve` processes behind one proxy on one PostgreSQL database, as a farm group
//! runs them: each server here has its own connection pool and its own memory, as two
//! processes would. PostgreSQL only (SQLite is one process); ignored without
//! `TEST_DATABASE_URL`, like the other PostgreSQL tests.

use std::time::Duration;

use harvest::db::users::Role;
use harvest::web::WebConfig;
use reqwest::StatusCode;
use reqwest::header::{COOKIE, SET_COOKIE};

use crate::util::TestDb;
use crate::web::TestApp;

/// How long each server trusts a session it checked: short, so that the test can wait it out.
const CACHE_LIFE: Duration = Duration::from_millis(300);

fn config() -> WebConfig {
    WebConfig {
        session_cache_life: CACHE_LIFE,
        ..WebConfig::default()
    }
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[cfg_attr(
    not(postgres_tests),
    ignore = "set TEST_DATABASE_URL to run on PostgreSQL"
)]
async fn a_logout_on_one_server_is_refused_on_the_other() {
    let test = TestDb::postgres().await;
    let one = TestApp::spawn_with(&test, config()).await;
    let other = TestApp::spawn_on(test.another_pool().await, config()).await;
    let password = one.add_user("anna", Role::Manager, None).await;
    let login = one.log_in(&one.browser(), "anna", &password).await;
    let cookie = login
        .headers()
        .get(SET_COOKIE)
        .and_then(|value| value.to_str().ok())
        .and_then(|value| value.split(';').next())
        .expect("a session cookie")
        .to_owned();
    // The proxy sends the same cookie to either server.
    let client = one.browser();
    let get = |app: &TestApp, path: &str| client.get(app.url(path)).header(COOKIE, &cookie).send();
    assert_eq!(
        get(&other, "/").await.expect("GET").status(),
        StatusCode::OK,
        "the other server keeps the session now"
    );
    assert_eq!(get(&one, "/").await.expect("GET").status(), StatusCode::OK);

    let logout = client
        .post(one.url("/logout"))
        .header(COOKIE, &cookie)
        .send()
        .await
        .expect("POST /logout");
    tokio::time::sleep(CACHE_LIFE + Duration::from_millis(100)).await;

    assert_eq!(logout.status(), StatusCode::SEE_OTHER);
    assert_eq!(
        get(&one, "/").await.expect("GET").status(),
        StatusCode::SEE_OTHER
    );
    let refused = get(&other, "/").await.expect("GET");
    assert_eq!(
        refused.status(),
        StatusCode::SEE_OTHER,
        "the other server still lets the cookie in"
    );
    assert_eq!(
        refused
            .headers()
            .get(reqwest::header::LOCATION)
            .and_then(|v| v.to_str().ok()),
        Some("/login?next=/")
    );
}
