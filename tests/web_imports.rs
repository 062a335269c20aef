//! The Imports page and `POST /api/v1/imports` over real HTTP, on both backends: reports
//! with rejects, re-uploads, size limits, and the API's JSON against `harvest import --json`.

use harvest::db::users::Role;
use harvest::web::WebConfig;
use reqwest::multipart::{Form, Part};
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::util::{TestDb, harvest, import_is_writing, write_big_check_ins};
use crate::web::TestApp;

/// A day of check-ins with two bad rows: row 4 (a negative weight) and row 5 (no worker).
const DAY: &str = "WorkerID,FieldID,Weight,Date,Time\n\
                   001,F0,4000,2026-05-04,07:00:00\n\
                   001,F0,3900,2026-05-04,07:20:00\n\
                   002,F0,-400,2026-05-04,07:05:00\n\
                   ,F0,4000,2026-05-04,07:06:00\n";

const ESTIMATES: &str = "Date,FieldID,EstimatedYieldKg,TeamLeader\n2026-05-05,F0,850,Ivana\n";

fn file(name: &str, text: &str) -> Part {
    Part::bytes(text.as_bytes().to_vec()).file_name(name.to_owned())
}

async fn upload(app: &TestApp, client: &Client, form: Form) -> (StatusCode, String) {
    let response = client
        .post(app.url("/imports"))
        .multipart(form)
        .send()
        .await
        .expect("POST /imports");
    (response.status(), response.text().await.expect("body"))
}

async fn same_backend(test: &TestDb) -> TestDb {
    match test.db.backend() {
        harvest::db::Backend::Sqlite => TestDb::sqlite().await,
        harvest::db::Backend::Postgres => TestDb::postgres().await,
    }
}

db_test! {
    async fn uploading_a_day_with_bad_rows_shows_each_reject_with_its_row_and_reason(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let form = Form::new()
            .part("files", file("checkins_2026-05-04.csv", DAY))
            .part("files", file("estimates_2026-05-05.csv", ESTIMATES))
            .text("kind", "auto");

        let (status, page) = upload(&app, &manager, form).await;

        assert_eq!(status, StatusCode::OK, "{page}");
        assert!(page.contains("<h3>checkins_2026-05-04.csv</h3>"), "{page}");
        assert!(page.contains("<h3>estimates_2026-05-05.csv</h3>"), "{page}");
        assert!(page.contains("<strong>2 rejected</strong>"), "{page}");
        assert!(page.contains("<td class=\"num\">4</td><td>weight -400 g is not positive</td>"), "{page}");
        assert!(page.contains("<td class=\"num\">5</td><td>no worker id</td>"), "{page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 2);
        assert_eq!(app.count("SELECT COUNT(*) FROM yield_estimates").await, 1);

        let imports = manager.get(app.url("/imports")).send().await.expect("GET").text().await.expect("body");
        assert!(imports.contains("<td>checkins_2026-05-04.csv</td>"), "history: {imports}");
        let id = app.count("SELECT MIN(id) FROM imports").await;
        let detail = manager.get(app.url(&format!("/imports/{id}"))).send().await.expect("GET");
        assert_eq!(detail.status(), StatusCode::OK);
        let detail = detail.text().await.expect("body");
        assert!(detail.contains("<td class=\"num\">4</td><td>weight -400 g is not positive</td>"), "{detail}");
    }
}

db_test! {
    async fn uploading_the_same_file_again_changes_nothing(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        upload(&app, &manager, Form::new().part("files", file("day.csv", DAY))).await;

        let (status, page) = upload(&app, &manager, Form::new().part("files", file("day-again.csv", DAY))).await;

        assert_eq!(status, StatusCode::OK);
        assert!(page.contains("Already imported"), "{page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 2);
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 1);
    }
}

db_test! {
    async fn an_upload_without_a_file_is_told_so_next_to_the_file_field(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        // A browser sends an empty, unnamed part for a file input left blank.
        let form = Form::new().part("files", file("", "")).text("kind", "auto");

        let (status, page) = upload(&app, &manager, form).await;

        assert_eq!(status, StatusCode::BAD_REQUEST);
        assert!(page.contains("<p class=\"field-error\" id=\"files-error\">Choose at least one file to import.</p>"), "{page}");
        assert!(page.contains("aria-invalid=\"true\""), "{page}");
    }
}

db_test! {
    async fn a_file_that_is_not_a_table_is_reported_and_the_others_still_import(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let form = Form::new()
            .part("files", Part::bytes(vec![0u8, 159, 146, 150, 0, 1]).file_name("scan.bin"))
            .part("files", file("day.csv", DAY));

        let (status, page) = upload(&app, &manager, form).await;

        assert_eq!(status, StatusCode::OK);
        assert!(page.contains("<article class=\"report failed\">\n  <h3>scan.bin</h3>"), "{page}");
        assert!(page.contains("Not imported:"), "{page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 2);
    }
}

db_test! {
    async fn an_oversized_upload_gets_413_and_stores_nothing(test: TestDb) {
        let config = WebConfig { max_upload_bytes: 16 * 1024, ..WebConfig::default() };
        let app = TestApp::spawn_with(&test, config).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        let mut big = String::from("WorkerID,FieldID,Weight,Date,Time\n");
        for i in 0..2000 {
            big.push_str(&format!("{:03},F0,4000,2026-05-04,07:{:02}:{:02}\n", i % 50, i / 60 % 60, i % 60));
        }
        assert!(big.len() > 16 * 1024);
        // A small first file is not imported either: nothing is read before the whole body is.
        let form = Form::new().part("files", file("small.csv", DAY)).part("files", file("big.csv", &big));

        let (status, page) = upload(&app, &manager, form).await;
        let api = Client::new()
            .post(app.url("/api/v1/imports?name=big.csv"))
            .bearer_auth(&token)
            .body(big.clone())
            .send()
            .await
            .expect("POST");

        assert_eq!(status, StatusCode::PAYLOAD_TOO_LARGE, "{page}");
        assert!(page.contains("larger than the limit"), "{page}");
        assert_eq!(api.status(), StatusCode::PAYLOAD_TOO_LARGE);
        let body: serde_json::Value = api.json().await.expect("JSON");
        assert!(body["error"].as_str().is_some_and(|e| e.contains("nothing was stored")), "{body}");
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 0);
    }
}

db_test! {
    async fn a_form_larger_than_the_small_limit_is_refused_on_a_page_that_is_not_an_upload(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let response = app.browser()
            .post(app.url("/login"))
            .form(&[("login", "x"), ("password", &"p".repeat(harvest::web::SMALL_BODY_BYTES + 1))])
            .send()
            .await
            .expect("POST /login");

        assert_eq!(response.status(), StatusCode::PAYLOAD_TOO_LARGE);
    }
}

db_test! {
    async fn the_api_answers_a_raw_upload_with_the_same_json_as_the_command_line(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let token = app.api_token(Role::Manager).await;
        let cli_db = same_backend(&test).await;
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("checkins_2026-05-04.csv");
        std::fs::write(&path, DAY).expect("write the day");

        let response = Client::new()
            .post(app.url("/api/v1/imports?name=checkins_2026-05-04.csv"))
            .bearer_auth(&token)
            .body(DAY)
            .send()
            .await
            .expect("POST");
        let cli = harvest(&cli_db.url, &["import", "--json", path.to_str().expect("path")]);

        assert_eq!(response.status(), StatusCode::OK);
        let api: serde_json::Value = response.json().await.expect("JSON");
        let cli: serde_json::Value = serde_json::from_slice(&cli.stdout).expect("CLI JSON");
        assert_eq!(api, cli);
        assert_eq!(api["files"][0]["rejected"], 2);
        assert_eq!(api["files"][0]["rejects"][0]["row"], 4);
        assert_eq!(api["files"][0]["rejects"][0]["reason"], "weight -400 g is not positive");
    }
}

db_test! {
    async fn the_api_takes_multipart_files_a_name_header_and_re_uploads_harmlessly(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let token = app.api_token(Role::Manager).await;
        let client = Client::new();

        let multipart = client
            .post(app.url("/api/v1/imports"))
            .bearer_auth(&token)
            .multipart(Form::new().part("file", file("day.csv", DAY)).part("file", file("estimates.csv", ESTIMATES)))
            .send()
            .await
            .expect("POST multipart");
        let by_header = client
            .post(app.url("/api/v1/imports"))
            .bearer_auth(&token)
            .header("x-file-name", "again.csv")
            .body(DAY)
            .send()
            .await
            .expect("POST raw");

        assert_eq!(multipart.status(), StatusCode::OK);
        let first: serde_json::Value = multipart.json().await.expect("JSON");
        assert_eq!(first["files"][0]["kind"], "check_ins");
        assert_eq!(first["files"][1]["kind"], "yield_estimates");
        assert_eq!(by_header.status(), StatusCode::OK);
        let again: serde_json::Value = by_header.json().await.expect("JSON");
        assert_eq!(again["files"][0]["file"], "again.csv");
        assert_eq!(again["files"][0]["already_imported"], true);
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 2);
    }
}

db_test! {
    async fn the_api_refuses_a_nameless_body_and_reports_an_unreadable_file_with_422(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let token = app.api_token(Role::Manager).await;
        let client = Client::new();

        let nameless = client.post(app.url("/api/v1/imports")).bearer_auth(&token).body(DAY).send().await.expect("POST");
        let bad_kind = client
            .post(app.url("/api/v1/imports?name=day.csv&kind=pineapples"))
            .bearer_auth(&token)
            .body(DAY)
            .send()
            .await
            .expect("POST");
        let unreadable = client
            .post(app.url("/api/v1/imports?name=scan.bin"))
            .bearer_auth(&token)
            .body(vec![0u8, 159, 146, 150, 0, 1])
            .send()
            .await
            .expect("POST");

        assert_eq!(nameless.status(), StatusCode::BAD_REQUEST);
        let error: serde_json::Value = nameless.json().await.expect("JSON");
        assert!(error["error"].as_str().is_some_and(|e| e.contains("?name=")), "{error}");
        assert_eq!(bad_kind.status(), StatusCode::BAD_REQUEST);
        assert_eq!(unreadable.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let report: serde_json::Value = unreadable.json().await.expect("JSON");
        assert_eq!(report["files"][0]["file"], "scan.bin");
        assert!(report["files"][0]["error"].is_string(), "{report}");
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
    }
}

db_test! {
    async fn markup_in_a_rejected_row_is_shown_as_text(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let day = "WorkerID,FieldID,Weight,Date,Time\n<script>alert(1)</script>,F0,lots,2026-05-04,07:00:00\n";

        let (status, page) = upload(&app, &manager, Form::new().part("files", file("day.csv", day))).await;

        assert_eq!(status, StatusCode::OK);
        assert!(!page.contains("<script>alert(1)</script>"), "{page}");
        assert!(page.contains("&#60;script&#62;alert(1)&#60;/script&#62;"), "{page}");
    }
}

db_test! {
    async fn a_shutdown_signal_lets_the_running_upload_finish_its_import(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("checkins_2026-05-04.csv");
        write_big_check_ins(&path, 400_000);
        let body = std::fs::read(&path).expect("read the file");
        let token = {
            let app = TestApp::spawn(&test).await;
            app.api_token(Role::Manager).await
        };
        let (mut server, base) = crate::util::servers::harvest_serve(&test.url, std::process::Stdio::null());

        let upload = tokio::spawn(
            Client::new()
                .post(format!("{base}/api/v1/imports?name=checkins_2026-05-04.csv"))
                .bearer_auth(&token)
                .body(body)
                .send(),
        );
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
        while !import_is_writing(&test).await {
            assert!(std::time::Instant::now() < deadline, "the upload's import never started writing");
            assert!(!upload.is_finished(), "the import finished before the signal could be sent");
            tokio::time::sleep(std::time::Duration::from_millis(10)).await;
        }
        let terminated = std::process::Command::new("kill")
            .args(["-TERM", &server.id().to_string()])
            .status()
            .expect("send SIGTERM");
        let response = upload.await.expect("join").expect("the upload is answered");
        let status = response.status();
        let report: serde_json::Value = response.json().await.expect("JSON");
        let exit = server.wait().expect("the server exits");

        assert!(terminated.success());
        assert_eq!(status, StatusCode::OK, "{report}");
        assert_eq!(report["files"][0]["accepted"], 400_000, "{report}");
        assert!(exit.success(), "the server exited with {exit}");
        let stored: i64 = harvest::on_pool!(&test.db, pool => sqlx::query_scalar("SELECT COUNT(*) FROM check_ins").fetch_one(pool).await.expect("count"));
        assert_eq!(stored, 400_000);
    }
}

/// A packhouse export with a title above the header; row 5 has a negative weight.
const TITLED: &str = "Packhouse export 04/05/2026\n\n\
                      WorkerID,FieldID,Weight (kg),Date,Time\n\
                      001,F0,4.0,04/05/2026,07:00:00\n\
                      002,F0,-0.4,04/05/2026,07:05:00\n";

db_test! {
    async fn check_first_reports_what_was_guessed_and_stores_nothing(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let form = Form::new()
            .part("files", file("export.csv", TITLED))
            .text("kind", "auto")
            .text("encoding", "auto")
            .text("dry_run", "on");

        let (status, page) = upload(&app, &manager, form).await;

        assert_eq!(status, StatusCode::OK, "{page}");
        assert!(page.contains("Check — nothing was stored"), "{page}");
        assert!(page.contains("1 would be accepted"), "{page}");
        assert!(page.contains("<li>header on row 3 (1 row above it skipped): WorkerID, FieldID, Weight (kg), Date, Time</li>"), "{page}");
        assert!(page.contains("<li>text in UTF-8</li>"), "{page}");
        assert!(page.contains("<li>dates as DD/MM/YYYY (day first"), "{page}");
        assert!(page.contains("<li>weights in kg (named in the header)</li>"), "{page}");
        assert!(page.contains("<td class=\"num\">5</td><td>weight -0.4 kg is not positive</td>"), "{page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 0);

        let (_, imported) = upload(&app, &manager, Form::new().part("files", file("export.csv", TITLED))).await;
        assert!(imported.contains("<h2 id=\"report-heading\">Report</h2>"), "{imported}");
        assert!(imported.contains("<li>header on row 3"), "a title above the header is noted on an import too: {imported}");
        assert!(!imported.contains("<li>text in UTF-8</li>"), "{imported}");
        assert_eq!(app.count("SELECT COUNT(*) FROM check_ins").await, 1);
    }
}

db_test! {
    async fn the_encoding_chosen_on_the_page_reads_a_windows_1250_list_and_detection_says_what_it_assumed(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let list = b"WorkerID,Name,Available\nW7,Gabriela Wi\x9cniewska,yes\n".to_vec();
        let part = |bytes: Vec<u8>| Part::bytes(bytes).file_name("workers_week_2026-W19.csv");

        let (_, assumed) = upload(&app, &manager, Form::new().part("files", part(list.clone()))).await;
        let (status, chosen) = upload(
            &app,
            &manager,
            Form::new().part("files", part(list)).text("encoding", "Windows-1250").text("replace", "on"),
        )
        .await;

        assert!(assumed.contains("<li>text in Windows-1252, assumed: the file is not UTF-8"), "{assumed}");
        assert_eq!(status, StatusCode::OK, "{chosen}");
        assert!(chosen.contains("<option value=\"Windows-1250\" selected>"), "the choice is kept: {chosen}");
        let name: String = harvest::on_pool!(&test.db, pool => sqlx::query_scalar("SELECT name FROM workers WHERE id = 'W7'").fetch_one(pool).await.expect("name"));
        assert_eq!(name, "Gabriela Wiśniewska");

        let (bad, refused) = upload(&app, &manager, Form::new().part("files", file("w.csv", "x")).text("encoding", "ebcdic")).await;
        assert_eq!(bad, StatusCode::BAD_REQUEST);
        assert!(refused.contains("id=\"encoding-error\">Unknown encoding &#39;ebcdic&#39;"), "{refused}");
    }
}

db_test! {
    async fn the_history_lists_the_latest_25_imports_and_pages_back_to_older_ones(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        crate::util::add_empty_imports(&test.db, 30).await;
        let rows = |page: &str| page.matches("<td><a href=\"/imports/").count();

        let newest = manager.get(app.url("/imports")).send().await.expect("GET").text().await.expect("body");
        let oldest_shown = app.count("SELECT MIN(id) FROM (SELECT id FROM imports ORDER BY id DESC LIMIT 25) AS newest").await;
        let older_link = format!("<a href=\"/imports?before={oldest_shown}#history\" rel=\"next\">Older imports</a>");
        let older = manager.get(app.url(&format!("/imports?before={oldest_shown}"))).send().await.expect("GET").text().await.expect("body");

        assert_eq!(rows(&newest), 25);
        assert!(newest.contains("checkins_2026-05-30.csv") && !newest.contains("checkins_2026-05-05.csv"), "{newest}");
        assert!(newest.contains(&older_link), "{newest}");
        assert!(!newest.contains("Newest imports"), "{newest}");
        assert_eq!(rows(&older), 5);
        assert!(older.contains("checkins_2026-05-01.csv"), "{older}");
        assert!(older.contains("<a href=\"/imports#history\">Newest imports</a>"), "{older}");
        assert!(!older.contains("Older imports"), "{older}");
        assert!(newest.contains("<td class=\"when\">"), "{newest}");
    }
}
