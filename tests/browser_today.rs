//! The day as it goes in a real headless Chromium (issue 31): the manager follows the demo's
//! day from its morning push on the Today page, re-plans the rest of it and accepts the moves;
//! the team leader who gains workers sees them on her phone. At 1366 and 360 px, both backends.

use harvest::db::users::Role;

use crate::browser::{SEASON, TOMORROW, assert_lays_out, log_in};
use crate::db_test;
use crate::util::browser::Browser;
use crate::util::{TestDb, run_ok};
use crate::web::TestApp;

/// The demo's day as `harvest demo` leaves it, planned and published, with the packhouse's
/// morning push imported: the morning of the day under way.
fn the_demos_morning(test: &TestDb) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temporary folder");
    for entry in std::fs::read_dir(SEASON).expect("season") {
        let path = entry.expect("entry").path();
        let name = path
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        let the_day = name.contains(TOMORROW);
        if path.is_file() && (!the_day || name == format!("yields_{TOMORROW}.csv")) {
            std::fs::copy(&path, dir.path().join(&name)).expect("copy");
        }
    }
    run_ok(test, &["import", dir.path().to_str().expect("path")]);
    run_ok(test, &["plan", "--date", TOMORROW]);
    run_ok(test, &["plan", "--date", TOMORROW, "--publish"]);
    let morning = format!("{SEASON}/checkins_{TOMORROW}_morning.csv");
    run_ok(test, &["import", &morning]);
    dir
}

db_test! {
    async fn a_manager_follows_the_day_re_plans_the_rest_and_the_team_leader_sees_her_new_pickers(test: TestDb) {
        let _season = the_demos_morning(&test);
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1366, 900).await;
        let shot = |name: &str| format!("today-{name}-{}", test.backend());
        log_in(&browser, &app, "mira", &password).await;

        // The overview links the day under way; the page opens at the last scan pushed.
        browser.goto(&app.url("/")).await;
        browser.click("#under-way").await;
        assert_eq!(browser.text("h1").await, format!("Today: {TOMORROW} at 10:00"));
        let teams = browser.find_all("#today-teams tbody th[scope=row]").await;
        assert!(teams.len() >= 4, "a row per team");
        assert!(!browser.find_all("figure.chart svg").await.is_empty(), "the chart of kg picked");
        let projected = browser.text("#today-teams td.projected").await;
        assert!(projected.contains(':'), "a projected finish as a clock time: {projected}");
        assert_lays_out(&browser, &shot("1-page"), 1366).await;

        // Re-plan with at most five moves: the moves by name, the finishes before and after.
        browser.fill("#replan-max", "5").await;
        browser.click("#replan-run").await;
        let summary = browser.text("#replan-summary").await;
        assert!(summary.starts_with("Move ") && summary.contains(": the day ends ") && summary.contains(" instead of "), "{summary}");
        let moves = browser.find_all("#replan-moves tbody tr").await;
        assert!((1..=5).contains(&moves.len()), "{summary}");
        let first = browser.text("#replan-moves tbody tr td a").await;
        assert!(summary.contains(&first), "the first mover, by name, is in the summary: {first} / {summary}");
        let to = browser.text("#replan-moves tbody tr td:nth-child(3)").await;
        assert_lays_out(&browser, &shot("2-replan"), 1366).await;

        // Accept: a new published version, said on the page.
        browser.click("#accept").await;
        let accepted = browser.text("#accepted").await;
        assert!(accepted.contains("is the day's published plan now"), "{accepted}");
        let published: Vec<(i64, String)> = harvest::on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT id, status FROM plans WHERE date = $1 ORDER BY id")
                .bind(chrono::NaiveDate::parse_from_str(TOMORROW, "%Y-%m-%d").unwrap())
                .fetch_all(pool).await.expect("plans")
        });
        assert_eq!(published.iter().map(|p| p.1.as_str()).collect::<Vec<_>>(), ["superseded", "published"]);
        assert_lays_out(&browser, &shot("3-accepted"), 1366).await;

        // The team leader who gains the first mover sees them on her phone.
        let leader_password = app.add_user("lead", Role::TeamLeader, Some(&to)).await;
        let phone = Browser::start(360, 800).await;
        log_in(&phone, &app, "lead", &leader_password).await;
        phone.goto(&app.url("/team")).await;
        let pickers = phone.text("main").await;
        assert!(pickers.contains(&first), "{first} on {to}'s page: {pickers}");
        assert_lays_out(&phone, &shot("4-team-leader"), 360).await;
    }
}
