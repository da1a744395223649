//! `Simulation`: the result of `Model.simulate` (the facade's
//! `Study::simulate`, whose rules — the default method, loads on the linear
//! equations only — are the CLI's), and the checks of its arguments, its
//! refusals worded with them.

use super::{frozen, html_table};
use crate::convert::{array, from_json, json, out1, out2};
use crate::{bad, error};
use beatlab::error::OptionError;
use beatlab::facade::{Integrator, SimulateOptions, SimulationResult, TimeGrid, Window};
use beatlab::Study;
use pyo3::prelude::*;
use std::sync::OnceLock;

/// What `Model.simulate` asks for (checked as `beatlab simulate` checks it).
pub struct SimulationRequest {
    pub x0: Vec<f64>,
    pub v0: Option<Vec<f64>>,
    /// `None`: the model's default ([`Study::default_duration_s`]).
    pub duration_s: Option<f64>,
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

/// A finished simulation, the study that ran it (for the energies at each
/// coordinate, on demand) and the number of coordinates.
pub struct SimulationRun {
    sim: SimulationResult,
    study: Study,
    n: usize,
}

impl SimulationRequest {
    /// The arguments read (their messages name the arguments), then
    /// [`Study::simulate`]; its refusals of combinations worded with the
    /// arguments.
    pub fn run(self, study: &Study) -> PyResult<SimulationRun> {
        let n = study.model().dof();
        // The options are read once the model is analysed: the default
        // duration is the model's (`RecordDefaults`), as in the CLI.
        let sim = study.simulate_reading(
            |defaults| self.options(defaults.duration_s, n, study.model().name()),
            |e| match e {
                beatlab::Error::Options(o) => refused(o),
                e => error(e),
            },
        )?;
        Ok(SimulationRun {
            sim,
            study: study.clone(),
            n,
        })
    }

    /// The options, checked (`default_duration_s`: the model's, for no
    /// `duration`; `n` coordinates of model `name`).
    fn options(self, default_duration_s: f64, n: usize, name: &str) -> PyResult<SimulateOptions> {
        let duration_s = self.duration_s.unwrap_or(default_duration_s);
        TimeGrid::new(duration_s, self.dt_s, n).map_err(error)?;
        let check_len = |v: &Vec<f64>, what: &str| {
            if v.len() == n {
                Ok(())
            } else {
                Err(bad(format!(
                    "{what} has {} components, but model {name} has {n} coordinates",
                    v.len()
                )))
            }
        };
        check_len(&self.x0, "x0")?;
        if let Some(v0) = &self.v0 {
            check_len(v0, "v0")?;
        }
        let method = match self.method.as_deref() {
            None => None,
            Some(name) => Some(
                Integrator::ALL
                    .into_iter()
                    .find(|m| m.name() == name)
                    .ok_or_else(|| {
                        bad(format!(
                            "method = {name:?}: expected \"exact\", \"rk45\", \"verlet\" or \"newmark\""
                        ))
                    })?,
            ),
        };
        let window = match self.window.as_str() {
            "hann" => Window::Hann,
            "rect" | "rectangular" => Window::Rectangular,
            other => {
                return Err(bad(format!(
                    "window = {other:?}: expected \"hann\" or \"rect\""
                )))
            }
        };
        Ok(SimulateOptions {
            v0: self.v0,
            mode: self.mode,
            duration_s,
            dt_s: self.dt_s,
            method,
            rtol: self.rtol,
            atol: self.atol,
            forces: self.forces,
            bases: self.bases,
            nonlinear: self.nonlinear,
            window,
            ..SimulateOptions::new(self.x0)
        })
    }
}

/// A refusal of the facade, worded with the arguments of `Model.simulate`.
fn refused(o: OptionError) -> PyErr {
    match o {
        OptionError::ExactWithLoads => bad(
            "method=\"exact\" is the free response; with forces or bases use \"rk45\" (the default), \"verlet\" or \"newmark\"",
        ),
        OptionError::NonlinearNeedsRk45 { method } => bad(format!(
            "method = {method:?} cannot integrate the nonlinear equations: use \"rk45\""
        )),
        OptionError::TolerancesNeedRk45 { method } => bad(format!(
            "rtol and atol apply only to method=\"rk45\" (got {method:?})"
        )),
        OptionError::LoadsOnNonlinear => bad(
            "forces and bases apply to the linear equations; nonlinear runs are free vibrations",
        ),
        o => error(o.into()),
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
    /// The study that ran it, for a linear run (`coordinate_energy`);
    /// None for a run of the nonlinear equations.
    linear: Option<Study>,
    /// `coordinate_energy` once computed.
    coordinate_energy: OnceLock<Py<PyAny>>,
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
        let SimulationRun { sim, study, n } = run;
        let linear = sim.summary.nonlinear.is_none().then_some(study);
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
            linear,
            coordinate_energy: OnceLock::new(),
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

    /// The energy at each coordinate, E_i = ½ v_i (M v)_i + ½ x_i (K x)_i,
    /// J, (n, N): its rows sum to E (``Study::coordinate_energies_of``, the
    /// numbers of the explorer's energy figure); None for a run of the
    /// nonlinear equations, whose energy is not a quadratic form to split.
    /// Computed on first access (O(n·N) a row for dense M and K), without
    /// the GIL, and kept.
    #[getter]
    fn coordinate_energy(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        if let Some(e) = self.coordinate_energy.get() {
            return Ok(e.clone_ref(py));
        }
        let Some(study) = &self.linear else {
            return Ok(py.None());
        };
        // Copies (`convert::array`): the arrays are read-only, but their
        // owner may make them writeable again while the energies are
        // computed without the GIL.
        let (x, shape) = array(self.x.bind(py), "x")?;
        let (v, _) = array(self.v.bind(py), "v")?;
        let (n, samples) = (shape[0], shape[1]);
        let rows = crate::interrupt::run(py, || study.coordinate_energies_of(&x, &v, samples))?
            .map_err(error)?;
        let e = frozen(out2(py, rows.concat(), n, samples)?)?;
        Ok(self.coordinate_energy.get_or_init(|| e).clone_ref(py))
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
