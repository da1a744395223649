//! Moved from `crates/beatlab/src/study/cell.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::cell::*;
use beatlab::units::FrequencyUnit;
use std::f64::consts::PI;

#[test]
fn cell_values_are_the_closed_forms() {
    // ω = 10 and 11 rad/s: T_b = 2π s, Δω = 1 rad/s, gap² = 1/121.
    let ev = [100.0, 121.0];
    let want = [2.0 * PI, 10.0, 11.0, 1.0];
    for (q, w) in Quantity::ALL.into_iter().zip(want) {
        assert!(!q.is_damped());
        assert_eq!(q.kernel(), q);
        let (v, g) = cell_value(q, ev);
        assert!((v - w).abs() <= 4.0 * f64::EPSILON * w, "{q:?}: {v} vs {w}");
        assert!((g - 1.0 / 121.0).abs() <= 4.0 * f64::EPSILON / 121.0);
    }
    // Coincident: T_b = ∞, separation 0, gap exactly 0.
    assert_eq!(
        cell_value(Quantity::BeatPeriod, [4.0, 4.0]),
        (f64::INFINITY, 0.0)
    );
    assert_eq!(cell_value(Quantity::Separation, [4.0, 4.0]), (0.0, 0.0));
}

#[test]
fn frequencies_in_hz_are_the_angular_ones_over_two_pi() {
    let pairs = [
        (Quantity::Frequency1, Quantity::Omega1),
        (Quantity::Frequency2, Quantity::Omega2),
        (Quantity::BeatFrequency, Quantity::Separation),
    ];
    for (f, w) in pairs {
        assert_eq!(f.kernel(), w);
        assert_eq!(f.frequency_unit(), Some(FrequencyUnit::Hz));
        assert_eq!(w.frequency_unit(), Some(FrequencyUnit::RadPerS));
        assert_eq!(f.unit(), "Hz");
    }
    // f_b = 1/T_b: ω = 10 and 11 rad/s give f_b = 1/(2π) Hz and T_b = 2π s.
    let (tb, _) = cell_value(Quantity::BeatPeriod, [100.0, 121.0]);
    let (dw, _) = cell_value(Quantity::BeatFrequency, [100.0, 121.0]);
    let fb = FrequencyUnit::Hz.convert(dw, beatlab::units::AngleCount::Radians);
    assert!((fb * tb - 1.0).abs() <= 4.0 * f64::EPSILON, "{fb} · {tb}");
    for q in [
        Quantity::BeatPeriod,
        Quantity::Zeta1,
        Quantity::DampedBeatPeriod,
    ] {
        assert_eq!(q.frequency_unit(), None);
    }
}
