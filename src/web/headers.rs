//! The security headers every response carries, whatever answered it (a page, a redirect,
//! a 404, a panic's 500): one middleware layer, outside every other but the request id and
//! the trace.
//!
//! The policy allows only this site's own files: scripts, styles and images from `'self'`,
//! no inline script or style (the templates use external files and classes, and the charts
//! are SVG markup with presentation attributes, which the policy does not touch), no
//! plugins, no framing by any site, forms posted only here.

use axum::extract::State;
use axum::http::{HeaderName, HeaderValue, header};
use axum::response::Response;

/// The `Content-Security-Policy` of every response.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'self'; script-src 'self'; \
     style-src 'self'; img-src 'self'; object-src 'none'; base-uri 'self'; \
     form-action 'self'; frame-ancestors 'none'";

/// The `Strict-Transport-Security` sent when the cookies are `Secure` (served behind HTTPS):
/// a year, and not `includeSubDomains`, for a farm's other hosts under its domain may well
/// still be plain HTTP.
pub const STRICT_TRANSPORT_SECURITY: &str = "max-age=31536000";

/// The headers every response carries, and HSTS as well when `https` (`--secure-cookies`):
/// HSTS over plain HTTP would be ignored by browsers at best and lock a farm out of a
/// loopback install at worst.
pub(super) async fn add(State(https): State<bool>, mut response: Response) -> Response {
    let headers = response.headers_mut();
    let mut set = |name: HeaderName, value: &'static str| {
        headers
            .entry(name)
            .or_insert(HeaderValue::from_static(value));
    };
    set(header::CONTENT_SECURITY_POLICY, CONTENT_SECURITY_POLICY);
    set(header::X_FRAME_OPTIONS, "DENY");
    set(header::X_CONTENT_TYPE_OPTIONS, "nosniff");
    set(header::REFERRER_POLICY, "same-origin");
    if https {
        set(header::STRICT_TRANSPORT_SECURITY, STRICT_TRANSPORT_SECURITY);
    }
    response
}
