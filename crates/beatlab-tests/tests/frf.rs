//! Frequency response against closed forms: SDOF receptance, mobility and
//! accelerance, the half-power bandwidth, base transmissibility, the tuned
//! mass absorber, rigid-body limits at 0 Hz, the direct (non-classical)
//! path against a 2 × 2 solve.

mod common;

use beatlab::damping::DampingClass;
use beatlab::frf::{Excitation, Frf, FrfKind, FrfNames, FrfSummary};
use beatlab::model::Model;
use beatlab::study::Spacing;
use common::assert_rel;
use common::damped::*;
use common::model_path;
use faer::c64;
use std::f64::consts::PI;

/// The summary of `f` (a force on coordinate 0, output `name`) on `freqs`.
fn summary(f: &Frf, r: &Run, name: &str, freqs: &[f64]) -> FrfSummary {
    let values = f.compute(freqs);
    let names = [name.to_string()];
    let grid = FrfNames {
        model: "test",
        input: name,
        outputs: &names,
        excitation: Excitation::Force(0),
        spacing: Spacing::Linear,
    };
    FrfSummary::new(f, &grid, r.damping.class, freqs, &values)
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
fn half_power_bandwidth_of_the_mobility_is_exactly_two_zeta_fn() {
    // Velocity response: peak exactly at fₙ, half-power points exactly
    // fₙ(√(1 + ζ²) ∓ ζ), so f₂ − f₁ = 2ζfₙ.
    let r = toml(SDOF);
    let f = frf(&r, Excitation::Force(0), FrfKind::Mobility);
    let freqs = beatlab::frf::frequency_grid(0.5, 8.0, 301, Spacing::Linear).unwrap();
    let s = summary(&f, &r, "x", &freqs);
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
    let s = summary(&f, &r, "x", &freqs);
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

/// A primary m1 = 10 kg, k1 = 4000 N/m with an absorber m2 = 0.5 kg,
/// k2 = 200 N/m tuned to √(k1/m1) = √(k2/m2) = 20 rad/s, with
/// `parameters` and `elements` (TOML lines) appended to its tables.
fn absorber(parameters: &str, elements: &str) -> String {
    format!(
        r#"
coordinates = ["x1", "x2"]
[parameters]
m1 = 10
k1 = 4000
m2 = 0.5
k2 = 200
{parameters}
[[inertia]]
value = "m1"
velocity = {{ x1 = 1 }}
[[inertia]]
value = "m2"
velocity = {{ x2 = 1 }}
[[spring]]
value = "k1"
stretch = {{ x1 = 1 }}
[[spring]]
value = "k2"
stretch = {{ x1 = 1, x2 = -1 }}
{elements}
"#
    )
}

#[test]
fn tuned_mass_absorber() {
    // Primary m1, k1 with an undamped absorber m2, k2 tuned to √(k1/m1):
    // the primary stands still at ωa = √(k2/m2), and the two resonances are
    // the roots of (k1 + k2 − m1ω²)(k2 − m2ω²) − k2² = 0.
    let r = toml(&absorber("", ""));
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    let fa = (200.0f64 / 0.5).sqrt() / (2.0 * PI);
    let freqs = beatlab::frf::frequency_grid(0.5, 6.0, 500, Spacing::Linear).unwrap();
    let s = summary(&f, &r, "x1", &freqs);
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

/// H of outputs `outputs` of `r` at `hz`.
fn at(r: &Run, e: Excitation, kind: FrfKind, outputs: &[usize], hz: f64) -> Vec<c64> {
    let f = Frf::new(&r.system, &r.modal, &r.damping, e, outputs, kind).unwrap();
    assert_eq!(r.damping.class, DampingClass::NonClassical);
    let mut out = vec![c64::new(0.0, 0.0); outputs.len()];
    f.eval(hz, &mut out);
    out
}

#[test]
fn non_classical_rigid_body_limits_at_zero_hz() {
    // A free chain 1 – 2 – 3 (1, 2, 3 kg) with one damper across 1 – 2: the
    // rigid mode is undamped (Cψ = 0), the damping non-classical. At 0 Hz a
    // force on mass 1 accelerates the whole chain at F/6 kg.
    let chain = r#"
coordinates = ["x1", "x2", "x3"]
[parameters]
k = 100
c = 3
[[inertia]]
value = 1
velocity = { x1 = 1 }
[[inertia]]
value = 2
velocity = { x2 = 1 }
[[inertia]]
value = 3
velocity = { x3 = 1 }
[[spring]]
value = "k"
stretch = { x1 = 1, x2 = -1 }
[[spring]]
value = "2*k"
stretch = { x2 = 1, x3 = -1 }
[[damper]]
value = "c"
rate = { x1 = 1, x2 = -1 }
"#;
    let r = toml(chain);
    let force = Excitation::Force(0);
    for v in at(&r, force, FrfKind::Accelerance, &[0, 1, 2], 0.0) {
        assert_complex(v, c64::new(1.0 / 6.0, 0.0), 1e-13, "accelerance at 0 Hz");
    }
    // The limit is that of the direct solve as f → 0.
    for v in at(&r, force, FrfKind::Accelerance, &[0, 1, 2], 1e-5) {
        assert_complex(v, c64::new(1.0 / 6.0, 0.0), 1e-7, "accelerance at 1e-5 Hz");
    }
    for kind in [FrfKind::Receptance, FrfKind::Mobility] {
        for v in at(&r, force, kind, &[0, 1, 2], 0.0) {
            assert_eq!(v, c64::new(f64::INFINITY, 0.0), "{kind:?} at 0 Hz");
        }
    }
    // Mass 1 (2 kg) on a damper to ground (4 N·s/m), mass 2 (3 kg) on a
    // spring to mass 1: a damped rigid-body mode. At 0 Hz both creep at
    // v = F/c: mobility 1/c, accelerance 0, receptance ∞.
    let creep = r#"
coordinates = ["x1", "x2"]
[parameters]
[[inertia]]
value = 2
velocity = { x1 = 1 }
[[inertia]]
value = 3
velocity = { x2 = 1 }
[[spring]]
value = 500
stretch = { x1 = 1, x2 = -1 }
[[damper]]
value = 4
rate = { x1 = 1 }
"#;
    let r = toml(creep);
    for v in at(&r, force, FrfKind::Mobility, &[0, 1], 0.0) {
        assert_complex(v, c64::new(0.25, 0.0), 1e-13, "mobility at 0 Hz");
    }
    for v in at(&r, force, FrfKind::Mobility, &[0, 1], 1e-8) {
        assert_complex(v, c64::new(0.25, 0.0), 1e-6, "mobility at 1e-8 Hz");
    }
    assert_eq!(
        at(&r, force, FrfKind::Accelerance, &[0, 1], 0.0),
        [c64::new(0.0, 0.0); 2]
    );
    for v in at(&r, force, FrfKind::Receptance, &[0, 1], 0.0) {
        assert!(v.re.is_infinite(), "receptance at 0 Hz: {v}");
    }
    // The same on a moving base (the damper to the base): both masses follow
    // a slow base motion exactly, X/U → 1, and their velocity and
    // acceleration per unit base displacement → 0.
    let based = creep
        .replace(
            "coordinates = [\"x1\", \"x2\"]",
            "coordinates = [\"x1\", \"x2\"]\ninputs = [\"u\"]",
        )
        .replace("rate = { x1 = 1 }", "rate = { x1 = 1, u = -1 }");
    let r = toml(&based);
    let base = Excitation::Base(0);
    for v in at(&r, base, FrfKind::Receptance, &[0, 1], 0.0) {
        assert_complex(v, c64::new(1.0, 0.0), 1e-13, "transmissibility at 0 Hz");
    }
    for v in at(&r, base, FrfKind::Receptance, &[0, 1], 1e-8) {
        assert_complex(v, c64::new(1.0, 0.0), 1e-6, "transmissibility at 1e-8 Hz");
    }
    for kind in [FrfKind::Mobility, FrfKind::Accelerance] {
        for v in at(&r, base, kind, &[0, 1], 0.0) {
            assert!(v.norm() <= 1e-15, "{kind:?} at 0 Hz: {v}");
        }
    }
}

#[test]
fn rayleigh_damping_acts_on_the_stretch_to_the_base() {
    // m on a spring k to the base with C = βK: the dashpot βk is parallel to
    // the spring, so T = (k + iΩβk)/(k − mΩ² + iΩβk) (C_u = βK_u), and a
    // slow base motion is followed exactly.
    let text = r#"
coordinates = ["x"]
inputs = ["base"]
rayleigh = { alpha = 0, beta = 0.01 }
[parameters]
[[inertia]]
value = 2
velocity = { x = 1 }
[[spring]]
value = 800
stretch = { x = 1, base = -1 }
"#;
    let r = toml(text);
    let f = frf(&r, Excitation::Base(0), FrfKind::Receptance);
    for hz in [0.0, 1.0, 20.0 / (2.0 * PI), 10.0] {
        let w = 2.0 * PI * hz;
        let num = c64::new(800.0, w * 8.0);
        let want = num / (num - 2.0 * w * w);
        assert_complex(h(&f, hz), want, 1e-13, &format!("T at {hz} Hz"));
    }
}

// ---- issue 24 (item 5): H at frequencies where Ω² or |Z|² overflows ----

/// H of outputs `outputs` for a force on coordinate 0 at `hz` (any damping).
fn force_h(r: &Run, kind: FrfKind, outputs: &[usize], hz: f64) -> Vec<c64> {
    let f = Frf::new(
        &r.system,
        &r.modal,
        &r.damping,
        Excitation::Force(0),
        outputs,
        kind,
    )
    .unwrap();
    let mut out = vec![c64::new(0.0, 0.0); outputs.len()];
    f.eval(hz, &mut out);
    out
}

#[test]
fn high_frequency_limits_of_the_modal_path_are_the_inverse_mass() {
    // paper: M = [[14, 6], [6, 6]] kg, M⁻¹ = [[6, −6], [−6, 14]]/48. As
    // Ω → ∞: accelerance → M⁻¹, mobility → −iM⁻¹/Ω, receptance → −M⁻¹/Ω²
    // (corrections O(|K|/(|M|Ω²)), below 1e-150 here). Before the scaled
    // evaluation: accelerance inf from 1e77 Hz, receptance 0 from 1e77 Hz
    // and inf from 1e154 Hz.
    let r = run(Model::load("paper").unwrap());
    let minv = [6.0 / 48.0, -6.0 / 48.0];
    for hz in [1e77, 1e100, 1e154, 1e200, 1e300, 2.8e307] {
        let w = 2.0 * PI * hz;
        let acc = force_h(&r, FrfKind::Accelerance, &[0, 1], hz);
        for (j, a) in acc.iter().enumerate() {
            assert_complex(
                *a,
                c64::new(minv[j], 0.0),
                1e-12,
                &format!("accelerance {j} at {hz:e} Hz"),
            );
        }
        // −iM⁻¹/Ω is a normal double up to ~1e306 Hz.
        if hz < 1e305 {
            let mob = force_h(&r, FrfKind::Mobility, &[0, 1], hz);
            for (j, v) in mob.iter().enumerate() {
                assert_complex(
                    *v,
                    c64::new(0.0, -minv[j] / w),
                    1e-12,
                    &format!("mobility {j} at {hz:e} Hz"),
                );
            }
        }
        // −M⁻¹/Ω² is a normal double up to ~1e153 Hz; above it underflows.
        if hz < 1e150 {
            let rec = force_h(&r, FrfKind::Receptance, &[0, 1], hz);
            for (j, x) in rec.iter().enumerate() {
                let want = -minv[j] / w / w;
                assert_complex(
                    *x,
                    c64::new(want, 0.0),
                    1e-12,
                    &format!("receptance {j} at {hz:e} Hz"),
                );
            }
        } else {
            let rec = force_h(&r, FrfKind::Receptance, &[0, 1], hz);
            assert!(
                rec.iter().all(|x| x.norm() < 1e-300),
                "receptance at {hz:e} Hz: {rec:?}"
            );
        }
    }
    // A rigid-body mode (free-pair, M = diag(1, 3)): the same limits.
    let r = run(Model::load("free-pair").unwrap());
    for hz in [1e80, 1e200] {
        let acc = force_h(&r, FrfKind::Accelerance, &[0, 1], hz);
        assert_complex(
            acc[0],
            c64::new(1.0, 0.0),
            1e-12,
            &format!("free-pair at {hz:e} Hz"),
        );
        // M⁻¹₂₁ = 0, as a modal sum of two O(1) terms: rounding only.
        assert!(acc[1].norm() <= 8.0 * f64::EPSILON, "{acc:?}");
        let w = 2.0 * PI * hz;
        let rec = force_h(&r, FrfKind::Receptance, &[0], 1e100);
        let w100 = 2.0 * PI * 1e100;
        assert_complex(
            rec[0],
            c64::new(-1.0 / w100 / w100, 0.0),
            1e-12,
            "free-pair receptance",
        );
        let mob = force_h(&r, FrfKind::Mobility, &[0], hz);
        assert_complex(mob[0], c64::new(0.0, -1.0 / w), 1e-12, "free-pair mobility");
    }
}

#[test]
fn high_frequency_limits_of_the_direct_path() {
    // quarter-car (non-classical): accelerance → M⁻¹ + iM⁻¹CM⁻¹/Ω + O(Ω⁻²);
    // body: 1/ms = 0.004 (was 0.0 at 1e80 Hz), wheel: −i·cs/(ms·mu·Ω).
    let r = run(Model::from_path(&model_path("quarter-car.toml")).unwrap());
    assert_eq!(r.damping.class, DampingClass::NonClassical);
    let p = |n: &str| r.model.parameter_values()[r.model.parameter_index(n).unwrap()];
    let (ms, mu, cs) = (p("ms"), p("mu"), p("cs"));
    for hz in [1e80, 1e160, 1e250] {
        let w = 2.0 * PI * hz;
        let acc = force_h(&r, FrfKind::Accelerance, &[0, 1], hz);
        assert_complex(
            acc[0],
            c64::new(1.0 / ms, 0.0),
            1e-12,
            &format!("body at {hz:e} Hz"),
        );
        assert_complex(
            acc[1],
            c64::new(0.0, -cs / (ms * mu * w)),
            1e-12,
            &format!("wheel at {hz:e} Hz"),
        );
    }
    let w = 2.0 * PI * 1e100;
    let rec = force_h(&r, FrfKind::Receptance, &[0], 1e100);
    assert_complex(
        rec[0],
        c64::new(-1.0 / (ms * w * w), 0.0),
        1e-12,
        "body receptance at 1e100 Hz",
    );
}

#[test]
fn a_frequency_whose_omega_overflows_is_refused() {
    let e = beatlab::frf::frequency_grid(1.0, 1e308, 3, Spacing::Linear).unwrap_err();
    assert!(e.to_string().contains("freq"), "{e}");
    assert!(beatlab::frf::frequency_grid(1.0, 2.8e307, 3, Spacing::Linear).is_ok());
}

/// Issue 27: a minimum of a damped |H| is an antiresonance only where the
/// undamped H has a zero. The absorber of `tuned_mass_absorber` with a
/// light damper c2 between the masses: undamped, H₁₁ = (k2 − m2ω²)/det
/// vanishes at ωa = √(k2/m2) (between the peaks: the driving point's zero
/// interlaces them), while H₂₁ = k2/det never does, so the dip of x2
/// between its peaks is a minimum between peaks (no undamped zero).
#[test]
fn damped_minima_are_classified_by_the_undamped_zeros() {
    use beatlab::frf::MinimumKind;
    let r = toml(&absorber(
        "c2 = 0.5",
        "[[damper]]\nvalue = \"c2\"\nrate = { x1 = 1, x2 = -1 }",
    ));
    let freqs = beatlab::frf::frequency_grid(0.5, 6.0, 2000, Spacing::Linear).unwrap();
    let fa = (200.0f64 / 0.5).sqrt() / (2.0 * PI);
    let f = frf(&r, Excitation::Force(0), FrfKind::Receptance);
    let s = summary(&f, &r, "x1", &freqs);
    assert_eq!(s.antiresonances.len(), 1, "{:?}", s.antiresonances);
    let a = &s.antiresonances[0];
    assert_eq!(a.kind, MinimumKind::Antiresonance);
    assert_rel(
        a.undamped_zero_hz.unwrap(),
        fa,
        1e-9,
        "undamped zero √(k2/m2)",
    );
    assert_rel(a.frequency_hz, fa, 1e-2, "the damped minimum near it");
    let g = Frf::new(
        &r.system,
        &r.modal,
        &r.damping,
        Excitation::Force(0),
        &[1],
        FrfKind::Receptance,
    )
    .unwrap();
    let s = summary(&g, &r, "x2", &freqs);
    let p: Vec<f64> = s.peaks.iter().map(|p| p.frequency_hz).collect();
    assert_eq!((p.len(), s.antiresonances.len()), (2, 1), "{s:?}");
    for a in &s.antiresonances {
        assert_eq!(a.kind, MinimumKind::MinimumBetweenPeaks, "{a:?}");
        assert_eq!(a.undamped_zero_hz, None);
        assert!(
            a.frequency_hz > p[0] && a.frequency_hz < p[1],
            "{a:?} {p:?}"
        );
    }
}

#[test]
fn an_isolated_modes_half_power_points_pass_the_symmetry_rule_and_a_lopsided_pair_does_not() {
    use beatlab::frf::extrema::isolated_mode;
    // SDOF receptance: half-power points r² = 1 − 2ζ² ∓ 2ζ√(1 − ζ²), the
    // peak r_p = √(1 − 2ζ²) (in units of fₙ); a lower point exists up to
    // 1 − 2ζ² > 2ζ√(1 − ζ²), ζ < 0.3827; the rule admits them up to
    // ζ = 0.3732 (lopsided by exactly a third there).
    for zeta in [1e-3_f64, 0.01, 0.1, 0.2, 0.3, 0.37] {
        let z2 = zeta * zeta;
        let root = 2.0 * zeta * (1.0 - z2).sqrt();
        let (r1, r2, rp) = (
            (1.0 - 2.0 * z2 - root).sqrt(),
            (1.0 - 2.0 * z2 + root).sqrt(),
            (1.0 - 2.0 * z2).sqrt(),
        );
        assert!(isolated_mode(r1, rp, r2), "ζ = {zeta}: {r1} {rp} {r2}");
    }
    let (z2, root) = (
        0.376_f64 * 0.376,
        2.0 * 0.376 * (1.0 - 0.376_f64 * 0.376).sqrt(),
    );
    let r = |s: f64| (1.0 - 2.0 * z2 + s * root).sqrt();
    assert!(!isolated_mode(r(-1.0), (1.0 - 2.0 * z2).sqrt(), r(1.0)));
    // A zero just above the peak: the upper point close, the lower far.
    assert!(!isolated_mode(2.5, 2.93, 3.01));
    assert!(isolated_mode(0.9, 1.0, 1.1) && !isolated_mode(0.6, 1.0, 1.1));
}
