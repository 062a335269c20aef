//! Logging in and out, and changing one's own password (`/password`, any signed-in user).
//!
//! A failed login is recorded per login name (known or not); after
//! [`users::FREE_FAILURES`] in a row the login is locked for a doubling time
//! ([`users::lockout_s`]) and attempts are answered 429 without checking the password.

use askama::Template;
use axum::Router;
use axum::extract::{Form, Query, State};
use axum::http::header::{RETRY_AFTER, SET_COOKIE};
use axum::http::{HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::{get, post};
use serde::Deserialize;

use super::auth::{SignedIn, cleared_session_cookie, session_cookie, session_token, session_user};
use super::error::{WebError, capitalise};
use super::{AppState, render};
use crate::db::users::{self, Login, Role, User};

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
    login: String,
    next: String,
    login_error: Option<String>,
    password_error: Option<String>,
}

impl LoginPage {
    fn new(login: String, next: String) -> LoginPage {
        LoginPage {
            signed_in: None,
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
    Query(query): Query<NextQuery>,
) -> Result<Response, WebError> {
    if let Some(user) = session_user(&headers, &state).await? {
        return Ok(Redirect::to(&landing(&query.next, user.role)).into_response());
    }
    LoginPage::new(String::new(), query.next).answer(StatusCode::OK)
}

async fn log_in(
    State(state): State<AppState>,
    Form(form): Form<LoginForm>,
) -> Result<Response, WebError> {
    let mut page = LoginPage::new(form.login.clone(), form.next.clone());
    let login = match Login::parse(&form.login) {
        Ok(login) => login,
        Err(error) => {
            page.login_error = Some(capitalise(&error.to_string()));
            return page.answer(StatusCode::BAD_REQUEST);
        }
    };
    if form.password.is_empty() {
        page.password_error = Some("Enter your password.".into());
        return page.answer(StatusCode::BAD_REQUEST);
    }
    let now = crate::db::now().unix_s();
    if let Some(failures) = users::login_failures(&state.db, login.as_str()).await? {
        let locked_s = failures.seconds_locked(now);
        if locked_s > 0 {
            page.password_error = Some(format!(
                "Too many failed attempts for this login; try again in {}.",
                duration_words(locked_s)
            ));
            let mut response = page.answer(StatusCode::TOO_MANY_REQUESTS)?;
            response
                .headers_mut()
                .insert(RETRY_AFTER, HeaderValue::from(locked_s));
            return Ok(response);
        }
    }
    let stored = users::find_user(&state.db, &login).await?;
    let password = form.password;
    // Argon2 takes tens of milliseconds of CPU: keep it off the async workers. An unknown
    // login costs one hash too, so that timing does not tell which logins exist.
    let user = tokio::task::spawn_blocking(move || match stored {
        Some((user, hash)) => users::verify_password(&hash, &password).then_some(user),
        None => {
            let _ = users::hash_password(&password);
            None
        }
    })
    .await?;
    let Some(user) = user else {
        let failures = users::record_login_failure(&state.db, login.as_str(), now).await?;
        tracing::warn!(
            login = login.as_str(),
            failures = failures.failures,
            "failed login"
        );
        page.password_error = Some("Wrong login or password.".into());
        return page.answer(StatusCode::UNAUTHORIZED);
    };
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
    current_error: Option<String>,
    new_error: Option<String>,
    repeat_error: Option<String>,
    changed: Option<u64>,
}

impl PasswordPage {
    fn new(user: User) -> PasswordPage {
        PasswordPage {
            signed_in: Some(user),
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

async fn password_page(SignedIn(user): SignedIn) -> Result<Response, WebError> {
    Ok(render(&PasswordPage::new(user))?.into_response())
}

/// Changes the signed-in user's password: the current one, then the new one twice. Every
/// other session of theirs ends (a phone left logged in elsewhere is logged out); this one
/// stays.
async fn change_password(
    State(state): State<AppState>,
    SignedIn(user): SignedIn,
    headers: HeaderMap,
    Form(form): Form<PasswordForm>,
) -> Result<Response, WebError> {
    let login = Login::parse(&user.login)?;
    let mut page = PasswordPage::new(user.clone());
    if let Err(error) = users::check_password_strength(&form.new) {
        page.new_error = Some(capitalise(&error.to_string()));
    } else if form.new != form.repeat {
        page.repeat_error = Some("The two new passwords differ; type it again.".into());
    }
    let stored = users::find_user(&state.db, &login).await?;
    let current = form.current;
    let new = form.new;
    let checked_new = page.new_error.is_none() && page.repeat_error.is_none();
    // Both argon2 steps off the async workers, as at login.
    let (matches, hash) = tokio::task::spawn_blocking(move || {
        let matches = stored.is_some_and(|(_, hash)| users::verify_password(&hash, &current));
        let hash = (matches && checked_new).then(|| users::hash_password(&new));
        (matches, hash)
    })
    .await?;
    if !matches {
        page.current_error = Some("This is not your current password.".into());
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
/// home page. Anything else (`//evil.example`, `https://…`) would be an open redirect.
fn landing(next: &str, role: Role) -> String {
    let local = next.starts_with('/')
        && !next.starts_with("//")
        && !next.contains('\\')
        && !next.starts_with("/login");
    if local {
        next.to_owned()
    } else {
        match role {
            Role::Manager => "/".to_owned(),
            Role::TeamLeader => "/team".to_owned(),
        }
    }
}

fn duration_words(seconds: i64) -> String {
    if seconds < 90 {
        format!("{seconds} seconds")
    } else {
        format!(
            "{} minutes",
            seconds.div_euclid(60) + i64::from(seconds % 60 > 0)
        )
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
            "/login",
        ] {
            assert_eq!(landing(bad, Role::Manager), "/", "{bad}");
            assert_eq!(landing(bad, Role::TeamLeader), "/team", "{bad}");
        }
    }

    #[test]
    fn lockouts_are_told_in_seconds_or_whole_minutes() {
        assert_eq!(duration_words(30), "30 seconds");
        assert_eq!(duration_words(120), "2 minutes");
        assert_eq!(duration_words(121), "3 minutes");
    }
}
