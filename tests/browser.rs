//! The main flows in a real headless Chromium against a real server and a fresh database, on
//! both backends. Screenshots land in `target/browser-screenshots/` (the CI artefacts).

use harvest::db::users::Role;

use crate::db_test;
use crate::util::browser::Browser;
use crate::util::{TestDb, harvest};
use crate::web::TestApp;

/// Logs in through the login form as it is on the page.
pub(crate) async fn log_in(browser: &Browser, app: &TestApp, login: &str, password: &str) {
    browser.goto(&app.url("/login")).await;
    browser.fill("#login", login).await;
    browser.fill("#password", password).await;
    browser.click("form.login button[type=submit]").await;
    browser
        .wait_for("!location.pathname.startsWith('/login')", 10)
        .await;
}

db_test! {
    async fn a_wrong_password_is_told_beside_the_form_and_the_right_one_lets_a_manager_in(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("ana", Role::Manager, None).await;
        let browser = Browser::start(1280, 900).await;

        browser.goto(&app.url("/login")).await;
        browser.fill("#login", "ana").await;
        browser.fill("#password", "not-the-password").await;
        browser.click("form.login button[type=submit]").await;
        let error = browser.text(".field-error").await;
        browser.screenshot(&format!("login-refused-{}", test.backend())).await;
        log_in(&browser, &app, "ana", &password).await;

        assert!(error.contains("password"), "{error}");
        assert_eq!(browser.text("header .who").await, "ana");
        browser.screenshot(&format!("overview-{}", test.backend())).await;
    }
}

db_test! {
    async fn the_login_page_prints_on_one_a4_page(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let browser = Browser::start(1280, 900).await;

        browser.goto(&app.url("/login")).await;
        let pdf = browser.print_a4().await;

        assert!(pdf.starts_with(b"%PDF"), "not a PDF");
        assert_eq!(crate::util::browser::pdf_page_count(&pdf), 1);
    }
}

/// The committed sample season, whose last day (2026-06-06) has yields but no check-ins.
pub(crate) const SEASON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
pub(crate) const TOMORROW: &str = "2026-06-06";
const LEADER: &str = "Gabriela Wisniewska";

/// The widths every page is checked at: a laptop and a phone.
const WIDTHS: [u32; 2] = [1366, 360];

/// At each of [`WIDTHS`]: every input in its column, nothing scrolling sideways; saves a
/// screenshot of each (`NAME-WIDTH`), and leaves the window at `back_to` px wide.
pub(crate) async fn assert_lays_out(browser: &Browser, name: &str, back_to: u32) {
    for width in WIDTHS {
        browser.set_window(width, 1000).await;
        let problems = browser.layout_problems().await;
        browser.screenshot(&format!("{name}-{width}")).await;
        assert!(problems.is_empty(), "{name} at {width} px: {problems:#?}");
    }
    browser.set_window(back_to, 1000).await;
}

/// The names of the workers, by id, as the worker lists gave them.
async fn worker_names(test: &TestDb) -> std::collections::HashMap<String, String> {
    let rows: Vec<(String, String)> = harvest::on_pool!(&test.db, pool => {
        sqlx::query_as("SELECT id, name FROM workers WHERE name IS NOT NULL")
            .fetch_all(pool)
            .await
            .expect("names")
    });
    rows.into_iter().collect()
}

/// Imports the sample season as `harvest demo` does: all of it but tomorrow's yields.
pub(crate) fn import_the_season_but_tomorrows_yields(test: &TestDb) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temporary folder");
    for entry in std::fs::read_dir(SEASON).expect("season") {
        let path = entry.expect("entry").path();
        if path.is_file() && !path.ends_with(format!("yields_{TOMORROW}.csv")) {
            std::fs::copy(&path, dir.path().join(path.file_name().expect("name"))).expect("copy");
        }
    }
    let output = harvest(&test.url, &["import", dir.path().to_str().expect("path")]);
    assert_eq!(
        output.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    dir
}

db_test! {
    async fn a_manager_imports_plans_adjusts_and_publishes_and_the_team_leader_sees_only_their_team(test: TestDb) {
        let _season = import_the_season_but_tomorrows_yields(&test);
        let app = TestApp::spawn(&test).await;
        let manager_password = app.add_user("mira", Role::Manager, None).await;
        let leader_password = app.add_user("gabi", Role::TeamLeader, Some(LEADER)).await;
        let shot = |name: &str| format!("flow-{name}-{}", test.backend());
        let files = tempfile::tempdir().expect("upload folder");
        let bad_day = files.path().join("checkins_2026-06-05-late.csv");
        std::fs::write(&bad_day, "WorkerID,FieldID,Weight,Date,Time\n\
            W001,F03,4100,2026-06-05,15:10:00\n\
            W002,F03,-300,2026-06-05,15:11:00\n\
            ,F03,4000,2026-06-05,15:12:00\n").expect("write the day's file");
        let yields = std::path::Path::new(SEASON).join(format!("yields_{TOMORROW}.csv"));
        let browser = Browser::start(1366, 1000).await;

        // Log in and upload tomorrow's yields with a late check-in file that has two bad rows.
        log_in(&browser, &app, "mira", &manager_password).await;
        browser.goto(&app.url("/imports")).await;
        browser.fill("#files", &format!("{}\n{}", yields.display(), bad_day.display())).await;
        browser.click("form.upload button[type=submit]").await;
        let rejects = browser.text("table.rejects").await;
        browser.screenshot(&shot("1-import-rejects")).await;
        assert!(rejects.contains("weight"), "{rejects}");
        assert_eq!(browser.find_all("table.rejects tbody tr").await.len(), 2);

        // The form: each input in its column; the absent list by name, filtered by typing.
        browser.goto(&app.url(&format!("/plan/{TOMORROW}"))).await;
        assert_lays_out(&browser, &shot("2-plan-form"), 1366).await;
        let names = worker_names(&test).await;
        let first = browser.find("#absent-groups li label").await;
        let label = browser.text_of(&first).await;
        let id = browser.text("#absent-groups li label .worker-id").await;
        assert_eq!(label, format!("{} {id}", names[&id]), "the name first, the id beside it");
        let listed = browser.find_all("#absent-groups li").await.len();
        let part: String = names[&id].chars().take(4).collect();
        browser.fill("#absent-filter", &part).await;
        let shown = browser.script("return [...document.querySelectorAll('#absent-groups li')].filter(li => !li.hidden).map(li => li.innerText);").await;
        let shown: Vec<String> = shown.as_array().expect("texts").iter().map(|t| t.as_str().unwrap_or_default().to_lowercase()).collect();
        browser.screenshot(&shot("2-plan-form-filtered")).await;
        assert!(!shown.is_empty() && shown.len() < listed, "{} of {listed} shown for {part:?}", shown.len());
        assert!(shown.iter().all(|t| t.contains(&part.to_lowercase())), "{shown:?}");
        browser.fill("#absent-filter", "").await;

        // Generate tomorrow's plan with one worker absent.
        let absent = browser.find("#plan-form input[type=checkbox][name=absent]").await;
        let absent_worker = browser.attribute(&absent, "value").await;
        browser.click_element(&absent).await;
        browser.click("#generate").await;
        browser.wait_for("document.querySelector('#metrics') !== null", 30).await;
        let plan_url = browser.url().await;
        let before = browser.text("#metrics").await;
        browser.screenshot(&shot("2-plan")).await;
        assert!(plan_url.contains("/plans/"), "{plan_url}");
        assert!(browser.find_all(&format!("#worker-{absent_worker}")).await.is_empty(), "the absent worker was planned");
        let member = browser.find("[id^=worker-]").await;
        let member_id = browser.attribute(&member, "id").await.trim_start_matches("worker-").to_owned();
        let row = browser.text(&format!("#worker-{member_id} td")).await;
        assert!(row.starts_with(&format!("{} {member_id}", names[&member_id])), "{row}");
        assert!(browser.text("section[aria-labelledby=metrics-heading] p.muted").await.contains(&names[&absent_worker]));
        assert_lays_out(&browser, &shot("2-plan-page"), 1366).await;

        // Move a worker to another team: the metrics change.
        let form = format!("{} form", "[id^=worker-]");
        let options = browser.find_all(&format!("{form} select[name=to] option")).await;
        assert!(options.len() >= 2, "a move needs another team to go to");
        browser.click_element(&options[1]).await;
        // A mark on this document, so that the wait below reads the page the move loads, whole,
        // and not this one while it goes.
        browser.script("window.beforeTheMove = true; return null;").await;
        browser.click(&format!("{form} button")).await;
        browser.wait_for(&format!("!window.beforeTheMove && document.readyState === 'complete' && document.querySelector('#metrics') && document.querySelector('#metrics').innerText !== {}", serde_json::Value::String(before.clone())), 30).await;
        let after = browser.text("#metrics").await;
        browser.screenshot(&shot("3-moved")).await;
        assert_ne!(before, after);

        // Publish.
        browser.click("#publish").await;
        browser.wait_for("document.body.innerText.toLowerCase().includes('published')", 30).await;
        browser.screenshot(&shot("4-published")).await;

        // The manager compares tray transport for the team: self-transport, runners, robots,
        // priced at the farm's transport costs, and puts robots in use.
        let costs = harvest::team::costs::TransportCostRule {
            from: "2026-01-01".parse().expect("date"),
            runner_pence_per_h: None,
            robot_pence_per_h: 300,
            robot_pence_per_day: 4000,
            picked_by_s: Some(15 * 3600),
        };
        harvest::db::transport_costs::set_rule(&test.db, &costs, "test").await.expect("costs");
        let team_link = browser.script(&format!(
            "return [...document.querySelectorAll('article.team')].find(a => a.querySelector('h3').innerText.startsWith({})).querySelector('.runner-split a').getAttribute('href');",
            serde_json::Value::String(LEADER.into())
        )).await;
        browser.goto(&app.url(team_link.as_str().expect("the team's link"))).await;
        browser.click("#compare-transport").await;
        browser.wait_for("document.querySelector('#transport-table') !== null", 300).await;
        let transport_rows = browser.find_all("#transport-table tbody tr").await.len();
        let priced = browser.find_all("#transport-table td[data-label='Per kg']").await.len();
        assert_eq!(priced, transport_rows, "every option priced");
        let best = browser.text("#transport-recommended").await;
        assert!(transport_rows >= 3, "self-transport, runners and robots: {transport_rows} rows");
        assert_eq!(browser.find_all("#transport-chart svg").await.len(), 1, "the chart");
        browser.script("document.querySelector('#transport').scrollIntoView(); return null;").await;
        assert_lays_out(&browser, &shot("4-transport"), 1366).await;
        // The manager puts robots in use with a row's "Use this" (one the fastest is not).
        let use_robots = browser.script("return [...document.querySelectorAll('#transport-table button[id^=use-robots-]')].map(b => b.id).pop() || null;").await;
        let use_robots = use_robots.as_str().expect("a robots row to use").to_owned();
        let robots: usize = use_robots.trim_start_matches("use-robots-").parse().expect("a robot count");
        browser.click(&format!("#{use_robots}")).await;
        browser.wait_for(&format!("document.querySelector('#transport-in-use') !== null && document.querySelector('#transport-in-use').innerText === '{robots} robots'"), 30).await;
        let chosen = browser.text("#transport-in-use").await;
        assert_eq!(browser.find_all(&format!("#{use_robots}")).await.len(), 0, "the row in use has no button");
        assert_lays_out(&browser, &shot("4-transport-robots-chosen"), 1366).await;

        // The team leader, on a phone, sees their team only.
        browser.click("form.logout button").await;
        browser.set_window(360, 800).await;
        log_in(&browser, &app, "gabi", &leader_password).await;
        browser.goto(&app.url("/team")).await;
        // The field plan is prepared in the background on the first look; the page refreshes
        // itself until it is there.
        browser.wait_for("document.querySelector('#finish-time') !== null", 180).await;
        let heading = browser.text("h1").await;
        let page = browser.text("main").await;
        browser.screenshot(&shot("5-team-leader-phone")).await;
        assert!(heading.contains(LEADER), "{heading}");
        for other in ["Ivana Toth", "Tomasz Moreno", "Andrei Brown"] {
            assert!(!page.contains(other), "{other} is on {LEADER}'s page: {page}");
        }
        assert!(!browser.find_all(".picker").await.is_empty(), "no pickers on the team page");
        // The day at a glance first, then the pickers, by name.
        let today = browser.text(".team-today").await;
        assert!(today.contains("expected finish") && today.contains(&browser.text("#finish-time").await), "{today}");
        assert_eq!(browser.text("#today-start").await, "6:00", "the farm's picking start (the default)");
        let picker = browser.text(".picker .who").await;
        let picker_id = browser.text(".picker .who .worker-id").await;
        assert_eq!(picker, format!("{} {picker_id}", names[&picker_id]));
        assert_eq!(browser.text("#transport-chosen strong").await, chosen, "the leader sees the transport in use, not the fastest ({best})");
        // With robots in use everyone picks: no runners, no pickups; the robots are named.
        assert!(today.contains(&format!("{robots} robots carry the trays")), "{today}");
        assert!(!page.contains("Runs the trays"), "{page}");
        assert!(browser.find_all(".runner").await.is_empty(), "no runners' pickups with robots");
        assert!(!browser.find_all("#all-pick-note").await.is_empty(), "the field plan says what it is");
        assert_lays_out(&browser, &shot("5-team-leader"), 360).await;

        // Without signal the page opens again from the copy the service worker kept, with
        // its stylesheet, saying when it was saved.
        browser.wait_for_service_worker(30).await;
        browser.goto(&app.url("/team")).await;
        browser.script("window.kept = null; caches.open('harvest-team-v1').then(c => c.keys()).then(k => { window.kept = k.map(r => new URL(r.url).pathname); }); return null;").await;
        browser.wait_for("window.kept && window.kept.includes('/team') && window.kept.includes('/static/app.css')", 30).await;
        assert!(browser.find_all("#saved-copy:not([hidden])").await.is_empty(), "a page with signal is no copy");
        browser.set_offline(true).await;
        browser.goto(&app.url("/team")).await;
        let notice = browser.text("#saved-copy").await;
        let offline_pickers = browser.find_all(".picker").await.len();
        let accent = browser.script("return getComputedStyle(document.querySelector('header.site')).backgroundColor;").await;
        browser.screenshot(&shot("6-team-leader-offline")).await;
        browser.set_offline(false).await;
        assert!(notice.starts_with("saved at ") && notice.ends_with("— may be out of date"), "{notice}");
        assert!(offline_pickers > 0, "the copy has the pickers");
        assert_eq!(accent, "rgb(179, 38, 46)", "the copy has its stylesheet");
        browser.goto(&app.url("/team")).await;
        assert!(browser.find_all("#saved-copy:not([hidden])").await.is_empty(), "with signal again the page is fetched anew");

        // A newer publication replaces the copy at the next look with signal: the manager
        // plans the day again without one of this team's pickers and publishes it.
        let dropped = browser.text(".picker .who .worker-id").await;
        let manager = app.manager().await;
        let replanned = manager.post(app.url(&format!("/plan/{TOMORROW}")))
            .form(&[("method", "rr3"), ("absent", absent_worker.as_str()), ("absent", dropped.as_str())])
            .send().await.expect("plan again");
        let new_plan = replanned.headers().get(reqwest::header::LOCATION).and_then(|l| l.to_str().ok()).unwrap_or_default().to_owned();
        let published = manager.post(app.url(&format!("{new_plan}/publish"))).send().await.expect("publish again");
        assert!(new_plan.starts_with("/plans/") && published.status().is_redirection(), "{new_plan}: {}", published.status());
        let worker_ids = "return [...document.querySelectorAll('.worker-id')].map(e => e.innerText.trim());";
        browser.goto(&app.url("/team")).await;
        browser.wait_for("document.querySelector('.member, .picker') !== null", 30).await;
        let online = browser.script(worker_ids).await;
        browser.set_offline(true).await;
        browser.goto(&app.url("/team")).await;
        let offline_notice = browser.text("#saved-copy").await;
        let offline = browser.script(worker_ids).await;
        browser.screenshot(&shot("7-team-leader-offline-after-republishing")).await;
        browser.set_offline(false).await;
        let has = |ids: &serde_json::Value, id: &str| ids.as_array().is_some_and(|ids| ids.iter().any(|i| i == id));
        assert!(!has(&online, &dropped), "the newer publication is shown with signal: {online}");
        assert!(offline_notice.starts_with("saved at "), "{offline_notice}");
        assert!(offline.as_array().is_some_and(|ids| ids.len() > 1) && !has(&offline, &dropped), "the copy is the newer publication: {offline}");
        browser.goto(&app.url("/plan")).await;
        assert!(browser.text("body").await.contains("403") || browser.text("h1").await.to_lowercase().contains("forbidden"));
    }
}

db_test! {
    async fn a_manager_checks_a_file_first_then_imports_it_and_pages_the_history_at_desktop_and_phone_widths(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        crate::util::add_empty_imports(&test.db, 26).await;
        let files = tempfile::tempdir().expect("upload folder");
        // A Polish office's worker list: a title above the header, Windows-1250 text.
        let list = files.path().join("workers_week_2026-W19.csv");
        std::fs::write(&list, b"Lista pracownik\xf3w\n\nWorkerID,Name,Available\nW7,Gabriela Wi\x9cniewska,yes\nW8,\xa3ucja B\xb9k,maybe\n").expect("write the list");
        let shot = |name: &str| format!("imports-{name}-{}", test.backend());
        let browser = Browser::start(1366, 900).await;
        log_in(&browser, &app, "mira", &password).await;

        // Check first, with the encoding chosen: the guesses and the reject, nothing stored.
        browser.goto(&app.url("/imports")).await;
        browser.fill("#files", &list.display().to_string()).await;
        browser.click("#encoding option[value='Windows-1250']").await;
        browser.click("#check").await;
        let heading = browser.text("#report-heading").await;
        let read_as = browser.text("ul.read-as").await;
        let rejects = browser.text("table.rejects").await;
        browser.script("document.querySelector('#report').scrollIntoView(); return null;").await;
        browser.screenshot(&shot("1-check-1366")).await;
        assert_eq!(heading, "Check — nothing was stored");
        assert!(read_as.contains("header on row 3 (1 row above it skipped)"), "{read_as}");
        assert!(read_as.contains("text in Windows-1250 (as given)"), "{read_as}");
        assert!(rejects.contains("available 'maybe' is not yes or no"), "{rejects}");
        assert_eq!(app.count("SELECT COUNT(*) FROM workers").await, 0);

        // Then import it: the name is stored as written.
        browser.fill("#files", &list.display().to_string()).await;
        browser.click("#encoding option[value='Windows-1250']").await;
        browser.click("#import").await;
        // The check's report has the same heading element: wait for the import's own.
        browser.wait_for("document.querySelector('#report-heading') && document.querySelector('#report-heading').innerText === 'Report'", 30).await;
        let name: String = harvest::on_pool!(&test.db, pool => sqlx::query_scalar("SELECT name FROM workers WHERE id = 'W7'").fetch_one(pool).await.expect("name"));
        assert_eq!(name, "Gabriela Wiśniewska");

        // The history: the latest 25, each start time on one line, and older ones a page back.
        browser.goto(&app.url("/imports")).await;
        assert_eq!(browser.find_all("table.history tbody tr").await.len(), 25);
        // The lines of a cell are the distinct tops of its text's boxes.
        let lines = browser
            .script(
                "return Math.max(...[...document.querySelectorAll('table.history td.when')].map(td => { \
                 const range = document.createRange(); range.selectNodeContents(td); \
                 return new Set([...range.getClientRects()].map(box => Math.round(box.top))).size; }));",
            )
            .await;
        assert_eq!(lines.as_i64(), Some(1), "a start time wraps over {lines} lines at 1366 px");
        browser.script("document.querySelector('#history').scrollIntoView(); return null;").await;
        browser.screenshot(&shot("2-history-1366")).await;
        browser.click("nav.pages a[rel=next]").await;
        browser.wait_for("location.search.includes('before=')", 10).await;
        assert_eq!(browser.find_all("table.history tbody tr").await.len(), 2);

        // On a phone the page does not scroll sideways; the history table scrolls in its box.
        browser.set_window(360, 800).await;
        browser.goto(&app.url("/imports")).await;
        let overflow = browser.script("return document.documentElement.scrollWidth - window.innerWidth;").await;
        browser.screenshot(&shot("3-form-360")).await;
        browser.script("document.querySelector('#history').scrollIntoView(); return null;").await;
        browser.screenshot(&shot("4-history-360")).await;
        // A list not imported yet, its encoding left to detection: the report says it assumed one.
        let next_week = files.path().join("workers_week_2026-W20.csv");
        std::fs::write(&next_week, b"WorkerID,Name,Available\nW7,Gabriela Wi\x9cniewska,yes\n").expect("write the list");
        browser.fill("#files", &next_week.display().to_string()).await;
        browser.click("#check").await;
        let assumed = browser.text("ul.read-as").await;
        assert!(assumed.contains("text in Windows-1252, assumed"), "{assumed}");
        let report_overflow = browser.script("return document.documentElement.scrollWidth - window.innerWidth;").await;
        browser.script("document.querySelector('#report').scrollIntoView(); return null;").await;
        browser.screenshot(&shot("5-check-360")).await;
        assert!(overflow.as_i64().is_some_and(|px| px <= 0), "the page scrolls sideways by {overflow} px at 360 px");
        assert!(report_overflow.as_i64().is_some_and(|px| px <= 0), "the report scrolls sideways by {report_overflow} px at 360 px");
    }
}

db_test! {
    async fn a_manager_adds_a_team_leader_on_the_people_page_who_then_logs_in_and_sees_their_team(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager_password = app.add_user("mira", Role::Manager, None).await;
        let shot = |name: &str| format!("people-{name}-{}", test.backend());
        let browser = Browser::start(1366, 1000).await;
        log_in(&browser, &app, "mira", &manager_password).await;

        browser.click("header nav a[href='/people']").await;
        browser.wait_for("location.pathname === '/people'", 10).await;
        assert_lays_out(&browser, &shot("page"), 1366).await;
        browser.fill("#login", "gabi").await;
        browser.fill("#team_leader", LEADER).await;
        browser.click("#add").await;
        browser.wait_for("document.querySelector('#created-password') !== null", 10).await;
        let password = browser.text("#created-password").await;
        assert_lays_out(&browser, &shot("added"), 1366).await;
        browser.click("form.logout button").await;
        browser.wait_for("location.pathname === '/login'", 10).await;
        log_in(&browser, &app, "gabi", &password).await;
        let landed = browser.url().await;
        let team = browser.text("main h1").await;
        browser.screenshot(&shot("leader-team")).await;
        browser.goto(&app.url("/people")).await;
        let refused = browser.text("main").await;

        assert_eq!(password.chars().count(), 20, "{password:?}");
        assert!(landed.ends_with("/team"), "{landed}");
        assert!(team.contains(LEADER), "{team}");
        assert!(refused.contains("This is for managers"), "{refused}");
    }
}

db_test! {
    async fn a_manager_reads_a_weeks_pay_at_desktop_and_phone_widths(test: TestDb) {
        let imported = harvest(&test.url, &["import", SEASON]);
        assert_eq!(imported.status.code(), Some(0), "{}", String::from_utf8_lossy(&imported.stderr));
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1366, 1000).await;
        log_in(&browser, &app, "mira", &password).await;

        browser.goto(&app.url("/pay")).await;
        let defaulted = (browser.attribute(&browser.find("#from").await, "value").await,
            browser.attribute(&browser.find("#to").await, "value").await);
        // A date input takes its value whole, as its picker gives it.
        browser.script("document.querySelector('#from').value = '2026-06-01'; document.querySelector('#to').value = '2026-06-05'; return null;").await;
        browser.click("#assess option[value='period']").await;
        browser.click("#show").await;
        browser.wait_for("location.search.includes('assess=period')", 10).await;
        let summary = browser.text("#pay-summary").await;
        let rows = browser.find_all("#pay-table tbody tr").await.len();
        let estimated = browser.script("return [...document.querySelectorAll('#pay-table td.num')].filter(td => td.innerText.endsWith('*')).length;").await;
        assert_lays_out(&browser, &format!("pay-{}", test.backend()), 1366).await;

        assert_eq!(defaulted.1, "2026-06-06", "the last day with scans");
        assert_eq!(defaulted.0, "2026-05-31", "seven days up to it");
        assert!(summary.contains("assessed per period; per spell £") && summary.contains("paid £"), "{summary}");
        assert!(rows > 50, "a row per worker who came: {rows}");
        assert!(estimated.as_i64().is_some_and(|n| n > 0), "some hours are estimated (no timesheet)");
    }
}

db_test! {
    async fn a_manager_walks_the_day_after_and_corrects_hours_and_a_team_leader_reads_yesterday_on_a_phone(test: TestDb) {
        let imported = harvest(&test.url, &["import", SEASON]);
        assert_eq!(imported.status.code(), Some(0), "{}", String::from_utf8_lossy(&imported.stderr));
        for args in [["plan", "--date", "2026-06-06"].as_slice(), &["plan", "--date", "2026-06-06", "--publish"]] {
            let output = harvest(&test.url, args);
            assert_eq!(output.status.code(), Some(0), "{}", String::from_utf8_lossy(&output.stderr));
        }
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1366, 1000).await;
        log_in(&browser, &app, "mira", &password).await;

        crate::timesheets::season_topup_worked_out(&app, &app.manager().await).await;
        browser.goto(&app.url("/")).await;
        let topup = browser.text("#season-topup").await;
        browser.click("#yesterday").await;
        browser.wait_for("location.pathname == '/day/2026-06-06'", 10).await;
        let teams = browser.find_all("#team-table tbody th").await.len();
        let charts = browser.find_all("figure.chart svg").await.len();
        assert_lays_out(&browser, &format!("day-after-{}", test.backend()), 1366).await;
        browser.click("#hours-worker option:nth-child(2)").await;
        browser.fill("#hours-paid", "7:45").await;
        browser.fill("#hours-reason", "clock out missed").await;
        browser.click("#hours-save").await;
        browser.wait_for("location.search.includes('corrected=1')", 10).await;
        let corrected = browser.text("#worker-table tbody").await;
        assert_lays_out(&browser, &format!("day-after-corrected-{}", test.backend()), 1366).await;

        browser.goto(&app.url("/settings")).await;
        browser.fill("#from-r", "2026-06-01").await;
        browser.fill("#pounds-r", "3.20").await;
        browser.click("#rate-per option[value='tray']").await;
        browser.click("#check-rate").await;
        browser.wait_for("document.querySelector('#rate-check') !== null", 10).await;
        let checked = browser.text("#rate-check").await;
        assert_lays_out(&browser, &format!("settings-{}", test.backend()), 1366).await;

        assert!(topup.starts_with('£') && topup.contains("this season"), "{topup}");
        assert!(teams >= 3, "a row per team: {teams}");
        assert_eq!(charts, 2, "the finish chart and the top-up chart");
        assert!(corrected.contains("7.75†") && corrected.contains("clock out missed"), "{corrected}");
        assert!(checked.contains("would have paid £") && checked.contains("Nothing was saved"), "{checked}");

        // A team leader on a phone: their team's latest day, kg and hours, no money.
        let leader: String = harvest::on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT team_leader FROM plan_teams ORDER BY position LIMIT 1")
                .fetch_one(pool)
                .await
                .expect("a leader")
        });
        let leader_password = app.add_user("lead", Role::TeamLeader, Some(&leader)).await;
        let phone = Browser::start(360, 800).await;
        log_in(&phone, &app, "lead", &leader_password).await;
        phone.goto(&app.url("/team")).await;
        phone.click("#team-yesterday").await;
        phone.wait_for("location.pathname == '/team/yesterday'", 10).await;
        let people = phone.find_all("#yesterday-table tbody tr").await.len();
        let text = phone.text("main").await;
        assert_lays_out(&phone, &format!("team-yesterday-{}", test.backend()), 360).await;
        assert!(people > 3, "the team's people: {people}");
        assert!(!text.contains('£'), "no pay for a team leader: {text}");
    }
}

db_test! {
    async fn a_manager_sets_transport_costs_and_sizes_a_robot_fleet_for_the_season(test: TestDb) {
        let imported = harvest(&test.url, &["import", SEASON]);
        assert_eq!(imported.status.code(), Some(0), "{}", String::from_utf8_lossy(&imported.stderr));
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1366, 1000).await;
        log_in(&browser, &app, "mira", &password).await;

        browser.goto(&app.url("/settings#transport-costs")).await;
        browser.fill("#from-c", "2026-01-01").await;
        browser.fill("#robot_per_h-c", "3").await;
        browser.fill("#robot_per_day-c", "40").await;
        browser.fill("#picked_by-c", "15:00").await;
        browser.click("#add-costs").await;
        browser.wait_for("location.search.includes('saved=1')", 10).await;
        let costs = browser.text("#cost-table tbody").await;
        assert_lays_out(&browser, &format!("settings-costs-{}", test.backend()), 1366).await;

        browser.goto(&app.url("/robots")).await;
        browser.script("document.querySelector('#from').value = '2026-06-04'; document.querySelector('#to').value = '2026-06-06'; return null;").await;
        browser.fill("#fleets", "0,4,8").await;
        browser.click("#size-fleet").await;
        browser.wait_for("document.querySelector('#fleet-table') !== null || document.querySelector('#fleet-failed') !== null", 300).await;
        let rows = browser.find_all("#fleet-table tbody tr").await.len();
        let recommended = browser.text("#fleet-recommended").await;
        let charts = browser.find_all("#fleet-chart svg").await.len();
        assert_lays_out(&browser, &format!("robots-{}", test.backend()), 1366).await;

        assert!(costs.contains("2026-01-01") && costs.contains("£3.00") && costs.contains("15:00"), "{costs}");
        assert_eq!(rows, 3, "one row per fleet size");
        assert!(recommended.starts_with("Recommended: "), "{recommended}");
        assert_eq!(charts, 1);
    }
}

db_test! {
    async fn a_manager_runs_the_season_review_and_reads_how_good_each_methods_plans_are(test: TestDb) {
        let imported = harvest(&test.url, &["import", SEASON]);
        assert!(imported.status.success(), "{}", String::from_utf8_lossy(&imported.stderr));
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let shot = |name: &str| format!("review-{name}-{}", test.backend());
        let browser = Browser::start(1366, 1000).await;
        log_in(&browser, &app, "mira", &password).await;

        // A week of the season keeps the replay short; the page follows it and then shows
        // each mode's box plots and how good each method's plans are (issue 28).
        browser.goto(&app.url("/review")).await;
        // A date input takes its value in the browser's locale when typed: set it as a script.
        browser.script("document.querySelector('#from').value = '2026-05-25'; document.querySelector('#to').value = '2026-05-31'; return null;").await;
        browser.click("#run-review").await;
        browser.wait_for("document.querySelectorAll('table.quality').length === 2", 180).await;
        let quality = browser.text("table.quality").await;
        let heading = browser.text("section.review-mode h2").await;
        let planned: usize = heading
            .rsplit(", ")
            .next()
            .and_then(|d| d.trim_end_matches(" days").parse().ok())
            .unwrap_or_else(|| panic!("{heading}"));
        assert!(quality.contains("OPT") && quality.contains(&format!(" of {planned}")), "{quality}");
        assert!(quality.contains('%'), "the median gaps: {quality}");
        browser.click("details summary").await;
        let days = browser.find_all("ul.opt-days li").await;
        assert_eq!(days.len(), 2 * planned, "OPT's gap day by day, in each mode");
        let first = browser.text_of(&days[0]).await;
        assert!(first.starts_with("2026-05-25:") && (first.contains("above the best possible") || first.contains("Proven optimal")), "{first}");
        assert_lays_out(&browser, &shot("page"), 1366).await;
        for width in WIDTHS {
            browser.set_window(width, 1000).await;
            browser.script("document.querySelector('table.quality').scrollIntoView(); return null;").await;
            browser.screenshot(&shot(&format!("quality-{width}"))).await;
        }
    }
}
