//! The beatlab explorer: a local web application, served by the `beatlab`
//! binary (`beatlab explore [MODEL]`), whose every number is computed by the
//! library through its facade.
//!
//! A front end like the CLI and the Python package: it imports
//! `beatlab::facade` and `beatlab::error` only, reads a request into the
//! facade's options, calls one method and answers with the same serialised
//! result the CLI's `--json` prints (`POST /api/modes` with
//! `{"set": {"c1": "2500 N/m"}}` answers with the bytes of
//! `beatlab modes MODEL --set c1=2500 --json`).
//!
//! The page's assets (`src/assets/`) are embedded in the binary: no CDN, no
//! network at run time, no npm step.
//!
//! (Skeleton: the server, the API and the page are being built — issue 29.)

use std::net::IpAddr;

/// How `beatlab explore` serves.
///
/// Defaults ([`ExploreOptions::default`]): the paper's model, address
/// 127.0.0.1, port 8765, no browser opened.
#[derive(Debug, Clone)]
pub struct ExploreOptions {
    /// The model: a preset name or the path of a `.toml` file. Default `paper`.
    pub model: String,
    /// The `--set` overrides applied to the model first, in order.
    pub set: Vec<String>,
    /// The address to listen on. Default 127.0.0.1 (loopback only).
    pub bind: IpAddr,
    /// The port; 0 asks the system for a free one. Default 8765.
    pub port: u16,
}

impl Default for ExploreOptions {
    fn default() -> Self {
        Self {
            model: "paper".to_string(),
            set: Vec::new(),
            bind: IpAddr::from([127, 0, 0, 1]),
            port: 8765,
        }
    }
}
