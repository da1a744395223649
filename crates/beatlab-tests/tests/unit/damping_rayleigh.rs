//! Moved from `crates/beatlab/src/damping/rayleigh.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::damping::rayleigh::*;

#[test]
fn the_targets_are_met() {
    for (z, f) in [([0.02, 0.05], [2.0, 10.0]), ([0.05, 0.01], [1.0, 3.0])] {
        let (a, b) = from_targets(z, f).unwrap();
        for k in 0..2 {
            let w = 2.0 * std::f64::consts::PI * f[k];
            assert!((ratio(a, b, w) - z[k]).abs() < 1e-15, "{a} {b}");
        }
    }
    assert!(from_targets([0.02, 0.02], [3.0, 3.0]).is_err());
    assert!(from_targets([-0.1, 0.02], [1.0, 3.0]).is_err());
}
