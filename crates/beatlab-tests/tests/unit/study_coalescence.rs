//! Moved from `crates/beatlab/src/study/coalescence/mod.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::study::coalescence::*;

fn at(x: f64, y: f64) -> Coalescence {
    Coalescence {
        x,
        y,
        omega_rad_s: 1.0,
        gap_relative: 0.0,
    }
}

#[test]
fn a_line_needs_five_points_sharing_one_coordinate() {
    let on_x: Vec<_> = (0..5).map(|i| at(2.0, f64::from(i))).collect();
    assert_eq!(common_line(&on_x), Some(CoalescenceLine::X(2.0)));
    assert_eq!(common_line(&on_x[..4]), None);
    let on_y: Vec<_> = (0..6)
        .map(|i| at(f64::from(i), 7.0 * (1.0 + 1e-12)))
        .collect();
    assert_eq!(
        common_line(&on_y),
        Some(CoalescenceLine::Y(7.0 * (1.0 + 1e-12)))
    );
    let mut scattered = on_x.clone();
    scattered[4].x = 2.0 * (1.0 + 1e-8);
    assert_eq!(common_line(&scattered), None);
    assert_eq!(common_line(&[]), None);
}
