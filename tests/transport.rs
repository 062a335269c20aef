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
        let best = managers.split("id=\"transport-recommended\">").nth(1)
            .and_then(|s| s.split("</strong>").next()).expect("the manager's best");
        assert!(after.contains(&format!("Tray transport: <strong>{best}</strong>\n    (recommended by the transport comparison).")), "{best}: {after}");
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
        assert!(doc.get("recommended").is_none() && rows[0].get("labour_cost").is_none(), "unpriced without costs: {doc}");
        // With the farm's transport costs set, the same command prices its rows; a flag
        // overrides one cost for its run.
        let rule = harvest::team::costs::TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: Some(1500),
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: None,
        };
        harvest::db::transport_costs::set_rule(&test.db, &rule, "test").await.expect("costs");
        let priced = harvest(&test.url, &[
            "robots", "--plan-date", DATE, "--team", SMALL_TEAM, "--policy", "manual,srpt",
            "--robots", "2", "--runners", "1", "--fr", "0.8", "--runs", "2", "--json", "--robot-cost-per-day", "0",
        ]);
        assert_eq!(priced.status.code(), Some(0), "{}", String::from_utf8_lossy(&priced.stderr));
        let doc: serde_json::Value = serde_json::from_slice(&priced.stdout).expect("JSON");
        let robots_row = doc["results"].as_array().expect("results").iter()
            .find(|r| r["robots"] == 2).expect("the robots' row").clone();
        let hours = robots_row["block_time_s"].as_f64().expect("block time") / 3600.0;
        let robot_cost: f64 = robots_row["robot_cost"].as_str().expect("robot cost").parse().expect("pounds");
        assert!((robot_cost - 2.0 * 3.0 * hours).abs() <= 0.006, "2 robots at £3 an hour and (the flag) £0 a day: {robots_row}");
        assert!(doc["recommended"]["reason"].as_str().expect("reason").contains("no picked-by time"), "{doc}");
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
        fruit: Some(importers::Fruit::Strawberry),
        kg: 600.0,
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
        assert!(fastest.contains("Tray transport: <strong>4 robots</strong>\n    (recommended by the transport comparison)"), "{fastest}");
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
        assert!(stale.contains("(chosen by the manager). It was worked out before the team changed."), "{stale}");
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

db_test! {
    async fn the_recommendation_is_the_cheapest_option_in_time_at_the_farms_costs_and_the_pages_follow_them(test: TestDb) {
        use harvest::db::transport_costs;
        use harvest::team::costs::TransportCostRule;
        let Day { plan_id, small, .. } = arrange(&test).await;
        harvest::db::plans::publish(&test.db, plan_id, "test").await.expect("publish");
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader(SMALL_TEAM).await;
        let token = app.api_token(Role::Manager).await;
        let url = format!("/plans/{plan_id}/teams/{small}");
        let json = team_json(&app, &token, plan_id, small).await;
        let mut members: Vec<String> = json["members"].as_array().expect("members").iter()
            .map(|m| m["worker_id"].as_str().expect("id").to_owned()).collect();
        members.sort();
        let team = members.len();
        assert!(team <= 15, "the hand-worked figures below assume piece pay over the minimum: {team}");
        let field = json["fields"][0].as_str().expect("a field").to_owned();
        // From 6:00: self-transport ends 8:30, 1 runner 8:46, 2 robots 8:13, 4 robots 8:00.
        let mut stored = comparison(members, &[
            (Transport::SelfTransport, 9000.0),
            (Transport::Runners(1), 10_000.0),
            (Transport::Robots(2), 8000.0),
            (Transport::Robots(4), 7200.0),
        ]);
        stored.field_id = field.clone();
        harvest::db::transport::store(&test.db, plan_id, small, &stored, "<svg></svg>").await.expect("store");
        let page = |client: &Client| {
            let request = client.get(app.url(&url)).send();
            async move { request.await.expect("GET").text().await.expect("body") }
        };

        // No costs: the fastest, said so, and nothing priced.
        let unpriced = page(&leader).await;
        let unpriced_json = team_json(&app, &token, plan_id, small).await;
        let unpriced_manager = page(&manager).await;
        assert!(unpriced.contains("Tray transport: <strong>4 robots</strong>\n    (recommended by the transport comparison)"), "{unpriced}");
        assert_eq!(unpriced_json["comparison"]["priced"], false, "{unpriced_json}");
        assert_eq!(unpriced_json["comparison"]["recommended"]["robots"], 4);
        assert!(unpriced_json["comparison"]["recommended"]["reason"].as_str().expect("reason").contains("fastest"));
        assert!(unpriced_json["comparison"]["rows"][0]["labour_cost"].is_null());
        assert!(unpriced_manager.contains("id=\"transport-unpriced\""), "{unpriced_manager}");

        // A robot at £3 an hour and £40 a day, picked by 8:20. The pickers of self-transport
        // and of the robots cost their piece pay, 600 kg × 80p = £480.00: a team of at most 15
        // is owed at most 15 × £12.71 × 2.5 h = £476.63 by the minimum. 2 robots cost 2 ×
        // (8000/3600 h × £3 + £40) = £93.33, (£480.00 + £93.33) / 600 = £0.96 a kg; 4 robots
        // 4 × (2 h × £3 + £40) = £184.00. Self-transport and the runner end after 8:20: the
        // cheapest in time is 2 robots.
        let rule = TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: None,
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: Some(8 * 3600 + 20 * 60),
        };
        transport_costs::set_rule(&test.db, &rule, "test").await.expect("costs");
        let priced = page(&leader).await;
        let priced_json = team_json(&app, &token, plan_id, small).await;
        let priced_manager = page(&manager).await;
        let comparison_json = &priced_json["comparison"];
        assert!(priced.contains("Tray transport: <strong>2 robots</strong>"), "the kept page went with the costs: {priced}");
        assert_eq!(priced_json["transport"]["carriers"], 2, "{priced_json}");
        assert_eq!(comparison_json["priced"], true);
        assert_eq!(comparison_json["picked_by"], "8:20");
        let rows = comparison_json["rows"].as_array().expect("rows");
        assert_eq!(rows[0]["labour_cost"], "480.00", "{comparison_json}");
        assert_eq!(rows[0]["robot_cost"], "0.00");
        assert_eq!(rows[0]["finishes_by_deadline"], false);
        assert_eq!(rows[1]["finishes_by_deadline"], false);
        assert_eq!((rows[2]["robots"].as_u64(), &rows[2]["robot_cost"]), (Some(2), &serde_json::json!("93.33")));
        assert_eq!(rows[2]["finishes_by_deadline"], true);
        assert_eq!(rows[3]["robot_cost"], "184.00");
        let recommended = &comparison_json["recommended"];
        assert_eq!((recommended["robots"].as_u64(), recommended["runners"].as_u64()), (Some(2), Some(0)), "{comparison_json}");
        assert_eq!(recommended["reason"], "the cheapest that finishes by the picked-by time");
        assert!(priced_manager.contains("Recommended (★): <strong id=\"transport-recommended\">2 robots</strong>, the cheapest that finishes by the picked-by time."), "{priced_manager}");
        assert!(priced_manager.contains("data-label=\"Per kg\">£0.96<"), "{priced_manager}");

        // The field's own picked-by time, 9:00, wins over the farm's: everything is in time and
        // self-transport, with no carrier to pay, is the cheapest.
        transport_costs::set_field_picked_by(&test.db, &field, Some(9 * 3600), "test").await.expect("field");
        let late = page(&leader).await;
        assert!(late.contains("Tray transport: <strong>self-transport</strong>"), "{late}");
        // Nothing in time (7:00): the fastest, said so.
        transport_costs::set_field_picked_by(&test.db, &field, Some(7 * 3600), "test").await.expect("field");
        let early = team_json(&app, &token, plan_id, small).await;
        assert_eq!(early["comparison"]["recommended"]["robots"], 4, "{early}");
        assert!(early["comparison"]["recommended"]["reason"].as_str().expect("reason").starts_with("no option finishes by the picked-by time"));
        // Refused changes store nothing; every change is in the audit trail.
        assert!(transport_costs::set_field_picked_by(&test.db, "no-such-field", Some(3600), "test").await.is_err());
        assert!(transport_costs::set_rule(&test.db, &TransportCostRule { robot_pence_per_h: -1, ..rule }, "test").await.is_err());
        assert_eq!(app.count("SELECT COUNT(*) FROM audit_events WHERE action = 'transport_cost'").await, 3);
        // The manager's choice still wins.
        let chose = manager.post(app.url(&format!("{url}/transport/choice")))
            .form(&[("kind", "runners"), ("carriers", "1")]).send().await.expect("POST");
        assert_eq!(chose.status(), StatusCode::SEE_OTHER);
        assert!(page(&leader).await.contains("Tray transport: <strong>1 runner</strong>\n    (chosen by the manager)"));
    }
}

db_test! {
    async fn the_settings_page_keeps_dated_transport_costs_and_each_fields_picked_by_time(test: TestDb) {
        arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let post = |path: &'static str, form: Vec<(&'static str, &'static str)>| {
            let request = manager.post(app.url(path)).form(&form).send();
            async move { request.await.expect("POST") }
        };

        let bad = post("/settings/transport-costs", vec![
            ("from", "2026-05-01"), ("runner", "0"), ("robot_per_h", "abc"), ("robot_per_day", "40"), ("picked_by", "25:00"),
        ]).await;
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let bad = bad.text().await.expect("body");
        assert!(bad.contains("wage must be more than £0; leave it empty for the minimum wage"), "{bad}");
        assert!(bad.contains("is not an amount of pounds") && bad.contains("is not a time of day"), "{bad}");
        assert_eq!(app.count("SELECT COUNT(*) FROM transport_costs").await, 0, "nothing stored");

        let saved = post("/settings/transport-costs", vec![
            ("from", "2026-05-01"), ("runner", ""), ("robot_per_h", "3.50"), ("robot_per_day", "45"), ("picked_by", "11:30"),
        ]).await;
        assert_eq!(saved.status(), StatusCode::SEE_OTHER);
        let rules = harvest::db::transport_costs::rules(&test.db).await.expect("rules");
        assert_eq!(rules.len(), 1);
        assert_eq!((rules[0].runner_pence_per_h, rules[0].robot_pence_per_h, rules[0].robot_pence_per_day, rules[0].picked_by_s),
            (None, 350, 4500, Some(11 * 3600 + 30 * 60)));
        let fields = harvest::db::transport_costs::fields(&test.db).await.expect("fields");
        let field: &'static str = Box::leak(fields[0].field_id.clone().into_boxed_str());
        let bad_field = post("/settings/field-picked-by", vec![("field", field), ("picked_by", "noon")]).await;
        assert_eq!(bad_field.status(), StatusCode::UNPROCESSABLE_ENTITY);
        assert!(bad_field.text().await.expect("body").contains("id=\"picked-by-error\""));
        let set = post("/settings/field-picked-by", vec![("field", field), ("picked_by", "10:15")]).await;
        assert_eq!(set.status(), StatusCode::SEE_OTHER);
        let shown = manager.get(app.url("/settings")).send().await.expect("GET").text().await.expect("body");
        assert!(shown.contains("id=\"cost-table\"") && shown.contains("£3.50") && shown.contains("11:30"), "{shown}");
        assert!(shown.contains("value=\"10:15\""), "{shown}");
        let cleared = post("/settings/field-picked-by", vec![("field", field), ("picked_by", "")]).await;
        assert_eq!(cleared.status(), StatusCode::SEE_OTHER);
        assert_eq!(app.count("SELECT COUNT(*) FROM field_picked_by").await, 0);
        let removed = post("/settings/transport-costs/remove", vec![("from", "2026-05-01")]).await;
        assert_eq!(removed.status(), StatusCode::SEE_OTHER);
        assert_eq!(app.count("SELECT COUNT(*) FROM transport_costs").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM audit_events WHERE action = 'transport_cost'").await, 4);
    }
}

db_test! {
    async fn harvest_robots_season_sizes_a_fleet_over_actual_and_planned_days_at_the_farms_costs(test: TestDb) {
        arrange(&test).await;
        // 2026-06-05 has check-ins (the farm's actual teams); 2026-06-06 is made a day not
        // picked yet, with only its draft plan.
        on_pool!(&test.db, pool => sqlx::query("DELETE FROM worker_field_days WHERE date = '2026-06-06'")
            .execute(pool).await.expect("a day not picked yet").rows_affected());
        let args = ["robots", "--season", "--from", "2026-06-05", "--to", DATE, "--robots", "0,4", "--json"];

        let unpriced = harvest(&test.url, &args);
        assert_eq!(unpriced.status.code(), Some(1));
        let message = String::from_utf8_lossy(&unpriced.stderr);
        assert!(message.contains("no transport costs are in force on 2026-06-05"), "{message}");
        let too_many = harvest(&test.url, &["robots", "--season", "--robots", "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16"]);
        assert_eq!(too_many.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&too_many.stderr).contains("at most 16 fleet sizes"));

        let rule = harvest::team::costs::TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: None,
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: Some(14 * 3600),
        };
        harvest::db::transport_costs::set_rule(&test.db, &rule, "test").await.expect("costs");
        let output = harvest(&test.url, &args);
        assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        let doc: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
        assert_eq!((doc["days"].as_u64(), doc["actual_days"].as_u64()), (Some(2), Some(1)), "{doc}");
        let rows = doc["rows"].as_array().expect("rows");
        assert_eq!(rows.len(), 2);
        let (none, four) = (&rows[0], &rows[1]);
        assert_eq!((none["robots"].as_u64(), four["robots"].as_u64()), (Some(0), Some(4)));
        assert_eq!(none["robot_pence"].as_f64(), Some(0.0));
        // Four robots hired on both days (£40 a day each) and £3 an hour for every hour in use.
        let hire = 2.0 * 4.0 * 4000.0;
        let in_use = four["robot_hours"].as_f64().expect("hours") * 300.0;
        assert!((four["robot_pence"].as_f64().expect("pence") - hire - in_use).abs() < 1e-6, "{four}");
        // A team uses its robots only when they make it faster, so no fleet is slower.
        assert!(four["team_hours"].as_f64() <= none["team_hours"].as_f64(), "{doc}");
        let kg = doc["kg"].as_f64().expect("kg");
        for row in rows {
            let total = row["labour_pence"].as_f64().expect("labour") + row["robot_pence"].as_f64().expect("robots");
            assert!((row["per_kg_pence"].as_f64().expect("per kg") - total / kg).abs() < 1e-6, "{row}");
        }
        let recommended = doc["recommended"].as_u64().expect("recommended") as usize;
        assert!(recommended < 2 && doc["reason"].as_str().is_some(), "{doc}");
        // The same seed gives the same sizing; --svg draws it.
        let dir = tempfile::tempdir().expect("temporary folder");
        let svg = dir.path().join("fleet.svg");
        let mut with_chart = args.to_vec();
        with_chart.extend(["--svg", svg.to_str().expect("path")]);
        let again = harvest(&test.url, &with_chart);
        assert_eq!(again.stdout, output.stdout);
        let chart = std::fs::read_to_string(&svg).expect("the chart");
        assert!(chart.starts_with("<svg") && chart.contains("cost per kg by fleet size"), "{chart}");
    }
}

db_test! {
    async fn the_robots_page_sizes_the_fleet_in_the_background_and_keeps_the_result(test: TestDb) {
        arrange(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let form = [("from", "2026-06-05"), ("to", DATE), ("fleets", "4, 0")];
        let url = "/robots?from=2026-06-05&to=2026-06-06&fleets=40";
        let look = |client: &Client| {
            let request = client.get(app.url("/robots?from=2026-06-05&to=2026-06-06&fleets=4,0")).send();
            async move { request.await.expect("GET").text().await.expect("body") }
        };
        let until_done = |client: &Client| {
            let client = client.clone();
            async move {
                let mut page = look(&client).await;
                // The page follows the job while it runs; so does the test (bounded, not timed).
                for _ in 0..600 {
                    if !page.contains("Simulating the season") {
                        break;
                    }
                    tokio::time::sleep(Duration::from_millis(200)).await;
                    page = look(&client).await;
                }
                page
            }
        };

        // A look starts nothing.
        let idle = look(&manager).await;
        assert!(idle.contains("No fleet has been sized yet"), "{idle}");
        // Without transport costs the job fails and says why.
        let started = manager.post(app.url("/robots")).form(&form).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        assert_eq!(started.headers()["location"], "/robots?from=2026-06-05&to=2026-06-06&fleets=4,0");
        let failed = until_done(&manager).await;
        assert!(failed.contains("no transport costs are in force on 2026-06-05"), "{failed}");
        // With them, a new sizing (the costs are part of what it was computed from).
        let rule = harvest::team::costs::TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: None,
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: None,
        };
        harvest::db::transport_costs::set_rule(&test.db, &rule, "test").await.expect("costs");
        manager.post(app.url("/robots")).form(&form).send().await.expect("POST");
        let done = until_done(&manager).await;
        assert!(done.contains("id=\"fleet-table\"") && done.contains("id=\"fleet-recommended\""), "{done}");
        assert_eq!(done.matches("<th scope=\"row\" class=\"num\">").count(), 2, "fleets 0 and 4: {done}");
        assert!(done.contains("<svg"), "the chart: {done}");
        assert!(done.contains("the cheapest per kg with every day picked by its picked-by time"), "no picked-by time, no late day: {done}");
        assert_eq!(app.count("SELECT COUNT(*) FROM fleet_sizings").await, 1);
        // Kept: a second POST starts nothing new, and a look shows it at once.
        manager.post(app.url("/robots")).form(&form).send().await.expect("POST");
        assert!(look(&manager).await.contains("id=\"fleet-table\""));
        assert_eq!(app.count("SELECT COUNT(*) FROM fleet_sizings").await, 1);
        let bad = manager.get(app.url(url)).send().await.expect("GET");
        assert_eq!(bad.status(), StatusCode::OK, "40 robots is a valid fleet");
        let bad = manager.post(app.url("/robots")).form(&[("fleets", "0,two")]).send().await.expect("POST");
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        assert!(bad.text().await.expect("body").contains("two&#39; is not a fleet of 0 to 500 robots"));
    }
}
