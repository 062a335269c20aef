//! The "Plan tomorrow" flow over real HTTP and from the command line, on both backends: the
//! sample season up to 2026-06-05 plus the evening sheet of 2026-06-06, generated, edited,
//! moved and published.

use harvest::db::plans;
use harvest::db::users::Role;
use harvest::on_pool;
use reqwest::header::LOCATION;
use reqwest::{Client, StatusCode};
use serde_json::Value;

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};
use crate::web::TestApp;

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
const DATE: &str = "2026-06-06";

/// Imports the sample season without 2026-06-06's check-ins (the full day's and the morning
/// push, so that it is "tomorrow") but with its yield estimates.
fn import_season_before_tomorrow(test: &TestDb) {
    let dir = tempfile::tempdir().expect("temporary folder");
    for entry in std::fs::read_dir(SEASON).expect("the sample season") {
        let path = entry.expect("an entry").path();
        let name = path
            .file_name()
            .expect("a name")
            .to_string_lossy()
            .into_owned();
        let check_ins_of_the_day = [
            format!("checkins_{DATE}.csv"),
            format!("checkins_{DATE}_morning.csv"),
        ];
        if path.is_file() && name != "checkins.xlsx" && !check_ins_of_the_day.contains(&name) {
            std::fs::copy(&path, dir.path().join(&name)).expect("copy");
        }
    }
    let output = harvest(
        &test.url,
        &["import", dir.path().to_str().expect("UTF-8 path")],
    );
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn location(response: &reqwest::Response) -> String {
    response
        .headers()
        .get(LOCATION)
        .and_then(|value| value.to_str().ok())
        .unwrap_or_default()
        .to_owned()
}

/// Posts the plan form with `fields` and returns the new plan's id.
async fn generate(app: &TestApp, manager: &Client, fields: &[(&str, &str)]) -> i64 {
    let response = manager
        .post(app.url(&format!("/plan/{DATE}")))
        .form(fields)
        .send()
        .await
        .expect("POST the plan form");
    assert_eq!(
        response.status(),
        StatusCode::SEE_OTHER,
        "{}",
        response.text().await.unwrap_or_default()
    );
    let location = location(&response);
    location
        .strip_prefix("/plans/")
        .and_then(|id| id.parse().ok())
        .unwrap_or_else(|| panic!("redirected to {location}"))
}

/// The stored plan as the API answers it (a manager's session is accepted there too).
async fn plan_json(app: &TestApp, client: &Client, id: i64) -> Value {
    let response = client
        .get(app.url(&format!("/api/v1/plans/{id}")))
        .send()
        .await
        .expect("GET plan");
    assert_eq!(response.status(), StatusCode::OK);
    response.json().await.expect("JSON")
}

async fn page(app: &TestApp, client: &Client, path: &str) -> String {
    let response = client.get(app.url(path)).send().await.expect("GET");
    assert_eq!(response.status(), StatusCode::OK, "{path}");
    response.text().await.expect("body")
}

fn team<'a>(plan: &'a Value, leader: &str) -> &'a Value {
    plan["teams"]
        .as_array()
        .expect("teams")
        .iter()
        .find(|t| t["team_leader"] == leader)
        .unwrap_or_else(|| panic!("no team of {leader}"))
}

fn members(team: &Value) -> Vec<String> {
    team["workers"]
        .as_array()
        .expect("workers")
        .iter()
        .map(|w| w["worker_id"].as_str().expect("id").to_owned())
        .collect()
}

db_test! {
    async fn tomorrows_plan_from_the_sample_season_shows_teams_and_every_methods_metrics(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let picker = page(&app, &manager, "/plan").await;
        let form = page(&app, &manager, &format!("/plan/{DATE}")).await;
        let id = generate(&app, &manager, &[("method", "rr3")]).await;
        let shown = page(&app, &manager, &format!("/plans/{id}")).await;

        assert!(picker.contains(&format!("value=\"{DATE}\"")), "the default date is not tomorrow: {picker}");
        assert!(form.contains("id=\"plan-form\"") && form.contains("id=\"generate\""), "{form}");
        assert!(form.contains("name=\"yield:F03\"") && form.contains("value=\"1890\""), "{form}");
        assert!(form.contains("value=\"Ivana Toth\""), "the sheet's team leader is not prefilled");
        assert!(form.contains("<option value=\"fastest\" selected>The lowest execution time of all methods"), "{form}");
        assert!(shown.contains("id=\"execution-time\""), "{shown}");
        assert!(shown.contains("id=\"metrics\""));
        // The plan says how good it is, beside the metrics (issue 28).
        assert!(shown.contains("<th scope=\"row\">Above the best possible (at most)</th><td class=\"num\" id=\"gap-to-bound\">"), "{shown}");
        assert!(shown.contains("LP bound (workers free across teams)"), "{shown}");
        assert!(shown.contains("above the best possible (no allocation of these workers finishes before"), "{shown}");
        assert!(shown.contains("<p class=\"method-note\" id=\"method-note\">RR3 "), "{shown}");
        for method in ["RR0", "RR1", "RR2", "RR3", "OPT"] {
            assert!(shown.contains(&format!("{method} as generated")), "{method} missing");
        }
        assert!(shown.contains("Ivana Toth") && shown.contains("F03 (strawberry, 1890 kg)"), "{shown}");
        assert!(shown.contains(&format!("href=\"/plans/{id}/teams/0\">Runner split →</a>")));
        assert!(shown.contains("id=\"publish\""));
        let plan = plan_json(&app, &manager, id).await;
        assert_eq!(plan["status"], "draft");
        assert_eq!(plan["method"], "rr3");
        assert_eq!(plan["comparison"].as_array().map(Vec::len), Some(5));
        let metrics = &plan["metrics"];
        // Both must be numbers: on `Option`s, a missing bound (`None`) would pass `<=`.
        let lower_bound_s = metrics["lower_bound_s"].as_f64().expect("lower_bound_s");
        let execution_time_s = metrics["execution_time_s"].as_f64().expect("execution_time_s");
        assert!(0.0 < lower_bound_s && lower_bound_s <= execution_time_s, "{metrics}");
        assert_eq!(app.count("SELECT COUNT(*) FROM plan_fields").await, 10);
    }
}

db_test! {
    async fn an_edited_yield_lengthens_its_teams_ept_and_is_what_the_simulator_reads(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let sheet = plan_json(&app, &manager, generate(&app, &manager, &[("method", "rr1")]).await).await;
        let edited_id = generate(&app, &manager, &[("method", "rr1"), ("yield:F03", "3780")]).await;
        let edited = plan_json(&app, &manager, edited_id).await;

        let before = team(&sheet, "Ivana Toth")["ept_s"].as_f64().expect("ept");
        let after = team(&edited, "Ivana Toth")["ept_s"].as_f64().expect("ept");
        // RR1 has no smoothing: the same members pick twice the yield in twice the time.
        assert!((after - 2.0 * before).abs() < 1e-6 * after, "{before} -> {after}");
        assert_eq!(team(&edited, "Ivana Toth")["fields"][0]["estimated_yield_g"], 3_780_000);
        let date = DATE.parse().expect("date");
        let (_, planned) = plans::planned_team_field(&test.db, date, "Ivana Toth").await.expect("read").expect("a team");
        assert_eq!(planned.plan_id, edited_id);
        assert_eq!(planned.estimated_yield_g, 3_780_000);
        assert_eq!(app.count("SELECT COUNT(*) FROM plans").await, 1, "the new draft replaces the old one");
    }
}

db_test! {
    async fn an_absent_worker_is_in_no_team_and_is_kept_as_absent(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let id = generate(&app, &manager, &[("method", "rr3"), ("absent", "W004"), ("absent", "W052")]).await;
        let plan = plan_json(&app, &manager, id).await;

        let planned: Vec<String> = plan["teams"].as_array().expect("teams").iter().flat_map(members).collect();
        assert!(!planned.contains(&"W004".to_owned()) && !planned.contains(&"W052".to_owned()));
        assert_eq!(plan["absent"], serde_json::json!(["W004", "W052"]));
        let listed: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM availability WHERE week_start = '2026-06-01' AND available")
                .fetch_one(pool).await.expect("listed")
        });
        assert_eq!(planned.len() as i64, listed - 2);
        let shown = page(&app, &manager, &format!("/plans/{id}")).await;
        // Names first, the id small beside each (issue 12).
        let names: Vec<String> = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT name FROM workers WHERE id IN ('W004', 'W052') ORDER BY id")
                .fetch_all(pool).await.expect("names")
        });
        let absent = format!(
            "Absent: {} <small class=\"worker-id\">W004</small>, {} <small class=\"worker-id\">W052</small>.",
            names[0], names[1]
        );
        assert!(shown.contains(&absent), "{absent} in {shown}");
    }
}

db_test! {
    async fn moving_a_worker_changes_the_shown_metrics_and_is_stored(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let id = generate(&app, &manager, &[("method", "rr3")]).await;
        let before = plan_json(&app, &manager, id).await;
        let from = &before["teams"][0];
        let worker = members(from)[0].clone();
        let target = before["teams"][1]["team_leader"].as_str().expect("leader").to_owned();
        let shown_before = page(&app, &manager, &format!("/plans/{id}")).await;

        let response = manager
            .post(app.url(&format!("/plans/{id}/move")))
            .form(&[("worker", worker.as_str()), ("to", "1")])
            .send()
            .await
            .expect("POST move");
        let after = plan_json(&app, &manager, id).await;
        let shown = page(&app, &manager, &format!("/plans/{id}")).await;

        assert_eq!(response.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&response), format!("/plans/{id}#metrics"));
        assert!(members(team(&after, &target)).contains(&worker), "{worker} did not move");
        assert!(!members(&after["teams"][0]).contains(&worker));
        assert_eq!(after["previous_metrics"], before["metrics"]);
        assert_ne!(after["metrics"]["staff_time_s"], before["metrics"]["staff_time_s"]);
        let leader = from["team_leader"].as_str().expect("leader");
        assert!(shown.contains(&format!("Last move: {worker} from {leader} to {target}.")), "{shown}");
        assert!(shown.contains("<th scope=\"col\" class=\"num\">Change</th>"));
        assert!(!shown_before.contains("<th scope=\"col\" class=\"num\">Change</th>"));
        let cell = |page: &str| page.split("id=\"staff-time\">").nth(1).and_then(|r| r.split('<').next()).map(str::to_owned);
        assert_ne!(cell(&shown), cell(&shown_before), "the shown staff time did not change");
        assert!(shown.contains(&format!("id=\"worker-{worker}\"")));

        let same_team = manager
            .post(app.url(&format!("/plans/{id}/move")))
            .form(&[("worker", worker.as_str()), ("to", "1")])
            .send()
            .await
            .expect("POST move");
        assert_eq!(same_team.status(), StatusCode::BAD_REQUEST);
        let refusal = same_team.text().await.expect("body");
        assert!(refusal.contains(&format!("{worker} is already in the team of {target}.")), "{refusal}");
        assert_eq!(plan_json(&app, &manager, id).await["metrics"], after["metrics"], "a refused move changed the plan");
    }
}

db_test! {
    async fn a_published_plan_is_read_only_and_refuses_a_move(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let id = generate(&app, &manager, &[("method", "rr3")]).await;
        let before = plan_json(&app, &manager, id).await;
        let worker = members(&before["teams"][0])[0].clone();

        let publish = manager.post(app.url(&format!("/plans/{id}/publish"))).send().await.expect("POST publish");
        let moved = manager
            .post(app.url(&format!("/plans/{id}/move")))
            .form(&[("worker", worker.as_str()), ("to", "1")])
            .send()
            .await
            .expect("POST move");

        assert_eq!(publish.status(), StatusCode::SEE_OTHER);
        assert_eq!(moved.status(), StatusCode::CONFLICT);
        let refusal = moved.text().await.expect("body");
        assert!(refusal.contains("is published: only a draft can be changed"), "{refusal}");
        assert!(refusal.contains("id=\"plan-error\""), "the refusal is not shown on the plan: {refusal}");
        let after = plan_json(&app, &manager, id).await;
        assert_eq!(after["status"], "published");
        assert_eq!(after["teams"], before["teams"]);
        let shown = page(&app, &manager, &format!("/plans/{id}")).await;
        assert!(shown.contains("This plan is published and read-only."));
        assert!(!shown.contains("id=\"publish\"") && !shown.contains("/move\""));
    }
}

db_test! {
    async fn publishing_a_new_plan_supersedes_the_dates_earlier_published_plan(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let first = generate(&app, &manager, &[("method", "rr3")]).await;
        manager.post(app.url(&format!("/plans/{first}/publish"))).send().await.expect("publish");
        let second = generate(&app, &manager, &[("method", "rr1")]).await;

        let response = manager.post(app.url(&format!("/plans/{second}/publish"))).send().await.expect("publish");
        let again = manager.post(app.url(&format!("/plans/{first}/publish"))).send().await.expect("publish");
        let token = app.api_token(Role::Manager).await;
        let api_again = Client::new().post(app.url(&format!("/api/v1/plans/{first}/publish")))
            .bearer_auth(&token).send().await.expect("POST");

        assert_eq!(response.status(), StatusCode::SEE_OTHER);
        assert_eq!(plan_json(&app, &manager, first).await["status"], "superseded");
        assert_eq!(plan_json(&app, &manager, second).await["status"], "published");
        assert_eq!(again.status(), StatusCode::CONFLICT, "a superseded plan was published again");
        let refusal = again.text().await.expect("body");
        assert!(refusal.contains("id=\"plan-error\"") && refusal.contains("was superseded by a later plan"), "{refusal}");
        assert_eq!(api_again.status(), StatusCode::CONFLICT);
        let error: Value = api_again.json().await.expect("JSON");
        assert!(error["error"].as_str().is_some_and(|e| e.contains("stays read-only")), "{error}");
        assert_eq!(app.count("SELECT COUNT(*) FROM plans WHERE status = 'published'").await, 1);
        let date = DATE.parse().expect("date");
        let (_, planned) = plans::planned_team_field(&test.db, date, "Ivana Toth").await.expect("read").expect("a team");
        assert_eq!(planned.plan_id, second);
        let picker = page(&app, &manager, "/plan").await;
        assert!(picker.contains("Superseded") && picker.contains("Published"), "{picker}");
    }
}

db_test! {
    async fn a_negative_yield_and_an_empty_team_leader_are_shown_beside_their_fields(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let response = manager
            .post(app.url(&format!("/plan/{DATE}")))
            .form(&[("method", "rr3"), ("yield:F03", "-5"), ("leader:F07", " "), ("yield:F02", "lots")])
            .send()
            .await
            .expect("POST");

        assert_eq!(response.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let form = response.text().await.expect("body");
        // F02, F03, F07 are the first, second and third fields of the sheet.
        assert!(form.contains("<p class=\"field-error\" id=\"yield-1-error\">The yield cannot be negative.</p>"), "{form}");
        assert!(form.contains("<p class=\"field-error\" id=\"yield-0-error\">&#39;lots&#39; is not a number of kg.</p>"), "{form}");
        assert!(form.contains("id=\"leader-2-error\">Field F07 is in no team: enter the team leader who picks it.</p>"), "{form}");
        assert!(form.contains("aria-describedby=\"yield-1-error\""));
        assert!(form.contains("value=\"-5\""), "the typed value is lost");
        assert_eq!(app.count("SELECT COUNT(*) FROM plans").await, 0);
    }
}

db_test! {
    async fn a_date_without_estimates_says_to_import_its_yields_on_the_imports_page(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let form = page(&app, &manager, "/plan/2027-01-05").await;
        let not_a_date = manager.get(app.url("/plan/tomorrow")).send().await.expect("GET");

        assert!(form.contains("import <code>yields_2027-01-05.csv</code> on the <a href=\"/imports\">Imports page</a>"), "{form}");
        assert!(!form.contains("id=\"plan-form\""));
        assert_eq!(not_a_date.status(), StatusCode::NOT_FOUND);
    }
}

db_test! {
    async fn the_plans_api_lists_shows_and_publishes_with_a_token_and_refuses_without(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let id = generate(&app, &manager, &[("method", "rr3")]).await;
        let token = app.api_token(Role::Manager).await;
        let api = Client::new();

        let anonymous = api.post(app.url(&format!("/api/v1/plans/{id}/publish"))).send().await.expect("POST");
        let list: Value = api.get(app.url(&format!("/api/v1/plans?date={DATE}"))).bearer_auth(&token)
            .send().await.expect("GET").json().await.expect("JSON");
        let other_day: Value = api.get(app.url("/api/v1/plans?date=2026-06-05")).bearer_auth(&token)
            .send().await.expect("GET").json().await.expect("JSON");
        let bad_date = api.get(app.url("/api/v1/plans?date=June")).bearer_auth(&token).send().await.expect("GET");
        let shown: Value = api.get(app.url(&format!("/api/v1/plans/{id}"))).bearer_auth(&token)
            .send().await.expect("GET").json().await.expect("JSON");
        let missing = api.get(app.url("/api/v1/plans/999999")).bearer_auth(&token).send().await.expect("GET");
        let published = api.post(app.url(&format!("/api/v1/plans/{id}/publish"))).bearer_auth(&token).send().await.expect("POST");

        assert_eq!(anonymous.status(), StatusCode::UNAUTHORIZED);
        assert_eq!(list.as_array().map(Vec::len), Some(1));
        assert_eq!(list[0]["id"], id);
        assert_eq!(list[0]["status"], "draft");
        assert_eq!(other_day.as_array().map(Vec::len), Some(0));
        assert_eq!(bad_date.status(), StatusCode::BAD_REQUEST);
        for key in ["plan_id", "status", "date", "method", "teams", "metrics"] {
            assert!(shown.get(key).is_some(), "{key} missing: {shown}");
        }
        assert_eq!(shown["date"], DATE);
        assert_eq!(missing.status(), StatusCode::NOT_FOUND);
        assert_eq!(published.status(), StatusCode::OK);
        let publication: Value = published.json().await.expect("JSON");
        assert_eq!(publication["plan_id"], id);
        assert_eq!(plan_json(&app, &manager, id).await["status"], "published");
    }
}

fn cli_json(test: &TestDb, args: &[&str]) -> Value {
    serde_json::from_str(&run_ok(test, args)).expect("JSON")
}

db_test! {
    async fn the_cli_edits_yields_and_team_leaders_moves_a_worker_and_publishes(test: TestDb) {
        import_season_before_tomorrow(&test);

        let generated = cli_json(&test, &[
            "plan", "--date", DATE, "--yield", "F03=3780", "--team-leader", "F07=Ivana Toth",
            "--absent", "W004", "--json",
        ]);
        let ivana = team(&generated, "Ivana Toth");
        let fields: Vec<&str> = ivana["fields"].as_array().expect("fields").iter()
            .map(|f| f["field_id"].as_str().expect("id")).collect();
        let worker = members(ivana)[0].clone();
        let moved = cli_json(&test, &["plan", "--date", DATE, "--move", &format!("{worker}=Andrei Brown"), "--json"]);
        let published = cli_json(&test, &["plan", "--date", DATE, "--publish", "--json"]);
        let listed = cli_json(&test, &["plan", "--list", "--date", DATE, "--json"]);
        let no_draft = harvest(&test.url, &["plan", "--date", DATE, "--move", &format!("{worker}=Ivana Toth")]);
        let negative = harvest(&test.url, &["plan", "--date", DATE, "--yield", "F03=-1"]);

        assert_eq!(fields, ["F03", "F07"]);
        assert_eq!(ivana["fields"][0]["estimated_yield_g"], 3_780_000);
        assert_eq!(generated["absent"], serde_json::json!(["W004"]));
        assert_eq!(generated["status"], "draft");
        assert!(members(team(&moved, "Andrei Brown")).contains(&worker));
        assert_eq!(moved["previous_metrics"], generated["metrics"]);
        assert_eq!(moved["plan_id"], generated["plan_id"]);
        assert_eq!(published["status"], "published");
        assert_eq!(listed[0]["status"], "published");
        assert_eq!(listed[0]["edited"], true);
        assert_eq!(no_draft.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&no_draft.stderr).contains("has no draft plan"));
        assert_eq!(negative.status.code(), Some(2), "clap refuses a negative yield");
        let help = harvest(&test.url, &["plan", "--help"]);
        let help = String::from_utf8_lossy(&help.stdout);
        for flag in ["--yield", "--team-leader", "--move", "--publish", "--list", "--show"] {
            assert!(help.contains(flag), "{flag} missing from --help");
        }
    }
}

db_test! {
    async fn tomorrows_plan_reads_the_stored_model_only_when_it_is_the_live_model(test: TestDb) {
        use harvest::db::worker_model;
        use harvest::workforce::WorkerModelParams;
        import_season_before_tomorrow(&test);
        let params = WorkerModelParams::new();
        let tomorrow = DATE.parse().expect("date");
        let in_season = "2026-05-20".parse().expect("date");

        let stored = worker_model::stored(&test.db, &params).await.expect("read").expect("a stored model");
        let live = worker_model::build(&test.db, &params, Some(tomorrow)).await.expect("build");
        let served = worker_model::for_plan_date(&test.db, tomorrow).await.expect("serve");
        let earlier = worker_model::for_plan_date(&test.db, in_season).await.expect("serve");
        let earlier_live = worker_model::build(&test.db, &params, Some(in_season)).await.expect("build");

        assert_eq!(stored, live, "the stored model is not tomorrow's live model");
        assert_eq!(served, live);
        assert_eq!(earlier, earlier_live, "a date inside the season must not use the whole season");
        assert_ne!(earlier, live);

        // An override set after the last rebuild makes the store stale: the model is built.
        worker_model::store_override(&test.db, "W004", importers::Fruit::Cherry, Some(0), "test").await.expect("override");
        let with_override = worker_model::for_plan_date(&test.db, tomorrow).await.expect("serve");
        assert_eq!(with_override, worker_model::build(&test.db, &params, Some(tomorrow)).await.expect("build"));
        assert_ne!(with_override, stored);
    }
}

db_test! {
    async fn the_overview_links_the_latest_plan_and_offers_to_plan_a_day_without_one(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let empty = page(&app, &manager, "/").await;
        let first = generate(&app, &manager, &[("method", "rr3")]).await;
        manager.post(app.url(&format!("/plans/{first}/publish"))).send().await.expect("publish");
        let draft = generate(&app, &manager, &[("method", "rr1")]).await;

        let overview = page(&app, &manager, "/").await;
        let stats: Value = manager.get(app.url("/api/v1/stats")).send().await.expect("GET").json().await.expect("JSON");

        let tomorrow = chrono::Local::now().date_naive().succ_opt().expect("a tomorrow");
        assert!(empty.contains("no plans yet"), "{empty}");
        assert!(overview.contains(&format!("<a href=\"/plans/{first}\" id=\"latest-plan\">published</a>")), "{overview}");
        assert!(!overview.contains(&format!("href=\"/plans/{draft}\"")), "the date's draft is shown over its published plan");
        assert!(overview.contains(&format!("<a href=\"/plan/{tomorrow}\" id=\"tomorrow-plan\">plan it</a>")), "{overview}");
        assert_eq!(stats["latest_plan"]["plan_id"], first);
        assert_eq!(stats["latest_plan"]["status"], "published");
        assert_eq!(stats["tomorrow"]["plan_id"], Value::Null);
    }
}

db_test! {
    async fn the_date_picker_suggests_the_first_day_after_the_check_ins_with_yields_and_no_published_plan(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let suggested = format!("value=\"{DATE}\"");
        let tomorrow = (chrono::Utc::now().date_naive() + chrono::Duration::days(1)).to_string();

        let before = page(&app, &manager, "/plan").await;
        let draft = generate(&app, &manager, &[("method", "rr3")]).await;
        let with_draft = page(&app, &manager, "/plan").await;
        manager.post(app.url(&format!("/plans/{draft}/publish"))).send().await.expect("publish");
        let published = page(&app, &manager, "/plan").await;

        assert!(before.contains(&suggested), "the season's next day with yields is suggested: {before}");
        assert!(with_draft.contains(&suggested), "a draft leaves the day to plan");
        assert!(!published.contains(&suggested), "a published day is not suggested again");
        assert!(published.contains(&format!("value=\"{tomorrow}\"")), "with no day left, tomorrow: {published}");
    }
}

db_test! {
    async fn the_audit_trail_says_who_imported_planned_moved_published_and_changed_a_level(test: TestDb) {
        import_season_before_tomorrow(&test);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let id = generate(&app, &manager, &[("method", "rr3")]).await;
        let worker = members(&plan_json(&app, &manager, id).await["teams"][0])[0].clone();
        let post = |path: String, form: Vec<(&'static str, String)>| manager.post(app.url(&path)).form(&form).send();
        let move_form = || vec![("worker", worker.clone()), ("to", "1".to_owned())];

        let moved = post(format!("/plans/{id}/move"), move_form()).await.expect("POST move");
        let refused = post(format!("/plans/{id}/move"), move_form()).await.expect("POST move");
        let published = post(format!("/plans/{id}/publish"), Vec::new()).await.expect("POST publish");
        let again = post(format!("/plans/{id}/publish"), Vec::new()).await.expect("POST publish");
        let level = post(format!("/workers/{worker}/levels"), vec![("fruit", "strawberry".into()), ("level", "0".into())]).await.expect("POST level");

        assert_eq!(moved.status(), StatusCode::SEE_OTHER);
        assert_eq!(refused.status(), StatusCode::BAD_REQUEST);
        assert_eq!(published.status(), StatusCode::SEE_OTHER);
        assert_eq!(again.status(), StatusCode::SEE_OTHER);
        assert_eq!(level.status(), StatusCode::SEE_OTHER);
        let shown = page(&app, &manager, &format!("/plans/{id}")).await;
        assert!(shown.contains(&format!("<strong>boss</strong> · Planned: planned {DATE} with")), "{shown}");
        assert!(shown.contains(&format!("<strong>boss</strong> · Moved: moved {worker} from ")), "{shown}");
        assert!(shown.contains(&format!("<strong>boss</strong> · Published: published plan #{id} of {DATE}")), "{shown}");
        let (for_plan, levels, imports, imported_by_cli): (i64, i64, i64, i64) = on_pool!(&test.db, pool => {
            sqlx::query_as(
                "SELECT (SELECT COUNT(*) FROM audit_events WHERE subject = $1),
                        (SELECT COUNT(*) FROM audit_events WHERE action = 'level' AND login = 'boss' AND subject = $2),
                        (SELECT COUNT(*) FROM imports),
                        (SELECT COUNT(*) FROM audit_events WHERE action = 'import' AND login LIKE 'cli%')",
            )
            .bind(format!("plan:{id}"))
            .bind(format!("worker:{worker}"))
            .fetch_one(pool)
            .await
            .expect("counts")
        });
        assert_eq!(for_plan, 3, "a refused move or a second publish was recorded");
        assert_eq!(levels, 1);
        assert_eq!(imported_by_cli, imports, "an import without its event");
        let import = page(&app, &manager, "/imports/1").await;
        assert!(import.contains("</strong> · Imported: "), "{import}");
        let people = page(&app, &manager, "/people").await;
        assert!(people.contains(&format!("Changed a level: set {worker}&#39;s level at strawberry to 0")), "{people}");
    }
}
