//! `harvest plan` and `harvest evaluate` on the committed sample season, on both backends.

use std::collections::HashMap;

use harvest::on_pool;

use crate::db_test;
use crate::util::harvest;

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");

fn json(output: &std::process::Output) -> serde_json::Value {
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("JSON")
}

/// Median of each (method, metric) in an `evaluate --json` report.
fn medians(report: &serde_json::Value) -> HashMap<(String, String), f64> {
    let mut medians = HashMap::new();
    for summary in report["summary"].as_array().expect("summary") {
        let method = summary["method"].as_str().expect("method").to_owned();
        for metric in summary["metrics"].as_array().expect("metrics") {
            let name = metric["metric"].as_str().expect("metric").to_owned();
            medians.insert(
                (method.clone(), name),
                metric["median"].as_f64().expect("median"),
            );
        }
    }
    medians
}

db_test! {
    async fn a_plan_puts_every_listed_worker_in_one_team_and_is_stored_as_the_draft(test: TestDb) {
        assert_eq!(harvest(&test.url, &["import", SEASON]).status.code(), Some(0));

        let first = json(&harvest(&test.url, &["plan", "--date", "2026-05-20", "--json", "--absent", "W001"]));
        let again = json(&harvest(&test.url, &["plan", "--date", "2026-05-20", "--method", "rr1", "--json"]));

        let mut placed: Vec<&str> = first["teams"].as_array().expect("teams").iter()
            .flat_map(|team| team["workers"].as_array().expect("workers"))
            .map(|worker| worker["worker_id"].as_str().expect("id"))
            .collect();
        let old_key_kept = first["teams"].as_array().expect("teams").iter()
            .flat_map(|team| team["workers"].as_array().expect("workers"))
            .all(|worker| worker["worker"] == worker["worker_id"]);
        assert!(old_key_kept, "the old `worker` key is still written, for one release");
        let count = placed.len();
        placed.sort_unstable();
        placed.dedup();
        assert_eq!(placed.len(), count, "a worker is in two teams");
        assert!(!placed.contains(&"W001"), "an absent worker was planned");
        let listed: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM availability WHERE week_start = '2026-05-18' AND available")
                .fetch_one(pool).await.expect("listed")
        });
        assert_eq!(count as i64, listed - 1);
        let metrics = &first["metrics"];
        // Both must be numbers: on `Option`s, a missing bound (`None`) would pass `<=`.
        let lower_bound_s = metrics["lower_bound_s"].as_f64().expect("lower_bound_s");
        let execution_time_s = metrics["execution_time_s"].as_f64().expect("execution_time_s");
        assert!(0.0 < lower_bound_s && lower_bound_s <= execution_time_s, "{metrics}");
        // By default, the method whose plan is fastest (tests/planning_opt.rs checks the choice).
        assert!(["rr3", "opt"].contains(&first["method"].as_str().expect("method")), "{}", first["method"]);
        assert_eq!(first["status"], "draft");
        let drafts: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT COUNT(*) FROM plans WHERE status = 'draft'").fetch_one(pool).await.expect("plans")
        });
        assert_eq!(drafts, 1, "a new draft replaces the date's old one");
        assert_eq!(again["method"], "rr1");
    }
}

db_test! {
    async fn planning_a_day_without_estimates_says_what_to_import(test: TestDb) {
        let output = harvest(&test.url, &["plan", "--date", "2027-01-05"]);

        assert_eq!(output.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains("no yield estimates for 2027-01-05"), "{stderr}");
    }
}

db_test! {
    async fn the_season_replay_shows_what_the_paper_found_where_it_honestly_holds(test: TestDb) {
        assert_eq!(harvest(&test.url, &["import", SEASON]).status.code(), Some(0));

        for mode in ["historic", "live"] {
            let report = json(&harvest(&test.url, &["evaluate", "--mode", mode, "--json"]));
            let m = medians(&report);
            let at = |method: &str, metric: &str| m[&(method.to_owned(), metric.to_owned())];
            let variants = ["rr0", "rr1", "rr2", "rr3"];
            // §5.1.1: RR3 has the lowest median execution time of RR0–RR3.
            for other in ["rr0", "rr1", "rr2"] {
                assert!(at("rr3", "execution_time_s") < at(other, "execution_time_s"), "{mode}: rr3 vs {other}");
            }
            // The smoothed variants finish sooner than the farm's own teams, as scored by the
            // same model (RESULTS.md, "Against the paper").
            for smoothed in ["rr2", "rr3"] {
                assert!(
                    at(smoothed, "execution_time_s") < at("actual", "execution_time_s"),
                    "{mode}: {smoothed} vs actual"
                );
            }
            // §5.1.3: RR1 places the fewest pickers on a fruit they have not picked.
            for other in variants {
                assert!(at("rr1", "unskilled_pct") <= at(other, "unskilled_pct"), "{mode}: rr1 vs {other}");
            }
            // §5.1.4: smoothing cuts max−min ept to a small part of the unsmoothed spread
            // (RR3 is lowest only in live mode here; RESULTS.md records the difference).
            assert!(at("rr3", "max_min_ept_s") < 0.25 * at("rr1", "max_min_ept_s"), "{mode}");
            assert!(at("rr2", "max_min_ept_s") < 0.25 * at("rr0", "max_min_ept_s"), "{mode}");
            // Every method is scored against the same lower bound and never beats it.
            for method in variants {
                assert!(at(method, "lower_bound_s") <= at(method, "execution_time_s") + 1e-6, "{mode}: {method}");
            }
            // One Kruskal–Wallis test per metric: the seven of the paper's and ours, and each
            // plan's gap to the best possible (issue 28).
            assert_eq!(report["tests"].as_array().expect("tests").len(), 8);
        }
    }
}
