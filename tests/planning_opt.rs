//! `opt` (RR3, optimised; issue 13) through the command line on the committed sample season,
//! on both backends: never worse than RR3, never better than the lower bound, chosen by
//! default only when its plan is the fastest, and stored like every method.

use crate::db_test;
use crate::util::{TestDb, harvest, run_ok};

const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).expect("JSON")
}

/// A number of a JSON document; missing is a failure, never a comparison with `None`.
fn number(value: &serde_json::Value) -> f64 {
    value
        .as_f64()
        .unwrap_or_else(|| panic!("not a number: {value}"))
}

fn import(test: &TestDb) {
    run_ok(test, &["import", SEASON]);
}

db_test! {
    async fn a_plan_by_default_is_the_fastest_method_and_opt_sits_between_the_bound_and_rr3(test: TestDb) {
        import(&test);
        let plan = json(&run_ok(&test, &["plan", "--date", "2026-05-20", "--json"]));

        let comparison = plan["comparison"].as_array().expect("comparison");
        let methods: Vec<&str> = comparison.iter().map(|c| c["method"].as_str().expect("method")).collect();
        assert_eq!(methods, ["rr0", "rr1", "rr2", "rr3", "opt"]);
        let time = |c: &serde_json::Value| number(&c["metrics"]["execution_time_s"]);
        let fastest = comparison.iter().map(time).fold(f64::INFINITY, f64::min);
        let chosen = comparison.iter().find(|c| c["method"] == plan["method"]).expect("chosen");
        assert_eq!(time(chosen), fastest, "the default is the lowest execution time");
        assert_eq!(number(&plan["metrics"]["execution_time_s"]), fastest);

        let of = |method: &str| comparison.iter().find(|c| c["method"] == method).expect(method);
        let (opt, rr3) = (of("opt"), of("rr3"));
        let bound = number(&opt["metrics"]["lower_bound_s"]);
        assert!(bound <= time(opt) * (1.0 + 1e-9), "{bound} > {}", time(opt));
        assert!(time(opt) <= time(rr3), "opt {} > rr3 {}", time(opt), time(rr3));
        assert!(number(&opt["metrics"]["unskilled_pct"]) <= number(&rr3["metrics"]["unskilled_pct"]));
        assert!(opt["search"]["changes"].is_u64() && opt["search"]["stopped_early"].is_boolean(), "{opt}");
        assert!(rr3.get("search").is_none(), "only opt searches: {rr3}");

        // The plan says how good it is: the best possible lies under every method's plan,
        // above the paper's LP bound, and opt states its gap to it (issue 28).
        let best = number(&opt["search"]["bound_s"]);
        assert!(opt["search"]["proved_optimal"].is_boolean(), "{opt}");
        let gap = number(&opt["search"]["gap_to_bound"]);
        assert!((time(opt) / best - 1.0 - gap).abs() < 1e-9 || (gap == 0.0 && opt["search"]["proved_optimal"] == true), "{opt}");
        assert!(best >= bound * (1.0 - 1e-3), "the best possible {best} under the LP bound {bound}");
        assert_eq!(number(&rr3["metrics"]["bound_s"]), best, "RR3 keeps opt's rules: one bound");
        for c in comparison {
            // A method that places more workers on fruits they have no data for than RR3
            // (RR0, RR2) is held to the bound on every allocation, at most opt's.
            let own = number(&c["metrics"]["bound_s"]);
            assert!(own <= best * (1.0 + 1e-9) && own >= bound, "{c}");
            assert!(own <= time(c) * (1.0 + 1e-9), "{c}");
        }
        // On the sample season's days of a hundred-odd workers opt is within 1 % of it.
        assert!(gap <= 0.01, "opt {:.3} % above the best possible", 100.0 * gap);
        let text = run_ok(&test, &["plan", "--date", "2026-05-20", "--method", "opt"]);
        assert!(
            text.contains("Proven optimal") || text.contains("above the best possible"),
            "{text}"
        );
    }
}

db_test! {
    async fn a_plan_by_opt_is_stored_shown_and_says_why_its_method(test: TestDb) {
        import(&test);
        let stored = json(&run_ok(&test, &["plan", "--date", "2026-05-20", "--method", "opt", "--json"]));
        assert_eq!(stored["method"], "opt");
        let id = stored["plan_id"].as_i64().expect("id").to_string();

        let shown = json(&run_ok(&test, &["plan", "--show", &id, "--json"]));
        assert_eq!(shown["method"], "opt");
        assert_eq!(shown["search"], stored["search"], "the search is stored with the plan");
        let text = run_ok(&test, &["plan", "--show", &id]);
        assert!(text.contains("by opt"), "{text}");
        assert!(
            text.contains("OPT has the lowest execution time of the 5 methods as generated")
                || text.contains("OPT was chosen by hand;"),
            "{text}"
        );

        let rr1 = run_ok(&test, &["plan", "--date", "2026-05-20", "--method", "rr1"]);
        assert!(rr1.contains("RR1 was chosen by hand;") && rr1.contains("has the lowest execution time as generated"), "{rr1}");

        let refused = harvest(&test.url, &["plan", "--date", "2026-05-20", "--method", "best"]);
        assert_eq!(refused.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&refused.stderr).contains("rr0, rr1, rr2, rr3 or opt"));
    }
}

db_test! {
    async fn on_every_replayed_day_opt_lies_between_the_lower_bound_and_rr3(test: TestDb) {
        import(&test);
        // Two weeks of the season keep the test quick; every day of them is checked.
        for mode in ["historic", "live"] {
            let report = json(&run_ok(&test, &[
                "evaluate", "--mode", mode, "--methods", "rr3,opt",
                "--from", "2026-05-11", "--to", "2026-05-24", "--json",
            ]));
            let rows = report["rows"].as_array().expect("rows");
            let summary = report["summary"].as_array().expect("summary");
            let opt_summary = summary.iter().find(|s| s["method"] == "opt").expect("opt");
            let median_gap = opt_summary["metrics"].as_array().expect("metrics").iter()
                .find(|m| m["metric"] == "gap_to_bound_pct").expect("the gap's quartiles");
            assert!(number(&median_gap["median"]) <= 1.0, "{mode}: {median_gap}");
            let days: std::collections::BTreeSet<&str> = rows.iter().map(|r| r["date"].as_str().expect("date")).collect();
            assert!(days.len() >= 10, "{mode}: {} days", days.len());
            for day in days {
                let of = |method: &str| {
                    &rows.iter().find(|r| r["date"] == day && r["method"] == method).expect(method)["metrics"]
                };
                let (opt, rr3) = (of("opt"), of("rr3"));
                let (bound, opt_s, rr3_s) = (
                    number(&opt["lower_bound_s"]),
                    number(&opt["execution_time_s"]),
                    number(&rr3["execution_time_s"]),
                );
                assert!(bound <= opt_s * (1.0 + 1e-9), "{mode} {day}: bound {bound} > opt {opt_s}");
                let best = number(&opt["bound_s"]);
                assert!(best <= opt_s * (1.0 + 1e-9), "{mode} {day}: best possible {best} > opt {opt_s}");
                assert_eq!(number(&rr3["bound_s"]), best, "{mode} {day}: one bound a day");
                assert!(opt_s <= rr3_s, "{mode} {day}: opt {opt_s} > rr3 {rr3_s}");
                assert!(number(&opt["unskilled_pct"]) <= number(&rr3["unskilled_pct"]), "{mode} {day}");
            }
        }
    }
}
