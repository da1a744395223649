//! Moved from `crates/beatlab/src/facade/modes.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! [`Study::modes`] against closed forms, on every [`SolverChoice`].

use beatlab::__internals::facade::modes::*;
use beatlab::error::ModelError;
use beatlab::error::SparseError;
use beatlab::facade::Study;
use beatlab::model::Model;

/// A fixed–fixed chain of `n` masses `m` (kg) joined by `n + 1` springs `k`
/// (N/m), both ends to the wall.
pub(crate) fn chain(n: usize, m: f64, k: f64) -> Model {
    let mut t =
        format!("coordinates = {{ count = {n} }}\n[parameters]\nk = \"{k}\"\nm = \"{m}\"\n");
    for i in 1..=n {
        t += &format!("[[inertia]]\nvalue = \"m\"\nvelocity = {{ q{i} = 1 }}\n");
        t += &format!("[[spring]]\nvalue = \"k\"\nstretch = {{ q{i} = 1");
        if i < n {
            t += &format!(", q{} = -1", i + 1);
        }
        t += " }\n";
    }
    t += "[[spring]]\nvalue = \"k\"\nstretch = { q1 = 1 }\n";
    Model::from_toml(&t).unwrap()
}

/// ω_j = 2√(k/m)·sin(jπ/(2(n + 1))), rad/s.
fn chain_omega(n: usize, m: f64, k: f64, j: usize) -> f64 {
    2.0 * (k / m).sqrt() * (j as f64 * std::f64::consts::PI / (2.0 * (n + 1) as f64)).sin()
}

fn options(count: Option<usize>, solver: SolverChoice) -> ModesOptions {
    ModesOptions {
        count,
        solver,
        ..ModesOptions::default()
    }
}

#[test]
fn the_paper_s_first_frequency_by_default() {
    let r = Study::load("paper")
        .unwrap()
        .modes(&ModesOptions::default())
        .unwrap();
    assert!((r.modes()[0].omega_rad_s - 18.6518).abs() < 5e-5);
    assert_eq!(
        (r.path(), r.degrees_of_freedom(), r.modes.len()),
        ("dense", 2, 2)
    );
    let d = r.dense().unwrap();
    assert_eq!(d.chosen, None);
    assert!(d.characteristic_polynomial.is_some() && d.beat_periods.len() == 1);
}

#[test]
fn a_chain_s_closed_form_on_every_solver_and_they_agree() {
    let (n, m, k, count) = (30, 2.0, 1000.0, 5);
    let study = Study::new(chain(n, m, k));
    // The eigensolvers' relative error on ω_j: a multiple of n·ε (the
    // largest seen here is below 10·n·ε; 64 leaves room across platforms).
    let tol = 64.0 * n as f64 * f64::EPSILON;
    let mut runs = Vec::new();
    for (solver, path) in [
        (SolverChoice::Auto, "dense"),
        (SolverChoice::Dense, "dense"),
        (SolverChoice::PreferSparse, "sparse"),
        (SolverChoice::Sparse, "sparse"),
    ] {
        let r = study.modes(&options(Some(count), solver)).unwrap();
        assert_eq!((r.path(), r.modes.len()), (path, count), "{solver:?}");
        for (j, mode) in r.modes.iter().enumerate() {
            let want = chain_omega(n, m, k, j + 1);
            let err = (mode.omega_rad_s / want - 1.0).abs();
            assert!(err <= tol, "{solver:?} mode {}: {err:e} > {tol:e}", j + 1);
            assert_eq!(mode.index, j + 1);
        }
        runs.push(r);
    }
    for r in &runs[1..] {
        for (a, b) in r.modes.iter().zip(&runs[0].modes) {
            let err = (a.omega_rad_s / b.omega_rad_s - 1.0).abs();
            assert!(err <= tol, "{} vs dense: {err:e}", r.path());
        }
    }
    // The beat period is that of modes 1 and 2 on both solvers.
    let tb = 2.0 * std::f64::consts::PI / (chain_omega(n, m, k, 2) - chain_omega(n, m, k, 1));
    for r in &runs {
        assert!(
            (r.beat_period_s.unwrap() / tb - 1.0).abs() < 1e-10,
            "{}",
            r.path()
        );
    }
}

#[test]
fn preferring_sparse_a_large_share_of_the_spectrum_goes_dense_and_says_so() {
    let (n, m, k) = (12, 1.0, 100.0);
    let study = Study::new(chain(n, m, k));
    let o = options(Some(4), SolverChoice::PreferSparse);
    assert_eq!(
        study.modes_solver(&o),
        Solver::Dense(Some(DenseReason::LargeCount))
    );
    let r = study.modes(&o).unwrap();
    assert_eq!(r.dense().unwrap().chosen, Some(DenseReason::LargeCount));
    let json = serde_json::to_string(&r).unwrap();
    assert!(
        json.starts_with(r#"{"path":"dense","path_reason":"large-count","model":"#),
        "{json}"
    );
    // The sparse solver, forced, runs for the same count.
    let forced = study
        .modes(&options(Some(4), SolverChoice::Sparse))
        .unwrap();
    let json = serde_json::to_string(&forced).unwrap();
    assert!(
        json.starts_with(
            r#"{"model":"model","degrees_of_freedom":12,"path":"sparse-shift-invert-lanczos","#
        ),
        "{json}"
    );
    assert!(json.contains(r#""relative_accuracy_bound":"#) && !json.contains("shape_unit"));
}

#[test]
fn above_a_frequency_the_modes_are_numbered_in_the_whole_spectrum() {
    let (n, m, k) = (40, 1.0, 1000.0);
    let study = Study::new(chain(n, m, k));
    // 5 Hz lies between f₁₃ and f₁₄ (ω₁₃ = 31.2, ω₁₄ = 33.5 rad/s). (Some
    // shifts inside this small chain's spectrum, e.g. 0.5 or 2 Hz, fail the
    // Lanczos residual check by a factor of 2–10 and are refused: found while
    // writing this test, a limitation of the sparse solver, not of the facade.)
    let f = 5.0;
    let first = (1..=n)
        .find(|&j| chain_omega(n, m, k, j) >= 2.0 * std::f64::consts::PI * f)
        .unwrap();
    assert_eq!(first, 14);
    let o = ModesOptions {
        count: Some(3),
        above_hz: Some(f),
        ..ModesOptions::default()
    };
    // `Auto` within the dense limit runs the dense solver, which has no shift.
    assert!(matches!(
        study.modes(&o).unwrap_err(),
        beatlab::Error::Model(ModelError::OutOfRange { field, .. }) if field == "above_hz"
    ));
    let r = study
        .modes(&ModesOptions {
            solver: SolverChoice::PreferSparse,
            ..o
        })
        .unwrap();
    let index: Vec<usize> = r.modes.iter().map(|m| m.index).collect();
    assert_eq!(index, [first, first + 1, first + 2]);
    for mode in &r.modes {
        let want = chain_omega(n, m, k, mode.index);
        assert!(
            (mode.omega_rad_s / want - 1.0).abs() < 1e-12,
            "mode {}",
            mode.index
        );
    }
    assert!(r.sparse().unwrap().shift_rad2_s2 > 0.0);
}

#[test]
fn counts_and_shapes_are_checked_and_selected() {
    let study = Study::load("chain").unwrap();
    let n = study.model().dof();
    for count in [0, n + 1] {
        let e = study
            .modes(&options(Some(count), SolverChoice::Auto))
            .unwrap_err();
        assert!(
            matches!(&e, beatlab::Error::Model(ModelError::OutOfRange { field, .. }) if field == "count"),
            "{e}"
        );
    }
    // The sparse solver needs a count.
    let e = study
        .modes(&options(None, SolverChoice::Sparse))
        .unwrap_err();
    assert!(
        matches!(e, beatlab::Error::Sparse(SparseError::ModeRequest { .. })),
        "{e}"
    );
    let all = study.modes(&ModesOptions::default()).unwrap();
    let two = all.clone().select(Some(2), Shapes::Omit);
    assert_eq!(two.modes.len(), 2);
    assert_eq!(
        two.modes[1],
        Mode {
            shape_unit: Vec::new(),
            shape_mass_normalized: Vec::new(),
            amplitude_ratios: Vec::new(),
            ..all.modes[1].clone()
        }
    );
    assert_eq!(two.dense().unwrap().beat_periods.len(), 1);
    assert_eq!(all.dense().unwrap().beat_periods.len(), n - 1);
}

/// The JSON by size: the rows of M and K up to [`SMALL_MODEL_MAX_DOF`]
/// coordinates, above it `matrices: {omitted}` in their place and every
/// other field the same; `Rows` (a result's own `Serialize`, Python's
/// `to_dict`) keeps them whatever n; `Files` names the files.
#[test]
fn the_json_holds_m_and_k_by_size_or_names_their_files() {
    let value = |r: &ModalResult, m: Matrices| serde_json::to_value(r.json(m)).unwrap();
    for (n, small) in [
        (SMALL_MODEL_MAX_DOF, true),
        (SMALL_MODEL_MAX_DOF + 1, false),
    ] {
        assert_eq!(is_small_model(n), small);
        let r = Study::new(chain(n, 2.0, 1000.0))
            .modes(&ModesOptions {
                shapes: Shapes::Omit,
                ..ModesOptions::default()
            })
            .unwrap();
        let rows = serde_json::to_value(&r).unwrap();
        assert_eq!(rows, value(&r, Matrices::Rows));
        assert_eq!(rows["mass_matrix"][0][0], 2.0);
        assert_eq!(rows["stiffness_matrix"][0][1], -1000.0);
        assert_eq!(rows["stiffness_matrix"].as_array().unwrap().len(), n);
        let by_size = value(&r, Matrices::BySize);
        if small {
            assert_eq!(by_size, rows);
        } else {
            let mut rest = rows.as_object().unwrap().clone();
            rest.remove("mass_matrix");
            rest.remove("stiffness_matrix");
            let mut got = by_size.as_object().unwrap().clone();
            let why = got.remove("matrices").unwrap();
            assert_eq!(got, rest, "every other field the same");
            let why = why["omitted"].as_str().unwrap().to_owned();
            assert!(why.starts_with(&format!("n = {n} > {SMALL_MODEL_MAX_DOF}: ")));
        }
        let (m, k) = (
            std::path::Path::new("d/M.npy"),
            std::path::Path::new("d/K.npy"),
        );
        let files = value(
            &r,
            Matrices::Files {
                mass: m,
                stiffness: k,
            },
        );
        assert!(files.get("mass_matrix").is_none());
        assert_eq!(
            files["matrices"],
            serde_json::json!({"mass_matrix": "d/M.npy", "stiffness_matrix": "d/K.npy"})
        );
    }
}

/// [`Shapes::MassNormalized`] keeps exactly the mass-normalised shapes of
/// [`Shapes::Include`] and nothing else of the shapes.
#[test]
fn mass_normalized_shapes_are_those_of_every_shape() {
    let study = Study::new(chain(7, 2.0, 1000.0));
    let with = |shapes| {
        study
            .modes(&ModesOptions {
                shapes,
                ..ModesOptions::default()
            })
            .unwrap()
    };
    let (all, mass) = (with(Shapes::Include), with(Shapes::MassNormalized));
    for (a, b) in all.modes.iter().zip(&mass.modes) {
        assert_eq!(a.shape_mass_normalized, b.shape_mass_normalized);
        assert!(!a.shape_unit.is_empty() && b.shape_unit.is_empty());
        assert!(b.amplitude_ratios.is_empty());
        assert_eq!(a.eigenvalue, b.eigenvalue);
    }
}
