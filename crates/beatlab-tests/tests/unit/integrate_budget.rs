//! Moved from `crates/beatlab/src/integrate/budget.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::integrate::budget::*;

#[test]
fn the_error_estimate_is_fifth_order() {
    // E(z) = c·z⁵ + O(z⁶): halving z divides |E| by 32.
    let r = error_estimate(1e-2) / error_estimate(5e-3);
    assert!((r - 32.0).abs() < 0.1, "{r}");
    let z = largest_step_angle(1e-10, 0.0, Some(1.0));
    let allowed = 10.0 * std::f64::consts::SQRT_2 * 1e-10;
    assert!((error_estimate(z) / allowed - 1.0).abs() < 1e-9, "{z}");
    assert_eq!(largest_step_angle(1e-10, 1e-13, None), Z_CAP);
}
