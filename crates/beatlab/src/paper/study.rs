//! The whole study of the paper on its system, in one call.
//!
//! Defaults (every one is a field of [`PaperOptions`]):
//! - free response from x₀ = (0.01, 0) m, v₀ = 0, 10 s at Δt = 1 ms (exact),
//!   repeated with velocity Verlet, Newmark and RK45 (rtol 1e-10), and from
//!   each pure mode shape (for the phase of acceleration against velocity);
//! - sweeps (241 points, log-spaced): c3 ∈ [10², 10⁶] N/m, m1, m2, m3 ∈
//!   [0.1, 100] kg, and R ∈ [0.01, 10] m;
//! - the map T_b(c1, c2) on 400 × 400 log-spaced points, c1, c2 ∈ [10², 10⁴] N/m,
//!   with its coalescence points located by solving.

use super::claims::{evaluate, Claim};
use super::numbers::{paper_numbers, PaperNumber};
use crate::error::Result;
use crate::integrate::{Method, Rk45Options};
use crate::modal::ModalAnalysis;
use crate::model::{Model, System};
use crate::report::ModesReport;
use crate::response::TimeGrid;
use crate::simulation::{pure_mode_start, Simulation, SimulationSpec, SimulationSummary};
use crate::spectrum::Window;
use crate::study::{BeatMap, MapSummary, ParamRange, Quantity, Spacing, Sweep};
use rayon::prelude::*;
use serde::Serialize;

/// Settings of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperOptions {
    /// Initial displacement, m (default (0.01, 0)).
    pub x0: Vec<f64>,
    /// Duration of the free response, s (default 10).
    pub duration_s: f64,
    /// Time step, s (default 1e-3).
    pub dt_s: f64,
    /// Points of each sweep (default 241).
    pub sweep_points: usize,
    /// Points per axis of the map (default 400).
    pub map_points: usize,
    /// Map axes range, N/m (default (100, 10 000)), log-spaced.
    pub map_range_n_m: (f64, f64),
}

impl Default for PaperOptions {
    fn default() -> Self {
        Self {
            x0: vec![0.01, 0.0],
            duration_s: 10.0,
            dt_s: 1e-3,
            sweep_points: 241,
            map_points: 400,
            map_range_n_m: (100.0, 10_000.0),
        }
    }
}

/// A computed map with its values (row-major, ny × nx, row i = y[i]).
#[derive(Debug, Clone)]
pub struct MapData {
    /// The summary (axes, extremes, coalescence points).
    pub summary: MapSummary,
    /// The values (T_b in s; +inf where ω₁ = ω₂).
    pub values: Vec<f64>,
}

impl MapData {
    /// Runs `map` and keeps all its values.
    ///
    /// # Errors
    /// Any error of [`BeatMap::run`].
    pub fn compute(map: &BeatMap<'_>) -> Result<Self> {
        let [ny, nx] = map.shape();
        let mut values = Vec::with_capacity(ny * nx);
        let summary = map.run(|chunk| {
            values.extend_from_slice(chunk.values);
            Ok::<(), crate::Error>(())
        })?;
        Ok(Self { summary, values })
    }
}

/// Everything the study computed.
#[derive(Debug, Clone)]
pub struct PaperStudy {
    /// The model (the paper's system).
    pub model: Model,
    /// Its assembled matrices.
    pub system: System,
    /// Modal analysis report.
    pub modes: ModesReport,
    /// The exact free response from the default x₀.
    pub simulation: Simulation,
    /// Verlet, Newmark, RK45 on the same grid.
    pub integrators: Vec<SimulationSummary>,
    /// Exact responses starting from each mode shape.
    pub pure_modes: Vec<SimulationSummary>,
    /// ω and shapes vs c3.
    pub stiffness_sweep: Sweep,
    /// ω vs m1, m2, m3.
    pub mass_sweeps: Vec<Sweep>,
    /// ω vs R.
    pub radius_sweep: Sweep,
    /// T_b(c1, c2).
    pub map: MapData,
    /// The paper's printed numbers against beatlab's.
    pub paper_numbers: Vec<PaperNumber>,
    /// The paper's claims with verdicts.
    pub claims: Vec<Claim>,
}

/// `results.json`.
#[derive(Debug, Clone, Serialize)]
pub struct PaperResults<'a> {
    /// Model name.
    pub model: &'a str,
    /// Printed numbers with match verdicts.
    pub paper_numbers: &'a [PaperNumber],
    /// Claims with verdicts.
    pub claims: &'a [Claim],
    /// As `beatlab modes --json`.
    pub modes: &'a ModesReport,
    /// As `beatlab simulate --json` (exact, default x₀).
    pub simulation: &'a SimulationSummary,
    /// The same run with verlet, newmark and rk45.
    pub integrators: &'a [SimulationSummary],
    /// Runs from each mode shape.
    pub pure_modes: &'a [SimulationSummary],
    /// Sweeps: c3, m1, m2, m3, R (as `beatlab sweep --json`).
    pub sweeps: Vec<&'a Sweep>,
    /// As `beatlab map --json` for the T_b(c1, c2) map.
    pub map: &'a MapSummary,
}

impl PaperStudy {
    /// Runs the study on the paper's preset with `opts`.
    ///
    /// # Errors
    /// Any error of the underlying computations (none for the defaults).
    pub fn run(opts: &PaperOptions) -> Result<Self> {
        let model = Model::load("paper")?;
        let system = model.assemble()?;
        let modal = ModalAnalysis::new(&system)?;
        let n = system.dof();
        let grid = TimeGrid::new(opts.duration_s, opts.dt_s, n)?;
        let spec = |method, x0: Vec<f64>| SimulationSpec {
            x0,
            v0: vec![0.0; n],
            grid,
            method,
            window: Window::Hann,
        };
        // The runs are independent: in parallel (each is also parallel inside).
        let (simulation, integrators) = rayon::join(
            || {
                Simulation::run(
                    model.name(),
                    &system,
                    &modal,
                    &spec(Method::Exact, opts.x0.clone()),
                )
            },
            || {
                [
                    Method::Verlet,
                    Method::Newmark,
                    Method::Rk45(Rk45Options::default()),
                ]
                .into_par_iter()
                .map(|m| {
                    Simulation::run(model.name(), &system, &modal, &spec(m, opts.x0.clone()))
                        .map(|s| s.summary)
                })
                .collect::<Result<Vec<_>>>()
            },
        );
        let (simulation, integrators) = (simulation?, integrators?);
        let pure_modes = (1..=modal.modes.len())
            .into_par_iter()
            .map(|k| {
                let (x0, _) = pure_mode_start(&modal, k, &opts.x0)?;
                Simulation::run(model.name(), &system, &modal, &spec(Method::Exact, x0))
                    .map(|s| s.summary)
            })
            .collect::<Result<Vec<_>>>()?;
        let sweep = |name: &str, lo: f64, hi: f64, unit: &str| -> Result<Sweep> {
            let index = model.parameter_index(name)?;
            let range = ParamRange::new(
                "paper",
                name,
                index,
                unit.to_string(),
                Spacing::Log,
                lo,
                hi,
                opts.sweep_points,
            )?;
            Sweep::run(&model, &range)
        };
        let mut sweeps = [
            ("c3", 1e2, 1e6, "N/m"),
            ("m1", 0.1, 100.0, "kg"),
            ("m2", 0.1, 100.0, "kg"),
            ("m3", 0.1, 100.0, "kg"),
            ("R", 0.01, 10.0, "m"),
        ]
        .into_par_iter()
        .map(|(p, lo, hi, unit)| sweep(p, lo, hi, unit))
        .collect::<Result<Vec<_>>>()?
        .into_iter();
        let stiffness_sweep = sweeps.next().expect("five sweeps");
        let mass_sweeps: Vec<Sweep> = sweeps.by_ref().take(3).collect();
        let radius_sweep = sweeps.next().expect("five sweeps");
        let axis = |name: &str| -> Result<ParamRange> {
            let index = model.parameter_index(name)?;
            let (lo, hi) = opts.map_range_n_m;
            ParamRange::new(
                "paper",
                name,
                index,
                "N/m".into(),
                Spacing::Log,
                lo,
                hi,
                opts.map_points,
            )
        };
        let beat_map = BeatMap::new(&model, axis("c1")?, axis("c2")?, Quantity::BeatPeriod)?;
        let map = MapData::compute(&beat_map)?;
        let modes = ModesReport::from_parts(&model, system.clone(), modal);
        let paper_numbers = paper_numbers(&modes);
        let mut study = Self {
            model,
            system,
            modes,
            simulation,
            integrators,
            pure_modes,
            stiffness_sweep,
            mass_sweeps,
            radius_sweep,
            map,
            paper_numbers,
            claims: Vec::new(),
        };
        study.claims = evaluate(&study)?;
        Ok(study)
    }

    /// The document written to `results.json`.
    pub fn results(&self) -> PaperResults<'_> {
        let mut sweeps = vec![&self.stiffness_sweep];
        sweeps.extend(self.mass_sweeps.iter());
        sweeps.push(&self.radius_sweep);
        PaperResults {
            model: self.model.name(),
            paper_numbers: &self.paper_numbers,
            claims: &self.claims,
            modes: &self.modes,
            simulation: &self.simulation.summary,
            integrators: &self.integrators,
            pure_modes: &self.pure_modes,
            sweeps,
            map: &self.map.summary,
        }
    }
}
