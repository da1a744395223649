//! Moved from `crates/beatlab/src/spectrum/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::spectrum::*;

/// The lane recurrence equals the direct sum with exact sin/cos, for
/// lengths that leave every remainder of the lanes and of the anchors.
#[test]
fn moments_equal_the_direct_sums() {
    for n in [0usize, 1, 3, 4, 255, 256, 257, 1000, 1003, 10_001] {
        let x: Vec<f64> = (0..n)
            .map(|i| ((i * 7919) % 1013) as f64 / 1013.0 - 0.5)
            .collect();
        let w: Vec<f64> = (0..n)
            .map(|i| 0.5 + ((i * 31) % 17) as f64 / 34.0)
            .collect();
        for theta in [-0.0123, 0.7, -2.9] {
            let got = moments::<3>(&x, &w, theta);
            let mut want = [(0.0f64, 0.0f64); 3];
            for i in 0..n {
                let (s, c) = (theta * i as f64).sin_cos();
                let u = x[i] * w[i];
                for (k, m) in want.iter_mut().enumerate() {
                    let p = (i as f64).powi(k as i32);
                    m.0 += p * u * c;
                    m.1 += p * u * s;
                }
            }
            for k in 0..3 {
                // Scale: Σ |u|·n^k, the size of the terms being summed.
                let scale: f64 = (0..n)
                    .map(|i| (x[i] * w[i]).abs() * (i as f64).powi(k as i32))
                    .sum::<f64>()
                    .max(1e-300);
                let err = (got[k].0 - want[k].0)
                    .abs()
                    .max((got[k].1 - want[k].1).abs())
                    / scale;
                assert!(err < 1e-13, "n = {n}, θ = {theta}, k = {k}: {err:e}");
            }
        }
    }
}

#[test]
fn amplitude_scaling_on_bin() {
    let (n, dt) = (1000, 0.01);
    // 5 Hz = bin 50 exactly; amplitude 0.3 plus offset 0.1.
    let x: Vec<f64> = (0..n)
        .map(|i| 0.1 + 0.3 * (2.0 * std::f64::consts::PI * 5.0 * i as f64 * dt).sin())
        .collect();
    for w in [Window::Hann, Window::Rectangular] {
        let s = amplitude_spectrum(&x, dt, w);
        assert!((s.resolution_hz - 0.1).abs() < 1e-15);
        assert!(
            (s.amplitude[50] - 0.3).abs() < 1e-12,
            "{w:?}: {}",
            s.amplitude[50]
        );
        assert!(
            (s.amplitude[0] - 0.1).abs() < 1e-12,
            "{w:?} DC: {}",
            s.amplitude[0]
        );
        assert_eq!(s.frequency_hz.len(), n / 2 + 1);
    }
}
