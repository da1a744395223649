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

use crate::numbers::PaperNumber;
use crate::verdict::Claim;
use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::SweepResult as Sweep;
use beatlab::model::{Model, System};
use beatlab::simulation::{Simulation, SimulationSummary};
use beatlab::study::{MapData, MapSummary};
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
