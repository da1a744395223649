//! Moved from `crates/beatlab-plot/src/phase.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::phase::*;

/// Wraps into (−180°, 180°] as `atan2` does.
fn wrap(p: f64) -> f64 {
    let r = p.to_radians();
    r.sin().atan2(r.cos()).to_degrees()
}

#[test]
fn a_phase_falling_through_minus_180_becomes_continuous() {
    // A 2-DOF receptance: 0° down to −360°, sampled every 7.5°.
    let truth: Vec<f64> = (0..=48).map(|i| -7.5 * f64::from(i)).collect();
    let wrapped: Vec<f64> = truth.iter().map(|&p| wrap(p)).collect();
    assert!(wrapped.windows(2).any(|w| (w[1] - w[0]).abs() > 300.0));
    let got = unwrap_degrees(&wrapped);
    for (g, t) in got.iter().zip(&truth) {
        assert!((g - t).abs() < 1e-9, "{g} vs {t}");
    }
}

#[test]
fn rising_phases_multiple_turns_and_the_jump_rule() {
    // Rising through +180° three times.
    let truth: Vec<f64> = (0..200).map(|i| 170.0 + 5.5 * f64::from(i)).collect();
    let wrapped: Vec<f64> = truth.iter().map(|&p| wrap(p)).collect();
    let got = unwrap_degrees(&wrapped);
    for (g, t) in got.iter().zip(&truth) {
        assert!((g - t).abs() < 1e-9, "{g} vs {t}");
    }
    // Steps of at most 180° are real changes, a bigger one is a wrap.
    assert_eq!(unwrap_degrees(&[0.0, 180.0, 0.0]), [0.0, 180.0, 0.0]);
    assert_eq!(unwrap_degrees(&[170.0, -170.0]), [170.0, 190.0]);
    assert_eq!(
        unwrap_degrees(&[-179.0, 179.0, -179.0]),
        [-179.0, -181.0, -179.0]
    );
    // Non-finite values pass through without breaking the chain.
    let got = unwrap_degrees(&[170.0, f64::NAN, -170.0]);
    assert!(got[1].is_nan());
    assert_eq!((got[0], got[2]), (170.0, 190.0));
    assert!(unwrap_degrees(&[]).is_empty());
}
