//! Who is asking: the session cookie for pages, bearer tokens for the API, and the
//! cross-site check on every state-changing request.
//!
//! - A session is a random token in the `harvest_session` cookie (HttpOnly, SameSite=Strict,
//!   Path=/, Secure when configured); the database keeps only its SHA-256.
//! - Page extractors ([`Manager`], [`SignedIn`]) send a visitor without a session to
//!   `/login?next=…` (303) and answer 403 to a user whose role may not see the page.
//! - [`ApiManager`] takes `Authorization: Bearer TOKEN` (or a manager's session) and answers
//!   401 without one.
//! - [`csrf_layer`] refuses a POST (or any unsafe method) whose `Sec-Fetch-Site` or `Origin`
//!   says it came from another site. Together with SameSite=Strict, a form on another site
//!   can neither carry the session nor get past the check.

use axum::extract::FromRequestParts;
use axum::http::HeaderMap;
use axum::http::header::{AUTHORIZATION, COOKIE};
use axum::http::request::Parts;
use axum::response::IntoResponse;
use tower_http::csrf::CsrfLayer;

use super::AppState;
use super::error::{ApiError, WebError};
use crate::db::plans::PlanStatus;
use crate::db::users::{self, Role, User};

/// The name of the session cookie.
pub const SESSION_COOKIE: &str = "harvest_session";

/// A signed-in manager, on a page.
#[derive(Clone, Debug)]
pub struct Manager(pub User);

/// A signed-in user of either role, on a page.
#[derive(Clone, Debug)]
pub struct SignedIn(pub User);

/// A manager calling the API, by bearer token or session.
#[derive(Clone, Debug)]
pub struct ApiManager(pub User);

impl FromRequestParts<AppState> for SignedIn {
    type Rejection = WebError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, WebError> {
        match session_user(&parts.headers, state).await? {
            Some(user) => Ok(SignedIn(user)),
            None => Err(WebError::LoginRequired {
                next: parts
                    .uri
                    .path_and_query()
                    .map_or("/", |p| p.as_str())
                    .to_owned(),
            }),
        }
    }
}

impl FromRequestParts<AppState> for Manager {
    type Rejection = WebError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, WebError> {
        let SignedIn(user) = SignedIn::from_request_parts(parts, state).await?;
        require_manager(user).map(Manager)
    }
}

impl FromRequestParts<AppState> for ApiManager {
    type Rejection = ApiError;

    async fn from_request_parts(parts: &mut Parts, state: &AppState) -> Result<Self, ApiError> {
        let user = match bearer_token(&parts.headers) {
            Some(token) => {
                users::api_token_user(&state.db, token, crate::db::now().unix_s()).await?
            }
            None => session_user(&parts.headers, state).await?,
        };
        let user = user.ok_or(WebError::Unauthorized)?;
        Ok(ApiManager(require_manager(user)?))
    }
}

fn require_manager(user: User) -> Result<User, WebError> {
    match user.role {
        Role::Manager => Ok(user),
        Role::TeamLeader => Err(WebError::Forbidden(
            "This is for managers; team leaders see their own team's plan.",
        )),
    }
}

/// The user of the session the request's cookie names, if it is valid: from the
/// [`SessionCache`] when it checked the session recently, else from the database.
pub async fn session_user(headers: &HeaderMap, state: &AppState) -> Result<Option<User>, WebError> {
    let Some(token) = session_token(headers) else {
        return Ok(None);
    };
    let now = crate::db::now().unix_s();
    if let Some(user) = state.sessions.get(token, now) {
        return Ok(Some(user));
    }
    let idle_s = state.config.session_limits.idle_s;
    let found = users::session_user(&state.db, token, now, idle_s).await?;
    Ok(match found {
        Some((user, expires_at)) => {
            state.sessions.insert(token, user.clone(), expires_at);
            Some(user)
        }
        None => {
            state.sessions.forget(token);
            None
        }
    })
}

/// Sessions checked against the database recently, so that most page views cost no session
/// query. An entry is trusted for the cache's life only (a few seconds, [`WebConfig`]'s
/// `session_cache_life`), then the database is asked again: a session ended elsewhere —
/// logging out on another server behind the same proxy, `harvest user disable` or
/// `harvest user password` — is refused everywhere within that life, and the idle timeout
/// sees every session's use. In this process, logging out, a password change and disabling
/// forget the sessions at once. Kept entries are capped; when full the cache starts afresh.
///
/// [`WebConfig`]: super::WebConfig
#[derive(Clone, Debug)]
pub struct SessionCache {
    life: std::time::Duration,
    entries: std::sync::Arc<std::sync::Mutex<std::collections::HashMap<String, Kept>>>,
}

/// A kept session: its user, its stored expiry and when the database last vouched for it.
#[derive(Clone, Debug)]
struct Kept {
    user: User,
    expires_at: i64,
    checked: std::time::Instant,
}

/// Sessions kept at most.
const SESSIONS_KEPT: usize = 10_000;

impl SessionCache {
    /// A cache whose entries are trusted for `life` (zero: every request asks the database).
    pub fn new(life: std::time::Duration) -> SessionCache {
        SessionCache {
            life,
            entries: std::sync::Arc::default(),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, std::collections::HashMap<String, Kept>> {
        self.entries
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn get(&self, token: &str, now: i64) -> Option<User> {
        let mut entries = self.lock();
        match entries.get(token) {
            Some(kept) if kept.expires_at > now && kept.checked.elapsed() < self.life => {
                Some(kept.user.clone())
            }
            Some(_) => {
                entries.remove(token);
                None
            }
            None => None,
        }
    }

    fn insert(&self, token: &str, user: User, expires_at: i64) {
        if self.life.is_zero() {
            return;
        }
        let mut entries = self.lock();
        if entries.len() >= SESSIONS_KEPT {
            entries.clear();
        }
        let kept = Kept {
            user,
            expires_at,
            checked: std::time::Instant::now(),
        };
        entries.insert(token.to_owned(), kept);
    }

    /// Drops a session (on logging out).
    pub fn forget(&self, token: &str) {
        self.lock().remove(token);
    }

    /// Drops every session of user `user_id` (their password changed, or they were
    /// disabled).
    pub fn forget_user(&self, user_id: i64) {
        self.lock().retain(|_, kept| kept.user.id != user_id);
    }
}

/// Whether `path` is a path on this site, safe to redirect to: not another site
/// (`//evil.example`, `https://…`), no backslash, no control character (browsers drop one
/// from a `Location`, so `/\t/evil.example` would be followed to `//evil.example`).
pub(super) fn local_path(path: &str) -> bool {
    path.starts_with('/')
        && !path.starts_with("//")
        && !path.contains('\\')
        && !path.chars().any(char::is_control)
}

/// The session token in the request's cookies.
pub fn session_token(headers: &HeaderMap) -> Option<&str> {
    cookie(headers, SESSION_COOKIE)
}

/// The value of the cookie `wanted`, unless empty.
pub(super) fn cookie<'h>(headers: &'h HeaderMap, wanted: &str) -> Option<&'h str> {
    headers
        .get_all(COOKIE)
        .iter()
        .filter_map(|value| value.to_str().ok())
        .flat_map(|cookies| cookies.split(';'))
        .filter_map(|cookie| cookie.trim().split_once('='))
        .find(|(name, _)| *name == wanted)
        .map(|(_, value)| value)
        .filter(|value| !value.is_empty())
}

fn bearer_token(headers: &HeaderMap) -> Option<&str> {
    let value = headers.get(AUTHORIZATION)?.to_str().ok()?;
    let (scheme, token) = value.split_once(' ')?;
    scheme
        .eq_ignore_ascii_case("bearer")
        .then(|| token.trim())
        .filter(|token| !token.is_empty())
}

/// The `Set-Cookie` value that stores a new session token for `lifetime_s` seconds.
pub fn session_cookie(token: &str, lifetime_s: i64, secure: bool) -> String {
    let secure = if secure { "; Secure" } else { "" };
    format!(
        "{SESSION_COOKIE}={token}; HttpOnly; SameSite=Strict; Path=/; Max-Age={lifetime_s}{secure}"
    )
}

/// The `Set-Cookie` value that removes the session cookie.
pub fn cleared_session_cookie(secure: bool) -> String {
    let secure = if secure { "; Secure" } else { "" };
    format!("{SESSION_COOKIE}=; HttpOnly; SameSite=Strict; Path=/; Max-Age=0{secure}")
}

/// The cross-site check for every unsafe method (Go 1.25's `CrossOriginProtection` scheme,
/// from tower-http): refused when `Sec-Fetch-Site` says `cross-site`/`same-site`, or when
/// `Origin` names another host than the request's. Requests with neither header are not
/// from a browser (a script with a bearer token) and pass.
pub fn csrf_layer()
-> CsrfLayer<impl Fn(tower_http::csrf::ProtectionError) -> axum::response::Response + Clone> {
    CsrfLayer::new().with_rejection_response(|error: tower_http::csrf::ProtectionError| {
        tracing::warn!(%error, "cross-site request refused");
        WebError::CrossSite.into_response()
    })
}

/// May `user` see the team led by `team_leader` on a plan in `status` (its page, its jobs)?
/// Managers always; a team leader only their own team's published plan.
pub(super) fn may_see_team(
    user: &User,
    status: PlanStatus,
    team_leader: &str,
) -> Result<(), WebError> {
    match user.role {
        Role::Manager => Ok(()),
        Role::TeamLeader
            if status == PlanStatus::Published
                && user.team_leader.as_deref() == Some(team_leader) =>
        {
            Ok(())
        }
        Role::TeamLeader => Err(WebError::Forbidden(
            "This plan is not one of your team's published plans.",
        )),
    }
}
