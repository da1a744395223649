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

/// The driving-point receptance of an undamped 2-DOF chain (mass 1 on k1
/// to the ground, mass 2 on k2 to mass 1; m = 1 kg, k1 = k2 = 1 N/m):
/// H11(ω) = (k2 − mω²)/det, det = (k1 + k2 − mω²)(k2 − mω²) − k2², real.
fn h11(w: f64) -> f64 {
    let (k1, k2, m) = (1.0, 1.0, 1.0);
    let det = (k1 + k2 - m * w * w) * (k2 - m * w * w) - k2 * k2;
    (k2 - m * w * w) / det
}

#[test]
fn an_undamped_driving_point_frf_lags_at_each_resonance_and_leads_back_at_its_antiresonance() {
    // Poles at ω² = (3 ∓ √5)/2 (ω = 0.618, 1.618), the zero at ω = 1.
    let w: Vec<f64> = (1..400).map(|i| 0.005 * f64::from(i)).collect();
    let h: Vec<f64> = w.iter().map(|&w| h11(w)).collect();
    let got = undamped_limit_degrees(&h);
    // The limit of light damping, a dashpot c = 1e-4 N·s/m beside each
    // spring: the phase of D22/det D, D = K + iωC − ω²M, unwrapped.
    let damped: Vec<f64> = w
        .iter()
        .map(|&w| {
            let c = 1e-4;
            let (a, b) = (2.0 - w * w, 2.0 * w * c);
            let (d, e) = (1.0 - w * w, w * c);
            // det = (a + ib)(d + ie) − (1 + iwc)² ; num = d + ie.
            let (dr, di) = (
                a * d - b * e - (1.0 - w * w * c * c),
                a * e + b * d - 2.0 * w * c,
            );
            let (nr, ni) = (d, e);
            // num / det
            let (qr, qi) = (nr * dr + ni * di, ni * dr - nr * di);
            qi.atan2(qr).to_degrees()
        })
        .collect();
    let damped = unwrap_degrees(&damped);
    let far = |x: f64| {
        [0.618_034, 1.0, 1.618_034]
            .iter()
            .all(|r| (x - r).abs() > 0.02)
    };
    let mut compared = 0;
    for ((g, d), &x) in got.iter().zip(&damped).zip(&w) {
        if far(x) {
            assert!((g - d).abs() < 1.0, "ω = {x}: {g} vs the damped {d}");
            compared += 1;
        }
    }
    assert!(compared > 350);
    // 0 → −180 (first resonance) → 0 (antiresonance) → −180 (second).
    assert_eq!(
        (got[0], got[150], got[250], got[398]),
        (0.0, -180.0, 0.0, -180.0)
    );
}

#[test]
fn an_undamped_cross_frf_falls_by_180_at_each_pole_and_the_edges_hold() {
    // H21 = k2/det: no zero, two poles: 0 → −180 → −360.
    let h: Vec<f64> = (1..400)
        .map(|i| {
            let w = 0.005 * f64::from(i);
            1.0 / ((2.0 - w * w) * (1.0 - w * w) - 1.0)
        })
        .collect();
    let got = undamped_limit_degrees(&h);
    assert_eq!((got[0], got[200], got[398]), (0.0, -180.0, -360.0));
    // A negative start, NaN and exact zeros.
    let got = undamped_limit_degrees(&[-2.0, f64::NAN, 0.0, -1.0]);
    assert_eq!(got[0], -180.0);
    assert!(got[1].is_nan());
    assert_eq!((got[2], got[3]), (-180.0, -180.0));
    assert_eq!(undamped_limit_degrees(&[0.0, 0.0]), [0.0, 0.0]);
    assert!(undamped_limit_degrees(&[]).is_empty());
}
