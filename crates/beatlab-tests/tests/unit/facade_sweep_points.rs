//! Moved from `crates/beatlab/src/facade/sweep/points.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::facade::sweep::dense::modal_at;
use beatlab::__internals::facade::sweep::points::*;
use beatlab::model::Model;
use beatlab::study::range::ParamRange;
use beatlab::study::veering::mac;
use beatlab::study::Spacing;

/// Eigenvalues and shapes against the dense modal solver: |Δλ| within
/// 64·n·ε·λ_max (both backward stable on these well-conditioned pencils,
/// κ(M) ≤ 10), shapes by MAC within 1e-12 of 1 where the two lowest
/// modes are separated.
#[test]
fn points_agree_with_the_modal_solver() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
    for (name, range) in [
        ("paper", "c3=100:20000:9"),
        ("paper", "m1=0.5:20:9"),
        ("chain", "k=50:200:7"),
        ("three-mass.toml", "k2=250:1000:7"),
        ("three-mass.toml", "m2=1:4:7"),
        ("double-pendulum.toml", "L2=0.5:2:7"),
    ] {
        let model = if name.ends_with(".toml") {
            Model::load(&format!("{dir}{name}")).unwrap()
        } else {
            Model::load(name).unwrap()
        };
        let r = ParamRange::parse(range, Spacing::Linear, &model).unwrap();
        let solver = PointSolver::new(&model, &r).unwrap();
        let n = solver.dof();
        let mut ws = solver.workspace();
        let mut ev = vec![0.0; n];
        for v in r.values() {
            solver.eigenvalues(v, &mut ws, &mut ev).unwrap();
            let reference = modal_at(&model, &r, v).unwrap();
            let top = reference.modes[n - 1].eigenvalue;
            let tol = 64.0 * n as f64 * f64::EPSILON * top;
            for (a, m) in ev.iter().zip(&reference.modes) {
                assert!(
                    (a - m.eigenvalue).abs() <= tol,
                    "{name} {range} at {v}: {a} vs {}",
                    m.eigenvalue
                );
            }
            let shapes = solver.shapes(v, 0, &mut ws).unwrap();
            for (j, s) in shapes.iter().enumerate() {
                let want = &reference.modes[j].shape_unit;
                let agree = mac(s, want);
                assert!((1.0 - agree).abs() <= 1e-12, "{name} at {v}: MAC {agree}");
            }
        }
    }
}

#[test]
fn null_vectors_are_unit_and_null() {
    for a in [[2.0, -1.0, 0.5], [1e-3, 2.0, 4000.0], [0.0, 0.0, 3.0]] {
        let det = a[0] * a[2] - a[1] * a[1];
        // Make it singular: a22 = a12²/a11 when a11 ≠ 0.
        let a = if a[0] != 0.0 && det != 0.0 {
            [a[0], a[1], a[1] * a[1] / a[0]]
        } else {
            a
        };
        let v = null_vector_2x2(a);
        let scale = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        assert!((v[0].hypot(v[1]) - 1.0).abs() <= 4.0 * f64::EPSILON);
        assert!((a[0] * v[0] + a[1] * v[1]).abs() <= 8.0 * f64::EPSILON * scale);
        assert!((a[1] * v[0] + a[2] * v[1]).abs() <= 8.0 * f64::EPSILON * scale);
    }
    assert_eq!(null_vector_2x2([0.0; 3]), vec![1.0, 0.0]);
}
