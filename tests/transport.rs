//! A planned team's transport comparison on its page over real HTTP, on both backends: the
//! manager's "Compare transport" runs in the background and stores the table and chart, which
//! a restarted server still shows; a member's move makes it out of date; the team leader's
//! page shows the transport in use and follows it (robots: everyone picks; runners: the
//! split's runners run), and only a manager may choose it.

use std::time::Duration;

use harvest::db::users::Role;
use harvest::on_pool;
use harvest::team::transport::{Comparison, Transport, TransportRow};
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::team::{DATE, Day, SMALL_TEAM, arrange, team_json, wait_for_split};
use crate::util::harvest;
use crate::web::TestApp;

/// Reloads the team page until no comparison is running; returns it.
async fn wait_for_comparison(app: &TestApp, client: &Client, url: &str) -> String {
    for _ in 0..1200 {
        let page = client
            .get(app.url(url))
            .send()
            .await
            .expect("GET")
            .text()
            .await
            .expect("body");
        if !page.contains("id=\"transport-progress\"") {
            return page;
        }
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    panic!("the comparison of {url} did not finish in 4 minutes");
}

/// The text of the `<tbody>` of the transport table: one `<tr>` per option.
fn table_rows(page: &str) -> Vec<&str> {
    let start = page.find("id=\"transport-table\"").expect("the table");
    let body = &page[start..];
    let body = &body[body.find("<tbody>").expect("tbody")..body.find("</tbody>").expect("end")];
    body.split("<tr").skip(1).collect()
}

db_test! {
    async fn compare_transport_stores_a_table_a_restart_still_shows_and_a_move_puts_out_of_date(test: TestDb) {
        let Day { plan_id, small, large } = arrange(&test).await;
        let url = format!("/plans/{plan_id}/teams/{small}");
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let before = manager.get(app.url(&url)).send().await.expect("GET").text().await.expect("body");
        assert!(before.contains("id=\"compare-transport\""), "{before}");
        assert!(before.contains("Not compared yet"), "{before}");

        let started = manager.post(app.url(&format!("{url}/transport"))).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        let page = wait_for_comparison(&app, &manager, &url).await;

        let rows = table_rows(&page);
        // Self-transport, the best of 1–3 runners (no split was stored), 2 and 4 robots (the
        // team has 5, so 6 and 8 are left out).
        assert_eq!(rows.len(), 4, "{page}");
        assert!(rows[0].contains("self-transport"), "{}", rows[0]);
        assert!(rows[1].contains(" runner"), "{}", rows[1]);
        assert!(rows[2].contains("2 robots") && rows[3].contains("4 robots"), "{page}");
        assert_eq!(rows.iter().filter(|r| r.starts_with(" class=\"best\"")).count(), 1);
        assert!(page.contains("id=\"transport-chart\" class=\"chart\"><svg"), "{page}");
        assert!(!page.contains("id=\"transport-stale\""), "{page}");
        let stored: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM transport_comparisons WHERE plan_id = $1 AND team_position = $2")
            .bind(plan_id).bind(small).fetch_one(pool).await.expect("count"));
        assert_eq!(stored, 1);

        // A new server (no jobs or pages in memory) reads the stored comparison; the signed-in
        // session is in the database too.
        let restarted = TestApp::spawn(&test).await;
        let again = manager.get(restarted.url(&url)).send().await.expect("GET").text().await.expect("body");
        assert_eq!(table_rows(&again), rows);
        assert!(again.contains("Compare transport again"), "{again}");

        on_pool!(&test.db, pool => { sqlx::query(
            "UPDATE plan_members SET team_position = $3 WHERE plan_id = $1 AND worker_id =
               (SELECT MIN(worker_id) FROM plan_members WHERE plan_id = $1 AND team_position = $2)")
            .bind(plan_id).bind(large).bind(small).execute(pool).await.expect("move a worker"); });
        let moved = manager.get(restarted.url(&url)).send().await.expect("GET").text().await.expect("body");
        assert!(moved.contains("id=\"transport-stale\""), "{moved}");
        assert!(moved.contains("out of date"), "{moved}");
    }
}

db_test! {
    async fn the_team_leader_sees_the_transport_in_use_or_the_runner_split_when_none_was_run(test: TestDb) {
        let Day { plan_id, small, .. } = arrange(&test).await;
        harvest::db::plans::publish(&test.db, plan_id, "test").await.expect("publish");
        let app = TestApp::spawn(&test).await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let url = format!("/plans/{plan_id}/teams/{small}");

        let before = leader.get(app.url(&url)).send().await.expect("GET").text().await.expect("body");
        let refused = leader.post(app.url(&format!("{url}/transport"))).send().await.expect("POST");
        let manager = app.manager().await;
        manager.post(app.url(&format!("{url}/transport"))).send().await.expect("POST");
        let managers = wait_for_comparison(&app, &manager, &url).await;
        let after = leader.get(app.url(&url)).send().await.expect("GET").text().await.expect("body");

        // No comparison: the runner split is the plan, never "self-transport".
        assert!(before.contains("id=\"transport-chosen\">Tray transport: <strong>"), "{before}");
        assert!(!before.contains("self-transport</strong>"), "{before}");
        assert_eq!(refused.status(), StatusCode::FORBIDDEN);
        assert!(!after.contains("id=\"transport-table\""), "{after}");
        let best = managers.split("id=\"transport-best\">").nth(1)
            .and_then(|s| s.split("</strong>").next()).expect("the manager's best");
        assert!(after.contains(&format!("Tray transport: <strong>{best}</strong>\n    (the fastest in the transport comparison).")), "{best}: {after}");
    }
}

db_test! {
    async fn harvest_robots_compares_a_planned_team_on_its_largest_field(test: TestDb) {
        arrange(&test).await;

        // Two runs per row: the test checks the rows and the crew, not the figures.
        let output = harvest(&test.url, &[
            "robots", "--plan-date", DATE, "--team", SMALL_TEAM, "--policy", "manual,srpt",
            "--robots", "2", "--runners", "1", "--fr", "0.8", "--runs", "2", "--json",
        ]);

        assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        let doc: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
        let rows = doc["results"].as_array().expect("results");
        assert_eq!(rows.len(), 3, "{doc}");
        for row in rows {
            let carriers = (row["robots"].as_u64().unwrap(), row["runners"].as_u64().unwrap());
            assert_eq!(row["pickers"].as_u64().unwrap() + carriers.1, 5, "{row}");
            assert!(row["trays"].as_f64().unwrap() > 0.0, "{row}");
        }
        let unknown = harvest(&test.url, &["robots", "--plan-date", DATE, "--team", "Nobody"]);
        assert_eq!(unknown.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&unknown.stderr).contains("has a team led by \"Nobody\""));
    }
}

/// A comparison of `members` with its rows' block times, as the job would store it (the
/// figures are made up: the test is about what the pages do with the choice).
fn comparison(members: Vec<String>, rows: &[(Transport, f64)]) -> Comparison {
    let team = members.len();
    Comparison {
        field_id: "F01".into(),
        members,
        rows: rows
            .iter()
            .map(|&(transport, block_time_s)| TransportRow {
                transport,
                pickers: match transport {
                    Transport::Runners(k) => team - k,
                    _ => team,
                },
                trays_per_hour: 3600.0 * 50.0 / block_time_s,
                trays_per_hour_ci95: [1.0, 2.0],
                block_time_s,
                block_time_ci95_s: [block_time_s - 10.0, block_time_s + 10.0],
                mean_nonproductive_s: 30.0,
                mean_wait_s: 10.0,
                trays: 50.0,
            })
            .collect(),
        runners_from_split: true,
        runs: 20,
        first_seed: 1,
    }
}

/// The worker ids of the members of the team's JSON with `role`.
fn with_role(json: &serde_json::Value, role: &str) -> Vec<String> {
    json["members"]
        .as_array()
        .expect("members")
        .iter()
        .filter(|m| m["role"] == role)
        .map(|m| m["worker_id"].as_str().expect("id").to_owned())
        .collect()
}

db_test! {
    async fn with_robots_in_use_nobody_runs_on_the_leaders_page_and_with_runners_the_splits_runners_run(test: TestDb) {
        let Day { plan_id, small, .. } = arrange(&test).await;
        harvest::db::plans::publish(&test.db, plan_id, "test").await.expect("publish");
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let token = app.api_token(Role::Manager).await;
        let url = format!("/plans/{plan_id}/teams/{small}");
        manager.post(app.url(&format!("{url}/split"))).send().await.expect("POST split");
        let split = wait_for_split(&app, &token, plan_id, small).await;
        let k = split["split"]["runners"].as_u64().expect("runners") as usize;
        let runners: Vec<String> = split["split"]["field_plan"]["runners"].as_array().expect("runners")
            .iter().map(|r| r["worker_id"].as_str().expect("id").to_owned()).collect();
        let mut members: Vec<String> = split["members"].as_array().expect("members").iter()
            .map(|m| m["worker_id"].as_str().expect("id").to_owned()).collect();
        members.sort();
        let options = [
            (Transport::SelfTransport, 9000.0),
            (Transport::Runners(k), 10_000.0),
            (Transport::Robots(2), 8000.0),
            (Transport::Robots(4), 7200.0),
        ];
        harvest::db::transport::store(&test.db, plan_id, small, &comparison(members.clone(), &options), "<svg></svg>")
            .await.expect("store a comparison");
        let choose = |client: &Client, kind: &str, carriers: usize| {
            client.post(app.url(&format!("{url}/transport/choice")))
                .form(&[("kind", kind.to_owned()), ("carriers", carriers.to_string())])
                .send()
        };
        let page = |client: &Client| {
            let request = client.get(app.url(&url)).send();
            async move { request.await.expect("GET").text().await.expect("body") }
        };

        // The fastest, 4 robots, is in use until the manager chooses.
        let fastest = page(&leader).await;
        let fastest_json = team_json(&app, &token, plan_id, small).await;
        let refused = choose(&leader, "runners", k).await.expect("POST");
        let chose_runners = choose(&manager, "runners", k).await.expect("POST");
        let with_runners = page(&leader).await;
        let runners_json = team_json(&app, &token, plan_id, small).await;
        let export = format!("/plans/{plan_id}/export.csv");
        let runners_csv = page_text(&app, &manager, &export).await;
        let not_an_option = choose(&manager, "robots", 8).await.expect("POST");
        let chose_robots = choose(&manager, "robots", 2).await.expect("POST");
        let with_robots = page(&leader).await;
        let managers = page(&manager).await;
        let robots_json = team_json(&app, &token, plan_id, small).await;
        let print = page_text(&app, &manager, &format!("/plans/{plan_id}/print")).await;
        let robots_csv = page_text(&app, &manager, &export).await;

        assert!(!runners.is_empty() && runners.len() == k, "{split}");
        assert!(fastest.contains("<strong>4 robots carry the trays</strong>: everyone picks"), "{fastest}");
        assert!(fastest.contains("Tray transport: <strong>4 robots</strong>\n    (the fastest in the transport comparison)"), "{fastest}");
        for view in [&fastest, &with_robots, &print] {
            assert!(!view.contains("Runs the trays"), "{view}");
            assert!(!view.contains("class=\"runner\"") && !view.contains("class=\"print-runners\""), "{view}");
            assert!(view.contains("id=\"all-pick-note"), "the field plan says what it is: {view}");
            for runner in &runners {
                // The split's runners pick too, with no rows planned.
                assert!(view.contains(&format!("<small class=\"worker-id\">{runner}</small>")), "{runner}: {view}");
            }
        }
        assert!(with_robots.contains("<strong>2 robots carry the trays</strong>"), "{with_robots}");
        assert!(with_robots.contains("Tray transport: <strong>2 robots</strong>\n    (chosen by the manager)"), "{with_robots}");
        assert!(print.contains("2 robots carry the trays"), "{print}");
        for json in [&fastest_json, &robots_json] {
            assert_eq!(json["transport"]["kind"], "robots", "{json}");
            assert_eq!(json["transport"]["every_member_picks"], true, "{json}");
            assert!(with_role(json, "runner").is_empty(), "{json}");
            assert_eq!(with_role(json, "picker").len(), members.len(), "{json}");
        }
        assert_eq!(fastest_json["transport"]["carriers"], 4);
        assert_eq!(fastest_json["transport"]["chosen_by_manager"], false);
        assert_eq!(robots_json["transport"]["carriers"], 2);
        assert_eq!(robots_json["transport"]["chosen_by_manager"], true);

        assert_eq!(refused.status(), StatusCode::FORBIDDEN);
        assert_eq!(chose_runners.status(), StatusCode::SEE_OTHER);
        assert!(with_runners.contains("Runs the trays:"), "{with_runners}");
        for runner in &runners {
            assert!(with_runners.contains(&format!("<small class=\"worker-id\">{runner}</small></strong>")), "{runner}: {with_runners}");
        }
        assert!(with_runners.contains("class=\"runner\""), "{with_runners}");
        assert!(!with_runners.contains("carry the trays"), "{with_runners}");
        assert_eq!(runners_json["transport"]["kind"], "runners", "{runners_json}");
        let mut json_runners = with_role(&runners_json, "runner");
        json_runners.sort();
        let mut split_runners = runners.clone();
        split_runners.sort();
        assert_eq!(json_runners, split_runners, "{runners_json}");

        // The export follows the transport in use too.
        let csv_runners = |csv: &str| -> Vec<String> {
            csv.lines().filter(|line| line.contains(",runner,"))
                .filter_map(|line| runners.iter().find(|r| line.contains(&format!(",{r},"))).cloned())
                .collect()
        };
        assert_eq!(csv_runners(&runners_csv).len(), k, "{runners_csv}");
        assert!(csv_runners(&robots_csv).is_empty(), "{robots_csv}");
        assert!(runners.iter().all(|r| robots_csv.contains(&format!(",{r},"))), "the split's runners are still exported: {robots_csv}");

        assert_eq!(not_an_option.status(), StatusCode::BAD_REQUEST);
        assert_eq!(chose_robots.status(), StatusCode::SEE_OTHER);
        assert!(managers.contains("id=\"transport-in-use\">2 robots</strong>"), "{managers}");
        assert!(managers.contains("id=\"use-robots-4\""), "a Use this on the other rows: {managers}");
        assert!(!managers.contains("id=\"use-robots-2\""), "none on the row in use: {managers}");
        let events = harvest::db::audit::of_subject(&test.db, &format!("plan:{plan_id}"), 10).await.expect("events");
        assert!(events.iter().any(|e| e.action == harvest::db::audit::Action::Transport && e.detail.contains("2 robots")), "{events:?}");

        // After a move the choice still holds, marked as worked out for the team before.
        let moved = &members[0];
        on_pool!(&test.db, pool => { sqlx::query("DELETE FROM plan_members WHERE plan_id = $1 AND worker_id = $2")
            .bind(plan_id).bind(moved).execute(pool).await.expect("take a member out"); });
        let stale = page(&leader).await;
        assert!(stale.contains("(chosen by the manager), worked out before the team changed."), "{stale}");
        assert!(stale.contains("<strong>2 robots carry the trays</strong>"), "{stale}");
    }
}

async fn page_text(app: &TestApp, client: &Client, path: &str) -> String {
    client
        .get(app.url(path))
        .send()
        .await
        .expect("GET")
        .text()
        .await
        .expect("body")
}
