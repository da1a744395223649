//! `beatlab._beatlab`: the Python face of the beatlab library (PyO3).
//!
//! The Python package `beatlab` re-exports [`model::PyModel`] as
//! `beatlab.Model`, the result classes of [`results`] and
//! [`BeatlabError`]. Contract, the same as the library's:
//! - numbers are SI (kg, m, N/m, s, rad/s, Hz); strings may carry units
//!   (`"25 N/cm"`), parsed by the library's unit parser;
//! - arrays are NumPy `float64` (complex128 for FRFs), never lists; results
//!   are moved into NumPy without a copy where the library's layout allows
//!   (trajectories, maps), copied once otherwise (mode shapes);
//! - the GIL is released while Rust computes ([`Python::detach`]), and a
//!   long call stops on Ctrl-C with `KeyboardInterrupt` (`interrupt.rs`);
//! - every error is a [`BeatlabError`] (a `ValueError`) whose message is
//!   the library's [`beatlab::Error::report`] — the same text the CLI prints.
//!
//! Layout: `convert` (arguments in, arrays out), `interrupt` (Ctrl-C
//! during a call), `model` (the `Model`
//! class and its pickling recipe), `results` (the result classes and their
//! `repr`/HTML tables).

mod absorber;
mod convert;
mod identify;
mod interrupt;
mod model;
mod recipe;
mod results;
mod tolerance;
mod tune;
mod tune_ends;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    beatlab,
    BeatlabError,
    PyValueError,
    "An error of beatlab: bad input (the message names the field, the value and what is allowed) or a result refused by its own self-checks."
);

/// The library's error as a [`BeatlabError`] with its whole cause chain
/// (an option value refused by the facade as its cause);
/// an interrupted computation (see `interrupt.rs`) as `KeyboardInterrupt`.
pub(crate) fn error(e: beatlab::Error) -> PyErr {
    // A value the facade refused: the cause names it (the bindings name
    // their own arguments).
    let e = match e {
        beatlab::Error::Options(beatlab::error::OptionError::Invalid { cause, .. }) => *cause,
        e => e,
    };
    if matches!(e.root(), beatlab::Error::Interrupted) {
        return pyo3::exceptions::PyKeyboardInterrupt::new_err(e.report());
    }
    BeatlabError::new_err(e.report())
}

/// A [`BeatlabError`] with a message of the binding itself (argument checks).
pub(crate) fn bad(message: impl Into<String>) -> PyErr {
    BeatlabError::new_err(message.into())
}

#[pymodule]
fn _beatlab(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("BeatlabError", m.py().get_type::<BeatlabError>())?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<results::Modes>()?;
    m.add_class::<results::Simulation>()?;
    m.add_class::<results::Sweep>()?;
    m.add_class::<results::Frf>()?;
    m.add_function(wrap_pyfunction!(identify::identify, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add(
        "PRESETS",
        beatlab::facade::PRESETS
            .iter()
            .map(|p| p.to_string())
            .collect::<Vec<_>>(),
    )?;
    Ok(())
}
