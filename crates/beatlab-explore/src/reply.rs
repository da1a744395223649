//! What the server answers: a [`Reply`] (status, content type, caching,
//! body), and the headers every response carries ([`SECURITY_HEADERS`]).
//!
//! Errors are JSON `{"error": "<message>", "status": N}` ([`Reply::error`]):
//! the message is the library's (it names the field, the value and what is
//! allowed) or the server's for a refused request.

use serde::Serialize;

/// The Content-Security-Policy of every response: the page's own scripts,
/// styles and requests only (no inline script, no eval), images of its
/// own or drawn (data:, blob: for the exports), never framed.
pub const CONTENT_SECURITY_POLICY: &str = "default-src 'none'; script-src 'self'; \
     style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; base-uri 'none'; \
     form-action 'none'; frame-ancestors 'none'";

/// The headers on every response, errors included.
pub const SECURITY_HEADERS: [(&str, &str); 4] = [
    ("Content-Security-Policy", CONTENT_SECURITY_POLICY),
    ("X-Content-Type-Options", "nosniff"),
    ("Referrer-Policy", "no-referrer"),
    ("Cross-Origin-Resource-Policy", "same-origin"),
];

/// The content types the server sends.
pub mod content_type {
    /// JSON answers and errors.
    pub const JSON: &str = "application/json";
    /// `POST /api/model.toml`.
    pub const TOML: &str = "text/plain; charset=utf-8";
}

/// How a response may be cached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Caching {
    /// An analysis or an error: `no-store`.
    NoStore,
    /// An embedded asset: `no-cache` (revalidated by its `ETag`, so a new
    /// binary's page is never mixed with an old one's scripts).
    Revalidate,
}

impl Caching {
    /// The `Cache-Control` value.
    pub fn header(self) -> &'static str {
        match self {
            Self::NoStore => "no-store",
            Self::Revalidate => "no-cache",
        }
    }
}

/// One response.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reply {
    /// The HTTP status.
    pub status: u16,
    /// The `Content-Type`.
    pub content_type: &'static str,
    /// The `Cache-Control`.
    pub caching: Caching,
    /// Further headers (`ETag`, `Set-Cookie`, `Content-Disposition`,
    /// `Retry-After`, `Allow`).
    pub headers: Vec<(&'static str, String)>,
    /// The body.
    pub body: Vec<u8>,
}

impl Reply {
    /// A 200 answer of `body` with `content_type`, not stored.
    pub fn ok(content_type: &'static str, body: Vec<u8>) -> Self {
        Self {
            status: 200,
            content_type,
            caching: Caching::NoStore,
            headers: Vec::new(),
            body,
        }
    }

    /// A 200 JSON answer: `value` pretty-printed with a final newline, the
    /// bytes `--json` prints.
    pub fn json<T: Serialize + ?Sized>(value: &T) -> Self {
        match serde_json::to_vec_pretty(value) {
            Ok(mut body) => {
                body.push(b'\n');
                Self::ok(content_type::JSON, body)
            }
            Err(e) => Self::error(500, &format!("cannot serialise the result: {e}")),
        }
    }

    /// A 200 JSON answer, compact (no indentation) with a final newline:
    /// the same value as [`Reply::json`] in fewer bytes, for the large
    /// answers (series, maps, sweeps).
    pub fn json_compact<T: Serialize + ?Sized>(value: &T) -> Self {
        match serde_json::to_vec(value) {
            Ok(mut body) => {
                body.push(b'\n');
                Self::ok(content_type::JSON, body)
            }
            Err(e) => Self::error(500, &format!("cannot serialise the result: {e}")),
        }
    }

    /// The error `{"error": message, "status": status}`.
    pub fn error(status: u16, message: &str) -> Self {
        #[derive(Serialize)]
        struct Error<'a> {
            error: &'a str,
            status: u16,
        }
        let mut body = serde_json::to_vec(&Error {
            error: message,
            status,
        })
        .unwrap_or_default();
        body.push(b'\n');
        Self {
            status,
            ..Self::ok(content_type::JSON, body)
        }
    }

    /// With one more header.
    pub fn with_header(mut self, name: &'static str, value: String) -> Self {
        self.headers.push((name, value));
        self
    }
}

/// The reason phrase of `status`.
pub fn reason(status: u16) -> &'static str {
    match status {
        200 => "OK",
        304 => "Not Modified",
        400 => "Bad Request",
        403 => "Forbidden",
        404 => "Not Found",
        405 => "Method Not Allowed",
        408 => "Request Timeout",
        411 => "Length Required",
        413 => "Content Too Large",
        415 => "Unsupported Media Type",
        421 => "Misdirected Request",
        422 => "Unprocessable Content",
        431 => "Request Header Fields Too Large",
        500 => "Internal Server Error",
        501 => "Not Implemented",
        503 => "Service Unavailable",
        505 => "HTTP Version Not Supported",
        _ => "",
    }
}
