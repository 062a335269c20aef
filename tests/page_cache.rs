//! Plan and team pages are kept in memory by their plan's version: every change — a move, a
//! publication, a stored or deleted runner split, made over HTTP, by the CLI or in SQL while
//! the server runs — bumps the version, so a kept page is never shown after it, on both
//! backends.

use harvest::db::jobs::TeamJob;
use harvest::db::plans;
use harvest::jobs::{Jobs, Status};
use harvest::on_pool;
use reqwest::{Client, StatusCode};
use serde_json::Value;

use crate::db_test;
use crate::util::{TestDb, run_ok};
use crate::web::TestApp;

const DATE: &str = "2026-06-06";
/// The smallest team of the sample day (5 workers: its split takes well under a second).
const SMALL_TEAM: &str = "Piotr Ivanova";

/// The sample season imported and the draft of 2026-06-06 stored by `harvest plan`.
async fn season_with_a_draft(test: &TestDb) -> i64 {
    let season = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
    run_ok(test, &["import", season]);
    run_ok(test, &["plan", "--date", DATE]);
    on_pool!(&test.db, pool => sqlx::query_scalar("SELECT id FROM plans WHERE status = 'draft'")
        .fetch_one(pool).await.expect("the draft"))
}

async fn page(app: &TestApp, client: &Client, path: &str) -> String {
    let response = client.get(app.url(path)).send().await.expect("GET");
    assert_eq!(response.status(), StatusCode::OK, "{path}");
    response.text().await.expect("body")
}

async fn version(test: &TestDb, plan_id: i64) -> i64 {
    plans::version(&test.db, plan_id)
        .await
        .expect("read the version")
        .expect("a plan with its fields")
}

/// The position of [`SMALL_TEAM`] in plan `plan_id`.
async fn small_team_position(test: &TestDb, plan_id: i64) -> i32 {
    on_pool!(&test.db, pool => sqlx::query_scalar(
        "SELECT position FROM plan_teams WHERE plan_id = $1 AND team_leader = $2")
        .bind(plan_id).bind(SMALL_TEAM).fetch_one(pool).await.expect("the team"))
}

async fn sql(test: &TestDb, statement: &'static str, plan_id: i64) {
    on_pool!(&test.db, pool => {
        sqlx::query(statement).bind(plan_id).execute(pool).await.expect(statement);
    });
}

db_test! {
    async fn every_change_of_a_plan_or_of_its_parts_bumps_its_version(test: TestDb) {
        let plan_id = season_with_a_draft(&test).await;
        let stored = plans::load(&test.db, plan_id).await.expect("load").expect("the draft");
        let worker = stored.plan.teams[0].workers[0].worker_id.clone();
        let leader = stored.plan.teams[1].team_leader.clone();
        let created = version(&test, plan_id).await;

        run_ok(&test, &["plan", "--date", DATE, "--move", &format!("{worker}={leader}")]);
        let moved = version(&test, plan_id).await;
        run_ok(&test, &["simulate", "--plan-date", DATE, "--team", SMALL_TEAM, "--seeds", "1", "--store"]);
        let simulated = version(&test, plan_id).await;
        run_ok(&test, &["plan", "--date", DATE, "--publish"]);
        let published = version(&test, plan_id).await;
        sql(&test, "UPDATE plan_members SET role = 'picker' WHERE plan_id = $1", plan_id).await;
        let roles_changed = version(&test, plan_id).await;
        sql(&test, "DELETE FROM runner_splits WHERE plan_id = $1", plan_id).await;
        let split_deleted = version(&test, plan_id).await;
        let unchanged = version(&test, plan_id).await;

        assert!(moved > created, "a move: {created} -> {moved}");
        assert!(simulated > moved, "a stored split: {moved} -> {simulated}");
        assert!(published > simulated, "publishing: {simulated} -> {published}");
        assert!(roles_changed > published, "members' roles: {published} -> {roles_changed}");
        assert!(split_deleted > roles_changed, "a deleted split: {roles_changed} -> {split_deleted}");
        assert_eq!(unchanged, split_deleted, "reading bumped the version");
        assert_eq!(plans::version(&test.db, plan_id + 1000).await.expect("read"), None);
    }
}

db_test! {
    async fn a_plan_page_kept_in_memory_shows_each_move_and_the_publication_at_once(test: TestDb) {
        let plan_id = season_with_a_draft(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let path = format!("/plans/{plan_id}");
        let plan: Value = manager.get(app.url(&format!("/api/v1/plans/{plan_id}"))).send().await
            .expect("GET plan").json().await.expect("JSON");
        let worker = plan["teams"][0]["workers"][0]["worker_id"].as_str().expect("a worker").to_owned();
        let first = plan["teams"][0]["team_leader"].as_str().expect("a leader").to_owned();
        let second = plan["teams"][1]["team_leader"].as_str().expect("a leader").to_owned();

        let fresh = page(&app, &manager, &path).await;
        let again = page(&app, &manager, &path).await;
        // A change the server does not see coming: the CLI writes to the database directly.
        run_ok(&test, &["plan", "--date", DATE, "--move", &format!("{worker}={second}")]);
        let after_cli_move = page(&app, &manager, &path).await;
        let moved_back = manager.post(app.url(&format!("{path}/move")))
            .form(&[("worker", worker.as_str()), ("to", "0")]).send().await.expect("POST move");
        let after_web_move = page(&app, &manager, &path).await;
        let published = manager.post(app.url(&format!("{path}/publish"))).send().await.expect("POST publish");
        let after_publish = page(&app, &manager, &path).await;

        assert_eq!(fresh, again, "the same version shows the same page");
        assert!(fresh.contains("id=\"publish\"") && !fresh.contains("Last move"), "{fresh}");
        assert!(after_cli_move.contains(&format!("Last move: {worker} from {first} to {second}.")), "{after_cli_move}");
        assert_eq!(moved_back.status(), StatusCode::SEE_OTHER);
        assert!(after_web_move.contains(&format!("Last move: {worker} from {second} to {first}.")), "{after_web_move}");
        assert_eq!(published.status(), StatusCode::SEE_OTHER);
        assert!(after_publish.contains("This plan is published and read-only"), "{after_publish}");
        assert!(!after_publish.contains("id=\"publish\""), "{after_publish}");
    }
}

db_test! {
    async fn team_pages_kept_in_memory_show_a_split_stored_or_deleted_since(test: TestDb) {
        let plan_id = season_with_a_draft(&test).await;
        run_ok(&test, &["plan", "--date", DATE, "--publish"]);
        let position = small_team_position(&test, plan_id).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let team_path = format!("/plans/{plan_id}/teams/{position}");
        let leader_path = format!("/team/{DATE}");

        let not_simulated = page(&app, &manager, &team_path).await;
        let still_not = page(&app, &manager, &team_path).await;
        run_ok(&test, &["simulate", "--plan-date", DATE, "--team", SMALL_TEAM, "--seeds", "2", "--store"]);
        let simulated = page(&app, &manager, &team_path).await;
        let leaders = page(&app, &leader, &leader_path).await;
        let leaders_again = page(&app, &leader, &leader_path).await;
        sql(&test, "DELETE FROM runner_splits WHERE plan_id = $1", plan_id).await;
        let after_delete = page(&app, &manager, &team_path).await;

        assert!(not_simulated.contains("Not simulated yet."), "{not_simulated}");
        assert_eq!(not_simulated, still_not);
        assert!(simulated.contains("Recommended:") && simulated.contains("2 seeds from 1"), "{simulated}");
        assert!(leaders.contains("id=\"finish-time\""), "{leaders}");
        assert_eq!(leaders, leaders_again);
        assert!(after_delete.contains("Not simulated yet."), "a deleted split is still shown: {after_delete}");
    }
}

/// Starts `key` on `jobs` as a job that runs until `go` is sent, then ends as `outcome`, and
/// waits until it shows as running.
async fn hold_job(
    jobs: &Jobs,
    key: &str,
    outcome: Result<(), String>,
) -> tokio::sync::oneshot::Sender<()> {
    let (go, wait) = tokio::sync::oneshot::channel::<()>();
    assert!(
        jobs.start(key, |_| async move {
            wait.await.ok();
            outcome
        })
        .await
        .expect("claim")
    );
    while !matches!(
        jobs.status(key).await.expect("status"),
        Some(Status::Running { .. })
    ) {
        tokio::time::sleep(std::time::Duration::from_millis(20)).await;
    }
    go
}

db_test! {
    async fn kept_pages_show_at_once_a_job_another_server_started_and_how_it_ended(test: TestDb) {
        let plan_id = season_with_a_draft(&test).await;
        run_ok(&test, &["simulate", "--plan-date", DATE, "--team", SMALL_TEAM, "--seeds", "1", "--store"]);
        run_ok(&test, &["plan", "--date", DATE, "--publish"]);
        let position = small_team_position(&test, plan_id).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let plan_path = format!("/plans/{plan_id}");
        let team_path = format!("/plans/{plan_id}/teams/{position}");
        let leader_path = format!("/team/{DATE}");
        let looks = || async {
            [
                page(&app, &manager, &plan_path).await,
                page(&app, &manager, &team_path).await,
                page(&app, &leader, &leader_path).await,
            ]
        };
        // Each page is looked at twice, so that the second look is served from memory.
        let first = looks().await;
        let kept = looks().await;
        // Another server on the same database: its jobs are only in the `jobs` table.
        let elsewhere = Jobs::new(test.db.clone(), 1);
        let split = TeamJob::RunnerSplit.key(plan_id, position);
        let go = hold_job(&elsewhere, &split, Err("stopped by the test".into())).await;
        let [plan_running, team_running, leader_running] = looks().await;
        go.send(()).expect("the job waits");
        elsewhere.wait_idle().await;
        let [plan_failed, team_failed, leader_failed] = looks().await;
        let go = hold_job(&elsewhere, &split, Ok(())).await;
        go.send(()).expect("the job waits");
        elsewhere.wait_idle().await;
        let finished = looks().await;
        let comparison = TeamJob::Transport.key(plan_id, position);
        let go = hold_job(&elsewhere, &comparison, Ok(())).await;
        let [_, team_comparing, leader_comparing] = looks().await;
        go.send(()).expect("the job waits");
        elsewhere.wait_idle().await;
        let compared = looks().await;

        assert_eq!(first, kept);
        assert!(!kept[0].contains("Runner split: running."), "{}", kept[0]);
        assert!(plan_running.contains("Runner split: running."), "{plan_running}");
        for running in [&team_running, &leader_running] {
            assert!(running.contains("id=\"split-progress\""), "{running}");
        }
        assert!(plan_failed.contains("Runner split failed: stopped by the test"), "{plan_failed}");
        for failed in [&team_failed, &leader_failed] {
            assert!(failed.contains("could not be simulated: stopped by the test"), "{failed}");
        }
        assert_eq!(finished, first, "a job finished again shows the page as it was");
        // The leader's page follows the comparison too: it changes their transport.
        assert!(team_comparing.contains("id=\"transport-progress\""), "{team_comparing}");
        for page in [&team_comparing, &leader_comparing] {
            assert!(page.contains("id=\"transport-progress\" data-jobs="), "{page}");
        }
        assert!(!first[2].contains("data-jobs="), "{}", first[2]);
        assert_eq!(compared, first);
    }
}
