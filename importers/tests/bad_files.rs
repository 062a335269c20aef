//! Files that cannot be read at all fail with one line naming the file and the problem.

use importers::{FileProblem, Kind, ReadOptions};

use crate::util::*;

#[test]
fn a_missing_required_column_is_named_with_the_headers_found() {
    assert_eq!(
        file_error(
            "checkins.csv",
            "WorkerID,FieldID,Date,Time\n1,F0,2021-05-04,07:00\n"
        ),
        "checkins.csv: required column Weight is missing (found WorkerID, FieldID, Date, Time)"
    );
}

#[test]
fn several_missing_columns_are_named_together() {
    assert_eq!(
        file_error("checkins.csv", "WorkerID,FieldID,Date\n"),
        "checkins.csv: required columns Weight, Time are missing (found WorkerID, FieldID, Date)"
    );
}

#[test]
fn a_given_kind_checks_for_that_kinds_columns() {
    let options = ReadOptions {
        kind: Some(Kind::Fields),
        ..ReadOptions::default()
    };
    assert_eq!(
        file_error_with("f.csv", "FieldID,Name\n", &options),
        "f.csv: required columns Fruit, Rows, RowLengthM, RowSpacingM are missing (found FieldID, Name)"
    );
}

#[test]
fn an_empty_file_is_an_error() {
    assert_eq!(file_error("c.csv", ""), "c.csv: the file is empty");
    assert_eq!(
        file_error("c.csv", "\u{feff}\r\n  \n"),
        "c.csv: the file is empty"
    );
}

#[test]
fn binary_junk_is_not_a_table() {
    let junk: Vec<u8> = (0..4096u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8)
        .collect();
    assert_eq!(
        file_error("c.csv", junk),
        "c.csv: not a table: it holds binary data that is not a spreadsheet (CSV, XLSX, XLS or ODS)"
    );
    let mut png = b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR".to_vec();
    png.extend([0u8; 64]);
    assert!(
        file_error("photo.xlsx", png).starts_with("photo.xlsx: not a table: it holds binary data")
    );
}

#[test]
fn a_broken_workbook_says_which_format_it_looked_like() {
    let message = file_error(
        "checkins.xlsx",
        b"PK\x03\x04 this is no zip archive".to_vec(),
    );
    assert!(
        message.starts_with("checkins.xlsx: cannot be read as a XLSX workbook: "),
        "{message}"
    );
    let message = file_error(
        "old.xls",
        b"\xD0\xCF\x11\xE0\xA1\xB1\x1A\xE1 truncated".to_vec(),
    );
    assert!(
        message.starts_with("old.xls: cannot be read as a XLS workbook: "),
        "{message}"
    );
}

#[test]
fn prose_is_not_a_table() {
    assert_eq!(
        file_error("notes.txt", "Dear farmer,\nthe scale broke today.\n"),
        "notes.txt: not a table: the first row is the single cell 'Dear farmer', not a row of column headers"
    );
}

#[test]
fn headers_of_no_kind_ask_for_the_kind() {
    assert_eq!(
        file_error("export.csv", "Colour,Size\nred,3\n"),
        "export.csv: cannot tell whether this is check-ins, yield estimates, a worker list or \
         fields from its headers (found Colour, Size); give the kind"
    );
}

#[test]
fn a_worker_list_without_a_week_says_how_to_give_it() {
    assert_eq!(
        file_error("workers.csv", "WorkerID,Name,Available\n1,Ana,yes\n"),
        "workers.csv: a worker list needs its week: add a Week column, name the file \
         workers_week_YYYY-Www.csv, or give the week start"
    );
}

#[test]
fn a_file_where_no_row_maps_fails_with_what_its_likeliest_header_lacks() {
    assert_eq!(
        file_error(
            "day.csv",
            "Packhouse export 04/06/2021\nWorkerID,FieldID,Date,Time\n001,F0,2021-06-04,07:00\n"
        ),
        "day.csv: required column Weight is missing (found WorkerID, FieldID, Date, Time)"
    );
}

#[test]
fn two_headers_for_one_column_must_be_mapped() {
    assert_eq!(
        file_error("c.csv", "Worker,Picker,Field,Weight,Date,Time\n"),
        "c.csv: headers 'Worker' and 'Picker' both look like WorkerID; map one of them"
    );
}

#[test]
fn a_bad_column_map_is_named() {
    let unknown = ReadOptions {
        column_map: vec![("colour".into(), "Weight".into())],
        ..ReadOptions::default()
    };
    assert_eq!(
        file_error_with("c.csv", "Worker,Field,Weight,Date,Time\n", &unknown),
        "c.csv: the column map names 'colour', which is not a column we read"
    );
    let absent = ReadOptions {
        column_map: vec![("weight".into(), "Net".into())],
        ..ReadOptions::default()
    };
    assert_eq!(
        file_error_with("c.csv", "Worker,Field,Weight,Date,Time\n", &absent),
        "c.csv: the column map names header 'Net', which is not in the file (found Worker, Field, Weight, Date, Time)"
    );
}

#[test]
fn an_invalid_date_format_is_refused_before_reading() {
    let options = ReadOptions {
        date_format: Some("%Q".into()),
        ..ReadOptions::default()
    };
    assert_eq!(
        file_error_with("c.csv", "Worker,Field,Weight,Date,Time\n", &options),
        "c.csv: the date format '%Q' is not a valid chrono format"
    );
}

#[test]
fn a_file_that_does_not_exist_is_named() {
    let error = importers::open("/nonexistent/checkins.csv", &ReadOptions::default())
        .err()
        .unwrap();
    assert!(matches!(error.problem, FileProblem::Io(_)));
    assert!(
        error
            .to_string()
            .starts_with("checkins.csv: cannot be read: ")
    );
}

#[test]
fn every_file_error_is_one_line() {
    let cases: Vec<(&str, Vec<u8>)> = vec![
        ("a.csv", Vec::new()),
        ("b.csv", b"\0\0\0\x01\x02".to_vec()),
        ("c.csv", b"WorkerID,FieldID\n".to_vec()),
        ("d.xlsx", b"PK\x03\x04\n\n\n".to_vec()),
    ];
    for (name, bytes) in cases {
        let message = file_error(name, bytes);
        assert!(!message.contains('\n'), "{message}");
        assert!(message.starts_with(name), "{message}");
    }
}

#[test]
fn a_ten_megabyte_cell_is_cut_in_its_rows_reason_and_raw_text() {
    let mut file = String::from("WorkerID,FieldID,Weight,Date,Time\n");
    file.push_str(&format!(
        "W1,F1,{},2021-05-04,07:00\n",
        "9x".repeat(5_000_000)
    ));
    file.push_str("W2,F1,400,2021-05-04,07:01\n");
    let rows = read("checkins.csv", file).expect("a table");

    let rejects = rejects(&rows);
    assert_eq!(rejects.len(), 1);
    assert!(
        rejects[0].reason.len() < 400,
        "{} bytes",
        rejects[0].reason.len()
    );
    assert!(
        rejects[0].raw.len() < 2100,
        "{} bytes",
        rejects[0].raw.len()
    );
    assert!(
        rejects[0].raw.contains("characters in all"),
        "{}",
        &rejects[0].raw[..100]
    );
    assert_eq!(accepted(&rows).len(), 1, "the good row is kept");
}

#[test]
fn a_file_problem_repeating_a_huge_cell_is_cut() {
    let error = file_error("c.csv", format!("{}\n1\n", "A".repeat(1_000_000)));
    assert!(error.starts_with("c.csv: not a table"), "{}", &error[..80]);
    assert!(error.len() < 400, "{} bytes", error.len());
}

#[test]
fn a_nul_or_other_control_character_in_a_cell_rejects_its_row_saying_where() {
    // A few bad cells among good rows (a file of them, more than 1 % control bytes, is binary).
    let mut file = String::from(
        "WorkerID,Name,Available\nW1,Ana\0Horvat,yes\nW2,Bo\u{7},yes\nW3,Cleo\tTab,yes\n",
    );
    for i in 4..40 {
        file.push_str(&format!("W{i},Worker number {i},yes\n"));
    }
    let rows = read("workers_week_2021-W18.csv", file).expect("a table");

    let rejects = rejects(&rows);
    assert_eq!(
        rejects
            .iter()
            .map(|r| (r.row, r.reason.as_str()))
            .collect::<Vec<_>>(),
        [
            (
                2,
                "cell 2 holds the control character U+0000, which no value has"
            ),
            (
                3,
                "cell 2 holds the control character U+0007, which no value has"
            ),
        ]
    );
    assert_eq!(rejects[0].raw, "W1,Ana\\u{0}Horvat,yes", "no NUL is kept");
    assert_eq!(accepted(&rows).len(), 37);
}
