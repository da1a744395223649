//! Moved from `crates/beatlab/src/rules.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::error::NumericError;
use beatlab::rules::*;

#[test]
fn tolerance_scales_with_n_the_stiffness_and_the_lightest_mass() {
    let t = zero_eigenvalue_tolerance(2, 1.0, 1.0);
    assert_eq!(t, 128.0 * f64::EPSILON);
    assert!((zero_eigenvalue_tolerance(4, 3.0, 0.5) / t - 12.0).abs() < 1e-15);
    assert_eq!(zero_tolerance_per_stiffness(3, 2.0), 96.0 * f64::EPSILON);
    let t = zero_eigenvalue_tolerance(3, 5.0, 2.0);
    assert_eq!(zero_tolerance_squared(3, 2.0, 25.0), t * t);
}

#[test]
fn the_squared_zero_rule_is_the_rule() {
    let t = zero_eigenvalue_tolerance(2, 1.0, 1.0);
    for k2 in [0.0, 0.5 * t, t, -t, 2.0 * t, -2.0 * t, 1.0] {
        assert_eq!(
            within_zero_tolerance_squared(k2, t * t),
            is_rigid_body(k2, t, None)
        );
        assert_eq!(
            exceeds_zero_tolerance_squared(k2, 1.0, t * t),
            !is_rigid_body(k2, t, None)
        );
        // k² = (4k²)/4: the same answer without dividing.
        assert_eq!(
            exceeds_zero_tolerance_squared(4.0 * k2, 16.0, t * t),
            !is_rigid_body(k2, t, None)
        );
    }
    assert!(!within_zero_tolerance_squared(f64::NAN, 1.0));
    assert!(!exceeds_zero_tolerance_squared(f64::NAN, 1.0, 1.0));
}

#[test]
fn the_condition_limit_is_inclusive() {
    assert_eq!(check_mass_condition(1.0, 1e12).unwrap(), 1e12);
    assert!(!exceeds_mass_condition(1.0, 1e12) && exceeds_mass_condition(1.0, 2e12));
    assert!(!exceeds_mass_condition(f64::NAN, 1.0));
    let e = check_mass_condition(1.0, 2e12).unwrap_err();
    assert!(
        matches!(e, NumericError::IllConditioned { condition, .. } if condition == 2e12),
        "{e}"
    );
}

#[test]
fn a_certified_eigenvalue_below_tau0_is_not_rigid() {
    assert!(is_rigid_body(1e-20, 1e-14, None));
    assert!(is_rigid_body(1e-20, 1e-14, Some(0.5)));
    assert!(!is_rigid_body(1e-20, 1e-14, Some(1e-12)));
    assert!(!is_rigid_body(1e-10, 1e-14, None));
}
