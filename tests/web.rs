//! The web app served for real on a random port against a fresh database, and the helpers
//! the other HTTP tests use: a browser-like client, users, logging in.

use harvest::db::Db;
use harvest::db::users::{self, Login, Role};
use harvest::on_pool;
use harvest::web::{AppState, WebConfig, app};
use reqwest::header::{HeaderMap, HeaderValue, ORIGIN};
use reqwest::{Client, StatusCode, redirect};

use crate::db_test;
use crate::util::TestDb;

/// The app served on 127.0.0.1 with an OS-chosen port.
pub struct TestApp {
    /// `http://127.0.0.1:PORT`
    pub base: String,
    /// The database it serves.
    pub db: Db,
}

impl TestApp {
    /// Serves the app with the default settings.
    pub async fn spawn(test: &TestDb) -> TestApp {
        TestApp::spawn_with(test, WebConfig::default()).await
    }

    /// Serves the app with the given settings.
    pub async fn spawn_with(test: &TestDb, config: WebConfig) -> TestApp {
        TestApp::spawn_on(test.db.clone(), config).await
    }

    /// Serves the app on `db` (e.g. a second server's own pool) with the given settings.
    pub async fn spawn_on(db: Db, config: WebConfig) -> TestApp {
        let listener = tokio::net::TcpListener::bind("127.0.0.1:0")
            .await
            .expect("bind port 0");
        let address = listener.local_addr().expect("local address");
        let state = AppState::with_config(db.clone(), config);
        tokio::spawn(async move {
            let app = app(state).into_make_service_with_connect_info::<std::net::SocketAddr>();
            axum::serve(listener, app).await
        });
        TestApp {
            base: format!("http://{address}"),
            db,
        }
    }

    /// The absolute URL of `path`.
    pub fn url(&self, path: &str) -> String {
        format!("{}{path}", self.base)
    }

    /// A client like a browser on this site: it keeps cookies, sends the site's `Origin`,
    /// and does not follow redirects (so that tests see them).
    pub fn browser(&self) -> Client {
        let mut headers = HeaderMap::new();
        headers.insert(ORIGIN, HeaderValue::from_str(&self.base).expect("origin"));
        Client::builder()
            .cookie_store(true)
            .redirect(redirect::Policy::none())
            .default_headers(headers)
            .build()
            .expect("HTTP client")
    }

    /// Creates a user with a known password and returns the password.
    pub async fn add_user(&self, login: &str, role: Role, team_leader: Option<&str>) -> String {
        let password = format!("{login}-secret-password");
        let hash = users::hash_password(&password).expect("hash");
        let login = Login::parse(login).expect("login");
        let new = users::NewUser {
            login: &login,
            role,
            team_leader,
            language: None,
        };
        users::create_user(&self.db, new, &hash, harvest::db::now().unix_s(), "test")
            .await
            .expect("create user");
        password
    }

    /// Posts the login form from `client`.
    pub async fn log_in(&self, client: &Client, login: &str, password: &str) -> reqwest::Response {
        client
            .post(self.url("/login"))
            .form(&[("login", login), ("password", password), ("next", "")])
            .send()
            .await
            .expect("POST /login")
    }

    /// A browser logged in as a new manager.
    pub async fn manager(&self) -> Client {
        self.logged_in("boss", Role::Manager, None).await
    }

    /// A browser logged in as a new team leader of `name`'s team.
    pub async fn team_leader(&self, name: &str) -> Client {
        self.logged_in("leader", Role::TeamLeader, Some(name)).await
    }

    async fn logged_in(&self, login: &str, role: Role, team_leader: Option<&str>) -> Client {
        let password = self.add_user(login, role, team_leader).await;
        let client = self.browser();
        let response = self.log_in(&client, login, &password).await;
        assert_eq!(
            response.status(),
            StatusCode::SEE_OTHER,
            "logging in as {login}"
        );
        client
    }

    /// An API token for a new user of `role`.
    pub async fn api_token(&self, role: Role) -> String {
        let (login, team_leader) = match role {
            Role::Manager => ("script", None),
            Role::TeamLeader => ("script-leader", Some("Ivana")),
        };
        self.add_user(login, role, team_leader).await;
        let (user, _) = users::find_user(&self.db, &Login::parse(login).expect("login"))
            .await
            .expect("find user")
            .expect("the user exists");
        users::create_api_token(
            &self.db,
            &user,
            "tests",
            harvest::db::now().unix_s(),
            "test",
        )
        .await
        .expect("token")
    }

    /// One number from the database.
    pub async fn count(&self, sql: &'static str) -> i64 {
        on_pool!(&self.db, pool => sqlx::query_scalar(sql).fetch_one(pool).await.expect("count"))
    }
}

db_test! {
    async fn the_overview_page_shows_what_the_database_holds(test: TestDb) {
        on_pool!(&test.db, pool => {
            sqlx::query("INSERT INTO workers (id) VALUES ('001'), ('002')")
                .execute(pool)
                .await
                .expect("arrange workers");
        });
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;

        let response = manager.get(app.url("/")).send().await.expect("GET /");

        assert_eq!(response.status(), 200);
        let page = response.text().await.expect("body");
        assert!(page.contains("<dt>Workers</dt><dd><a href=\"/workers\">2</a></dd>"), "{page}");
        assert!(page.contains("<dt>Days of data</dt><dd>0</dd>"), "{page}");
        assert!(page.contains("nothing imported yet"), "{page}");
        assert!(page.contains("Nothing waiting."), "{page}");
    }
}

db_test! {
    async fn the_stats_api_answers_json_to_a_manager_token(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let token = app.api_token(Role::Manager).await;

        let response = Client::new()
            .get(app.url("/api/v1/stats"))
            .bearer_auth(&token)
            .send()
            .await
            .expect("GET stats");

        assert_eq!(response.status(), 200);
        let body: serde_json::Value = response.json().await.expect("JSON");
        assert_eq!(body["tables"][0]["table"], "workers");
        assert_eq!(body["tables"][0]["rows"], 0);
        assert_eq!(body["workers"], 0);
        assert_eq!(body["last_import"], serde_json::Value::Null);
        assert_eq!(body["tomorrow"]["status"], "none");
    }
}

db_test! {
    async fn every_response_carries_a_request_id_and_an_unknown_page_is_a_plain_404(test: TestDb) {
        let app = TestApp::spawn(&test).await;

        let response = Client::new().get(app.url("/no/such/page")).send().await.expect("GET");

        assert_eq!(response.status(), 404);
        let id = response.headers().get("x-request-id").expect("a request id");
        assert!(!id.is_empty());
        let page = response.text().await.expect("body");
        assert!(page.contains("There is no such page."), "{page}");
    }
}

db_test! {
    async fn a_server_failure_shows_a_plain_sentence_and_no_details(test: TestDb) {
        let app = TestApp::spawn(&test).await;
        let manager = app.manager().await;
        let token = app.api_token(Role::Manager).await;
        test.db.close().await;

        let page = manager.get(app.url("/")).send().await.expect("GET /");
        let api = Client::new().get(app.url("/api/v1/stats")).bearer_auth(&token).send().await.expect("GET");

        assert_eq!(page.status(), StatusCode::INTERNAL_SERVER_ERROR);
        let page = page.text().await.expect("body");
        assert!(page.contains("Something went wrong on our side; it has been logged."), "{page}");
        assert!(!page.to_lowercase().contains("pool"), "{page}");
        assert_eq!(api.status(), StatusCode::INTERNAL_SERVER_ERROR);
        let body: serde_json::Value = api.json().await.expect("JSON");
        assert_eq!(body["error"], "Something went wrong on our side; it has been logged.");
    }
}
