//! Shared by tests/damping.rs and tests/frf.rs: a model assembled with its
//! modes and damping, the SDOF fixture and its constants, FRF helpers, and
//! the damped (forced) run of tests/forced.rs and tests/damped_simulation.rs.
#![allow(dead_code)]

use beatlab::damping::Damping;
use beatlab::frf::{Excitation, Frf, FrfKind};
use beatlab::integrate::Method;
use beatlab::loads::Loads;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{Simulation, SimulationSpec};
use beatlab::spectrum::Window;
use faer::c64;

pub struct Run {
    pub model: Model,
    pub system: beatlab::model::System,
    pub modal: ModalAnalysis,
    pub damping: Damping,
}

pub fn run(model: Model) -> Run {
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping::new(&model, &system, &modal).unwrap();
    Run {
        model,
        system,
        modal,
        damping,
    }
}

pub fn toml(text: &str) -> Run {
    run(Model::from_toml(text).unwrap())
}

pub const SDOF: &str = include_str!("../fixtures/sdof.toml");

/// (m, k, c) of SDOF: ωₙ = 20 rad/s, ζ = c/(2√(km)) = 0.1.
pub const M: f64 = 2.0;
pub const K: f64 = 800.0;
pub const C: f64 = 8.0;

pub fn frf(r: &Run, excitation: Excitation, kind: FrfKind) -> Frf {
    Frf::new(&r.system, &r.modal, &r.damping, excitation, &[0], kind).unwrap()
}

pub fn h(f: &Frf, hz: f64) -> c64 {
    let mut out = [c64::new(0.0, 0.0)];
    f.eval(hz, &mut out);
    out[0]
}

#[track_caller]
pub fn assert_complex(a: c64, b: c64, rel: f64, what: &str) {
    assert!((a - b).norm() <= rel * b.norm(), "{what}: {a} vs {b}");
}

/// `Simulation::run_damped` of `model` from x0 (v0 = 0) under `forces` and
/// `bases`, sampled every 1 ms for `t` s, Hann window.
pub fn simulate(
    model: &Model,
    x0: &[f64],
    forces: &[&str],
    bases: &[&str],
    method: Method,
    t: f64,
) -> Simulation {
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping::new(model, &system, &modal).unwrap();
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let loads = Loads::new(model, &damping, &s(forces), &s(bases)).unwrap();
    let spec = SimulationSpec {
        x0: x0.to_vec(),
        v0: vec![0.0; x0.len()],
        grid: TimeGrid::new(t, 1e-3, x0.len()).unwrap(),
        method,
        window: Window::Hann,
    };
    Simulation::run_damped(model.name(), &system, &modal, &damping, &loads, &spec).unwrap()
}
