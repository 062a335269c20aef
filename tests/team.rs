//! The team pages over real HTTP: the runner split computed in the background (progress, then
//! the chart and the field plan), a split gone stale after a move, the team leader's page,
//! the printable plan, the CSV/XLSX exports and `harvest export`, on both backends.

use std::io::Cursor;
use std::time::Duration;

use calamine::{Data, Reader, Xlsx};
use harvest::db::plans;
use harvest::db::users::Role;
use harvest::on_pool;
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::util::{TestDb, harvest, sample_season_with_a_draft};
use crate::web::TestApp;

pub(crate) const DATE: &str = "2026-06-06";

/// Publishes the plan as the manager's button does.
async fn publish(test: &TestDb, plan_id: i64) {
    let publication = plans::publish(&test.db, plan_id, "test")
        .await
        .expect("publish");
    assert!(publication.is_some(), "no plan #{plan_id} to publish");
}

/// The position of `leader`'s team in the plan.
pub(crate) async fn position_of(test: &TestDb, plan_id: i64, leader: &str) -> i32 {
    on_pool!(&test.db, pool => sqlx::query_scalar(
        "SELECT position FROM plan_teams WHERE plan_id = $1 AND team_leader = $2")
        .bind(plan_id).bind(leader).fetch_one(pool).await.expect("the team"))
}

/// The smallest team of the sample day (5 workers: a split takes well under a second).
pub(crate) const SMALL_TEAM: &str = "Piotr Ivanova";
/// The largest team (27 workers).
const LARGE_TEAM: &str = "Ivana Toth";

/// The draft of the sample day with the positions of its smallest and largest teams.
pub(crate) struct Day {
    pub(crate) plan_id: i64,
    pub(crate) small: i32,
    pub(crate) large: i32,
}

pub(crate) async fn arrange(test: &TestDb) -> Day {
    let plan_id = sample_season_with_a_draft(test, DATE).await;
    Day {
        plan_id,
        small: position_of(test, plan_id, SMALL_TEAM).await,
        large: position_of(test, plan_id, LARGE_TEAM).await,
    }
}

/// The team's JSON (`GET /api/v1/plans/ID/teams/POSITION`): its members, split and job.
pub(crate) async fn team_json(
    app: &TestApp,
    token: &str,
    plan_id: i64,
    position: i32,
) -> serde_json::Value {
    Client::new()
        .get(app.url(&format!("/api/v1/plans/{plan_id}/teams/{position}")))
        .bearer_auth(token)
        .send()
        .await
        .expect("GET team JSON")
        .json()
        .await
        .expect("JSON")
}

/// Polls the team's JSON until its job is no longer queued or running; returns the JSON.
pub(crate) async fn wait_for_split(
    app: &TestApp,
    token: &str,
    plan_id: i64,
    position: i32,
) -> serde_json::Value {
    for _ in 0..1200 {
        let json = team_json(app, token, plan_id, position).await;
        match json["job"]["state"].as_str() {
            Some("queued" | "running") => tokio::time::sleep(Duration::from_millis(100)).await,
            _ => return json,
        }
    }
    panic!("the split of team {position} did not finish in 2 minutes");
}

db_test! {
    async fn a_split_runs_in_the_background_showing_progress_then_the_chart_and_the_field_plan(test: TestDb) {
        let Day { plan_id, small, large } = arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        let page_url = app.url(&format!("/plans/{plan_id}/teams/{small}"));

        let before = manager.get(&page_url).send().await.expect("GET").text().await.expect("body");
        assert!(before.contains("id=\"simulate-runners\""), "{before}");
        assert!(before.contains("Not simulated yet"), "{before}");
        // Jobs run one at a time: the small team's split waits behind the large team's.
        for position in [large, small] {
            let started = manager.post(app.url(&format!("/plans/{plan_id}/teams/{position}/split")))
                .send().await.expect("POST split");
            assert_eq!(started.status(), StatusCode::SEE_OTHER);
        }
        let waiting = manager.get(&page_url).send().await.expect("GET").text().await.expect("body");
        let json = wait_for_split(&app, &token, plan_id, small).await;

        assert!(waiting.contains("id=\"split-progress\""), "{waiting}");
        assert!(waiting.contains("id=\"split-progress\" data-jobs="), "{waiting}");
        assert!(!waiting.contains("http-equiv=\"refresh\""), "the page reloads itself: {waiting}");
        assert!(!waiting.contains("id=\"simulate-runners\""), "no second start while running: {waiting}");
        assert_eq!(json["job"]["state"], "finished", "{json}");
        let split = &json["split"];
        assert_eq!(split["stale"], false);
        assert_eq!(split["seed_count"], 5);
        let runners = split["runners"].as_i64().expect("runners");
        assert!((1..5).contains(&runners), "{split}");
        assert_eq!(split["report"]["recommendation"]["runners"], runners);
        assert_eq!(split["field_plan"]["runners"].as_array().expect("runners").len() as i64, runners);
        let page = manager.get(&page_url).send().await.expect("GET").text().await.expect("body");
        assert!(!page.contains("id=\"split-progress\""), "{page}");
        assert!(page.contains("id=\"sweep-chart\""), "{page}");
        assert!(page.contains("<svg"), "{page}");
        assert!(page.contains("id=\"team-plan\""), "{page}");
        // The finish as a clock time: the stored seconds after the start, from the default 6:00.
        let finish_s = split["field_plan"]["finish_s"].as_f64().expect("finish_s");
        let clock = harvest::format::hours(6.0 * 3600.0 + finish_s);
        assert!(page.contains(&format!("id=\"finish-time\">{clock}</strong>")), "{clock}: {page}");
        assert_eq!(page.matches("<li class=\"picker\">").count() as i64, 5 - runners, "{page}");
        assert_eq!(page.matches("<li class=\"runner\">").count() as i64, runners, "{page}");
        assert!(page.contains(&format!("<strong>{runners} runners and {} pickers</strong>", 5 - runners)), "{page}");
        // The draft now says who runs, so that publishing carries it.
        let marked: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM plan_members WHERE plan_id = $1 AND team_position = $2 AND role = 'runner'")
            .bind(plan_id).bind(small).fetch_one(pool).await.expect("count"));
        assert_eq!(marked, runners);
    }
}

db_test! {
    async fn a_split_is_shown_as_stale_with_a_button_to_rerun_after_a_member_moves(test: TestDb) {
        let Day { plan_id, small, large } = arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        let started = manager.post(app.url(&format!("/plans/{plan_id}/teams/{small}/split"))).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        assert_eq!(wait_for_split(&app, &token, plan_id, small).await["split"]["stale"], false);

        on_pool!(&test.db, pool => { sqlx::query(
            "UPDATE plan_members SET team_position = $3 WHERE plan_id = $1 AND worker_id =
               (SELECT MIN(worker_id) FROM plan_members WHERE plan_id = $1 AND team_position = $2)")
            .bind(plan_id).bind(large).bind(small).execute(pool).await.expect("move a worker"); });
        let json: serde_json::Value = Client::new()
            .get(app.url(&format!("/api/v1/plans/{plan_id}/teams/{small}")))
            .bearer_auth(&token).send().await.expect("GET").json().await.expect("JSON");
        let page = manager.get(app.url(&format!("/plans/{plan_id}/teams/{small}"))).send().await
            .expect("GET").text().await.expect("body");

        assert_eq!(json["split"]["stale"], true, "{json}");
        assert_eq!(json["members"].as_array().expect("members").len(), 6);
        assert!(page.contains("out of date"), "{page}");
        assert!(page.contains("id=\"simulate-runners\""), "{page}");
        assert!(page.contains("Simulate runner split again"), "{page}");
        let plan = plan_page(&app, &manager, plan_id).await;
        assert!(split_line(&plan, small).starts_with("Runner split out of date since a move (it was "), "{plan}");
        assert!(plan.contains(&format!("action=\"/plans/{plan_id}/teams/{small}/split\"")), "no re-run button: {plan}");
        assert!(!plan.contains("class=\"role-runner\""), "runners of a stale split are marked");
    }
}

db_test! {
    async fn a_team_leader_sees_only_their_own_published_team_and_gets_403_on_others_and_drafts(test: TestDb) {
        let Day { plan_id, small: own, large: other } = arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let leader = app.team_leader(SMALL_TEAM).await;

        let draft_home = leader.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");
        let draft_page = leader.get(app.url(&format!("/plans/{plan_id}/teams/{own}"))).send().await.expect("GET");
        assert!(draft_home.contains("No plan has been published for your team"), "{draft_home}");
        assert_eq!(draft_page.status(), StatusCode::FORBIDDEN);

        publish(&test, plan_id).await;
        let mut page = String::new();
        // The first look starts the field plan's preparation; the page says so and follows it.
        for _ in 0..1200 {
            page = leader.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");
            if page.contains("id=\"finish-time\"") {
                break;
            }
            assert!(page.contains("<strong>Preparing your team&#39;s field plan</strong>"), "{page}");
            tokio::time::sleep(Duration::from_millis(100)).await;
        }
        let by_date = leader.get(app.url(&format!("/team/{DATE}"))).send().await.expect("GET").text().await.expect("body");
        let other_day = leader.get(app.url("/team/2026-06-07")).send().await.expect("GET").text().await.expect("body");
        let others = leader.get(app.url(&format!("/plans/{plan_id}/teams/{other}"))).send().await.expect("GET");
        let own_page = leader.get(app.url(&format!("/plans/{plan_id}/teams/{own}"))).send().await.expect("GET");

        assert!(page.contains(&format!("Team of {SMALL_TEAM}")), "{page}");
        assert!(page.contains("id=\"team-plan\""), "{page}");
        assert!(page.contains("<li class=\"picker\">"), "{page}");
        assert!(page.contains("<li class=\"runner\">"), "{page}");
        assert!(!page.contains(LARGE_TEAM), "another team shows: {page}");
        assert!(!page.contains("id=\"simulate-runners\""), "a team leader may not start simulations: {page}");
        assert!(by_date.contains("id=\"finish-time\""), "{by_date}");
        assert!(other_day.contains("No plan for your team has been published for Sunday 7 June 2026"), "{other_day}");
        assert_eq!(others.status(), StatusCode::FORBIDDEN);
        assert_eq!(own_page.status(), StatusCode::OK);
        let start = leader.post(app.url(&format!("/plans/{plan_id}/teams/{own}/split"))).send().await.expect("POST");
        assert_eq!(start.status(), StatusCode::FORBIDDEN);
    }
}

db_test! {
    async fn a_manager_on_the_team_page_chooses_among_the_published_teams(test: TestDb) {
        let plan_id = sample_season_with_a_draft(&test, DATE).await;
        let own = position_of(&test, plan_id, SMALL_TEAM).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let none = manager.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");
        publish(&test, plan_id).await;

        let chooser = manager.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");

        assert!(none.contains("No plan has been published yet."), "{none}");
        assert!(chooser.contains(&format!("href=\"/plans/{plan_id}/teams/{own}\"")), "{chooser}");
        assert!(chooser.contains(&format!("{DATE} · {SMALL_TEAM}")), "{chooser}");
    }
}

fn cell(row: &[Data], col: usize) -> String {
    row[col].to_string()
}

db_test! {
    async fn the_plan_exports_one_row_per_member_as_csv_and_xlsx_and_prints_every_team(test: TestDb) {
        let plan_id = sample_season_with_a_draft(&test, DATE).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let members = app.count("SELECT COUNT(*) FROM plan_members").await as usize;
        let teams = app.count("SELECT COUNT(*) FROM plan_teams").await as usize;
        let piotr: Vec<(String, String)> = on_pool!(&test.db, pool => sqlx::query_as(
            "SELECT m.worker_id, w.name FROM plan_members m JOIN plan_teams t
               ON t.plan_id = m.plan_id AND t.position = m.team_position
             JOIN workers w ON w.id = m.worker_id
             WHERE t.team_leader = $1 ORDER BY m.worker_id")
            .bind(SMALL_TEAM).fetch_all(pool).await.expect("members"));

        let csv = manager.get(app.url(&format!("/plans/{plan_id}/export.csv"))).send().await.expect("GET csv");
        let xlsx = manager.get(app.url(&format!("/plans/{plan_id}/export.xlsx"))).send().await.expect("GET xlsx");
        let print = manager.get(app.url(&format!("/plans/{plan_id}/print"))).send().await.expect("GET print");
        let missing = manager.get(app.url("/plans/999/export.csv")).send().await.expect("GET");

        assert_eq!(csv.status(), StatusCode::OK);
        assert!(csv.headers()["content-disposition"].to_str().unwrap().contains("plan-2026-06-06.csv"));
        let csv = csv.text().await.expect("body");
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines[0], "date,team_leader,fields,worker_id,worker_name,role,level,speed_g_per_s");
        assert_eq!(lines.len(), members + 1);
        for (worker, name) in &piotr {
            let prefix = format!("{DATE},{SMALL_TEAM},F13,{worker},{name},picker,");
            assert!(lines.iter().any(|line| line.starts_with(&prefix)), "{prefix} in {csv}");
        }
        assert_eq!(xlsx.status(), StatusCode::OK);
        let bytes = xlsx.bytes().await.expect("body").to_vec();
        let mut workbook = Xlsx::new(Cursor::new(bytes)).expect("an XLSX workbook");
        let range = workbook.worksheet_range("plan").expect("the plan sheet");
        let rows: Vec<&[Data]> = range.rows().collect();
        assert_eq!(rows.len(), members + 1);
        assert_eq!((cell(rows[0], 3), cell(rows[0], 4)), ("worker_id".to_owned(), "worker_name".to_owned()));
        assert_eq!(rows.iter().filter(|row| cell(row, 1) == SMALL_TEAM).count(), piotr.len());
        assert!(matches!(rows[1][7], Data::Float(speed) if speed > 0.0), "{:?}", rows[1]);
        for column in [3, 4] {
            assert_eq!(csv.lines().nth(1).map(|l| l.split(',').nth(column).unwrap().to_owned()), Some(cell(rows[1], column)));
        }
        assert_eq!(print.status(), StatusCode::OK);
        let print = print.text().await.expect("body");
        assert_eq!(print.matches("<div class=\"print-team\" lang=\"en\">").count(), teams, "each sheet in its leader's language: none set, English");
        assert!(print.contains("id=\"team-plan-0\""), "{print}");
        assert_eq!(missing.status(), StatusCode::NOT_FOUND);
    }
}

db_test! {
    async fn harvest_export_writes_the_published_plan_of_a_date_and_refuses_an_unpublished_one(test: TestDb) {
        let plan_id = sample_season_with_a_draft(&test, DATE).await;
        let members = on_pool!(&test.db, pool => sqlx::query_scalar::<_, i64>("SELECT COUNT(*) FROM plan_members")
            .fetch_one(pool).await.expect("count")) as usize;
        let draft = harvest(&test.url, &["export", "--date", DATE]);
        publish(&test, plan_id).await;
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = dir.path().join("plan.xlsx");

        let csv = harvest(&test.url, &["export", "--date", DATE]);
        let xlsx = harvest(&test.url, &["export", "--date", DATE, "--format", "xlsx", "--out", file.to_str().unwrap()]);
        let no_file = harvest(&test.url, &["export", "--date", DATE, "--format", "xlsx"]);
        let help = harvest(&test.url, &["export", "--help"]);

        assert_eq!(draft.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&draft.stderr).contains("no plan for 2026-06-06 has been published"));
        assert_eq!(csv.status.code(), Some(0), "{}", String::from_utf8_lossy(&csv.stderr));
        let text = String::from_utf8(csv.stdout).expect("UTF-8");
        assert_eq!(text.lines().count(), members + 1);
        assert!(text.starts_with("date,team_leader,fields,worker_id,worker_name,role,level,speed_g_per_s\n"));
        assert_eq!(xlsx.status.code(), Some(0), "{}", String::from_utf8_lossy(&xlsx.stderr));
        let mut workbook: Xlsx<_> = calamine::open_workbook(&file).expect("the XLSX file");
        assert_eq!(workbook.worksheet_range("plan").expect("sheet").rows().count(), members + 1);
        assert_eq!(no_file.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&no_file.stderr).contains("--out"));
        assert!(String::from_utf8_lossy(&help.stdout).contains("--format"));
    }
}

db_test! {
    async fn harvest_simulate_store_keeps_a_planned_teams_split_as_the_web_does(test: TestDb) {
        let Day { plan_id, small, .. } = arrange(&test).await;

        let stored = harvest(&test.url, &[
            "simulate", "--plan-date", DATE, "--team", SMALL_TEAM, "--seeds", "2", "--store",
        ]);
        let refused = harvest(&test.url, &["simulate", "--scenario", "small-field", "--store"]);

        assert_eq!(stored.status.code(), Some(0), "{}", String::from_utf8_lossy(&stored.stderr));
        assert!(String::from_utf8_lossy(&stored.stdout).contains(&format!("Stored with plan #{plan_id} (team {small})")));
        let (runners, seeds): (i32, i32) = on_pool!(&test.db, pool => sqlx::query_as(
            "SELECT runners, seed_count FROM runner_splits WHERE plan_id = $1 AND team_position = $2")
            .bind(plan_id).bind(small).fetch_one(pool).await.expect("the stored split"));
        assert_eq!(seeds, 2);
        let marked: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM plan_members WHERE plan_id = $1 AND team_position = $2 AND role = 'runner'")
            .bind(plan_id).bind(small).fetch_one(pool).await.expect("count"));
        assert_eq!(marked, i64::from(runners));
        let shown = harvest(&test.url, &["plan", "--show", &plan_id.to_string()]);
        let shown = String::from_utf8_lossy(&shown.stdout);
        assert!(shown.contains(&format!("Recommended {runners} runner")), "{shown}");
        assert!(shown.contains("Runner split: not run yet (harvest simulate --plan-date 2026-06-06 --team"), "{shown}");
        assert_eq!(refused.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&refused.stderr).contains("--store keeps a planned team's split"));
    }
}

/// The plan page as the manager sees it.
async fn plan_page(app: &TestApp, manager: &Client, plan_id: i64) -> String {
    let response = manager
        .get(app.url(&format!("/plans/{plan_id}")))
        .send()
        .await
        .expect("GET plan");
    assert_eq!(response.status(), StatusCode::OK);
    response.text().await.expect("body")
}

/// The one line the plan page shows of a team's runner split.
fn split_line(page: &str, position: i32) -> String {
    let start = format!("id=\"split-{position}\">");
    page.split(&start)
        .nth(1)
        .and_then(|rest| rest.split(" <a ").next())
        .unwrap_or_else(|| panic!("no split line of team {position} in {page}"))
        .to_owned()
}

/// The plan page's box following its teams' split jobs.
const FOLLOWING: &str = "id=\"splits-progress\" data-jobs=";

db_test! {
    async fn simulating_every_team_at_once_queues_one_job_per_team_and_stores_each_split(test: TestDb) {
        let Day { plan_id, .. } = arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        let teams = app.count("SELECT COUNT(*) FROM plan_teams").await as i32;
        let before = plan_page(&app, &manager, plan_id).await;

        let started = manager.post(app.url(&format!("/plans/{plan_id}/runners"))).send().await.expect("POST");
        let running = plan_page(&app, &manager, plan_id).await;
        let unknown = manager.post(app.url("/plans/999/runners")).send().await.expect("POST");

        assert!(before.contains("id=\"simulate-runners\""), "{before}");
        assert!(before.contains(&format!("action=\"/plans/{plan_id}/runners\"")), "{before}");
        assert!(!before.contains(FOLLOWING), "the page follows jobs with none running");
        for position in 0..teams {
            assert_eq!(split_line(&before, position), "Runner split: not run yet.");
        }
        assert!(!before.contains("class=\"role-runner\""), "runners marked before any split");
        for link in ["print", "export.csv", "export.xlsx"] {
            assert!(before.contains(&format!("href=\"/plans/{plan_id}/{link}\"")), "{link} missing");
        }
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        assert_eq!(started.headers()["location"], format!("/plans/{plan_id}").as_str());
        assert_eq!(unknown.status(), StatusCode::NOT_FOUND);
        // Jobs run one at a time and the large team takes seconds: the rest are still queued.
        assert!(running.contains(FOLLOWING), "{running}");
        assert!(!running.contains("id=\"simulate-runners\""), "a second start offered while running");
        assert!(running.contains("Runner split: queued."), "{running}");
        for position in 0..teams {
            let json: serde_json::Value = Client::new()
                .get(app.url(&format!("/api/v1/plans/{plan_id}/teams/{position}")))
                .bearer_auth(&token).send().await.expect("GET").json().await.expect("JSON");
            assert!(json["job"]["state"].is_string(), "team {position} has no job: {json}");
        }
        let mut runners = 0;
        let mut splits = Vec::new();
        for position in 0..teams {
            let json = wait_for_split(&app, &token, plan_id, position).await;
            assert_eq!(json["job"]["state"], "finished");
            runners += json["split"]["runners"].as_i64().expect("runners");
            splits.push(json);
        }
        assert_eq!(app.count("SELECT COUNT(*) FROM runner_splits").await, i64::from(teams));
        let done = plan_page(&app, &manager, plan_id).await;
        assert!(!done.contains(FOLLOWING), "the page still follows jobs when every job has finished");
        assert!(done.contains("id=\"simulate-runners\""));
        for (position, json) in (0..teams).zip(&splits) {
            let split = &json["split"];
            let team_runners = split["runners"].as_i64().expect("runners");
            let size = json["members"].as_array().expect("members").len() as i64;
            let finish = harvest::format::hours(split["field_plan"]["finish_s"].as_f64().expect("finish"));
            let advice = harvest::team::split::edge_advice(team_runners as i32, size as usize)
                .map(|a| format!(" {a}"))
                .unwrap_or_default();
            let noun = if team_runners == 1 { "runner" } else { "runners" };
            let expected = format!(
                "Recommended {team_runners} {noun} : {} pickers ({:.0} %), expected finish {finish}.{advice}",
                size - team_runners,
                split["runner_share"].as_f64().expect("share") * 100.0
            );
            assert_eq!(split_line(&done, position), expected);
            for runner in split["field_plan"]["runners"].as_array().expect("runners") {
                let id = runner["worker_id"].as_str().expect("id");
                // The name first, the id small beside it (issue 12), then the mark.
                assert!(done.contains(&format!("<small class=\"worker-id\">{id}</small> <span class=\"role-runner\">runner</span>")), "{id} not marked");
            }
        }
        assert_eq!(done.matches("class=\"role-runner\"").count() as i64, runners);
        // The second view answers from the kept field plan facts: the same page.
        assert_eq!(plan_page(&app, &manager, plan_id).await, done);
    }
}

db_test! {
    async fn a_split_computed_after_publishing_reaches_the_export(test: TestDb) {
        let Day { plan_id, .. } = arrange(&test).await;
        publish(&test, plan_id).await;

        let stored = harvest(&test.url, &[
            "simulate", "--plan-date", DATE, "--team", SMALL_TEAM, "--seeds", "2", "--store",
        ]);
        let csv = harvest(&test.url, &["export", "--date", DATE]);

        assert_eq!(stored.status.code(), Some(0), "{}", String::from_utf8_lossy(&stored.stderr));
        let text = String::from_utf8(csv.stdout).expect("UTF-8");
        let runners = text.lines().filter(|line| line.contains(SMALL_TEAM) && line.contains(",runner,")).count();
        let split: i32 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT runners FROM runner_splits WHERE plan_id = $1").bind(plan_id).fetch_one(pool).await.expect("split"));
        assert!(runners > 0, "{text}");
        assert_eq!(runners as i32, split, "{text}");
    }
}

db_test! {
    async fn the_job_route_shows_a_split_to_its_team_leader_and_a_manager_and_to_nobody_else(test: TestDb) {
        let Day { plan_id, small, large } = arrange(&test).await;
        publish(&test, plan_id).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let own = format!("/api/v1/jobs?key=runners/{plan_id}/{small}");
        let json = |client: &Client, url: String| {
            let request = client.get(url).send();
            async move {
                let answer = request.await.expect("GET");
                let status = answer.status();
                (status, answer.json::<serde_json::Value>().await.unwrap_or_default())
            }
        };

        let (status, never) = json(&manager, app.url(&own)).await;
        manager.post(app.url(&format!("/plans/{plan_id}/teams/{small}/split"))).send().await.expect("POST");
        wait_for_split(&app, &token, plan_id, small).await;
        let (_, finished) = json(&manager, app.url(&own)).await;
        let (leader_status, leader_sees) = json(&leader, app.url(&own)).await;
        let other_team = json(&leader, app.url(&format!("/api/v1/jobs?key=runners/{plan_id}/{large}"))).await.0;
        let review = json(&leader, app.url("/api/v1/jobs?key=review/x")).await.0;
        let nobody = json(&Client::new(), app.url(&own)).await.0;
        let none = json(&manager, app.url("/api/v1/jobs")).await.0;
        let unknown = json(&manager, app.url("/api/v1/jobs?job=1")).await.0;
        let many: String = (0..65).map(|i| format!("key=k{i}&")).collect();
        let too_many = json(&manager, app.url(&format!("/api/v1/jobs?{many}"))).await.0;
        let too_long = json(&manager, app.url(&format!("/api/v1/jobs?key={}", "k".repeat(1025)))).await.0;

        assert_eq!(status, StatusCode::OK);
        // Never claimed: only its key, and nothing active.
        assert_eq!(never["jobs"], serde_json::json!([{ "key": format!("runners/{plan_id}/{small}") }]), "{never}");
        assert_eq!(never["active"], false, "{never}");
        assert_eq!(finished["jobs"][0]["state"], "finished", "{finished}");
        assert_eq!(finished["percent"], 100, "{finished}");
        assert_eq!(finished["text"], "finished", "{finished}");
        assert_eq!((leader_status, &leader_sees), (StatusCode::OK, &finished), "the leader follows their own team");
        assert_eq!(other_team, StatusCode::FORBIDDEN, "another team's job");
        assert_eq!(review, StatusCode::FORBIDDEN, "a manager's job");
        assert_eq!(nobody, StatusCode::UNAUTHORIZED);
        for refused in [none, unknown, too_many, too_long] {
            assert_eq!(refused, StatusCode::BAD_REQUEST);
        }
    }
}
