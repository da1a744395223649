//! Moved from `crates/beatlab/src/linalg/eigh.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::linalg::band::band_pays;
use beatlab::__internals::linalg::band::storage::bandwidth;
use beatlab::__internals::linalg::eigh::*;
use faer::Mat;

/// A symmetric tridiagonal-plus-coupling matrix with a wide spectrum,
/// big enough (n = 300 > 128) for faer's divide and conquer.
fn wide(n: usize, scale: f64) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        let d = i.abs_diff(j);
        let v = match d {
            0 => 2.0 + (i as f64 / n as f64).powi(4) * 1e6,
            1 => -1.0,
            3 => 0.25,
            _ => 0.0,
        };
        v * scale
    })
}

fn backward_error(c: &Mat<f64>, values: &[f64], u: &Mat<f64>) -> f64 {
    let n = c.nrows();
    let norm = c.norm_l2();
    let r = c * u;
    (0..n)
        .map(|j| {
            let res: f64 = (0..n)
                .map(|i| (r[(i, j)] - values[j] * u[(i, j)]).powi(2))
                .sum();
            res.sqrt() / norm
        })
        .fold(0.0, f64::max)
}

#[test]
fn the_backward_error_does_not_depend_on_the_scale() {
    // Without the scaling faer's divide and conquer reached a backward
    // error of 2e-10 at a scale of 1e-12 on this matrix.
    // Both paths: the band path (forced: b = 3) and faer's dense one.
    let n = 300;
    let tol = 4.0 * n as f64 * f64::EPSILON;
    for path in [Path::Auto, Path::Dense, Path::Band] {
        let (base, _) = eigen_on(&wide(n, 1.0), path).unwrap();
        for p in [-12, -6, 0, 3, 6, 9, 11, 13] {
            let scale = 10f64.powi(p);
            let c = wide(n, scale);
            let (values, u) = eigen_on(&c, path).unwrap();
            let be = backward_error(&c, &values, &u);
            assert!(
                be <= tol,
                "{path:?}, scale 1e{p}: backward error {be:e} > {tol:e}"
            );
            for (a, b) in values.iter().zip(&base) {
                let want = b * scale;
                assert!(
                    (a - want).abs() <= tol * base[n - 1] * scale,
                    "{path:?}, scale 1e{p}: {a} vs {want}"
                );
            }
        }
    }
}

#[test]
fn the_dispatch_takes_the_band_path_for_a_narrow_band_only() {
    assert_eq!(bandwidth(&wide(300, 1.0)), 3);
    assert!(band_pays(300, 1) && band_pays(300, 0));
    assert!(!band_pays(300, 3) && !band_pays(300, 299));
    assert!(!band_pays(100, 1));
}

#[test]
fn the_exponent_puts_the_largest_entry_in_one_to_two() {
    for top in [1e-300, 3e-7, 1.0, 1.5, 2.0, 7e11, 1e300] {
        let e = unit_exponent(top);
        let s = top * (-e as f64).exp2();
        assert!((1.0..2.0).contains(&s), "{top}: {s}");
    }
    assert_eq!(unit_exponent(0.0), 0);
    assert_eq!(unit_exponent(f64::NAN), 0);
}
