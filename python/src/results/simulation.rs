//! `Simulation`: the result of `Model.simulate`, and the checks of its
//! arguments (those of `beatlab simulate`).

use super::{frozen, html_table};
use crate::convert::{from_json, json, out1, out2};
use crate::{bad, error};
use beatlab::damping::Damping;
use beatlab::integrate::{Method, Rk45Options, StepControl};
use beatlab::loads::Loads;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{pure_mode_start, SimulationSpec};
use beatlab::spectrum::Window;
use pyo3::prelude::*;

/// What `Model.simulate` asks for (checked as `beatlab simulate` checks it).
pub struct SimulationRequest {
    pub x0: Vec<f64>,
    pub v0: Option<Vec<f64>>,
    pub duration_s: f64,
    pub dt_s: f64,
    pub method: Option<String>,
    pub nonlinear: bool,
    pub forces: Vec<String>,
    pub bases: Vec<String>,
    pub window: String,
    pub mode: Option<usize>,
    pub rtol: Option<f64>,
    pub atol: Option<f64>,
}

/// A finished simulation and the coordinate names.
pub struct SimulationRun {
    sim: beatlab::simulation::Simulation,
    n: usize,
}

impl SimulationRequest {
    pub fn run(self, model: &Model) -> PyResult<SimulationRun> {
        let system = model.assemble().map_err(error)?;
        let modal = ModalAnalysis::new(&system).map_err(error)?;
        let n = system.dof();
        let grid = TimeGrid::new(self.duration_s, self.dt_s, n).map_err(error)?;
        let check_len = |v: &Vec<f64>, what: &str| {
            if v.len() == n {
                Ok(())
            } else {
                Err(bad(format!(
                    "{what} has {} components, but model {} has {n} coordinates",
                    v.len(),
                    model.name()
                )))
            }
        };
        check_len(&self.x0, "x0")?;
        let mut x0 = self.x0;
        let mut v0 = self.v0.unwrap_or_else(|| vec![0.0; n]);
        check_len(&v0, "v0")?;
        if let Some(k) = self.mode {
            (x0, v0) = pure_mode_start(&modal, k, &x0).map_err(error)?;
        }
        let loaded = !self.forces.is_empty() || !self.bases.is_empty();
        let chosen = self
            .method
            .as_deref()
            .unwrap_or(if self.nonlinear || loaded {
                "rk45"
            } else {
                "exact"
            });
        let rk45 = chosen == "rk45";
        if !rk45 && (self.rtol.is_some() || self.atol.is_some()) {
            return Err(bad(format!(
                "rtol and atol apply only to method=\"rk45\" (got {chosen:?})"
            )));
        }
        let method = match chosen {
            "exact" if loaded => {
                return Err(bad(
                    "method=\"exact\" is the free response; with forces or bases use \"rk45\" (the default), \"verlet\" or \"newmark\"",
                ))
            }
            "exact" => Method::Exact,
            "verlet" => Method::Verlet,
            "newmark" => Method::Newmark,
            "rk45" => {
                let StepControl::Adaptive { rtol, atol } = Rk45Options::default().control else {
                    unreachable!("the default is adaptive")
                };
                let control =
                    StepControl::adaptive(self.rtol.unwrap_or(rtol), self.atol.unwrap_or(atol))
                        .map_err(error)?;
                Method::Rk45(Rk45Options {
                    control,
                    ..Default::default()
                })
            }
            other => {
                return Err(bad(format!(
                    "method = {other:?}: expected \"exact\", \"rk45\", \"verlet\" or \"newmark\""
                )))
            }
        };
        if self.nonlinear && !rk45 {
            return Err(bad(format!(
                "method = {chosen:?} cannot integrate the nonlinear equations: use \"rk45\""
            )));
        }
        if self.nonlinear && loaded {
            return Err(bad(
                "forces and bases apply to the linear equations; nonlinear runs are free vibrations",
            ));
        }
        let window = match self.window.as_str() {
            "hann" => Window::Hann,
            "rect" | "rectangular" => Window::Rectangular,
            other => {
                return Err(bad(format!(
                    "window = {other:?}: expected \"hann\" or \"rect\""
                )))
            }
        };
        let spec = SimulationSpec {
            x0,
            v0,
            grid,
            method,
            window,
        };
        use beatlab::simulation::Simulation as S;
        let sim = if self.nonlinear {
            S::run_nonlinear(model, &system, &modal, &spec)
        } else if model.is_damped() || loaded {
            let damping = Damping::new(model, &system, &modal).map_err(error)?;
            let loads = Loads::new(model, &damping, &self.forces, &self.bases).map_err(error)?;
            S::run_damped(model.name(), &system, &modal, &damping, &loads, &spec)
        } else {
            S::run(model.name(), &system, &modal, &spec)
        }
        .map_err(error)?;
        Ok(SimulationRun { sim, n })
    }
}

/// `beatlab simulate`: the sampled motion, energies and spectra.
#[allow(non_snake_case)]
#[pyclass(module = "beatlab", frozen)]
pub struct Simulation {
    /// Sample times t_k = k·dt, s, shape (N,).
    #[pyo3(get)]
    t: Py<PyAny>,
    /// Displacements, m or rad, shape (n, N) (row j = coordinate j).
    #[pyo3(get)]
    x: Py<PyAny>,
    /// Velocities, m/s or rad/s, (n, N).
    #[pyo3(get)]
    v: Py<PyAny>,
    /// Accelerations, m/s² or rad/s², (n, N).
    #[pyo3(get)]
    a: Py<PyAny>,
    /// Kinetic energy T, J, (N,).
    #[pyo3(get)]
    T: Py<PyAny>,
    /// Potential energy U, J, (N,).
    #[pyo3(get)]
    U: Py<PyAny>,
    /// Total energy E = T + U, J, (N,).
    #[pyo3(get)]
    E: Py<PyAny>,
    /// Spectrum bin frequencies, Hz, (F,).
    #[pyo3(get)]
    spectrum_hz: Py<PyAny>,
    /// Amplitude spectra of x, (n, F).
    #[pyo3(get)]
    spectrum: Py<PyAny>,
    summary: String,
    text: String,
}

impl Simulation {
    pub fn new(py: Python<'_>, run: SimulationRun) -> PyResult<Self> {
        let SimulationRun { sim, n } = run;
        let summary = json(&sim.summary)?;
        let s = &sim.summary;
        let text = format!(
            "<beatlab.Simulation of {:?}: {}, {} samples at dt = {} s, E0 = {:.6e} J, max relative drift {:.2e}>",
            s.model, s.method, s.samples, s.dt_s, s.energy.initial_j, s.energy.max_relative_drift
        );
        let samples = sim.trajectory.grid.samples;
        let dt = sim.trajectory.grid.dt_s;
        let t: Vec<f64> = (0..samples).map(|k| sim.trajectory.grid.time(k)).collect();
        debug_assert!(dt > 0.0);
        let energy = sim.energy;
        let e: Vec<f64> = energy
            .kinetic_j
            .iter()
            .zip(&energy.potential_j)
            .map(|(a, b)| a + b)
            .collect();
        let bins = sim.spectra.first().map_or(0, |s| s.frequency_hz.len());
        let spectrum_hz = sim
            .spectra
            .first()
            .map(|s| s.frequency_hz.clone())
            .unwrap_or_default();
        let spectrum: Vec<f64> = sim
            .spectra
            .iter()
            .flat_map(|s| s.amplitude.iter().copied())
            .collect();
        let (x, v, a) = sim.trajectory.into_histories();
        Ok(Self {
            t: frozen(out1(py, t))?,
            x: frozen(out2(py, x, n, samples)?)?,
            v: frozen(out2(py, v, n, samples)?)?,
            a: frozen(out2(py, a, n, samples)?)?,
            T: frozen(out1(py, energy.kinetic_j))?,
            U: frozen(out1(py, energy.potential_j))?,
            E: frozen(out1(py, e))?,
            spectrum_hz: frozen(out1(py, spectrum_hz))?,
            spectrum: frozen(out2(py, spectrum, sim.spectra.len(), bins)?)?,
            summary,
            text,
        })
    }
}

#[pymethods]
impl Simulation {
    /// The run's summary (a new dict on each access): exactly
    /// ``summary.json`` of ``beatlab simulate``.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        from_json(py, &self.summary)
    }

    fn __repr__(&self) -> String {
        self.text.clone()
    }

    fn _repr_html_(&self, py: Python<'_>) -> PyResult<String> {
        let s = self.summary(py)?;
        let mut rows = Vec::new();
        for key in ["method", "samples", "dt_s", "max_error_vs_exact"] {
            if let Ok(v) = s.get_item(key) {
                rows.push(vec![key.to_string(), v.str()?.to_string()]);
            }
        }
        let e = s.get_item("energy")?;
        for key in ["initial_j", "max_relative_drift"] {
            rows.push(vec![
                format!("energy.{key}"),
                e.get_item(key)?.str()?.to_string(),
            ]);
        }
        Ok(html_table(
            &self.text.replace('<', "&lt;"),
            &["", ""],
            &rows,
        ))
    }
}
