//! The server: a listener, one thread per connection (at most
//! [`Limits::max_connections`]), the [`Guard`], the route table and a
//! bounded pool of analyses ([`Permits`]).
//!
//! [`Server::bind`] loads the model (fixed from then on: no request names a
//! file) and listens; [`Server::run`] serves until [`Stopper::stop`] (the
//! CLI calls it on SIGINT/SIGTERM), then returns, closing the listener.

use crate::api::{self, ApiError, ApiResult};
use crate::guard::{Admission, Guard, Token};
use crate::http::{serve_connection, write_reply, Framing, Method, Request};
use crate::limits::Limits;
use crate::permits::Permits;
use crate::reply::Reply;
use crate::routes::{asset_reply, route, Api, Route, Verb};
use crate::{ExploreError, ExploreOptions};
use beatlab::Study;
use std::net::{SocketAddr, TcpListener, TcpStream};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// What every connection shares.
#[derive(Debug)]
pub struct State {
    /// The model with the start's `--set` overrides.
    pub study: Study,
    /// The model's TOML text (its file, or the preset's shipped file), for
    /// `/api/model.toml`; `None` for a model without one.
    pub source_text: Option<crate::api::toml::SourceText>,
    /// The request bounds.
    pub limits: Limits,
    /// The checks.
    pub guard: Guard,
    /// The analyses running.
    pub permits: Permits,
}

/// A bound server, not yet serving.
#[derive(Debug)]
pub struct Server {
    listener: TcpListener,
    addr: SocketAddr,
    state: Arc<State>,
    stopping: Arc<AtomicBool>,
}

/// Stops a running [`Server`] from another thread (or a signal handler's).
#[derive(Debug, Clone)]
pub struct Stopper {
    addr: SocketAddr,
    stopping: Arc<AtomicBool>,
}

impl Stopper {
    /// Makes [`Server::run`] return: sets the flag and wakes the listener.
    pub fn stop(&self) {
        self.stopping.store(true, Ordering::SeqCst);
        let mut wake = self.addr;
        if wake.ip().is_unspecified() {
            wake.set_ip(match wake.ip() {
                std::net::IpAddr::V4(_) => std::net::Ipv4Addr::LOCALHOST.into(),
                std::net::IpAddr::V6(_) => std::net::Ipv6Addr::LOCALHOST.into(),
            });
        }
        let _ = TcpStream::connect_timeout(&wake, std::time::Duration::from_secs(1));
    }
}

impl Server {
    /// Loads the model of `options`, applies its overrides and listens.
    ///
    /// # Errors
    /// [`ExploreError::Model`] (the library's error: an unknown preset, a
    /// bad file or override); [`ExploreError::Listen`] (the address is in
    /// use or not this machine's); [`ExploreError::Random`] (no OS
    /// randomness for the token).
    pub fn bind(options: &ExploreOptions) -> Result<Self, ExploreError> {
        let mut study = Study::load(&options.model).map_err(ExploreError::Model)?;
        for s in &options.set {
            study.set(s).map_err(ExploreError::Model)?;
        }
        let source_text = crate::api::toml::source_text(&options.model);
        let listener =
            TcpListener::bind((options.bind, options.port)).map_err(|e| ExploreError::Listen {
                addr: SocketAddr::new(options.bind, options.port),
                source: e,
            })?;
        let addr = listener.local_addr().map_err(|e| ExploreError::Listen {
            addr: SocketAddr::new(options.bind, options.port),
            source: e,
        })?;
        let token = if options.bind.is_loopback() {
            None
        } else {
            Some(Token::random().map_err(ExploreError::Random)?)
        };
        let limits = options.limits;
        Ok(Self {
            listener,
            addr,
            state: Arc::new(State {
                study,
                source_text,
                limits,
                guard: Guard::new(addr, token),
                permits: Permits::new(limits.max_analyses),
            }),
            stopping: Arc::new(AtomicBool::new(false)),
        })
    }

    /// The address listened on (the port chosen when asked for 0).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The URL to open: `http://ADDR:PORT/`, with `?token=…` when one is
    /// required.
    pub fn url(&self) -> String {
        let host = match self.addr {
            SocketAddr::V6(a) => format!("[{}]:{}", a.ip(), a.port()),
            a => a.to_string(),
        };
        match self.state.guard.token() {
            Some(t) => format!("http://{host}/?token={}", t.as_str()),
            None => format!("http://{host}/"),
        }
    }

    /// What stops [`Server::run`].
    pub fn stopper(&self) -> Stopper {
        Stopper {
            addr: self.addr,
            stopping: self.stopping.clone(),
        }
    }

    /// Serves until [`Stopper::stop`]; the listener is closed on return.
    pub fn run(self) {
        let open = Arc::new(AtomicUsize::new(0));
        for stream in self.listener.incoming() {
            if self.stopping.load(Ordering::SeqCst) {
                break;
            }
            let Ok(mut stream) = stream else {
                // Out of descriptors or a reset before accept: wait a little
                // rather than spin.
                std::thread::sleep(std::time::Duration::from_millis(10));
                continue;
            };
            if open.fetch_add(1, Ordering::SeqCst) >= self.state.limits.max_connections {
                open.fetch_sub(1, Ordering::SeqCst);
                let _ = stream.set_write_timeout(Some(std::time::Duration::from_millis(200)));
                let busy = Reply::error(503, "too many open connections: try again")
                    .with_header("Retry-After", "1".into());
                let _ = write_reply(&mut stream, &busy, Framing::Close, false);
                continue;
            }
            let state = self.state.clone();
            let open_count = open.clone();
            let open = open.clone();
            let spawned = std::thread::Builder::new()
                .name("explore-connection".into())
                .spawn(move || {
                    serve_connection(stream, &state.limits, &|r| handle(&state, r));
                    open.fetch_sub(1, Ordering::SeqCst);
                });
            if spawned.is_err() {
                // No thread to be had: the connection was dropped (closed).
                open_count.fetch_sub(1, Ordering::SeqCst);
            }
        }
    }
}

/// The answer to one request: guard, route, method, then the asset or the
/// API's answer.
pub fn handle(state: &State, request: &Request) -> Reply {
    let admission = match state.guard.admit(request) {
        Ok(a) => a,
        Err(refusal) => return refusal,
    };
    let Some((verb, target)) = route(&request.path) else {
        return Reply::error(404, &format!("no such path: {}", request.path));
    };
    let allowed = matches!(
        (verb, &request.method),
        (Verb::Get, Method::Get | Method::Head) | (Verb::Post, Method::Post)
    );
    if !allowed {
        return Reply::error(405, &format!("{} takes {}", request.path, verb.allow()))
            .with_header("Allow", verb.allow().into());
    }
    let reply = match target {
        Route::Asset(a) => asset_reply(a, request.header("if-none-match")),
        Route::Api(api) => answer(state, api, request).unwrap_or_else(|e| e.reply()),
    };
    match (admission, state.guard.set_cookie()) {
        (Admission::SetCookie, Some(cookie)) => reply.with_header("Set-Cookie", cookie),
        _ => reply,
    }
}

/// The API's answer, in a permit of the analysis pool.
fn answer(state: &State, api: Api, request: &Request) -> ApiResult {
    if request.method == Method::Post {
        let json = request.header("content-type").is_some_and(|t| {
            t.split(';')
                .next()
                .is_some_and(|m| m.trim().eq_ignore_ascii_case("application/json"))
        });
        if !json {
            return Err(ApiError {
                status: 415,
                message: format!(
                    "Content-Type \"{}\" is refused: the body is application/json",
                    request.header("content-type").unwrap_or("")
                ),
            });
        }
    }
    let Some(_permit) = state.permits.acquire(state.limits.analysis_wait) else {
        return Err(ApiError {
            status: 503,
            message: format!(
                "the server is busy ({} analyses running): try again",
                state.limits.max_analyses
            ),
        });
    };
    let (study, body, limits) = (&state.study, request.body.as_slice(), &state.limits);
    match api {
        Api::Model => Ok(Reply::json(&api::model::ModelInfo::of(
            study.model(),
            *limits,
        ))),
        Api::Modes => api::modes::answer(study, body, limits),
        Api::Simulate => api::simulate::answer(study, body, limits),
        Api::Map => api::map::answer(study, body, limits),
        Api::Sweep => api::sweep::answer(study, body, limits),
        Api::Frf => api::frf::answer(study, body, limits),
        Api::Tune => api::tune::answer(study, body, limits),
        Api::ModelToml => api::toml::answer(study, state.source_text.as_ref(), body, limits),
        Api::Update => api::update::answer(study, body, limits),
    }
}
