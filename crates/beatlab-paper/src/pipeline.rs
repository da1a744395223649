//! [`PaperStudy::run`]: the study's pipeline — computes every part of
//! [`PaperStudy`] (see [`crate::study`] for the defaults), then the printed
//! numbers ([`crate::numbers`]) and the verdicts on the claims
//! ([`crate::claims`]) from them.

use crate::claims::evaluate;
use crate::numbers::paper_numbers;
use crate::study::{PaperOptions, PaperStudy};
use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::SweepResult as Sweep;
use beatlab::integrate::{Method, Rk45Options};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{pure_mode_start, Simulation, SimulationSpec};
use beatlab::spectrum::Window;
use beatlab::study::{BeatMap, MapData, ParamRange, Quantity, Spacing};
use beatlab::Result;
use rayon::prelude::*;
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
        let swept = beatlab::Study::new(model.clone());
        let sweep = |name: &str, lo: f64, hi: f64| -> Result<Sweep> {
            let range = ParamRange::new(&model, name, Spacing::Log, lo, hi, opts.sweep_points)?;
            swept.sweep(&range, &Default::default())
        };
        // SI ends: c3 in N/m, masses in kg, R in m (the units the model writes).
        let mut sweeps = [
            ("c3", 1e2, 1e6),
            ("m1", 0.1, 100.0),
            ("m2", 0.1, 100.0),
            ("m3", 0.1, 100.0),
            ("R", 0.01, 10.0),
        ]
        .into_par_iter()
        .map(|(p, lo, hi)| sweep(p, lo, hi))
        .collect::<Result<Vec<_>>>()?
        .into_iter();
        let stiffness_sweep = sweeps.next().expect("five sweeps");
        let mass_sweeps: Vec<Sweep> = sweeps.by_ref().take(3).collect();
        let radius_sweep = sweeps.next().expect("five sweeps");
        let axis = |name: &str| -> Result<ParamRange> {
            let (lo, hi) = opts.map_range_n_m;
            ParamRange::new(&model, name, Spacing::Log, lo, hi, opts.map_points)
        };
        let beat_map = BeatMap::new(&model, axis("c1")?, axis("c2")?, Quantity::BeatPeriod)?;
        let map = MapData::compute(&beat_map)?;
        let modes = ModesReport::from_parts(&model, system.clone(), modal)?;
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
}
