//! The multistart of `Model.tune` in two parts (`beatlab.distributed.tune`):
//! `Model.tune_ends(vary, targets, start, stop, starts=None, seed=None)`,
//! the facade's `Study::tune_ends` (the Levenberg–Marquardt ends of starts
//! `start..stop`, a dict of lists: `start`, `log_parameters`, `stop`,
//! `iterations`, `evaluations`, `failed`), and `Model.tune(..., ends=...)`,
//! `Study::tune_merge` of the joined ends: the design by the library's own
//! rules, equal to `Model.tune` with the same arguments.
//!
//! # Errors
//! `BeatlabError` with the library's message (as `Model.tune`; a range past
//! the number of starts, ends that are not every start once); `ValueError`
//! for an `ends` that is not such a dict.

use beatlab::facade::{TuneEnds, TuneOptions};
use pyo3::prelude::*;
use std::ops::Range;

/// `Study::tune_ends` as a dict of lists.
pub fn ends<'py>(
    py: Python<'py>,
    study: beatlab::Study,
    options: TuneOptions,
    range: Range<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let ends = crate::interrupt::run(py, move || study.tune_ends(&options, range))?
        .map_err(crate::error)?;
    let text = serde_json::to_string(&ends).map_err(|e| crate::bad(e.to_string()))?;
    py.import("json")?.call_method1("loads", (text,))
}

/// `Study::tune_merge` of `ends` (the joined dicts of `tune_ends`).
pub fn merge<'py>(
    py: Python<'py>,
    study: beatlab::Study,
    options: TuneOptions,
    ends: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    let text: String = py
        .import("json")?
        .call_method1("dumps", (ends,))?
        .extract()?;
    let ends: TuneEnds = serde_json::from_str(&text).map_err(|e| {
        pyo3::exceptions::PyValueError::new_err(format!(
            "ends: {e} (expected the joined dicts of Model.tune_ends)"
        ))
    })?;
    let result = crate::interrupt::run(py, move || study.tune_merge(&options, &ends))?
        .map_err(crate::error)?;
    crate::tune::to_python(py, &result)
}
