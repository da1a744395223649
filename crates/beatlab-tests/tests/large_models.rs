//! Models from matrix files with generated coordinate names: the fixed–fixed
//! chain of n equal masses, λ_j = (4k/m)·sin²(jπ/(2(n + 1))), at n = 1000
//! (dense, every mode) against the closed form; errors of sizes, symmetry
//! and the dense limit.

use beatlab::modal::ModalAnalysis;
use beatlab::model::{Model, MAX_DENSE_DOF};
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::Path;

/// How a chain ends.
#[derive(Clone, Copy, PartialEq)]
enum Ends {
    /// A spring to a wall at each end (n + 1 springs).
    Fixed,
    /// No walls (n − 1 springs; one rigid-body mode).
    Free,
}

/// Writes the chain's M = mI and K = tridiag(−k, 2k, −k) (k at the two ends
/// of a free chain) as Matrix Market (symmetric, lower triangle) and a model
/// reading them; returns its path.
fn chain_files(dir: &Path, n: usize, m: f64, k: f64, ends: Ends) -> std::path::PathBuf {
    let mut mm = format!("%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {n}\n");
    let mut kk = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    for i in 1..=n {
        let end = ends == Ends::Free && (i == 1 || i == n);
        let _ = writeln!(mm, "{i} {i} {m:e}");
        let _ = writeln!(kk, "{i} {i} {:e}", if end { k } else { 2.0 * k });
        if i < n {
            let _ = writeln!(kk, "{} {i} {:e}", i + 1, -k);
        }
    }
    std::fs::write(dir.join("M.mtx"), mm).unwrap();
    std::fs::write(dir.join("K.mtx"), kk).unwrap();
    let model = dir.join("chain.toml");
    std::fs::write(
        &model,
        format!(
            "coordinates = {{ count = {n}, prefix = \"q\" }}\n\
             mass_matrix = {{ file = \"M.mtx\" }}\n\
             stiffness_matrix = {{ file = \"K.mtx\" }}\n"
        ),
    )
    .unwrap();
    model
}

fn chain_eigenvalue(n: usize, m: f64, k: f64, j: usize) -> f64 {
    let s = (j as f64 * PI / (2.0 * (n + 1) as f64)).sin();
    4.0 * k / m * s * s
}

#[test]
fn thousand_mass_chain_from_files_is_the_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let (n, m, k) = (1000, 2.5, 4000.0);
    let model = Model::from_path(&chain_files(dir.path(), n, m, k, Ends::Fixed)).unwrap();
    assert_eq!(model.dof(), n);
    assert_eq!(model.coordinates()[0], "q1");
    assert_eq!(model.coordinates()[n - 1], "q1000");
    let system = model.assemble().unwrap();
    let a = ModalAnalysis::new(&system).unwrap();
    let mut worst = 0.0f64;
    for (j, mode) in a.modes.iter().enumerate() {
        let want = chain_eigenvalue(n, m, k, j + 1);
        let err = ((mode.eigenvalue - want) / want).abs();
        worst = worst.max(err);
        // The certified bound holds, and the error is far below the limit.
        let b = a.relative_accuracy[j].unwrap();
        assert!(
            err <= b + f64::EPSILON,
            "mode {}: error {err:e} > bound {b:e}",
            j + 1
        );
    }
    println!("n = {n}: worst relative eigenvalue error {worst:.2e}");
    assert!(worst <= 1e-10, "worst relative error {worst:e}");
    assert!(a.checks.residual_max <= a.checks.tolerance);
}

#[test]
fn matrix_files_of_the_wrong_size_or_asymmetric_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    chain_files(dir.path(), 4, 1.0, 1.0, Ends::Fixed);
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let p = write(
        "five.toml",
        "coordinates = { count = 5 }\nmass_matrix = { file = \"M.mtx\" }\n",
    );
    let e = Model::from_path(&p).unwrap_err().report();
    assert!(
        e.contains("mass_matrix") && e.contains("4") && e.contains("5"),
        "{e}"
    );
    write(
        "A.mtx",
        "%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 1\n2 1 0.5\n2 2 1\n",
    );
    let p = write(
        "asym.toml",
        "coordinates = [\"a\", \"b\"]\nmass_matrix = { file = \"A.mtx\" }\n",
    );
    let e = Model::from_path(&p).unwrap_err().report();
    assert!(
        e.contains("not symmetric") || e.contains("symmetric"),
        "{e}"
    );
    assert!(e.contains("asym.toml"), "{e}");
}

#[test]
fn dense_commands_refuse_models_past_the_dense_limit() {
    let dir = tempfile::tempdir().unwrap();
    let n = MAX_DENSE_DOF + 1;
    let model = Model::from_path(&chain_files(dir.path(), n, 1.0, 1.0, Ends::Fixed)).unwrap();
    let e = model.assemble().unwrap_err().to_string();
    assert!(e.contains(&format!("{n} degrees of freedom")), "{e}");
    assert!(e.contains(&format!("n ≤ {MAX_DENSE_DOF}")), "{e}");
    assert!(e.contains("--sparse"), "{e}");
}

#[test]
fn a_spent_model_gives_the_matrices_and_report_of_a_borrowed_one() {
    // Files declared `symmetric`, past the size from which their symmetry is
    // taken on the reader's word (sparse::PARALLEL_MIN_DIM = 2¹⁵).
    use beatlab::facade::{ModesOptions, Shapes, SolverChoice, Study};
    use beatlab::sparse::SparseSym;
    let dir = tempfile::tempdir().unwrap();
    let (n, m, k) = ((1 << 15) + 9, 2.5, 4000.0);
    let model = Model::from_path(&chain_files(dir.path(), n, m, k, Ends::Fixed)).unwrap();
    let (mb, kb) = model.assemble_sparse().unwrap();
    let mut want = Vec::new();
    for i in 0..n {
        want.push((i, i, 2.0 * k));
        if i + 1 < n {
            want.push((i, i + 1, -k));
            want.push((i + 1, i, -k));
        }
    }
    assert_eq!(kb, SparseSym::from_triplets(n, &want).unwrap());
    assert_eq!(mb, SparseSym::from_diagonal(&vec![m; n]).unwrap());
    assert_eq!(model.clone().into_sparse().unwrap(), (mb, kb));

    let o = ModesOptions {
        count: Some(4),
        shapes: Shapes::Omit,
        solver: SolverChoice::Sparse,
        ..ModesOptions::default()
    };
    // Borrowed: assembled from the shared model; spent: its matrices taken.
    let study = Study::new(model);
    let borrowed = study.modes(&o).unwrap();
    let spent = study.into_modes(&o).unwrap();
    assert_eq!(spent.path(), "sparse");
    assert_eq!(
        serde_json::to_string(&borrowed).unwrap(),
        serde_json::to_string(&spent).unwrap()
    );
    for (j, mode) in spent.modes.iter().enumerate() {
        let want = chain_eigenvalue(n, m, k, j + 1);
        assert!(
            ((mode.eigenvalue - want) / want).abs() < 1e-12,
            "mode {}",
            j + 1
        );
    }
}

#[test]
fn a_free_chain_of_a_million_masses_is_shifted_near_its_first_elastic_mode() {
    // λ₂ = (4k/m)·sin²(π/(2n)) ≈ 9.87e-9 rad²/s² is 10⁻⁵ of the old fixed
    // shift 10⁻⁶·min K_ii/M_ii: that run took 41 s and failed its bound. The
    // Sturm-count search puts |σ| within a factor of 10 of λ₂.
    use beatlab::facade::{ModesOptions, Shapes, Study};
    let dir = tempfile::tempdir().unwrap();
    let (n, m, k) = (1_000_000, 1.0, 1000.0);
    let model = Model::from_path(&chain_files(dir.path(), n, m, k, Ends::Free)).unwrap();
    // Past the dense limit `Auto` runs the sparse solver.
    let o = ModesOptions {
        count: Some(5),
        shapes: Shapes::Omit,
        ..ModesOptions::default()
    };
    let r = Study::new(model).into_modes(&o).unwrap();
    let sparse = r.sparse().expect("the sparse solver ran");
    let lambda = |j: usize| 4.0 * k / m * ((j - 1) as f64 * PI / (2.0 * n as f64)).sin().powi(2);
    let ratio = -sparse.shift_rad2_s2 / lambda(2);
    assert!((0.1..=10.0).contains(&ratio), "|σ|/λ₂ = {ratio:e}");
    assert!(r.modes[0].rigid_body && r.modes[1..].iter().all(|m| !m.rigid_body));
    assert!(r.modes[0].eigenvalue.abs() <= 1e-12 * lambda(2));
    for mode in &r.modes[1..] {
        let want = lambda(mode.index);
        let err = ((mode.eigenvalue - want) / want).abs();
        assert!(err < 1e-12, "mode {}: {err:e}", mode.index);
    }
    assert!(
        sparse.iterations <= 40 && sparse.restarts == 0,
        "{} solves",
        sparse.iterations
    );
}

/// Issue 24 (helper `sparse`): the sparse path solves K φ = λ M φ and must
/// not report a damped model's undamped modes as its modes. The library
/// refuses the model, naming its damping, for modes and sweeps; the rule of
/// `Solver` sends a damped model within the dense limit to the dense solver
/// and a count of n/3 or more there too, and keeps the rest sparse.
#[test]
fn the_sparse_path_refuses_damping_and_the_solver_rule_picks_dense() {
    use beatlab::error::{Error, SparseError};
    use beatlab::facade::{
        DenseReason, ModesOptions, ParamRange, Shapes, Solver, SolverChoice, Spacing, Study,
        SweepOptions,
    };
    let car = Model::from_path(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/quarter-car.toml"
    )))
    .unwrap();
    let refused = |e: Error| match e {
        Error::Sparse(SparseError::Damped { keys, dof, .. }) => {
            assert_eq!((keys.as_str(), dof), ("damper", 2));
        }
        e => panic!("{e}"),
    };
    let sparse = |count, above_hz| ModesOptions {
        count: Some(count),
        above_hz,
        shapes: Shapes::Omit,
        solver: SolverChoice::Sparse,
    };
    let study = Study::new(car.clone());
    refused(study.modes(&sparse(2, None)).unwrap_err());
    refused(study.modes(&sparse(1, Some(1.0))).unwrap_err());
    let range = ParamRange::new(&car, "cs", Spacing::Linear, 500.0, 1500.0, 3).unwrap();
    let o = SweepOptions {
        count: Some(2),
        solver: SolverChoice::Sparse,
    };
    refused(study.sweep(&range, &o).unwrap_err());
    assert_eq!(
        Solver::choose(&car, 1, None),
        Solver::Dense(Some(DenseReason::Damped))
    );
    // Asked to prefer the sparse solver, the damped model gets its damped
    // modes from the dense one, and says why.
    let preferred = ModesOptions {
        solver: SolverChoice::PreferSparse,
        ..sparse(2, None)
    };
    let r = study.modes(&preferred).unwrap();
    let d = r.dense().expect("the rule chose the dense solver");
    assert_eq!(d.chosen, Some(DenseReason::Damped));
    assert!(d.damped.is_some());
    // With --above the sparse path runs, and refuses the damping.
    assert_eq!(Solver::choose(&car, 1, Some(1.0)), Solver::Sparse);

    let dir = tempfile::tempdir().unwrap();
    let chain = Model::from_path(&chain_files(dir.path(), 400, 1.0, 1000.0, Ends::Fixed)).unwrap();
    assert_eq!(Solver::choose(&chain, 133, None), Solver::Sparse);
    assert_eq!(
        Solver::choose(&chain, 134, None),
        Solver::Dense(Some(DenseReason::LargeCount))
    );
    assert_eq!(Solver::choose(&chain, 400, Some(0.5)), Solver::Sparse);
    let other = tempfile::tempdir().unwrap();
    let big = Model::from_path(&chain_files(
        other.path(),
        MAX_DENSE_DOF + 1,
        1.0,
        1000.0,
        Ends::Fixed,
    ))
    .unwrap();
    assert_eq!(Solver::choose(&big, MAX_DENSE_DOF, None), Solver::Sparse);
}
