//! Moved from `crates/beatlab/src/modal/compensated.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::modal::compensated::*;
use beatlab::linalg::Matrix;

#[test]
fn the_pattern_counts_the_nonzeros_of_either_matrix() {
    let m = Matrix::from_rows(&[
        vec![2.0, 0.0, 0.0],
        vec![0.0, 3.0, 0.0],
        vec![0.0, 0.0, 1.0],
    ]);
    let k = Matrix::from_rows(&[
        vec![2.0, -1.0, 0.0],
        vec![-1.0, 2.0, -1.0],
        vec![0.0, -1.0, 1.0],
    ]);
    let p = Pattern::new(&m, &k);
    assert_eq!(p.max_row_terms, 3);
    assert_eq!(p.terms, 7);
    // 7 of 9 entries: dense, every column of every row.
    assert_eq!(p.row(1), None);
    // A 12-mass chain: 34 of 144 entries, stored by rows.
    let chain: Vec<Vec<f64>> = (0..12)
        .map(|i: usize| {
            (0..12)
                .map(|j: usize| if i.abs_diff(j) <= 1 { 1.0 } else { 0.0 })
                .collect()
        })
        .collect();
    let chain = Matrix::from_rows(&chain);
    let p = Pattern::new(&Matrix::identity(12), &chain);
    assert_eq!((p.terms, p.max_row_terms), (34, 3));
    assert_eq!(p.row(0), Some(&[0u32, 1][..]));
    assert_eq!(p.row(5), Some(&[4u32, 5, 6][..]));
}

#[test]
fn the_compensated_residual_is_exact_where_plain_arithmetic_cancels() {
    // Row 0 of Kφ for K = [[1e17, 1, −1e17], …], φ = (1, 1, 1), λ = 0:
    // 1e17 + 1 − 1e17 = 1, which plain arithmetic rounds to 0.
    let k = Matrix::from_rows(&[
        vec![1e17, 1.0, -1e17],
        vec![1.0, 2.0, 0.0],
        vec![-1e17, 0.0, 1e17],
    ]);
    let m = Matrix::identity(3);
    let p = Pattern::new(&m, &k);
    let phi = [1.0, 1.0, 1.0];
    let plain: f64 = k.row(0).iter().sum();
    assert_eq!(plain, 0.0);
    let pair = Pair {
        lambda: 0.0,
        phi: &phi,
        phi_m_norm: 3f64.sqrt(),
    };
    let (r, e) = residual(&m, &k, &p, &pair, 0.5);
    assert_eq!(r, vec![1.0, 3.0, 0.0]);
    // e = ε|r̂| + γ²·Σ|k||φ|: here with the γ² given.
    assert_eq!(e[1], f64::EPSILON * 3.0 + 0.5 * 3.0);
}

/// Row p of Kφ − λMφ and its Σ(|k| + |λ||m|)|φ| by the textbook Dot2
/// (Ogita, Rump & Oishi 2005, Algorithm 5.3, TwoProduct by FMA), one term
/// at a time in column order: the reference the lanes must match to the bit.
/// `sparse`: skip the columns where both K and M are zero (the pattern's
/// rows), else every column.
fn reference_row(
    m: &Matrix,
    k: &Matrix,
    sparse: bool,
    lambda: f64,
    phi: &[f64],
    p: usize,
) -> (f64, f64) {
    let (mut s, mut c, mut abs) = (0.0f64, 0.0f64, 0.0f64);
    let mut add = |a: f64, b: f64| {
        let h = a * b;
        let l = a.mul_add(b, -h);
        let t = s + h;
        let z = t - s;
        c += (s - (t - z)) + (h - z) + l;
        s = t;
    };
    for q in 0..m.dim() {
        let (kq, mq) = (k.row(p)[q], m.row(p)[q]);
        if sparse && kq == 0.0 && mq == 0.0 {
            continue;
        }
        add(kq, phi[q]);
        let h = mq * phi[q];
        let l = mq.mul_add(phi[q], -h);
        add(-lambda, h);
        add(-lambda, l);
        abs += (kq.abs() + lambda.abs() * mq.abs()) * phi[q].abs();
    }
    (s + c, abs)
}

#[test]
fn eleven_pairs_side_by_side_are_the_textbook_dot2_to_the_bit() {
    // Dense (a full random K, M) and sparse (a chain) patterns; 11 pairs =
    // one full group of lanes and a partial one; entries spread over 40
    // binades so that the compensation matters.
    let n = 37;
    let mut state = 7u64;
    let mut rand = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let mut dense_k = vec![vec![0.0; n]; n];
    let mut dense_m = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..n {
            dense_k[i][j] = rand() * 2f64.powi((rand() * 40.0) as i32);
            dense_m[i][j] = rand();
        }
    }
    let chain_k: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| match i.abs_diff(j) {
                    0 => 2e6 + rand(),
                    1 => -1e6,
                    _ => 0.0,
                })
                .collect()
        })
        .collect();
    let chain_m: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| if i == j { 1.0 + rand() } else { 0.0 })
                .collect()
        })
        .collect();
    for (m, k, sparse) in [
        (
            Matrix::from_rows(&dense_m),
            Matrix::from_rows(&dense_k),
            false,
        ),
        (
            Matrix::from_rows(&chain_m),
            Matrix::from_rows(&chain_k),
            true,
        ),
    ] {
        let pattern = Pattern::new(&m, &k);
        // The chain's 3n − 2 nonzeros are below a quarter: stored by rows.
        assert_eq!(pattern.terms, if sparse { 3 * n - 2 } else { n * n });
        let phis: Vec<Vec<f64>> = (0..11).map(|_| (0..n).map(|_| rand()).collect()).collect();
        let lambdas: Vec<f64> = (0..11).map(|j| 1e3 * (j as f64 + rand())).collect();
        let pairs: Vec<Pair<'_>> = (0..11)
            .map(|j| Pair {
                lambda: lambdas[j],
                phi: &phis[j],
                phi_m_norm: 1.0,
            })
            .collect();
        let gamma2 = 1e-30;
        let all = residuals(&m, &k, &pattern, &pairs, gamma2);
        assert_eq!(all.len(), 11);
        for (j, (r, e)) in all.iter().enumerate() {
            for p in 0..n {
                let (want, abs) = reference_row(&m, &k, sparse, lambdas[j], &phis[j], p);
                assert_eq!(r[p].to_bits(), want.to_bits(), "pair {j}, row {p}");
                let bound = f64::EPSILON * want.abs() + gamma2 * abs;
                assert_eq!(e[p].to_bits(), bound.to_bits(), "pair {j}, row {p}");
            }
        }
    }
}
