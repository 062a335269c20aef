//! The People page, changing one's own password, `harvest user password`,
//! `harvest user disable` and `harvest user enable`, session limits and the audit trail of user management, over real
//! HTTP on both backends.

use std::time::Duration;

use harvest::db::users::{self, Login, Role};
use harvest::on_pool;
use harvest::web::WebConfig;
use reqwest::header::LOCATION;
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::util::{TestDb, harvest_with_stdin};
use crate::web::TestApp;

const DAY: &str = "WorkerID,FieldID,Weight,Date,Time\n001,F0,4000,2026-05-04,07:00:00\n";

fn location(response: &reqwest::Response) -> &str {
    response
        .headers()
        .get(LOCATION)
        .and_then(|value| value.to_str().ok())
        .unwrap_or_default()
}

/// The text of the element with `id` in `page` (up to the next tag).
fn text_of(page: &str, id: &str) -> Option<String> {
    let after = page.split(&format!("id=\"{id}\">")).nth(1)?;
    after.split('<').next().map(str::to_owned)
}

/// The status of `GET path` for `client`.
async fn status_of(app: &TestApp, client: &Client, path: &str) -> StatusCode {
    client
        .get(app.url(path))
        .send()
        .await
        .expect("GET")
        .status()
}

/// Runs `harvest` on the app's database with `stdin`, as the operating system's user
/// `farmhand`.
fn harvest_as_farmhand(test: &TestDb, args: &[&str], stdin: &str) -> std::process::Output {
    let output = harvest_with_stdin(&test.url, &[("USER", "farmhand")], args, stdin);
    assert_eq!(
        output.status.code(),
        Some(0),
        "harvest {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// A second browser logged in as `login` with `password`, checked to be in.
async fn signed_in(app: &TestApp, login: &str, password: &str) -> Client {
    let client = app.browser();
    let response = app.log_in(&client, login, password).await;
    assert_eq!(
        response.status(),
        StatusCode::SEE_OTHER,
        "logging in as {login}"
    );
    client
}

db_test! {
    async fn a_manager_adds_a_team_leader_whose_password_is_shown_once_and_logs_in(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let added = manager
            .post(app.url("/people"))
            .form(&[("login", "Ivana"), ("role", "team_leader"), ("team_leader", "Ivana Horvat")])
            .send()
            .await
            .expect("POST /people");

        assert_eq!(added.status(), StatusCode::OK);
        let page = added.text().await.expect("body");
        let password = text_of(&page, "created-password").expect("the password is shown");
        assert_eq!(password.chars().count(), 20, "{page}");
        assert_eq!(text_of(&page, "created-login").as_deref(), Some("ivana"));
        let leader = app.browser();
        let login = app.log_in(&leader, "ivana", &password).await;
        assert_eq!(location(&login), "/team");
        let team = leader.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");
        assert!(team.contains("Team of Ivana Horvat"), "{team}");
        let later = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(!later.contains(&password), "the password is shown again");
        assert!(later.contains("boss</strong> · Added a login: added team_leader ivana for the team of Ivana Horvat"), "{later}");
        let ivana = later.split("id=\"person-ivana\"").nth(1).expect("ivana is listed");
        let ivana = ivana.split("</li>").next().expect("her card");
        assert!(ivana.contains("Team leader") && !ivana.contains("Last signed in: never"), "{ivana}");
        assert_eq!(status_of(&app, &leader, "/people").await, StatusCode::FORBIDDEN);
    }
}

db_test! {
    async fn a_login_taken_or_a_team_leader_without_a_team_is_refused_beside_its_field(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let taken = manager.post(app.url("/people")).form(&[("login", "boss"), ("role", "manager"), ("team_leader", "")]).send().await.expect("POST");
        let no_team = manager.post(app.url("/people")).form(&[("login", "mira"), ("role", "team_leader"), ("team_leader", " ")]).send().await.expect("POST");
        let bad_login = manager.post(app.url("/people")).form(&[("login", "a b"), ("role", "manager"), ("team_leader", "")]).send().await.expect("POST");

        assert_eq!(taken.status(), StatusCode::BAD_REQUEST);
        assert!(taken.text().await.expect("body").contains("id=\"login-error\">There is already a user boss."));
        assert_eq!(no_team.status(), StatusCode::BAD_REQUEST);
        let page = no_team.text().await.expect("body");
        assert!(page.contains("id=\"team-error\">"), "{page}");
        assert!(page.contains("value=\"mira\""), "the login typed is kept: {page}");
        assert_eq!(bad_login.status(), StatusCode::BAD_REQUEST);
        assert_eq!(app.count("SELECT COUNT(*) FROM users").await, 1);
        assert_eq!(app.count("SELECT COUNT(*) FROM audit_events").await, 1, "a refused add was recorded: only adding boss is");
    }
}

db_test! {
    async fn linking_a_team_leader_to_another_team_shows_that_team_at_once(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader("Ivana").await;
        let before = leader.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");

        let linked = manager.post(app.url("/people/leader/team")).form(&[("team_leader", "Mira Kovač")]).send().await.expect("POST");
        let manager_linked = manager.post(app.url("/people/boss/team")).form(&[("team_leader", "Mira")]).send().await.expect("POST");

        assert!(before.contains("Team of Ivana"), "{before}");
        assert_eq!(linked.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&linked), "/people?done=team:leader");
        let after = leader.get(app.url("/team")).send().await.expect("GET").text().await.expect("body");
        assert!(after.contains("Team of Mira Kovač"), "the kept session named the old team: {after}");
        assert_eq!(manager_linked.status(), StatusCode::BAD_REQUEST);
        assert!(manager_linked.text().await.expect("body").contains("only a team leader is linked to a team"));
        let trail = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(trail.contains("linked leader to the team of Mira Kovač (was Ivana)"), "{trail}");
    }
}

db_test! {
    async fn disabling_a_login_ends_its_kept_session_and_its_tokens_but_not_ones_own(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let leader = app.team_leader("Ivana").await;
        let token = app.api_token(Role::Manager).await;
        assert_eq!(status_of(&app, &leader, "/team").await, StatusCode::OK, "the session is kept now");

        let disabled = manager.post(app.url("/people/leader/disable")).send().await.expect("POST");
        let script_disabled = manager.post(app.url("/people/script/disable")).send().await.expect("POST");
        let own = manager.post(app.url("/people/boss/disable")).send().await.expect("POST");

        assert_eq!(disabled.status(), StatusCode::SEE_OTHER);
        assert_eq!(script_disabled.status(), StatusCode::SEE_OTHER);
        assert_eq!(status_of(&app, &leader, "/team").await, StatusCode::SEE_OTHER, "the kept session still lets them in");
        let api = Client::new().get(app.url("/api/v1/stats")).bearer_auth(&token).send().await.expect("GET");
        assert_eq!(api.status(), StatusCode::UNAUTHORIZED);
        let again = app.log_in(&app.browser(), "leader", "leader-secret-password").await;
        assert_eq!(again.status(), StatusCode::UNAUTHORIZED, "a disabled login logs in");
        assert_eq!(own.status(), StatusCode::BAD_REQUEST);
        assert!(own.text().await.expect("body").contains("You cannot disable your own login"));
        assert_eq!(status_of(&app, &manager, "/people").await, StatusCode::OK);
        let page = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(page.contains("disabled leader; 1 session(s) ended, 0 API token(s) revoked"), "{page}");
        assert!(page.contains("disabled script; 0 session(s) ended, 1 API token(s) revoked"), "{page}");
        assert!(!page.contains("action=\"/people/leader/disable\""), "a disabled login is offered for disabling");
    }
}

db_test! {
    async fn a_disabled_login_is_enabled_again_with_a_new_password_shown_once(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let _ = app.team_leader("Ivana").await;
        let not_disabled = manager.post(app.url("/people/leader/enable")).send().await.expect("POST");
        manager.post(app.url("/people/leader/disable")).send().await.expect("POST");

        let enabled = manager.post(app.url("/people/leader/enable")).send().await.expect("POST");

        assert_eq!(not_disabled.status(), StatusCode::BAD_REQUEST);
        assert!(not_disabled.text().await.expect("body").contains("Leader is not disabled"));
        assert_eq!(enabled.status(), StatusCode::OK);
        let page = enabled.text().await.expect("body");
        assert!(page.contains("Enabled again: team leader <strong id=\"created-login\">leader</strong>"), "{page}");
        let password = text_of(&page, "created-password").expect("the new password is shown");
        assert!(page.contains("action=\"/people/leader/disable\""), "the enabled login is not offered for disabling: {page}");
        let old = app.log_in(&app.browser(), "leader", "leader-secret-password").await;
        assert_eq!(old.status(), StatusCode::UNAUTHORIZED, "the old password still works");
        signed_in(&app, "leader", &password).await;
        let later = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(!later.contains(&password), "the password is shown again");
        assert!(later.contains("Enabled a login again: enabled leader again, with a new password"), "{later}");
    }
}

db_test! {
    async fn a_manager_gives_a_team_leader_who_forgot_theirs_a_new_password_and_ends_their_sessions(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let phone = app.team_leader("Ivana").await;
        assert_eq!(status_of(&app, &phone, "/team").await, StatusCode::OK, "the session is kept now");

        let reset = manager.post(app.url("/people/leader/password")).send().await.expect("POST");
        let own = manager.post(app.url("/people/boss/password")).send().await.expect("POST");

        assert_eq!(reset.status(), StatusCode::OK);
        let page = reset.text().await.expect("body");
        let password = text_of(&page, "created-password").expect("the new password is shown");
        assert_eq!(status_of(&app, &phone, "/team").await, StatusCode::SEE_OTHER, "the kept session still lets them in");
        signed_in(&app, "leader", &password).await;
        assert_eq!(own.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&own), "/password", "one's own password is changed with the old one");
        let trail = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(trail.contains("changed the password of leader; 1 other session(s) ended"), "{trail}");
    }
}

db_test! {
    async fn the_command_line_enables_a_disabled_login_with_the_password_given(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let _ = app.team_leader("Ivana").await;
        harvest_as_farmhand(&test, &["user", "disable", "--login", "leader"], "");

        let enabled = harvest_as_farmhand(&test, &["user", "enable", "--login", "leader", "--password-stdin", "--json"], "a-brand-new-password\n");

        let enabled: serde_json::Value = serde_json::from_slice(&enabled.stdout).expect("JSON");
        assert_eq!(enabled["login"], "leader");
        assert_eq!(enabled["disabled"], false);
        assert!(enabled["password"].is_null(), "a given password is printed");
        signed_in(&app, "leader", "a-brand-new-password").await;
        let again = harvest_with_stdin(&test.url, &[], &["user", "enable", "--login", "leader"], "");
        assert_eq!(again.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&again.stderr).contains("leader is not disabled"));
    }
}

db_test! {
    async fn changing_ones_password_keeps_this_session_and_ends_the_others_kept_ones_too(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let phone = app.team_leader("Ivana").await;
        let laptop = signed_in(&app, "leader", "leader-secret-password").await;
        assert_eq!(status_of(&app, &laptop, "/team").await, StatusCode::OK, "the laptop's session is kept now");
        let change = |current: &'static str, new: &'static str, repeat: &'static str| {
            phone.post(app.url("/password")).form(&[("current", current), ("new", new), ("repeat", repeat)]).send()
        };

        let wrong = change("not-my-password", "a-new-long-password", "a-new-long-password").await.expect("POST");
        let differ = change("leader-secret-password", "a-new-long-password", "a-new-long-passwort").await.expect("POST");
        let short = change("leader-secret-password", "short", "short").await.expect("POST");
        assert_eq!(status_of(&app, &laptop, "/team").await, StatusCode::OK, "a refused change ended a session");
        let changed = change("leader-secret-password", "a-new-long-password", "a-new-long-password").await.expect("POST");

        assert_eq!(wrong.status(), StatusCode::BAD_REQUEST);
        assert!(wrong.text().await.expect("body").contains("id=\"current-error\">This is not your current password."));
        assert_eq!(differ.status(), StatusCode::BAD_REQUEST);
        assert!(differ.text().await.expect("body").contains("id=\"repeat-error\">"));
        assert_eq!(short.status(), StatusCode::BAD_REQUEST);
        assert!(short.text().await.expect("body").contains("id=\"new-error\">A password has at least 10 characters."));
        assert_eq!(changed.status(), StatusCode::OK);
        let page = changed.text().await.expect("body");
        assert!(page.contains("You were logged out everywhere else (1 other session)."), "{page}");
        assert_eq!(status_of(&app, &phone, "/team").await, StatusCode::OK);
        assert_eq!(status_of(&app, &laptop, "/team").await, StatusCode::SEE_OTHER, "the kept session of the laptop still lets it in");
        let old = app.log_in(&app.browser(), "leader", "leader-secret-password").await;
        assert_eq!(old.status(), StatusCode::UNAUTHORIZED);
        signed_in(&app, "leader", "a-new-long-password").await;
        assert_eq!(
            app.count("SELECT COUNT(*) FROM audit_events WHERE action = 'user_password' AND login = 'leader'").await,
            1
        );
    }
}

db_test! {
    async fn a_password_set_or_a_login_disabled_from_the_command_line_ends_the_servers_kept_sessions(test: TestDb) {
        // Short enough for the test to wait out; the server asks the database after it.
        let config = WebConfig { session_cache_life: Duration::from_millis(300), ..WebConfig::default() };
        let app = TestApp::spawn_with(&test, config).await;
        let leader = app.team_leader("Ivana").await;
        let manager = app.manager().await;
        assert_eq!(status_of(&app, &leader, "/team").await, StatusCode::OK, "the session is kept now");
        assert_eq!(status_of(&app, &manager, "/").await, StatusCode::OK, "the session is kept now");

        let password = harvest_as_farmhand(&test, &["user", "password", "--login", "leader", "--password-stdin"], "another-long-password\n");
        let disabled = harvest_as_farmhand(&test, &["user", "disable", "--login", "boss", "--json"], "");
        tokio::time::sleep(Duration::from_millis(400)).await;

        assert!(String::from_utf8_lossy(&password.stdout).contains("Changed the password of leader; 1 session(s) ended."));
        let disabled: serde_json::Value = serde_json::from_slice(&disabled.stdout).expect("JSON");
        assert_eq!(disabled["login"], "boss");
        assert_eq!(status_of(&app, &leader, "/team").await, StatusCode::SEE_OTHER);
        assert_eq!(status_of(&app, &manager, "/").await, StatusCode::SEE_OTHER);
        signed_in(&app, "leader", "another-long-password").await;
        let who: Vec<String> = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT login FROM audit_events ORDER BY id").fetch_all(pool).await.expect("events")
        });
        assert_eq!(who, ["test", "test", "cli:farmhand", "cli:farmhand"]);
    }
}

db_test! {
    async fn the_command_line_generates_a_password_when_none_is_given_and_lists_the_last_sign_in(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        app.team_leader("Ivana").await;

        let output = harvest_as_farmhand(&test, &["user", "password", "--login", "LEADER", "--json"], "");
        let list = harvest_as_farmhand(&test, &["user", "list"], "");

        let answer: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
        assert_eq!(answer["login"], "leader");
        assert_eq!(answer["sessions_ended"], 1);
        let password = answer["password"].as_str().expect("a generated password");
        signed_in(&app, "leader", password).await;
        let list = String::from_utf8_lossy(&list.stdout);
        assert!(list.contains("leader  team_leader (Ivana)  0 API tokens  last signed in 20"), "{list}");
    }
}

db_test! {
    async fn a_session_unused_for_the_idle_time_or_past_its_lifetime_is_refused(test: TestDb) {
        let config = WebConfig { session_cache_life: Duration::ZERO, ..WebConfig::default() };
        let app = TestApp::spawn_with(&test, config).await;
        let idle = app.team_leader("Ivana").await;
        let old = app.manager().await;
        let now = harvest::db::now().unix_s();
        let db = test.db.clone();
        let user_id = |login: &'static str| {
            let db = db.clone();
            async move { users::find_user(&db, &Login::parse(login).expect("login")).await.expect("find").expect("user").0.id }
        };
        let (leader_id, boss_id) = (user_id("leader").await, user_id("boss").await);
        on_pool!(&test.db, pool => {
            // 11 h unused: still in, and its use is stored again.
            sqlx::query("UPDATE sessions SET last_seen_at = $1 WHERE user_id = $2").bind(now - 11 * 3600).bind(leader_id).execute(pool).await.expect("age");
            // Past its week, although used a minute ago.
            sqlx::query("UPDATE sessions SET expires_at = $1, last_seen_at = $1 WHERE user_id = $2").bind(now - 60).bind(boss_id).execute(pool).await.expect("age");
        });

        assert_eq!(status_of(&app, &idle, "/team").await, StatusCode::OK);
        let seen: i64 = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT last_seen_at FROM sessions WHERE user_id = $1").bind(leader_id).fetch_one(pool).await.expect("seen")
        });
        assert!(seen >= now, "the use was not stored: {seen} < {now}");
        on_pool!(&test.db, pool => {
            sqlx::query("UPDATE sessions SET last_seen_at = $1 WHERE user_id = $2").bind(now - 12 * 3600 - 1).bind(leader_id).execute(pool).await.expect("age");
        });
        assert_eq!(status_of(&app, &idle, "/team").await, StatusCode::SEE_OTHER, "12 h unused and still in");
        assert_eq!(status_of(&app, &old, "/").await, StatusCode::SEE_OTHER, "past its lifetime and still in");
    }
}

db_test! {
    async fn the_session_limits_are_the_servers_settings(test: TestDb) {
        let limits = users::SessionLimits { lifetime_s: 3600, idle_s: 600 };
        let config = WebConfig { session_limits: limits, session_cache_life: Duration::ZERO, ..WebConfig::default() };
        let app = TestApp::spawn_with(&test, config).await;
        app.add_user("anna", Role::Manager, None).await;

        let response = app.log_in(&app.browser(), "anna", "anna-secret-password").await;

        let cookie = response.headers().get(reqwest::header::SET_COOKIE).and_then(|v| v.to_str().ok()).unwrap_or_default().to_owned();
        assert!(cookie.contains("Max-Age=3600"), "{cookie}");
        let (created, expires): (i64, i64) = on_pool!(&test.db, pool => {
            sqlx::query_as("SELECT created_at, expires_at FROM sessions").fetch_one(pool).await.expect("session")
        });
        assert_eq!(expires - created, 3600);
        let client = signed_in(&app, "anna", "anna-secret-password").await;
        on_pool!(&test.db, pool => {
            sqlx::query("UPDATE sessions SET last_seen_at = last_seen_at - 601").execute(pool).await.expect("age");
        });
        assert_eq!(status_of(&app, &client, "/").await, StatusCode::SEE_OTHER, "10 minutes unused and still in");
    }
}

db_test! {
    async fn a_manager_makes_a_token_on_the_page_sees_it_once_and_can_revoke_it(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let made = manager.post(app.url("/people/tokens")).form(&[("name", "packhouse")]).send().await.expect("POST");
        assert_eq!(made.status(), StatusCode::OK);
        let page = made.text().await.expect("body");
        let token = page
            .split("<code>")
            .filter_map(|part| part.split("</code>").next())
            .find(|code| code.starts_with("hvt_"))
            .expect("the new token is shown")
            .to_owned();
        let push = Client::new()
            .post(app.url("/api/v1/imports?name=day.csv"))
            .bearer_auth(&token)
            .body(DAY)
            .send()
            .await
            .expect("POST");
        assert_eq!(push.status(), StatusCode::OK);
        let later = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(later.contains("<td>packhouse</td><td>boss</td>"), "{later}");
        assert!(!later.contains(&token), "the token is shown again");

        let twice = manager.post(app.url("/people/tokens")).form(&[("name", "packhouse")]).send().await.expect("POST");
        assert_eq!(twice.status(), StatusCode::BAD_REQUEST);
        assert!(twice.text().await.expect("body").contains("id=\"token-error\">This user already has a token named"));

        let id = app.count("SELECT MAX(id) FROM api_tokens").await;
        let revoked = manager.post(app.url(&format!("/people/tokens/{id}/revoke"))).send().await.expect("POST");
        assert_eq!(revoked.status(), StatusCode::SEE_OTHER);
        let refused = Client::new().get(app.url("/api/v1/imports")).bearer_auth(&token).send().await.expect("GET");
        assert_eq!(refused.status(), StatusCode::UNAUTHORIZED);
        let trail = manager.get(app.url("/people")).send().await.expect("GET").text().await.expect("body");
        assert!(trail.contains("Made an API token: made the API token &#34;packhouse&#34; for boss"), "{trail}");
        assert!(trail.contains("Revoked an API token: revoked the API token &#34;packhouse&#34; of boss"), "{trail}");
        let imports = manager.get(app.url("/imports")).send().await.expect("GET").text().await.expect("body");
        assert!(imports.contains("href=\"/people#api-tokens\""), "the imports page does not say where tokens are: {imports}");
    }
}
