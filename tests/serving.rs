//! The security headers on every response (every route the auth tests list, signed in or
//! not, whatever the status), HSTS only behind HTTPS, and `/healthz`, on both backends.

use harvest::db::users::Role;
use harvest::web::WebConfig;
use harvest::web::headers::{CONTENT_SECURITY_POLICY, STRICT_TRANSPORT_SECURITY};
use reqwest::{Client, Response, StatusCode};

use crate::auth::{API_READS, MANAGER_FORMS, MANAGER_PAGES};
use crate::db_test;
use crate::web::TestApp;

/// The pages and files anyone may fetch, beside the manager's routes.
const OPEN_PATHS: [&str; 9] = [
    "/login",
    "/healthz",
    "/static/app.css",
    "/static/plan-form.js",
    "/static/team.js",
    "/sw.js",
    "/team",
    "/plans/1/teams/0",
    "/no/such/page",
];

/// Asserts the headers every response carries, naming the request on failure.
fn assert_secured(response: &Response, request: &str) {
    let header = |name: &str| {
        response
            .headers()
            .get(name)
            .and_then(|v| v.to_str().ok())
            .map(str::to_owned)
    };
    let csp = header("content-security-policy").unwrap_or_default();
    assert_eq!(csp, CONTENT_SECURITY_POLICY, "{request}");
    assert!(
        csp.starts_with("default-src 'self'") && !csp.contains("unsafe-inline"),
        "{request}"
    );
    assert_eq!(
        header("x-frame-options").as_deref(),
        Some("DENY"),
        "{request}"
    );
    assert_eq!(
        header("x-content-type-options").as_deref(),
        Some("nosniff"),
        "{request}"
    );
    assert_eq!(
        header("referrer-policy").as_deref(),
        Some("same-origin"),
        "{request}"
    );
    assert_eq!(
        header("strict-transport-security"),
        None,
        "{request}: HSTS over plain HTTP"
    );
}

/// Sends every listed route from `client` (a form post for the forms, the API with `token`)
/// and asserts each answer's headers; returns how many were checked.
async fn check_every_route(
    app: &TestApp,
    client: &Client,
    token: Option<&str>,
    who: &str,
) -> usize {
    let mut checked = 0;
    for path in MANAGER_PAGES.into_iter().chain(OPEN_PATHS) {
        let response = client.get(app.url(path)).send().await.expect("GET");
        assert_secured(
            &response,
            &format!("{who} GET {path} ({})", response.status()),
        );
        checked += 1;
    }
    for path in MANAGER_FORMS {
        let response = client
            .post(app.url(path))
            .form(&[("name", "x")])
            .send()
            .await
            .expect("POST");
        assert_secured(
            &response,
            &format!("{who} POST {path} ({})", response.status()),
        );
        checked += 1;
    }
    for path in API_READS {
        let mut request = client.get(app.url(path));
        if let Some(token) = token {
            request = request.bearer_auth(token);
        }
        let response = request.send().await.expect("GET");
        assert_secured(
            &response,
            &format!("{who} GET {path} ({})", response.status()),
        );
        checked += 1;
    }
    checked
}

db_test! {
    async fn every_route_answers_with_the_security_headers_signed_in_or_not(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let token = app.api_token(Role::Manager).await;
        let manager = app.manager().await;
        let leader = app.team_leader("Ivana").await;

        let anonymous = check_every_route(&app, &app.browser(), None, "anonymous").await;
        let managed = check_every_route(&app, &manager, Some(&token), "manager").await;
        check_every_route(&app, &leader, None, "team leader").await;

        assert_eq!(anonymous, MANAGER_PAGES.len() + OPEN_PATHS.len() + MANAGER_FORMS.len() + API_READS.len());
        assert_eq!(managed, anonymous);
        let login = app.browser().post(app.url("/login")).form(&[("login", "boss"), ("password", "wrong"), ("next", "")]).send().await.expect("POST /login");
        assert_secured(&login, "a failed login");
    }
}

db_test! {
    async fn strict_transport_security_is_sent_only_with_secure_cookies(test: TestDb) {
        let plain = TestApp::spawn(&test).await;
        let https = TestApp::spawn_with(&test, WebConfig { secure_cookies: true, ..WebConfig::default() }).await;
        let client = Client::new();

        let over_http = client.get(plain.url("/login")).send().await.expect("GET");
        let behind_https = client.get(https.url("/login")).send().await.expect("GET");
        let missing = client.get(https.url("/no/such/page")).send().await.expect("GET");

        assert_eq!(over_http.headers().get("strict-transport-security"), None);
        for response in [&behind_https, &missing] {
            assert_eq!(
                response.headers().get("strict-transport-security").and_then(|v| v.to_str().ok()),
                Some(STRICT_TRANSPORT_SECURITY)
            );
            assert_eq!(response.headers().get("x-frame-options").map(|v| v.as_bytes()), Some(&b"DENY"[..]));
        }
    }
}

db_test! {
    async fn healthz_answers_ok_with_the_database_kind_without_a_login(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let response = Client::new().get(app.url("/healthz")).send().await.expect("GET /healthz");

        assert_eq!(response.status(), StatusCode::OK);
        assert!(response.headers().get("x-request-id").is_some());
        let body: serde_json::Value = response.json().await.expect("JSON");
        assert_eq!(body["status"], "ok");
        assert_eq!(body["database"], test.backend());
        assert!(body["migration"].as_i64().is_some_and(|m| m >= 12), "{body}");
    }
}

db_test! {
    async fn healthz_answers_503_when_the_database_is_unreachable(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        // The server's pool closed: every query fails as it would with the database gone.
        test.db.close().await;

        let response = Client::new().get(app.url("/healthz")).send().await.expect("GET /healthz");

        assert_eq!(response.status(), StatusCode::SERVICE_UNAVAILABLE);
        let body: serde_json::Value = response.json().await.expect("JSON");
        assert_eq!(body["status"], "unavailable");
        assert_eq!(body["database"], test.backend());
        assert_eq!(body.get("migration"), None, "{body}");
    }
}

db_test! {
    async fn harvest_serve_logs_one_info_line_per_request_with_its_id(test: TestDb) {
        let (server, base) = crate::util::servers::harvest_serve(&test.url, std::process::Stdio::piped());

        let given = Client::new().get(format!("{base}/healthz")).header("x-request-id", "nightly-check-42").send().await.expect("GET /healthz");
        let missing = Client::new().get(format!("{base}/no/such/page")).send().await.expect("GET");
        let made = missing.headers().get("x-request-id").and_then(|v| v.to_str().ok()).expect("an id made by the server").to_owned();
        std::process::Command::new("kill").args(["-TERM", &server.id().to_string()]).status().expect("send SIGTERM");
        let output = server.wait_with_output().expect("the server exits");

        assert_eq!(given.headers().get("x-request-id").map(|v| v.as_bytes()), Some(&b"nightly-check-42"[..]));
        let log = String::from_utf8_lossy(&output.stderr);
        let lines_of = |id: &str| log.lines().filter(|line| line.contains(id)).map(str::to_owned).collect::<Vec<_>>();
        let healthz = lines_of("nightly-check-42");
        let not_found = lines_of(&made);
        assert_eq!(healthz.len(), 1, "{log}");
        assert!(healthz[0].contains("INFO") && healthz[0].contains("/healthz") && healthz[0].contains("status=200"), "{log}");
        assert_eq!(not_found.len(), 1, "{log}");
        assert!(not_found[0].contains("status=404"), "{log}");
    }
}
