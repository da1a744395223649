//! Shared by tests/damping.rs and tests/frf.rs: a model assembled with its
//! modes and damping, the SDOF fixture and its constants, FRF helpers.
#![allow(dead_code)]

use beatlab::damping::Damping;
use beatlab::frf::{Excitation, Frf, FrfKind};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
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
