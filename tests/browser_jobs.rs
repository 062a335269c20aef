//! Pages that follow a long job in place (static/job.js), in a real headless Chromium: the
//! progress bar moves, and the result appears where the person is, with what they scrolled
//! to, what they chose and what they typed untouched and no reload; and axe-core's own check
//! fails on a page it should fail on. On both backends.

use harvest::db::users::Role;
use serde_json::Value;

use crate::browser::{SEASON, log_in};
use crate::db_test;
use crate::util::browser::Browser;
use crate::util::{harvest, sample_season_with_a_draft};
use crate::web::TestApp;

/// Run in the page once its job is under way: a mark that a reload would lose, and a record
/// of every value the progress bar takes (`window.bars`).
const WATCH: &str = r#"
window.notReloaded = true;
window.bars = [];
const look = () => {
  const bar = document.querySelector('[data-jobs] progress');
  if (bar && bar.hasAttribute('value')) { window.bars.push(Number(bar.getAttribute('value'))); }
};
look();
new MutationObserver(look).observe(document.querySelector('main'), { subtree: true, attributes: true, childList: true, characterData: true });
return null;
"#;

/// What the watch saw, once the result is in: whether the page was reloaded, the bar's
/// values, the live region's words.
async fn watched(browser: &Browser) -> (bool, Vec<u64>, String) {
    let seen = browser
        .script("return [window.notReloaded === true, window.bars || [], document.getElementById('job-announce').textContent];")
        .await;
    let bars = seen[1]
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_u64)
        .collect();
    (
        seen[0] == Value::Bool(true),
        bars,
        seen[2].as_str().unwrap_or_default().to_owned(),
    )
}

/// Whether the bar moved forward while the person waited.
fn moved(bars: &[u64]) -> bool {
    bars.windows(2).any(|pair| pair[1] > pair[0])
}

db_test! {
    async fn the_season_review_appears_in_place_keeping_the_scroll_and_the_typed_date(test: TestDb) {
        let imported = harvest(&test.url, &["import", SEASON]);
        assert!(imported.status.success(), "{}", String::from_utf8_lossy(&imported.stderr));
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(360, 560).await;
        log_in(&browser, &app, "mira", &password).await;

        browser.goto(&app.url("/review")).await;
        // Two weeks: long enough for the bar to move several times, seconds in all.
        browser.script("document.querySelector('#from').value = '2026-05-18'; document.querySelector('#to').value = '2026-05-31'; return null;").await;
        browser.click("#run-review").await;
        browser.find("#review-progress").await;
        browser.script("document.querySelector('#review-progress').scrollIntoView({ block: 'center' }); return null;").await;
        browser.screenshot(&format!("jobs-review-progress-360-{}", test.backend())).await;
        browser.script(WATCH).await;
        let refresh_hidden = browser.script("return document.querySelector('#review-progress .job-refresh').hidden;").await;
        // The person scrolls the form to the top and starts typing the next range. Room below
        // the page lets the form reach the top whatever the progress box's height: on a short
        // page the browser clamps the scroll, and a box that wraps to one line fewer would move
        // it without the page doing anything.
        let before = browser.script("document.body.style.paddingBottom = '100vh'; const form = document.querySelector('form.filters'); window.scrollTo(0, form.getBoundingClientRect().top + window.scrollY); const to = document.querySelector('#to'); to.focus(); to.value = '2026-06-02'; return [window.scrollY, form.getBoundingClientRect().top];").await;
        browser.wait_for("document.querySelectorAll('table.quality').length === 2", 240).await;
        let after = browser.script("return [window.scrollY, document.querySelector('form.filters').getBoundingClientRect().top, document.querySelector('#to').value, document.activeElement.id];").await;
        let (not_reloaded, bars, announced) = watched(&browser).await;
        browser.screenshot(&format!("jobs-review-360-{}", test.backend())).await;

        assert_eq!(refresh_hidden, Value::Bool(true), "the Refresh link is for pages without the script");
        assert!(not_reloaded, "the page was reloaded");
        assert!(before[0].as_f64().unwrap_or(0.0) > 0.0, "the page did not scroll: {before}");
        assert_eq!((&after[0], &after[1]), (&before[0], &before[1]), "the scroll position moved: {before} then {after}");
        assert_eq!(after[2], "2026-06-02", "the typed date was lost");
        assert_eq!(after[3], "to", "the focus was lost");
        assert!(moved(&bars), "the bar never moved forward: {bars:?}");
        assert!(announced.contains("Replaying the season: finished"), "{announced:?}");
    }
}

db_test! {
    async fn every_teams_split_appears_in_place_keeping_the_scroll_and_a_chosen_move(test: TestDb) {
        let plan_id = sample_season_with_a_draft(&test, crate::browser::TOMORROW).await;
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(360, 640).await;
        log_in(&browser, &app, "mira", &password).await;
        browser.goto(&app.url(&format!("/plans/{plan_id}"))).await;
        let teams = browser.find_all("article.team").await.len();

        browser.click("#simulate-runners").await;
        browser.find("#splits-progress").await;
        browser.script("document.querySelector('#splits-progress').scrollIntoView({ block: 'center' }); return null;").await;
        browser.screenshot(&format!("jobs-splits-progress-360-{}", test.backend())).await;
        browser.script(WATCH).await;
        // The person scrolls to the last team and chooses where to move its first worker.
        let last = teams - 1;
        let before = browser.script(&format!("const team = document.querySelector('#team-{last}'); team.scrollIntoView(); const move = team.querySelector('select'); move.selectedIndex = move.options.length - 1; return [team.getBoundingClientRect().top, move.value];")).await;
        browser.wait_for(&format!("!document.querySelector('#splits-progress') && document.querySelectorAll('.runner-split.split-done').length === {teams}"), 240).await;
        let after = browser.script(&format!("const team = document.querySelector('#team-{last}'); return [team.getBoundingClientRect().top, team.querySelector('select').value, document.querySelectorAll('.role-runner').length];")).await;
        let (not_reloaded, bars, announced) = watched(&browser).await;
        browser.screenshot(&format!("jobs-splits-360-{}", test.backend())).await;

        assert!(teams > 2, "{teams} teams");
        assert!(not_reloaded, "the page was reloaded");
        // Within a pixel: a page scrolls by whole pixels, a layout places by fractions.
        let shift = after[0].as_f64().unwrap_or(f64::NAN) - before[0].as_f64().unwrap_or(f64::NAN);
        assert!(shift.abs() <= 1.0, "the last team moved on the screen: {before} then {after}");
        assert_eq!(after[1], before[1], "the chosen move was lost");
        assert!(after[2].as_u64().unwrap_or(0) > 0, "no runners marked once the splits are in: {after}");
        assert!(moved(&bars), "the bar never moved forward: {bars:?}");
        assert!(announced.contains("runner splits: finished"), "{announced:?}");
    }
}

db_test! {
    async fn the_accessibility_check_fails_a_page_with_a_serious_violation(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let browser = Browser::start(1366, 800).await;
        browser.goto(&app.url("/login")).await;
        browser.script("document.querySelector('main').insertAdjacentHTML('beforeend', '<img src=\"/static/app.css\"><button></button>'); return null;").await;

        let violations = browser.accessibility_violations().await;

        assert!(violations.iter().any(|v| v.starts_with("critical image-alt")), "{violations:#?}");
        assert!(violations.iter().any(|v| v.starts_with("critical button-name") && v.contains("<button>")), "{violations:#?}");
    }
}

db_test! {
    async fn every_page_a_manager_or_a_team_leader_opens_passes_axe_core_at_both_widths(test: TestDb) {
        let plan_id = sample_season_with_a_draft(&test, crate::browser::TOMORROW).await;
        harvest::db::plans::publish(&test.db, plan_id, "test").await.expect("publish");
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1366, 900).await;
        log_in(&browser, &app, "mira", &password).await;
        let day = crate::browser::TOMORROW;
        // Each `goto` checks the page at 1366 and at 360 px (`Browser::goto`).
        for path in [
            "/".to_owned(), "/imports".to_owned(), "/plan".to_owned(), format!("/plan/{day}"),
            format!("/plans/{plan_id}"), format!("/plans/{plan_id}/teams/0"), format!("/plans/{plan_id}/print"),
            "/workers".to_owned(), "/workers/W001".to_owned(), "/review".to_owned(), "/robots".to_owned(),
            "/pay".to_owned(), "/day/2026-06-05".to_owned(), "/settings".to_owned(), "/people".to_owned(),
            "/password".to_owned(), "/no-such-page".to_owned(),
        ] {
            browser.goto(&app.url(&path)).await;
        }
        let not_found = browser.text("main").await;

        let leader = Browser::start(360, 800).await;
        let leader_password = app.add_user("piotr", Role::TeamLeader, Some(crate::team::SMALL_TEAM)).await;
        log_in(&leader, &app, "piotr", &leader_password).await;
        leader.goto(&app.url("/team")).await;
        let heading = leader.text("h1").await;
        for path in ["/team/yesterday", "/password"] {
            leader.goto(&app.url(path)).await;
        }

        assert!(not_found.contains("no such page"), "{not_found}");
        assert!(heading.contains(crate::team::SMALL_TEAM), "{heading}");
    }
}
