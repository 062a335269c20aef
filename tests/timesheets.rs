//! `harvest import` of a time clock's export (issue 26's hours): spells stored per worker and
//! day, every bad row refused with its reason and the rest kept, idempotent and `--replace`-able,
//! on both backends.

use std::path::Path;

use harvest::on_pool;

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write test file");
    path.display().to_string()
}

fn report(output: &std::process::Output) -> serde_json::Value {
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    json["files"][0].clone()
}

async fn spells(test: &TestDb) -> Vec<(String, i32, i32, i32)> {
    on_pool!(&test.db, pool => {
        sqlx::query_as(
            "SELECT worker_id, clock_in_s, clock_out_s, break_min FROM timesheet_spells
             ORDER BY worker_id, clock_in_s",
        )
        .fetch_all(pool)
        .await
        .expect("spells")
    })
}

const WORKERS: &str =
    "WorkerID,Name,Available\nW1,Ana Horvat,yes\nW2,Radu Popescu,yes\nW3,Olena Stan,yes\n";

db_test! {
    async fn a_timesheet_keeps_its_good_spells_and_refuses_each_bad_row_with_its_reason(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let workers = write(dir.path(), "workers_week_2026-W23.csv", WORKERS);
        run_ok(&test, &["import", &workers]);
        let sheet = write(dir.path(), "timesheet_2026-06-05.csv",
            "WorkerID,Name,Date,In,Out,BreakMin\n\
             W1,Ana Horvat,2026-06-05,06:00,12:30,30\n\
             W1,Ana Horvat,2026-06-05,13:00,15:00,0\n\
             W1,Ana Horvat,2026-06-05,14:30,16:00,0\n\
             W2,Radu Popescu,2026-06-05,05:00,14:00,0\n\
             W2,Radu Popescu,2026-06-05,14:30,22:30,0\n\
             W3,Olena Stan,2026-06-05,12:00,06:00,0\n\
             W9,Nobody,2026-06-05,06:00,14:00,0\n\
             W3,Olena Stan,2026-06-05,06:00,,0\n");

        let first = report(&harvest(&test.url, &["import", "--json", &sheet]));

        assert_eq!(first["kind"], "timesheets");
        assert_eq!((first["rows_read"].as_u64(), first["accepted"].as_u64(), first["rejected"].as_u64()),
            (Some(8), Some(3), Some(5)));
        let reasons: Vec<(u64, String)> = first["rejects"].as_array().expect("rejects").iter()
            .map(|r| (r["row"].as_u64().unwrap(), r["reason"].as_str().unwrap().to_owned()))
            .collect();
        let reason = |row: u64| reasons.iter().find(|(r, _)| *r == row).map(|(_, s)| s.clone()).unwrap_or_default();
        assert_eq!(reason(4), "worker W1's spell from 14:30 to 16:00 on 2026-06-05 overlaps the one \
            stored from 13:00 to 15:00; import with --replace to swap the day's spells");
        assert_eq!(reason(6), "worker W2's day on 2026-06-05 would be 17:00 long with the spell \
            from 14:30 to 22:30, more than 16 hours");
        assert_eq!(reason(7), "clock-out 6:00 is not after clock-in 12:00");
        assert_eq!(reason(8), "worker W9 is on no worker list or check-in: import the worker list first");
        assert!(reason(9).starts_with("no clock-out (forgotten?)"), "{}", reason(9));
        assert_eq!(spells(&test).await, [
            ("W1".to_owned(), 6 * 3600, 12 * 3600 + 1800, 30),
            ("W1".to_owned(), 13 * 3600, 15 * 3600, 0),
            ("W2".to_owned(), 5 * 3600, 14 * 3600, 0),
        ]);

        // The same spells again in another file are duplicates; the bad rows are refused again.
        let resent_text = std::fs::read_to_string(&sheet).unwrap() + "W3,Olena Stan,2026-06-05,06:00,07:00,0\n";
        let resent = write(dir.path(), "resent.csv", &resent_text);
        let again = report(&harvest(&test.url, &["import", "--json", &resent]));
        assert_eq!((again["accepted"].as_u64(), again["duplicates"].as_u64(), again["rejected"].as_u64()),
            (Some(1), Some(3), Some(5)));
        assert_eq!(spells(&test).await.len(), 4);
    }
}

db_test! {
    async fn a_corrected_timesheet_replaces_the_days_it_covers(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let workers = write(dir.path(), "workers_week_2026-W23.csv", WORKERS);
        run_ok(&test, &["import", &workers]);
        let sheet = write(dir.path(), "timesheet.csv",
            "Employee No,Date,Clock In,Clock Out,Unpaid Break\n\
             W1,2026-06-05,06:00,14:00,30\nW2,2026-06-06,06:00,13:00,0\n");
        let corrected = write(dir.path(), "timesheet-corrected.csv",
            "Employee No,Date,Clock In,Clock Out,Unpaid Break\nW1,2026-06-05,06:10,13:40,20\n");
        run_ok(&test, &["import", &sheet]);

        let without = harvest(&test.url, &["import", "--json", &corrected]);
        let with = harvest(&test.url, &["import", "--json", "--replace", &corrected]);

        assert_eq!(report(&without)["rejected"], 1, "an overlapping spell without --replace");
        let replaced = report(&with);
        assert_eq!((replaced["accepted"].as_u64(), replaced["replaced"].as_u64()), (Some(1), Some(1)));
        assert_eq!(spells(&test).await, [
            ("W1".to_owned(), 6 * 3600 + 600, 13 * 3600 + 2400, 20),
            ("W2".to_owned(), 6 * 3600, 13 * 3600, 0),
        ]);
    }
}

/// The hand-worked day of `pay`'s unit tests through the store: W1 clocked 6:00–12:30 with a
/// 30-minute break and picked 40 kg of strawberries; W2 has no timesheet and four trays from
/// 7:00 to 9:00 (estimated 6:30–9:00).
fn a_paid_day(dir: &Path) -> Vec<String> {
    let mut check_ins = String::from("WorkerID,FieldID,Weight,Date,Time\n");
    for tray in 0..10 {
        check_ins.push_str(&format!("W1,F1,4000,2025-06-09,07:{tray:02}\n"));
    }
    for time in ["07:00", "07:30", "08:00", "09:00"] {
        check_ins.push_str(&format!("W2,F1,4000,2025-06-09,{time}\n"));
    }
    vec![
        write(
            dir,
            "fields.csv",
            "FieldID,Name,Fruit,TeamLeader,Rows,RowLengthM,RowSpacingM,Stations\n\
            F1,North,strawberry,Dimitar Stan,10,100,1.5,\n",
        ),
        write(dir, "workers_week_2025-W24.csv", WORKERS),
        write(dir, "checkins_2025-06-09.csv", &check_ins),
        write(
            dir,
            "timesheet_2025-06-09.csv",
            "WorkerID,Date,In,Out,BreakMin\nW1,2025-06-09,06:00,12:30,30\n",
        ),
    ]
}

db_test! {
    async fn harvest_pay_tops_a_day_up_to_the_minimum_in_force_and_writes_the_payroll(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let mut import = vec!["import"];
        let files = a_paid_day(dir.path());
        import.extend(files.iter().map(String::as_str));
        run_ok(&test, &import);
        let csv = dir.path().join("payroll.csv");
        let csv_arg = csv.display().to_string();

        let json: serde_json::Value = serde_json::from_str(&run_ok(&test, &[
            "pay", "--from", "2025-06-09", "--to", "2025-06-09", "--period", "day", "--json", "--out", &csv_arg,
        ])).expect("JSON");

        let w1 = &json["workers"][0];
        assert_eq!((w1["worker_id"].as_str(), w1["name"].as_str()), (Some("W1"), Some("Ana Horvat")));
        assert_eq!((w1["hours"].as_f64(), w1["hours_estimated"].as_bool()), (Some(6.0), Some(false)));
        assert_eq!(w1["kg"]["strawberry"], 40.0);
        assert_eq!((w1["piece_pay"].as_str(), w1["minimum_pay"].as_str()), (Some("32.00"), Some("73.26")));
        assert_eq!((w1["topup"].as_str(), w1["total"].as_str()), (Some("41.26"), Some("73.26")));
        let w2 = &json["workers"][1];
        assert_eq!((w2["hours"].as_f64(), w2["hours_estimated"].as_bool()), (Some(2.5), Some(true)));
        assert_eq!(json["totals"]["total"], "103.79");
        assert_eq!(
            std::fs::read_to_string(&csv).expect("payroll"),
            "worker_id,name,period_start,hours,hours_estimated,hours_corrected,strawberry_kg,raspberry_kg,blackberry_kg,cherry_kg,piece_pay,minimum_pay,topup,total\n\
             W1,Ana Horvat,2025-06-09,6.00,no,no,40.000,0.000,0.000,0.000,32.00,73.26,41.26,73.26\n\
             W2,Radu Popescu,2025-06-09,2.50,yes,no,16.000,0.000,0.000,0.000,12.80,30.53,17.73,30.53\n\
             total,,,8.50,,,,,,,44.80,103.79,58.99,103.79\n"
        );
        let text = run_ok(&test, &["pay", "--from", "2025-06-09", "--to", "2025-06-09", "--assess", "period"]);
        assert!(text.contains("Top-up assessed per period; per spell £58.99, per day £58.99"), "{text}");
        let backwards = harvest(&test.url, &["pay", "--from", "2025-06-09", "--to", "2025-06-01"]);
        assert_eq!(backwards.status.code(), Some(1), "{}", String::from_utf8_lossy(&backwards.stderr));
    }
}

db_test! {
    async fn the_pay_page_its_csv_and_the_api_give_the_commands_payroll(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let mut import = vec!["import"];
        let files = a_paid_day(dir.path());
        import.extend(files.iter().map(String::as_str));
        run_ok(&test, &import);
        let csv = dir.path().join("payroll.csv");
        let cli_json = run_ok(&test, &["pay", "--from", "2025-06-09", "--to", "2025-06-09", "--period", "week",
            "--json", "--out", &csv.display().to_string()]);
        let app = crate::web::TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let query = "from=2025-06-09&to=2025-06-09&period=week&week_starts=mon&assess=day";

        let page = manager.get(app.url(&format!("/pay?{query}"))).send().await.expect("GET");
        let download = manager.get(app.url(&format!("/pay.csv?{query}"))).send().await.expect("GET");
        let token = app.api_token(harvest::db::users::Role::Manager).await;
        let api = reqwest::Client::new().get(app.url(&format!("/api/v1/pay?{query}")))
            .bearer_auth(&token).send().await.expect("GET");
        let backwards = manager.get(app.url("/pay?from=2025-06-09&to=2025-06-01")).send().await.expect("GET");

        assert_eq!(page.status(), reqwest::StatusCode::OK);
        let page = page.text().await.expect("page");
        assert!(page.contains("Ana Horvat <small class=\"worker-id\">W1</small>"), "{page}");
        assert!(page.contains("piece pay £44.80, top-up £58.99") && page.contains("per spell £58.99, per period £58.99"), "{page}");
        assert!(page.contains(&format!("href=\"/pay.csv?{}\"", query.replace('&', "&#38;"))), "{page}");
        assert!(page.contains(&format!("href=\"/pay.xlsx?{}\"", query.replace('&', "&#38;"))), "{page}");
        assert!(page.contains("2.50*"), "estimated hours are marked: {page}");
        // Fairness: W1 earned £32.00 in 6 h (£5.33 an hour), W2 £12.80 in 2.5 h (£5.12): the
        // average worker £5.23 an hour (522.5p, half up), against 120 % × £12.21 = £14.65.
        assert!(page.contains("<td class=\"num\">£5.23</td><td class=\"num\">£14.65</td><td><strong>below fair</strong>"), "{page}");
        assert_eq!(download.status(), reqwest::StatusCode::OK);
        assert_eq!(download.bytes().await.expect("CSV").as_ref(), std::fs::read(&csv).expect("payroll").as_slice());
        assert_eq!(api.status(), reqwest::StatusCode::OK);
        let api: serde_json::Value = api.json().await.expect("JSON");
        assert_eq!(api, serde_json::from_str::<serde_json::Value>(&cli_json).expect("CLI JSON"));
        let workbook = manager.get(app.url(&format!("/pay.xlsx?{query}"))).send().await.expect("GET");
        assert_eq!(workbook.status(), reqwest::StatusCode::OK);
        let bytes = workbook.bytes().await.expect("XLSX").to_vec();
        let mut book: calamine::Xlsx<_> = calamine::open_workbook_from_rs(std::io::Cursor::new(bytes)).expect("a workbook");
        let sheet = calamine::Reader::worksheet_range(&mut book, "payroll").expect("the payroll sheet");
        let cell = |r: u32, c: u32| sheet.get_value((r, c)).map(|v| v.to_string()).unwrap_or_default();
        assert_eq!((cell(0, 0), cell(1, 0), cell(1, 1)), ("worker_id".into(), "W1".into(), "Ana Horvat".into()));
        assert_eq!((cell(1, 10), cell(1, 12), cell(3, 0), cell(3, 13)), ("32".into(), "41.26".into(), "total".into(), "103.79".into()));
        assert_eq!(backwards.status(), reqwest::StatusCode::BAD_REQUEST);
        assert!(backwards.text().await.expect("page").contains("the last day 2025-06-01 is before the first 2025-06-09"));
    }
}

db_test! {
    async fn the_day_after_holds_a_day_against_its_plan_keeps_a_correction_and_shows_each_reader_theirs(test: TestDb) {
        const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
        const DAY: &str = "2026-06-05";
        run_ok(&test, &["import", SEASON]);
        let plan: serde_json::Value =
            serde_json::from_str(&run_ok(&test, &["plan", "--date", DAY, "--json"])).expect("JSON");
        let plan_id = plan["plan_id"].as_i64().expect("plan_id");
        let app = crate::web::TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let published = manager.post(app.url(&format!("/plans/{plan_id}/publish"))).send().await.expect("publish");
        assert!(published.status().is_success() || published.status().is_redirection());

        // The JSON, by token: every team of the plan, every tray of the day, the lines summed.
        let token = app.api_token(harvest::db::users::Role::Manager).await;
        let day: serde_json::Value = reqwest::Client::new()
            .get(app.url(&format!("/api/v1/day/{DAY}")))
            .bearer_auth(&token)
            .send()
            .await
            .expect("GET")
            .json()
            .await
            .expect("JSON");
        assert_eq!(day["plan"]["plan_id"], plan_id);
        assert_eq!(day["teams"].as_array().expect("teams").len(), plan["teams"].as_array().expect("teams").len());
        let trays: u64 = day["workers"].as_array().expect("workers").iter()
            .map(|w| w["trays"].as_object().expect("trays").values().map(|t| t.as_u64().expect("n")).sum::<u64>())
            .sum();
        let stored = app.count("SELECT COUNT(*) FROM check_ins WHERE date = '2026-06-05'").await;
        assert_eq!(trays as i64, stored, "every tray of the day is someone's");
        let picked: f64 = day["teams"].as_array().expect("teams").iter().map(|t| t["picked_kg"].as_f64().expect("kg")).sum();
        let field_kg: f64 = day["fields"].as_array().expect("fields").iter().map(|f| f["picked_kg"].as_f64().expect("kg")).sum();
        assert!((picked - field_kg).abs() < 1e-6 && picked > 0.0, "{picked} vs {field_kg}");
        let pence = |v: &serde_json::Value| (v.as_str().expect("money").parse::<f64>().expect("pounds") * 100.0).round() as i64;
        let lines: i64 = day["workers"].as_array().expect("workers").iter().map(|w| pence(&w["total"])).sum();
        assert_eq!(lines, pence(&day["totals"]["total"]), "the total is the sum of the lines");
        assert!(day["teams"][0]["planned_finish_s"].as_u64().is_some() && day["teams"][0]["actual_finish_s"].as_u64().is_some());

        // The page: the plan, the teams with their finishes, the charts.
        let page = manager.get(app.url(&format!("/day/{DAY}"))).send().await.expect("GET");
        assert_eq!(page.status(), reqwest::StatusCode::OK);
        let page = page.text().await.expect("page");
        assert!(page.contains(&format!("plan #{plan_id}")) && page.contains("the plan predicted £"), "{page}");
        assert!(page.contains("Planned and actual finish per team") && page.contains("Top-up per worker"), "both charts");
        let leader = day["teams"][0]["team_leader"].as_str().expect("leader").to_owned();
        assert!(page.contains(&leader));

        // A correction: refused when bad (nothing kept), kept when good, in pay and the audit.
        let worker = day["workers"][0]["worker_id"].as_str().expect("worker").to_owned();
        let bad = manager.post(app.url(&format!("/day/{DAY}/hours")))
            .form(&[("worker_id", worker.as_str()), ("paid", "seven hours"), ("reason", "")])
            .send().await.expect("POST");
        assert_eq!(bad.status(), reqwest::StatusCode::UNPROCESSABLE_ENTITY);
        assert!(bad.text().await.expect("page").contains("is not a time worked"));
        let unknown = manager.post(app.url(&format!("/day/{DAY}/hours")))
            .form(&[("worker_id", "NOBODY"), ("paid", "7:30"), ("reason", "")])
            .send().await.expect("POST");
        assert_eq!(unknown.status(), reqwest::StatusCode::UNPROCESSABLE_ENTITY);
        assert_eq!(app.count("SELECT COUNT(*) FROM hours_corrections").await, 0);
        let good = manager.post(app.url(&format!("/day/{DAY}/hours")))
            .form(&[("worker_id", worker.as_str()), ("paid", "7:30"), ("reason", "clocked out late")])
            .send().await.expect("POST");
        assert_eq!(good.status(), reqwest::StatusCode::SEE_OTHER);
        let pay: serde_json::Value = serde_json::from_str(&run_ok(&test, &["pay", "--from", DAY, "--to", DAY, "--period", "day", "--json"])).expect("JSON");
        let line = pay["workers"].as_array().expect("workers").iter().find(|w| w["worker_id"] == worker.as_str()).expect("their line").clone();
        assert_eq!((line["hours"].as_f64(), line["hours_corrected"].as_bool()), (Some(7.5), Some(true)));
        let shown = manager.get(app.url(&format!("/day/{DAY}"))).send().await.expect("GET").text().await.expect("page");
        assert!(shown.contains("clocked out late") && shown.contains("7.50†"), "the correction is shown");
        let removed = manager.post(app.url(&format!("/day/{DAY}/hours")))
            .form(&[("worker_id", worker.as_str()), ("action", "remove")])
            .send().await.expect("POST");
        assert_eq!(removed.status(), reqwest::StatusCode::SEE_OTHER);
        assert_eq!(app.count("SELECT COUNT(*) FROM hours_corrections").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM audit_events WHERE action = 'hours'").await, 2);

        // The worker's page has their pay history; the overview the season's top-up.
        let worker_page = manager.get(app.url(&format!("/workers/{worker}"))).send().await.expect("GET").text().await.expect("page");
        assert!(worker_page.contains("Pay this season") && worker_page.contains("id=\"pay-history-table\""), "{worker_page}");
        let overview = season_topup_worked_out(&app, &manager).await;
        let season: serde_json::Value = serde_json::from_str(&run_ok(&test, &["pay", "--from", "2026-05-04", "--to", "2026-06-06", "--json"])).expect("JSON");
        let topup = season["totals"]["topup"].as_str().expect("top-up");
        assert!(overview.contains(&format!("£{topup} this season")), "the overview's top-up is the season's payroll's: {topup}");
        assert!(overview.contains("href=\"/day/2026-06-06\""), "Yesterday links the latest day");

        // The team leader sees their team's latest day: people, kg and hours, no money.
        let leader_latest = serde_json::from_str::<serde_json::Value>(&manager
            .get(app.url("/api/v1/day/2026-06-06")).bearer_auth(&token).send().await.expect("GET").text().await.expect("JSON"))
            .expect("JSON");
        let name = leader_latest["teams"][0]["team_leader"].as_str().expect("leader").to_owned();
        let client = app.team_leader(&name).await;
        let theirs = client.get(app.url("/team/yesterday")).send().await.expect("GET");
        assert_eq!(theirs.status(), reqwest::StatusCode::OK);
        let theirs = theirs.text().await.expect("page");
        assert!(theirs.contains("id=\"yesterday-table\"") && theirs.contains("Saturday 6 June 2026"), "{theirs}");
        assert!(!theirs.contains('£'), "a team leader sees no pay: {theirs}");
        let refused = client.get(app.url(&format!("/day/{DAY}"))).send().await.expect("GET");
        assert_eq!(refused.status(), reqwest::StatusCode::FORBIDDEN, "the day after is the manager's");
    }
}

/// The overview once its season top-up is worked out (in the background, on the first look).
pub(crate) async fn season_topup_worked_out(
    app: &crate::web::TestApp,
    manager: &reqwest::Client,
) -> String {
    for _ in 0..200 {
        let page = manager
            .get(app.url("/"))
            .send()
            .await
            .expect("GET")
            .text()
            .await
            .expect("page");
        if page.contains(" this season (") {
            return page;
        }
        assert!(
            page.contains("being worked out") || page.contains("being worked in"),
            "{page}"
        );
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
    panic!("the season's top-up was not worked out in 20 s");
}
