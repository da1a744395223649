//! Exact sensitivities ([`beatlab::design::sensitivity`], `Study::sensitivities`)
//! against central differences and closed forms.
//!
//! Central differences: f′ ≈ (f(p + h) − f(p − h))/2h with the relative step
//! h = 10⁻⁴·|p|. Their error is the truncation h²|f‴|/6 plus the rounding
//! ≈ ε·|f|/h; for the smooth rational functions of the parameters here
//! (|f‴| ≈ |f′|/p² in order of magnitude) that is ≈ 1.7·10⁻⁹ + 2·10⁻¹² of
//! the scale |f′|·p ≈ |f|, so each comparison allows 10⁻⁷ of the scale
//! (the eigenvalues' own self-checked accuracy, ≤ 10⁻¹², does not enter at
//! this size). A derivative that is exactly linear in p (a spring value)
//! has no truncation error at all.

mod common;

use beatlab::design::sensitivity::matrix_derivatives;
use beatlab::facade::{
    BeatState, DampingDerivative, EigenvalueState, ModesOptions, SensitivityOptions, Study,
};
use beatlab::model::{ElementKind, Model};
use common::model_path;

/// The relative step of the central differences (module doc).
const STEP: f64 = 1e-4;
/// The allowed error of a central difference, relative to its scale.
const CENTRAL_TOLERANCE: f64 = 1e-7;

fn with(model: &Model, name: &str, value: f64) -> Model {
    let mut m = model.clone();
    m.set_parameter(name, value).unwrap();
    m
}

fn value(model: &Model, name: &str) -> f64 {
    model.parameter_values()[model.parameter_index(name).unwrap()]
}

/// (f(p + h) − f(p − h))/2h of a vector-valued f, h = STEP·|p|.
fn central(model: &Model, name: &str, f: impl Fn(&Model) -> Vec<f64>) -> Vec<f64> {
    let p = value(model, name);
    let h = STEP * p.abs();
    let (up, down) = (f(&with(model, name, p + h)), f(&with(model, name, p - h)));
    up.iter()
        .zip(&down)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

/// Richardson's extrapolation of [`central`]: (4·D(h/2) − D(h))/3, whose
/// truncation is O(h⁴) (≈ 10⁻¹⁷ of the scale at h = 10⁻⁴·p) and rounding
/// ≈ 3·ε·|f|/h; for quantities whose third derivative is large against
/// the first (shapes near a veering), where D(h)'s h²|f‴|/6 is not small.
fn richardson(model: &Model, name: &str, f: impl Fn(&Model) -> Vec<f64>) -> Vec<f64> {
    let p = value(model, name);
    let d = |h: f64| -> Vec<f64> {
        let (up, down) = (f(&with(model, name, p + h)), f(&with(model, name, p - h)));
        up.iter()
            .zip(&down)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect()
    };
    let (big, small) = (d(STEP * p.abs()), d(0.5 * STEP * p.abs()));
    big.iter()
        .zip(&small)
        .map(|(b, s)| (4.0 * s - b) / 3.0)
        .collect()
}

#[track_caller]
fn assert_close(exact: &[f64], fd: &[f64], scale: f64, what: &str) {
    for (i, (a, b)) in exact.iter().zip(fd).enumerate() {
        assert!(
            (a - b).abs() <= CENTRAL_TOLERANCE * scale,
            "{what}[{i}]: exact {a} vs central {b} (scale {scale:e})"
        );
    }
}

fn mk(model: &Model) -> Vec<f64> {
    let (m, k) = model.assemble_with(&model.parameter_values()).unwrap();
    m.as_slice().iter().chain(k.as_slice()).copied().collect()
}

fn eigenvalues(model: &Model) -> Vec<f64> {
    Study::new(model.clone())
        .modes(&ModesOptions::default())
        .unwrap()
        .modes()
        .iter()
        .map(|m| m.eigenvalue)
        .collect()
}

#[test]
fn matrix_derivatives_of_the_paper_match_central_differences() {
    let model = Model::load("paper").unwrap();
    for p in model.parameters() {
        let d = matrix_derivatives(&model, &p.name).unwrap();
        assert_eq!((d.n, d.parameter.as_str()), (2, p.name.as_str()));
        assert_eq!(d.damping_state, DampingDerivative::NoViscousDamping);
        assert_eq!(d.damping, vec![0.0; 4]);
        let exact: Vec<f64> = d.mass.iter().chain(&d.stiffness).copied().collect();
        let fd = central(&model, &p.name, mk);
        // Scale: the matrices' own size per unit of p.
        let scale = mk(&model).iter().fold(0.0f64, |m, x| m.max(x.abs())) / p.value_si;
        assert_close(&exact, &fd, scale, &p.name);
    }
    // Closed forms: ∂K/∂c3 = h hᵀ with h = (1, 1/2); ∂M/∂m3 = g gᵀ + (g gᵀ)/2 of
    // the translation and the rotation (R cancels); ∂M/∂R = 0 exactly in
    // mathematics (m3R²/2 · (1/R)² = m3/2), to rounding here.
    let c3 = matrix_derivatives(&model, "c3").unwrap();
    assert_eq!(c3.stiffness, vec![1.0, 0.5, 0.5, 0.25]);
    assert_eq!(c3.mass, vec![0.0; 4]);
    let m3 = matrix_derivatives(&model, "m3").unwrap();
    for (a, b) in m3.mass.iter().zip([1.5, 0.75, 0.75, 0.375]) {
        assert!((a - b).abs() <= 4.0 * f64::EPSILON, "∂M/∂m3: {a} vs {b}");
    }
    let r = matrix_derivatives(&model, "R").unwrap();
    assert!(
        r.mass
            .iter()
            .all(|x| x.abs() <= 64.0 * f64::EPSILON * 8.0 / 0.4),
        "∂M/∂R = {:?}",
        r.mass
    );
}

#[test]
fn an_unknown_parameter_is_refused_with_the_closest_name() {
    let model = Model::load("paper").unwrap();
    let e = matrix_derivatives(&model, "c4").unwrap_err().to_string();
    assert!(e.contains("c4") && e.contains("c1"), "{e}");
    let e = Study::new(model)
        .sensitivities(&SensitivityOptions {
            parameters: vec!["m4".into()],
            ..Default::default()
        })
        .unwrap_err()
        .to_string();
    assert!(e.contains("m4"), "{e}");
}

#[test]
fn eigenvalue_frequency_and_beat_derivatives_of_the_paper_match_central_differences() {
    let model = Model::load("paper").unwrap();
    let s = Study::new(model.clone())
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    assert_eq!(s.parameters.len(), 7);
    let tb = s.beat_period_s.unwrap();
    for ps in &s.parameters {
        let p = ps.value_si;
        let exact: Vec<f64> = ps
            .modes
            .iter()
            .map(|m| m.eigenvalue_rad2_s2_per_si)
            .collect();
        let fd = central(&model, &ps.parameter, eigenvalues);
        let scale = s.modes.last().unwrap().eigenvalue_rad2_s2 / p;
        assert_close(&exact, &fd, scale, &format!("∂λ/∂{}", ps.parameter));
        let f = |m: &Model| -> Vec<f64> {
            let r = Study::new(m.clone())
                .modes(&ModesOptions::default())
                .unwrap();
            let mut v: Vec<f64> = r.modes().iter().map(|m| m.frequency_hz).collect();
            v.push(r.beat_period_s.unwrap());
            v
        };
        let fd = central(&model, &ps.parameter, f);
        let mut exact: Vec<f64> = ps
            .modes
            .iter()
            .map(|m| m.frequency_hz_per_si.unwrap())
            .collect();
        assert_eq!(ps.beat_period.state, BeatState::Differentiable);
        assert_eq!(ps.beat_period.modes, Some([1, 2]));
        exact.push(ps.beat_period.beat_period_s_per_si.unwrap());
        let fscale = s.modes.last().unwrap().frequency_hz / p;
        assert_close(
            &exact[..2],
            &fd[..2],
            fscale,
            &format!("∂f/∂{}", ps.parameter),
        );
        assert_close(
            &exact[2..],
            &fd[2..],
            tb / p,
            &format!("∂T_b/∂{}", ps.parameter),
        );
        for m in &ps.modes {
            assert_eq!(m.state, EigenvalueState::Distinct);
            let f = s.modes[m.mode - 1].frequency_hz;
            let normalized = m.frequency_normalized.unwrap();
            assert!((normalized - p / f * m.frequency_hz_per_si.unwrap()).abs() <= 1e-15);
        }
    }
    // R has no effect on any frequency (it cancels from the rolling body).
    let r = s.parameters.iter().find(|p| p.parameter == "R").unwrap();
    assert!(r
        .modes
        .iter()
        .all(|m| m.eigenvalue_rad2_s2_per_si.abs() < 1e-9));
}

/// m q̈ + k q = 0: ω = √(k/m), ∂ω/∂k = 1/(2√(km)), ∂ω/∂m = −ω/(2m).
#[test]
fn the_oscillator_has_its_closed_form_derivatives() {
    let (m, k) = (2.5f64, 400.0f64);
    let model = Model::new("sdof", &["x"])
        .unwrap()
        .with_parameter("m", &m.to_string())
        .unwrap()
        .with_parameter("k", &k.to_string())
        .unwrap()
        .with_element(ElementKind::Inertia, "m", "m", &[("x", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "k", "k", &[("x", "1")])
        .unwrap();
    let s = Study::new(model)
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    let w = (k / m).sqrt();
    let dk = s.parameters[1].modes[0].omega_rad_s_per_si.unwrap();
    let dm = s.parameters[0].modes[0].omega_rad_s_per_si.unwrap();
    common::assert_rel(
        dk,
        1.0 / (2.0 * (k * m).sqrt()),
        4.0 * f64::EPSILON,
        "∂ω/∂k",
    );
    common::assert_rel(dm, -w / (2.0 * m), 4.0 * f64::EPSILON, "∂ω/∂m");
    // Normalised: ½ and −½.
    common::assert_rel(
        s.parameters[1].modes[0].frequency_normalized.unwrap(),
        0.5,
        1e-14,
        "k/f ∂f/∂k",
    );
    common::assert_rel(
        s.parameters[0].modes[0].frequency_normalized.unwrap(),
        -0.5,
        1e-14,
        "m/f ∂f/∂m",
    );
    assert_eq!(s.parameters[0].beat_period.state, BeatState::NoPair);
}

/// The pendulum pushed by F about its solved equilibrium th* = atan(F/mg):
/// ω = √(G/L), G = √(g² + (F/m)²), so ∂ω/∂F = F/(m²·G) / (2ωL); the energy
/// model's K moves with q*, which the exact derivative must follow.
#[test]
fn a_solved_equilibrium_moves_with_the_parameter() {
    let model = Model::load(model_path("pendulum-pushed.toml").to_str().unwrap()).unwrap();
    let (m, l, g, f) = (1.0f64, 1.0f64, 9.81f64, 5.0f64);
    let big_g = (g * g + (f / m) * (f / m)).sqrt();
    let w = (big_g / l).sqrt();
    let s = Study::new(model.clone())
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    let by = |n: &str| s.parameters.iter().find(|p| p.parameter == n).unwrap();
    let df = by("F").modes[0].omega_rad_s_per_si.unwrap();
    common::assert_rel(df, f / (m * m * big_g) / (2.0 * w * l), 1e-12, "∂ω/∂F");
    for ps in &s.parameters {
        let exact = [ps.modes[0].eigenvalue_rad2_s2_per_si];
        let fd = central(&model, &ps.parameter, eigenvalues);
        let scale = s.modes[0].eigenvalue_rad2_s2 / ps.value_si;
        assert_close(
            &exact,
            &fd,
            scale,
            &format!("pendulum-pushed ∂λ/∂{}", ps.parameter),
        );
    }
    // The matrices themselves, against central differences of the assembly.
    for p in model.parameters() {
        let d = matrix_derivatives(&model, &p.name).unwrap();
        let exact: Vec<f64> = d.mass.iter().chain(&d.stiffness).copied().collect();
        let fd = central(&model, &p.name, mk);
        let scale = mk(&model).iter().fold(0.0f64, |a, x| a.max(x.abs())) / p.value_si;
        assert_close(
            &exact,
            &fd,
            scale,
            &format!("pendulum-pushed ∂(M, K)/∂{}", p.name),
        );
    }
}

/// Energy models about q = 0 (the double pendulum: M depends on q) and the
/// pendulums preset (elements), against central differences.
#[test]
fn energy_models_and_the_pendulums_match_central_differences() {
    for source in [
        model_path("double-pendulum.toml")
            .to_str()
            .unwrap()
            .to_string(),
        model_path("pendulums-energies.toml")
            .to_str()
            .unwrap()
            .to_string(),
        "pendulums".to_string(),
        "chain".to_string(),
    ] {
        let model = Model::load(&source).unwrap();
        let s = Study::new(model.clone())
            .sensitivities(&SensitivityOptions::default())
            .unwrap();
        let top = s.modes.last().unwrap().eigenvalue_rad2_s2;
        for ps in &s.parameters {
            let exact: Vec<f64> = ps
                .modes
                .iter()
                .map(|m| m.eigenvalue_rad2_s2_per_si)
                .collect();
            let fd = central(&model, &ps.parameter, eigenvalues);
            assert_close(
                &exact,
                &fd,
                top / ps.value_si,
                &format!("{source} ∂λ/∂{}", ps.parameter),
            );
            let d = matrix_derivatives(&model, &ps.parameter).unwrap();
            let exact: Vec<f64> = d.mass.iter().chain(&d.stiffness).copied().collect();
            let fd = central(&model, &ps.parameter, mk);
            let scale = mk(&model).iter().fold(0.0f64, |a, x| a.max(x.abs())) / ps.value_si;
            assert_close(
                &exact,
                &fd,
                scale,
                &format!("{source} ∂(M, K)/∂{}", ps.parameter),
            );
        }
    }
}

/// Two identical oscillators (m, k to ground) joined by a spring kc = 0:
/// λ = k/m twice. By hand, Φ_c = I/√m spans the cluster, so the directional
/// derivatives are the eigenvalues of ∂K/∂p / m: for kc, ∂K = [[1, −1],
/// [−1, 1]] → {0, 2/m} (in phase, antiphase: λ = k/m and (k + 2kc)/m);
/// for k (both springs), ∂K = I → {1/m, 1/m}, no split.
#[test]
fn a_repeated_eigenvalue_gets_the_eigenvalues_of_the_restricted_derivative() {
    let m = 2.0;
    let model = Model::new("pair", &["x1", "x2"])
        .unwrap()
        .with_parameter("m", "2")
        .unwrap()
        .with_parameter("k", "800")
        .unwrap()
        .with_parameter("kc", "0")
        .unwrap()
        .with_element(ElementKind::Inertia, "m1", "m", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Inertia, "m2", "m", &[("x2", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "k1", "k", &[("x1", "1")])
        .unwrap()
        .with_element(ElementKind::Spring, "k2", "k", &[("x2", "1")])
        .unwrap()
        .with_element(
            ElementKind::Spring,
            "kc",
            "kc",
            &[("x1", "1"), ("x2", "-1")],
        )
        .unwrap();
    let s = Study::new(model)
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    let kc = &s.parameters[2];
    let d: Vec<f64> = kc
        .modes
        .iter()
        .map(|x| x.eigenvalue_rad2_s2_per_si)
        .collect();
    assert!(
        d[0].abs() <= 1e-15 && (d[1] - 2.0 / m).abs() <= 1e-15,
        "{d:?}"
    );
    for x in &kc.modes {
        assert_eq!(
            x.state,
            EigenvalueState::Cluster {
                modes: vec![1, 2],
                split: true
            }
        );
    }
    assert_eq!(kc.beat_period.state, BeatState::Coalescence);
    assert_eq!(kc.beat_period.beat_period_s_per_si, None);
    let k = &s.parameters[1];
    for x in &k.modes {
        assert!((x.eigenvalue_rad2_s2_per_si - 1.0 / m).abs() <= 1e-15);
        assert_eq!(
            x.state,
            EigenvalueState::Cluster {
                modes: vec![1, 2],
                split: false
            }
        );
    }
}

/// A hardening spring pulled by F: U = ½kx² + ⅓ax³ − Fx, q* solved from
/// kx + ax² = F, λ = (k + 2ax*)/m. Here ∂K/∂q ≠ 0, so the moving
/// equilibrium enters: dx*/dp = −(∂g/∂p)/K with g = kx + ax² − F, i.e.
/// dλ/dF = 2a/(K m), dλ/dk = (1 − 2ax*/K)/m, dλ/da = (2x* − 2ax*²/K)/m.
#[test]
fn the_moving_equilibrium_of_a_hardening_spring_has_its_closed_form() {
    let text = r#"
coordinates = ["x"]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + 1/3*a*x^3 - F*x"
equilibrium = "solve"
[parameters]
m = 1.5
k = 100
a = 50
F = 20
"#;
    let model = Model::from_toml(text).unwrap();
    let (m, k, a) = (1.5f64, 100.0f64, 50.0f64);
    let x = -1.0 + 1.4f64.sqrt(); // x² + 2x − 0.4 = 0
    let stiff = k + 2.0 * a * x;
    let s = Study::new(model.clone())
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    let by = |n: &str| {
        s.parameters
            .iter()
            .find(|p| p.parameter == n)
            .unwrap()
            .modes[0]
            .eigenvalue_rad2_s2_per_si
    };
    common::assert_rel(s.modes[0].eigenvalue_rad2_s2, stiff / m, 1e-13, "λ");
    common::assert_rel(by("F"), 2.0 * a / (stiff * m), 1e-12, "∂λ/∂F");
    common::assert_rel(by("k"), (1.0 - 2.0 * a * x / stiff) / m, 1e-12, "∂λ/∂k");
    common::assert_rel(
        by("a"),
        (2.0 * x - 2.0 * a * x * x / stiff) / m,
        1e-12,
        "∂λ/∂a",
    );
    common::assert_rel(by("m"), -stiff / (m * m), 1e-13, "∂λ/∂m");
    for ps in &s.parameters {
        let fd = central(&model, &ps.parameter, eigenvalues);
        let exact = [ps.modes[0].eigenvalue_rad2_s2_per_si];
        assert_close(
            &exact,
            &fd,
            s.modes[0].eigenvalue_rad2_s2 / ps.value_si,
            &ps.parameter,
        );
    }
}

/// f2/f1 and f2 − f1 of the paper: their derivatives (one definition,
/// `pairs.rs`) against central differences of the ratio and separation.
#[test]
fn ratio_and_separation_derivatives_match_central_differences() {
    use beatlab::design::sensitivity::{
        frequency_ratio, frequency_ratio_derivative, frequency_separation,
        frequency_separation_derivative,
    };
    let model = Model::load("paper").unwrap();
    let s = Study::new(model.clone())
        .sensitivities(&SensitivityOptions::default())
        .unwrap();
    let (f1, f2) = (s.modes[0].frequency_hz, s.modes[1].frequency_hz);
    assert_eq!(frequency_ratio(0.0, f2), None);
    for ps in &s.parameters {
        let (d1, d2) = (
            ps.modes[0].frequency_hz_per_si.unwrap(),
            ps.modes[1].frequency_hz_per_si.unwrap(),
        );
        let exact = [
            frequency_ratio_derivative(f1, f2, d1, d2).unwrap(),
            frequency_separation_derivative(d1, d2),
        ];
        let fd = central(&model, &ps.parameter, |m| {
            let r = Study::new(m.clone())
                .modes(&ModesOptions::default())
                .unwrap();
            let f: Vec<f64> = r.modes().iter().map(|m| m.frequency_hz).collect();
            vec![
                frequency_ratio(f[0], f[1]).unwrap(),
                frequency_separation(f[0], f[1]),
            ]
        });
        assert_close(&exact[..1], &fd[..1], f2 / f1 / ps.value_si, &ps.parameter);
        assert_close(&exact[1..], &fd[1..], f2 / ps.value_si, &ps.parameter);
    }
}

/// The damped quantities of a mode: [Re λ, Im λ, ωₙ, ζ, ω_d] and T_b.
fn damped_values(model: &Model) -> Vec<f64> {
    let r = Study::new(model.clone())
        .modes(&ModesOptions::default())
        .unwrap();
    let a = r.dense().unwrap().damped.clone().unwrap();
    let mut v = Vec::new();
    for m in &a.modes {
        v.extend([
            m.eigenvalue_complex[0],
            m.eigenvalue_complex[1],
            m.natural_omega_rad_s,
            m.damping_ratio.unwrap(),
            m.damped_omega_rad_s,
        ]);
    }
    v.push(a.beat_period_s.unwrap());
    v
}

/// A damped 3-DOF chain (non-classical dampers) and the paper with
/// Rayleigh damping from targets (classical): every damped quantity and
/// the damped T_b against central differences.
#[test]
fn damped_mode_derivatives_match_central_differences() {
    let three = std::fs::read_to_string(model_path("three-mass.toml")).unwrap();
    let three = three.replace(
        "[[inertia]]",
        "[[damper]]\nvalue = \"c\"\nrate = { x1 = 1 }\n[[damper]]\nvalue = \"d\"\nrate = { x2 = -1, x3 = 1 }\n[[inertia]]",
    );
    let three = three.replacen("k4 = \"1200 N/m\"", "k4 = \"1200 N/m\"\nc = 3\nd = 2", 1);
    let damped3 = Model::from_toml(&three).unwrap();
    let paper = Model::load(model_path("paper-damped.toml").to_str().unwrap()).unwrap();
    for (label, model, class) in [
        ("three-mass", damped3, "non-classical"),
        ("paper-damped", paper, "classical"),
    ] {
        let study = Study::new(model.clone());
        let r = study.modes(&ModesOptions::default()).unwrap();
        assert_eq!(r.dense().unwrap().damping.name(), class, "{label}");
        let s = study.sensitivities(&SensitivityOptions::default()).unwrap();
        let base = damped_values(&model);
        for ps in &s.parameters {
            let fd = central(&model, &ps.parameter, damped_values);
            assert_eq!(ps.damped_modes.len() * 5 + 1, fd.len(), "{label}");
            for (i, d) in ps.damped_modes.iter().enumerate() {
                let exact = [
                    d.eigenvalue_complex_per_si[0],
                    d.eigenvalue_complex_per_si[1],
                    d.natural_omega_rad_s_per_si.unwrap(),
                    d.damping_ratio_per_si.unwrap(),
                    d.damped_omega_rad_s_per_si.unwrap(),
                ];
                let w = base[5 * i + 2];
                let what = format!("{label} mode {} ∂/∂{}", d.mode, ps.parameter);
                assert_close(&exact[..3], &fd[5 * i..5 * i + 3], w / ps.value_si, &what);
                assert_close(
                    &exact[3..4],
                    &fd[5 * i + 3..5 * i + 4],
                    base[5 * i + 3] / ps.value_si,
                    &what,
                );
                assert_close(
                    &exact[4..],
                    &fd[5 * i + 4..5 * i + 5],
                    w / ps.value_si,
                    &what,
                );
                let fd_hz = d.damped_frequency_hz_per_si.unwrap() * 2.0 * std::f64::consts::PI;
                assert!((fd_hz - exact[4]).abs() <= 1e-15 * exact[4].abs().max(1e-300));
            }
            assert_eq!(ps.beat_period.state, BeatState::Differentiable, "{label}");
            let tb = *base.last().unwrap();
            assert_close(
                &[ps.beat_period.beat_period_s_per_si.unwrap()],
                &fd[fd.len() - 1..],
                tb / ps.value_si,
                &format!("{label} ∂T_b/∂{}", ps.parameter),
            );
        }
    }
}

/// Nelson's ∂φ/∂p against central differences of the mass-normalised
/// shapes (paper, three-mass, the double pendulum), and the normalisation
/// it keeps: ∂(φᵀMφ)/∂p = 2φᵀM∂φ + φᵀM′φ = 0.
#[test]
fn shape_derivatives_by_nelson_match_central_differences() {
    let shapes = |m: &Model| -> Vec<f64> {
        Study::new(m.clone())
            .modes(&ModesOptions::default())
            .unwrap()
            .modes()
            .iter()
            .flat_map(|x| x.shape_mass_normalized.clone())
            .collect()
    };
    for source in [
        "paper".to_string(),
        model_path("three-mass.toml").to_str().unwrap().to_string(),
        model_path("double-pendulum.toml")
            .to_str()
            .unwrap()
            .to_string(),
    ] {
        let model = Model::load(&source).unwrap();
        let s = Study::new(model.clone())
            .shape_sensitivities(&SensitivityOptions::default())
            .unwrap();
        let scale = s
            .shapes
            .iter()
            .flatten()
            .fold(0.0f64, |a, x| a.max(x.abs()));
        let (m, _) = model.assemble_with(&model.parameter_values()).unwrap();
        for (name, per_mode) in &s.parameters {
            let exact: Vec<f64> = per_mode.iter().flat_map(|d| d.clone().unwrap()).collect();
            let fd = richardson(&model, name, shapes);
            let p = value(&model, name);
            assert_close(&exact, &fd, scale / p, &format!("{source} ∂φ/∂{name}"));
            let dm = matrix_derivatives(&model, name).unwrap().mass;
            let n = model.dof();
            for (phi, d) in s.shapes.iter().zip(per_mode) {
                let d = d.as_ref().unwrap();
                let mphi = m.mul_vec(phi);
                let mut q: f64 = 2.0 * mphi.iter().zip(d).map(|(a, b)| a * b).sum::<f64>();
                for i in 0..n {
                    for j in 0..n {
                        q += phi[i] * dm[i * n + j] * phi[j];
                    }
                }
                assert!(
                    q.abs() <= 1e-12 * scale * scale / p * m.max_abs(),
                    "{source} {name}: {q}"
                );
            }
        }
    }
}

/// The peak of a damped oscillator's receptance, |H|max = 1/(c·√(k/m −
/// c²/4m²)) (at ω*² = k/m − c²/2m²): the envelope theorem's ∂|H|/∂p at
/// ω* against a central difference of that closed form (which moves ω*).
#[test]
fn an_frf_peak_derivative_is_the_envelope_theorem_one() {
    use beatlab::facade::{Frequencies, FrfOptions, Spacing};
    let text = r#"
coordinates = ["x"]
[parameters]
m = 1.5
k = 1000
c = 3
[[inertia]]
value = "m"
velocity = { x = 1 }
[[spring]]
value = "k"
stretch = { x = 1 }
[[damper]]
value = "c"
rate = { x = 1 }
"#;
    let model = Model::from_toml(text).unwrap();
    let peak = |m: f64, k: f64, c: f64| 1.0 / (c * (k / m - c * c / (4.0 * m * m)).sqrt());
    let frf = FrfOptions::new(
        "x",
        &["x".to_string()],
        Frequencies::Range {
            start_hz: 0.5,
            stop_hz: 10.0,
            count: 400,
            spacing: Spacing::Linear,
        },
    );
    let s = Study::new(model).frf_peak_sensitivities(&frf, &[]).unwrap();
    assert_eq!(s.len(), 3);
    let base = [1.5, 1000.0, 3.0];
    common::assert_rel(
        s[0].magnitude,
        peak(base[0], base[1], base[2]),
        1e-9,
        "|H|max",
    );
    for (i, d) in s.iter().enumerate() {
        let h = STEP * base[i];
        let (mut up, mut down) = (base, base);
        up[i] += h;
        down[i] -= h;
        let fd = (peak(up[0], up[1], up[2]) - peak(down[0], down[1], down[2])) / (2.0 * h);
        assert!(
            (d.magnitude_per_si - fd).abs() <= CENTRAL_TOLERANCE * d.magnitude / base[i],
            "∂|H|max/∂{}: {} vs {fd}",
            d.parameter,
            d.magnitude_per_si
        );
    }
}

/// A sparse model (file matrices, a 600-mass chain, plus springs kg on
/// every mass and an extra mass mq on the first): the sparse path's
/// derivatives — the file matrices' are zero, ∂K/∂kg = I so ∂λ/∂kg =
/// φᵀφ, ∂M/∂mq = e₁e₁ᵀ so ∂λ/∂mq = −λφ₁² — against the closed forms on
/// the sparse shapes and central differences of sparse solves.
#[test]
fn a_sparse_model_has_exact_derivatives_on_the_sparse_path() {
    use beatlab::facade::SolverChoice;
    use std::fmt::Write as _;
    let n = 600;
    let dir = tempfile::tempdir().unwrap();
    let mut mm = format!("%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {n}\n");
    let mut kk = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    for i in 1..=n {
        writeln!(mm, "{i} {i} 1").unwrap();
        writeln!(kk, "{i} {i} 2000").unwrap();
        if i < n {
            writeln!(kk, "{} {i} -1000", i + 1).unwrap();
        }
    }
    let mut toml = format!(
        "coordinates = {{ count = {n} }}\nmass_matrix = {{ file = \"M.mtx\" }}\n\
         stiffness_matrix = {{ file = \"K.mtx\" }}\n[parameters]\nkg = 10\nmq = 0.5\n\
         [[inertia]]\nvalue = \"mq\"\nvelocity = {{ q1 = 1 }}\n"
    );
    for i in 1..=n {
        write!(
            toml,
            "\n[[spring]]\nvalue = \"kg\"\nstretch = {{ q{i} = 1 }}\n"
        )
        .unwrap();
    }
    std::fs::write(dir.path().join("M.mtx"), mm).unwrap();
    std::fs::write(dir.path().join("K.mtx"), kk).unwrap();
    let path = dir.path().join("chain.toml");
    std::fs::write(&path, toml).unwrap();
    let model = Model::load(path.to_str().unwrap()).unwrap();
    let options = ModesOptions {
        count: Some(3),
        solver: SolverChoice::Sparse,
        ..Default::default()
    };
    let r = Study::new(model.clone()).modes(&options).unwrap();
    let s = Study::new(model.clone())
        .sensitivities(&SensitivityOptions {
            count: Some(3),
            solver: SolverChoice::Sparse,
            ..Default::default()
        })
        .unwrap();
    assert_eq!(s.path, "sparse");
    for (i, m) in r.modes().iter().enumerate() {
        let phi = &m.shape_mass_normalized;
        let dkg = phi.iter().map(|x| x * x).sum::<f64>();
        let dmq = -m.eigenvalue * phi[0] * phi[0];
        let got = [
            s.parameters[0].modes[i].eigenvalue_rad2_s2_per_si,
            s.parameters[1].modes[i].eigenvalue_rad2_s2_per_si,
        ];
        assert!(
            (got[0] - dkg).abs() <= 1e-12 * dkg,
            "∂λ{}/∂kg: {} vs {dkg}",
            i + 1,
            got[0]
        );
        assert!(
            (got[1] - dmq).abs() <= 1e-12 * m.eigenvalue,
            "∂λ{}/∂mq: {} vs {dmq}",
            i + 1,
            got[1]
        );
    }
    let sparse_eigenvalues = |m: &Model| -> Vec<f64> {
        Study::new(m.clone())
            .modes(&options)
            .unwrap()
            .modes()
            .iter()
            .map(|x| x.eigenvalue)
            .collect()
    };
    for ps in &s.parameters {
        let exact: Vec<f64> = ps
            .modes
            .iter()
            .map(|m| m.eigenvalue_rad2_s2_per_si)
            .collect();
        let fd = central(&model, &ps.parameter, sparse_eigenvalues);
        let top = s.modes.last().unwrap().eigenvalue_rad2_s2;
        assert_close(
            &exact,
            &fd,
            top / ps.value_si,
            &format!("sparse ∂λ/∂{}", ps.parameter),
        );
    }
    // The dense matrices are not formed for it: refused past MAX_DENSE_DOF only.
    assert_eq!(matrix_derivatives(&model, "kg").unwrap().n, n);
}
