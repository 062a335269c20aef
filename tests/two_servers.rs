//! Two servers on one PostgreSQL database behave as one: a runner split started on one runs
//! once, and the other shows it running, will not start it again, then shows its result.

use harvest::db::Db;
use harvest::db::users::Role;
use harvest::on_pool;
use reqwest::StatusCode;

use crate::postgres_test;
use crate::team::{Day, arrange, team_json, wait_for_split};
use crate::util::servers::two_servers;
use crate::web::TestApp;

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
        lock.commit().await.expect("release the lock");
        let done = wait_for_split(&other, &token, plan_id, small).await;
        assert_eq!(done["job"]["state"], "finished", "{done}");
        assert!(done["split"]["runners"].as_i64().is_some(), "{done}");
        assert_eq!(claim(&one, &key).await.1, 1, "one run in all");
    }
}
