//! [`Study::simulate`]: the time response — free (exact modal
//! superposition or integrated), damped, forced by forces on coordinates,
//! base-excited, or of the full nonlinear equations — with energies,
//! spectra, matched peaks, the Nyquist check and, for damped or forced runs,
//! the power balance E(t) − E(0) = W_in − ∫q̇ᵀCq̇ dt ([`crate::simulation`]).
//!
//! The rules of composition live here once:
//! - the method defaults to `exact` for a free linear run and to `rk45`
//!   with loads or the nonlinear equations ([`SimulateOptions::chosen_method`]);
//! - forces and base motions apply to the linear equations of motion: a
//!   nonlinear run is a free vibration ([`OptionError::LoadsOnNonlinear`]);
//! - the linear run is damped (with the loads) when the model is damped or
//!   loaded, else the undamped modal run.
//!
//! Units: x₀ m (or rad), v₀ m/s (or rad/s), duration and Δt s, forces N
//! (N·m), base motions m (rad), energies J.
//!
//! With [`SimulateOptions::sensors`], the run also gives a measurement-like
//! record ([`crate::simulation::measurement`]: sensor channels of
//! displacement, velocity or acceleration, white Gaussian noise at an SNR
//! defined on each channel's RMS, a seed), readable back by
//! [`crate::facade::Measurement::load`] once written.
//!
//! # Errors
//! The model's assembly and modal errors as they are; a bad duration or
//! Δt, mode, tolerance, load text or initial condition as
//! [`OptionError::Invalid`] (`option` = `grid`, `mode`, `tolerances`,
//! `loads`, `run`, `sensors`: the cause names the field and value; the
//! sensors are checked before the run); the damping's
//! errors as they are; the refused combinations as the other
//! [`OptionError`] variants, checked in this order: exact with loads,
//! nonlinear without rk45, tolerances, max_steps = 0, rk45-only options with
//! another method, loads with the nonlinear equations.

use super::Study;
use crate::damping::Damping;
use crate::error::{OptionError, Result};
use crate::integrate::{Method, Rk45Options, StepControl};
use crate::loads::Loads;
use crate::modal::ModalAnalysis;
use crate::simulation::{pure_mode_start, Simulation, SimulationSpec};

pub use crate::integrate::{Progress, DEFAULT_MAX_STEPS};
pub use crate::response::TimeGrid;
pub use crate::simulation::measurement::{
    channel_name, derivative_names, ChannelNoise, SensorKind, SensorOptions, SensorRecord,
};
pub use crate::simulation::{Simulation as SimulationResult, SimulationSummary};
pub use crate::spectrum::nyquist::NyquistCheck;
pub use crate::spectrum::Window;

/// A time-integration method, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Exact modal superposition (free linear runs only).
    Exact,
    /// Dormand–Prince 5(4) with adaptive steps.
    Rk45,
    /// Velocity Verlet with the step Δt of the grid.
    Verlet,
    /// Newmark average acceleration with the step Δt of the grid.
    Newmark,
}

impl Integrator {
    /// Every method, in the order of the documentation.
    pub const ALL: [Integrator; 4] = [Self::Exact, Self::Rk45, Self::Verlet, Self::Newmark];

    /// The method's name (`exact`, `rk45`, `verlet`, `newmark`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Rk45 => "rk45",
            Self::Verlet => "verlet",
            Self::Newmark => "newmark",
        }
    }
}

pub use super::record_length::{DEFAULT_DT_S, DEFAULT_DURATION_S};

/// The amplitude of the default start, m (or rad): [`default_x0`].
pub const DEFAULT_X0_AMPLITUDE: f64 = 0.01;

/// The default initial displacement of a model with `n` coordinates, the
/// one every front end uses when none is given: the first coordinate
/// displaced by [`DEFAULT_X0_AMPLITUDE`] (0.01 m, or 0.01 rad for an
/// angle), the others at zero — (0.01, 0) for the paper's model, (0.01) for
/// one coordinate. Empty for `n` = 0.
pub fn default_x0(n: usize) -> Vec<f64> {
    let mut x0 = vec![0.0; n];
    if let Some(first) = x0.first_mut() {
        *first = DEFAULT_X0_AMPLITUDE;
    }
    x0
}

/// What [`Study::simulate_reading`] tells its reader of the options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordDefaults {
    /// The number of coordinates n.
    pub dof: usize,
    /// The model's default duration, s ([`super::default_duration_s`]).
    pub duration_s: f64,
}

/// What [`Study::simulate`] runs. Every field but `x0` has a default
/// ([`SimulateOptions::new`]; a front end without an x₀ takes
/// [`default_x0`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SimulateOptions {
    /// Initial displacement x₀, one per coordinate, m or rad. No default.
    pub x0: Vec<f64>,
    /// Initial velocity v₀, m/s or rad/s; default `None`: zero.
    pub v0: Option<Vec<f64>>,
    /// Start in mode k alone (1-based; x₀ along its shape with the largest
    /// |x₀ᵢ| as amplitude, v₀ = 0: [`pure_mode_start`]); default `None`.
    pub mode: Option<usize>,
    /// Duration T, s; default [`DEFAULT_DURATION_S`] (10). The front ends
    /// take the model's instead when none is given
    /// ([`Study::default_duration_s`], [`RecordDefaults::duration_s`]).
    pub duration_s: f64,
    /// Sample step Δt, s; default [`DEFAULT_DT_S`] (1e-3).
    pub dt_s: f64,
    /// The method; default `None`: [`SimulateOptions::chosen_method`].
    pub method: Option<Integrator>,
    /// rk45's relative tolerance; default `None`: 1e-10.
    pub rtol: Option<f64>,
    /// rk45's absolute tolerance (units of x and v); default `None`: 1e-13.
    pub atol: Option<f64>,
    /// rk45's step budget; default `None`: [`DEFAULT_MAX_STEPS`].
    pub max_steps: Option<usize>,
    /// Forces `COORD=EXPR` (N or N·m, expressions of t and the
    /// parameters); default none.
    pub forces: Vec<String>,
    /// Base motions `INPUT=EXPR` (m or rad); default none.
    pub bases: Vec<String>,
    /// Integrate the full nonlinear equations of an energies model about
    /// its equilibrium; default `false`.
    pub nonlinear: bool,
    /// The spectra's window; default [`Window::Hann`].
    pub window: Window,
    /// Where rk45 reports the fraction of the duration done; default none.
    pub progress: Option<Progress>,
    /// A measurement-like record to make of the run (sensor channels, noise
    /// at an SNR, seed: [`SensorOptions`], whose fields have defaults);
    /// default `None`: none ([`SimulationResult::measurement`] is `None`).
    pub sensors: Option<SensorOptions>,
}

impl SimulateOptions {
    /// The defaults, starting from `x0`.
    pub fn new(x0: Vec<f64>) -> Self {
        Self {
            x0,
            v0: None,
            mode: None,
            duration_s: DEFAULT_DURATION_S,
            dt_s: DEFAULT_DT_S,
            method: None,
            rtol: None,
            atol: None,
            max_steps: None,
            forces: Vec::new(),
            bases: Vec::new(),
            nonlinear: false,
            window: Window::Hann,
            progress: None,
            sensors: None,
        }
    }

    /// Whether forces or base motions are given.
    pub fn loaded(&self) -> bool {
        !self.forces.is_empty() || !self.bases.is_empty()
    }

    /// The method that runs: `method` if given, else rk45 for the
    /// nonlinear equations or with loads, else exact.
    pub fn chosen_method(&self) -> Integrator {
        self.method.unwrap_or(if self.nonlinear || self.loaded() {
            Integrator::Rk45
        } else {
            Integrator::Exact
        })
    }

    /// The integration method with its options, checked (module docs).
    fn method_spec(&self) -> Result<Method> {
        let chosen = self.chosen_method();
        let rk45 = chosen == Integrator::Rk45;
        if self.loaded() && chosen == Integrator::Exact {
            return Err(OptionError::ExactWithLoads.into());
        }
        if self.nonlinear && !rk45 {
            return Err(OptionError::NonlinearNeedsRk45 {
                method: chosen.name(),
            }
            .into());
        }
        let method = match chosen {
            Integrator::Exact => Method::Exact,
            Integrator::Verlet => Method::Verlet,
            Integrator::Newmark => Method::Newmark,
            Integrator::Rk45 => {
                let defaults = Rk45Options::default();
                let StepControl::Adaptive { rtol, atol } = defaults.control else {
                    unreachable!("the default is adaptive")
                };
                let control =
                    StepControl::adaptive(self.rtol.unwrap_or(rtol), self.atol.unwrap_or(atol))
                        .map_err(OptionError::invalid("tolerances"))?;
                let max_steps = match self.max_steps {
                    Some(0) => return Err(OptionError::ZeroMaxSteps.into()),
                    Some(n) => n,
                    None => DEFAULT_MAX_STEPS,
                };
                Method::Rk45(Rk45Options {
                    control,
                    max_steps,
                    progress: self.progress,
                })
            }
        };
        if !rk45 && (self.rtol.is_some() || self.atol.is_some()) {
            return Err(OptionError::TolerancesNeedRk45 {
                method: chosen.name(),
            }
            .into());
        }
        if !rk45 && self.max_steps.is_some() {
            return Err(OptionError::MaxStepsNeedRk45 {
                method: chosen.name(),
            }
            .into());
        }
        Ok(method)
    }
}

impl Study {
    /// The energy at each coordinate of a linear run `sim` of this study's
    /// model, E_i(t) = ½ v_i (M v)_i + ½ x_i (K x)_i in J, one history per
    /// coordinate ([`Study::coordinate_energies_of`] of its x and v);
    /// `None` for a run of the nonlinear equations, whose energy is not a
    /// quadratic form to split.
    ///
    /// # Errors
    /// As [`Study::coordinate_energies_of`].
    pub fn coordinate_energies(&self, sim: &SimulationResult) -> Result<Option<Vec<Vec<f64>>>> {
        if sim.summary.nonlinear.is_some() {
            return Ok(None);
        }
        let (x, v, _) = sim.trajectory.histories();
        self.coordinate_energies_of(x, v, sim.trajectory.grid.samples)
            .map(Some)
    }

    /// The energy at each coordinate, E_i(t) = ½ v_i (M v)_i + ½ x_i (K x)_i
    /// in J ([`crate::response::coordinate_energies_of`]: Σ_i E_i = T + U),
    /// of the coordinate-major histories `x` and `v` of a linear run of this
    /// study's model (coordinate j of sample k at `j·samples + k`, as
    /// `Simulation.x` and `.v` in Python): one history per coordinate. Rows
    /// are O(N) for a chain and O(n·N) for a dense model, in parallel for
    /// larger models (the function's doc).
    ///
    /// # Errors
    /// The model's assembly errors; [`OptionError::Invalid`] (`run`) if
    /// `x` or `v` is not the model's n coordinates × `samples` long;
    /// [`crate::Error::Interrupted`].
    pub fn coordinate_energies_of(
        &self,
        x: &[f64],
        v: &[f64],
        samples: usize,
    ) -> Result<Vec<Vec<f64>>> {
        let system = self.model().assemble()?;
        let n = system.dof();
        if x.len() != n * samples || v.len() != n * samples {
            return Err(OptionError::invalid("run")(
                crate::error::ModelError::OutOfRange {
                    field: "run".into(),
                    value: format!(
                        "{} displacement and {} velocity values for {samples} samples",
                        x.len(),
                        v.len()
                    ),
                    allowed: format!(
                        "a run of model {} ({n} coordinates × {samples} samples)",
                        self.model().name()
                    ),
                }
                .into(),
            ));
        }
        crate::response::coordinate_energies_of(
            x,
            v,
            samples,
            &system.mass_matrix,
            &system.stiffness_matrix,
        )
    }

    /// The run `options` asks for (module docs).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn simulate(&self, options: &SimulateOptions) -> Result<SimulationResult> {
        self.simulate_reading(|_| Ok(options.clone()), |e| e)
    }

    /// [`Study::simulate`] with the options read by `read(defaults)` once
    /// the model is assembled and analysed (so that the model's errors come
    /// before those of the options, and the defaults can depend on its
    /// modes); `read`'s error is returned as it is, every other error
    /// through `map_err`.
    ///
    /// # Errors
    /// As [`Study::simulate`], and `read`'s.
    pub fn simulate_reading<E>(
        &self,
        read: impl FnOnce(RecordDefaults) -> std::result::Result<SimulateOptions, E>,
        map_err: impl Fn(crate::Error) -> E,
    ) -> std::result::Result<SimulationResult, E> {
        let model = self.model();
        let system = model.assemble().map_err(&map_err)?;
        let modal = ModalAnalysis::new(&system).map_err(&map_err)?;
        let options = read(RecordDefaults {
            dof: system.dof(),
            duration_s: super::record_length::default_duration_of(&modal),
        })?;
        self.run_simulation(&system, &modal, &options)
            .map_err(map_err)
    }

    /// The run of `options` on the assembled, analysed model.
    fn run_simulation(
        &self,
        system: &crate::model::System,
        modal: &ModalAnalysis,
        options: &SimulateOptions,
    ) -> Result<SimulationResult> {
        let mut sim = self.run_unmeasured(system, modal, options)?;
        if let Some(sensors) = &options.sensors {
            let measured = sensors
                .measure(&sim.trajectory, &system.coordinates)
                .map_err(OptionError::invalid("sensors"))?;
            sim.measurement = Some(measured);
        }
        Ok(sim)
    }

    /// The run of `options` without its measurement.
    fn run_unmeasured(
        &self,
        system: &crate::model::System,
        modal: &ModalAnalysis,
        options: &SimulateOptions,
    ) -> Result<SimulationResult> {
        let model = self.model();
        let n = system.dof();
        let grid = TimeGrid::new(options.duration_s, options.dt_s, n)
            .map_err(OptionError::invalid("grid"))?;
        let mut x0 = options.x0.clone();
        let mut v0 = options.v0.clone().unwrap_or_else(|| vec![0.0; n]);
        if let Some(k) = options.mode {
            (x0, v0) = pure_mode_start(modal, k, &x0).map_err(OptionError::invalid("mode"))?;
        }
        let method = options.method_spec()?;
        if let Some(sensors) = &options.sensors {
            sensors
                .check(&system.coordinates)
                .map_err(OptionError::invalid("sensors"))?;
        }
        let loaded = options.loaded();
        if options.nonlinear && loaded {
            return Err(OptionError::LoadsOnNonlinear.into());
        }
        let spec = SimulationSpec {
            x0,
            v0,
            grid,
            method,
            window: options.window,
        };
        let run = OptionError::invalid("run");
        if options.nonlinear {
            return Simulation::run_nonlinear(model, system, modal, &spec).map_err(run);
        }
        if model.is_damped() || loaded {
            let damping = Damping::new(model, system, modal)?;
            let loads = Loads::new(model, &damping, &options.forces, &options.bases)
                .map_err(OptionError::invalid("loads"))?;
            Simulation::run_damped(model.name(), system, modal, &damping, &loads, &spec)
                .map_err(run)
        } else {
            Simulation::run(model.name(), system, modal, &spec).map_err(run)
        }
    }
}
