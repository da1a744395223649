//! Residual and orthogonality identities on random SPD pairs up to n = 200.

mod common;
use beatlab::linalg::{dot, norm2};
use beatlab::modal::ModalAnalysis;
use common::*;

#[test]
fn random_spd_pairs_satisfy_the_identities() {
    for (seed, n) in [(1u64, 2usize), (2, 3), (3, 7), (4, 20), (5, 64), (6, 200)] {
        let mut rng = Rng::new(seed);
        let m = random_spd(&mut rng, n, 0.5);
        let k = random_spd(&mut rng, n, 0.1);
        let a = ModalAnalysis::from_matrices(&m, &k).unwrap();
        let tol = 64.0 * n as f64 * f64::EPSILON;
        let (mn, kn) = (m.norm_fro(), k.norm_fro());
        for (i, mode) in a.modes.iter().enumerate() {
            let phi = &mode.shape_mass_normalized;
            let r: Vec<f64> = k
                .mul_vec(phi)
                .iter()
                .zip(m.mul_vec(phi))
                .map(|(p, q)| p - mode.eigenvalue * q)
                .collect();
            let rel = norm2(&r) / ((kn + mode.eigenvalue * mn) * norm2(phi));
            assert!(rel <= tol, "n={n} mode {i}: residual {rel:e} > {tol:e}");
            if i > 0 {
                assert!(
                    mode.eigenvalue >= a.modes[i - 1].eigenvalue,
                    "ascending order"
                );
            }
            assert!((norm2(&mode.shape_unit) - 1.0).abs() <= tol);
        }
        for i in 0..n {
            let mi = m.mul_vec(&a.modes[i].shape_mass_normalized);
            for j in 0..n {
                let g = dot(&mi, &a.modes[j].shape_mass_normalized);
                let target = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (g - target).abs() <= tol * 4.0,
                    "n={n}: (ΦᵀMΦ)[{i}][{j}] = {g}"
                );
            }
        }
        assert!(
            a.checks.residual_max <= tol && a.checks.orthogonality_max <= 4.0 * tol,
            "{:?}",
            a.checks
        );
    }
}

#[test]
fn ill_conditioned_mass_is_refused() {
    use beatlab::linalg::Matrix;
    let m = Matrix::from_rows(&[vec![1.0, 0.0], vec![0.0, 1e-14]]);
    let k = Matrix::identity(2);
    let e = ModalAnalysis::from_matrices(&m, &k).unwrap_err();
    assert!(
        matches!(
            e,
            beatlab::Error::Numeric(beatlab::error::NumericError::IllConditioned { .. })
        ),
        "{e}"
    );
}
