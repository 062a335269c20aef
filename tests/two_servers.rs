//! Two `harvest serve` processes behind one proxy on one PostgreSQL database, as a farm group
//! runs them: each server here has its own connection pool and its own memory, as two
//! processes would. A logout on one is refused on the other within the session cache's life;
//! a runner split started on one runs once, and the other shows it running, will not start it
//! again, then shows its result. PostgreSQL only (SQLite is one process); ignored without
//! `TEST_DATABASE_URL`, like the other PostgreSQL tests.

use std::time::Duration;

use harvest::db::Db;
use harvest::db::users::Role;
use harvest::on_pool;
use harvest::web::WebConfig;
use reqwest::StatusCode;
use reqwest::header::{COOKIE, SET_COOKIE};

use crate::postgres_test;
use crate::team::{Day, arrange, team_json, wait_for_split};
use crate::util::servers::two_servers;
use crate::web::TestApp;

/// How long each server trusts a session it checked: short, so that the test can wait it out.
const CACHE_LIFE: Duration = Duration::from_millis(300);

fn config() -> WebConfig {
    WebConfig {
        session_cache_life: CACHE_LIFE,
        ..WebConfig::default()
    }
}

postgres_test! {
    async fn a_logout_on_one_server_is_refused_on_the_other(test: TestDb) {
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
}

/// The team's split job's state as `app` shows it.
async fn job_state(app: &TestApp, token: &str, plan_id: i64, position: i32) -> String {
    let json = team_json(app, token, plan_id, position).await;
    json["job"]["state"].as_str().unwrap_or("none").to_owned()
}

/// The stored claim of the job: who holds it and how many runs it had.
async fn claim(app: &TestApp, key: &str) -> (String, i64) {
    on_pool!(&app.db, pool => sqlx::query_as("SELECT claimed_by, claims FROM jobs WHERE key = $1")
        .bind(key).fetch_one(pool).await.expect("the job's row"))
}

postgres_test! {
    async fn a_split_started_on_one_server_runs_once_and_the_other_shows_it(test: TestDb) {
        let Day { plan_id, small, .. } = arrange(&test).await;
        let [one, other] = two_servers(&test).await;
        let password = one.add_user("boss", Role::Manager, None).await;
        let (on_one, on_other) = (one.browser(), other.browser());
        one.log_in(&on_one, "boss", &password).await;
        other.log_in(&on_other, "boss", &password).await;
        let token = one.api_token(Role::Manager).await;
        let split = format!("/plans/{plan_id}/teams/{small}/split");
        let key = format!("runners/{plan_id}/{small}");
        // Hold the job at its last step: its store waits for this lock, so the job is
        // certainly still running when the other server is asked (no race with its speed).
        let Db::Postgres(pool) = &test.db else { unreachable!("a PostgreSQL test") };
        let mut lock = pool.begin().await.expect("begin");
        sqlx::query("LOCK TABLE runner_splits IN EXCLUSIVE MODE").execute(&mut *lock).await.expect("lock");

        let started = on_one.post(one.url(&split)).form(&[("go", "1")]).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        let mut seen = job_state(&other, &token, plan_id, small).await;
        while seen == "queued" {
            tokio::time::sleep(std::time::Duration::from_millis(50)).await;
            seen = job_state(&other, &token, plan_id, small).await;
        }
        let (claimant, runs) = claim(&one, &key).await;
        let again = on_other.post(other.url(&split)).form(&[("go", "1")]).send().await.expect("POST");
        let page = on_other.get(other.url(&format!("/plans/{plan_id}/teams/{small}"))).send().await.expect("GET").text().await.expect("page");

        assert_eq!(seen, "running", "the other server shows the job");
        assert_eq!(job_state(&one, &token, plan_id, small).await, "running");
        assert_eq!(again.status(), StatusCode::SEE_OTHER);
        assert_eq!(claim(&other, &key).await, (claimant, runs), "the second POST claimed nothing");
        assert_eq!(runs, 1);
        assert!(page.contains("id=\"split-progress\""), "{page}");
        // The route the page follows the job from says the same on both servers: it reads the
        // one row (read again while a progress write lands between the two looks).
        let followed = |client: &reqwest::Client, app: &TestApp| {
            let request = client.get(app.url(&format!("/api/v1/jobs?key={key}"))).send();
            async move {
                let mut json: serde_json::Value = request.await.expect("GET").json().await.expect("JSON");
                json["jobs"][0]["left_s"].take();
                json["text"].take();
                json
            }
        };
        let mut both = (followed(&on_one, &one).await, followed(&on_other, &other).await);
        for _ in 0..50 {
            if both.0 == both.1 {
                break;
            }
            both = (followed(&on_one, &one).await, followed(&on_other, &other).await);
        }
        assert_eq!(both.0, both.1, "the two servers follow the job differently");
        assert_eq!(both.0["jobs"][0]["state"], "running", "{}", both.0);
        assert_eq!(both.0["active"], true, "{}", both.0);
        lock.commit().await.expect("release the lock");
        let done = wait_for_split(&other, &token, plan_id, small).await;
        assert_eq!(done["job"]["state"], "finished", "{done}");
        assert!(done["split"]["runners"].as_i64().is_some(), "{done}");
        assert_eq!(claim(&one, &key).await.1, 1, "one run in all");
    }
}

postgres_test! {
    async fn a_season_review_computed_on_one_server_is_shown_by_the_other_and_not_run_again(test: TestDb) {
        crate::util::run_ok(&test, &["import", crate::browser::SEASON]);
        let [one, other] = two_servers(&test).await;
        let password = one.add_user("boss", Role::Manager, None).await;
        let (on_one, on_other) = (one.browser(), other.browser());
        one.log_in(&on_one, "boss", &password).await;
        other.log_in(&on_other, "boss", &password).await;
        let range = [("from", "2026-05-04"), ("to", "2026-05-06")];
        let page = "/review?from=2026-05-04&to=2026-05-06";
        let text = |client: &reqwest::Client, app: &TestApp| {
            let request = client.get(app.url(page)).send();
            async move { request.await.expect("GET").text().await.expect("body") }
        };

        let started = on_one.post(one.url("/review")).form(&range).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        let mut shown = text(&on_one, &one).await;
        // Bounded polling, not a timing assertion.
        for _ in 0..600 {
            if !shown.contains("Replaying the season") {
                break;
            }
            tokio::time::sleep(Duration::from_millis(200)).await;
            shown = text(&on_one, &one).await;
        }
        assert!(shown.contains("Historic: 2026-05-04 – 2026-05-06"), "{shown}");

        let elsewhere = text(&on_other, &other).await;
        assert!(elsewhere.contains("Historic: 2026-05-04 – 2026-05-06"), "the other server shows no result: {elsewhere}");
        assert!(!elsewhere.contains("Not run for this range"), "{elsewhere}");
        let jobs = |db: &Db| {
            let db = db.clone();
            async move {
                on_pool!(&db, pool => sqlx::query_scalar::<_, i64>("SELECT COUNT(*) FROM jobs").fetch_one(pool).await.expect("jobs"))
            }
        };
        let before = jobs(&test.db).await;
        let again = on_other.post(other.url("/review")).form(&range).send().await.expect("POST");
        assert_eq!(again.status(), StatusCode::SEE_OTHER);
        assert_eq!(jobs(&test.db).await, before, "the other server started the replay again");
        let claimed: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COALESCE(MAX(claims), 0) FROM jobs").fetch_one(pool).await.expect("claims")
        });
        assert_eq!(claimed, 1, "the review ran more than once");
    }
}
