//! The team leader's page in each language in a real headless Chromium, on both backends: at
//! 360 px every language — and the pseudo-locale, 40 % longer with accents — fits without
//! sideways scrolling or a word broken across lines; the switcher works before and after
//! logging in; the printed sheet stays one A4 page; the offline copy keeps the language it
//! was saved in. Screenshots: `target/browser-screenshots/languages-*`.

use harvest::db::users::Role;
use harvest::i18n::{Lang, PSEUDO};

use crate::browser::log_in;
use crate::browser_print::sideways_overflow;
use crate::db_test;
use crate::languages::published_small_team;
use crate::util::browser::{Browser, pdf_page_count};
use crate::web::TestApp;

/// The words of the page's main part that the browser broke across two lines (a word
/// being what lies between spaces and dashes), as `word (element)`.
const BROKEN_WORDS: &str = r#"
const broken = [];
const walker = document.createTreeWalker(document.querySelector('main'), NodeFilter.SHOW_TEXT);
for (let node = walker.nextNode(); node; node = walker.nextNode()) {
  const element = node.parentElement;
  if (!element || element.offsetParent === null) { continue; }
  const words = /[^\s\-–—\/·,()]+/g;
  for (let m = words.exec(node.textContent); m; m = words.exec(node.textContent)) {
    if (m[0].length < 2) { continue; }
    const range = document.createRange();
    range.setStart(node, m.index);
    range.setEnd(node, m.index + m[0].length);
    const lines = new Set([...range.getClientRects()].filter(r => r.width > 0).map(r => Math.round(r.top)));
    if (lines.size > 1) { broken.push(m[0] + ' (' + element.tagName.toLowerCase() + ')'); }
  }
}
return broken;
"#;

/// Sets the signed-in person's language through the switcher's route, as its form does.
async fn choose(browser: &Browser, code: &str) {
    let sent = browser
        .script(&format!(
            "window.chosen = null; fetch('/language', {{ method: 'POST', body: new URLSearchParams({{ language: '{code}' }}) }}).then(r => {{ window.chosen = r.status; }}); return null;"
        ))
        .await;
    assert!(sent.is_null());
    browser.wait_for("window.chosen !== null", 10).await;
}

db_test! {
    async fn the_team_leaders_page_fits_a_phone_in_every_language_and_keeps_its_language_offline(test: TestDb) {
        published_small_team(&test).await;
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("piotr", Role::TeamLeader, Some(crate::team::SMALL_TEAM)).await;
        let browser = Browser::start(360, 800).await;
        let shot = |name: &str| format!("languages-{name}-{}", test.backend());

        // Before logging in: the switcher on the login page.
        browser.goto(&app.url("/login")).await;
        browser.script("document.querySelector('#language').value = 'pl'; return null;").await;
        browser.click("form.languages button[type=submit]").await;
        browser.wait_for("document.documentElement.lang === 'pl'", 10).await;
        assert_eq!(browser.text("h1").await, "Zaloguj");
        browser.screenshot(&shot("login-pl")).await;
        log_in(&browser, &app, "piotr", &password).await;
        browser.goto(&app.url("/team")).await;
        assert_eq!(browser.script("return document.documentElement.lang;").await, "pl", "the cookie's choice");

        let mut codes: Vec<&str> = vec![PSEUDO];
        codes.extend(Lang::offered().map(|l| l.code()));
        for code in codes {
            choose(&browser, code).await;
            browser.goto(&app.url("/team")).await;
            browser.wait_for("document.querySelector('#finish-time') !== null", 60).await;
            let lang = browser.script("return document.documentElement.lang;").await;
            let overflow = sideways_overflow(&browser).await;
            let broken = browser.script(BROKEN_WORDS).await;
            browser.screenshot(&shot(&format!("team-{code}"))).await;
            assert_eq!(lang, code, "the page is tagged with its language");
            assert!(overflow <= 0, "{code}: /team scrolls sideways by {overflow} px at 360 px");
            assert_eq!(broken, serde_json::json!([]), "{code}: words broken across lines at 360 px");
            if code == PSEUDO || code == "ru" {
                browser.assert_accessible().await;
                let pdf = browser.print_a4().await;
                assert_eq!(pdf_page_count(&pdf), 1, "{code}: the team's sheet prints on one A4 page");
            }
        }

        // Saved in Russian, the copy stays Russian offline, whatever is chosen since.
        choose(&browser, "ru").await;
        browser.wait_for_service_worker(30).await;
        browser.goto(&app.url("/team")).await;
        browser.script("window.kept = null; caches.open('harvest-team-v1').then(c => c.keys()).then(k => { window.kept = k.map(r => new URL(r.url).pathname); }); return null;").await;
        browser.wait_for("window.kept && window.kept.includes('/team')", 30).await;
        choose(&browser, "es").await;
        browser.set_offline(true).await;
        browser.goto(&app.url("/team")).await;
        let notice = browser.text("#saved-copy").await;
        let lang = browser.script("return document.documentElement.lang;").await;
        let heading = browser.text("h1").await;
        browser.screenshot(&shot("offline-ru")).await;
        browser.set_offline(false).await;
        assert!(notice.starts_with("сохранено в ") && notice.ends_with("— может быть устаревшим"), "{notice}");
        assert_eq!(lang, "ru");
        assert!(heading.starts_with("Бригада: "), "{heading}");
    }
}
