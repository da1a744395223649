//! `Modes`: the result of `Model.modes` (dense or sparse path).

use super::{frozen, html_table, num};
use crate::convert::{from_json, json, out1, out2};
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
    report: Report,
    model: String,
}

/// The library's report, serialised only when `to_dict` asks.
enum Report {
    Dense(Box<beatlab::report::ModesReport>),
    Sparse(Box<beatlab::report_sparse::SparseModesReport>),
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
    pub fn dense(py: Python<'_>, r: beatlab::report::ModesReport) -> PyResult<Self> {
        let n = r.coordinates.len();
        let count = r.modes.len();
        let eig: Vec<f64> = r.modes.iter().map(|m| m.eigenvalue).collect();
        let omega: Vec<f64> = r.modes.iter().map(|m| m.omega_rad_s).collect();
        let f: Vec<f64> = r.modes.iter().map(|m| m.frequency_hz).collect();
        let shapes = if r.modes.iter().all(|m| m.shape_mass_normalized.len() == n) {
            let mut s = vec![0.0; n * count];
            for (j, m) in r.modes.iter().enumerate() {
                for i in 0..n {
                    s[i * count + j] = m.shape_mass_normalized[i];
                }
            }
            frozen(out2(py, s, n, count)?)?
        } else {
            py.None()
        };
        let zeta = match &r.damped {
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
            path: "dense",
            model: r.model.clone(),
            report: Report::Dense(Box::new(r)),
        })
    }

    pub fn sparse(py: Python<'_>, r: beatlab::report_sparse::SparseModesReport) -> PyResult<Self> {
        let columns = r.modes.iter().map(|m| m.shape_mass_normalized.as_slice());
        let shapes = shape_matrix(py, r.degrees_of_freedom, columns)?;
        let col = |f: fn(&beatlab::report_sparse::SparseMode) -> f64| -> Vec<f64> {
            r.modes.iter().map(f).collect()
        };
        let (eig, omega, f) = (
            col(|m| m.eigenvalue),
            col(|m| m.omega_rad_s),
            col(|m| m.frequency_hz),
        );
        Ok(Self {
            eigenvalues: frozen(out1(py, eig))?,
            omega: frozen(out1(py, omega))?,
            frequency_hz: frozen(out1(py, f))?,
            shapes,
            beat_period: r.beat_period_s.unwrap_or(f64::INFINITY),
            damping_ratio: py.None(),
            path: "sparse",
            model: r.model.clone(),
            report: Report::Sparse(Box::new(r)),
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
        let text = match &self.report {
            Report::Dense(r) => json(r)?,
            Report::Sparse(r) => json(r)?,
        };
        from_json(py, &text)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let f: Vec<f64> = self.frequency_hz.bind(py).extract()?;
        let shown: Vec<String> = f.iter().take(6).map(|x| num(*x)).collect();
        Ok(format!(
            "<beatlab.Modes of {:?} ({}): f = [{}{}] Hz, T_b = {} s>",
            self.model,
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
            self.model, self.beat_period
        );
        Ok(html_table(&title, &head, &self.rows(py)?))
    }
}
