//! Moved from `crates/beatlab/src/modal/probes.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::probes::*;
use beatlab::linalg::Matrix;
use faer::Mat;

#[test]
fn the_compensated_transpose_product_is_exact_where_plain_sums_cancel() {
    // Column 0 of ZᵀA with z = (1, 1, 1): 1e17 + 1 − 1e17 = 1 (plain
    // arithmetic gives 0).
    let a = Matrix::from_rows(&[
        vec![1e17, 1.0, -1e17],
        vec![1.0, 2.0, 0.0],
        vec![-1e17, 0.0, 1e17],
    ]);
    let z = Mat::from_fn(3, 1, |_, _| 1.0);
    let (w, e) = dot2_transpose(&a, &z);
    assert_eq!(w[(0, 1)], 3.0);
    assert_eq!(w[(0, 0)], 1.0);
    // e = ε·1 + 1.01·(γ²₆ + 2⁻²⁶γ₆)·(2e17 + 1) ≈ 4e-6.
    assert!(e[0] > 0.0 && e[0] < 1e-5, "{}", e[0]);
}

#[test]
fn probes_are_standard_normal() {
    let z = gaussian(4000, 4, 7);
    let v: Vec<f64> = z.col(0).iter().copied().collect();
    let mean = v.iter().sum::<f64>() / 4000.0;
    let var = v.iter().map(|x| x * x).sum::<f64>() / 4000.0;
    // Sampling errors of 4000 draws: 1/√4000 ≈ 0.016 (mean), 0.022 (variance).
    assert!(
        mean.abs() < 0.08 && (var - 1.0).abs() < 0.11,
        "{mean} {var}"
    );
}
