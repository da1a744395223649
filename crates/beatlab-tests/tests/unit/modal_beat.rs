//! Moved from `crates/beatlab/src/modal/beat.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::beat::*;
use std::f64::consts::PI;

#[test]
fn beat_formula_and_degeneracy() {
    let b = BeatPeriod::from_eigenvalues([1, 2], 100.0, 121.0);
    assert!((b.beat_period_s.unwrap() - 2.0 * PI).abs() < 1e-14);
    let b = BeatPeriod::from_eigenvalues([1, 2], 100.0, 100.0);
    assert!(b.degenerate && b.beat_period_s.is_none());
    // Just above the threshold: a finite (long) beat.
    let b = BeatPeriod::from_eigenvalues([1, 2], 100.0, 100.0 * (1.0 + 1e-7));
    assert!(!b.degenerate && b.beat_period_s.unwrap() > 1e6);
    let b = BeatPeriod::from_eigenvalues([1, 2], 0.0, 0.0);
    assert!(b.degenerate);
}

#[test]
fn gap_rules_match_their_closed_forms() {
    // ω = 10 and 11 rad/s: Δω = 1, relative gap 1/11.
    assert!((omega_difference(100.0, 121.0) - 1.0).abs() < 1e-15);
    assert!((relative_gap(100.0, 121.0) - 1.0 / 11.0).abs() < 1e-16);
    assert_eq!(relative_gap(0.0, 0.0), 0.0);
    // A rigid-body mode and an elastic one: the gap is the whole ω₂.
    assert_eq!(relative_gap(0.0, 4.0), 1.0);
    // Out of order by rounding: coincident, not a tiny positive gap.
    assert_eq!(omega_difference(100.0 + 1e-13, 100.0), 0.0);
    assert_eq!(relative_gap(4.0 + 1e-15, 4.0), 0.0);
    // The threshold is inclusive and relative to the larger frequency.
    assert!(is_degenerate(1e-9 * 2.0, 1.0, 2.0));
    assert!(!is_degenerate(1.0000001e-9 * 2.0, 1.0, 2.0));
}

#[test]
fn the_division_free_forms_are_the_degenerate_rule() {
    // ω = 1 and 2 rad/s: Δk² = 3·Δω with Δω = 3 (not degenerate); and
    // pairs at, just inside and just outside the threshold.
    let (w1, w2) = (1.0, 1.0 + 1.5e-9);
    for (lo, hi) in [(1.0, 2.0), (w1, w2), (1.0, 1.0 + 0.5e-9), (2.0, 2.0)] {
        let (k1, k2) = (lo * lo, hi * hi);
        let want = is_degenerate(hi - lo, lo, hi);
        assert_eq!(
            is_degenerate_eigen_gap(k2 - k1, lo, hi, lo + hi),
            want,
            "{lo} {hi}"
        );
        // (Δω/ω₂)² = (Δω)²/(ω₂·ω₂).
        let d = hi - lo;
        assert_eq!(is_degenerate_squared(d * d, hi, hi), want, "{lo} {hi}");
    }
}
