//! Interruption of long computations: one process-wide request flag that
//! the library's long loops poll.
//!
//! A caller that can be interrupted (the Python binding on Ctrl-C) calls
//! [`request`] and keeps the returned [`Request`] until the computation has
//! returned; dropping it withdraws the request. The loops poll [`check`] at
//! their natural boundaries — a row of a map, a point of a sweep, a time
//! step of an integrator, a round of the sparse eigensolver — and return
//! [`Error::Interrupted`] while a request stands (an FRF's pieces stop at
//! their next frequency, for the caller's [`check`]), so an interruption is
//! answered within one such unit of work (a 2000 × 2000 map of ζ₁ stopped
//! 0.09 s after Ctrl-C, against the 55 s it takes). A dense
//! eigendecomposition is one unit, and so is the exact free response
//! (bounded by the memory of the trajectory).
//!
//! The flag is process-wide, not per call: a request stops every
//! computation of the process running at that moment (Ctrl-C means stop),
//! and polling costs one relaxed atomic load. Nothing but [`request`] sets
//! it; the command-line program never does (a signal ends the process).
//!
//! # Errors
//! [`check`] returns [`Error::Interrupted`] while a request stands.

use crate::error::{Error, Result};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Requests standing (a count, so that overlapping requests compose).
static REQUESTS: AtomicUsize = AtomicUsize::new(0);

/// A standing request to interrupt; withdrawn when dropped.
#[derive(Debug)]
#[must_use = "the request is withdrawn when dropped"]
pub struct Request(());

impl Drop for Request {
    fn drop(&mut self) {
        REQUESTS.fetch_sub(1, Ordering::Relaxed);
    }
}

/// Asks every running computation to stop at its next [`check`].
pub fn request() -> Request {
    REQUESTS.fetch_add(1, Ordering::Relaxed);
    Request(())
}

/// Whether an interruption is requested.
pub fn requested() -> bool {
    REQUESTS.load(Ordering::Relaxed) > 0
}

/// `Err(`[`Error::Interrupted`]`)` while an interruption is requested.
///
/// # Errors
/// [`Error::Interrupted`].
#[inline]
pub fn check() -> Result<()> {
    if requested() {
        Err(Error::Interrupted)
    } else {
        Ok(())
    }
}
