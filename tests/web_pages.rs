//! The Overview, Workers and Season review pages over real HTTP, on the committed sample
//! season, on both backends.

use harvest::db::worker_model;
use harvest::on_pool;
use reqwest::StatusCode;
use reqwest::header::LOCATION;

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};
use crate::web::TestApp;

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");

async fn import_season(test: &TestDb) {
    run_ok(test, &["import", SEASON]);
}

async fn get(client: &reqwest::Client, url: String) -> (StatusCode, String) {
    let response = client.get(url).send().await.expect("GET");
    let status = response.status();
    (status, response.text().await.expect("body"))
}

/// The worker ids of the table's rows, in order.
fn row_ids(page: &str) -> Vec<String> {
    page.split("<tr><td><a href=\"/workers/")
        .skip(1)
        .map(|rest| rest.split('"').next().expect("an id").to_owned())
        .collect()
}

db_test! {
    async fn the_overview_shows_the_season_and_the_warnings_that_need_a_person(test: TestDb) {
        import_season(&test).await;
        let dir = tempfile::tempdir().expect("temporary folder");
        let unknown = dir.path().join("late_checkins.csv");
        std::fs::write(
            &unknown,
            "WorkerID,FieldID,Weight,Date,Time\nW001,FX9,4000,2026-06-06,07:00:00\nW001,FX9,heavy,2026-06-06,07:10:00\n",
        )
        .expect("write");
        run_ok(&test, &["import", unknown.to_str().expect("path")]);
        let list = dir.path().join("workers_week_2026-W24.csv");
        std::fs::write(&list, "WorkerID,Name,Available\nW001,Taras Rashidova,yes\nW900,New Starter,yes\n").expect("write");
        run_ok(&test, &["import", "--kind", "workers", "--week", "2026-06-08", list.to_str().expect("path")]);
        let import_id = on_pool!(&test.db, pool => {
            sqlx::query_scalar::<_, i64>("SELECT id FROM imports WHERE file_name = 'late_checkins.csv'")
                .fetch_one(pool).await.expect("the import")
        });
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let (status, page) = get(&manager, app.url("/")).await;

        assert_eq!(status, StatusCode::OK);
        let workers = app.count("SELECT COUNT(*) FROM workers").await;
        assert!(page.contains(&format!("<a href=\"/workers\">{workers}</a>")), "{page}");
        assert!(page.contains("<dt>Fields</dt><dd>17</dd>"), "{page}");
        assert!(page.contains("(2026-05-04 – 2026-06-06)"), "{page}");
        assert!(page.contains("workers_week_2026-W24.csv"), "the last import: {page}");
        assert!(page.contains("Field <strong>FX9</strong>: its fruit is unknown"), "{page}");
        assert!(page.contains(&format!("<a href=\"/imports/{import_id}\">late_checkins.csv</a>: 1 rejected row waiting")), "{page}");
        assert!(page.contains("<a href=\"/workers/W900\">W900</a> is on the list of the week of 2026-06-08"), "{page}");
        assert!(!page.contains("<a href=\"/workers/W001\">W001</a> is on the list"), "W001 has data: {page}");
        assert!(page.contains("<svg") && page.contains("Fruit picked per day"), "the daily chart");
        assert!(page.contains("<dd class=\"plan-none\">none — <a href=\"/plan/"), "no plans: {page}");
        assert!(page.contains("id=\"tomorrow-plan\">plan it</a></dd>"), "no link to plan tomorrow: {page}");

        let stats: serde_json::Value = manager.get(app.url("/api/v1/stats")).send().await.expect("GET").json().await.expect("JSON");
        assert_eq!(stats["fields"], 17);
        assert_eq!(stats["fields_to_review"][0]["field_id"], "FX9");
        assert_eq!(stats["workers_without_data"], serde_json::json!(["W900"]));
        assert_eq!(stats["tables"][0]["table"], "workers");
        assert_eq!(stats["tables"][0]["rows"], workers);

        let text = run_ok(&test, &["status", "--today", "2026-06-05"]);
        assert!(text.contains("tomorrow's plan (2026-06-06): none"), "{text}");
        assert!(text.contains("warning: field FX9: its fruit is unknown"), "{text}");
        let json: serde_json::Value = serde_json::from_str(&run_ok(&test, &["status", "--json"])).expect("JSON");
        assert_eq!(json["workers_without_data"], stats["workers_without_data"]);
    }
}

db_test! {
    async fn sorting_and_filtering_the_workers_table_change_its_order_and_rows(test: TestDb) {
        import_season(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let fastest: Vec<String> = on_pool!(&test.db, pool => {
            sqlx::query_scalar(
                "SELECT worker_id FROM worker_skills WHERE fruit = 'strawberry' AND level >= 0
                 ORDER BY speed_g_per_s DESC, worker_id LIMIT 5",
            )
            .fetch_all(pool).await.expect("fastest")
        });
        let cherry_experts = app.count("SELECT COUNT(*) FROM worker_skills WHERE fruit = 'cherry' AND level >= 4").await;

        let (_, by_id) = get(&manager, app.url("/workers")).await;
        let (status, by_speed) = get(&manager, app.url("/workers?sort=strawberry_speed&dir=desc")).await;
        let (_, ascending) = get(&manager, app.url("/workers?sort=strawberry_speed&dir=asc")).await;
        let (_, searched) = get(&manager, app.url("/workers?q=w00")).await;
        let (_, experts) = get(&manager, app.url("/workers?fruit=cherry&min_level=4")).await;

        assert_eq!(status, StatusCode::OK);
        let all = row_ids(&by_id);
        assert_eq!(all.len() as i64, app.count("SELECT COUNT(*) FROM workers").await);
        let mut sorted = all.clone();
        sorted.sort();
        assert_eq!(all, sorted, "by id by default");
        assert_eq!(row_ids(&by_speed)[..5], fastest[..], "fastest strawberry pickers first");
        assert_ne!(row_ids(&ascending)[0], fastest[0]);
        assert!(by_speed.contains("aria-sort=\"descending\""), "the sorted column says so");
        assert!(by_speed.contains("href=\"/workers?sort=strawberry_speed&amp;dir=asc"), "its link turns the order round");
        assert_eq!(row_ids(&searched), ["W001", "W002", "W003", "W004", "W005", "W006", "W007", "W008", "W009"]);
        assert_eq!(row_ids(&experts).len() as i64, cherry_experts);
        assert!(cherry_experts > 0 && cherry_experts < all.len() as i64);

        let json: serde_json::Value = manager.get(app.url("/api/v1/workers?fruit=cherry&min_level=4")).send().await.expect("GET").json().await.expect("JSON");
        assert_eq!(json.as_array().expect("rows").len() as i64, cherry_experts);
        assert!(json[0]["fruits"][3]["level"].as_i64().expect("a level") >= 4);

        let (status, bad) = get(&manager, app.url("/workers?fruit=kiwi")).await;
        assert_eq!(status, StatusCode::UNPROCESSABLE_ENTITY);
        assert!(bad.contains("<p class=\"field-error\" id=\"fruit-error\">&#39;kiwi&#39; is not a fruit"), "{bad}");
    }
}

db_test! {
    async fn a_worker_page_shows_the_speed_per_day_as_a_chart_and_an_unknown_worker_is_404(test: TestDb) {
        import_season(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let (status, page) = get(&manager, app.url("/workers/W001")).await;
        let (missing, _) = get(&manager, app.url("/workers/NOBODY")).await;

        assert_eq!(status, StatusCode::OK);
        assert!(page.contains("<h1>Worker W001 · "), "{page}");
        assert!(page.contains("<svg") && page.contains("Picking speed per day"), "{page}");
        assert!(page.matches("<circle").count() >= 2, "a point per measured day");
        for fruit in ["strawberry", "raspberry", "blackberry", "cherry"] {
            assert!(page.contains(&format!("<label for=\"level-{fruit}\">")), "{fruit}");
        }
        assert_eq!(missing, StatusCode::NOT_FOUND);
    }
}

/// The level cell of `fruit` on a worker page.
fn level_cell(page: &str, fruit: &str) -> String {
    let row = page
        .split(&format!("<tr><th scope=\"row\">{fruit}</th>"))
        .nth(1)
        .expect("the fruit's row");
    let cell = row
        .split("<td class=\"num level\">")
        .nth(1)
        .expect("the level cell");
    cell.split("</td>").next().expect("cell end").to_owned()
}

db_test! {
    async fn an_override_from_the_form_changes_the_shown_level_and_survives_a_rebuild(test: TestDb) {
        import_season(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let (_, before) = get(&manager, app.url("/workers/W001")).await;
        let target = if level_cell(&before, "cherry").starts_with('5') { "0" } else { "5" };

        let saved = manager
            .post(app.url("/workers/W001/levels"))
            .form(&[("fruit", "cherry"), ("level", target)])
            .send()
            .await
            .expect("POST");

        assert_eq!(saved.status(), StatusCode::SEE_OTHER);
        assert_eq!(saved.headers()[LOCATION], "/workers/W001#levels");
        let (_, after) = get(&manager, app.url("/workers/W001")).await;
        assert_eq!(level_cell(&after, "cherry"), format!("{target} (set by manager)"));
        let stored = app.count("SELECT COUNT(*) FROM worker_skills WHERE worker_id = 'W001' AND fruit = 'cherry' AND overridden").await;
        assert_eq!(stored, 1, "the stored model reflects it");

        worker_model::rebuild(&test.db).await.expect("rebuild");
        let (_, rebuilt) = get(&manager, app.url("/workers/W001")).await;
        assert_eq!(level_cell(&rebuilt, "cherry"), format!("{target} (set by manager)"));

        let cleared = manager
            .post(app.url("/workers/W001/levels"))
            .form(&[("fruit", "cherry"), ("level", "model")])
            .send()
            .await
            .expect("POST");
        assert_eq!(cleared.status(), StatusCode::SEE_OTHER);
        let (_, back) = get(&manager, app.url("/workers/W001")).await;
        assert_eq!(level_cell(&back, "cherry"), level_cell(&before, "cherry"));
    }
}

db_test! {
    async fn a_bad_override_is_reported_beside_its_field_and_changes_nothing(test: TestDb) {
        import_season(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let response = manager
            .post(app.url("/workers/W001/levels"))
            .form(&[("fruit", "raspberry"), ("level", "9")])
            .send()
            .await
            .expect("POST");

        assert_eq!(response.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let page = response.text().await.expect("body");
        assert!(
            page.contains("<p class=\"field-error\" id=\"level-raspberry-error\">Choose a level from 0 to 5"),
            "{page}"
        );
        assert!(page.contains("aria-describedby=\"level-raspberry-error\""), "{page}");
        assert!(!page.contains("id=\"level-cherry-error\""));
        assert_eq!(app.count("SELECT COUNT(*) FROM expertise_overrides").await, 0);
    }
}

db_test! {
    async fn a_level_set_on_the_command_line_is_stored_and_a_bad_one_is_refused(test: TestDb) {
        import_season(&test).await;

        run_ok(&test, &["model", "--set-level", "W002:blackberry:1", "--fruit", "blackberry", "--json"]);
        let bad = harvest(&test.url, &["model", "--set-level", "W002:blackberry:8"]);
        let unknown = harvest(&test.url, &["model", "--set-level", "NOBODY:cherry:1"]);

        let stored = on_pool!(&test.db, pool => {
            sqlx::query_as::<_, (i32, bool)>("SELECT level, overridden FROM worker_skills WHERE worker_id = 'W002' AND fruit = 'blackberry'")
                .fetch_one(pool).await.expect("stored")
        });
        assert_eq!(stored, (1, true));
        assert_ne!(bad.status.code(), Some(0));
        assert!(String::from_utf8_lossy(&bad.stderr).contains("not a level from 0 to 5"));
        assert_ne!(unknown.status.code(), Some(0));
        assert_eq!(app_count(&test, "SELECT COUNT(*) FROM expertise_overrides").await, 1);

        run_ok(&test, &["model", "--clear-level", "W002:blackberry"]);
        assert_eq!(app_count(&test, "SELECT COUNT(*) FROM expertise_overrides").await, 0);
    }
}

async fn app_count(test: &TestDb, sql: &'static str) -> i64 {
    on_pool!(&test.db, pool => sqlx::query_scalar(sql).fetch_one(pool).await.expect("count"))
}

db_test! {
    async fn the_review_shows_progress_then_box_plots_with_the_kruskal_wallis_results(test: TestDb) {
        import_season(&test).await;
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        // A look starts nothing; the button's POST does.
        let (status, idle) = get(&manager, app.url("/review")).await;
        assert_eq!(status, StatusCode::OK);
        assert!(idle.contains("The season has not been reviewed yet") && !idle.contains("Replaying the season"), "{idle}");
        assert!(idle.contains("<form class=\"filters\" method=\"post\" action=\"/review\">"), "{idle}");
        let started = manager.post(app.url("/review")).form(&[("from", ""), ("to", "")]).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        assert_eq!(started.headers()[LOCATION], "/review?from=&to=", "the POST shows the range's page");
        let first = get(&manager, app.url("/review")).await.1;
        let running = first.contains("Replaying the season");
        assert!(running || first.contains("Kruskal–Wallis H ="), "{first}");
        if running {
            assert!(first.contains("id=\"review-progress\" data-jobs="), "{first}");
            assert!(first.contains("<a class=\"job-refresh\" href=\"\">Refresh</a>"), "{first}");
        }
        let mut page = first;
        // The page polls itself while the replay runs; so does the test (bounded, not timed).
        for _ in 0..600 {
            if !page.contains("Replaying the season") {
                break;
            }
            tokio::time::sleep(std::time::Duration::from_millis(500)).await;
            page = get(&manager, app.url("/review")).await.1;
        }
        assert!(!page.contains("data-jobs="), "finished: {page}");
        assert_eq!(page.matches("<svg").count(), 12, "five metrics and the gap to the best possible, two modes");
        assert_eq!(page.matches("<span class=\"kruskal-wallis\">Kruskal–Wallis H = ").count(), 12);
        // How good the plans are: each method's median gap, opt's days proven or not (issue 28).
        assert_eq!(page.matches("<table class=\"quality\">").count(), 2, "{page}");
        assert!(page.contains("<th scope=\"row\">OPT</th>") && page.contains("OPT day by day"), "{page}");
        assert!(page.contains("above the best possible (no allocation") || page.contains("Proven optimal"), "{page}");
        assert!(page.contains("Historic: 2026-05-04 – 2026-06-06") && page.contains("Live: "), "{page}");
        for method in ["actual", "rr0", "rr1", "rr2", "rr3", "opt"] {
            assert!(page.contains(&format!("{method}\n</text>")), "{method} labels a box");
        }

        let bad = manager.post(app.url("/review")).form(&[("from", "2026-06-01"), ("to", "2026-05-01")]).send().await.expect("POST");
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let bad = bad.text().await.expect("body");
        assert!(bad.contains("<p class=\"field-error\" id=\"to-error\">the last date must not be before the first"), "{bad}");
        // Another range not run yet keeps the last result shown, and a look still starts nothing.
        let (status, other) = get(&manager, app.url("/review?from=2026-05-04&to=2026-05-12")).await;
        assert_eq!(status, StatusCode::OK);
        assert!(other.contains("Not run for this range") && other.contains("Historic: 2026-05-04 – 2026-06-06"), "{other}");
        let short = manager.post(app.url("/review")).form(&[("from", "2026-05-04"), ("to", "2026-05-12")]).send().await.expect("POST");
        assert_eq!(short.headers()[LOCATION], "/review?from=2026-05-04&to=2026-05-12");
        let short = get(&manager, app.url("/review?from=2026-05-04&to=2026-05-12")).await.1;
        assert!(short.contains("Replaying the season") || short.contains("Historic: 2026-05-04 – 2026-05-12"), "{short}");
    }
}

db_test! {
    async fn a_review_without_yield_estimates_says_why_it_cannot_run(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let started = manager.post(app.url("/review")).form(&[("from", ""), ("to", "")]).send().await.expect("POST");
        assert_eq!(started.status(), StatusCode::SEE_OTHER);
        let mut page = get(&manager, app.url("/review")).await.1;
        for _ in 0..100 {
            if !page.contains("Replaying the season") {
                break;
            }
            tokio::time::sleep(std::time::Duration::from_millis(100)).await;
            page = get(&manager, app.url("/review")).await.1;
        }

        assert!(page.contains("The replay could not run: no yield estimates in that range"), "{page}");
        assert!(page.contains("“Run the review” tries again.") && page.contains("id=\"run-review\""), "{page}");
    }
}

/// No page reloads itself (WCAG 2.2.1): the pages follow their jobs in place (static/job.js),
/// and none of the templates they are rendered from has a meta refresh.
#[test]
fn no_template_reloads_its_page() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("templates");
    let mut looked = 0;
    for entry in std::fs::read_dir(&dir).expect("templates") {
        let path = entry.expect("entry").path();
        let text = std::fs::read_to_string(&path).expect("template");
        assert!(
            !text.to_lowercase().contains("http-equiv=\"refresh\""),
            "{} reloads itself",
            path.display()
        );
        looked += 1;
    }
    assert!(looked > 20, "only {looked} templates");
}
