//! The one error type of the web layer, with its status codes. Pages answer with a short
//! HTML page (or a redirect to the login), the API with `{"error": "…"}`; server errors are
//! logged with their cause and shown to the user only as a plain sentence.

use askama::Template;
use axum::Json;
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::{Html, IntoResponse, Redirect, Response};

use crate::db::users::User;
use crate::error::Error;
use crate::i18n::Lang;

/// Why a request was not answered as asked.
#[derive(Debug, thiserror::Error)]
pub enum WebError {
    /// A page was asked for without a valid session: log in, then come back to `next`.
    #[error("log in to see this page")]
    LoginRequired {
        /// The path (and query) to return to after logging in.
        next: String,
    },
    /// The API was called without a valid token or session.
    #[error("a valid API token is needed: send `Authorization: Bearer TOKEN`")]
    Unauthorized,
    /// The user is known but may not do this.
    #[error("{0}")]
    Forbidden(&'static str),
    /// A state-changing request came from another site.
    #[error("refused: this request was sent from another site")]
    CrossSite,
    /// Nothing lives here.
    #[error("there is no such page")]
    NotFound,
    /// Too many failed logins in a row.
    #[error("too many failed logins; try again in {retry_after_s} s")]
    TooManyAttempts {
        /// Seconds until the next attempt is checked.
        retry_after_s: i64,
    },
    /// A request body over its limit; nothing of it was stored.
    #[error("the upload is larger than the limit of {} MB; nothing was stored", limit_bytes.div_ceil(1 << 20))]
    TooLarge {
        /// The limit, in bytes.
        limit_bytes: usize,
    },
    /// A blocking task (password hashing, an import) did not finish.
    #[error("a background task failed: {0}")]
    Task(#[from] tokio::task::JoinError),
    /// A handler panicked (a bug); the panic message went to the log.
    #[error("a request handler panicked")]
    Panicked,
    /// The stored state forbids the request (a read-only plan), with a message for the user.
    #[error("{0}")]
    Conflict(String),
    /// Everything else, from the layers below.
    #[error(transparent)]
    App(Error),
}

impl From<Error> for WebError {
    fn from(error: Error) -> Self {
        match error {
            Error::Conflict(message) => WebError::Conflict(message),
            other => WebError::App(other),
        }
    }
}

/// The same errors answered as JSON, for `/api/v1`.
#[derive(Debug)]
pub struct ApiError(pub WebError);

impl<E: Into<WebError>> From<E> for ApiError {
    fn from(error: E) -> Self {
        ApiError(error.into())
    }
}

impl WebError {
    /// The status code of the answer.
    pub fn status(&self) -> StatusCode {
        match self {
            WebError::LoginRequired { .. } => StatusCode::SEE_OTHER,
            WebError::Unauthorized => StatusCode::UNAUTHORIZED,
            WebError::Forbidden(_) | WebError::CrossSite => StatusCode::FORBIDDEN,
            WebError::NotFound => StatusCode::NOT_FOUND,
            WebError::Conflict(_) | WebError::App(Error::Conflict(_)) => StatusCode::CONFLICT,
            WebError::TooManyAttempts { .. } => StatusCode::TOO_MANY_REQUESTS,
            WebError::TooLarge { .. } => StatusCode::PAYLOAD_TOO_LARGE,
            WebError::App(Error::Invalid(_)) => StatusCode::BAD_REQUEST,
            WebError::Task(_) | WebError::Panicked | WebError::App(_) => {
                StatusCode::INTERNAL_SERVER_ERROR
            }
        }
    }

    /// What the user is told: the error itself, or for server errors a plain sentence (the
    /// cause goes to the log).
    fn public_message(&self) -> String {
        let status = self.status();
        if status.is_server_error() {
            tracing::error!(error = %self, "request failed");
            "Something went wrong on our side; it has been logged.".to_owned()
        } else {
            self.to_string()
        }
    }

    fn with_headers(&self, mut response: Response) -> Response {
        *response.status_mut() = self.status();
        if let WebError::TooManyAttempts { retry_after_s } = self
            && let Ok(value) = HeaderValue::from_str(&retry_after_s.to_string())
        {
            response.headers_mut().insert(header::RETRY_AFTER, value);
        }
        response
    }
}

#[derive(Template)]
#[template(path = "error.html")]
struct ErrorPage {
    signed_in: Option<User>,
    /// English: an error is answered without its request, so without its language.
    lang: Lang,
    status: u16,
    reason: &'static str,
    message: String,
}

impl IntoResponse for WebError {
    fn into_response(self) -> Response {
        if let WebError::LoginRequired { next } = &self {
            let query = percent_encode(next);
            return Redirect::to(&format!("/login?next={query}")).into_response();
        }
        let status = self.status();
        let page = ErrorPage {
            signed_in: None,
            lang: Lang::english(),
            status: status.as_u16(),
            reason: status.canonical_reason().unwrap_or("Error"),
            message: capitalise(&self.public_message()),
        };
        let body = match page.render() {
            Ok(html) => Html(html).into_response(),
            Err(_) => page.message.into_response(),
        };
        self.with_headers(body)
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        let error = match self.0 {
            WebError::LoginRequired { .. } => WebError::Unauthorized,
            other => other,
        };
        let body = Json(serde_json::json!({ "error": error.public_message() })).into_response();
        let mut response = error.with_headers(body);
        if error.status() == StatusCode::UNAUTHORIZED {
            response
                .headers_mut()
                .insert(header::WWW_AUTHENTICATE, HeaderValue::from_static("Bearer"));
        }
        response
    }
}

impl IntoResponse for Error {
    fn into_response(self) -> Response {
        WebError::App(self).into_response()
    }
}

/// The answer when a handler panicked: logged, and a plain 500 page for the user.
pub(super) fn panic_response(_panic: Box<dyn std::any::Any + Send>) -> Response {
    WebError::Panicked.into_response()
}

/// A message as a sentence: its first letter upper case, a full stop at the end.
pub(super) fn capitalise(text: &str) -> String {
    let mut chars = text.chars();
    let Some(first) = chars.next() else {
        return String::new();
    };
    let stop = if text.ends_with(['.', '!', '?']) {
        ""
    } else {
        "."
    };
    format!("{}{}{stop}", first.to_uppercase(), chars.as_str())
}

/// Percent-encodes a path for the `next` query parameter.
fn percent_encode(next: &str) -> String {
    next.bytes()
        .map(|b| match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'_' | b'.' | b'~' | b'/' => {
                char::from(b).to_string()
            }
            _ => format!("%{b:02X}"),
        })
        .collect()
}
