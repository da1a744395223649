//! The bounds of what one request may ask for, each defined once here and
//! reported by `GET /api/model` (`limits`), so the page knows them.
//!
//! Every bound refuses with a 4xx JSON error naming the field, the value
//! and the bound; none of them is a crash.

use serde::Serialize;
use std::time::Duration;

/// The request's bounds (the defaults: [`Limits::DEFAULT`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Limits {
    /// The largest request body, bytes (64 KiB): 413 above.
    pub max_body_bytes: usize,
    /// The largest request head (request line and headers), bytes (16 KiB):
    /// 431 above.
    pub max_head_bytes: usize,
    /// The most headers in a request (64): 431 above.
    pub max_headers: usize,
    /// The most entries in a request's `set` (256).
    pub max_parameters: usize,
    /// The most cells of a map, x × y (250 000 = 500 × 500).
    pub max_map_cells: usize,
    /// The most points of a sweep or an FRF (20 000).
    pub max_points: usize,
    /// The most samples of a simulation per coordinate (200 000; the
    /// samples are `duration_s / dt_s + 1`).
    pub max_samples: usize,
    /// The most numbers a simulation may answer, samples × coordinates
    /// (2 000 000).
    pub max_series_values: usize,
    /// The most analyses running at once (one per core, at least 2): a
    /// request that finds them busy waits up to
    /// [`Limits::analysis_wait`], then gets 503 with `Retry-After`.
    pub max_analyses: usize,
    /// The most open connections (512): the next is answered 503 and closed.
    pub max_connections: usize,
    /// How long a request waits for a free analysis (2 s).
    #[serde(skip)]
    pub analysis_wait: Duration,
    /// How long a request may take to arrive once begun, head and body
    /// (10 s): 408 and closed after (a slow or stalled client holds one
    /// connection's thread, never the others').
    #[serde(skip)]
    pub request_timeout: Duration,
    /// How long an idle kept-alive connection stays open (30 s).
    #[serde(skip)]
    pub idle_timeout: Duration,
}

impl Limits {
    /// The bounds of `beatlab explore` (see each field).
    pub const DEFAULT: Limits = Limits {
        max_body_bytes: 64 * 1024,
        max_head_bytes: 16 * 1024,
        max_headers: 64,
        max_parameters: 256,
        max_map_cells: 500 * 500,
        max_points: 20_000,
        max_samples: 200_000,
        max_series_values: 2_000_000,
        max_analyses: 2,
        max_connections: 512,
        analysis_wait: Duration::from_secs(2),
        request_timeout: Duration::from_secs(10),
        idle_timeout: Duration::from_secs(30),
    };

    /// The defaults with [`Limits::max_analyses`] one per core (at least 2).
    pub fn for_this_machine() -> Self {
        let cores = std::thread::available_parallelism().map_or(2, |n| n.get());
        Self {
            max_analyses: cores.max(2),
            ..Self::DEFAULT
        }
    }
}

impl Default for Limits {
    fn default() -> Self {
        Self::DEFAULT
    }
}
