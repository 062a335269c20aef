//! `harvest import` end to end: the real binary on a real database of either backend.

use std::path::Path;

use harvest::db::stats::table_counts;
use harvest::on_pool;

use crate::db_test;
use crate::util::{TestDb, harvest, import_caught_writing, run_ok, write_big_check_ins};

const HEADER: &str = "WorkerID,FieldID,Weight,Date,Time\n";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write test file");
    path.display().to_string()
}

fn json(output: &std::process::Output) -> serde_json::Value {
    serde_json::from_slice(&output.stdout).unwrap_or_else(|e| {
        panic!(
            "not JSON ({e}): {}\n{}",
            String::from_utf8_lossy(&output.stdout),
            String::from_utf8_lossy(&output.stderr)
        )
    })
}

async fn count(test: &TestDb, sql: &'static str) -> i64 {
    on_pool!(&test.db, pool => sqlx::query_scalar(sql).fetch_one(pool).await.expect("count"))
}

async fn name_of(test: &TestDb, worker: &str) -> Option<String> {
    on_pool!(&test.db, pool => {
        sqlx::query_scalar("SELECT name FROM workers WHERE id = $1")
            .bind(worker)
            .fetch_one(pool)
            .await
            .expect("worker")
    })
}

/// A worker list as a Polish office's Excel saves it: Windows-1250, `ś` is byte 0x9C.
const POLISH_LIST: &[u8] = b"WorkerID,Name,Available\nW7,Gabriela Wi\x9cniewska,yes\n";

/// A packhouse export with a title above the header, kilograms and day-first dates; rows
/// 5 to 16 have negative weights.
fn titled_export() -> String {
    let mut text = String::from(
        "Packhouse export 04/06/2021\n\nPicker No,Block,Net Wt (kg),Scan Date,Scan Time\n001,F0,4.1,04/06/2021,07:00\n",
    );
    for minute in 0..12 {
        text.push_str(&format!("002,F0,-1,04/06/2021,08:{minute:02}\n"));
    }
    text
}

db_test! {
    async fn a_day_file_imports_with_its_rejects_and_a_rerun_changes_nothing(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = write(dir.path(), "checkins_2026-05-04.csv", &format!(
            "{HEADER}001,F0,4000,2026-05-04,07:00:00\n001,F0,3900,2026-05-04,07:20:00\n\
             002,F0,-400,2026-05-04,07:05:00\n,F0,4000,2026-05-04,07:06:00\n"
        ));

        let first = harvest(&test.url, &["import", "--json", &file]);
        let again = harvest(&test.url, &["import", "--json", &file]);

        assert_eq!(first.status.code(), Some(0), "{}", String::from_utf8_lossy(&first.stderr));
        let report = &json(&first)["files"][0];
        assert_eq!(report["kind"], "check_ins");
        assert_eq!(report["rows_read"], 4);
        assert_eq!(report["accepted"], 2);
        assert_eq!(report["rejected"], 2);
        assert_eq!(report["rejects"][0]["row"], 4);
        assert_eq!(report["rejects"][0]["reason"], "weight -400 g is not positive");
        assert_eq!(report["rejects"][1]["reason"], "no worker id");
        assert_eq!(again.status.code(), Some(0));
        assert_eq!(json(&again)["files"][0]["already_imported"], true);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins").await, 2);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM import_rejects").await, 2);
    }
}

db_test! {
    async fn the_same_rows_under_another_file_name_are_counted_as_duplicates(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let rows = format!("{HEADER}001,F0,4000,2026-05-04,07:00\n001,F0,3900,2026-05-04,07:20\n");
        let nightly = write(dir.path(), "nightly.csv", &rows);
        let resent = write(dir.path(), "resent.csv", &format!("{rows}002,F0,4100,2026-05-04,08:00\n"));

        harvest(&test.url, &["import", &nightly]);
        let output = harvest(&test.url, &["import", "--json", &resent]);

        let report = &json(&output)["files"][0];
        assert_eq!((report["accepted"].as_u64(), report["duplicates"].as_u64()), (Some(1), Some(2)));
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins").await, 3);
    }
}

db_test! {
    async fn replace_swaps_a_corrected_day(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let original = write(dir.path(), "day.csv", &format!(
            "{HEADER}001,F0,4000,2026-05-04,07:00\n001,F0,3900,2026-05-04,07:20\n002,F0,4000,2026-05-05,07:00\n"
        ));
        let corrected = write(dir.path(), "day-corrected.csv", &format!(
            "{HEADER}001,F0,4000,2026-05-04,07:00\n001,F0,3950,2026-05-04,07:20\n"
        ));

        harvest(&test.url, &["import", &original]);
        let output = harvest(&test.url, &["import", "--replace", "--json", &corrected]);

        let report = &json(&output)["files"][0];
        assert_eq!(report["replaced"], 2);
        assert_eq!(report["accepted"], 2);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins WHERE weight_g = 3950").await, 1);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins").await, 3, "the other day stays");
    }
}

db_test! {
    async fn a_bad_file_fails_in_one_line_and_writes_nothing(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let good = write(dir.path(), "good.csv", &format!("{HEADER}001,F0,4000,2026-05-04,07:00\n"));
        let missing = write(dir.path(), "no-weight.csv", "WorkerID,FieldID,Date,Time\n001,F0,2026-05-04,07:00\n");
        let binary = dir.path().join("scan.bin");
        std::fs::write(&binary, [0u8, 159, 146, 150, 0, 1, 2, 3]).expect("write binary");
        let before = table_counts(&test.db).await.expect("counts");

        let output = harvest(&test.url, &["import", &missing, binary.to_str().expect("path")]);

        assert_eq!(output.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&output.stderr);
        let lines: Vec<_> = stderr.lines().collect();
        assert_eq!(lines.len(), 2, "{stderr}");
        assert!(lines[0].starts_with("no-weight.csv: required column Weight is missing"), "{stderr}");
        assert!(lines[1].starts_with("scan.bin: not a table"), "{stderr}");
        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
        let ok = harvest(&test.url, &["import", &good]);
        assert_eq!(ok.status.code(), Some(0));
    }
}

db_test! {
    async fn a_folder_imports_fields_and_worker_lists_before_check_ins(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        write(dir.path(), "checkins_2026-05-04.csv", &format!("{HEADER}W1,F1,4000,2026-05-04,07:00\n"));
        write(dir.path(), "workers_week_2026-W19.csv", "WorkerID,Name,Available\nW1,Ana Pop,yes\n");
        write(dir.path(), "fields.csv",
            "FieldID,Name,Fruit,TeamLeader,Rows,RowLengthM,RowSpacingM,Stations\nF1,Top,strawberry,Ivana,20,100,1.6,10:-5\n");
        std::fs::create_dir(dir.path().join("archive")).expect("subfolder");
        write(&dir.path().join("archive"), "old.csv", &format!("{HEADER}W9,F9,4000,2020-05-04,07:00\n"));

        let output = harvest(&test.url, &["import", "--json", dir.path().to_str().expect("path")]);

        assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        let kinds: Vec<_> = json(&output)["files"].as_array().expect("files").iter()
            .map(|file| file["kind"].as_str().expect("kind").to_owned()).collect();
        assert_eq!(kinds, ["fields", "workers", "check_ins"]);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM fields WHERE needs_review").await, 0);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM workers WHERE id = 'W9'").await, 0, "subfolders are not imported");
    }
}

db_test! {
    async fn a_killed_import_leaves_the_database_as_it_was(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("big.csv");
        write_big_check_ins(&path, 600_000);
        let before = table_counts(&test.db).await.expect("counts");

        let mut child = import_caught_writing(&test, &path).await;
        child.kill().expect("kill the import");
        let status = child.wait().expect("wait for the import");

        assert!(!status.success(), "the import was not killed");
        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
    }
}

db_test! {
    async fn a_windows_1250_worker_list_is_stored_right_with_its_encoding(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("workers_week_2026-W19.csv");
        std::fs::write(&path, POLISH_LIST).expect("write the list");

        let output = harvest(&test.url, &["import", "--encoding", "windows-1250", "--json", path.to_str().expect("path")]);

        assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        let read_as = &json(&output)["files"][0]["read_as"];
        assert_eq!(read_as["encoding"], "Windows-1250");
        assert_eq!(read_as["encoding_source"], "given");
        assert_eq!(name_of(&test, "W7").await.as_deref(), Some("Gabriela Wiśniewska"));
    }
}

db_test! {
    async fn a_file_that_is_not_utf8_says_which_encoding_was_assumed_and_replace_corrects_it(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("workers_week_2026-W19.csv");
        std::fs::write(&path, POLISH_LIST).expect("write the list");
        let file = path.to_str().expect("path");

        let first = run_ok(&test, &["import", file]);
        let misread = name_of(&test, "W7").await;
        let again = run_ok(&test, &["import", "--encoding", "windows-1250", "--replace", file]);

        assert!(first.contains("text in Windows-1252, assumed: the file is not UTF-8"), "{first}");
        assert_eq!(misread.as_deref(), Some("Gabriela Wiœniewska"));
        assert!(!again.contains("assumed"), "{again}");
        assert_eq!(name_of(&test, "W7").await.as_deref(), Some("Gabriela Wiśniewska"));
        assert_eq!(count(&test, "SELECT COUNT(*) FROM availability").await, 1);
    }
}

db_test! {
    async fn a_utf16_file_with_a_byte_order_mark_imports(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let path = dir.path().join("checkins_2026-05-04.txt");
        let text = "WorkerID\tFieldID\tWeight\tDate\tTime\r\n001\tF0\t4000\t2026-05-04\t07:00\r\n002\tF0\t3900\t2026-05-04\t07:20\r\n";
        let bytes: Vec<u8> = [0xFF, 0xFE].into_iter().chain(text.encode_utf16().flat_map(u16::to_le_bytes)).collect();
        std::fs::write(&path, bytes).expect("write the file");

        let output = harvest(&test.url, &["import", "--json", path.to_str().expect("path")]);

        assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        let report = &json(&output)["files"][0];
        assert_eq!(report["accepted"], 2);
        assert_eq!(report["read_as"]["encoding"], "UTF-16LE");
        assert_eq!(report["read_as"]["encoding_source"], "byte_order_mark");
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins").await, 2);
    }
}

db_test! {
    async fn a_dry_run_reports_its_guesses_and_the_first_rejects_and_stores_nothing(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = write(dir.path(), "export.csv", &titled_export());
        let before = table_counts(&test.db).await.expect("counts");

        let text = run_ok(&test, &["import", "--dry-run", &file]);
        let as_json = json(&harvest(&test.url, &["import", "--dry-run", "--json", &file]));

        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "export.csv: 13 rows of check_ins read, 1 would accept, 0 duplicates, 12 rejected", "{text}");
        assert_eq!(lines[1], "  header on row 3 (1 row above it skipped): Picker No, Block, Net Wt (kg), Scan Date, Scan Time");
        assert_eq!(lines[2], "  text in UTF-8");
        assert!(lines[3].starts_with("  dates as DD/MM/YYYY (day first"), "{text}");
        assert_eq!(lines[4], "  weights in kg (named in the header)");
        assert_eq!(lines[5], "  row 5: weight -1 kg is not positive");
        assert_eq!(lines.iter().filter(|line| line.starts_with("  row ")).count(), 10, "{text}");
        assert!(text.contains("  … and 2 more rejected rows"), "{text}");
        assert_eq!(lines.last().copied(), Some("  nothing was stored (dry run)"));
        let report = &as_json["files"][0];
        assert_eq!(report["import_id"], serde_json::Value::Null);
        assert_eq!(report["read_as"]["header_row"], 3);
        assert_eq!(report["read_as"]["date_forms"], serde_json::json!(["day_first"]));
        assert_eq!(report["read_as"]["weight_unit"], "kg");
        assert_eq!(report["rejects"].as_array().map(Vec::len), Some(12));
    }
}

db_test! {
    async fn a_file_with_a_title_imports_and_says_which_row_was_its_header(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = write(dir.path(), "export.csv", &titled_export());

        let text = run_ok(&test, &["import", &file]);

        assert!(text.contains("  header on row 3 (1 row above it skipped)"), "{text}");
        assert!(!text.contains("text in UTF-8"), "an import notes only what needs a look: {text}");
        assert_eq!(count(&test, "SELECT COUNT(*) FROM check_ins WHERE weight_g = 4100").await, 1);
        assert_eq!(count(&test, "SELECT COUNT(*) FROM import_rejects WHERE row_number = 5").await, 1);
    }
}

db_test! {
    async fn a_file_where_no_row_maps_fails_as_a_whole(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let file = write(dir.path(), "export.csv", "Packhouse export\n\nPicker,Block,Scan Date,Scan Time\n001,F0,2026-05-04,07:00\n");
        let before = table_counts(&test.db).await.expect("counts");

        let output = harvest(&test.url, &["import", &file]);

        assert_eq!(output.status.code(), Some(1));
        assert_eq!(
            String::from_utf8_lossy(&output.stderr).trim(),
            "export.csv: required column Weight is missing (found Picker, Block, Scan Date, Scan Time)"
        );
        assert_eq!(table_counts(&test.db).await.expect("counts"), before);
    }
}
