//! Damping against closed forms: damping ratio, damped frequency,
//! logarithmic decrement; Rayleigh and modal ratios; classical versus
//! non-classical (also with repeated frequencies); complex eigenvalues as
//! roots of det(λ²M + λC + K); the dissipation function;
//! errors. Frequency responses are in tests/frf.rs, damped sweeps and maps
//! in tests/damped_studies.rs.

mod common;

use beatlab::damping::{DampedAnalysis, Damping, DampingClass};
use beatlab::frf::{Excitation, Frf, FrfKind};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use common::damped::*;
use common::{assert_rel, model_path};
use faer::c64;
use std::f64::consts::PI;

#[test]
fn sdof_damping_ratio_damped_frequency_and_log_decrement() {
    let r = toml(SDOF);
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    let m = &d.modes[0];
    let (wn, zeta) = ((K / M).sqrt(), C / (2.0 * (K * M).sqrt()));
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    assert_rel(m.damping_ratio.unwrap(), zeta, 1e-14, "ζ");
    assert_rel(m.damped_omega_rad_s, wd, 1e-14, "ω_d");
    assert_rel(m.damped_frequency_hz, wd / (2.0 * PI), 1e-14, "f_d");
    assert_rel(m.eigenvalue_complex[0], -zeta * wn, 1e-14, "Re λ");
    let delta = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
    assert_rel(m.log_decrement.unwrap(), delta, 1e-13, "δ");
    assert_rel(m.quality_factor.unwrap(), 1.0 / (2.0 * zeta), 1e-14, "Q");
    assert!(d.checks.residual_max <= d.checks.tolerance);
}

#[test]
fn rayleigh_ratios_and_the_two_target_solve() {
    let paper = std::fs::read_to_string(model_path("paper.toml")).unwrap();
    let with = |line: &str| paper.replacen("[parameters]", &format!("{line}\n[parameters]"), 1);
    let (alpha, beta) = (0.8, 2e-4);
    let r = toml(&with(&format!(
        "rayleigh = {{ alpha = {alpha}, beta = {beta} }}"
    )));
    assert_eq!(r.damping.class, DampingClass::Classical);
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    for (m, u) in d.modes.iter().zip(&r.modal.modes) {
        let w = u.omega_rad_s;
        assert_rel(
            m.damping_ratio.unwrap(),
            alpha / (2.0 * w) + beta * w / 2.0,
            1e-13,
            "ζᵢ",
        );
    }
    // Targets at the natural frequencies: the modes get exactly those ratios.
    let f: Vec<f64> = r.modal.modes.iter().map(|m| m.frequency_hz).collect();
    let r = toml(&with(&format!(
        "rayleigh = {{ zeta = [0.02, 0.05], at_hz = [{:e}, {:e}] }}",
        f[0], f[1]
    )));
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    assert_rel(d.modes[0].damping_ratio.unwrap(), 0.02, 1e-12, "ζ1");
    assert_rel(d.modes[1].damping_ratio.unwrap(), 0.05, 1e-12, "ζ2");
    // Modal damping gives each mode its ratio exactly.
    let r = toml(&with("modal_damping = [0.03, 0.07]"));
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    assert_eq!(r.damping.class, DampingClass::Classical);
    assert_rel(d.modes[0].damping_ratio.unwrap(), 0.03, 1e-12, "modal ζ1");
    assert_rel(d.modes[1].damping_ratio.unwrap(), 0.07, 1e-12, "modal ζ2");
    // The damped beat period uses the damped frequencies.
    let (w1, w2) = (d.modes[0].damped_omega_rad_s, d.modes[1].damped_omega_rad_s);
    assert_rel(
        d.beat_period_s.unwrap(),
        2.0 * PI / (w2 - w1),
        1e-14,
        "damped T_b",
    );
}

#[test]
fn quarter_car_is_non_classical_with_roots_of_the_characteristic_polynomial() {
    let r = run(Model::from_path(&model_path("quarter-car.toml")).unwrap());
    assert_eq!(r.damping.class, DampingClass::NonClassical);
    assert!(r.damping.commutator > 0.1);
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    assert_eq!(d.modes.len(), 2);
    // det(λ²M + λC + K) = 0, expanded independently of any eigensolver.
    let [ms, mu, ks, cs, kt] = ["ms", "mu", "ks", "cs", "kt"]
        .map(|p| r.model.parameter_values()[r.model.parameter_index(p).unwrap()]);
    let det = |l: c64| {
        let a = l * l * ms + l * cs + ks;
        let b = l * l * mu + l * cs + ks + kt;
        let off = l * (-cs) - ks;
        a * b - off * off
    };
    for m in &d.modes {
        let l = c64::new(m.eigenvalue_complex[0], m.eigenvalue_complex[1]);
        let scale = (l.norm().powi(4) * ms * mu).max(ks * kt);
        assert!(
            det(l).norm() <= 1e-12 * scale,
            "det at {l} = {}",
            det(l).norm()
        );
        // The shape solves (λ²M + λC + K)φ = 0, with M = diag(ms, mu),
        // C = cs·[1 −1; −1 1], K = [ks −ks; −ks ks + kt].
        let phi: Vec<c64> = m
            .shape_complex
            .as_ref()
            .expect("a damped mode has a complex shape")
            .iter()
            .map(|&[re, im]| c64::new(re, im))
            .collect();
        assert_eq!(phi.len(), 2);
        let rows = [
            (l * l * ms + l * cs + ks) * phi[0] + (l * (-cs) - ks) * phi[1],
            (l * (-cs) - ks) * phi[0] + (l * l * mu + l * cs + ks + kt) * phi[1],
        ];
        let size = (phi[0].norm() + phi[1].norm())
            * (l.norm().powi(2) * ms.max(mu) + 2.0 * l.norm() * cs + 2.0 * ks + kt);
        assert!(size > 0.0);
        for (i, row) in rows.iter().enumerate() {
            assert!(
                row.norm() <= 1e-12 * size,
                "row {i} of (λ²M + λC + K)φ at {l}: {} (size {size})",
                row.norm()
            );
        }
    }
    // At 0 Hz the body follows the road exactly.
    let f = Frf::new(
        &r.system,
        &r.modal,
        &r.damping,
        Excitation::Base(0),
        &[0, 1],
        FrfKind::Receptance,
    )
    .unwrap();
    let mut out = [c64::new(0.0, 0.0); 2];
    f.eval(0.0, &mut out);
    assert_complex(out[0], c64::new(1.0, 0.0), 1e-15, "body at 0 Hz");
    assert_complex(out[1], c64::new(1.0, 0.0), 1e-15, "wheel at 0 Hz");
}

#[test]
fn hysteretic_loss_factor_in_the_frequency_domain() {
    // H = 1/(k(1 + iη) − mΩ²): the peak |H| = 1/(kη) at fₙ exactly.
    let text = SDOF
        .replace("[parameters]", "loss_factor = 0.04\n[parameters]")
        .replace(
            "[[damper]]\nvalue = \"c\"\nrate = { x = 1, base = -1 }\n",
            "",
        );
    let r = toml(&text);
    assert_eq!(r.damping.class, DampingClass::Classical);
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    for hz in [0.0, 2.0, 3.183, 9.0] {
        let w = 2.0 * PI * hz;
        let want = c64::new(1.0, 0.0) / c64::new(K - M * w * w, K * 0.04);
        assert_complex(h(&f, hz), want, 1e-13, &format!("η at {hz} Hz"));
    }
    // Its modes: λ² = −ωₙ²(1 + iη).
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    let l = c64::new(
        d.modes[0].eigenvalue_complex[0],
        d.modes[0].eigenvalue_complex[1],
    );
    assert_complex(l * l, c64::new(-K / M, -K / M * 0.04), 1e-13, "λ²");
}

#[test]
fn a_dissipation_function_gives_its_damping_matrix() {
    // D = ½c(x1' − x2')² is the suspension damper of the quarter car.
    let qc = std::fs::read_to_string(model_path("quarter-car.toml")).unwrap();
    let i = qc.find("[[damper]]").unwrap();
    let text = qc[..i].replacen(
        "inputs = [\"road\"]",
        "inputs = [\"road\"]\ndissipation = \"1/2*cs*(body' - wheel')^2\"",
        1,
    );
    let a = toml(&text);
    let b = run(Model::from_path(&model_path("quarter-car.toml")).unwrap());
    assert_eq!(a.damping.matrix, b.damping.matrix);
    assert_eq!(a.damping.class, DampingClass::NonClassical);
}

#[test]
fn damping_errors_name_the_field() {
    let bad = |from: &str, to: &str, want: &str| {
        let e = match Model::from_toml(&SDOF.replacen(from, to, 1)) {
            Err(e) => e.to_string(),
            Ok(m) => {
                let s = m.assemble().unwrap();
                let modal = ModalAnalysis::new(&s).unwrap();
                Damping::new(&m, &s, &modal).unwrap_err().to_string()
            }
        };
        assert!(e.contains(want), "{to}: {e}");
    };
    bad("c = \"8 N*s/m\"", "c = -3", "a damper's value must be ≥ 0");
    bad(
        "rate = { x = 1, base = -1 }",
        "rate = { y = 1 }",
        "unknown coordinate `y`",
    );
    bad(
        "[parameters]",
        "rayleigh = { zeta = [0.1, 0.2], at_hz = [3, 3] }\n[parameters]",
        "two distinct positive frequencies",
    );
    bad(
        "[parameters]",
        "modal_damping = -0.1\n[parameters]",
        "modal_damping = -0.1",
    );
    bad(
        "[parameters]",
        "rayleigh = { alpha = 1 }\n[parameters]",
        "missing key `beta`",
    );
    bad(
        "[parameters]",
        "loss_factor = -1\n[parameters]",
        "loss_factor",
    );
}

#[test]
fn repeated_frequencies_with_a_coupling_damper_are_non_classical() {
    // M = K = I: every C commutes (C M⁻¹K = K M⁻¹C), but the damper between
    // the masses leaves the in-phase mode undamped: the returned modes need
    // not diagonalise C, so the modal test must call it non-classical.
    let text = r#"
coordinates = ["x1", "x2"]
[parameters]
c = 0.3
[[inertia]]
value = 1
velocity = { x1 = 1 }
[[inertia]]
value = 1
velocity = { x2 = 1 }
[[spring]]
value = 1
stretch = { x1 = 1 }
[[spring]]
value = 1
stretch = { x2 = 1 }
[[damper]]
value = "c"
rate = { x1 = 1, x2 = -1 }
"#;
    let r = toml(text);
    assert!(r.damping.commutator < 1e-15, "the commutator cannot see it");
    assert_eq!(r.damping.class, DampingClass::NonClassical);
    let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
    // In phase: λ = ±i (undamped); antiphase: λ² + 2cλ + 1 = 0.
    let zetas: Vec<f64> = d.modes.iter().map(|m| m.damping_ratio.unwrap()).collect();
    assert!(zetas.iter().any(|z| z.abs() < 1e-12), "{zetas:?}");
    assert!(zetas.iter().any(|z| (z - 0.3).abs() < 1e-12), "{zetas:?}");
    // The FRF is infinite at the undamped in-phase resonance, f = 1/(2π).
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    let near = h(&f, (1.0 - 1e-9) / (2.0 * PI)).norm();
    assert!(near > 1e7, "|H| = {near} next to the undamped resonance");
}

/// A damping matrix read from a file damps the model (issue 24: C from a
/// `damping_matrix = { file = … }` or Python's `from_matrices(M, K, C)` was
/// counted by `is_damped` but never assembled, so ζ came out 0): the 2-DOF
/// chain M = diag(2, 1) kg, K = [[3, −1], [−1, 1]]·10³ N/m with C = αM
/// gives every mode ζᵢ = α/(2ωᵢ), and the file form equals the inline one.
#[test]
fn a_damping_matrix_from_a_file_damps_the_model() {
    let alpha = 4.0;
    let tmp = tempfile::tempdir().unwrap();
    let write = |name: &str, rows: [[f64; 2]; 2]| {
        let mut s = String::from("%%MatrixMarket matrix array real general\n2 2\n");
        for j in 0..2 {
            for row in &rows {
                s.push_str(&format!("{:e}\n", row[j]));
            }
        }
        std::fs::write(tmp.path().join(name), s).unwrap();
    };
    write("M.mtx", [[2.0, 0.0], [0.0, 1.0]]);
    write("K.mtx", [[3e3, -1e3], [-1e3, 1e3]]);
    write("C.mtx", [[2.0 * alpha, 0.0], [0.0, alpha]]);
    let files = "coordinates = [\"x1\", \"x2\"]\n\
        mass_matrix = { file = \"M.mtx\" }\n\
        stiffness_matrix = { file = \"K.mtx\" }\n\
        damping_matrix = { file = \"C.mtx\" }\n";
    let inline = "coordinates = [\"x1\", \"x2\"]\n\
        mass_matrix = [[2, 0], [0, 1]]\n\
        stiffness_matrix = [[3e3, -1e3], [-1e3, 1e3]]\n\
        damping_matrix = [[8, 0], [0, 4]]\n";
    let from_file = run(Model::from_toml_in(files, "files", Some(tmp.path())).unwrap());
    let written = toml(inline);
    let (a, b) = (
        DampedAnalysis::new(&from_file.system, &from_file.modal, &from_file.damping).unwrap(),
        DampedAnalysis::new(&written.system, &written.modal, &written.damping).unwrap(),
    );
    // ω² of det(K − ω²M) = 0: 2ω⁴ − 5·10³ω² + 2·10⁶ = 0 ⇒ ω² = 500, 2000.
    for (i, w2) in [500.0_f64, 2000.0].into_iter().enumerate() {
        let zeta = alpha / (2.0 * w2.sqrt());
        assert_rel(
            a.modes[i].damping_ratio.unwrap(),
            zeta,
            1e-12,
            "ζ from the file",
        );
        assert_rel(b.modes[i].damping_ratio.unwrap(), zeta, 1e-12, "ζ inline");
    }
}
