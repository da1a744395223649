//! Moved from `crates/beatlab/src/spectrum/phase.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::spectrum::phase::*;
use beatlab::spectrum::Window;
use std::f64::consts::PI;

#[test]
fn derivative_leads_by_ninety_degrees() {
    let (n, dt, f) = (5000, 1e-3, 3.3);
    let w = 2.0 * PI * f;
    let v: Vec<f64> = (0..n).map(|i| (w * i as f64 * dt + 0.4).cos()).collect();
    let a: Vec<f64> = (0..n)
        .map(|i| -w * (w * i as f64 * dt + 0.4).sin())
        .collect();
    let lead = phase_lead_deg(&v, &a, dt, Window::Hann).unwrap();
    assert!((lead - 90.0).abs() < 1e-3, "{lead}");
    let lag = phase_lead_deg(&a, &v, dt, Window::Hann).unwrap();
    assert!((lag + 90.0).abs() < 1e-3, "{lag}");
    assert!(phase_lead_deg(&vec![0.0; 100], &a[..100], dt, Window::Hann).is_none());
}
