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
