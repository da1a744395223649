//! Issue 24 item 20: damped and forced runs compare spectral peaks with the
//! damped frequencies f_d = Im λ/2π, name forcing lines by the forcing
//! frequencies, and report the energy lost to damping as dissipation with
//! the power balance E(0) − E(t) = ∫q̇ᵀCq̇ dt checked as an identity.

mod common;

use beatlab::damping::{DampedAnalysis, Damping};
use beatlab::integrate::{Method, Rk45Options, StepControl};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::simulation::{LineKind, Simulation};
use common::damped::{C, K, M, SDOF};

const CHAIN: &str = include_str!("fixtures/issue24-chain.toml");

fn run(model: &Model, x0: &[f64], forces: &[&str], method: Method, t: f64) -> Simulation {
    common::damped::simulate(model, x0, forces, &[], method, t)
}

#[test]
fn a_damped_free_decay_is_compared_with_the_damped_frequencies() {
    let model = Model::from_toml(CHAIN).unwrap();
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping::new(&model, &system, &modal).unwrap();
    let d = DampedAnalysis::new(&system, &modal, &damping).unwrap();
    let fd: Vec<f64> = d.numbered().map(|m| m.damped_frequency_hz).collect();
    let sim = run(&model, &[0.01, 0.0, 0.0], &[], Method::Exact, 10.0);
    let s = &sim.summary;
    assert_eq!(s.spectral_lines.natural_kind, LineKind::DampedMode);
    assert!(!s.spectrum_peaks.is_empty());
    for p in &s.spectrum_peaks {
        assert_eq!(p.line, LineKind::DampedMode, "{p:?}");
        let i = p.mode.expect("a natural line has a mode");
        assert_eq!(p.analytic_hz, fd[i - 1]);
        let undamped = modal.modes[i - 1].frequency_hz;
        // The refined peak of a decaying sinusoid sits at f_d (to the
        // decay's broadening), far closer than to the undamped f_i.
        assert!(p.relative_error <= 2e-3, "{p:?} vs f_d = {}", fd[i - 1]);
        assert!(
            p.relative_error < 0.5 * ((p.frequency_hz - undamped) / undamped).abs(),
            "{p:?}: f_d = {}, f = {undamped}",
            fd[i - 1]
        );
    }
}

#[test]
fn the_exact_damped_response_balances_power_to_1e_10_and_calls_the_loss_dissipation() {
    // SDOF: x(t) = x₀e^{−ζωt}(cos ω_d t + (ζω/ω_d) sin ω_d t), so E(T) in
    // closed form and W_d = E(0) − E(T).
    let (w, zeta) = ((K / M).sqrt(), C / (2.0 * (K * M).sqrt()));
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (x0, t) = (0.01, 5.0);
    let sim = run(
        &Model::from_toml(SDOF).unwrap(),
        &[x0],
        &[],
        Method::Exact,
        t,
    );
    let e = (-zeta * w * t).exp();
    let x = x0 * e * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
    let v = -x0 * e * (w * w / wd) * (wd * t).sin();
    let (e0, et) = (0.5 * K * x0 * x0, 0.5 * M * v * v + 0.5 * K * x * x);
    let work = sim.summary.work.unwrap();
    assert!(
        (work.dissipated_energy_j - (e0 - et)).abs() <= 1e-10 * e0,
        "W_d = {} vs E(0) − E(T) = {}",
        work.dissipated_energy_j,
        e0 - et
    );
    assert!(work.power_balance_relative_error <= 1e-10, "{work:?}");
    assert_eq!(work.power_balance_tolerance, Some(1e-10));
    let fraction = work.dissipated_fraction.unwrap();
    assert!((fraction - (e0 - et) / e0).abs() <= 1e-10, "{fraction}");
    // "Drift" is the energy not accounted for, not the 99.99 % dissipated.
    assert_eq!(
        sim.summary.energy.max_relative_drift,
        work.power_balance_relative_error
    );
    assert!(sim.summary.energy.final_j < 1e-3 * e0);
    // The 3-mass chain (non-classical, complex modes) too.
    let sim = run(
        &Model::from_toml(CHAIN).unwrap(),
        &[0.01, 0.0, -0.005],
        &[],
        Method::Exact,
        10.0,
    );
    let work = sim.summary.work.unwrap();
    assert!(work.power_balance_relative_error <= 1e-10, "{work:?}");
    assert!(work.dissipated_fraction.unwrap() > 0.5, "{work:?}");
}

#[test]
fn a_forcing_peak_is_named_a_forcing_line() {
    let rk45 = Method::Rk45(Rk45Options {
        control: StepControl::adaptive(1e-10, 1e-14).unwrap(),
        ..Default::default()
    });
    // f_d = 3.167 Hz; forced at 7 Hz from x₀ = 0.01 m: the transient and
    // the steady state are both in the record.
    let sim = run(
        &Model::from_toml(SDOF).unwrap(),
        &[0.01],
        &["x=20*sin(2*pi*7*t)"],
        rk45,
        8.0,
    );
    let s = &sim.summary;
    assert_eq!(
        s.spectral_lines.forcing_hz.len(),
        1,
        "{:?}",
        s.spectral_lines
    );
    assert!((s.spectral_lines.forcing_hz[0] - 7.0).abs() < 1e-6);
    let forcing: Vec<_> = s
        .spectrum_peaks
        .iter()
        .filter(|p| p.line == LineKind::Forcing)
        .collect();
    assert_eq!(forcing.len(), 1, "{:?}", s.spectrum_peaks);
    assert_eq!(forcing[0].mode, None);
    assert!(forcing[0].relative_error < 1e-6, "{:?}", forcing[0]);
    let natural: Vec<_> = s
        .spectrum_peaks
        .iter()
        .filter(|p| p.line == LineKind::DampedMode)
        .collect();
    assert_eq!(natural.len(), 1, "{:?}", s.spectrum_peaks);
    let fd = (K / M).sqrt() * (1.0f64 - 0.01).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((natural[0].analytic_hz - fd).abs() < 1e-12 * fd);
    let work = s.work.unwrap();
    assert!(work.input_energy_j > 0.0 && work.dissipated_energy_j > 0.0);
    assert!(work.power_balance_relative_error < 1e-6, "{work:?}");
    assert_eq!(work.power_balance_tolerance, None);
}
