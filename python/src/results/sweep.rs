//! `Sweep`: the result of `Model.sweep`, wrapping the facade's one
//! `SweepResult` (dense or sparse solver).

use super::{frozen, html_table, num};
use crate::convert::{from_json, json, out1, out2};
use beatlab::facade::{SweepResult, SweepSolution};
use pyo3::prelude::*;

/// `beatlab sweep`: the modes along one parameter.
#[pyclass(module = "beatlab", frozen)]
pub struct Sweep {
    /// The parameter's values, SI, (len,).
    #[pyo3(get)]
    values: Py<PyAny>,
    /// ω of each mode at each value, rad/s, (len, n) (or (len, count)).
    #[pyo3(get)]
    omega: Py<PyAny>,
    /// f, Hz, same shape.
    #[pyo3(get)]
    frequency_hz: Py<PyAny>,
    /// T_b of modes 1 and 2, s, (len,); inf where degenerate.
    #[pyo3(get)]
    beat_period: Py<PyAny>,
    /// ζ of the damped modes, (len, n); None for an undamped model.
    #[pyo3(get)]
    damping_ratio: Py<PyAny>,
    /// The swept parameter's name.
    #[pyo3(get)]
    parameter: String,
    json: String,
    text: String,
}

/// The columns a sweep result is made of.
struct SweepColumns<'a> {
    parameter: &'a str,
    model: &'a str,
    values: Vec<f64>,
    omegas: Vec<Vec<f64>>,
    beat: Vec<Option<f64>>,
    zeta: Option<Vec<Vec<f64>>>,
    json: String,
}

impl Sweep {
    fn build(py: Python<'_>, c: SweepColumns<'_>) -> PyResult<Self> {
        let len = c.values.len();
        let n = c.omegas.first().map_or(0, Vec::len);
        let flat: Vec<f64> = c.omegas.iter().flatten().copied().collect();
        let f: Vec<f64> = flat
            .iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect();
        let text = format!(
            "<beatlab.Sweep of {} in {:?}: {len} values, {n} modes per value>",
            c.parameter, c.model
        );
        let zeta = match c.zeta {
            Some(z) => frozen(out2(py, z.into_iter().flatten().collect(), len, n)?)?,
            None => py.None(),
        };
        Ok(Self {
            values: frozen(out1(py, c.values))?,
            omega: frozen(out2(py, flat, len, n)?)?,
            frequency_hz: frozen(out2(py, f, len, n)?)?,
            beat_period: frozen(out1(
                py,
                c.beat
                    .into_iter()
                    .map(|b| b.unwrap_or(f64::INFINITY))
                    .collect(),
            ))?,
            damping_ratio: zeta,
            parameter: c.parameter.to_string(),
            json: c.json,
            text,
        })
    }

    /// Wraps the facade's result, dense or sparse.
    pub fn new(py: Python<'_>, s: SweepResult) -> PyResult<Self> {
        let json = json(&s)?;
        let omegas = s
            .points
            .iter()
            .map(|p| p.modes.iter().map(|m| m.omega_rad_s).collect())
            .collect();
        let beat = s.points.iter().map(|p| p.beat_period_s).collect();
        let n = s.points.first().map_or(0, |p| p.modes.len());
        let dense = matches!(s.solution, SweepSolution::Dense { .. });
        let zeta = (dense && s.points.iter().all(|p| p.damped.is_some())).then(|| {
            s.points
                .iter()
                .map(|p| {
                    let d = p.damped.as_ref().expect("checked");
                    (0..n)
                        .map(|i| {
                            d.damping_ratios
                                .get(i)
                                .copied()
                                .flatten()
                                .unwrap_or(f64::NAN)
                        })
                        .collect()
                })
                .collect()
        });
        Self::build(
            py,
            SweepColumns {
                parameter: &s.parameter,
                model: &s.model,
                values: s.values.clone(),
                omegas,
                beat,
                zeta,
                json,
            },
        )
    }
}

#[pymethods]
impl Sweep {
    /// The sweep as a dict: exactly ``beatlab sweep --json``.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &self.json)
    }

    fn __repr__(&self) -> String {
        self.text.clone()
    }

    fn _repr_html_(&self, py: Python<'_>) -> PyResult<String> {
        let v: Vec<f64> = self.values.bind(py).extract()?;
        let w: Vec<Vec<f64>> = self.omega.bind(py).extract()?;
        let tb: Vec<f64> = self.beat_period.bind(py).extract()?;
        let n = w.first().map_or(0, Vec::len);
        let mut head = vec![self.parameter.clone()];
        head.extend((1..=n).map(|i| format!("ω{i} (rad/s)")));
        head.push("T_b (s)".into());
        let head: Vec<&str> = head.iter().map(String::as_str).collect();
        let pick: Vec<usize> = if v.len() <= 12 {
            (0..v.len()).collect()
        } else {
            (0..6).chain(v.len() - 6..v.len()).collect()
        };
        let rows = pick
            .iter()
            .map(|&i| {
                let mut r = vec![num(v[i])];
                r.extend(w[i].iter().map(|x| num(*x)));
                r.push(num(tb[i]));
                r
            })
            .collect::<Vec<_>>();
        Ok(html_table(&self.text.replace('<', "&lt;"), &head, &rows))
    }
}
