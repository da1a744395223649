//! The facade's modal form of a free vibration (Eq. 13): `modal_start`
//! against its closed form and the run's own modal decomposition, and
//! `beat_envelopes` as the bound that the run's displacements touch.

use beatlab::facade::{beat_envelopes, modal_start, ModesOptions, SimulateOptions};
use beatlab::Study;
use std::f64::consts::FRAC_PI_2;

#[test]
fn a_modal_start_is_the_sum_of_the_unit_shapes_and_the_run_reports_it_back() {
    let study = Study::load("paper").unwrap();
    let modes = study.modes(&ModesOptions::default()).unwrap();
    let (psi1, psi2) = (&modes.modes[0].shape_unit, &modes.modes[1].shape_unit);
    let (w1, w2) = (modes.modes[0].omega_rad_s, modes.modes[1].omega_rad_s);
    // β = π/2, 0: x0 = A1 ψ1 (sin π/2 = 1), v0 = A2 ω2 ψ2 (cos 0 = 1) + A1 ω1 ψ1 cos π/2.
    let (a1, a2) = (0.004, 0.001);
    let (x0, v0) = modal_start(&modes, &[a1, a2], &[FRAC_PI_2, 0.0]).unwrap();
    for j in 0..2 {
        assert!((x0[j] - a1 * psi1[j]).abs() <= 1e-18, "x0[{j}]");
        let v = a2 * w2 * psi2[j] + a1 * w1 * psi1[j] * FRAC_PI_2.cos();
        assert!((v0[j] - v).abs() <= 1e-15, "v0[{j}]");
    }
    let sim = study
        .simulate(&SimulateOptions {
            v0: Some(v0),
            duration_s: 1.0,
            dt_s: 0.01,
            ..SimulateOptions::new(x0)
        })
        .unwrap();
    let m = &sim.summary.modal;
    assert!((m.amplitudes[0] - a1).abs() <= 1e-15 && (m.amplitudes[1] - a2).abs() <= 1e-15);
    assert!((m.phases_rad[0].unwrap() - FRAC_PI_2).abs() <= 1e-12);
    assert!(m.phases_rad[1].unwrap().abs() <= 1e-12);
    // One value per mode, finite.
    for (a, b) in [
        (vec![1.0], vec![0.0, 0.0]),
        (vec![1.0, f64::NAN], vec![0.0, 0.0]),
    ] {
        let e = modal_start(&modes, &a, &b).unwrap_err().to_string();
        assert!(e.contains("amplitudes"), "{e}");
    }
}

#[test]
fn the_envelopes_bound_the_displacements_and_touch_them() {
    let study = Study::load("paper").unwrap();
    let modes = study.modes(&ModesOptions::default()).unwrap();
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: 8.0,
            dt_s: 0.002,
            ..SimulateOptions::new(vec![0.01, 0.0])
        })
        .unwrap();
    let grid = sim.trajectory.grid;
    let t: Vec<f64> = (0..grid.samples).map(|k| grid.time(k)).collect();
    let env = beat_envelopes(&modes, &sim, &t).expect("two vibrating modes");
    for (j, e) in env.iter().enumerate() {
        let x = sim.trajectory.x(j);
        let mut reach = 0.0f64;
        for (x, e) in x.iter().zip(e) {
            assert!(x.abs() <= e + 1e-12, "x{} = {x} above {e}", j + 1);
            reach = reach.max(x.abs() / e);
        }
        assert!(reach > 0.999, "x{} reaches {reach} of its envelope", j + 1);
    }
    // Five coordinates: no two-mode envelope.
    let chain = Study::load("chain").unwrap();
    let chain_modes = chain.modes(&ModesOptions::default()).unwrap();
    let run = chain
        .simulate(&SimulateOptions::new(vec![0.01, 0.0, 0.0, 0.0, 0.0]))
        .unwrap();
    assert!(beat_envelopes(&chain_modes, &run, &[0.0, 1.0]).is_none());
}
