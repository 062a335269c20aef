//! The worker model on a generated season stored in either backend: the SQL aggregate
//! matches the pure one, and the measured speeds recover the generator's latent speeds.

use std::collections::HashMap;
use std::path::Path;

use harvest::db::picking_days::picking_days;
use harvest::db::worker_model;
use harvest::on_pool;
use harvest::workforce::{WorkerModelParams, measure_speeds};
use importers::Fruit;

use crate::db_test;
use crate::util::{TestDb, harvest, pure_picking_days};

/// The committed sample season (seed 1), written by `harvest sample-data`.
fn season() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season"))
}

async fn import_season(test: &TestDb) {
    let output = harvest(&test.url, &["import", season().to_str().expect("path")]);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

db_test! {
    async fn the_sql_aggregate_gives_the_same_days_as_the_pure_one(test: TestDb) {
        import_season(&test).await;

        let from_sql = picking_days(&test.db, None).await.expect("SQL aggregate");

        assert!(from_sql.len() > 1000, "only {} picking days", from_sql.len());
        let pure = pure_picking_days(&test).await;
        assert_eq!(from_sql.len(), pure.len());
        for (sql, pure) in from_sql.iter().zip(&pure) {
            assert_eq!(sql, pure);
        }
    }
}

db_test! {
    async fn measured_speeds_recover_the_latent_speeds_without_bias(test: TestDb) {
        import_season(&test).await;
        let mut truth = HashMap::new();
        let mut reader = csv::Reader::from_path(season().join("truth/speeds.csv")).expect("truth");
        for record in reader.records() {
            let record = record.expect("truth row");
            let fruit = Fruit::parse(&record[1]).expect("fruit");
            truth.insert((record[0].to_owned(), fruit), record[2].parse::<f64>().expect("speed"));
        }

        let speeds = measure_speeds(&picking_days(&test.db, None).await.expect("days"));

        let errors: Vec<f64> = speeds
            .iter()
            .filter(|s| s.days_used >= 5)
            .map(|s| {
                let latent = truth[&(s.worker_id.clone(), s.fruit)];
                s.speed_g_per_s.expect("a speed from five days") / latent - 1.0
            })
            .collect();
        assert!(errors.len() >= 50, "only {} worker–fruit pairs with five days", errors.len());
        let signed = median(errors.clone());
        let absolute = median(errors.iter().map(|e| e.abs()).collect());
        assert!(signed.abs() <= 0.03, "median signed error {signed:+.4}");
        assert!(absolute < 0.10, "median absolute error {absolute:.4}");
    }
}

db_test! {
    async fn levels_rise_with_measured_speed_and_unknown_pairs_are_slowest(test: TestDb) {
        import_season(&test).await;

        let model = worker_model::build(&test.db, &WorkerModelParams::new(), None).await.expect("model");

        for fruit in Fruit::ALL {
            let mut measured: Vec<_> = model
                .details()
                .iter()
                .filter(|d| d.fruit == fruit)
                .filter_map(|d| d.measured_speed_g_per_s.map(|s| (s, d.level)))
                .collect();
            measured.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert!(measured.windows(2).all(|w| w[0].1 <= w[1].1), "{fruit}: levels not monotone");
            let clusters = model.fruit(fruit);
            if let Some(level_0) = clusters.centres_g_per_s.first() {
                assert!(clusters.default_speed_g_per_s < *level_0, "{fruit}: default not below level 0");
                assert!(clusters.centres_g_per_s.len() <= 6);
            }
        }
    }
}

db_test! {
    async fn the_model_command_in_live_mode_uses_only_earlier_days(test: TestDb) {
        import_season(&test).await;
        let trays = |output: std::process::Output| -> u64 {
            assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
            let json: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
            json["workers"].as_array().expect("workers").iter()
                .map(|w| w["trays_used"].as_u64().expect("trays")).sum()
        };

        let all = trays(harvest(&test.url, &["model", "--json"]));
        let live = trays(harvest(&test.url, &["model", "--json", "--as-of", "2026-05-20"]));
        let none = trays(harvest(&test.url, &["model", "--json", "--as-of", "2026-05-04"]));

        assert!(0 < live && live < all, "live {live} of {all}");
        assert_eq!(none, 0, "nothing is known before the first day");
        let stored: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM worker_skills").fetch_one(pool).await.expect("count")
        });
        assert!(stored > 0, "the import did not rebuild the stored model");
    }
}

db_test! {
    async fn a_managers_level_override_wins_over_the_data_and_survives_a_rebuild(test: TestDb) {
        import_season(&test).await;
        let before = worker_model::build(&test.db, &WorkerModelParams::new(), None).await.expect("model");
        let detail = before
            .details()
            .iter()
            .find(|d| d.level >= 1 && d.measured_speed_g_per_s.is_some())
            .expect("a worker above level 0")
            .clone();

        worker_model::store_override(&test.db, &detail.worker_id, detail.fruit, Some(0), "test").await.expect("override");
        worker_model::rebuild(&test.db).await.expect("rebuild");
        let after = worker_model::build(&test.db, &WorkerModelParams::new(), None).await.expect("model");

        let overridden = after.detail(&detail.worker_id, detail.fruit).expect("detail");
        assert_eq!(overridden.level, 0);
        assert!(overridden.overridden);
        assert_eq!(overridden.speed_g_per_s, after.fruit(detail.fruit).centres_g_per_s[0]);
        let stored: (i32, bool) = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT level, overridden FROM worker_skills WHERE worker_id = $1 AND fruit = $2")
                .bind(&detail.worker_id)
                .bind(detail.fruit.as_str())
                .fetch_one(pool)
                .await
                .expect("stored skill")
        });
        assert_eq!(stored, (0, true));
    }
}
