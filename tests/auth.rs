//! Who may do what, over real HTTP: sessions, roles, failed logins, logging out, API
//! tokens and cross-site requests, on both backends.

use harvest::db::users::{self, Role};
use harvest::on_pool;
use reqwest::header::{LOCATION, RETRY_AFTER, SET_COOKIE, WWW_AUTHENTICATE};
use reqwest::multipart::{Form, Part};
use reqwest::{Client, StatusCode};

use crate::db_test;
use crate::util::{harvest, harvest_with_stdin};
use crate::web::TestApp;

/// Every page only a manager may open (GET).
pub(crate) const MANAGER_PAGES: [&str; 20] = [
    "/",
    "/imports",
    "/imports/1",
    "/plan",
    "/plan/2026-06-06",
    "/plans/1",
    "/plans/1/print",
    "/plans/1/export.csv",
    "/plans/1/export.xlsx",
    "/workers",
    "/workers/W001",
    "/review",
    "/robots",
    "/settings",
    "/people",
    "/pay",
    "/pay.csv",
    "/pay.xlsx",
    "/day",
    "/day/2026-06-06",
];

/// Every manager form other than the upload (POST, with a form body).
pub(crate) const MANAGER_FORMS: [&str; 25] = [
    "/people",
    "/people/tokens",
    "/people/tokens/1/revoke",
    "/people/leader/team",
    "/people/leader/disable",
    "/people/leader/enable",
    "/people/leader/password",
    "/plan/2026-06-06",
    "/plans/1/move",
    "/plans/1/publish",
    "/plans/1/runners",
    "/plans/1/teams/0/split",
    "/plans/1/teams/0/transport",
    "/plans/1/teams/0/transport/choice",
    "/workers/W001/levels",
    "/settings",
    "/settings/minimum-wage",
    "/settings/minimum-wage/remove",
    "/settings/piece-rates",
    "/settings/piece-rates/remove",
    "/settings/transport-costs",
    "/settings/transport-costs/remove",
    "/settings/field-picked-by",
    "/robots",
    "/day/2026-06-06/hours",
];

/// Every API route (GET); `POST /api/v1/imports` is tested on its own.
pub(crate) const API_READS: [&str; 8] = [
    "/api/v1/stats",
    "/api/v1/imports",
    "/api/v1/plans",
    "/api/v1/plans/1",
    "/api/v1/plans/1/teams/0",
    "/api/v1/workers",
    "/api/v1/pay",
    "/api/v1/day/2026-06-06",
];

fn a_small_upload() -> Form {
    let csv = "WorkerID,FieldID,Weight,Date,Time\n001,F0,4000,2026-05-04,07:00:00\n";
    Form::new().part(
        "files",
        Part::bytes(csv.as_bytes().to_vec()).file_name("day.csv"),
    )
}

fn location(response: &reqwest::Response) -> &str {
    response
        .headers()
        .get(LOCATION)
        .and_then(|value| value.to_str().ok())
        .unwrap_or_default()
}

fn cookie(response: &reqwest::Response) -> String {
    response
        .headers()
        .get(SET_COOKIE)
        .and_then(|value| value.to_str().ok())
        .unwrap_or_default()
        .to_owned()
}

db_test! {
    async fn without_a_session_every_page_redirects_to_the_login_with_the_way_back(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let browser = app.browser();

        for path in MANAGER_PAGES.into_iter().chain(["/team", "/team/2026-06-06", "/team/yesterday", "/plans/1/teams/0", "/imports?x=1"]) {
            let response = browser.get(app.url(path)).send().await.expect("GET");
            assert_eq!(response.status(), StatusCode::SEE_OTHER, "{path}");
            let expected = format!("/login?next={}", path.replace('?', "%3F").replace('=', "%3D"));
            assert_eq!(location(&response), expected, "{path}");
        }
        let upload = browser.post(app.url("/imports")).multipart(a_small_upload()).send().await.expect("POST");
        assert_eq!(upload.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&upload), "/login?next=/imports");
        for path in MANAGER_FORMS {
            let response = browser.post(app.url(path)).form(&[("name", "sneaky")]).send().await.expect("POST");
            assert_eq!(response.status(), StatusCode::SEE_OTHER, "{path}");
        }
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM api_tokens").await, 0);
    }
}

db_test! {
    async fn without_a_valid_token_every_api_route_answers_401(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        app.api_token(Role::Manager).await;
        let client = Client::new();

        for token in [None, Some("hvt_not-a-token"), Some("")] {
            for path in API_READS {
                let mut request = client.get(app.url(path));
                if let Some(token) = token {
                    request = request.bearer_auth(token);
                }
                let response = request.send().await.expect("GET");
                assert_eq!(response.status(), StatusCode::UNAUTHORIZED, "{path} {token:?}");
                assert_eq!(response.headers().get(WWW_AUTHENTICATE).map(|v| v.as_bytes()), Some(&b"Bearer"[..]));
                let body: serde_json::Value = response.json().await.expect("JSON error");
                assert!(body["error"].as_str().is_some_and(|e| e.contains("Bearer")), "{body}");
            }
            let mut request = client.post(app.url("/api/v1/imports?name=day.csv")).body("WorkerID,FieldID,Weight,Date,Time\n");
            if let Some(token) = token {
                request = request.bearer_auth(token);
            }
            let response = request.send().await.expect("POST");
            assert_eq!(response.status(), StatusCode::UNAUTHORIZED, "POST import {token:?}");
        }
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
    }
}

db_test! {
    async fn a_team_leader_gets_403_on_every_manager_route(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let leader = app.team_leader("Ivana").await;
        let leader_token = app.api_token(Role::TeamLeader).await;

        for path in MANAGER_PAGES {
            let response = leader.get(app.url(path)).send().await.expect("GET");
            assert_eq!(response.status(), StatusCode::FORBIDDEN, "{path}");
            let page = response.text().await.expect("body");
            assert!(page.contains("This is for managers"), "{path}: {page}");
        }
        let upload = leader.post(app.url("/imports")).multipart(a_small_upload()).send().await.expect("POST");
        assert_eq!(upload.status(), StatusCode::FORBIDDEN);
        for path in MANAGER_FORMS {
            let response = leader.post(app.url(path)).form(&[("name", "sneaky")]).send().await.expect("POST");
            assert_eq!(response.status(), StatusCode::FORBIDDEN, "{path}");
        }
        assert_eq!(app.count("SELECT COUNT(*) FROM api_tokens").await, 1, "only the leader's own test token");
        for path in API_READS {
            let by_session = leader.get(app.url(path)).send().await.expect("GET");
            assert_eq!(by_session.status(), StatusCode::FORBIDDEN, "{path} by session");
            let by_token = Client::new().get(app.url(path)).bearer_auth(&leader_token).send().await.expect("GET");
            assert_eq!(by_token.status(), StatusCode::FORBIDDEN, "{path} by token");
        }
        let push = Client::new()
            .post(app.url("/api/v1/imports?name=day.csv"))
            .bearer_auth(&leader_token)
            .body("WorkerID,FieldID,Weight,Date,Time\n001,F0,4000,2026-05-04,07:00:00\n")
            .send()
            .await
            .expect("POST");
        assert_eq!(push.status(), StatusCode::FORBIDDEN);
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
    }
}

db_test! {
    async fn a_team_leader_lands_on_their_team_page_which_names_them(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("ivana", Role::TeamLeader, Some("Ivana Horvat")).await;
        let browser = app.browser();

        let login = app.log_in(&browser, "Ivana", &password).await;
        let team = browser.get(app.url(location(&login))).send().await.expect("GET /team");

        assert_eq!(location(&login), "/team");
        assert_eq!(team.status(), StatusCode::OK);
        let page = team.text().await.expect("body");
        assert!(page.contains("Team of Ivana Horvat"), "{page}");
        assert!(page.contains("No plan has been published"), "{page}");
        assert!(!page.contains("href=\"/imports\""), "a team leader is offered manager pages: {page}");
    }
}

db_test! {
    async fn logging_in_starts_a_hashed_session_in_a_strict_http_only_cookie(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();

        let response = browser
            .post(app.url("/login"))
            .form(&[("login", "anna"), ("password", password.as_str()), ("next", "/imports")])
            .send()
            .await
            .expect("POST /login");

        assert_eq!(response.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&response), "/imports");
        let cookie = cookie(&response);
        assert!(cookie.starts_with("harvest_session="), "{cookie}");
        for attribute in ["HttpOnly", "SameSite=Strict", "Path=/"] {
            assert!(cookie.contains(attribute), "{cookie} lacks {attribute}");
        }
        let token = cookie["harvest_session=".len()..].split(';').next().expect("token").to_owned();
        let stored: Vec<String> = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT token_sha256 FROM sessions").fetch_all(pool).await.expect("sessions")
        });
        assert_eq!(stored.len(), 1);
        assert_ne!(stored[0], token, "the session token is stored in the clear");
        let page = browser.get(app.url("/imports")).send().await.expect("GET /imports");
        assert_eq!(page.status(), StatusCode::OK);
    }
}

db_test! {
    async fn a_wrong_password_is_refused_next_to_the_password_field_and_starts_no_session(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();

        let response = app.log_in(&browser, "anna", "not-her-password").await;

        assert_eq!(response.status(), StatusCode::UNAUTHORIZED);
        assert!(cookie(&response).is_empty());
        let page = response.text().await.expect("body");
        assert!(page.contains("<p class=\"field-error\" id=\"password-error\">Wrong login or password.</p>"), "{page}");
        assert!(page.contains("value=\"anna\""), "the login typed is lost: {page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM sessions").await, 0);
        let failures = users::login_failures(&test.db, "anna").await.expect("failures");
        assert_eq!(failures.map(|f| f.failures), Some(1));
    }
}

db_test! {
    async fn an_empty_login_is_reported_next_to_the_login_field(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let response = app.log_in(&app.browser(), "  ", "whatever").await;

        assert_eq!(response.status(), StatusCode::BAD_REQUEST);
        let page = response.text().await.expect("body");
        assert!(page.contains("<p class=\"field-error\" id=\"login-error\">Enter a login.</p>"), "{page}");
        assert!(page.contains("aria-describedby=\"login-error\""), "{page}");
    }
}

db_test! {
    async fn repeated_failed_logins_lock_the_login_even_for_the_right_password(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();

        for attempt in 1..=users::FREE_FAILURES {
            let response = app.log_in(&browser, "anna", "guess").await;
            assert_eq!(response.status(), StatusCode::UNAUTHORIZED, "attempt {attempt}");
        }
        let locked = app.log_in(&browser, "anna", &password).await;

        assert_eq!(locked.status(), StatusCode::TOO_MANY_REQUESTS);
        assert!(cookie(&locked).is_empty(), "a locked login got a session");
        let retry_after: i64 = locked.headers().get(RETRY_AFTER).expect("Retry-After")
            .to_str().expect("text").parse().expect("seconds");
        assert!(retry_after > 0 && retry_after <= users::FIRST_LOCKOUT_S, "{retry_after}");
        let page = locked.text().await.expect("body");
        assert!(page.contains("Too many failed attempts"), "{page}");
        let failures = users::login_failures(&test.db, "anna from 127.0.0.1").await.expect("read").expect("recorded");
        assert_eq!(failures.failures, users::FREE_FAILURES, "a locked attempt counted as a guess");
        assert!(failures.locked_until > harvest::db::now().unix_s());

        // The lockout passing is simulated by moving its end into the past.
        on_pool!(&test.db, pool => {
            sqlx::query("UPDATE login_failures SET locked_until = 0").execute(pool).await.expect("unlock");
        });
        let after = app.log_in(&browser, "anna", &password).await;
        assert_eq!(after.status(), StatusCode::SEE_OTHER);
        assert_eq!(users::login_failures(&test.db, "anna").await.expect("read"), None);
        assert_eq!(users::login_failures(&test.db, "anna from 127.0.0.1").await.expect("read"), None);
    }
}

db_test! {
    async fn failed_logins_of_an_unknown_name_are_slowed_down_too(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let browser = app.browser();

        for _ in 0..users::FREE_FAILURES {
            app.log_in(&browser, "nobody", "guess").await;
        }
        let response = app.log_in(&browser, "nobody", "guess").await;

        assert_eq!(response.status(), StatusCode::TOO_MANY_REQUESTS);
    }
}

db_test! {
    async fn logging_out_ends_the_session_on_the_server(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();
        let login = app.log_in(&browser, "anna", &password).await;
        let session = cookie(&login).split(';').next().expect("cookie").to_owned();
        // A page seen first, so that the server has the session in memory too.
        let seen = browser.get(app.url("/")).send().await.expect("GET /");

        let logout = browser.post(app.url("/logout")).send().await.expect("POST /logout");

        assert_eq!(seen.status(), StatusCode::OK);
        assert_eq!(logout.status(), StatusCode::SEE_OTHER);
        assert_eq!(location(&logout), "/login");
        assert!(cookie(&logout).contains("Max-Age=0"), "{}", cookie(&logout));
        assert_eq!(app.count("SELECT COUNT(*) FROM sessions").await, 0);
        // The old cookie, replayed, opens nothing.
        let replay = Client::builder()
            .redirect(reqwest::redirect::Policy::none())
            .build()
            .expect("client")
            .get(app.url("/"))
            .header("cookie", session)
            .send()
            .await
            .expect("GET /");
        assert_eq!(replay.status(), StatusCode::SEE_OTHER);
    }
}

db_test! {
    async fn a_cross_site_form_post_is_refused_and_changes_nothing(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let evil = |request: reqwest::RequestBuilder| {
            request.header("origin", "https://evil.example").header("sec-fetch-site", "cross-site")
        };

        let logout = evil(manager.post(app.url("/logout"))).send().await.expect("POST /logout");
        let upload = evil(manager.post(app.url("/imports"))).multipart(a_small_upload()).send().await.expect("POST /imports");
        let login = evil(manager.post(app.url("/login")))
            .form(&[("login", "boss"), ("password", "boss-secret-password")])
            .send()
            .await
            .expect("POST /login");
        // An older browser that sends only Origin is refused as well.
        let origin_only = manager
            .post(app.url("/logout"))
            .header("origin", "https://evil.example")
            .send()
            .await
            .expect("POST /logout");

        for response in [logout, upload, login, origin_only] {
            assert_eq!(response.status(), StatusCode::FORBIDDEN);
            let page = response.text().await.expect("body");
            assert!(page.contains("sent from another site"), "{page}");
        }
        for path in MANAGER_FORMS {
            let response = evil(manager.post(app.url(path))).form(&[("name", "sneaky")]).send().await.expect("POST");
            assert_eq!(response.status(), StatusCode::FORBIDDEN, "{path}");
        }
        assert_eq!(app.count("SELECT COUNT(*) FROM imports").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM api_tokens").await, 0);
        assert_eq!(app.count("SELECT COUNT(*) FROM sessions").await, 1);
        let still_in = manager.get(app.url("/")).send().await.expect("GET /");
        assert_eq!(still_in.status(), StatusCode::OK);
    }
}

db_test! {
    async fn after_login_only_a_path_on_this_site_is_followed(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;

        for next in ["//evil.example/", "https://evil.example/"] {
            let response = app.browser()
                .post(app.url("/login"))
                .form(&[("login", "anna"), ("password", password.as_str()), ("next", next)])
                .send()
                .await
                .expect("POST /login");
            assert_eq!(location(&response), "/", "{next}");
        }
    }
}

db_test! {
    async fn api_tokens_are_stored_only_as_hashes(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let token = app.api_token(Role::Manager).await;

        let stored: Vec<String> = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT token_sha256 FROM api_tokens").fetch_all(pool).await.expect("tokens")
        });
        assert_eq!(stored.len(), 1);
        assert!(!stored[0].contains(&token) && !token.contains(&stored[0]));
        let works = Client::new().get(app.url("/api/v1/stats")).bearer_auth(&token).send().await.expect("GET");
        assert_eq!(works.status(), StatusCode::OK);
    }
}

db_test! {
    async fn a_user_added_from_the_command_line_logs_in_with_the_password_printed_once(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let added = harvest(&test.url, &["user", "add", "--login", "Anna", "--role", "manager"]);

        assert_eq!(added.status.code(), Some(0), "{}", String::from_utf8_lossy(&added.stderr));
        let stdout = String::from_utf8(added.stdout).expect("UTF-8");
        let password = stdout
            .lines()
            .find_map(|line| line.strip_prefix("Password (shown once): "))
            .expect("the generated password is printed")
            .to_owned();
        let stored: String = on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT password_hash FROM users WHERE login = 'anna'").fetch_one(pool).await.expect("user")
        });
        assert!(stored.starts_with("$argon2id$") && !stored.contains(&password), "{stored}");
        let login = app.log_in(&app.browser(), "anna", &password).await;
        assert_eq!(login.status(), StatusCode::SEE_OTHER);
    }
}

db_test! {
    async fn a_password_can_be_given_on_standard_input_and_a_weak_one_is_refused(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let args = ["user", "add", "--login", "ivana", "--role", "team_leader", "--team-leader", "Ivana", "--password-stdin"];

        let weak = harvest_with_stdin(&test.url, &[], &args, "short\n");
        let strong = harvest_with_stdin(&test.url, &[], &args, "a long enough password\n");

        assert_eq!(weak.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&weak.stderr).contains("at least 10 characters"));
        assert_eq!(strong.status.code(), Some(0), "{}", String::from_utf8_lossy(&strong.stderr));
        assert!(!String::from_utf8_lossy(&strong.stdout).contains("Password"), "a chosen password is printed");
        let login = app.log_in(&app.browser(), "ivana", "a long enough password").await;
        assert_eq!(location(&login), "/team");
    }
}

db_test! {
    async fn a_team_leader_needs_a_team_leader_name_and_a_login_is_taken_once(test: TestDb) {
        let nameless = harvest(&test.url, &["user", "add", "--login", "ivana", "--role", "team_leader"]);
        let first = harvest(&test.url, &["user", "add", "--login", "anna", "--role", "manager"]);
        let again = harvest(&test.url, &["user", "add", "--login", "ANNA", "--role", "manager"]);

        assert_eq!(nameless.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&nameless.stderr).contains("--team-leader NAME"));
        assert_eq!(first.status.code(), Some(0));
        assert_eq!(again.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&again.stderr).contains("already a user anna"));
    }
}

db_test! {
    async fn a_token_made_on_the_command_line_opens_the_api_and_the_list_counts_it(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        harvest(&test.url, &["user", "add", "--login", "anna", "--role", "manager"]);

        let made = harvest(&test.url, &["user", "token", "--login", "anna", "--name", "packhouse"]);
        let twice = harvest(&test.url, &["user", "token", "--login", "anna", "--name", "packhouse"]);
        let listed = harvest(&test.url, &["user", "list", "--json"]);

        assert_eq!(made.status.code(), Some(0), "{}", String::from_utf8_lossy(&made.stderr));
        let token = String::from_utf8(made.stdout).expect("UTF-8").trim().to_owned();
        assert!(token.starts_with("hvt_"), "{token}");
        let api = Client::new().get(app.url("/api/v1/stats")).bearer_auth(&token).send().await.expect("GET");
        assert_eq!(api.status(), StatusCode::OK);
        assert_eq!(twice.status.code(), Some(1));
        let list: serde_json::Value = serde_json::from_slice(&listed.stdout).expect("JSON");
        assert_eq!(list["users"][0]["login"], "anna");
        assert_eq!(list["users"][0]["role"], "manager");
        assert_eq!(list["users"][0]["api_tokens"], 1);
    }
}
