//! `Model.tune(vary, targets, starts=None, seed=None)`: the facade's
//! `Study::tune` (`beatlab tune --vary … --target …`) with the GIL
//! released, returned as the `--json` dict (`json.loads` of the same
//! serialisation, so the keys are the CLI's) with the numeric series as
//! NumPy arrays: `answer["frequencies_hz"]`, each solution's
//! `frequencies_hz`, and the curve as `curve["arclength_log"]` (n,),
//! `curve["parameters_si"][name]` (n,), `curve["frequencies_hz"]` (n, modes).
//!
//! # Errors
//! `BeatlabError` with the library's message (an unknown parameter with the
//! closest name, LO ≥ HI, a target with a wrong unit, …). An unmet design
//! is not an error: `result["status"] == "unmet"`.

use beatlab::facade::{Search, TuneOptions, TuneResult};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Runs the design and converts it.
pub fn tune<'py>(
    py: Python<'py>,
    study: beatlab::Study,
    vary: Vec<String>,
    targets: Vec<String>,
    starts: Option<usize>,
    seed: Option<u64>,
) -> PyResult<Bound<'py, PyAny>> {
    let options = options(vary, targets, starts, seed);
    let result = crate::interrupt::run(py, move || study.tune(&options))?.map_err(crate::error)?;
    to_python(py, &result)
}

/// The options of `Model.tune`'s arguments (the defaults of [`Search`]).
pub fn options(
    vary: Vec<String>,
    targets: Vec<String>,
    starts: Option<usize>,
    seed: Option<u64>,
) -> TuneOptions {
    let defaults = Search::default();
    TuneOptions {
        vary,
        targets,
        search: Search {
            starts: starts.unwrap_or(defaults.starts).max(1),
            seed: seed.unwrap_or(defaults.seed),
            ..defaults
        },
    }
}

/// The result as the `--json` dict with NumPy arrays (module doc).
pub fn to_python<'py>(py: Python<'py>, r: &TuneResult) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(r).map_err(|e| crate::bad(e.to_string()))?;
    let dict = py.import("json")?.call_method1("loads", (text,))?;
    let array = |v: &[f64]| PyArray1::from_vec(py, v.to_vec()).into_any();
    let answer = dict.get_item("answer")?;
    answer.set_item("frequencies_hz", array(&r.answer.frequencies_hz))?;
    let solutions = dict.get_item("solutions")?;
    for (k, s) in r.solutions.iter().enumerate() {
        solutions
            .get_item(k)?
            .set_item("frequencies_hz", array(&s.frequencies_hz))?;
    }
    if let Some(c) = &r.curve {
        let curve = PyDict::new(py);
        let s: Vec<f64> = c.points.iter().map(|p| p.arclength_log).collect();
        curve.set_item("arclength_log", array(&s))?;
        let params = PyDict::new(py);
        for v in &r.varied {
            let x: Vec<f64> = c.points.iter().map(|p| p.parameters_si[&v.name]).collect();
            params.set_item(&v.name, array(&x))?;
        }
        curve.set_item("parameters_si", params)?;
        let modes = c.points.first().map_or(0, |p| p.frequencies_hz.len());
        let f: Vec<f64> = c
            .points
            .iter()
            .flat_map(|p| p.frequencies_hz.iter().copied())
            .collect();
        let f = PyArray1::from_vec(py, f).reshape([c.points.len(), modes])?;
        curve.set_item("frequencies_hz", f)?;
        curve.set_item("ends", dict.get_item("curve")?.get_item("ends")?)?;
        dict.set_item("curve", curve)?;
    }
    Ok(dict)
}
