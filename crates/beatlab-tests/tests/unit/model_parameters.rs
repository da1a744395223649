//! Moved from `crates/beatlab/src/model/parameters.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::model::preset;
use std::f64::consts::PI;

fn value(m: &beatlab::model::Model, name: &str) -> f64 {
    m.parameter_values()[m.parameter_index(name).unwrap()]
}

#[test]
fn overrides_take_imperial_units_and_convert_into_the_parameter_count() {
    let mut m = preset("paper")
        .unwrap()
        .with_parameter("w", "10 rad/s")
        .unwrap()
        .with_parameter("f", "3 Hz")
        .unwrap()
        .with_parameter("bare", "5")
        .unwrap();
    m.apply_override("c1=25 lbf/in").unwrap();
    let lbf_in = 0.45359237 * 9.80665 / 0.0254;
    assert!((value(&m, "c1") - 25.0 * lbf_in).abs() <= 4.0 * f64::EPSILON * 25.0 * lbf_in);
    // Into the parameter's own count: rad/s, or Hz.
    m.apply_override("w=600 rpm").unwrap();
    assert!((value(&m, "w") - 20.0 * PI).abs() < 1e-12);
    m.apply_override("w=3 Hz").unwrap();
    assert!((value(&m, "w") - 6.0 * PI).abs() < 1e-12);
    m.apply_override("f=2 rad/s").unwrap();
    assert!((value(&m, "f") - 1.0 / PI).abs() < 1e-15);
    m.apply_override("f=120 rpm").unwrap();
    assert_eq!(value(&m, "f"), 2.0);
    // As written when the count agrees or no angle is involved.
    m.apply_override("w=7 rad/s").unwrap();
    assert_eq!(value(&m, "w"), 7.0);
    m.apply_override("bare=2 deg").unwrap();
    assert_eq!(value(&m, "bare"), 2.0 * PI / 180.0);
    // Turns on a parameter that never said how it counts: refused.
    let e = m.apply_override("bare=600 rpm").unwrap_err().to_string();
    assert!(
        e.contains("bare=600 rpm") && e.contains("turns (Hz, rpm, cpm)"),
        "{e}"
    );
    // The dimension is still checked.
    let e = m.apply_override("c1=3 lb").unwrap_err().to_string();
    assert!(
        e.contains("a mass (kg)") && e.contains("a stiffness (N/m)"),
        "{e}"
    );
}
