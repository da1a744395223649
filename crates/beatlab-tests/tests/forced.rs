//! Damped and forced time responses: the steady-state amplitude against
//! F₀·|H(Ω)|, the energy of a damped free vibration never increasing, the
//! exact (complex modal) free response against rk45, and the energy balance
//! E(T) − E(0) = W_in − W_d.

mod common;

use beatlab::damping::Damping;
use beatlab::frf::{Excitation, Frf, FrfKind};
use beatlab::integrate::{Method, Rk45Options, StepControl};
use beatlab::loads::Loads;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{Simulation, SimulationSpec};
use beatlab::spectrum::Window;
use common::{assert_rel, model_path};
use faer::c64;

use common::damped::SDOF;

fn rk45(rtol: f64) -> Method {
    Method::Rk45(Rk45Options {
        control: StepControl::adaptive(rtol, 1e-14).unwrap(),
        ..Default::default()
    })
}

use common::damped::simulate as run;

fn h_at(model: &Model, excitation: Excitation, hz: f64) -> f64 {
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping::new(model, &system, &modal).unwrap();
    let f = Frf::new(
        &system,
        &modal,
        &damping,
        excitation,
        &[0],
        FrfKind::Receptance,
    )
    .unwrap();
    let mut out = [c64::new(0.0, 0.0)];
    f.eval(hz, &mut out);
    out[0].norm()
}

/// max |x| over the last `span` seconds.
fn late_amplitude(sim: &Simulation, span: f64) -> f64 {
    let tr = &sim.trajectory;
    let last = tr.grid.time(tr.grid.samples - 1);
    (0..tr.grid.samples)
        .filter(|&k| tr.grid.time(k) >= last - span)
        .map(|k| tr.x(0)[k].abs())
        .fold(0.0, f64::max)
}

#[test]
fn steady_state_amplitude_is_f0_times_the_receptance() {
    let model = Model::from_toml(SDOF).unwrap();
    // ζ = 0.1, ωₙ = 20 rad/s: transients decay as e^{−2t}, gone by t = 12 s.
    for hz in [1.5, 3.0, 5.0] {
        let sim = run(
            &model,
            &[0.0],
            &[&format!("x=10*sin(2*pi*{hz}*t)")],
            &[],
            rk45(1e-11),
            16.0,
        );
        let want = 10.0 * h_at(&model, Excitation::Force(0), hz);
        // The sampled maximum misses the peak by at most 1 − cos(πfΔt).
        let sampling = 1.0 - (std::f64::consts::PI * hz * 1e-3).cos();
        let got = late_amplitude(&sim, 2.0);
        assert!(
            (got - want).abs() <= (2e-7 + sampling) * want,
            "{hz} Hz: {got} vs {want}"
        );
        let w = sim.summary.work.unwrap();
        assert!(w.power_balance_relative_error < 1e-5, "{w:?}");
    }
    // Base motion: the transmissibility.
    let sim = run(
        &model,
        &[0.0],
        &[],
        &["base=0.01*sin(2*pi*4*t)"],
        rk45(1e-11),
        16.0,
    );
    let want = 0.01 * h_at(&model, Excitation::Base(0), 4.0);
    let got = late_amplitude(&sim, 2.0);
    let sampling = 1.0 - (std::f64::consts::PI * 4.0 * 1e-3).cos();
    assert!(
        (got - want).abs() <= (2e-7 + sampling) * want,
        "{got} vs {want}"
    );
}

#[test]
fn damped_free_energy_never_increases() {
    for (model, x0) in [
        (Model::from_toml(SDOF).unwrap(), vec![0.01]),
        (
            Model::from_path(&model_path("quarter-car.toml")).unwrap(),
            vec![0.05, -0.01],
        ),
    ] {
        let sim = run(&model, &x0, &[], &[], Method::Exact, 5.0);
        let e = sim.energy.total_j();
        for k in 1..e.len() {
            assert!(
                e[k] <= e[k - 1] * (1.0 + 1e-12) + 1e-300,
                "E rises at sample {k}: {} → {}",
                e[k - 1],
                e[k]
            );
        }
        assert!(e[e.len() - 1] < 0.01 * e[0]);
        // The dissipated work is what the energy lost.
        let w = sim.summary.work.unwrap();
        assert_rel(
            w.dissipated_energy_j,
            -w.energy_change_j,
            1e-7,
            "W_d = E(0) − E(T)",
        );
    }
}

#[test]
fn exact_damped_free_response_equals_rk45() {
    // Classical (SDOF, closed form per mode) and non-classical (quarter car,
    // complex modal superposition) against a tight rk45.
    for (model, x0) in [
        (Model::from_toml(SDOF).unwrap(), vec![0.01]),
        (
            Model::from_path(&model_path("quarter-car.toml")).unwrap(),
            vec![0.05, -0.01],
        ),
    ] {
        let sim = run(&model, &x0, &[], &[], rk45(1e-12), 3.0);
        let err = sim.summary.max_error_vs_exact.unwrap();
        assert!(err < 1e-9, "{}: rk45 vs exact {err:e}", model.name());
    }
}

#[test]
fn overdamped_and_critically_damped_modes_have_closed_forms() {
    // ζ = 1 and ζ = 2: x(t) = x₀(1 + ωt)e^{−ωt}, and the two-exponential form.
    // ζ = 10 over 20 s: e^{(d−a)t} decays slowly while e^{2dt} would
    // overflow; the response must stay finite and exact.
    for (c, duration) in [(80.0f64, 1.0), (160.0, 1.0), (800.0, 20.0)] {
        let text = SDOF.replace("c = \"8 N*s/m\"", &format!("c = {c}"));
        let model = Model::from_toml(&text).unwrap();
        let sim = run(&model, &[0.01], &[], &[], Method::Exact, duration);
        let (w, zeta) = (20.0f64, c / 80.0);
        let tr = &sim.trajectory;
        for k in (0..tr.grid.samples).step_by(97) {
            let t = tr.grid.time(k);
            let want = if zeta == 1.0 {
                0.01 * (1.0 + w * t) * (-w * t).exp()
            } else {
                let d = w * (zeta * zeta - 1.0).sqrt();
                let (s1, s2) = (-zeta * w + d, -zeta * w - d);
                0.01 * (s1 * (s2 * t).exp() - s2 * (s1 * t).exp()) / (s1 - s2)
            };
            assert!(
                (tr.x(0)[k] - want).abs() <= 1e-15 + 1e-13 * want.abs(),
                "ζ = {zeta}, t = {t}"
            );
        }
    }
}

#[test]
fn loss_factor_is_refused_in_time() {
    let text = SDOF.replace("[parameters]", "loss_factor = 0.02\n[parameters]");
    let model = Model::from_toml(&text).unwrap();
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping::new(&model, &system, &modal).unwrap();
    let loads = Loads::new(&model, &damping, &[], &[]).unwrap();
    let spec = SimulationSpec {
        x0: vec![0.01],
        v0: vec![0.0],
        grid: TimeGrid::new(1.0, 1e-3, 1).unwrap(),
        method: Method::Exact,
        window: Window::Hann,
    };
    let e = Simulation::run_damped("t", &system, &modal, &damping, &loads, &spec).unwrap_err();
    assert!(e.to_string().contains("harmonic motion only"), "{e}");
}
