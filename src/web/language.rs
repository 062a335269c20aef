//! Which language a translated page is in ([`Asked::lang`]), and the language switcher
//! (`POST /language`, `templates/_languages.html`).
//!
//! A person's own setting wins; before logging in (or without a setting) the switcher's
//! choice, kept in a cookie; then the browser's `Accept-Language`; then English
//! ([`Lang::negotiate`]). The switcher saves a signed-in person's setting, audited like a
//! manager's change on the People page.

use axum::extract::{FromRequestParts, State};
use axum::http::HeaderMap;
use axum::http::header::{ACCEPT_LANGUAGE, REFERER, SET_COOKIE};
use axum::http::request::Parts;
use axum::response::{IntoResponse, Redirect, Response};
use axum::routing::post;
use axum::{Form, Router};
use serde::Deserialize;

use super::AppState;
use super::auth::{cookie, local_path, session_user};
use super::error::WebError;
use crate::db::users::{self, Login, Role, User};
use crate::i18n::Lang;

/// The cookie keeping the switcher's choice of someone not logged in.
const LANGUAGE_COOKIE: &str = "harvest_language";

/// A year, in seconds: how long the switcher's cookie lasts.
const COOKIE_LIFETIME_S: i64 = 365 * 86_400;

pub(super) fn router() -> Router<AppState> {
    Router::new().route("/language", post(switch))
}

/// What the request asks for, besides a person's setting: the switcher's cookie and the
/// browser's `Accept-Language`.
#[derive(Clone, Debug, Default)]
pub(super) struct Asked {
    chosen: Option<String>,
    accept_language: Option<String>,
}

impl Asked {
    fn of(headers: &HeaderMap) -> Asked {
        Asked {
            chosen: cookie(headers, LANGUAGE_COOKIE).map(str::to_owned),
            accept_language: headers
                .get(ACCEPT_LANGUAGE)
                .and_then(|v| v.to_str().ok())
                .map(str::to_owned),
        }
    }

    /// The language of a translated page for `user` (or for someone not logged in).
    pub(super) fn lang(&self, user: Option<&User>) -> Lang {
        let setting = user
            .and_then(|u| u.language.as_deref())
            .or(self.chosen.as_deref());
        Lang::negotiate(setting, self.accept_language.as_deref())
    }
}

impl Asked {
    /// The language of a team's page for `user`: a team leader's, and English for a manager,
    /// whose view of a team is one of their pages (not translated yet).
    pub(super) fn team_page_lang(&self, user: &User) -> Lang {
        match user.role {
            Role::Manager => Lang::english(),
            Role::TeamLeader => self.lang(Some(user)),
        }
    }
}

impl<S: Send + Sync> FromRequestParts<S> for Asked {
    type Rejection = std::convert::Infallible;

    async fn from_request_parts(parts: &mut Parts, _: &S) -> Result<Self, Self::Rejection> {
        Ok(Asked::of(&parts.headers))
    }
}

#[derive(Debug, Deserialize)]
struct SwitchForm {
    language: String,
}

/// The switcher: saves the choice, then goes back to the page it was on.
async fn switch(
    State(state): State<AppState>,
    headers: HeaderMap,
    Form(form): Form<SwitchForm>,
) -> Result<Response, WebError> {
    let lang = Lang::find(&form.language).ok_or(WebError::NotFound)?;
    let user = session_user(&headers, &state).await?;
    let back = back_to(&headers).unwrap_or(match user.as_ref().map(|u| u.role) {
        Some(Role::Manager) => "/",
        Some(Role::TeamLeader) => "/team",
        None => "/login",
    });
    let back = Redirect::to(back);
    let Some(user) = user else {
        let secure = if state.config.secure_cookies {
            "; Secure"
        } else {
            ""
        };
        let cookie = format!(
            "{LANGUAGE_COOKIE}={}; SameSite=Lax; Path=/; Max-Age={COOKIE_LIFETIME_S}{secure}",
            lang.code()
        );
        return Ok(([(SET_COOKIE, cookie)], back).into_response());
    };
    let login = Login::parse(&user.login)?;
    users::set_language(&state.db, &login, Some(lang.code()), &user.login).await?;
    // What this server kept of the session has the old language.
    state.sessions.forget_user(user.id);
    Ok(back.into_response())
}

/// The path of the page the switcher was on, from `Referer` (same-origin only, by the site's
/// `Referrer-Policy`), when it is a path of this site.
fn back_to(headers: &HeaderMap) -> Option<&str> {
    let referer = headers.get(REFERER)?.to_str().ok()?;
    let after_scheme = referer.split_once("://").map_or(referer, |(_, rest)| rest);
    let path = &after_scheme[after_scheme.find('/')?..];
    local_path(path).then_some(path)
}
