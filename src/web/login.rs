//! Logging in and out, and changing one's own password (`/password`, any signed-in user).
//!
//! Every attempt is counted before its password is checked, and forgotten when it
//! succeeds: per login name (known or not) and client address, where after
//! [`users::FREE_FAILURES`] in a row the login is locked from that address for a doubling
//! time ([`users::lockout_s`]), and per login name alone, locked for every address after
//! [`users::FREE_FAILURES_PER_LOGIN`] (so that a stranger cannot lock its owner out). A
//! locked attempt is answered 429 without checking the password. Before all that, one
//! client address may try [`super::login_rate::BURST`] logins at once and then one every
//! two seconds (429 past it). Hashes run a few at a time ([`super::WebConfig::hash_slots`]);
//! a login that finds none free is answered 503.

use std::net::{IpAddr, SocketAddr};
use std::time::Instant;

use askama::Template;
use axum::Router;
use axum::extract::{ConnectInfo, Form, Query, State};
use axum::http::header::{RETRY_AFTER, SET_COOKIE};
use axum::http::{Extensions, HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use serde::Deserialize;

use super::auth::{
    SignedIn, cleared_session_cookie, local_path, session_cookie, session_token, session_user,
};
use super::error::WebError;
use super::language::Asked;
use super::{AppState, render};
use crate::db::users::{self, Login, Role, User};
use crate::i18n::Lang;

pub(super) fn router() -> Router<AppState> {
    Router::new()
        .route("/login", get(login_page).post(log_in))
        .route("/logout", post(log_out))
        .route("/password", get(password_page).post(change_password))
}

#[derive(Template)]
#[template(path = "login.html")]
struct LoginPage {
    signed_in: Option<User>,
    lang: Lang,
    login: String,
    next: String,
    login_error: Option<String>,
    password_error: Option<String>,
}

impl LoginPage {
    fn new(lang: Lang, login: String, next: String) -> LoginPage {
        LoginPage {
            signed_in: None,
            lang,
            login,
            next,
            login_error: None,
            password_error: None,
        }
    }

    fn answer(&self, status: StatusCode) -> Result<Response, WebError> {
        Ok((status, render(self)?).into_response())
    }
}

/// The login form's fields; missing ones are empty, so that they get a message next to them.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct LoginForm {
    login: String,
    password: String,
    next: String,
}

#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct NextQuery {
    next: String,
}

async fn login_page(
    State(state): State<AppState>,
    headers: HeaderMap,
    asked: Asked,
    Query(query): Query<NextQuery>,
) -> Result<Response, WebError> {
    if let Some(user) = session_user(&headers, &state).await? {
        return Ok(Redirect::to(&landing(&query.next, user.role)).into_response());
    }
    LoginPage::new(asked.lang(None), String::new(), query.next).answer(StatusCode::OK)
}

async fn log_in(
    State(state): State<AppState>,
    extensions: Extensions,
    asked: Asked,
    Form(form): Form<LoginForm>,
) -> Result<Response, WebError> {
    let lang = asked.lang(None);
    let mut page = LoginPage::new(lang, form.login.clone(), form.next.clone());
    let address = client_address(&extensions);
    if let Some(wait_s) = address.and_then(|ip| state.login_rate.take(ip, Instant::now())) {
        let wait = duration_words(lang, i64::try_from(wait_s).unwrap_or(i64::MAX));
        page.password_error = Some(lang.t1("login-too-many-here", "wait", wait));
        let response = page.answer(StatusCode::TOO_MANY_REQUESTS)?;
        return Ok(retry_after(response, wait_s));
    }
    let login = match Login::parse(&form.login) {
        Ok(login) => login,
        Err(_) => {
            page.login_error = Some(if form.login.trim().is_empty() {
                lang.t("login-enter-login")
            } else {
                lang.t("login-invalid")
            });
            return page.answer(StatusCode::BAD_REQUEST);
        }
    };
    if form.password.is_empty() {
        page.password_error = Some(lang.t("login-enter-password"));
        return page.answer(StatusCode::BAD_REQUEST);
    }
    let Some(slot) = state.hasher.slot().await else {
        page.password_error = Some(lang.t("busy"));
        let response = page.answer(StatusCode::SERVICE_UNAVAILABLE)?;
        return Ok(retry_after(response, state.hasher.wait().as_secs().max(1)));
    };
    let now = crate::db::now().unix_s();
    // Counted before the hash, so that parallel guesses cannot outrun the lockout: under
    // the login from this address, and under the login alone with a higher bar.
    let from_here = match address {
        Some(ip) => format!("{} from {ip}", login.as_str()),
        None => format!("{} from an unknown address", login.as_str()),
    };
    let mut locked = None;
    for (key, free) in [
        (from_here.as_str(), users::FREE_FAILURES),
        (login.as_str(), users::FREE_FAILURES_PER_LOGIN),
    ] {
        locked = users::claim_login_attempt(&state.db, key, free, now).await?;
        if locked.is_some() {
            break;
        }
    }
    if let Some(locked) = locked {
        let locked_s = locked.seconds_locked(now).max(1);
        let wait = duration_words(lang, locked_s);
        page.password_error = Some(lang.t1("login-locked", "wait", wait));
        let response = page.answer(StatusCode::TOO_MANY_REQUESTS)?;
        return Ok(retry_after(response, locked_s.unsigned_abs()));
    }
    let stored = users::find_user(&state.db, &login).await?;
    let password = form.password;
    // Argon2 takes tens of milliseconds of CPU, on the hashing threads. An unknown login
    // costs one hash too, so that timing does not tell which logins exist.
    let checked = slot.run(move || match stored {
        Some((user, hash)) => users::verify_password(&hash, &password).then_some(user),
        None => {
            let _ = users::hash_password(&password);
            None
        }
    });
    let Some(user) = checked.await.ok_or(WebError::Panicked)? else {
        tracing::warn!(login = login.as_str(), "failed login");
        page.password_error = Some(lang.t("login-wrong"));
        return page.answer(StatusCode::UNAUTHORIZED);
    };
    users::clear_login_failures(&state.db, &from_here).await?;
    users::clear_login_failures(&state.db, login.as_str()).await?;
    let lifetime_s = state.config.session_limits.lifetime_s;
    let token = users::create_session(&state.db, user.id, now, lifetime_s).await?;
    tracing::info!(login = user.login, "logged in");
    let cookie = session_cookie(&token, lifetime_s, state.config.secure_cookies);
    Ok((
        [(SET_COOKIE, cookie)],
        Redirect::to(&landing(&form.next, user.role)),
    )
        .into_response())
}

/// `response` with `Retry-After: seconds`.
fn retry_after(mut response: Response, seconds: u64) -> Response {
    response
        .headers_mut()
        .insert(RETRY_AFTER, HeaderValue::from(seconds));
    response
}

/// What a request that found no hashing thread free is told (with 503 and `Retry-After`).
pub(super) const BUSY: &str = "The server is busy; try again in a moment.";

/// The address the request came from (the proxy's, behind one), if the server was started
/// with it ([`super::serve`] is).
fn client_address(extensions: &Extensions) -> Option<IpAddr> {
    extensions
        .get::<ConnectInfo<SocketAddr>>()
        .map(|info| info.0.ip())
}

async fn log_out(State(state): State<AppState>, headers: HeaderMap) -> Result<Response, WebError> {
    if let Some(token) = session_token(&headers) {
        users::delete_session(&state.db, token).await?;
        state.sessions.forget(token);
    }
    let cookie = cleared_session_cookie(state.config.secure_cookies);
    Ok(([(SET_COOKIE, cookie)], Redirect::to("/login")).into_response())
}

#[derive(Template)]
#[template(path = "password.html")]
struct PasswordPage {
    signed_in: Option<User>,
    lang: Lang,
    current_error: Option<String>,
    new_error: Option<String>,
    repeat_error: Option<String>,
    changed: Option<u64>,
}

impl PasswordPage {
    fn new(user: User, lang: Lang) -> PasswordPage {
        PasswordPage {
            signed_in: Some(user),
            lang,
            current_error: None,
            new_error: None,
            repeat_error: None,
            changed: None,
        }
    }
}

/// The password form's fields; missing ones are empty.
#[derive(Debug, Default, Deserialize)]
#[serde(default)]
struct PasswordForm {
    current: String,
    new: String,
    repeat: String,
}

async fn password_page(SignedIn(user): SignedIn, asked: Asked) -> Result<Response, WebError> {
    let lang = asked.lang(Some(&user));
    Ok(render(&PasswordPage::new(user, lang))?.into_response())
}

/// Changes the signed-in user's password: the current one, then the new one twice. Every
/// other session of theirs ends (a phone left logged in elsewhere is logged out); this one
/// stays.
async fn change_password(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    headers: HeaderMap,
    asked: Asked,
    Form(form): Form<PasswordForm>,
) -> Result<Response, WebError> {
    let login = Login::parse(&user.login)?;
    let lang = asked.lang(Some(&user));
    let mut page = PasswordPage::new(user.clone(), lang);
    if users::check_password_strength(&form.new).is_err() {
        let least = users::SHORTEST_PASSWORD;
        page.new_error = Some(lang.t1("password-too-short", "count", least));
    } else if form.new != form.repeat {
        page.repeat_error = Some(lang.t("password-differ"));
    }
    let stored = users::find_user(&state.db, &login).await?;
    let current = form.current;
    let new = form.new;
    let checked_new = page.new_error.is_none() && page.repeat_error.is_none();
    let Some(slot) = state.hasher.slot().await else {
        page.current_error = Some(lang.t("busy"));
        let response = (StatusCode::SERVICE_UNAVAILABLE, render(&page)?).into_response();
        return Ok(retry_after(response, state.hasher.wait().as_secs().max(1)));
    };
    // Guesses of the current password are limited as logins are, under a key of their own
    // (a login has no `:`), so that a session left open cannot be used to find it.
    let guesses = format!("password:{}", login.as_str());
    let now = crate::db::now().unix_s();
    if let Some(locked) =
        users::claim_login_attempt(&state.db, &guesses, users::FREE_FAILURES, now).await?
    {
        let locked_s = locked.seconds_locked(now).max(1);
        let wait = duration_words(lang, locked_s);
        page.current_error = Some(lang.t1("password-locked", "wait", wait));
        let response = (StatusCode::TOO_MANY_REQUESTS, render(&page)?).into_response();
        return Ok(retry_after(response, locked_s.unsigned_abs()));
    }
    // Both argon2 steps on the hashing threads, as at login.
    let checked = slot.run(move || {
        let matches = stored.is_some_and(|(_, hash)| users::verify_password(&hash, &current));
        let hash = (matches && checked_new).then(|| users::hash_password(&new));
        (matches, hash)
    });
    let (matches, hash) = checked.await.ok_or(WebError::Panicked)?;
    if matches {
        users::clear_login_failures(&state.db, &guesses).await?;
    } else {
        page.current_error = Some(lang.t("password-wrong"));
    }
    let Some(hash) = hash else {
        return Ok((StatusCode::BAD_REQUEST, render(&page)?).into_response());
    };
    let token = session_token(&headers);
    let (_, ended) = users::change_password(&state.db, &login, &hash?, token, &user.login).await?;
    state.sessions.forget_user(user.id);
    tracing::info!(login = user.login, ended, "password changed");
    page.changed = Some(ended);
    Ok(render(&page)?.into_response())
}

/// Where to go after logging in: `next` when it is a path on this site, else the role's
/// home page. Anything else (`//evil.example`, `https://…`) would be an open redirect; so
/// would a control character, which browsers drop from a `Location` (`/\t/evil.example` is
/// followed to `//evil.example`), and which a header cannot carry at all (`%0A`).
fn landing(next: &str, role: Role) -> String {
    if local_path(next) && !next.starts_with("/login") {
        next.to_owned()
    } else {
        match role {
            Role::Manager => "/".to_owned(),
            Role::TeamLeader => "/team".to_owned(),
        }
    }
}

/// A wait in seconds, or in whole minutes (rounded up) from 90 s.
fn duration_words(lang: Lang, seconds: i64) -> String {
    if seconds < 90 {
        lang.t1("duration-seconds", "count", seconds)
    } else {
        let minutes = seconds.div_euclid(60) + i64::from(seconds % 60 > 0);
        lang.t1("duration-minutes", "count", minutes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_paths_on_this_site_are_followed_after_login() {
        assert_eq!(landing("/imports?x=1", Role::Manager), "/imports?x=1");
        for bad in [
            "",
            "//evil.example/",
            "https://evil.example/",
            "/\\evil",
            "/\t/evil.example",
            "/\n/evil.example",
            "/x\r\nSet-Cookie: a=b",
            "/\u{7f}/evil.example",
            "/login",
        ] {
            assert_eq!(landing(bad, Role::Manager), "/", "{bad}");
            assert_eq!(landing(bad, Role::TeamLeader), "/team", "{bad}");
        }
    }

    #[test]
    fn lockouts_are_told_in_seconds_or_whole_minutes() {
        let english = Lang::english();
        assert_eq!(duration_words(english, 30), "30 seconds");
        assert_eq!(duration_words(english, 120), "2 minutes");
        assert_eq!(duration_words(english, 121), "3 minutes");
        let russian = Lang::find("ru").expect("Russian");
        assert_eq!(duration_words(russian, 121), "3 минуты");
        assert_eq!(duration_words(russian, 300), "5 минут");
    }
}
