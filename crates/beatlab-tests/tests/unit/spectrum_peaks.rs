//! Moved from `crates/beatlab/src/spectrum/peaks.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::spectrum::peaks::*;
use beatlab::spectrum::Window;
use std::f64::consts::PI;

#[test]
fn two_tones_off_bin_are_found_to_1e6() {
    let (n, dt) = (10_001, 1e-3);
    let (f1, f2) = (2.968523215, 5.710819383);
    let x: Vec<f64> = (0..n)
        .map(|i| {
            let t = i as f64 * dt;
            0.7 * (2.0 * PI * f1 * t + 0.3).sin() + 0.2 * (2.0 * PI * f2 * t - 1.0).cos()
        })
        .collect();
    for w in [Window::Hann, Window::Rectangular] {
        let p = find_peaks(&x, dt, w);
        assert_eq!(p.len(), 2, "{w:?}: {p:?}");
        let tol = if w == Window::Hann { 1e-6 } else { 1e-3 };
        assert!(((p[0].frequency_hz - f1) / f1).abs() < tol, "{w:?}: {p:?}");
        assert!(((p[1].frequency_hz - f2) / f2).abs() < tol, "{w:?}: {p:?}");
        assert!(
            (p[0].amplitude - 0.7).abs() < 0.7 * 1e-3 * (1.0 / tol).log10(),
            "{w:?} amplitude {}",
            p[0].amplitude
        );
        // A plain FFT is off by up to half a bin (0.05 Hz here).
        assert!(
            (p[0].bin_frequency_hz - 3.0).abs() < 1e-3,
            "{}",
            p[0].bin_frequency_hz
        );
    }
}
