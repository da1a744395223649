//! Moved from `crates/beatlab-plot/src/contours.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::contours::*;
use beatlab_plot::__internals::error::PlotError;

fn grid(n: usize, lo: f64, hi: f64) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

fn field(x: &[f64], y: &[f64], f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    y.iter()
        .flat_map(|&yy| x.iter().map(move |&xx| (xx, yy)))
        .map(|(a, b)| f(a, b))
        .collect()
}

#[test]
fn unit_circle_of_x2_plus_y2() {
    let x = grid(81, -2.0, 2.0);
    let h = x[1] - x[0];
    let v = field(&x, &x, |a, b| a * a + b * b);
    let lines = contour_lines(&x, &x, &v, 1.0).unwrap();
    assert_eq!(lines.len(), 1);
    let ring = &lines[0];
    assert!(ring.len() > 50, "{} points", ring.len());
    assert_eq!(ring.first(), ring.last(), "closed");
    for &(a, b) in ring {
        let r = (a * a + b * b).sqrt();
        assert!((r - 1.0).abs() < h, "radius {r}");
    }
    // Quadrants are all visited.
    assert!(ring.iter().any(|p| p.0 > 0.9) && ring.iter().any(|p| p.0 < -0.9));
    assert!(ring.iter().any(|p| p.1 > 0.9) && ring.iter().any(|p| p.1 < -0.9));
}

#[test]
fn nonuniform_and_open_lines() {
    // f = x on a non-uniform grid: the level-0.3 line is x = 0.3, open,
    // spanning the whole y range, with no border pieces.
    let x = vec![0.0, 0.1, 0.25, 0.5, 1.0];
    let y = grid(5, 0.0, 1.0);
    let v = field(&x, &y, |a, _| a);
    let lines = contour_lines(&x, &y, &v, 0.3).unwrap();
    assert_eq!(lines.len(), 1);
    for &(a, b) in &lines[0] {
        assert!((a - 0.3).abs() < 1e-12, "x = {a}");
        assert!((0.0..=1.0).contains(&b));
    }
    let ys: Vec<f64> = lines[0].iter().map(|p| p.1).collect();
    assert!(ys.iter().any(|&b| b < 1e-9) && ys.iter().any(|&b| b > 1.0 - 1e-9));
}

#[test]
fn no_lines_through_non_finite_cells() {
    let x = grid(21, -1.0, 1.0);
    let mut v = field(&x, &x, |a, _| a);
    v[10 * 21 + 10] = f64::INFINITY;
    v[3 * 21 + 10] = f64::NAN;
    let lines = contour_lines(&x, &x, &v, 0.05).unwrap();
    assert_eq!(lines.len(), 3, "the line is cut twice: {lines:?}");
    for l in &lines {
        for &(a, b) in l {
            assert!((a - 0.05).abs() < 1e-9);
            let inside = |lo: f64, hi: f64| b > lo + 1e-9 && b < hi - 1e-9;
            assert!(!inside(-0.1, 0.1) && !inside(-0.8, -0.6), "y = {b}");
        }
    }
}

#[test]
fn bad_grids_are_rejected() {
    let x = grid(3, 0.0, 1.0);
    assert!(matches!(
        contour_lines(&x, &x, &[0.0; 8], 0.5),
        Err(PlotError::GridMismatch { len: 8, .. })
    ));
    assert!(matches!(
        contour_lines(&[0.0, 0.0, 1.0], &x, &[0.0; 9], 0.5),
        Err(PlotError::InvalidGrid { .. })
    ));
}
