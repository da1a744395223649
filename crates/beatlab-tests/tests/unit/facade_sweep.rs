//! Moved from `crates/beatlab/src/facade/sweep.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! [`Study::sweep`] on both solvers: the same numbers, one layout each.

use beatlab::__internals::facade::modes::DenseReason;
use beatlab::__internals::facade::modes::Solver;
use beatlab::__internals::facade::modes::SolverChoice;
use beatlab::__internals::facade::sweep::*;
use beatlab::error::ModelError;
use beatlab::facade::Study;
use beatlab::model::Model;
use beatlab::Result;

/// `n` unit masses in a chain of springs `k` (a wall spring at q_n) and a
/// ground spring `kg` at every mass: M = I, so kg adds kg to every eigenvalue.
fn grounded_chain(n: usize, k: f64) -> Model {
    let mut t = format!("coordinates = {{ count = {n} }}\n[parameters]\nkg = \"1 N/m\"\n");
    for i in 1..=n {
        t += &format!("[[spring]]\nvalue = \"kg\"\nstretch = {{ q{i} = 1 }}\n");
        t += &format!("[[inertia]]\nvalue = \"1\"\nvelocity = {{ q{i} = 1 }}\n");
        t += &format!("[[spring]]\nvalue = \"{k}\"\nstretch = {{ q{i} = 1");
        if i < n {
            t += &format!(", q{} = -1", i + 1);
        }
        t += " }\n";
    }
    Model::from_toml(&t).unwrap()
}

#[test]
fn the_dense_and_the_sparse_sweep_agree_and_kg_shifts_every_eigenvalue() {
    let model = grounded_chain(30, 1000.0);
    let range = ParamRange::from_values(&model, "kg", &[0.5, 1.0, 2.0]).unwrap();
    let study = Study::new(model);
    let dense = study.sweep(&range, &SweepOptions::default()).unwrap();
    let sparse = study
        .sweep(
            &range,
            &SweepOptions {
                count: Some(3),
                solver: SolverChoice::Sparse,
            },
        )
        .unwrap();
    assert_eq!((dense.modes_per_point(), sparse.modes_per_point()), (30, 3));
    assert_eq!(
        sparse.solution,
        SweepSolution::Sparse {
            degrees_of_freedom: 30,
            count: 3,
            symbolic_factorizations: 1
        }
    );
    let tol = 64.0 * 30.0 * f64::EPSILON;
    for (d, s) in dense.points.iter().zip(&sparse.points) {
        assert!(d.lanczos.is_none() && s.lanczos.is_some());
        for (a, b) in d.modes.iter().zip(&s.modes) {
            assert!(
                (b.omega_rad_s / a.omega_rad_s - 1.0).abs() <= tol,
                "at {}",
                d.value
            );
        }
    }
    // λ(kg) − λ(kg₀) = kg − kg₀ for every mode (M = I).
    let lambda = |p: &SweepPoint, i: usize| p.modes[i].eigenvalue;
    for p in &sparse.points[1..] {
        for i in 0..3 {
            let shift = lambda(p, i) - lambda(&sparse.points[0], i);
            assert!(
                (shift - (p.value - 0.5)).abs() < 1e-9,
                "mode {} at {}",
                i + 1,
                p.value
            );
        }
    }
    let (dj, sj) = (
        serde_json::to_string(&dense).unwrap(),
        serde_json::to_string(&sparse).unwrap(),
    );
    assert!(
        dj.starts_with(r#"{"model":"model","parameter":"kg","#) && dj.contains(r#""veering":[]"#),
        "{dj}"
    );
    assert!(
        sj.starts_with(
            r#"{"model":"model","degrees_of_freedom":30,"path":"sparse-shift-invert-lanczos","#
        ),
        "{sj}"
    );
    assert!(!sj.contains("veering") && sj.contains(r#""shift_rad2_s2":"#));
}

#[test]
fn counts_follow_the_solver() {
    let model = grounded_chain(8, 10.0);
    let range = ParamRange::from_values(&model, "kg", &[1.0, 2.0]).unwrap();
    let study = Study::new(model);
    let count_of = |r: Result<SweepResult>| match r {
        Err(beatlab::Error::Model(ModelError::OutOfRange { field, .. })) => field,
        other => panic!("{other:?}"),
    };
    let dense_with_count = SweepOptions {
        count: Some(2),
        solver: SolverChoice::Dense,
    };
    assert_eq!(count_of(study.sweep(&range, &dense_with_count)), "count");
    let sparse_without = SweepOptions {
        count: None,
        solver: SolverChoice::Sparse,
    };
    assert_eq!(count_of(study.sweep(&range, &sparse_without)), "count");
    // Preferring sparse keeps an undamped model sparse whatever the count.
    let preferred = SweepOptions {
        count: Some(8),
        solver: SolverChoice::PreferSparse,
    };
    assert_eq!(study.sweep_solver(&preferred), Solver::Sparse);
}

#[test]
fn preferring_sparse_a_damped_model_gets_the_dense_sweep_and_says_why() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/quarter-car.toml");
    let car = Model::from_path(std::path::Path::new(path)).unwrap();
    let range = ParamRange::from_values(&car, "cs", &[500.0, 1500.0]).unwrap();
    let study = Study::new(car);
    let o = SweepOptions {
        count: Some(1),
        solver: SolverChoice::PreferSparse,
    };
    let r = study.sweep(&range, &o).unwrap();
    assert_eq!(
        r.solution,
        SweepSolution::Dense {
            chosen: Some(DenseReason::Damped)
        }
    );
    assert!(r
        .points
        .iter()
        .all(|p| p.damped.is_some() && p.modes.len() == 2));
    let json = serde_json::to_string(&r).unwrap();
    assert!(
        json.starts_with(r#"{"path":"dense","path_reason":"damped","#),
        "{json}"
    );
}
