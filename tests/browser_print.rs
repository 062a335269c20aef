//! Printing and the phone layout in a real headless Chromium, on both backends: the printable
//! plan is one A4 page per team, the team leader's page one A4 page, and the team pages and
//! the header fit a 360-px-wide phone without sideways scrolling. The plan is arranged through
//! the command line (import, plan, publish, `harvest simulate --store` per team), not by clicks.
//! Screenshots land in `target/browser-screenshots/print-*`.

use std::path::Path;

use harvest::db::users::Role;
use harvest::on_pool;

use crate::browser::{SEASON, TOMORROW, import_the_season_but_tomorrows_yields, log_in};
use crate::db_test;
use crate::util::browser::{Browser, pdf_page_count};
use crate::util::{TestDb, run_ok};
use crate::web::TestApp;

/// The sample day's largest team (27 workers, ~115 pickups per runner).
const LARGEST_TEAM: &str = "Ivana Toth";

/// A published plan for tomorrow.
struct Published {
    plan_id: i64,
    /// (position, team leader), by position.
    teams: Vec<(i32, String)>,
}

impl Published {
    fn position_of(&self, leader: &str) -> i32 {
        self.teams
            .iter()
            .find(|(_, name)| name == leader)
            .map(|(position, _)| *position)
            .expect("the team is planned")
    }
}

/// The season but tomorrow imported, then tomorrow's yields; the plan generated and
/// published; every team's split simulated and stored with the web job's five seeds.
async fn published_plan_with_splits(test: &TestDb) -> Published {
    let _season = import_the_season_but_tomorrows_yields(test);
    let yields = Path::new(SEASON).join(format!("yields_{TOMORROW}.csv"));
    run_ok(test, &["import", yields.to_str().expect("path")]);
    run_ok(test, &["plan", "--date", TOMORROW]);
    run_ok(test, &["plan", "--date", TOMORROW, "--publish"]);
    let plan_id: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
        "SELECT id FROM plans WHERE status = 'published'")
        .fetch_one(pool).await.expect("the published plan"));
    let teams: Vec<(i32, String)> = on_pool!(&test.db, pool => sqlx::query_as(
        "SELECT position, team_leader FROM plan_teams WHERE plan_id = $1 ORDER BY position")
        .bind(plan_id).fetch_all(pool).await.expect("the teams"));
    for (_, leader) in &teams {
        run_ok(
            test,
            &[
                "simulate",
                "--plan-date",
                TOMORROW,
                "--team",
                leader,
                "--seeds",
                "5",
                "--store",
            ],
        );
    }
    Published { plan_id, teams }
}

/// How far the page scrolls sideways, in CSS px (≤ 0 when it fits the window).
pub(crate) async fn sideways_overflow(browser: &Browser) -> i64 {
    browser
        .script("return document.documentElement.scrollWidth - window.innerWidth;")
        .await
        .as_i64()
        .expect("a number")
}

/// The visible buttons lower than 40 px, as their text and height.
async fn small_buttons(browser: &Browser) -> serde_json::Value {
    browser
        .script(
            "return [...document.querySelectorAll('button')]
               .filter(b => b.offsetParent !== null && b.getBoundingClientRect().height < 40)
               .map(b => b.innerText + ': ' + b.getBoundingClientRect().height);",
        )
        .await
}

db_test! {
    async fn the_printable_plan_prints_one_a4_page_per_team_and_the_team_page_fits_a_phone(test: TestDb) {
        let plan = published_plan_with_splits(&test).await;
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("mira", Role::Manager, None).await;
        let browser = Browser::start(1280, 1000).await;
        let shot = |name: &str| format!("print-{name}-{}", test.backend());
        log_in(&browser, &app, "mira", &password).await;

        browser.goto(&app.url(&format!("/plans/{}/print", plan.plan_id))).await;
        let pdf = browser.print_a4().await;
        let pickers_on_paper = browser.find_all(".print-pickers tbody tr").await.len();
        let pointers = browser.find_all(".where-else").await.len();
        let sequences = browser.find_all(".print-runners tr.sequence").await.len();
        browser.screenshot(&shot("plan")).await;

        assert!(pdf.starts_with(b"%PDF"), "not a PDF");
        assert_eq!(pdf_page_count(&pdf), plan.teams.len(), "one A4 page per team");
        let pickers: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM plan_members WHERE plan_id = $1").bind(plan.plan_id)
            .fetch_one(pool).await.expect("members"));
        let runners: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COALESCE(SUM(runners), 0) FROM runner_splits WHERE plan_id = $1").bind(plan.plan_id)
            .fetch_one(pool).await.expect("runners"));
        assert_eq!(pickers_on_paper as i64, pickers - runners, "every picker has a printed line");
        // The largest team's runners' pickup order does not fit on paper: the page says where it is.
        assert!(pointers >= 1, "no printed team points to the phone page for the pickup order");
        // Smaller teams' runners get their condensed pickup order on paper.
        assert!(sequences >= 1, "no runner's pickup order is printed");
        assert!(pointers < plan.teams.len(), "every team's pickup order was left off paper");
        // In another language, and in the pseudo-locale 40 % longer, still a page a team.
        for lang in ["ru", harvest::i18n::PSEUDO] {
            browser.goto(&app.url(&format!("/plans/{}/print?lang={lang}", plan.plan_id))).await;
            let pdf = browser.print_a4().await;
            browser.screenshot(&shot(&format!("plan-{lang}"))).await;
            assert_eq!(pdf_page_count(&pdf), plan.teams.len(), "{lang}: one A4 page per team");
        }

        // The manager's team page and the header at 360 px.
        browser.set_window(360, 800).await;
        let largest = plan.position_of(LARGEST_TEAM);
        browser.goto(&app.url(&format!("/plans/{}/teams/{largest}", plan.plan_id))).await;
        let team_overflow = sideways_overflow(&browser).await;
        let team_small_buttons = small_buttons(&browser).await;
        browser.screenshot(&shot("team-page-phone")).await;
        browser.goto(&app.url("/team")).await;
        let chooser_overflow = sideways_overflow(&browser).await;
        let header_overflow = browser.script("const h = document.querySelector('header.site'); return h.scrollWidth - h.clientWidth;").await;
        browser.screenshot(&shot("manager-team-chooser-phone")).await;

        assert!(team_overflow <= 0, "the team page scrolls sideways by {team_overflow} px at 360 px");
        assert_eq!(team_small_buttons, serde_json::json!([]), "buttons lower than 40 px");
        assert!(chooser_overflow <= 0, "/team scrolls sideways by {chooser_overflow} px at 360 px");
        assert_eq!(header_overflow, serde_json::json!(0), "the header nav does not wrap within 360 px");
    }
}

db_test! {
    async fn the_team_leaders_page_fits_a_360_px_phone_and_prints_on_one_a4_page(test: TestDb) {
        let plan = published_plan_with_splits(&test).await;
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("ivana", Role::TeamLeader, Some(LARGEST_TEAM)).await;
        let browser = Browser::start(360, 800).await;
        let shot = |name: &str| format!("print-{name}-{}", test.backend());
        log_in(&browser, &app, "ivana", &password).await;

        browser.goto(&app.url("/team")).await;
        let heading = browser.text("h1").await;
        let overflow = sideways_overflow(&browser).await;
        let buttons = small_buttons(&browser).await;
        let pickups_on_screen = browser.find_all(".pickups li").await.len();
        browser.screenshot(&shot("team-leader-phone")).await;
        let pdf = browser.print_a4().await;
        browser.goto(&app.url(&format!("/team/{TOMORROW}"))).await;
        let dated_overflow = sideways_overflow(&browser).await;

        assert!(heading.contains(LARGEST_TEAM), "{heading}");
        assert!(overflow <= 0, "/team scrolls sideways by {overflow} px at 360 px");
        assert_eq!(buttons, serde_json::json!([]), "buttons lower than 40 px");
        assert!(pickups_on_screen > 100, "the phone page keeps every pickup: {pickups_on_screen}");
        assert_eq!(pdf_page_count(&pdf), 1, "the team leader's page prints on one A4 page");
        assert!(dated_overflow <= 0, "/team/{TOMORROW} scrolls sideways by {dated_overflow} px at 360 px");
        assert_eq!(plan.teams.len(), 8, "the sample day's teams");
    }
}
