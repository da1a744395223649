//! Who may talk to the server: every request passes [`Guard::admit`]
//! before it is routed.
//!
//! - **Host** must name this server: `localhost`, `127.0.0.1`, `[::1]` or
//!   the bound address, with the bound port (a DNS-rebinding page's
//!   requests carry its own host name and are refused).
//! - **Origin** (on `/api/*`): a POST must carry one, and any Origin must be
//!   `http://` + the request's Host; `Origin: null` (sandboxed frames,
//!   `file:` pages) and `Sec-Fetch-Site: cross-site` are refused.
//! - **Token** (bound to an address other than loopback): 32 bytes of OS
//!   randomness, new at each start, printed once in the URL
//!   (`http://ADDR:PORT/?token=…`), required on every request as the
//!   header `X-Beatlab-Token`, or the cookie `beatlab_token_PORT`
//!   (`HttpOnly; SameSite=Strict`) set by the first `GET /?token=…`.
//!   Compared in constant time (`subtle`).
//!
//! Every refusal is 403 JSON naming what was wrong.

use crate::http::{Method, Request};
use crate::reply::Reply;
use std::net::SocketAddr;
use subtle::ConstantTimeEq;

/// The header that carries the token.
pub const TOKEN_HEADER: &str = "x-beatlab-token";

/// A random token.
#[derive(Clone, PartialEq, Eq)]
pub struct Token(String);

impl std::fmt::Debug for Token {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Token(…)")
    }
}

impl Token {
    /// 32 bytes of OS randomness as 64 hex digits.
    ///
    /// # Errors
    /// When the OS has no randomness to give.
    pub fn random() -> std::io::Result<Self> {
        let mut bytes = [0u8; 32];
        getrandom::fill(&mut bytes).map_err(|e| std::io::Error::other(e.to_string()))?;
        Ok(Self(bytes.iter().map(|b| format!("{b:02x}")).collect()))
    }

    /// The token's text (for the URL printed at start).
    pub fn as_str(&self) -> &str {
        &self.0
    }

    /// Whether `given` is the token, in time independent of where they differ.
    pub fn matches(&self, given: &str) -> bool {
        bool::from(self.0.as_bytes().ct_eq(given.as_bytes()))
    }
}

/// What an admitted request needs besides its answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Admission {
    /// Nothing.
    Plain,
    /// The token came in the query of `GET /`: set the cookie.
    SetCookie,
}

/// The checks of this server (module doc).
#[derive(Debug, Clone)]
pub struct Guard {
    /// The Host values accepted, lower case.
    hosts: Vec<String>,
    token: Option<Token>,
    port: u16,
}

impl Guard {
    /// The guard of a server listening on `addr`; `token` when it is not
    /// loopback.
    pub fn new(addr: SocketAddr, token: Option<Token>) -> Self {
        let port = addr.port();
        let ip = match addr.ip() {
            std::net::IpAddr::V6(v6) => format!("[{v6}]"),
            v4 => v4.to_string(),
        };
        let mut hosts: Vec<String> = ["localhost", "127.0.0.1", "[::1]", &ip]
            .iter()
            .map(|h| format!("{h}:{port}"))
            .collect();
        hosts.dedup();
        Self { hosts, token, port }
    }

    /// The token, if one is required.
    pub fn token(&self) -> Option<&Token> {
        self.token.as_ref()
    }

    /// The cookie that carries the token.
    pub fn cookie_name(&self) -> String {
        format!("beatlab_token_{}", self.port)
    }

    /// The `Set-Cookie` value of an admitted `GET /?token=…`.
    pub fn set_cookie(&self) -> Option<String> {
        self.token.as_ref().map(|t| {
            format!(
                "{}={}; Path=/; HttpOnly; SameSite=Strict",
                self.cookie_name(),
                t.as_str()
            )
        })
    }

    /// Admits `request` or refuses it with 403 (module doc).
    ///
    /// # Errors
    /// The refusal, naming the header and its value.
    pub fn admit(&self, request: &Request) -> Result<Admission, Reply> {
        let refuse = |m: String| Err(Reply::error(403, &m));
        let host = match request.header("host") {
            None => return refuse("the request has no Host header".into()),
            Some(h) if request.header_count("host") > 1 => {
                return refuse(format!(
                    "the request has more than one Host header ({h}, …)"
                ))
            }
            Some(h) => h,
        };
        if !self.hosts.iter().any(|a| a.eq_ignore_ascii_case(host)) {
            return refuse(format!(
                "Host \"{host}\" is not this server: use one of {}",
                self.hosts.join(", ")
            ));
        }
        if request.path.starts_with("/api/") {
            let origin = request.header("origin");
            match origin {
                Some("null") => {
                    return refuse("Origin \"null\" is refused: send the page's origin".into())
                }
                Some(o) if !o.eq_ignore_ascii_case(&format!("http://{host}")) => {
                    return refuse(format!(
                        "Origin \"{o}\" is not this server's (http://{host})"
                    ))
                }
                None if request.method == Method::Post => {
                    return refuse(format!(
                        "a POST to {} needs the Origin header (http://{host})",
                        request.path
                    ))
                }
                _ => {}
            }
            if request
                .header("sec-fetch-site")
                .is_some_and(|s| s.eq_ignore_ascii_case("cross-site"))
            {
                return refuse("a cross-site request is refused (Sec-Fetch-Site)".into());
            }
        }
        let Some(token) = &self.token else {
            return Ok(Admission::Plain);
        };
        if let Some(given) = request.header(TOKEN_HEADER) {
            return if token.matches(given) {
                Ok(Admission::Plain)
            } else {
                refuse("the X-Beatlab-Token header is not this server's token".into())
            };
        }
        if let Some(given) = self.cookie(request) {
            if token.matches(given) {
                return Ok(Admission::Plain);
            }
        }
        let in_query = request
            .query
            .as_deref()
            .and_then(|q| q.split('&').find_map(|p| p.strip_prefix("token=")));
        match in_query {
            Some(given) if request.method == Method::Get && request.path == "/" => {
                if token.matches(given) {
                    Ok(Admission::SetCookie)
                } else {
                    refuse("the token in the URL is not this server's".into())
                }
            }
            _ => refuse(
                "this server needs its token: open the URL it printed (…/?token=…), \
                 or send the X-Beatlab-Token header"
                    .into(),
            ),
        }
    }

    /// The value of this server's cookie in `request`, if any.
    fn cookie<'r>(&self, request: &'r Request) -> Option<&'r str> {
        let name = self.cookie_name();
        request
            .headers
            .iter()
            .filter(|(n, _)| n == "cookie")
            .flat_map(|(_, v)| v.split(';'))
            .find_map(|pair| {
                let (n, v) = pair.trim().split_once('=')?;
                (n == name).then_some(v)
            })
    }
}
