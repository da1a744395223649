//! `Modes`: the result of `Model.modes`, wrapping the facade's one
//! `ModalResult` (dense or sparse solver).

use super::{frozen, html_table, num};
use crate::convert::{from_json, json, out1, out2};
use beatlab::facade::{ModalResult, Mode};
use pyo3::prelude::*;

/// `beatlab modes`: natural frequencies and mass-normalised shapes.
#[pyclass(module = "beatlab", frozen)]
pub struct Modes {
    /// λ = ω², rad²/s², ascending.
    #[pyo3(get)]
    eigenvalues: Py<PyAny>,
    /// ω, rad/s.
    #[pyo3(get)]
    omega: Py<PyAny>,
    /// f = ω/2π, Hz.
    #[pyo3(get)]
    frequency_hz: Py<PyAny>,
    /// Shapes, n × count, column j mass-normalised (φᵀMφ = 1); None when
    /// computed with ``shapes=False``.
    #[pyo3(get)]
    shapes: Py<PyAny>,
    /// T_b = 2π/|ω₂ − ω₁| of modes 1 and 2, s; inf when degenerate.
    #[pyo3(get)]
    beat_period: f64,
    /// ζ of the damped modes (damped models), else None.
    #[pyo3(get)]
    damping_ratio: Py<PyAny>,
    /// "dense" or "sparse".
    #[pyo3(get)]
    path: &'static str,
    /// The library's result, serialised only when `to_dict` asks.
    result: Box<ModalResult>,
}

/// The shapes as one n × count array (column j = mode j), or None when
/// they were not kept.
fn shape_matrix<'a>(
    py: Python<'_>,
    n: usize,
    columns: impl ExactSizeIterator<Item = &'a [f64]> + Clone,
) -> PyResult<Py<PyAny>> {
    let count = columns.len();
    if count == 0 || columns.clone().any(|c| c.len() != n) {
        return Ok(py.None());
    }
    let mut s = vec![0.0; n * count];
    for (j, c) in columns.enumerate() {
        for (i, &v) in c.iter().enumerate() {
            s[i * count + j] = v;
        }
    }
    frozen(out2(py, s, n, count)?)
}

impl Modes {
    /// Wraps the facade's result, dense or sparse.
    pub fn new(py: Python<'_>, r: ModalResult) -> PyResult<Self> {
        let columns = r.modes.iter().map(|m| m.shape_mass_normalized.as_slice());
        let shapes = shape_matrix(py, r.degrees_of_freedom(), columns)?;
        let col = |f: fn(&Mode) -> f64| -> Vec<f64> { r.modes.iter().map(f).collect() };
        let (eig, omega, f) = (
            col(|m| m.eigenvalue),
            col(|m| m.omega_rad_s),
            col(|m| m.frequency_hz),
        );
        let zeta = match r.dense().and_then(|d| d.damped.as_ref()) {
            Some(d) => {
                let z: Vec<f64> = d
                    .numbered()
                    .map(|m| m.damping_ratio.unwrap_or(f64::NAN))
                    .collect();
                frozen(out1(py, z))?
            }
            None => py.None(),
        };
        Ok(Self {
            eigenvalues: frozen(out1(py, eig))?,
            omega: frozen(out1(py, omega))?,
            frequency_hz: frozen(out1(py, f))?,
            shapes,
            beat_period: r.beat_period_s.unwrap_or(f64::INFINITY),
            damping_ratio: zeta,
            path: r.path(),
            result: Box::new(r),
        })
    }

    fn rows(&self, py: Python<'_>) -> PyResult<Vec<Vec<String>>> {
        let f: Vec<f64> = self.frequency_hz.bind(py).extract()?;
        let w: Vec<f64> = self.omega.bind(py).extract()?;
        let z: Option<Vec<f64>> = self.damping_ratio.bind(py).extract()?;
        Ok((0..f.len())
            .map(|i| {
                let mut r = vec![(i + 1).to_string(), num(f[i]), num(w[i])];
                if let Some(z) = &z {
                    r.push(z.get(i).map_or("—".into(), |z| format!("{z:.4}")));
                }
                r
            })
            .collect())
    }
}

#[pymethods]
impl Modes {
    /// The report as a dict: exactly ``beatlab modes --json``.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &json(&*self.result)?)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let f: Vec<f64> = self.frequency_hz.bind(py).extract()?;
        let shown: Vec<String> = f.iter().take(6).map(|x| num(*x)).collect();
        Ok(format!(
            "<beatlab.Modes of {:?} ({}): f = [{}{}] Hz, T_b = {} s>",
            self.result.model,
            self.path,
            shown.join(", "),
            if f.len() > 6 { ", …" } else { "" },
            self.beat_period
        ))
    }

    fn _repr_html_(&self, py: Python<'_>) -> PyResult<String> {
        let mut head = vec!["mode", "f (Hz)", "ω (rad/s)"];
        if !self.damping_ratio.is_none(py) {
            head.push("ζ");
        }
        let title = format!(
            "modes of {} — T<sub>b</sub> = {} s",
            self.result.model, self.beat_period
        );
        Ok(html_table(&title, &head, &self.rows(py)?))
    }
}
