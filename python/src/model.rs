//! `beatlab.Model`: a model, its constructors and its analyses.
//!
//! A model is immutable from Python: `with_parameters` returns a new one.
//! It pickles as the recipe that made it (`recipe.rs`). Each analysis
//! checks its arguments, releases the GIL and runs the library's command
//! code path — `frf`, `simulate` and `map` the facade's `Study::frf`,
//! `Study::simulate` and `Study::map_plan`, as the CLI does — so its numbers
//! are those of the CLI; those that choose a path or write into NumPy
//! (`modes`, `sweep`, `map`) are in `model/analyses.rs`.

use crate::convert::{mode_number, names, natural, number, out_of_range, quantity, square, vector};
use crate::recipe::Source;
use crate::results::{Frf, Modes, Simulation, Sweep};
use crate::{bad, error};
use beatlab::facade::{Model, ParamRange};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use std::sync::Arc;

mod analyses;
mod sensitivity;

/// A vibration model: coordinates, parameters (SI), elements, matrices or
/// energies — as `beatlab` reads them from a TOML file.
#[pyclass(name = "Model", module = "beatlab", frozen)]
#[derive(Debug, Clone)]
pub struct PyModel {
    pub(crate) model: Arc<Model>,
    source: Arc<Source>,
    overrides: Vec<String>,
}

impl PyModel {
    fn new(model: Model, source: Source) -> Self {
        Self {
            model: Arc::new(model),
            source: Arc::new(source),
            overrides: Vec::new(),
        }
    }

    /// A copy with one more override applied.
    fn overridden(&self, text: String) -> PyResult<Self> {
        let mut model = (*self.model).clone();
        model.apply_override(&text).map_err(error)?;
        let mut overrides = self.overrides.clone();
        overrides.push(text);
        Ok(Self {
            model: Arc::new(model),
            source: self.source.clone(),
            overrides,
        })
    }

    /// The facade's study of this model (shared, not copied).
    pub(crate) fn study(&self) -> beatlab::Study {
        beatlab::Study::from_shared(self.model.clone())
    }

    fn range(&self, name: &str, values: &Bound<'_, PyAny>) -> PyResult<ParamRange> {
        let v = vector(values, &format!("values of {name}"))?;
        ParamRange::from_values(&self.model, name, &v).map_err(error)
    }

    /// A mode number k ≥ 1 (the library checks k ≤ n).
    fn mode(&self, k: &Bound<'_, PyAny>) -> PyResult<usize> {
        let n = self.model.dof();
        natural(k, "mode")?
            .ok_or_else(|| out_of_range("mode", k, format!("the model has modes 1 to {n}")))
    }
}

#[pymethods]
impl PyModel {
    /// A built-in model: "paper" (the study's system), "chain", "pendulums",
    /// "free-pair" (see ``beatlab.PRESETS``).
    #[staticmethod]
    fn preset(name: &str) -> PyResult<Self> {
        let model = beatlab::facade::preset(name).map_err(error)?;
        Ok(Self::new(model, Source::Preset(name.to_string())))
    }

    /// A model file (TOML, the format of ``beatlab modes FILE``); matrix
    /// files it names are read relative to its folder.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<Self> {
        let model = Model::from_path(&path).map_err(error)?;
        let text =
            std::fs::read_to_string(&path).map_err(|e| bad(format!("{}: {e}", path.display())))?;
        let base = path
            .parent()
            .map(|p| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf()));
        let source = Source::Toml {
            text,
            name: model.name().to_string(),
            base: base.map(|b| b.display().to_string()),
        };
        Ok(Self::new(model, source))
    }

    /// A model from TOML text (the model-file format).
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Self> {
        let model = Model::from_toml(text).map_err(error)?;
        let source = Source::Toml {
            text: text.to_string(),
            name: model.name().to_string(),
            base: None,
        };
        Ok(Self::new(model, source))
    }

    /// A model from its matrices: M (kg), K (N/m) and optionally C (N·s/m),
    /// each n × n, symmetric, SI; coordinates default to q1 … qn.
    #[staticmethod]
    #[pyo3(signature = (M, K, C=None, coordinates=None, name="matrices"))]
    #[allow(non_snake_case)]
    fn from_matrices(
        M: &Bound<'_, PyAny>,
        K: &Bound<'_, PyAny>,
        C: Option<&Bound<'_, PyAny>>,
        coordinates: Option<&Bound<'_, PyAny>>,
        name: &str,
    ) -> PyResult<Self> {
        let (m, n) = square(M, "M")?;
        let (k, nk) = square(K, "K")?;
        if nk != n {
            return Err(bad(format!("K is {nk} × {nk}, but M is {n} × {n}")));
        }
        let c = match C {
            Some(c) => {
                let (c, nc) = square(c, "C")?;
                if nc != n {
                    return Err(bad(format!("C is {nc} × {nc}, but M is {n} × {n}")));
                }
                Some(c)
            }
            None => None,
        };
        let coordinates = match coordinates {
            Some(c) => names(c, "coordinates")?,
            None => (1..=n).map(|i| format!("q{i}")).collect(),
        };
        if coordinates.len() != n {
            return Err(bad(format!(
                "coordinates: {} names for {n} coordinates",
                coordinates.len()
            )));
        }
        let source = Source::Matrices {
            n,
            m,
            k,
            c,
            coordinates,
            name: name.to_string(),
        };
        let model = source.build()?;
        Ok(Self::new(model, source))
    }

    /// A new model with parameters changed: numbers are SI, strings may
    /// carry a unit (``m.with_parameters(c1="25 N/cm", c3=6000)``).
    #[pyo3(signature = (**values))]
    fn with_parameters(&self, values: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let mut out = self.clone();
        for (name, value) in values.into_iter().flatten() {
            let name: String = name.extract()?;
            let text = if let Ok(s) = value.extract::<String>() {
                format!("{name}={s}")
            } else {
                let v = quantity(&value, &format!("parameter {name}"), None)?;
                format!("{name}={v:?}")
            };
            out = out.overridden(text)?;
        }
        Ok(out)
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.model.name().to_string()
    }

    /// Its one-line description.
    #[getter]
    fn description(&self) -> String {
        self.model.description().to_string()
    }

    /// Coordinate names, in order.
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.model.coordinates().to_vec()
    }

    /// Number of degrees of freedom n.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// Parameters: name → value in SI units (a new dict each time).
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for p in self.model.parameters() {
            d.set_item(&p.name, p.value_si)?;
        }
        Ok(d)
    }

    /// Whether the model has damping (dampers, Rayleigh, modal or C).
    #[getter]
    fn is_damped(&self) -> bool {
        self.model.is_damped()
    }

    /// Names of the base-motion inputs.
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.model.inputs().to_vec()
    }

    /// Natural frequencies, mode shapes and beat period (``beatlab modes``).
    /// ``count``: the lowest modes only (required on the sparse path);
    /// ``shapes=False`` drops the shapes; ``sparse``: None chooses the
    /// sparse path past 5000 coordinates; ``above_hz``: sparse path, modes
    /// above this frequency.
    #[pyo3(signature = (count=None, shapes=true, sparse=None, above_hz=None))]
    fn modes(
        &self,
        py: Python<'_>,
        count: Option<&Bound<'_, PyAny>>,
        shapes: bool,
        sparse: Option<bool>,
        above_hz: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Modes> {
        let n = self.model.dof();
        let count = count.map(|c| mode_number(c, "count", n)).transpose()?;
        let above_hz = above_hz.map(|f| number(f, "above_hz")).transpose()?;
        self.run_modes(py, count, shapes, sparse, above_hz)
    }

    /// Exact sensitivities (``beatlab modes --sensitivity``) to
    /// ``parameters`` (a name or a list; None: every parameter): a dict of
    /// NumPy arrays, P × N derivatives per SI unit (``model/sensitivity.rs``).
    #[pyo3(signature = (parameters=None, count=None, sparse=None))]
    fn sensitivities<'py>(
        &self,
        py: Python<'py>,
        parameters: Option<&Bound<'_, PyAny>>,
        count: Option<&Bound<'_, PyAny>>,
        sparse: Option<bool>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let n = self.model.dof();
        let count = count.map(|c| mode_number(c, "count", n)).transpose()?;
        let parameters = parameters
            .map(|p| names(p, "parameters"))
            .transpose()?
            .unwrap_or_default();
        self.run_sensitivities(py, parameters, count, Self::solver(sparse))
    }

    /// The free (or forced) response (``beatlab simulate``): ``x0`` (m or
    /// rad, one per coordinate; default 0.01 on the first coordinate and 0
    /// elsewhere, the CLI's: ``default_x0``), ``v0`` (default 0), ``duration`` and
    /// ``dt`` (s, or strings with units); ``method``: "exact" (default for
    /// free linear motion), "rk45" (default with loads or ``nonlinear``),
    /// "verlet", "newmark"; ``forces``/``bases``: the CLI's ``--force`` and
    /// ``--base`` texts; ``mode``: start in pure mode k (1-based).
    #[pyo3(signature = (x0=None, v0=None, duration=None, dt=None, method=None, nonlinear=false,
        forces=None, bases=None, window="hann", mode=None, rtol=None, atol=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate(
        &self,
        py: Python<'_>,
        x0: Option<&Bound<'_, PyAny>>,
        v0: Option<&Bound<'_, PyAny>>,
        duration: Option<&Bound<'_, PyAny>>,
        dt: Option<&Bound<'_, PyAny>>,
        method: Option<&str>,
        nonlinear: bool,
        forces: Option<&Bound<'_, PyAny>>,
        bases: Option<&Bound<'_, PyAny>>,
        window: &str,
        mode: Option<&Bound<'_, PyAny>>,
        rtol: Option<&Bound<'_, PyAny>>,
        atol: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Simulation> {
        use beatlab::facade::Dimension;
        let time = |x: Option<&Bound<'_, PyAny>>, field: &str, default: f64| match x {
            Some(x) => quantity(x, field, Some(Dimension::TIME)),
            None => Ok(default),
        };
        let request = crate::results::SimulationRequest {
            x0: match x0 {
                Some(x0) => vector(x0, "x0")?,
                None => beatlab::facade::default_x0(self.model.dof()),
            },
            v0: v0.map(|v| vector(v, "v0")).transpose()?,
            duration_s: duration
                .map(|d| quantity(d, "duration", Some(Dimension::TIME)))
                .transpose()?,
            dt_s: time(dt, "dt", beatlab::facade::DEFAULT_DT_S)?,
            method: method.map(str::to_string),
            nonlinear,
            forces: forces
                .map(|f| names(f, "forces"))
                .transpose()?
                .unwrap_or_default(),
            bases: bases
                .map(|b| names(b, "bases"))
                .transpose()?
                .unwrap_or_default(),
            window: window.to_string(),
            mode: mode.map(|k| self.mode(k)).transpose()?,
            rtol: rtol.map(|r| number(r, "rtol")).transpose()?,
            atol: atol.map(|a| number(a, "atol")).transpose()?,
        };
        let study = self.study();
        let run = crate::interrupt::run(py, move || request.run(&study))??;
        Simulation::new(py, run)
    }

    /// The modal result at each value of parameter ``name`` (``beatlab
    /// sweep``): ``values`` SI, strictly monotone. ``count`` and ``sparse``
    /// as in ``modes`` (the sparse path keeps the ``count`` lowest modes).
    #[pyo3(signature = (name, values, count=None, sparse=None))]
    fn sweep(
        &self,
        py: Python<'_>,
        name: &str,
        values: &Bound<'_, PyAny>,
        count: Option<&Bound<'_, PyAny>>,
        sparse: Option<bool>,
    ) -> PyResult<Sweep> {
        let n = self.model.dof();
        let count = count.map(|c| mode_number(c, "count", n)).transpose()?;
        self.run_sweep(py, name, values, count, sparse)
    }

    /// A quantity over two parameters (``beatlab map``), as an array of
    /// shape (len(ys), len(xs)): row i is y = ys[i]. ``quantity``:
    /// "beat-period" (s, inf where ω1 = ω2), "omega1", "omega2",
    /// "separation" (rad/s), "frequency1", "frequency2", "beat-frequency"
    /// (Hz), "zeta1", "zeta2", "damped-beat-period".
    /// ``rows=(start, stop)`` computes only those rows of the same map
    /// (bit-identical to the same rows of the whole map: for row blocks on
    /// a cluster). ``units`` ("hz", "rad/s", "rpm", "cpm"; ``beatlab map
    /// --units``) gives a frequency quantity in that unit.
    #[pyo3(signature = (x, xs, y, ys, quantity="beat-period", rows=None, units=None))]
    #[allow(clippy::too_many_arguments)] // the Python signature
    fn map<'py>(
        &self,
        py: Python<'py>,
        x: &str,
        xs: &Bound<'py, PyAny>,
        y: &str,
        ys: &Bound<'py, PyAny>,
        quantity: &str,
        rows: Option<&Bound<'py, PyAny>>,
        units: Option<&str>,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.run_map(py, x, xs, y, ys, quantity, rows, units)
    }

    /// Tolerances propagated (``beatlab tune --tolerance``): ``tolerances``
    /// a dict {name: "5%" | "±100 N/m" | 0.05}; ``distribution`` "normal"
    /// (σ = the tolerance, truncated at ±3σ) or "uniform" (± the tolerance);
    /// ``limits`` e.g. ["T_b=5%"]. Returns the JSON of the CLI as a dict;
    /// ``keep_samples`` adds the samples as arrays; ``sampled`` (from
    /// ``tolerance_samples`` over 0..samples) replaces the sampling.
    #[pyo3(signature = (tolerances, distribution="normal", samples=100_000, seed=0, limits=Vec::new(), keep_samples=false, sampled=None))]
    #[allow(clippy::too_many_arguments)] // the Python signature
    fn tolerances<'py>(
        &self,
        py: Python<'py>,
        tolerances: &Bound<'py, PyAny>,
        distribution: &str,
        samples: u64,
        seed: u64,
        limits: Vec<String>,
        keep_samples: bool,
        sampled: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = crate::tolerance::options(tolerances, distribution, samples, seed, limits)?;
        crate::tolerance::tolerances(py, self, o, keep_samples, sampled)
    }

    /// The quantities (f_i in Hz, then T_b in s) of samples ``start:stop``
    /// of the run ``tolerances`` describes, shape (stop − start, q): bit for
    /// bit rows ``start:stop`` of the whole run (``beatlab.distributed``).
    #[pyo3(signature = (tolerances, start, stop, distribution="normal", seed=0))]
    fn tolerance_samples<'py>(
        &self,
        py: Python<'py>,
        tolerances: &Bound<'py, PyAny>,
        start: u64,
        stop: u64,
        distribution: &str,
        seed: u64,
    ) -> PyResult<Bound<'py, PyAny>> {
        let o = crate::tolerance::options(tolerances, distribution, 1, seed, Vec::new())?;
        crate::tolerance::samples(py, self, o, start, stop)
    }

    /// Frequency response functions (``beatlab frf``) from ``input`` (a
    /// coordinate: force; or a base input: motion) to each of ``outputs``
    /// at ``freq_hz`` (Hz, ≥ 0); ``kind``: "receptance", "mobility",
    /// "accelerance".
    #[pyo3(signature = (input, outputs, freq_hz, kind="receptance"))]
    fn frf(
        &self,
        py: Python<'_>,
        input: &str,
        outputs: &Bound<'_, PyAny>,
        freq_hz: &Bound<'_, PyAny>,
        kind: &str,
    ) -> PyResult<Frf> {
        let freqs = vector(freq_hz, "freq_hz")?;
        let request = crate::results::FrfRequest {
            input: input.to_string(),
            outputs: names(outputs, "outputs")?,
            freqs_hz: freqs,
            kind: kind.to_string(),
        };
        let study = self.study();
        let run = crate::interrupt::run(py, move || request.run(&study))??;
        Frf::new(py, run)
    }

    /// The parameters ``vary`` (``["c3=100:20000", ...]``, ``beatlab tune
    /// --vary``) solved for ``targets`` (``["beat-period=0.4s", ...]``,
    /// ``"frf-peak[x1->x2]<=2e-4 m/N"``, ``"transfer=0.95"``, ``--target``): a dict (the ``--json`` keys) with NumPy arrays for
    /// the frequencies and the solution curve; ``status`` is ``"met"`` or
    /// ``"unmet"`` (then ``answer`` is the closest achievable point).
    /// ``ends`` (the joined ``tune_ends`` of every start) replaces the
    /// starts' solves (``beatlab.distributed.tune``).
    #[pyo3(signature = (vary, targets, starts=None, seed=None, ends=None))]
    fn tune<'py>(
        &self,
        py: Python<'py>,
        vary: Vec<String>,
        targets: Vec<String>,
        starts: Option<usize>,
        seed: Option<u64>,
        ends: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        match ends {
            None => crate::tune::tune(py, self.study(), vary, targets, starts, seed),
            Some(e) => {
                let options = crate::tune::options(vary, targets, starts, seed);
                crate::tune_ends::merge(py, self.study(), options, e)
            }
        }
    }

    /// The Levenberg–Marquardt ends of starts ``start:stop`` of the
    /// multistart ``tune`` runs with the same arguments: a dict of lists
    /// (``beatlab.distributed.tune``).
    #[pyo3(signature = (vary, targets, start, stop, starts=None, seed=None))]
    #[allow(clippy::too_many_arguments)] // the Python signature
    fn tune_ends<'py>(
        &self,
        py: Python<'py>,
        vary: Vec<String>,
        targets: Vec<String>,
        start: usize,
        stop: usize,
        starts: Option<usize>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let options = crate::tune::options(vary, targets, starts, seed);
        crate::tune_ends::ends(py, self.study(), options, start..stop)
    }

    /// ``beatlab tune --absorber``: the spring and damper of each absorber
    /// coordinate (or the parameters of ``vary``, {name: (lo, hi)} in SI)
    /// tuned to the H∞ (``criterion="hinf"``) or H2 (``"h2"``) optimum from
    /// ``input`` to ``output``; a dict (the CLI's JSON) with ``frf_before``
    /// and ``frf_after`` ({"freq_hz", "H"} NumPy arrays).
    #[pyo3(signature = (absorber, input, output, criterion="hinf", vary=None))]
    fn tune_absorber<'py>(
        &self,
        py: Python<'py>,
        absorber: &Bound<'py, PyAny>,
        input: &str,
        output: &str,
        criterion: &str,
        vary: Option<&Bound<'py, pyo3::types::PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::absorber::method(py, self.study(), absorber, input, output, criterion, vary)
    }

    fn __repr__(&self) -> String {
        let m = &self.model;
        let coords = m.coordinates();
        let shown = if coords.len() <= 6 {
            coords.join(", ")
        } else {
            format!(
                "{}, …, {}",
                coords[..3].join(", "),
                coords[coords.len() - 1]
            )
        };
        let params: Vec<String> = m
            .parameters()
            .iter()
            .take(8)
            .map(|p| format!("{}={}", p.name, p.value_si))
            .collect();
        let more = if m.parameters().len() > 8 {
            ", …"
        } else {
            ""
        };
        format!(
            "<beatlab.Model {:?}: {} coordinates ({shown}); parameters {{{}{more}}}>",
            m.name(),
            coords.len(),
            params.join(", ")
        )
    }

    /// Pickling: the recipe (see `recipe.rs`).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let state = self.source.to_state(py, &self.overrides)?;
        let restore = py.get_type::<Self>().getattr("_restore")?;
        PyTuple::new(py, [restore, PyTuple::new(py, [state])?.into_any()])
    }

    /// Rebuilds a pickled model (see ``__reduce__``).
    #[staticmethod]
    fn _restore(state: &Bound<'_, PyDict>) -> PyResult<Self> {
        let (source, overrides) = Source::from_state(state)?;
        let mut out = Self::new(source.build()?, source);
        for o in overrides {
            out = out.overridden(o)?;
        }
        Ok(out)
    }
}
