//! Every number the paper prints, at its printed precision, and the exact
//! roots of its characteristic equation.

mod common;
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use common::*;

fn paper() -> (beatlab::model::System, ModalAnalysis) {
    let s = Model::load("paper").unwrap().assemble().unwrap();
    let m = ModalAnalysis::new(&s).unwrap();
    (s, m)
}

#[test]
fn inertia_and_stiffness_coefficients() {
    let (s, _) = paper();
    // a11 = m1 + 3/2 m3 = 14, a12 = 3/4 m3 = 6, a22 = m2 + 3/8 m3 = 6 (kg)
    assert_eq!(
        s.mass_matrix.to_rows(),
        vec![vec![14.0, 6.0], vec![6.0, 6.0]]
    );
    // c11 = c1 + c3 = 5000, c12 = c3/2 = 1500, c22 = c2 + c3/4 = 4750 (N/m)
    assert_eq!(
        s.stiffness_matrix.to_rows(),
        vec![vec![5000.0, 1500.0], vec![1500.0, 4750.0]]
    );
}

#[test]
fn characteristic_polynomial_and_exact_roots() {
    let (_, m) = paper();
    let p = m.characteristic_polynomial.unwrap();
    assert_eq!((p.a, p.b, p.c), (48.0, 78500.0, 21_500_000.0));
    let s = 125.0 * 8137f64.sqrt() / 24.0;
    let exact = [19625.0 / 24.0 - s, 19625.0 / 24.0 + s];
    for i in 0..2 {
        assert_rel(m.modes[i].eigenvalue, exact[i], 1e-12, "solver k²");
        assert_rel(p.roots[i], exact[i], 1e-12, "polynomial k²");
    }
    let d = m
        .checks
        .characteristic_polynomial_max_relative_difference
        .unwrap();
    assert!(d <= 1e-13, "solver and polynomial differ by {d:e}");
}

#[test]
fn printed_frequencies_shapes_and_ratios() {
    let (_, m) = paper();
    let (m1, m2) = (&m.modes[0], &m.modes[1]);
    assert_printed(m1.eigenvalue, 347.88895, 5, "k1²");
    assert_printed(m2.eigenvalue, 1287.52772, 5, "k2²");
    assert_printed(m1.omega_rad_s, 18.6518, 4, "ω1");
    assert_printed(m2.omega_rad_s, 35.8821, 4, "ω2");
    assert_printed(m1.frequency_hz, 2.97, 2, "f1");
    assert_printed(m2.frequency_hz, 5.71, 2, "f2");
    // The paper prints Φ1 with the opposite sign; a mode shape's sign is
    // arbitrary and beatlab makes the first component positive.
    assert_printed(-m1.shape_unit[0], -0.9765, 4, "Φ1[1]");
    assert_printed(-m1.shape_unit[1], -0.2154, 4, "Φ1[2]");
    assert_printed(m2.shape_unit[0], 0.4312, 4, "Φ2[1]");
    assert_printed(m2.shape_unit[1], -0.9023, 4, "Φ2[2]");
    assert_printed(m1.amplitude_ratios[1].unwrap(), 0.2206, 4, "r1");
    assert_printed(m2.amplitude_ratios[1].unwrap(), -2.09, 2, "r2");
    assert_eq!(m1.amplitude_ratios[0], Some(1.0));
}

/// T_b = 2π/(ω2 − ω1) of the paper's system, computed with python3's mpmath
/// at 40 digits from the printed coefficients (and equal to 50-digit
/// `decimal`): `A, B, C = 48, 78500, 21500000; r = sqrt(B² − 4AC);
/// 2π/(sqrt((B + r)/(2A)) − sqrt((B − r)/(2A)))` =
/// 0.364657914005371743201363782456665399313 s, here its nearest f64.
const BEAT_PERIOD_S: f64 = 0.364_657_914_005_371_73;

#[test]
fn beat_period_and_checks() {
    let (s, m) = paper();
    // Eqs. (10–11) from the printed a_ij, c_ij, not from the solver's ω.
    let (a11, a12, a22) = (14.0f64, 6.0f64, 6.0f64);
    let (c11, c12, c22) = (5000.0f64, 1500.0f64, 4750.0f64);
    assert_eq!(
        s.mass_matrix.to_rows(),
        vec![vec![a11, a12], vec![a12, a22]]
    );
    assert_eq!(
        s.stiffness_matrix.to_rows(),
        vec![vec![c11, c12], vec![c12, c22]]
    );
    let a = a11 * a22 - a12 * a12;
    let b = a11 * c22 + a22 * c11 - 2.0 * a12 * c12;
    let c = c11 * c22 - c12 * c12;
    let r = (b * b - 4.0 * a * c).sqrt();
    let (k1, k2) = (((b - r) / (2.0 * a)).sqrt(), ((b + r) / (2.0 * a)).sqrt());
    let closed_form = 2.0 * std::f64::consts::PI / (k2 - k1);
    assert_rel(closed_form, BEAT_PERIOD_S, 1e-15, "Eq. (11) in f64");
    assert_rel(m.beat_period_s().unwrap(), BEAT_PERIOD_S, 1e-13, "T_b");
    assert!(!m.degenerate());
    assert!(
        m.checks.residual_max <= 16.0 * f64::EPSILON,
        "{:?}",
        m.checks
    );
    assert!(
        m.checks.orthogonality_max <= 16.0 * f64::EPSILON,
        "{:?}",
        m.checks
    );
}

#[test]
fn preset_equals_shipped_file() {
    let file = Model::from_path(&model_path("paper.toml")).unwrap();
    let preset = Model::load("paper").unwrap();
    assert_eq!(file.coordinates(), preset.coordinates());
    assert_eq!(file.parameter_values(), preset.parameter_values());
    let names = |m: &Model| {
        m.parameters()
            .iter()
            .map(|p| p.name.clone())
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&file), names(&preset));
    assert_eq!(file.assemble().unwrap(), preset.assemble().unwrap());
    // And they stay equal when parameters change (same expressions, not just same numbers).
    let (mut f, mut p) = (file, preset);
    for (name, v) in [("m3", 5.5), ("R", 0.13), ("c3", 1234.5), ("m1", 0.7)] {
        f.set_parameter(name, v).unwrap();
        p.set_parameter(name, v).unwrap();
    }
    assert_eq!(f.assemble().unwrap(), p.assemble().unwrap());
}

#[test]
fn overrides_accept_units() {
    let mut model = Model::load("paper").unwrap();
    model.apply_override("c1=25 N/cm").unwrap();
    model.apply_override("c2 = 4500").unwrap();
    let s = model.assemble().unwrap();
    assert_eq!(s.stiffness_matrix[(0, 0)], 2500.0 + 3000.0);
    assert_eq!(s.stiffness_matrix[(1, 1)], 4500.0 + 750.0);
}
