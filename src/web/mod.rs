//! The web application: one axum [`Router`] built by [`app`], served by [`serve`].
//! Handlers are thin; pages are askama templates in `templates/`.
//!
//! Every page template has a `signed_in: Option<User>` field, which `base.html` reads for
//! the navigation and the log-out button. Access is decided by the extractors of
//! [`auth`]: [`auth::Manager`] and [`auth::SignedIn`] for pages, [`auth::ApiManager`] for
//! the API. Every request gets an `x-request-id` (kept from the client when sent), which
//! its log lines carry and the response echoes.

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use axum::Router;
use axum::extract::DefaultBodyLimit;
use axum::http::{Request, StatusCode, header};
use axum::response::{Html, IntoResponse};
use axum::routing::get;
use tower_http::catch_panic::CatchPanicLayer;
use tower_http::request_id::{MakeRequestUuid, PropagateRequestIdLayer, SetRequestIdLayer};
use tower_http::timeout::TimeoutLayer;
use tower_http::trace::{DefaultOnResponse, TraceLayer};

use crate::db::Db;
use crate::error::{Error, Result};
use crate::jobs::Jobs;

pub mod auth;
mod control_characters;
mod day_after;
pub mod error;
mod fleet;
mod hashing;
pub mod headers;
mod health;
mod imports;
mod job_page;
mod kept;
mod language;
mod login;
mod login_rate;
mod overview;
mod page_cache;
mod pay;
mod people;
mod plan;
mod review;
mod settings;
mod split_facts;
mod team;
mod today;
mod transport;
mod workers;

pub use error::{ApiError, WebError};

/// The largest body of a request that is not an upload (a form, a JSON document).
pub const SMALL_BODY_BYTES: usize = 64 * 1024;

/// How long a session checked against the database is trusted, by default.
pub const DEFAULT_SESSION_CACHE_LIFE: Duration = Duration::from_secs(5);

/// How the server treats requests.
#[derive(Clone, Debug)]
pub struct WebConfig {
    /// The largest upload accepted, in bytes; larger ones get 413 and store nothing.
    pub max_upload_bytes: usize,
    /// How long any request other than an upload may take before it is answered 408.
    pub request_timeout: Duration,
    /// How long an upload (reading it and importing it) may take.
    pub upload_timeout: Duration,
    /// Mark the session cookie `Secure` (serve behind HTTPS).
    pub secure_cookies: bool,
    /// How long `opt` may search when a plan is generated.
    pub opt_budget: Duration,
    /// How long a session lasts and how long it may go unused.
    pub session_limits: crate::db::users::SessionLimits,
    /// How long a session checked against the database is trusted without asking again
    /// (see [`auth::SessionCache`]): the most a session ended on another server, or from the
    /// command line, is still honoured here.
    pub session_cache_life: Duration,
    /// How many password hashes may run at once (19 MiB and tens of milliseconds each), and
    /// how long a login waits for one before it is answered 503 with `Retry-After`.
    pub hash_slots: usize,
    /// See [`WebConfig::hash_slots`].
    pub hash_wait: Duration,
}

impl Default for WebConfig {
    /// 50 MB uploads, 30 s per request, 10 minutes per upload, 200 ms for `opt`'s search,
    /// cookies without `Secure` (the app serves plain HTTP on loopback by default), sessions
    /// of a week that end after 12 hours unused, checked against the database every 5 s,
    /// one password hash at a time per core, waited for at most 2 s.
    fn default() -> Self {
        WebConfig {
            max_upload_bytes: 50 * 1024 * 1024,
            request_timeout: Duration::from_secs(30),
            upload_timeout: Duration::from_secs(600),
            secure_cookies: false,
            opt_budget: crate::planning::DEFAULT_BUDGET,
            session_limits: crate::db::users::SessionLimits::default(),
            session_cache_life: DEFAULT_SESSION_CACHE_LIFE,
            hash_slots: std::thread::available_parallelism().map_or(2, |n| n.get()),
            hash_wait: Duration::from_secs(2),
        }
    }
}

/// What every handler can reach.
#[derive(Clone, Debug)]
pub struct AppState {
    /// The database.
    pub db: Db,
    /// Limits and cookie settings.
    pub config: Arc<WebConfig>,
    /// Held by the import running now: imports run one at a time.
    import_slot: Arc<tokio::sync::Semaphore>,
    /// Where password hashes run, [`WebConfig::hash_slots`] at a time (see `hashing`).
    hasher: hashing::Hasher,
    /// Background work (simulations, replays), claimed in the database, one job at a time in
    /// this process: the machine's other cores serve the pages meanwhile.
    pub jobs: Jobs,
    /// What the plan page shows of stored field plans (finish, runners), read once each.
    split_facts: split_facts::SplitFacts,
    /// The season's top-up so far, worked out in the background (see `overview`).
    season_topup: overview::SeasonTopup,
    /// Rendered Pay and day-after pages, kept by what they were worked out from.
    pay_pages: kept::Kept<axum::body::Bytes>,
    /// Rendered plan and team pages by the plan version they show.
    pages: page_cache::PageCache,
    /// Sessions seen recently (see [`auth::SessionCache`]).
    sessions: auth::SessionCache,
    /// How often each client address may try to log in (see `login_rate`).
    login_rate: login_rate::LoginRate,
}

impl AppState {
    /// The state for `db` with the default [`WebConfig`].
    pub fn new(db: Db) -> AppState {
        AppState::with_config(db, WebConfig::default())
    }

    /// The state for `db` with the given limits.
    pub fn with_config(db: Db, config: WebConfig) -> AppState {
        let sessions = auth::SessionCache::new(config.session_cache_life);
        let hasher = hashing::Hasher::new(config.hash_slots, config.hash_wait);
        AppState {
            jobs: Jobs::new(db.clone(), 1),
            db,
            config: Arc::new(config),
            import_slot: Arc::new(tokio::sync::Semaphore::new(1)),
            hasher,
            split_facts: split_facts::SplitFacts::default(),
            season_topup: overview::SeasonTopup::default(),
            pay_pages: kept::Kept::default(),
            pages: page_cache::PageCache::default(),
            sessions,
            login_rate: login_rate::LoginRate::default(),
        }
    }
}

/// The whole application as a router, apart from any listener (tests serve it on port 0).
pub fn app(state: AppState) -> Router {
    let config = state.config.clone();
    let pages = Router::new()
        .merge(login::router())
        .merge(language::router())
        .merge(overview::router())
        .merge(workers::router())
        .merge(review::router())
        .merge(fleet::router())
        .merge(imports::router())
        .merge(plan::router())
        .merge(team::router())
        .merge(settings::router())
        .merge(pay::router())
        .merge(day_after::router())
        .merge(today::router())
        .merge(transport::router())
        .merge(people::router())
        .merge(job_page::router())
        .route("/healthz", get(health::healthz))
        .route("/static/app.css", get(stylesheet))
        .route(
            "/static/plan-form.js",
            get(|| script(include_str!("../../static/plan-form.js"))),
        )
        .route(
            "/static/job.js",
            get(|| script(include_str!("../../static/job.js"))),
        )
        .route(
            "/static/team.js",
            get(|| script(include_str!("../../static/team.js"))),
        )
        .route("/sw.js", get(service_worker))
        .fallback(|| async { WebError::NotFound })
        .layer(axum::middleware::from_fn(control_characters::refuse))
        .layer(DefaultBodyLimit::max(SMALL_BODY_BYTES))
        .layer(TimeoutLayer::with_status_code(
            StatusCode::REQUEST_TIMEOUT,
            config.request_timeout,
        ));
    let uploads = imports::upload_router()
        .layer(DefaultBodyLimit::max(config.max_upload_bytes))
        .layer(TimeoutLayer::with_status_code(
            StatusCode::REQUEST_TIMEOUT,
            config.upload_timeout,
        ));
    pages
        .merge(uploads)
        .layer(auth::csrf_layer())
        .layer(CatchPanicLayer::custom(error::panic_response))
        .layer(axum::middleware::map_response_with_state(
            config.secure_cookies,
            headers::add,
        ))
        .layer(PropagateRequestIdLayer::x_request_id())
        .layer(
            TraceLayer::new_for_http()
                .on_response(DefaultOnResponse::new().level(tracing::Level::INFO))
                .make_span_with(|request: &Request<_>| {
                    let request_id = request
                        .headers()
                        .get("x-request-id")
                        .and_then(|value| value.to_str().ok())
                        .unwrap_or("-");
                    tracing::info_span!(
                        "request",
                        method = %request.method(),
                        path = request.uri().path(),
                        request_id,
                    )
                }),
        )
        .layer(SetRequestIdLayer::x_request_id(MakeRequestUuid))
        .with_state(state)
}

/// Serves [`app`] on an already-bound listener until Ctrl-C or SIGTERM, then finishes the
/// requests in flight (an upload's import included) and the background jobs.
pub async fn serve(listener: tokio::net::TcpListener, state: AppState) -> Result<()> {
    let address = listener
        .local_addr()
        .map_err(|e| Error::io("listener", e))?;
    tracing::info!(%address, "serving");
    let jobs = state.jobs.clone();
    // With each connection's peer address, which the login's lockout counts by.
    axum::serve(
        listener,
        app(state).into_make_service_with_connect_info::<SocketAddr>(),
    )
    .with_graceful_shutdown(shutdown_signal())
    .await
    .map_err(|e| Error::io(address.to_string(), e))?;
    tracing::info!("finishing background jobs");
    jobs.wait_idle().await;
    Ok(())
}

/// Binds `address`, with a message naming it when that fails.
pub async fn bind(address: SocketAddr) -> Result<tokio::net::TcpListener> {
    tokio::net::TcpListener::bind(address)
        .await
        .map_err(|e| Error::Invalid(format!("cannot listen on {address}: {e}")))
}

async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = ctrl_c => {},
        () = terminate => {},
    }
}

async fn stylesheet() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "text/css; charset=utf-8")],
        include_str!("../../static/app.css"),
    )
}

async fn script(body: &'static str) -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "text/javascript; charset=utf-8")],
        body,
    )
}

/// The team leader's service worker (`static/sw.js`), served from the root so that its scope
/// can be `/team`; never kept by the browser's HTTP cache, so that a new one is found at once.
async fn service_worker() -> impl IntoResponse {
    (
        [
            (header::CONTENT_TYPE, "text/javascript; charset=utf-8"),
            (header::CACHE_CONTROL, "no-cache"),
        ],
        include_str!("../../static/sw.js"),
    )
}

/// Renders an askama template into an HTML response.
fn render(template: &impl askama::Template) -> Result<Html<String>> {
    Ok(Html(template.render()?))
}

/// A chart to embed in a page as it is (plotters escapes its text); a chart that cannot be
/// drawn is logged and left out rather than failing the page.
/// A form's text made safe for a query string: letters, digits, dashes and commas (a valid
/// date or list of counts is these already).
fn query_text(text: &str) -> String {
    text.chars()
        .filter(|c| c.is_ascii_alphanumeric() || *c == '-' || *c == ',')
        .collect()
}

fn embed_chart(chart: std::result::Result<String, crate::charts::ChartError>) -> Option<String> {
    chart
        .inspect_err(|error| tracing::warn!(%error, "chart left out"))
        .ok()
}
