//! The farm's pay rates: the CLI flags of `plan` and `evaluate`, the Settings page, and the
//! stored rates reaching every top-up cost, on both backends.
//!
//! The hand calculation the tests lean on: with every piece rate at £0 nobody earns anything
//! by the piece, so each worker is topped up to the whole wage for their team's ept, and the
//! top-up is wage × Σ over workers of their team's ept = wage × staff time ÷ 3 600.

use harvest::db::settings;
use harvest::planner::{self, Edits};
use harvest::planning::{Method, PayRates};
use reqwest::StatusCode;
use serde_json::Value;

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};
use crate::web::TestApp;

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
const DATE: &str = "2026-05-20";
const NO_PIECE_RATES: [&str; 8] = [
    "--piece-rate-per-kg",
    "strawberry=0",
    "--piece-rate-per-kg",
    "raspberry=0",
    "--piece-rate-per-kg",
    "blackberry=0",
    "--piece-rate-per-kg",
    "cherry=0",
];

fn json(text: &str) -> Value {
    serde_json::from_str(text).expect("JSON")
}

/// `harvest plan --date DATE --json` with `extra` flags: (top-up £, staff time s).
fn plan_cost(test: &TestDb, extra: &[&str]) -> (f64, f64) {
    let mut args = vec!["plan", "--date", DATE, "--json"];
    args.extend_from_slice(extra);
    let plan = json(&run_ok(test, &args));
    let metrics = &plan["metrics"];
    (
        metrics["topup_cost"].as_f64().expect("topup_cost"),
        metrics["staff_time_s"].as_f64().expect("staff_time_s"),
    )
}

/// `harvest evaluate` over two days with `extra` flags: RR3's median (top-up £, staff time s).
fn replay_cost(test: &TestDb, extra: &[&str]) -> (f64, f64) {
    let mut args = vec![
        "evaluate",
        "--mode",
        "historic",
        "--methods",
        "rr3",
        "--from",
        DATE,
        "--to",
        "2026-05-21",
        "--json",
    ];
    args.extend_from_slice(extra);
    let report = json(&run_ok(test, &args));
    let median = |metric: &str| {
        report["summary"][0]["metrics"]
            .as_array()
            .expect("metrics")
            .iter()
            .find(|m| m["metric"] == metric)
            .and_then(|m| m["median"].as_f64())
            .unwrap_or_else(|| panic!("no median of {metric}"))
    };
    (median("topup_cost"), median("staff_time_s"))
}

fn assert_whole_wage(cost: (f64, f64), wage_per_h: f64, what: &str) {
    let (topup, staff_time_s) = cost;
    let want = wage_per_h * staff_time_s / 3_600.0;
    assert!(staff_time_s > 0.0, "{what}: no staff time");
    assert!(
        (topup - want).abs() < 1e-6 * want,
        "{what}: top-up £{topup}, want £{want}"
    );
}

db_test! {
    async fn the_pay_rate_flags_change_the_top_up_of_plan_and_evaluate(test: TestDb) {
        run_ok(&test, &["import", SEASON]);

        let stored = plan_cost(&test, &[]);
        let mut flags = vec!["--minimum-wage-per-h", "12"];
        flags.extend(NO_PIECE_RATES);
        let at_12 = plan_cost(&test, &flags);
        flags[1] = "24";
        let at_24 = plan_cost(&test, &flags);

        assert_whole_wage(at_12, 12.0, "plan at £12");
        assert_whole_wage(at_24, 24.0, "plan at £24");
        assert!(stored.0 < at_12.0, "piece rates earn something: {stored:?} vs {at_12:?}");
        assert_whole_wage(replay_cost(&test, &flags), 24.0, "evaluate at £24");
        let refused = harvest(&test.url, &["plan", "--date", DATE, "--minimum-wage-per-h", "0"]);
        assert_eq!(refused.status.code(), Some(1));
        let stderr = String::from_utf8_lossy(&refused.stderr);
        assert!(stderr.contains("minimum wage must be more than £0"), "{stderr}");
        let unknown = harvest(&test.url, &["plan", "--date", DATE, "--piece-rate-per-kg", "plum=1"]);
        assert_eq!(unknown.status.code(), Some(2), "a clap usage error");
        assert!(String::from_utf8_lossy(&unknown.stderr).contains("'plum' is not a fruit"));
    }
}

db_test! {
    async fn the_settings_page_saves_the_rates_that_plans_and_the_replay_then_use(test: TestDb) {
        run_ok(&test, &["import", SEASON]);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let shown = manager.get(app.url("/settings")).send().await.expect("GET");
        assert_eq!(shown.status(), StatusCode::OK);
        let shown = shown.text().await.expect("body");
        assert!(shown.contains("id=\"minimum_wage_per_h\"") && shown.contains("value=\"11.44\""), "{shown}");
        assert!(shown.contains("value=\"0.80\"") && shown.contains("value=\"2.00\""), "{shown}");
        assert!(shown.contains("href=\"/settings\""), "the navigation links the page");
        assert!(shown.contains("id=\"picking_start\"") && shown.contains("value=\"6:00\""), "the default start: {shown}");

        let bad = manager
            .post(app.url("/settings"))
            .form(&[("minimum_wage_per_h", "abc"), ("strawberry", "0"), ("raspberry", "-1"), ("blackberry", "0"), ("cherry", "0"), ("picking_start", "25:00")])
            .send()
            .await
            .expect("POST");
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let bad = bad.text().await.expect("body");
        assert!(bad.contains("is not an amount of pounds") && bad.contains("value=\"abc\""), "{bad}");
        assert!(bad.contains("A piece rate must be £0 per kg or more."), "{bad}");
        assert!(bad.contains("&#39;25:00&#39; is not a time of day") || bad.contains("'25:00' is not a time of day"), "{bad}");
        assert_eq!(app.count("SELECT COUNT(*) FROM settings").await, 0, "nothing stored");

        let saved = manager
            .post(app.url("/settings"))
            .form(&[("minimum_wage_per_h", "£20"), ("strawberry", "0"), ("raspberry", "0"), ("blackberry", "0.00"), ("cherry", "0"), ("picking_start", "05:30")])
            .send()
            .await
            .expect("POST");
        assert_eq!(saved.status(), StatusCode::SEE_OTHER);
        assert_eq!(saved.headers()["location"], "/settings?saved=1");
        let saved = manager.get(app.url("/settings?saved=1")).send().await.expect("GET");
        let saved = saved.text().await.expect("body");
        assert!(saved.contains("id=\"saved\"") && saved.contains("value=\"20.00\""), "{saved}");
        let stored = settings::pay_rates(&test.db).await.expect("stored rates");
        assert_eq!(stored, PayRates { minimum_wage_per_h: 20.0, piece_rate_per_kg: [0.0; 4] });
        assert_eq!(settings::picking_start_s(&test.db).await.expect("stored start"), 5 * 3600 + 30 * 60);
        assert!(saved.contains("value=\"5:30\""), "{saved}");

        // The CLI without flags, the planner the Plan page calls, and the replay.
        assert_whole_wage(plan_cost(&test, &[]), 20.0, "harvest plan at the stored rate");
        let basis = planner::day_basis(&test.db, DATE.parse().expect("date")).await.expect("day");
        let generated = planner::generate(&test.db, &basis, &Edits::new(Some(Method::Rr3)), harvest::planning::DEFAULT_BUDGET, "test").await.expect("plan");
        let metrics = generated.plan.metrics;
        assert_whole_wage((metrics.topup_cost, metrics.staff_time_s), 20.0, "the Plan page's generation");
        assert_whole_wage(replay_cost(&test, &[]), 20.0, "harvest evaluate at the stored rate");
        // A flag still replaces one stored rate for its run only.
        assert_whole_wage(plan_cost(&test, &["--minimum-wage-per-h", "30"]), 30.0, "a flag over the stored rate");
        assert_eq!(settings::pay_rates(&test.db).await.expect("stored"), stored);
    }
}
