//! Moved from `crates/beatlab/src/model/system.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::model::system::*;
use beatlab::linalg::Matrix;
use beatlab::Result;

fn sys(m: &[Vec<f64>], k: &[Vec<f64>]) -> Result<System> {
    System::new(
        vec!["a".into(), "b".into()],
        Matrix::from_rows(m),
        Matrix::from_rows(k),
    )
}

#[test]
fn validation() {
    let m = vec![vec![2.0, 0.0], vec![0.0, 1.0]];
    assert!(
        sys(&m, &[vec![1.0, -1.0], vec![-1.0, 1.0]]).is_ok(),
        "PSD K with a rigid mode is fine"
    );
    let e = sys(&m, &[vec![1.0, 2.0], vec![2.0, 1.0]]).unwrap_err();
    assert!(
        matches!(e, beatlab::Error::Numeric(beatlab::error::NumericError::StiffnessIndefinite { min_eigenvalue, .. }) if (min_eigenvalue + 1.0).abs() < 1e-12)
    );
    let e = sys(&[vec![1.0, 2.0], vec![2.0, 1.0]], &m).unwrap_err();
    assert!(
        matches!(e, beatlab::Error::Numeric(beatlab::error::NumericError::MassNotPositiveDefinite { min_eigenvalue }) if (min_eigenvalue + 1.0).abs() < 1e-12)
    );
    let e = sys(&m, &[vec![1.0, 0.5], vec![0.4, 1.0]]).unwrap_err();
    assert!(e.to_string().contains("(1,2) = 0.5 but (2,1) = 0.4"), "{e}");
    let e = sys(&m, &[vec![f64::NAN, 0.0], vec![0.0, 1.0]]).unwrap_err();
    assert!(e.to_string().contains("stiffness_matrix[1][1]"), "{e}");
}

#[test]
fn energies() {
    let s = sys(
        &[vec![2.0, 0.0], vec![0.0, 4.0]],
        &[vec![3.0, 0.0], vec![0.0, 5.0]],
    )
    .unwrap();
    assert_eq!(s.kinetic_energy(&[1.0, 1.0]), 3.0);
    assert_eq!(s.potential_energy(&[1.0, 2.0]), 11.5);
}

/// A coordinate without inertia is named (M_ii ≤ 0 proves M indefinite),
/// also where the smallest eigenvalue would cost O(n³): n = 5000 with one
/// inertia, as the corpus's `too-many-coordinates.toml`.
#[test]
fn a_coordinate_without_inertia_is_named() {
    use beatlab::error::NumericError::{MassNotPositiveDefinite, MassWithoutInertia};
    let e = sys(
        &[vec![1.0, 0.0], vec![0.0, 0.0]],
        &[vec![0.0; 2], vec![0.0; 2]],
    )
    .unwrap_err();
    assert!(
        matches!(&e, beatlab::Error::Numeric(MassWithoutInertia { coordinate, index: 2, value }) if coordinate == "b" && *value == 0.0),
        "{e}"
    );
    assert!(
        e.to_string()
            .contains("M[b, b] = 0e0 (coordinate 2 has no inertia)"),
        "{e}"
    );
    // A positive diagonal with an indefinite M still reports its smallest
    // eigenvalue (the diagonal test proves nothing there).
    let e = sys(
        &[vec![1.0, 2.0], vec![2.0, 1.0]],
        &[vec![0.0; 2], vec![0.0; 2]],
    )
    .unwrap_err();
    assert!(matches!(
        e,
        beatlab::Error::Numeric(MassNotPositiveDefinite { .. })
    ));
    let n = 5000;
    let mut m = Matrix::zeros(n);
    m[(1, 1)] = 1.0;
    let names = (0..n).map(|i| format!("x{i}")).collect();
    let e = System::new(names, m, Matrix::zeros(n)).unwrap_err();
    assert!(
        matches!(&e, beatlab::Error::Numeric(MassWithoutInertia { coordinate, index: 1, .. }) if coordinate == "x0"),
        "{e}"
    );
}
