//! Moved from `crates/beatlab/src/facade/frf.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! [`Study::frf`] against closed forms: the SDOF receptance
//! H(ω) = 1/(k − mω² + icω), the 2-DOF receptance (K − ω²M + iωC)⁻¹ e₁ on
//! the direct (non-classical) and the modal (undamped) path, and the errors
//! tagged with the option that caused them.

use crate::unit::facade_test_models::{study, SDOF};
use beatlab::__internals::facade::frf::*;
use beatlab::error::{Error, OptionError};
use beatlab::facade::Study;
use beatlab::model::Model;
use std::f64::consts::PI;

/// Two masses m1 = 1 kg, m2 = 2 kg; k1 = 1000 N/m to the ground, k2 = 500
/// N/m between them; `damper` adds c1 = 2 N·s/m on x1 alone (not
/// proportional: the direct path).
fn two_dof(damper: bool) -> Study {
    let mut text = String::from(
        r#"
coordinates = ["x1", "x2"]
[parameters]
m1 = "1 kg"
m2 = "2 kg"
k1 = "1000 N/m"
k2 = "500 N/m"
c1 = "2 N*s/m"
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
"#,
    );
    if damper {
        text.push_str("[[damper]]\nvalue = \"c1\"\nrate = { x1 = 1 }\n");
    }
    Study::new(Model::from_toml(&text).unwrap())
}

fn div(a: (f64, f64), b: (f64, f64)) -> Complex {
    let d = b.0 * b.0 + b.1 * b.1;
    Complex {
        re: (a.0 * b.0 + a.1 * b.1) / d,
        im: (a.1 * b.0 - a.0 * b.1) / d,
    }
}

fn close(got: Complex, want: Complex, tol: f64, what: &str) {
    let err = Complex {
        re: got.re - want.re,
        im: got.im - want.im,
    }
    .norm();
    assert!(
        err <= tol * want.norm(),
        "{what}: H = {got:?}, closed form {want:?}"
    );
}

#[test]
fn sdof_receptance_is_one_over_k_minus_m_omega2_plus_i_c_omega() {
    let study = study(SDOF);
    let freqs = vec![0.0, 0.5, 3.1831, 7.0, 40.0];
    let r = study
        .frf(&FrfOptions::new(
            "x",
            &["x".to_string()],
            Frequencies::List(freqs.clone()),
        ))
        .unwrap();
    assert_eq!(r.names, ["x"]);
    assert_eq!(r.frequencies_hz, freqs);
    assert_eq!(r.summary.frequencies.spacing, Spacing::Explicit);
    for (f, h) in freqs.iter().zip(&r.values[0]) {
        let w = 2.0 * PI * f;
        let want = div((1.0, 0.0), (800.0 - 2.0 * w * w, 8.0 * w));
        close(*h, want, 1e-13, &format!("{f} Hz"));
    }
    // The peak of |H|: ω_peak = ωₙ√(1 − 2ζ²), ωₙ = 20 rad/s, ζ = 0.1.
    let grid = study
        .frf(&FrfOptions::new(
            "x",
            &["x".to_string()],
            Frequencies::Range {
                start_hz: 0.1,
                stop_hz: 10.0,
                count: 500,
                spacing: Spacing::Linear,
            },
        ))
        .unwrap();
    let peak = grid.summary.peaks[0].frequency_hz;
    let want = 20.0 * (1.0f64 - 2.0 * 0.01).sqrt() / (2.0 * PI);
    assert!(
        (peak - want).abs() < 1e-7 * want,
        "peak {peak} Hz, want {want}"
    );
}

#[test]
fn two_dof_receptance_is_the_inverse_dynamic_stiffness_on_both_paths() {
    for damper in [true, false] {
        let study = two_dof(damper);
        let freqs = vec![0.0, 1.0, 3.3, 5.0, 9.0, 25.0];
        let outputs = ["x1".to_string(), "x2".to_string()];
        let r = study
            .frf(&FrfOptions::new(
                "x1",
                &outputs,
                Frequencies::List(freqs.clone()),
            ))
            .unwrap();
        let path = if damper {
            FrfPath::Direct
        } else {
            FrfPath::Modal
        };
        assert_eq!(r.summary.path, path);
        let c = if damper { 2.0 } else { 0.0 };
        for (i, f) in freqs.iter().enumerate() {
            let w = 2.0 * PI * f;
            // Z = K − ω²M + iωC; H = Z⁻¹e₁ = (Z22, −Z21)/det Z.
            let z11 = (1500.0 - w * w, c * w);
            let z22 = 500.0 - 2.0 * w * w;
            let det = (z11.0 * z22 - 500.0 * 500.0, z11.1 * z22);
            close(r.values[0][i], div((z22, 0.0), det), 1e-12, "H11");
            close(r.values[1][i], div((500.0, 0.0), det), 1e-12, "H21");
        }
    }
}

#[test]
fn errors_name_the_option_that_caused_them() {
    let study = two_dof(true);
    let tag = |o: &FrfOptions| match study.frf(o) {
        Err(Error::Options(OptionError::Invalid { option, .. })) => option,
        other => panic!("{other:?}"),
    };
    let list = || Frequencies::List(vec![1.0]);
    assert_eq!(tag(&FrfOptions::new("x9", &["x1".into()], list())), "input");
    assert_eq!(
        tag(&FrfOptions::new("x1", &["x7".into()], list())),
        "outputs"
    );
    assert_eq!(tag(&FrfOptions::new("x1", &[], list())), "outputs");
    for bad in [vec![], vec![1.0, -2.0], vec![f64::NAN]] {
        let o = FrfOptions::new("x1", &["x1".into()], Frequencies::List(bad));
        assert_eq!(tag(&o), "frequencies");
    }
    let range = Frequencies::Range {
        start_hz: 0.0,
        stop_hz: 5.0,
        count: 10,
        spacing: Spacing::Log,
    };
    assert_eq!(
        tag(&FrfOptions::new("x1", &["x1".into()], range)),
        "frequencies"
    );
}

#[test]
fn complex_norm_and_arg_are_hypot_and_atan2() {
    let z = Complex { re: -3.0, im: 4.0 };
    assert_eq!(z.norm(), 5.0);
    assert_eq!(z.arg(), 4f64.atan2(-3.0));
    let huge = Complex {
        re: 3e300,
        im: 4e300,
    };
    assert_eq!(huge.norm(), 5e300);
    assert_eq!(
        serde_json::to_string(&z).unwrap(),
        r#"{"re":-3.0,"im":4.0}"#
    );
}
