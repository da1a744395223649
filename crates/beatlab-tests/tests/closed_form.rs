//! Shipped models whose answers are known in closed form, at 1e-12 relative.

mod common;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use common::*;
use std::f64::consts::PI;

fn analyse(file: &str) -> (Model, ModalAnalysis) {
    let model = Model::from_path(&model_path(file)).unwrap();
    let m = ModalAnalysis::new(&model.assemble().unwrap()).unwrap();
    (model, m)
}

#[test]
fn fixed_fixed_chain() {
    let (_, m) = analyse("chain.toml");
    let n = 5;
    let (k, mass) = (100.0f64, 1.0f64);
    for (j, mode) in m.modes.iter().enumerate() {
        let jj = (j + 1) as f64;
        let w = 2.0 * (k / mass).sqrt() * (jj * PI / (2.0 * (n as f64 + 1.0))).sin();
        assert_rel(mode.omega_rad_s, w, 1e-12, "chain ω");
        // φ_j(i) = sin(i j π/(n+1)), normalised, first component positive.
        let shape: Vec<f64> = (1..=n)
            .map(|i| (i as f64 * jj * PI / (n as f64 + 1.0)).sin())
            .collect();
        let len = shape.iter().map(|v| v * v).sum::<f64>().sqrt();
        for (a, b) in mode.shape_unit.iter().zip(&shape) {
            assert!(
                (a - b / len).abs() <= 1e-12,
                "chain shape {j}: {:?} vs {:?}",
                mode.shape_unit,
                shape
            );
        }
    }
}

#[test]
fn coupled_pendulums() {
    let (model, m) = analyse("pendulums.toml");
    // models/pendulums.toml: bobs m on rods L, spring k at a below the pivots;
    // ω1 = √(g/L) (in phase), ω2 = √(g/L + 2ka²/(mL²)) (antiphase).
    let [g, l, k, a, mass] = ["g", "L", "k", "a", "m"].map(|p| param(&model, p));
    assert_eq!((g, l, k, a, mass), (9.81, 1.0, 10.0, 0.5, 1.0));
    let w1 = (g / l).sqrt();
    let w2 = (g / l + 2.0 * k * a * a / (mass * l * l)).sqrt();
    assert_rel(m.modes[0].omega_rad_s, w1, 1e-12, "in-phase ω");
    assert_rel(m.modes[1].omega_rad_s, w2, 1e-12, "antiphase ω");
    assert_rel(
        m.modes[0].amplitude_ratios[1].unwrap(),
        1.0,
        1e-12,
        "in-phase r",
    );
    assert_rel(
        m.modes[1].amplitude_ratios[1].unwrap(),
        -1.0,
        1e-12,
        "antiphase r",
    );
    // Beat of the two pendulums: T_b = 2π/(ω2 − ω1) from the closed-form ω
    // (√9.81 and √14.81 rad/s): 8.77191508858313760767 s by python3
    // mpmath at 30 digits, `2π/(√14.81 − √9.81)`.
    let beat = 2.0 * PI / (w2 - w1);
    assert_rel(m.beat_period_s().unwrap(), beat, 1e-12, "T_b");
    assert_rel(beat, 8.771_915_088_583_137, 1e-12, "T_b value");
}

#[test]
fn free_pair_has_a_rigid_body_mode() {
    let (_, m) = analyse("free-pair.toml");
    let (m1, m2, k) = (1.0f64, 3.0f64, 1200.0f64);
    assert!(m.modes[0].rigid_body);
    assert_eq!(m.modes[0].omega_rad_s, 0.0);
    assert_eq!(m.modes[0].period_s, None);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (m.modes[0].shape_unit[0] - s).abs() < 1e-12
            && (m.modes[0].shape_unit[1] - s).abs() < 1e-12
    );
    assert!(!m.modes[1].rigid_body);
    assert_rel(
        m.modes[1].omega_rad_s,
        (k * (m1 + m2) / (m1 * m2)).sqrt(),
        1e-12,
        "free-pair ω2",
    );
    assert_rel(
        m.modes[1].amplitude_ratios[1].unwrap(),
        -m1 / m2,
        1e-12,
        "free-pair r2",
    );
}

#[test]
fn coincident_frequencies_are_degenerate() {
    // K = λM gives ω1 = ω2: T_b is None (∞), never a huge number.
    let mut model = Model::load("paper").unwrap();
    // K ∝ M for c1 = c3/6, c2 = c3/4 (see the sweep module for the derivation).
    model.set_parameter("c1", 500.0).unwrap();
    model.set_parameter("c2", 750.0).unwrap();
    let m = ModalAnalysis::new(&model.assemble().unwrap()).unwrap();
    assert!(m.degenerate());
    assert_eq!(m.beat_period_s(), None);
    assert_rel(m.modes[0].omega_rad_s, 250f64.sqrt(), 1e-12, "coincident ω");
    assert_rel(m.modes[1].omega_rad_s, 250f64.sqrt(), 1e-12, "coincident ω");
}

#[test]
fn free_response_superposition_matches_initial_conditions_and_eq13() {
    use beatlab::response::FreeResponse;
    let model = Model::load("paper").unwrap();
    let s = model.assemble().unwrap();
    let m = ModalAnalysis::new(&s).unwrap();
    let (x0, v0) = ([0.01, -0.004], [0.3, 0.1]);
    let r = FreeResponse::new(&s, &m, &x0, &v0).unwrap();
    let (x, v, a) = r.state(0.0);
    for j in 0..2 {
        assert!((x[j] - x0[j]).abs() < 1e-15 && (v[j] - v0[j]).abs() < 1e-15);
    }
    // M a + K x = 0 at any time.
    for t in [0.0, 0.123, 1.7, 9.99] {
        let (x, _, a) = r.state(t);
        let f: Vec<f64> = s
            .mass_matrix
            .mul_vec(&a)
            .iter()
            .zip(s.stiffness_matrix.mul_vec(&x))
            .map(|(p, q)| p + q)
            .collect();
        assert!(
            f.iter().all(|v| v.abs() < 1e-12),
            "equation of motion residual {f:?}"
        );
    }
    let _ = a;
    // Eq. (13): x1 = Σ A_i ψ1i sin(ω_i t + β_i), x2 = Σ r_i A_i ψ1i sin(ω_i t + β_i).
    let t = 0.77;
    let (x, _, _) = r.state(t);
    let (mut x1, mut x2) = (0.0, 0.0);
    for (term, mode) in r.terms().iter().zip(&m.modes) {
        let a1 = term.amplitude_m * mode.shape_unit[0];
        let s = (term.omega_rad_s * t + term.phase_rad).sin();
        x1 += a1 * s;
        x2 += mode.amplitude_ratios[1].unwrap() * a1 * s;
    }
    assert!(
        (x[0] - x1).abs() < 1e-15 && (x[1] - x2).abs() < 1e-15,
        "{x:?} vs {x1} {x2}"
    );
}

#[test]
fn free_response_of_rigid_mode_drifts() {
    use beatlab::response::FreeResponse;
    let model = Model::load("free-pair").unwrap();
    let s = model.assemble().unwrap();
    let m = ModalAnalysis::new(&s).unwrap();
    // Equal velocities, no stretch: pure drift.
    let r = FreeResponse::new(&s, &m, &[0.0, 0.0], &[1.0, 1.0]).unwrap();
    let (x, v, a) = r.state(2.5);
    for j in 0..2 {
        assert!(
            (x[j] - 2.5).abs() < 1e-12 && (v[j] - 1.0).abs() < 1e-12 && a[j].abs() < 1e-9,
            "{x:?} {v:?} {a:?}"
        );
    }
    // Sampled over several parallel pieces (4096 samples each), with the
    // vibrating mode excited as well: every sample equals the closed form.
    let r = FreeResponse::new(&s, &m, &[0.01, -0.01], &[1.0, 1.0]).unwrap();
    let grid = beatlab::response::TimeGrid::new(10.0, 1e-3, 2).unwrap();
    let tr = r.sample(grid);
    for k in [0, 1, 4095, 4096, 4097, 8192, 10_000] {
        let (x, v, a) = r.state(grid.time(k));
        for j in 0..2 {
            let got = [tr.x(j)[k], tr.v(j)[k], tr.a(j)[k]];
            for (g, want) in got.iter().zip([x[j], v[j], a[j]]) {
                assert!(
                    (g - want).abs() < 1e-11 * (1.0 + want.abs()),
                    "k={k}: {g} vs {want}"
                );
            }
        }
    }
}
