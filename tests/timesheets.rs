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
            "worker_id,name,period_start,hours,hours_estimated,strawberry_kg,raspberry_kg,blackberry_kg,cherry_kg,piece_pay,minimum_pay,topup,total\n\
             W1,Ana Horvat,2025-06-09,6.00,no,40.000,0.000,0.000,0.000,32.00,73.26,41.26,73.26\n\
             W2,Radu Popescu,2025-06-09,2.50,yes,16.000,0.000,0.000,0.000,12.80,30.53,17.73,30.53\n\
             total,,,8.50,,,,,,44.80,103.79,58.99,103.79\n"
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
        assert_eq!((cell(1, 9), cell(1, 11), cell(3, 0), cell(3, 12)), ("32".into(), "41.26".into(), "total".into(), "103.79".into()));
        assert_eq!(backwards.status(), reqwest::StatusCode::BAD_REQUEST);
        assert!(backwards.text().await.expect("page").contains("the last day 2025-06-01 is before the first 2025-06-09"));
    }
}
