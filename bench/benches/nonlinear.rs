//! The full nonlinear equations of `models/double-pendulum.toml` (T depends
//! on the angles), from θ = (2, 2.5) rad at rest for 20 s at 1 ms (20 001
//! samples), RK45 at rtol 1e-11: the tape-compiled right-hand side and the
//! whole run with energies and spectra. Compared by `bench/nonlinear.sh` with
//! scipy's solve_ivp(method="DOP853", rtol=1e-11) on hand-written equations.

use beatlab::integrate::{Method, Rk45Options, StepControl};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{Simulation, SimulationSpec};
use beatlab::spectrum::Window;

fn main() {
    divan::main();
}

fn model() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../models/double-pendulum.toml"
    );
    Model::from_path(std::path::Path::new(path)).unwrap()
}

fn spec() -> SimulationSpec {
    SimulationSpec {
        x0: vec![2.0, 2.5],
        v0: vec![0.0, 0.0],
        grid: TimeGrid::new(20.0, 1e-3, 2).unwrap(),
        method: Method::Rk45(Rk45Options {
            control: StepControl::Adaptive {
                rtol: 1e-11,
                atol: 1e-13,
            },
            ..Default::default()
        }),
        window: Window::Hann,
    }
}

#[divan::bench(sample_count = 20)]
fn double_pendulum_20s_rtol_1e11(bencher: divan::Bencher) {
    let m = model();
    let s = m.assemble().unwrap();
    let modal = ModalAnalysis::new(&s).unwrap();
    let spec = spec();
    bencher.bench(|| Simulation::run_nonlinear(&m, &s, &modal, divan::black_box(&spec)).unwrap());
}

#[divan::bench]
fn double_pendulum_acceleration(bencher: divan::Bencher) {
    let m = model();
    let e = m.energies().unwrap();
    let params = m.parameter_values();
    let zero = vec![0.0; 4];
    let mut d = e.dynamics(&params, &[0.0, 0.0], [&zero, &zero, &zero]);
    let mut out = [0.0; 2];
    bencher.bench_local(|| {
        d.acceleration(0.0, divan::black_box(&[2.0, 2.5]), &[0.3, -0.1], &mut out)
            .unwrap();
        out
    });
}

#[divan::bench(sample_count = 20)]
fn double_pendulum_20s_integration_only(bencher: divan::Bencher) {
    let m = model();
    let e = m.energies().unwrap();
    let params = m.parameter_values();
    let zero = vec![0.0; 4];
    let spec = spec();
    bencher.bench(|| {
        let mut d = e.dynamics(&params, &[0.0, 0.0], [&zero, &zero, &zero]);
        beatlab::integrate::integrate_nonlinear(&mut d, spec.method, &spec.x0, &spec.v0, spec.grid)
            .unwrap()
    });
}
