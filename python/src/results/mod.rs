//! The result classes: `Modes` (`modes.rs`), `Simulation`
//! (`simulation.rs`), `Sweep` (`sweep.rs`), `Frf` (`frf.rs`).
//!
//! Each holds read-only NumPy arrays (SI units, named in the docstrings)
//! and the library's report, whose `to_dict()` (or `summary`) is the JSON
//! the CLI prints for the same run (`modes --json`, `simulate`'s
//! `summary.json`, `sweep --json`, `frf`'s `summary.json`), parsed afresh on
//! each call. `repr` is one line; `_repr_html_` is a small table for
//! notebooks.

mod frf;
mod modes;
mod simulation;
mod sweep;

pub use frf::{Frf, FrfRequest};
pub use modes::Modes;
pub use simulation::{Simulation, SimulationRequest};
pub use sweep::Sweep;

use pyo3::prelude::*;

/// A read-only view of an array (results are not edited in place).
pub(super) fn frozen(a: Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
    a.getattr("flags")?.setattr("writeable", false)?;
    Ok(a.unbind())
}

pub(super) fn html_table(title: &str, head: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = format!("<table><caption style=\"text-align:left\">{title}</caption><tr>");
    for h in head {
        s.push_str(&format!("<th>{h}</th>"));
    }
    s.push_str("</tr>");
    for r in rows {
        s.push_str("<tr>");
        for c in r {
            s.push_str(&format!("<td style=\"text-align:right\">{c}</td>"));
        }
        s.push_str("</tr>");
    }
    s.push_str("</table>");
    s
}

pub(super) fn num(x: f64) -> String {
    format!("{x:.6}")
}
