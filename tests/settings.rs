//! The farm's pay rules: the CLI flags of `plan` and `evaluate`, the Settings page's dated
//! wages and piece rates, and the stored rules reaching every top-up cost on its date, on both
//! backends.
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
    async fn the_settings_page_keeps_dated_rules_that_plans_and_the_replay_use_on_their_dates(test: TestDb) {
        run_ok(&test, &["import", SEASON]);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let page = |path: &'static str| {
            let manager = manager.clone();
            let url = app.url(path);
            async move { manager.get(url).send().await.expect("GET").text().await.expect("body") }
        };

        // The UK table ships as the default, the rate of 1 April 2026 in force in the season.
        let shown = page("/settings").await;
        for row in ["2024-04-01", "11.44", "2025-04-01", "12.21", "2026-04-01", "12.71"] {
            assert!(shown.contains(row), "{row}: {shown}");
        }
        assert!(shown.contains("in force on 2026-"), "{shown}");
        assert!(shown.contains("£0.80 per kg") && shown.contains("£2.00 per kg"), "{shown}");
        assert!(shown.contains("href=\"/settings\""), "the navigation links the page");
        assert!(shown.contains("value=\"6:00\""), "the default start: {shown}");
        assert!(shown.contains("id=\"fairness-table\""), "the fairness of each rate: {shown}");

        // Every piece rate £0 from 1 May: nobody earns by the piece, so each plan's top-up is
        // the whole wage in force on its date.
        for fruit in ["strawberry", "raspberry", "blackberry", "cherry"] {
            let added = manager
                .post(app.url("/settings/piece-rates"))
                .form(&[("from", "2026-05-01"), ("fruit", fruit), ("pounds", "0"), ("per", "kg"), ("action", "add")])
                .send()
                .await
                .expect("POST");
            assert_eq!(added.status(), StatusCode::SEE_OTHER, "{fruit}");
        }
        assert_whole_wage(plan_cost(&test, &[]), 12.71, "harvest plan on 2026-05-20 at the wage of 1 April 2026");
        let date: chrono::NaiveDate = DATE.parse().expect("date");
        assert_eq!(
            settings::pay_rates_on(&test.db, date).await.expect("rates"),
            PayRates { minimum_wage_per_h: 12.71, piece_rate_per_kg: [0.0; 4] }
        );
        // Before 1 May the default rates still apply.
        let april = settings::pay_rates_on(&test.db, "2026-04-30".parse().expect("date")).await.expect("rates");
        assert_eq!(april.piece_rate_per_kg, [0.80, 2.00, 1.80, 1.10]);

        // Bad rows are shown back with their problem and store nothing.
        let wages_before = app.count("SELECT COUNT(*) FROM minimum_wages").await;
        let bad = manager
            .post(app.url("/settings/minimum-wage"))
            .form(&[("from", "20 May"), ("pounds", "abc")])
            .send()
            .await
            .expect("POST");
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let bad = bad.text().await.expect("body");
        assert!(bad.contains("is not a date from 2000 to 2100") && bad.contains("is not an amount of pounds"), "{bad}");
        let bad = manager
            .post(app.url("/settings"))
            .form(&[("picking_start", "25:00"), ("move_minutes", "300"), ("period", "week"), ("week_starts", "0"), ("assess", "day"), ("fair_pct", "50")])
            .send()
            .await
            .expect("POST");
        assert_eq!(bad.status(), StatusCode::UNPROCESSABLE_ENTITY);
        let bad = bad.text().await.expect("body");
        assert!(bad.contains("is not a time of day") && bad.contains("from 100 to 300") && bad.contains("Whole minutes from 0 to 240"), "{bad}");
        assert_eq!(app.count("SELECT COUNT(*) FROM settings").await, 0, "nothing stored");
        assert_eq!(app.count("SELECT COUNT(*) FROM minimum_wages").await, wages_before);

        // A wage of £20 from 15 May reaches the CLI, the planner the Plan page calls, and the
        // replay; the settings form stores the start and the pay period.
        let saved = manager
            .post(app.url("/settings/minimum-wage"))
            .form(&[("from", "2026-05-15"), ("pounds", "£20")])
            .send()
            .await
            .expect("POST");
        assert_eq!(saved.status(), StatusCode::SEE_OTHER);
        let saved = manager
            .post(app.url("/settings"))
            .form(&[("picking_start", "05:30"), ("move_minutes", "20"), ("period", "day"), ("week_starts", "0"), ("assess", "period"), ("fair_pct", "115")])
            .send()
            .await
            .expect("POST");
        assert_eq!(saved.headers()["location"], "/settings?saved=1");
        assert_eq!(settings::picking_start_s(&test.db).await.expect("stored start"), 5 * 3600 + 30 * 60);
        assert_eq!(settings::move_minutes(&test.db).await.expect("stored move minutes"), 20);
        let pay = settings::pay_settings(&test.db).await.expect("pay settings");
        assert_eq!((pay.period, pay.assessment, pay.fair_pct), (harvest::pay::PayPeriod::Day, harvest::pay::Assessment::Period, 115));
        assert!(page("/settings?saved=1").await.contains("value=\"5:30\""));
        assert_whole_wage(plan_cost(&test, &[]), 20.0, "harvest plan at the stored rate");
        let basis = planner::day_basis(&test.db, date).await.expect("day");
        let generated = planner::generate(&test.db, &basis, &Edits::new(Some(Method::Rr3)), harvest::planning::DEFAULT_BUDGET, "test").await.expect("plan");
        let metrics = generated.plan.metrics;
        assert_whole_wage((metrics.topup_cost, metrics.staff_time_s), 20.0, "the Plan page's generation");
        assert_whole_wage(replay_cost(&test, &[]), 20.0, "harvest evaluate at the stored rate");
        // A flag still replaces one stored rate for its run only.
        assert_whole_wage(plan_cost(&test, &["--minimum-wage-per-h", "30"]), 30.0, "a flag over the stored rate");

        // "Check" says what a rate would have paid and stores nothing.
        let rates_before = app.count("SELECT COUNT(*) FROM piece_rates").await;
        let checked = manager
            .post(app.url("/settings/piece-rates"))
            .form(&[("from", "2026-06-01"), ("fruit", "strawberry"), ("pounds", "3.20"), ("per", "tray"), ("action", "check")])
            .send()
            .await
            .expect("POST");
        assert_eq!(checked.status(), StatusCode::OK);
        let checked = checked.text().await.expect("body");
        assert!(checked.contains("id=\"rate-check\"") && checked.contains("would have paid £"), "{checked}");
        assert!(checked.contains("an hour by it"), "the average worker's earnings: {checked}");
        assert_eq!(app.count("SELECT COUNT(*) FROM piece_rates").await, rates_before);

        // Removing the £20 row brings back 1 April's wage; every change is in the audit trail.
        let removed = manager
            .post(app.url("/settings/minimum-wage/remove"))
            .form(&[("from", "2026-05-15")])
            .send()
            .await
            .expect("POST");
        assert_eq!(removed.status(), StatusCode::SEE_OTHER);
        assert_whole_wage(plan_cost(&test, &[]), 12.71, "after the removal");
        assert_eq!(app.count("SELECT COUNT(*) FROM audit_events WHERE action = 'pay_rule'").await, 7);
    }
}
