//! The main flows in a real headless Chromium against a real server and a fresh database, on
//! both backends. Screenshots land in `target/browser-screenshots/` (the CI artefacts).

use harvest::db::users::Role;

use crate::db_test;
use crate::util::browser::Browser;
use crate::web::TestApp;

/// Logs in through the login form as it is on the page.
async fn log_in(browser: &Browser, app: &TestApp, login: &str, password: &str) {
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
