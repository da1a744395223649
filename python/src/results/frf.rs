//! `Frf`: the result of `Model.frf` (the facade's `Study::frf`), and the
//! checks of its arguments.

use super::{frozen, html_table, num};
use crate::convert::{from_json, json, out1};
use crate::{bad, error};
use beatlab::facade::{Frequencies, FrfKind, FrfOptions, FrfResult};
use beatlab::Study;
use numpy::{Complex64, PyArray1, PyArrayMethods};
use pyo3::prelude::*;

/// What `Model.frf` asks for.
pub struct FrfRequest {
    pub input: String,
    pub outputs: Vec<String>,
    pub freqs_hz: Vec<f64>,
    pub kind: String,
}

/// A computed FRF.
pub struct FrfRun(FrfResult);

impl FrfRequest {
    /// The arguments checked (their messages name the arguments), then
    /// [`Study::frf`].
    pub fn run(self, study: &Study) -> PyResult<FrfRun> {
        if let Some((i, f)) = self
            .freqs_hz
            .iter()
            .enumerate()
            .find(|(_, f)| !(f.is_finite() && **f >= 0.0))
        {
            return Err(bad(format!(
                "freq_hz[{i}] = {f}: frequencies must be finite and ≥ 0 Hz"
            )));
        }
        if self.freqs_hz.is_empty() {
            return Err(bad("freq_hz: give at least one frequency"));
        }
        let kind = match self.kind.as_str() {
            "receptance" => FrfKind::Receptance,
            "mobility" => FrfKind::Mobility,
            "accelerance" => FrfKind::Accelerance,
            other => {
                return Err(bad(format!(
                    "kind = {other:?}: expected \"receptance\", \"mobility\" or \"accelerance\""
                )))
            }
        };
        let options = FrfOptions {
            kind,
            ..FrfOptions::new(&self.input, &self.outputs, Frequencies::List(self.freqs_hz))
        };
        study.frf(&options).map(FrfRun).map_err(error)
    }
}

/// `beatlab frf`: H(f) from one input to each output.
#[allow(non_snake_case)]
#[pyclass(module = "beatlab", frozen)]
pub struct Frf {
    /// The frequencies, Hz, (N,).
    #[pyo3(get)]
    freq_hz: Py<PyAny>,
    /// H, complex, (len(outputs), N); receptance in m/N (or m/m for base
    /// motion), mobility in m/(N·s), accelerance in m/(N·s²).
    #[pyo3(get)]
    H: Py<PyAny>,
    summary: String,
    text: String,
    /// The peaks' table rows (output, f, |H|, ζ estimate).
    peaks: Vec<Vec<String>>,
}

impl Frf {
    pub fn new(py: Python<'_>, run: FrfRun) -> PyResult<Self> {
        let FrfRun(run) = run;
        let k = run.values.len();
        let n = run.frequencies_hz.len();
        let h: Vec<Complex64> = run
            .values
            .iter()
            .flatten()
            .map(|c| Complex64::new(c.re, c.im))
            .collect();
        let h = PyArray1::from_vec(py, h).reshape([k, n])?.into_any();
        let peaks = run
            .summary
            .peaks
            .iter()
            .map(|p| {
                vec![
                    p.output.clone(),
                    num(p.frequency_hz),
                    format!("{:.6e}", p.magnitude),
                    p.damping_ratio_estimate
                        .map_or("—".into(), |z| format!("{z:.4}")),
                ]
            })
            .collect();
        let text = format!(
            "<beatlab.Frf: {} outputs × {n} frequencies>",
            run.values.len()
        );
        Ok(Self {
            freq_hz: frozen(out1(py, run.frequencies_hz))?,
            H: frozen(h)?,
            summary: json(&run.summary)?,
            text,
            peaks,
        })
    }
}

#[pymethods]
impl Frf {
    /// The summary (a new dict on each access): exactly ``summary.json`` of
    /// ``beatlab frf``.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &self.summary)
    }

    fn __repr__(&self) -> String {
        self.text.clone()
    }

    fn _repr_html_(&self) -> String {
        let title = format!("{} — resonance peaks", self.text.replace('<', "&lt;"));
        html_table(
            &title,
            &["output", "f (Hz)", "|H|", "ζ (half power)"],
            &self.peaks,
        )
    }
}
