//! The holes a probe of the running app found, each shut and kept shut: over real HTTP or
//! through the real binary, on both backends.

use std::time::Duration;

use harvest::db::users::{self, Login, Role};
use harvest::web::WebConfig;
use reqwest::StatusCode;
use reqwest::header::{CACHE_CONTROL, LOCATION, RETRY_AFTER, SET_COOKIE};

use crate::db_test;
use crate::util::run_ok;
use crate::web::TestApp;

/// Posts every `(login, password)` to `/login` at once, each from its own browser; the
/// responses in the same order.
async fn parallel_logins(app: &TestApp, attempts: Vec<(String, String)>) -> Vec<reqwest::Response> {
    let handles: Vec<_> = attempts
        .into_iter()
        .map(|(login, password)| {
            let (client, url) = (app.browser(), app.url("/login"));
            tokio::spawn(async move {
                client
                    .post(url)
                    .form(&[
                        ("login", login.as_str()),
                        ("password", password.as_str()),
                        ("next", ""),
                    ])
                    .send()
                    .await
                    .expect("POST /login")
            })
        })
        .collect();
    let mut responses = Vec::with_capacity(handles.len());
    for handle in handles {
        responses.push(handle.await.expect("a login task"));
    }
    responses
}

fn has_session(response: &reqwest::Response) -> bool {
    response
        .headers()
        .get_all(SET_COOKIE)
        .iter()
        .any(|value| value.to_str().is_ok_and(|v| !v.contains("Max-Age=0")))
}

db_test! {
    async fn a_hundred_parallel_logins_get_the_free_attempts_between_them_not_a_hundred(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;

        // All from one address, whose first 30 pass the rate limit. Before the attempts were
        // counted ahead of the hash, every guess let through was checked. The right password
        // comes after the storm: which of parallel requests arrives first is the scheduler's,
        // and a right one checked early would rightly log in and clear the failures.
        let attempts = (0..100).map(|i| ("anna".to_owned(), format!("guess {i}"))).collect();
        let responses = parallel_logins(&app, attempts).await;

        assert!(responses.iter().all(|r| !has_session(r)), "a session was given during the storm");
        let checked = responses.iter().filter(|r| r.status() == StatusCode::UNAUTHORIZED).count();
        assert!(checked as i64 <= users::FREE_FAILURES, "{checked} passwords were checked");
        for response in &responses {
            assert!(
                [StatusCode::UNAUTHORIZED, StatusCode::TOO_MANY_REQUESTS, StatusCode::SERVICE_UNAVAILABLE]
                    .contains(&response.status()),
                "{}",
                response.status()
            );
        }
        // The right password right after: the login is locked, so it is not checked either.
        let after = parallel_logins(&app, vec![("anna".to_owned(), password)]).await;
        assert!(!has_session(&after[0]), "the right password got a session while locked");
    }
}

db_test! {
    async fn logins_beyond_the_hash_slots_wait_then_get_503_with_retry_after(test: TestDb) {
        let config = WebConfig { hash_slots: 1, hash_wait: Duration::from_millis(1), ..WebConfig::default() };
        let app = TestApp::spawn_with(&test, config).await;

        let storm = (0..12).map(|i| (format!("nobody{i}"), "a guess".to_owned())).collect();
        let responses = parallel_logins(&app, storm).await;

        let busy: Vec<_> = responses.iter().filter(|r| r.status() == StatusCode::SERVICE_UNAVAILABLE).collect();
        assert!(!busy.is_empty(), "every login hashed at once: {:?}", responses.iter().map(|r| r.status()).collect::<Vec<_>>());
        assert!(busy.iter().all(|r| r.headers().get(RETRY_AFTER).is_some()), "a 503 without Retry-After");
        assert!(responses.iter().all(|r| [StatusCode::UNAUTHORIZED, StatusCode::SERVICE_UNAVAILABLE].contains(&r.status())));
        // A login that waited is not counted as a guess: none was checked.
        let counted = app.count("SELECT COUNT(*) FROM login_failures WHERE login LIKE '% from %'").await;
        assert_eq!(counted as usize, responses.len() - busy.len());
    }
}

db_test! {
    async fn guessing_the_current_password_is_locked_like_a_login(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();
        assert_eq!(app.log_in(&browser, "anna", &password).await.status(), StatusCode::SEE_OTHER);

        let change = |current: String| {
            let (browser, app) = (&browser, &app);
            async move {
                browser
                    .post(app.url("/password"))
                    .form(&[("current", current.as_str()), ("new", "a brand new password"), ("repeat", "a brand new password")])
                    .send()
                    .await
                    .expect("POST /password")
            }
        };
        for attempt in 1..=users::FREE_FAILURES {
            let wrong = change(format!("guess {attempt}")).await;
            assert_eq!(wrong.status(), StatusCode::BAD_REQUEST, "attempt {attempt}");
        }
        let locked = change(password.clone()).await;

        assert_eq!(locked.status(), StatusCode::TOO_MANY_REQUESTS);
        assert!(locked.text().await.expect("body").contains("Too many wrong current passwords"));
        let hash: String = harvest::on_pool!(&test.db, pool => {
            sqlx::query_scalar("SELECT password_hash FROM users WHERE login = 'anna'").fetch_one(pool).await.expect("hash")
        });
        assert!(users::verify_password(&hash, &password), "the password was changed while locked");
    }
}

db_test! {
    async fn a_next_with_a_control_character_lands_on_the_home_page_not_elsewhere(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let browser = app.browser();

        let logged_in = browser
            .post(app.url("/login"))
            .form(&[("login", "anna"), ("password", password.as_str()), ("next", "/\n/evil.example")])
            .send()
            .await
            .expect("POST /login");
        // The form's line break passes the control-character guard (text boxes have them),
        // and `landing` refuses it as a place to go.
        assert_eq!(logged_in.status(), StatusCode::SEE_OTHER);
        assert_eq!(logged_in.headers()[LOCATION], "/");

        let tab = browser.get(app.url("/login?next=/%09/evil.example")).send().await.expect("GET");
        assert_eq!(tab.status(), StatusCode::SEE_OTHER);
        assert_eq!(tab.headers()[LOCATION], "/", "a tab lets the browser read //evil.example");
        let slash = browser.get(app.url("/login?next=//evil.example")).send().await.expect("GET");
        assert_eq!(slash.headers()[LOCATION], "/");
    }
}

db_test! {
    async fn a_nul_in_a_form_is_refused_with_a_reason_and_stores_nothing(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let response = manager
            .post(app.url("/people/tokens"))
            .form(&[("name", "pack\0house")])
            .send()
            .await
            .expect("POST");

        assert_eq!(response.status(), StatusCode::BAD_REQUEST);
        let page = response.text().await.expect("body");
        assert!(page.contains("form holds the control character U+0000"), "{page}");
        assert_eq!(app.count("SELECT COUNT(*) FROM api_tokens").await, 0);
        let in_path = manager.get(app.url("/workers/W1%00")).send().await.expect("GET");
        assert_eq!(in_path.status(), StatusCode::BAD_REQUEST);
    }
}

db_test! {
    async fn pages_showing_a_password_or_token_once_are_not_stored_by_the_browser(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let token = manager.post(app.url("/people/tokens")).form(&[("name", "packhouse")]).send().await.expect("POST");
        let added = manager
            .post(app.url("/people"))
            .form(&[("login", "ivana"), ("role", "team_leader"), ("team_leader", "Ivana")])
            .send()
            .await
            .expect("POST");
        let listed = manager.get(app.url("/people")).send().await.expect("GET");

        for (what, response) in [("token", &token), ("new login", &added)] {
            assert_eq!(response.status(), StatusCode::OK, "{what}");
            assert_eq!(response.headers().get(CACHE_CONTROL).map(|v| v.to_str().unwrap_or("")), Some("no-store"), "{what}");
        }
        assert!(listed.headers().get(CACHE_CONTROL).is_none(), "the plain list may be cached");
    }
}

db_test! {
    async fn a_disabled_login_gets_no_token_and_enabling_it_revokes_any_it_holds(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        app.add_user("script", Role::Manager, None).await;
        let login = Login::parse("script").expect("login");
        let (user, _) = users::find_user(&test.db, &login).await.expect("find").expect("user");
        let now = harvest::db::now().unix_s();
        users::disable_user(&test.db, &login, now, "test").await.expect("disable");

        // A server that has not yet heard of the disable (its session cache) asks for one.
        let refused = users::create_api_token(&test.db, &user, "late", now, "test").await;
        assert!(refused.is_err_and(|e| e.to_string().contains("disabled")), "a disabled login got a token");

        // One that slipped in before this fix is revoked by "Enable again".
        harvest::on_pool!(&test.db, pool => {
            sqlx::query("INSERT INTO api_tokens (token_sha256, name, user_id, created_at) VALUES ('x', 'slipped', $1, $2)")
                .bind(user.id).bind(now).execute(pool).await.expect("a token");
        });
        let hash = users::hash_password("a brand new password").expect("hash");
        users::enable_user(&test.db, &login, &hash, "test").await.expect("enable");
        assert_eq!(app.count("SELECT COUNT(*) FROM api_tokens").await, 0);
    }
}

db_test! {
    async fn a_worker_id_with_a_slash_links_to_its_own_page(test: TestDb) {
        let dir = tempfile::tempdir().expect("folder");
        let season = concat!(env!("CARGO_MANIFEST_DIR"), "/sample_data/season");
        std::fs::copy(format!("{season}/fields.csv"), dir.path().join("fields.csv")).expect("copy");
        std::fs::write(dir.path().join("workers_week_2026-W19.csv"), "WorkerID,Name,Available\nW/17,Ana Horvat,yes\n").expect("write");
        std::fs::write(
            dir.path().join("checkins_2026-05-04.csv"),
            "WorkerID,FieldID,Weight,Date,Time\nW/17,F01,4000,2026-05-04,07:00\nW/17,F01,4000,2026-05-04,07:30\nW/17,F01,4000,2026-05-04,08:00\n",
        )
        .expect("write");
        run_ok(&test, &["import", dir.path().to_str().expect("path")]);
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let page = manager.get(app.url("/workers")).send().await.expect("GET").text().await.expect("body");
        assert!(page.contains("href=\"/workers/W%2F17\""), "{page}");
        let worker = manager.get(app.url("/workers/W%2F17")).send().await.expect("GET");
        assert_eq!(worker.status(), StatusCode::OK);
        assert!(worker.text().await.expect("body").contains("Ana Horvat"));
    }
}

db_test! {
    async fn a_backup_is_readable_by_its_owner_only(test: TestDb) {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().expect("folder");
        let file = dir.path().join("farm.backup");
        std::fs::write(&file, "an older file, world-readable").expect("write");
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o644)).expect("chmod");

        run_ok(&test, &["backup", "--out", file.to_str().expect("path")]);

        let mode = std::fs::metadata(&file).expect("the backup").permissions().mode() & 0o777;
        assert_eq!(mode, 0o600, "{mode:o}");
    }
}

db_test! {
    async fn a_stranger_failing_someones_login_locks_only_their_own_address(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        // Another machine on the farm's network: loopback's 127.0.0.2.
        let stranger = reqwest::Client::builder()
            .local_address(std::net::IpAddr::from([127, 0, 0, 2]))
            .redirect(reqwest::redirect::Policy::none())
            .build()
            .expect("client");
        let attempt = |client: &reqwest::Client, password: &str| {
            client
                .post(app.url("/login"))
                .header("Origin", app.url(""))
                .form(&[("login", "anna"), ("password", password), ("next", "")])
                .send()
        };

        for _ in 0..users::FREE_FAILURES {
            assert_eq!(attempt(&stranger, "guess").await.expect("POST").status(), StatusCode::UNAUTHORIZED);
        }
        let locked = attempt(&stranger, &password).await.expect("POST");
        let owner = attempt(&app.browser(), &password).await.expect("POST");

        assert_eq!(locked.status(), StatusCode::TOO_MANY_REQUESTS, "the stranger's address is locked");
        assert_eq!(owner.status(), StatusCode::SEE_OTHER, "the owner was locked out by a stranger");
        assert!(has_session(&owner));
    }
}

db_test! {
    async fn one_address_gets_thirty_logins_at_once_and_then_429_while_others_go_on(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let password = app.add_user("anna", Role::Manager, None).await;
        let attempts = (0..31).map(|i| (format!("nobody{i}"), "a guess".to_owned())).collect();

        let responses = parallel_logins(&app, attempts).await;

        let limited: Vec<_> = responses
            .iter()
            .filter(|r| r.status() == StatusCode::TOO_MANY_REQUESTS)
            .collect();
        assert_eq!(limited.len(), 1, "{:?}", responses.iter().map(|r| r.status()).collect::<Vec<_>>());
        assert!(limited[0].headers().get(RETRY_AFTER).is_some());
        let elsewhere = reqwest::Client::builder()
            .local_address(std::net::IpAddr::from([127, 0, 0, 3]))
            .redirect(reqwest::redirect::Policy::none())
            .build()
            .expect("client")
            .post(app.url("/login"))
            .header("Origin", app.url(""))
            .form(&[("login", "anna"), ("password", password.as_str()), ("next", "")])
            .send()
            .await
            .expect("POST");
        assert_eq!(elsewhere.status(), StatusCode::SEE_OTHER, "another address was limited too");
    }
}
