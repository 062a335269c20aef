//! No control character comes in through a form or an address: a NUL (`%00`) would reach
//! the database, where PostgreSQL's text cannot hold it (a 500) and SQLite's can (a backup
//! that PostgreSQL then refuses), and the others (a bell, an escape) are no farm's value.
//! One middleware on the pages refuses them with a 400 that says what and where, before any
//! handler runs; the tab and the line breaks of a text box pass. Uploads are files, read by
//! the importers, which reject such a row with its number.

use axum::body::Body;
use axum::extract::Request;
use axum::http::header::CONTENT_TYPE;
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};

use super::{SMALL_BODY_BYTES, WebError};
use crate::error::Error;

/// Answers 400 when the address or a form body holds a control character, else runs the
/// request with its body as it came.
pub(super) async fn refuse(request: Request, next: Next) -> Response {
    let in_address = request
        .uri()
        .path_and_query()
        .map(|p| p.as_str())
        .and_then(control);
    if let Some(found) = in_address {
        return refused(&format!("the address holds the control character {found}"));
    }
    let is_form = request
        .headers()
        .get(CONTENT_TYPE)
        .and_then(|value| value.to_str().ok())
        .is_some_and(|value| {
            value
                .to_ascii_lowercase()
                .starts_with("application/x-www-form-urlencoded")
        });
    if !is_form {
        return next.run(request).await;
    }
    let (parts, body) = request.into_parts();
    let Ok(bytes) = axum::body::to_bytes(body, SMALL_BODY_BYTES).await else {
        return WebError::TooLarge {
            limit_bytes: SMALL_BODY_BYTES,
        }
        .into_response();
    };
    if let Some(found) = std::str::from_utf8(&bytes).ok().and_then(control) {
        return refused(&format!("the form holds the control character {found}"));
    }
    next.run(Request::from_parts(parts, Body::from(bytes)))
        .await
}

fn refused(what: &str) -> Response {
    WebError::App(Error::Invalid(format!(
        "{what}, which no value may have; remove it and send again"
    )))
    .into_response()
}

/// The first control character in URL-encoded `text` (raw or as `%XX`), but the tab, the
/// carriage return and the line feed, as `U+00XX`.
fn control(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let allowed = |b: u8| matches!(b, b'\t' | b'\n' | b'\r');
    let is_control = |b: u8| (b < 0x20 || b == 0x7f) && !allowed(b);
    let mut i = 0;
    while i < bytes.len() {
        let byte = bytes[i];
        if is_control(byte) {
            return Some(format!("U+{byte:04X}"));
        }
        if byte == b'%'
            && let Some(hex) = text.get(i + 1..i + 3)
            && let Ok(decoded) = u8::from_str_radix(hex, 16)
            && is_control(decoded)
        {
            return Some(format!("U+{decoded:04X}"));
        }
        i += 1;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_nul_or_escape_is_found_raw_or_encoded_and_line_breaks_are_not() {
        assert_eq!(control("name=Ana%00Horvat").as_deref(), Some("U+0000"));
        assert_eq!(control("/workers/W1%1b").as_deref(), Some("U+001B"));
        assert_eq!(control("a=b%7F").as_deref(), Some("U+007F"));
        assert_eq!(control("a=\u{1}").as_deref(), Some("U+0001"));
        assert_eq!(control("note=line%0D%0Anext%09tab"), None);
        assert_eq!(control("name=%C5%81ukasz&pct=100%25&x=%zz"), None);
    }
}
