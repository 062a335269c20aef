//! A planned team's transport comparison on its page over real HTTP, on both backends: the
//! manager's "Compare transport" runs in the background and stores the table and chart, which
//! a restarted server still shows; a member's move makes it out of date; the team leader's
//! page shows the chosen transport.

use std::time::Duration;

use harvest::on_pool;
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::team::{DATE, Day, SMALL_TEAM, arrange};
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
    async fn the_team_leader_sees_the_chosen_transport_or_self_transport_when_none_was_run(test: TestDb) {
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

        assert!(before.contains("Tray transport: <strong>self-transport</strong>."), "{before}");
        assert_eq!(refused.status(), StatusCode::FORBIDDEN);
        assert!(!after.contains("id=\"transport-table\""), "{after}");
        let best = managers.split("id=\"transport-best\">").nth(1)
            .and_then(|s| s.split("</strong>").next()).expect("the manager's best");
        assert!(after.contains(&format!("Tray transport: <strong>{best}</strong>.")), "{best}: {after}");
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
