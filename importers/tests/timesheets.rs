//! A time clock's export: one spell a row, each bad row rejected with its reason.

use importers::{Kind, Record, TimesheetSpell};

use crate::util::*;

fn spell(
    worker: &str,
    date: chrono::NaiveDate,
    clock_in_s: u32,
    clock_out_s: u32,
    break_min: u32,
) -> Record {
    Record::Timesheet(TimesheetSpell {
        worker_id: worker.into(),
        date,
        clock_in_s,
        clock_out_s,
        break_min,
    })
}

#[test]
fn a_time_clocks_export_reads_as_spells_with_their_breaks() {
    let rows = read(
        "export.csv",
        "Employee No,Name,Date,Clock In,Clock Out,Unpaid Break\n\
         W001,Ana Horvat,2026-06-05,06:00,12:30,30\n\
         W001,Ana Horvat,2026-06-05,13:00,15:15,\n\
         W002,Radu Popescu,05/06/2026,5:55,11:40,15\n",
    )
    .unwrap();
    let day = ymd(2026, 6, 5);
    assert_eq!(
        accepted(&rows),
        [
            (2, spell("W001", day, hms(6, 0, 0), hms(12, 30, 0), 30)),
            (3, spell("W001", day, hms(13, 0, 0), hms(15, 15, 0), 0)),
            (4, spell("W002", day, hms(5, 55, 0), hms(11, 40, 0), 15)),
        ]
    );
    let Record::Timesheet(first) = &accepted(&rows)[0].1 else {
        unreachable!()
    };
    assert_eq!(first.paid_s(), 6 * 3600);
}

#[test]
fn every_bad_row_is_rejected_with_its_reason_and_the_rest_is_kept() {
    let rows = read(
        "timesheet_2026-06-05.csv",
        "WorkerID,Date,In,Out,BreakMin\n\
         W001,2026-06-05,06:00,14:00,30\n\
         W002,2026-06-05,14:00,06:00,0\n\
         W003,2026-06-05,04:00,21:30,0\n\
         W004,2026-06-05,06:00,,0\n\
         W005,2026-06-05,06:00,06:20,20\n\
         W006,2026-06-05,6 am,14:00,0\n\
         W007,2026-06-05,06:00,14:00,-5\n\
         ,2026-06-05,06:00,14:00,0\n",
    )
    .unwrap();
    assert_eq!(accepted(&rows).len(), 1);
    let reasons = reasons(&rows);
    let reason = |row: u64| {
        reasons
            .iter()
            .find(|(r, _)| *r == row)
            .map(|(_, reason)| reason.as_str())
            .unwrap_or("")
    };
    assert_eq!(reason(3), "clock-out 6:00 is not after clock-in 14:00");
    assert_eq!(
        reason(4),
        "a spell from 4:00 to 21:30 is longer than 16 hours"
    );
    assert!(
        reason(5).starts_with("no clock-out (forgotten?)"),
        "{}",
        reason(5)
    );
    assert_eq!(
        reason(6),
        "a break of 20 min is as long as the spell from 6:00 to 6:20"
    );
    assert!(
        reason(7).starts_with("clock-in: time '6 am'"),
        "{}",
        reason(7)
    );
    assert_eq!(reason(8), "break -5 min is negative");
    assert_eq!(reason(9), "no worker id");
    assert_eq!(reasons.len(), 7);
}

#[test]
fn a_clock_in_or_out_column_makes_a_timesheet_and_the_kind_reads_by_name() {
    let rows = read("hours.csv", "Payroll No,Day,Start,Finish\n").unwrap();
    assert_eq!(
        rows_kind("hours.csv", "Payroll No,Day,Start,Finish\n"),
        Kind::Timesheets
    );
    assert!(rows.is_empty());
    assert_eq!("timesheet".parse::<Kind>(), Ok(Kind::Timesheets));
    assert_eq!(Kind::Timesheets.as_str(), "timesheets");
    assert_eq!(
        Kind::try_from("timesheets".to_owned()),
        Ok(Kind::Timesheets)
    );
}

fn rows_kind(name: &str, bytes: &str) -> Kind {
    importers::open_bytes(name, bytes.into(), &importers::ReadOptions::default())
        .unwrap()
        .kind()
}
