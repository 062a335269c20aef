//! `harvest sample-data` as a user runs it.

use crate::util::{files_under, harvest_in};

/// A small season, so the tests stay fast.
const SMALL: [&str; 10] = [
    "--workers",
    "40",
    "--fields",
    "6",
    "--team-leaders",
    "3",
    "--days",
    "14",
    "--xlsx-weeks",
    "1",
];

fn sample_data(dir: &std::path::Path, out: &str, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["sample-data", "--out", out];
    args.extend(SMALL);
    args.extend(extra);
    harvest_in(dir, &args)
}

#[test]
fn the_same_seed_twice_writes_byte_identical_files() {
    let tmp = tempfile::tempdir().unwrap();
    for out in ["a", "b"] {
        let run = sample_data(tmp.path(), out, &["--seed", "1"]);
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
    }
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let files = files_under(&a);
    assert_eq!(files, files_under(&b));
    // fields, 14 days × (check-ins + yields + timesheet), the last day's morning push, 3 weekly
    // lists, the XLSX, 7 truth files.
    assert_eq!(files.len(), 1 + 3 * 14 + 1 + 3 + 1 + 7, "{files:?}");
    assert!(
        files.iter().any(|f| f == "checkins_2026-05-19_morning.csv"),
        "{files:?}"
    );
    for file in &files {
        let one = std::fs::read(a.join(file)).unwrap();
        let two = std::fs::read(b.join(file)).unwrap();
        assert!(one == two, "{file} differs between two runs with seed 1");
    }
}

#[test]
fn another_seed_writes_other_check_ins() {
    let tmp = tempfile::tempdir().unwrap();
    for (out, seed) in [("a", "1"), ("b", "2")] {
        assert!(
            sample_data(tmp.path(), out, &["--seed", seed])
                .status
                .success()
        );
    }
    let day = "checkins_2026-05-04.csv";
    let one = std::fs::read(tmp.path().join("a").join(day)).unwrap();
    let two = std::fs::read(tmp.path().join("b").join(day)).unwrap();
    assert_ne!(one, two);
}

#[test]
fn the_json_summary_counts_files_and_rows_per_kind() {
    let tmp = tempfile::tempdir().unwrap();
    let run = sample_data(tmp.path(), "out", &["--json"]);
    assert!(run.status.success());
    let summary: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    assert_eq!(summary["files_written"], 1 + 3 * 14 + 1 + 3 + 1 + 7);
    assert!(summary["rows"]["timesheets"].as_u64().unwrap() > 0);
    assert_eq!(summary["rows"]["fields"], 6);
    let check_ins = summary["rows"]["check_ins"].as_u64().unwrap();
    let lines: usize = files_under(&tmp.path().join("out"))
        .iter()
        .filter(|f| f.starts_with("checkins_"))
        .map(|f| {
            let text = std::fs::read_to_string(tmp.path().join("out").join(f)).unwrap();
            text.lines().count() - 1
        })
        .sum();
    assert_eq!(check_ins, lines as u64);
    assert!(summary["rows"]["check_ins_xlsx"].as_u64().unwrap() < check_ins);
}

#[test]
fn fewer_fields_than_team_leaders_fail_with_a_clear_message() {
    let tmp = tempfile::tempdir().unwrap();
    let run = harvest_in(
        tmp.path(),
        &[
            "sample-data",
            "--out",
            "out",
            "--fields",
            "4",
            "--team-leaders",
            "8",
        ],
    );
    assert_eq!(run.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("--fields (4) must be at least --team-leaders (8)"),
        "{stderr}"
    );
    assert!(!tmp.path().join("out").exists());
}

#[test]
fn a_folder_with_files_is_left_alone_unless_forced() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::create_dir(tmp.path().join("out")).unwrap();
    std::fs::write(tmp.path().join("out").join("notes.txt"), "mine").unwrap();
    let refused = sample_data(tmp.path(), "out", &[]);
    assert_eq!(refused.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--force"));
    assert!(!tmp.path().join("out").join("fields.csv").exists());
    let forced = sample_data(tmp.path(), "out", &["--force"]);
    assert!(forced.status.success());
    assert!(tmp.path().join("out").join("fields.csv").exists());
    assert!(tmp.path().join("out").join("notes.txt").exists());
}

#[test]
fn the_text_summary_names_the_folder_and_the_check_ins() {
    let tmp = tempfile::tempdir().unwrap();
    let run = sample_data(tmp.path(), "season", &[]);
    assert!(run.status.success());
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(stdout.contains("season"), "{stdout}");
    assert!(stdout.contains("check-in CSVs"), "{stdout}");
}
