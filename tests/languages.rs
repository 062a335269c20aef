//! The crew's languages over real HTTP and the command line, on both backends: a person's
//! setting, the browser's `Accept-Language`, the switcher's cookie before logging in, English
//! for anything else; the printed sheets in each team leader's language or in one the manager
//! asks for; the People page and `harvest user add --language`.

use harvest::db::plans;
use harvest::db::users::{self, Login, Role};
use harvest::on_pool;
use reqwest::header::ACCEPT_LANGUAGE;
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::team::{DATE, SMALL_TEAM, arrange};
use crate::util::{TestDb, harvest, harvest_with_stdin, run_ok};
use crate::web::TestApp;

/// The page at `path` for `client`, with `Accept-Language: accept` when given.
async fn page(app: &TestApp, client: &Client, path: &str, accept: Option<&str>) -> String {
    let mut request = client.get(app.url(path));
    if let Some(accept) = accept {
        request = request.header(ACCEPT_LANGUAGE, accept);
    }
    let response = request.send().await.expect("GET");
    assert_eq!(response.status(), StatusCode::OK, "{path}");
    response.text().await.expect("the page")
}

/// The `lang` of a page's `<html>`.
fn lang_of(html: &str) -> &str {
    let start = html.find("<html lang=\"").expect("<html lang") + "<html lang=\"".len();
    &html[start..start + html[start..].find('"').expect("the closing quote")]
}

/// The published sample day with the small team's field plan stored.
pub(crate) async fn published_small_team(test: &TestDb) -> i64 {
    let day = arrange(test).await;
    plans::publish(&test.db, day.plan_id, "test")
        .await
        .expect("publish")
        .expect("published");
    run_ok(
        test,
        &[
            "simulate",
            "--plan-date",
            DATE,
            "--team",
            SMALL_TEAM,
            "--seeds",
            "2",
            "--store",
        ],
    );
    day.plan_id
}

db_test! {
    async fn a_russian_team_leader_gets_the_russian_page_and_print_and_the_browser_decides_without_a_setting(test: TestDb) {
        let plan_id = published_small_team(&test).await;
        let app = TestApp::spawn(&test).await;
        let added = harvest_with_stdin(&test.url, &[], &[
            "user", "add", "--login", "piotr", "--role", "team_leader", "--team-leader", SMALL_TEAM,
            "--language", "ru", "--password-stdin",
        ], "piotr-secret-password\n");
        assert!(String::from_utf8_lossy(&added.stdout).contains("Created team_leader piotr for the team of Piotr Ivanova, in ru."));
        assert_eq!(added.status.code(), Some(0), "{}", String::from_utf8_lossy(&added.stderr));
        let russian = app.browser();
        app.log_in(&russian, "piotr", "piotr-secret-password").await;

        // Their setting wins over the browser's.
        let team = page(&app, &russian, "/team", Some("pl,en;q=0.5")).await;
        assert_eq!(lang_of(&team), "ru");
        assert!(team.contains(&format!("Бригада: {SMALL_TEAM}")), "the heading in Russian, the name as written");
        assert!(team.contains("суббота, 6 июня 2026 г."), "the date in Russian");
        assert!(team.contains("Ожидаемое окончание:"), "the field plan in Russian");
        assert!(team.contains("<th scope=\"col\">Сборщик</th>"), "the printed sheet in Russian");
        assert!(team.contains("data-notice=\"сохранено в {time} — может быть устаревшим\""), "the offline notice in Russian");
        assert!(!team.contains("Expected finish"), "no English left on the team leader's page");
        let yesterday = page(&app, &russian, "/team/yesterday", None).await;
        assert_eq!(lang_of(&yesterday), "ru");
        assert!(yesterday.contains("Вчера: бригада"), "the day after in Russian");
        let password = page(&app, &russian, "/password", None).await;
        assert!(password.contains("Сменить пароль") && lang_of(&password) == "ru");

        // The manager's sheets: each team in its leader's language, or all in one asked for.
        let manager = app.manager().await;
        let sheets = page(&app, &manager, &format!("/plans/{plan_id}/print"), Some("ru")).await;
        assert_eq!(lang_of(&sheets), "en", "the manager's page around the sheets stays English");
        let teams: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM plan_teams WHERE plan_id = $1").bind(plan_id).fetch_one(pool).await.expect("teams"));
        assert_eq!(sheets.matches("<div class=\"print-team\" lang=\"ru\">").count(), 1, "Piotr's sheet in Russian");
        assert_eq!(sheets.matches("<div class=\"print-team\" lang=\"en\">").count() as i64, teams - 1, "the others in English");
        assert!(sheets.contains(&format!("Бригада: {SMALL_TEAM} · суббота, 6 июня 2026 г.")), "the Russian sheet's heading");
        let polish = page(&app, &manager, &format!("/plans/{plan_id}/print?lang=pl"), None).await;
        assert_eq!(polish.matches("<div class=\"print-team\" lang=\"pl\">").count() as i64, teams, "every sheet in Polish");
        assert!(polish.contains(&format!("Brygada: {SMALL_TEAM}")));
        let unknown = manager.get(app.url(&format!("/plans/{plan_id}/print?lang=xx"))).send().await.expect("GET");
        assert_eq!(unknown.status(), StatusCode::NOT_FOUND, "a language we do not have is no sheet");

        // A team leader without a setting: their browser's language, then English.
        let leader = app.team_leader(SMALL_TEAM).await;
        let polish = page(&app, &leader, "/team", Some("pl-PL,pl;q=0.9,en;q=0.8")).await;
        assert_eq!(lang_of(&polish), "pl");
        assert!(polish.contains(&format!("Brygada: {SMALL_TEAM}")) && polish.contains("sobota, 6 czerwca 2026"));
        let fallback = page(&app, &leader, "/team", Some("fr-FR,de;q=0.8")).await;
        assert_eq!(lang_of(&fallback), "en", "an unknown language falls back to English");
        assert!(fallback.contains(&format!("Team of {SMALL_TEAM}")) && fallback.contains("Saturday 6 June 2026"));
        // The kept page of one language is not served in another.
        let again = page(&app, &leader, "/team", Some("pl")).await;
        assert_eq!(lang_of(&again), "pl");
    }
}

db_test! {
    async fn the_switcher_saves_a_persons_language_and_before_logging_in_keeps_it_in_a_cookie(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let visitor = app.browser();
        let login = page(&app, &visitor, "/login", Some("uk")).await;
        assert_eq!(lang_of(&login), "uk", "the login page follows the browser");
        assert!(login.contains("Увійти"));

        let switched = visitor.post(app.url("/language")).header("Referer", app.url("/login?next=/team"))
            .form(&[("language", "es")]).send().await.expect("POST /language");
        assert_eq!(switched.status(), StatusCode::SEE_OTHER);
        assert_eq!(switched.headers()["location"], "/login?next=/team", "back to the page it was on");
        let login = page(&app, &visitor, "/login", Some("uk")).await;
        assert_eq!(lang_of(&login), "es", "the switcher's choice over the browser's");
        let refused = visitor.post(app.url("/login")).form(&[("login", "nobody"), ("password", "x"), ("next", "")])
            .send().await.expect("POST /login");
        assert_eq!(refused.status(), StatusCode::UNAUTHORIZED);
        assert!(refused.text().await.expect("page").contains("Usuario o contraseña incorrectos."), "the refusal in Spanish");

        let password = app.add_user("ivana", Role::TeamLeader, Some("Ivana Toth")).await;
        app.log_in(&visitor, "ivana", &password).await;
        let switched = visitor.post(app.url("/language")).header("Referer", app.url("/team"))
            .form(&[("language", "bg")]).send().await.expect("POST /language");
        assert_eq!(switched.headers()["location"], "/team");
        let (user, _) = users::find_user(&test.db, &Login::parse("ivana").expect("login")).await.expect("find").expect("user");
        assert_eq!(user.language.as_deref(), Some("bg"), "a signed-in person's choice is their setting");
        let home = page(&app, &visitor, "/team", Some("es")).await;
        assert_eq!(lang_of(&home), "bg");
        assert!(home.contains("Още няма публикуван план за вашия екип."), "{home}");
        let events: i64 = on_pool!(&test.db, pool => sqlx::query_scalar(
            "SELECT COUNT(*) FROM audit_events WHERE action = 'user_language'").fetch_one(pool).await.expect("events"));
        assert_eq!(events, 1, "the change is in the audit trail");

        let unknown = visitor.post(app.url("/language")).form(&[("language", "xx")]).send().await.expect("POST");
        assert_eq!(unknown.status(), StatusCode::NOT_FOUND);
        let elsewhere = visitor.post(app.url("/language")).header("Referer", "http://evil.example//evil.example/")
            .form(&[("language", "ro")]).send().await.expect("POST");
        assert_eq!(elsewhere.headers()["location"], "/team", "never back to another site");
    }
}

db_test! {
    async fn a_manager_sets_a_language_on_the_people_page_and_the_command_line_refuses_one_we_do_not_have(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        app.add_user("nabin", Role::TeamLeader, Some("Nabin Gurung")).await;

        let set = manager.post(app.url("/people/nabin/language")).form(&[("language", "ne")]).send().await.expect("POST");
        assert_eq!(set.status(), StatusCode::SEE_OTHER);
        let people = page(&app, &manager, "/people?done=language:nabin", None).await;
        assert!(people.contains("nabin&#39;s language is set."), "the notice");
        assert!(people.contains("<option value=\"ne\" lang=\"ne\" selected>नेपाली</option>"), "the language shown as set");
        let refused = manager.post(app.url("/people/nabin/language")).form(&[("language", "klingon")]).send().await.expect("POST");
        assert_eq!(refused.status(), StatusCode::BAD_REQUEST);
        assert!(refused.text().await.expect("page").contains("here is no language"));
        let cleared = manager.post(app.url("/people/nabin/language")).form(&[("language", "")]).send().await.expect("POST");
        assert_eq!(cleared.status(), StatusCode::SEE_OTHER);
        let (user, _) = users::find_user(&test.db, &Login::parse("nabin").expect("login")).await.expect("find").expect("user");
        assert_eq!(user.language, None, "back to the browser's");

        let bad = harvest(&test.url, &["user", "add", "--login", "ana", "--role", "manager", "--language", "xx"]);
        assert_eq!(bad.status.code(), Some(1));
        let said = String::from_utf8_lossy(&bad.stderr);
        assert!(said.contains("there is no language \"xx\"") && said.contains("ru"), "{said}");
        assert_eq!(app.count("SELECT COUNT(*) FROM users WHERE login = 'ana'").await, 0, "nothing created");
        let set = run_ok(&test, &["user", "language", "--login", "nabin", "--language", "es-MX"]);
        assert!(set.contains("nabin sees their pages in Español (es)."), "{set}");
        let help = run_ok(&test, &["user", "add", "--help"]);
        assert!(help.contains("--language"), "{help}");
    }
}
