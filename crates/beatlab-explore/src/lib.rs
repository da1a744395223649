//! The beatlab explorer: a local web application, served by the `beatlab`
//! binary (`beatlab explore [MODEL]`), whose every number is computed by the
//! library through its facade.
//!
//! A front end like the CLI and the Python package: it imports
//! `beatlab::facade` and `beatlab::error` only, reads a request into the
//! facade's options, calls one method and answers with the same serialised
//! result the CLI's `--json` prints (`POST /api/modes` with
//! `{"set": {"c1": "2500 N/m"}}` answers with the bytes of
//! `beatlab modes MODEL --set "c1=2500 N/m" --json`); `POST /api/update`
//! answers several of them for one state in one request, each member those
//! same bytes (a slider move of the page). The routes, bodies,
//! answers and limits are in docs/GUIDE.md ("The explorer's API") and
//! [`routes`].
//!
//! # Why a synchronous server
//! Each request is a CPU-bound analysis of micro- to milliseconds
//! (bench/README.md, "Explorer"), asked by one page on this machine; an
//! async runtime would only move them to a blocking pool, and axum on
//! tokio, hyper and tower adds dozens of crates to the build the README's
//! two commands time (issue 27: ≤ 5 min together on 2 cores).
//! So: std's `TcpListener`, a thread per connection (bounded), `httparse`
//! (hyper's request parser, no dependencies) for the head, and a bounded
//! pool of analyses. The small synchronous servers were weighed and not
//! taken: tiny_http 0.12 bounds neither a header line's length nor a
//! connection's time (src/http.rs).
//!
//! # Security (src/guard.rs)
//! 127.0.0.1 unless `--bind`; any non-loopback address requires a random
//! token on every request. Host and Origin are checked, bodies and every
//! count are bounded ([`Limits`]), no path of the file system reaches the
//! API (the model is fixed at start; exports are downloads), and every
//! response carries a strict Content-Security-Policy
//! ([`reply::CONTENT_SECURITY_POLICY`]), `nosniff` and `no-referrer`.
//!
//! The page's assets (`src/assets/`) are embedded in the binary by build.rs:
//! no CDN, no network at run time, no npm step.

use std::net::IpAddr;

pub mod api;
pub mod guard;
pub mod http;
mod limits;
mod permits;
pub mod reply;
pub mod routes;
mod server;

pub use limits::Limits;
pub use server::{Server, Stopper};

/// How `beatlab explore` serves.
///
/// Defaults ([`ExploreOptions::default`]): the paper's model, address
/// 127.0.0.1, port 8765, the bounds [`Limits::for_this_machine`].
#[derive(Debug, Clone)]
pub struct ExploreOptions {
    /// The model: a preset name or the path of a `.toml` file. Default `paper`.
    pub model: String,
    /// The `--set` overrides applied to the model first, in order.
    pub set: Vec<String>,
    /// The address to listen on. Default 127.0.0.1 (loopback only); any
    /// other than a loopback address requires the token.
    pub bind: IpAddr,
    /// The port; 0 asks the system for a free one. Default 8765.
    pub port: u16,
    /// The request bounds. Default [`Limits::for_this_machine`].
    pub limits: Limits,
}

impl Default for ExploreOptions {
    fn default() -> Self {
        Self {
            model: "paper".to_string(),
            set: Vec::new(),
            bind: IpAddr::from([127, 0, 0, 1]),
            port: 8765,
            limits: Limits::for_this_machine(),
        }
    }
}

/// Why the server could not start.
#[derive(Debug, thiserror::Error)]
pub enum ExploreError {
    /// The model or a `--set` override (the library's message).
    #[error("{0}")]
    Model(beatlab::Error),
    /// The address could not be listened on.
    #[error("cannot listen on {addr}: {source}")]
    Listen {
        /// The address asked for.
        addr: std::net::SocketAddr,
        /// The system's error.
        source: std::io::Error,
    },
    /// No OS randomness for the token.
    #[error("cannot make the access token (no OS randomness): {0}")]
    Random(std::io::Error),
}
