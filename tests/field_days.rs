//! `worker_field_days`, the check-ins aggregated per worker, field and date, is kept by every
//! import, `--replace` (deleting and correcting trays) and restore: after each, the table
//! equals a full rebuild from the check-ins, the picking days equal the pure aggregate of the
//! raw check-ins, and the model fitted on it equals the model after a rebuild, exactly.

use std::path::Path;

use harvest::db::picking_days::picking_days;
use harvest::db::{field_days, speed_tallies, worker_model};
use harvest::workforce::WorkerModelParams;
use importers::Fruit;

use crate::db_test;
use crate::util::{TestDb, harvest, pure_picking_days};

fn season() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season"))
}

fn run_ok(test: &TestDb, args: &[&str]) {
    let output = harvest(&test.url, args);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// The season's check-in file of `date` (its header, then its rows).
fn day_file(date: &str) -> (String, Vec<String>) {
    let text = std::fs::read_to_string(season().join(format!("checkins_{date}.csv")))
        .expect("a day of the sample season");
    let mut lines = text.lines().map(str::to_owned);
    let header = lines.next().expect("header");
    (header, lines.collect())
}

fn write(dir: &Path, name: &str, header: &str, rows: &[String]) -> String {
    let path = dir.join(name);
    let mut text = format!("{header}\n");
    for row in rows {
        text.push_str(row);
        text.push('\n');
    }
    std::fs::write(&path, text).expect("write");
    path.to_str().expect("path").to_owned()
}

/// The maintained table, the picking days and the model are exactly what a full rebuild from
/// the check-ins gives; so is the model from the kept speed tallies, which the last import's
/// model rebuild kept up to the latest date.
async fn assert_exact(test: &TestDb, step: &str) {
    let params = WorkerModelParams::new();
    let kept = field_days::all_rows(&test.db).await.expect("rows");
    let kept_days = picking_days(&test.db, None).await.expect("picking days");
    let pure_days = pure_picking_days(test).await;
    assert_eq!(kept_days, pure_days, "{step}: picking days");
    let latest = pure_days.iter().map(|d| d.date).max().expect("a day");
    assert_eq!(
        speed_tallies::kept_through(&test.db)
            .await
            .expect("tallies"),
        Some(latest),
        "{step}: the tallies of the days before the latest are kept"
    );
    let overrides = worker_model::overrides(&test.db).await.expect("overrides");
    let first = pure_days.iter().map(|d| d.date).min().expect("a day");
    // Without a date, and live for the latest date (both from the kept tallies), for the day
    // after it (the tallies and the latest day), and for the first date (read in full).
    for as_of in [None, Some(latest), latest.succ_opt(), Some(first)] {
        let model = worker_model::build(&test.db, &params, as_of)
            .await
            .expect("model");
        let days: Vec<_> = pure_days
            .iter()
            .filter(|d| as_of.is_none_or(|as_of| d.date < as_of))
            .cloned()
            .collect();
        let fitted = params.fit(&days, &overrides).expect("fit");
        assert_eq!(model, fitted, "{step}: the model as of {as_of:?}");
    }
    let kept_model = worker_model::build(&test.db, &params, None)
        .await
        .expect("model");

    speed_tallies::rebuild_with_field_days(&test.db)
        .await
        .expect("rebuild");
    let rebuilt = field_days::all_rows(&test.db).await.expect("rows");
    assert_eq!(kept.len(), rebuilt.len(), "{step}: rows");
    assert_eq!(kept, rebuilt, "{step}: the aggregate");
    let rebuilt_model = worker_model::build(&test.db, &params, None)
        .await
        .expect("model");
    assert_eq!(kept_model, rebuilt_model, "{step}: the model");
    // The stored model (rebuilt after every import) is the one the aggregate gives.
    let stored = worker_model::stored(&test.db, &params)
        .await
        .expect("stored");
    assert_eq!(
        stored.as_ref().map(|m| m.details()),
        Some(kept_model.details()),
        "{step}: the stored model"
    );
    // The rebuild above forgot the kept tallies; keep them again, so that the next import
    // starts from kept tallies as a nightly file does.
    worker_model::rebuild(&test.db)
        .await
        .expect("model rebuild");
}

db_test! {
    async fn the_kept_aggregate_equals_a_rebuild_after_imports_replacements_and_deletions(test: TestDb) {
        let dir = tempfile::tempdir().expect("temporary folder");
        let fields = season().join("fields.csv");
        run_ok(&test, &["import", fields.to_str().expect("path")]);
        for date in ["2026-05-04", "2026-05-05"] {
            let file = season().join(format!("checkins_{date}.csv"));
            run_ok(&test, &["import", file.to_str().expect("path")]);
        }
        assert_exact(&test, "two days imported").await;
        assert!(field_days::all_rows(&test.db).await.expect("rows").len() > 50);

        // A third day in a file that also repeats half of the second (duplicates) and adds
        // trays to keys already stored (same worker, field and date, other times).
        let (header, second) = day_file("2026-05-05");
        let (_, third) = day_file("2026-05-06");
        let mut mixed: Vec<String> = second[..second.len() / 2].to_vec();
        mixed.extend(third.iter().cloned());
        mixed.extend(second.iter().take(40).map(|row| row.replace(",2026-05-05,0", ",2026-05-05,1")));
        let file = write(dir.path(), "mixed.csv", &header, &mixed);
        run_ok(&test, &["import", &file]);
        assert_exact(&test, "a day more, with duplicates and added trays").await;

        // Trays added to the first day, before the kept tallies' end: they are forgotten.
        let (_, first) = day_file("2026-05-04");
        let late: Vec<String> = first.iter().take(30)
            .map(|row| row.replace(",2026-05-04,0", ",2026-05-04,1"))
            .collect();
        let file = write(dir.path(), "late.csv", &header, &late);
        run_ok(&test, &["import", &file]);
        assert_exact(&test, "trays added to an earlier day").await;

        // The second day again with --replace, corrected: some weights changed, every tray
        // of two workers gone (their keys vanish), one worker on a field nobody knew (no
        // fruit yet), and each remaining tray once.
        let gone: Vec<String> = second.iter().take(2)
            .map(|row| row.split(',').next().expect("worker").to_owned())
            .collect();
        let mut corrected: Vec<String> = second
            .iter()
            .filter(|row| !gone.iter().any(|w| row.starts_with(&format!("{w},"))))
            .enumerate()
            .map(|(i, row)| {
                if i % 7 == 0 {
                    let mut cells: Vec<String> = row.split(',').map(str::to_owned).collect();
                    let weight: u32 = cells[2].parse().expect("weight");
                    cells[2] = (weight + 111).to_string();
                    cells.join(",")
                } else {
                    row.clone()
                }
            })
            .collect();
        corrected.push("W900,F99,4100,2026-05-05,09:00:00".into());
        corrected.push("W900,F99,4200,2026-05-05,09:30:00".into());
        let file = write(dir.path(), "corrected.csv", &header, &corrected);
        run_ok(&test, &["import", "--replace", &file]);
        assert_exact(&test, "a day replaced, corrected and with trays deleted").await;

        // A dry run changes nothing; the new field's fruit set later counts from then on.
        let (_, fourth) = day_file("2026-05-07");
        let file = write(dir.path(), "fourth.csv", &header, &fourth);
        let before = field_days::all_rows(&test.db).await.expect("rows");
        run_ok(&test, &["import", "--dry-run", &file]);
        assert_eq!(field_days::all_rows(&test.db).await.expect("rows"), before, "a dry run");
        let map = write(
            dir.path(),
            "field.csv",
            "FieldID,Name,Fruit,TeamLeader,Rows,RowLengthM,RowSpacingM,Stations",
            &["F99,New Block,cherry,Nobody,10,50.0,2.0,1.0:-5.0".to_owned()],
        );
        run_ok(&test, &["import", &map]);
        assert_exact(&test, "a field's fruit set").await;
        run_ok(&test, &["import", &file]);
        assert_exact(&test, "the next day").await;
        assert!(
            picking_days(&test.db, None).await.expect("days").iter()
                .any(|d| d.worker_id == "W900" && d.fruit == Fruit::Cherry),
            "the new field counts once its fruit is known"
        );

        // The whole day replaced by an empty file of that day is not possible (no date), so
        // the day is replaced by one tray: every other key of the day is deleted.
        let file = write(dir.path(), "one.csv", &header, &[third[0].clone()]);
        run_ok(&test, &["import", "--replace", &file]);
        assert_exact(&test, "a day replaced by one tray").await;
        // The latest day too (as a corrected nightly file): the kept tallies stay.
        let file = write(dir.path(), "latest.csv", &header, &fourth[..2]);
        run_ok(&test, &["import", "--replace", &file]);
        assert_exact(&test, "the latest day replaced by two trays").await;

        // A restore rebuilds the aggregate from the restored check-ins.
        let backup = dir.path().join("farm.backup");
        run_ok(&test, &["backup", "--out", backup.to_str().expect("path")]);
        let target = TestDb::sqlite().await;
        run_ok(&target, &["restore", backup.to_str().expect("path")]);
        assert_eq!(
            field_days::all_rows(&target.db).await.expect("rows"),
            field_days::all_rows(&test.db).await.expect("rows"),
            "restored"
        );
        assert_eq!(
            worker_model::build(&target.db, &WorkerModelParams::new(), None).await.expect("model"),
            worker_model::build(&test.db, &WorkerModelParams::new(), None).await.expect("model"),
            "the restored model"
        );
    }
}
