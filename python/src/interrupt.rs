//! Ctrl-C during a long call: the work runs on a rayon task while the
//! calling thread waits without the GIL, waking every [`POLL`] to run
//! Python's signal handlers ([`Python::check_signals`]). When one raises
//! (`KeyboardInterrupt` for SIGINT), the library's interruption is
//! requested ([`beatlab::facade::interrupt::request`]): the work stops at its next
//! check (a map row, a sweep point, an integration step, a round of the
//! sparse eigensolver, a frequency of an FRF) and the exception is
//! raised once it has stopped — within a fraction of a second, not when the
//! call would have finished.
//!
//! Signal handlers run only in Python's main thread: a call from another
//! thread (a Dask worker's) is not woken by Ctrl-C, but stops too when the
//! main thread's call is interrupted (the library's request is
//! process-wide); it then raises `KeyboardInterrupt` as well.

use pyo3::prelude::*;
use std::sync::mpsc::{sync_channel, RecvTimeoutError};
use std::time::Duration;

/// How often the waiting thread runs Python's signal handlers.
pub const POLL: Duration = Duration::from_millis(20);

/// Dense modes of at most this many coordinates take ≲ 3 ms (n = 50:
/// 2.3 ms on two loaded cores), less than a [`POLL`]: they run on the
/// calling thread (GIL released), without the handoff to a rayon task
/// (≈ 0.1 ms on a loaded machine, more than the whole 2-coordinate call).
pub const BRIEF_DENSE_DOF: usize = 50;

/// `work()`, computed without the GIL and stopped by a signal handler's
/// exception (Ctrl-C), which is then raised.
///
/// # Errors
/// The exception of a signal handler.
pub fn run<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    let (tx, mut rx) = sync_channel(1);
    rayon::in_place_scope(|s| {
        s.spawn(move |_| {
            // The receiver is gone only after an error was returned.
            let _ = tx.send(work());
        });
        loop {
            let (got, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
            rx = back;
            match got {
                Ok(value) => return Ok(value),
                // The task panicked: the scope re-raises its panic.
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(crate::bad("the computation panicked"))
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
            if let Err(e) = py.check_signals() {
                let stop = beatlab::facade::interrupt::request();
                // The work returns at its next check; wait for it so that
                // nothing it borrows (a NumPy buffer) outlives the call.
                py.detach(move || drop(rx.recv()));
                drop(stop);
                return Err(e);
            }
        }
    })
}
