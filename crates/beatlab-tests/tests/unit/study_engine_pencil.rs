//! Moved from `crates/beatlab/src/study/engine/pencil.rs` (its `tests` module; issue 27: the library compiles once).

use crate::unit::linalg_small_testing::spd;
use beatlab::__internals::study::engine::pencil::*;
use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;

#[test]
fn agrees_with_the_modal_solver() {
    let mut st = 7u64;
    for n in [2usize, 3, 4, 7, 13] {
        for _ in 0..20 {
            let m = spd(&mut st, n, 0.5);
            let k = spd(&mut st, n, 0.0);
            let mut pencil = Pencil::new(n);
            pencil.set_mass(&m).unwrap();
            let mut ev = vec![0.0; n];
            pencil.eigenvalues(&k, &mut ev).unwrap();
            let rows =
                |a: &[f64]| Matrix::from_rows(&a.chunks(n).map(|r| r.to_vec()).collect::<Vec<_>>());
            let reference = ModalAnalysis::from_matrices(&rows(&m), &rows(&k)).unwrap();
            let top = reference.modes[n - 1].eigenvalue;
            for (a, b) in ev.iter().zip(&reference.modes) {
                assert!(
                    (a - b.eigenvalue).abs() <= 1e-13 * top,
                    "n={n}: {a} vs {}",
                    b.eigenvalue
                );
            }
            if n == 2 {
                let cf = closed_form(&m, &k, None).unwrap();
                for (a, b) in cf.iter().zip(&ev) {
                    assert!((a - b).abs() <= 1e-13 * top, "{a} vs {b}");
                }
            }
        }
    }
}

#[test]
fn refuses_bad_pencils() {
    let mut p = Pencil::new(2);
    let e = p.set_mass(&[1.0, 2.0, 2.0, 1.0]).unwrap_err();
    assert!(
        matches!(
            e,
            beatlab::Error::Numeric(beatlab::error::NumericError::MassNotPositiveDefinite { .. })
        ),
        "{e}"
    );
    assert!(matches!(
        p.set_mass(&[1.0, 0.0, 0.0, 1e-13]),
        Err(beatlab::Error::Numeric(
            beatlab::error::NumericError::IllConditioned { .. }
        ))
    ));
    p.set_mass(&[1.0, 0.0, 0.0, 1.0]).unwrap();
    let mut ev = [0.0; 2];
    let e = p.eigenvalues(&[1.0, 2.0, 2.0, 1.0], &mut ev).unwrap_err();
    assert!(
        matches!(
            e,
            beatlab::Error::Numeric(beatlab::error::NumericError::NegativeEigenvalue {
                index: 1,
                ..
            })
        ),
        "{e}"
    );
    assert!(closed_form(&[1.0, 0.0, 0.0, 1.0], &[1.0, 2.0, 2.0, 1.0], None).is_err());
    assert!(closed_form(&[1.0, 2.0, 2.0, 1.0], &[1.0, 0.0, 0.0, 1.0], None).is_err());
    // A rigid-body mode is a clean zero.
    p.eigenvalues(&[1.0, -1.0, -1.0, 1.0], &mut ev).unwrap();
    assert_eq!(ev, [0.0, 2.0]);
}
