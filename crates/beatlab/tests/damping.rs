//! Damping and frequency response against closed forms: SDOF receptance,
//! mobility and accelerance, damping ratio, damped frequency, logarithmic
//! decrement, half-power bandwidth; Rayleigh ratios; classical versus
//! non-classical; complex eigenvalues as roots of det(λ²M + λC + K);
//! base-excitation transmissibility; the tuned-mass absorber.

mod common;

use beatlab::damping::{DampedAnalysis, Damping, DampingClass};
use beatlab::frf::{Excitation, Frf, FrfKind, FrfNames, FrfSummary};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::study::Spacing;
use common::{assert_rel, model_path};
use faer::c64;
use std::f64::consts::PI;

struct Run {
    model: Model,
    system: beatlab::model::System,
    modal: ModalAnalysis,
    damping: Damping,
}

fn run(model: Model) -> Run {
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

fn toml(text: &str) -> Run {
    run(Model::from_toml(text).unwrap())
}

const SDOF: &str = include_str!("fixtures/sdof.toml");

/// (m, k, c) of SDOF: ωₙ = 20 rad/s, ζ = c/(2√(km)) = 0.1.
const M: f64 = 2.0;
const K: f64 = 800.0;
const C: f64 = 8.0;

fn frf(r: &Run, excitation: Excitation, kind: FrfKind) -> Frf {
    Frf::new(&r.system, &r.modal, &r.damping, excitation, &[0], kind).unwrap()
}

fn h(f: &Frf, hz: f64) -> c64 {
    let mut out = [c64::new(0.0, 0.0)];
    f.eval(hz, &mut out);
    out[0]
}

#[track_caller]
fn assert_complex(a: c64, b: c64, rel: f64, what: &str) {
    assert!((a - b).norm() <= rel * b.norm(), "{what}: {a} vs {b}");
}

#[test]
fn sdof_receptance_mobility_accelerance() {
    let r = toml(SDOF);
    assert_eq!(r.damping.class, DampingClass::Classical);
    for (kind, p) in [
        (FrfKind::Receptance, 0),
        (FrfKind::Mobility, 1),
        (FrfKind::Accelerance, 2),
    ] {
        let f = frf(&r, Excitation::Force(0), kind);
        for hz in [0.0, 0.5, 3.1831, 7.0, 40.0] {
            let w = 2.0 * PI * hz;
            let recept = c64::new(1.0, 0.0) / c64::new(K - M * w * w, C * w);
            let want = recept * c64::new(0.0, w).powi(p);
            if want.norm() == 0.0 {
                assert_eq!(h(&f, hz).norm(), 0.0);
            } else {
                assert_complex(h(&f, hz), want, 1e-13, &format!("{kind:?} at {hz} Hz"));
            }
        }
    }
}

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
fn half_power_bandwidth_of_the_mobility_is_exactly_two_zeta_fn() {
    // Velocity response: peak exactly at fₙ, half-power points exactly
    // fₙ(√(1 + ζ²) ∓ ζ), so f₂ − f₁ = 2ζfₙ.
    let r = toml(SDOF);
    let f = frf(&r, Excitation::Force(0), FrfKind::Mobility);
    let freqs = beatlab::frf::frequency_grid(0.5, 8.0, 301, Spacing::Linear).unwrap();
    let values = f.compute(&freqs);
    let names = ["x".to_string()];
    let s = FrfSummary::new(
        &f,
        &FrfNames {
            model: "sdof",
            input: "x",
            outputs: &names,
            excitation: Excitation::Force(0),
            spacing: Spacing::Linear,
        },
        r.damping.class,
        &freqs,
        &values,
    );
    assert_eq!(s.peaks.len(), 1);
    let (fnat, zeta) = ((K / M).sqrt() / (2.0 * PI), 0.1);
    let p = &s.peaks[0];
    assert_rel(p.frequency_hz, fnat, 1e-7, "mobility peak at fₙ");
    assert_rel(p.magnitude, 1.0 / C, 1e-13, "|H| = 1/c at fₙ");
    assert_rel(
        p.half_power_bandwidth_hz.unwrap(),
        2.0 * zeta * fnat,
        1e-10,
        "bandwidth",
    );
    assert_rel(p.damping_ratio_estimate.unwrap(), zeta, 1e-7, "ζ estimate");
    // The receptance peak is at fₙ√(1 − 2ζ²).
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    let values = f.compute(&freqs);
    let s = FrfSummary::new(
        &f,
        &FrfNames {
            model: "sdof",
            input: "x",
            outputs: &names,
            excitation: Excitation::Force(0),
            spacing: Spacing::Linear,
        },
        r.damping.class,
        &freqs,
        &values,
    );
    assert_rel(
        s.peaks[0].frequency_hz,
        fnat * (1.0 - 2.0 * zeta * zeta).sqrt(),
        1e-7,
        "receptance peak",
    );
}

#[test]
fn base_excitation_transmissibility() {
    let r = toml(SDOF);
    let f = frf(&r, Excitation::Base(0), FrfKind::Receptance);
    for hz in [0.0, 1.0, 3.183, 4.5, 20.0] {
        let w = 2.0 * PI * hz;
        let want = c64::new(K, C * w) / c64::new(K - M * w * w, C * w);
        assert_complex(h(&f, hz), want, 1e-13, &format!("T at {hz} Hz"));
    }
    // Above √2·fₙ the base motion is attenuated.
    let fnat = (K / M).sqrt() / (2.0 * PI);
    assert!(h(&f, 1.5 * fnat).norm() < 1.0 && h(&f, 1.3 * fnat).norm() > 1.0);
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
        assert!(m.shape_complex.is_some());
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
fn tuned_mass_absorber() {
    // Primary m1, k1 with an undamped absorber m2, k2 tuned to √(k1/m1):
    // the primary stands still at ωa = √(k2/m2), and the two resonances are
    // the roots of (k1 + k2 − m1ω²)(k2 − m2ω²) − k2² = 0.
    let text = r#"
coordinates = ["x1", "x2"]
[parameters]
m1 = 10
k1 = 4000
m2 = 0.5
k2 = 200
[[inertia]]
value = "m1"
velocity = { x1 = 1 }
[[inertia]]
value = "m2"
velocity = { x2 = 1 }
[[spring]]
value = "k1"
stretch = { x1 = 1 }
[[spring]]
value = "k2"
stretch = { x1 = 1, x2 = -1 }
"#;
    let r = toml(text);
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    let fa = (200.0f64 / 0.5).sqrt() / (2.0 * PI);
    let freqs = beatlab::frf::frequency_grid(0.5, 6.0, 500, Spacing::Linear).unwrap();
    let values = f.compute(&freqs);
    let names = ["x1".to_string()];
    let s = FrfSummary::new(
        &f,
        &FrfNames {
            model: "absorber",
            input: "x1",
            outputs: &names,
            excitation: Excitation::Force(0),
            spacing: Spacing::Linear,
        },
        r.damping.class,
        &freqs,
        &values,
    );
    assert_eq!(s.antiresonances.len(), 1);
    assert_rel(
        s.antiresonances[0].frequency_hz,
        fa,
        1e-9,
        "antiresonance at √(k2/m2)",
    );
    // Resonances: m1·m2·ω⁴ − (m1·k2 + m2·(k1 + k2))·ω² + k1·k2 = 0.
    let (a, b, c): (f64, f64, f64) = (10.0 * 0.5, 10.0 * 200.0 + 0.5 * 4200.0, 4000.0 * 200.0);
    let d = (b * b - 4.0 * a * c).sqrt();
    let want = [((b - d) / (2.0 * a)).sqrt(), ((b + d) / (2.0 * a)).sqrt()];
    assert_eq!(s.peaks.len(), 2);
    for (p, w) in s.peaks.iter().zip(want) {
        assert_rel(p.frequency_hz, w / (2.0 * PI), 1e-12, "absorber resonance");
        assert!(p.magnitude.is_infinite());
    }
    // Exactly at an undamped resonance H is infinite, never NaN.
    let hz = r.modal.modes[0].frequency_hz;
    let v = h(&f, hz);
    assert!(!v.re.is_nan() && !v.im.is_nan());
}

#[test]
fn rigid_body_modes_at_zero_hz_are_infinite_not_nan() {
    let r = run(Model::load("free-pair").unwrap());
    for kind in [FrfKind::Receptance, FrfKind::Mobility, FrfKind::Accelerance] {
        let f = frf(&r, Excitation::Force(0), kind);
        let v = h(&f, 0.0);
        assert!(!v.re.is_nan() && !v.im.is_nan(), "{kind:?}: {v}");
        if kind != FrfKind::Accelerance {
            assert!(v.norm().is_infinite(), "{kind:?}: {v}");
        } else {
            // −Ω²·(−1/(M_total Ω²)) → 1/M_total = 1/4 kg from the rigid
            // mode; the elastic mode's term is 0 at 0 Hz.
            assert_complex(v, c64::new(0.25, 0.0), 1e-14, "accelerance at 0 Hz");
        }
    }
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
fn non_classical_frf_equals_a_direct_two_by_two_solve() {
    let r = run(Model::from_path(&model_path("quarter-car.toml")).unwrap());
    let f = Frf::new(
        &r.system,
        &r.modal,
        &r.damping,
        Excitation::Force(0),
        &[0, 1],
        FrfKind::Accelerance,
    )
    .unwrap();
    let p = |n: &str| r.model.parameter_values()[r.model.parameter_index(n).unwrap()];
    let (ms, mu, ks, cs, kt) = (p("ms"), p("mu"), p("ks"), p("cs"), p("kt"));
    for hz in [0.3, 1.2, 5.0, 10.9, 25.0] {
        let w = 2.0 * PI * hz;
        let a = c64::new(ks - ms * w * w, cs * w);
        let d = c64::new(ks + kt - mu * w * w, cs * w);
        let o = c64::new(-ks, -cs * w);
        let det = a * d - o * o;
        let (x1, x2) = (d / det, -o / det);
        let mut out = [c64::new(0.0, 0.0); 2];
        f.eval(hz, &mut out);
        let acc = -w * w;
        assert_complex(out[0], x1 * acc, 1e-12, &format!("body at {hz} Hz"));
        assert_complex(out[1], x2 * acc, 1e-12, &format!("wheel at {hz} Hz"));
    }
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
fn sweeps_carry_the_damping_ratios() {
    // Rayleigh with fixed α, β: along a c3 sweep ζᵢ = α/(2ωᵢ) + βωᵢ/2 at every point.
    let paper = std::fs::read_to_string(model_path("paper.toml")).unwrap();
    let text = paper.replacen(
        "[parameters]",
        "rayleigh = { alpha = 0.8, beta = 2e-4 }\n[parameters]",
        1,
    );
    let model = Model::from_toml(&text).unwrap();
    let range = beatlab::study::ParamRange::parse("c3=100:20000:9", Spacing::Log, &model).unwrap();
    let sweep = beatlab::study::Sweep::run(&model, &range).unwrap();
    for p in &sweep.points {
        let d = p.damped.as_ref().unwrap();
        assert_eq!(d.damping, DampingClass::Classical);
        for (z, m) in d.damping_ratios.iter().zip(&p.modes) {
            let w = m.omega_rad_s;
            assert_rel(
                z.unwrap(),
                0.8 / (2.0 * w) + 2e-4 * w / 2.0,
                1e-12,
                "ζ along the sweep",
            );
        }
    }
    // Non-classical: each point equals the damped analysis of the model set there.
    let qc = Model::from_path(&model_path("quarter-car.toml")).unwrap();
    let range = beatlab::study::ParamRange::parse("cs=200:3000:4", Spacing::Linear, &qc).unwrap();
    let sweep = beatlab::study::Sweep::run(&qc, &range).unwrap();
    for p in &sweep.points {
        let mut m = qc.clone();
        m.set_parameter("cs", p.value).unwrap();
        let r = run(m);
        let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping).unwrap();
        let got = p.damped.as_ref().unwrap();
        for (a, b) in got.damping_ratios.iter().zip(&d.modes) {
            assert_eq!(*a, b.damping_ratio);
        }
        assert_eq!(got.damped_beat_period_s, d.beat_period_s);
    }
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

#[test]
fn base_motion_of_a_free_body_through_a_damper() {
    // A mass tied to the base by a damper only: a rigid-body mode. At 0 Hz
    // it follows the base exactly (H → 1); at Ω, H = c/(c + iΩm)·… = ic/(ic − mΩ).
    let text = r#"
coordinates = ["x"]
inputs = ["base"]
[parameters]
m = 2
c = 5
[[inertia]]
value = "m"
velocity = { x = 1 }
[[damper]]
value = "c"
rate = { x = 1, base = -1 }
"#;
    let r = toml(text);
    let f = frf(&r, Excitation::Base(0), FrfKind::Receptance);
    for hz in [0.0, 0.1, 1.0, 10.0] {
        let w = 2.0 * PI * hz;
        let want = c64::new(0.0, 5.0) / c64::new(-2.0 * w, 5.0);
        assert_complex(h(&f, hz), want, 1e-14, &format!("H at {hz} Hz"));
    }
}
