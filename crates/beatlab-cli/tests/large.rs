//! `beatlab modes` on models from matrix files: `--count`, `--no-shapes`,
//! `--shapes-out`, the sparse path against the chain's closed form
//! λ_j = (4k/m)·sin²(jπ/(2(n + 1))) and the dense path, and the commands
//! that refuse models past the dense limit.

mod common;

use common::{beatlab, fails, json, read_npy_f8};
use std::f64::consts::PI;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// A fixed–fixed chain of n unit masses on springs k = 1000 N/m, as Matrix
/// Market files and a model that reads them.
fn chain(dir: &Path, n: usize) -> PathBuf {
    let mut mm = format!("%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {n}\n");
    let mut kk = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    for i in 1..=n {
        let _ = writeln!(mm, "{i} {i} 1");
        let _ = writeln!(kk, "{i} {i} 2000");
        if i < n {
            let _ = writeln!(kk, "{} {i} -1000", i + 1);
        }
    }
    std::fs::write(dir.join("M.mtx"), mm).unwrap();
    std::fs::write(dir.join("K.mtx"), kk).unwrap();
    let model = dir.join("chain.toml");
    std::fs::write(
        &model,
        format!(
            "coordinates = {{ count = {n} }}\nmass_matrix = {{ file = \"M.mtx\" }}\n\
             stiffness_matrix = {{ file = \"K.mtx\" }}\n"
        ),
    )
    .unwrap();
    model
}

fn closed_form(n: usize, j: usize) -> f64 {
    4000.0 * (j as f64 * PI / (2.0 * (n + 1) as f64)).sin().powi(2)
}

#[test]
fn count_no_shapes_and_shapes_out_on_the_dense_path() {
    let dir = tempfile::tempdir().unwrap();
    let model = chain(dir.path(), 50);
    let model = model.to_str().unwrap();
    let npy = dir.path().join("shapes.npy");
    let args = ["modes", model, "--count", "3", "--json", "--shapes-out"];
    let o = beatlab().args(args).arg(&npy).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let modes = r["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    let (shape, v) = read_npy_f8(&std::fs::read(&npy).unwrap());
    assert_eq!(shape, vec![50, 3]);
    for (j, m) in modes.iter().enumerate() {
        let want = closed_form(50, j + 1);
        let got = m["eigenvalue"].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 1e-12 * want,
            "mode {}: {got} vs {want}",
            j + 1
        );
        // Column j of the file is the JSON's mass-normalised shape (M = I: unit norm).
        let phi = m["shape_mass_normalized"].as_array().unwrap();
        let norm2: f64 = (0..50).map(|i| v[i * 3 + j] * v[i * 3 + j]).sum();
        assert!((norm2 - 1.0).abs() <= 1e-13);
        for i in 0..50 {
            // (serde_json's parser may round the last bit.)
            let p = phi[i].as_f64().unwrap();
            assert!((v[i * 3 + j] - p).abs() <= 2.0 * f64::EPSILON * p.abs());
        }
    }
    let r = json(&["modes", model, "--count", "2", "--no-shapes", "--json"]);
    let m = &r["modes"][0];
    assert!(m.get("shape_unit").is_none() && m.get("shape_mass_normalized").is_none());
    assert_eq!(r["beat_periods"].as_array().unwrap().len(), 1);
}

#[test]
fn sparse_path_matches_the_closed_form_and_the_dense_path() {
    let dir = tempfile::tempdir().unwrap();
    let n = 1200;
    let model = chain(dir.path(), n);
    let model = model.to_str().unwrap();
    let sparse = json(&["modes", model, "--sparse", "--count", "6", "--json"]);
    assert_eq!(sparse["path"], "sparse-shift-invert-lanczos");
    // Partial reorthogonalisation: a chain's Lanczos run reorthogonalises
    // at some of its steps, not at all (the prefilter solves are not steps).
    let (solves, full) = (
        sparse["iterations"].as_u64().unwrap(),
        sparse["reorthogonalized_steps"].as_u64().unwrap(),
    );
    assert!(full > 0 && full + 2 < solves, "{full} of {solves}");
    let dense = json(&["modes", model, "--count", "6", "--no-shapes", "--json"]);
    for j in 0..6 {
        let s = sparse["modes"][j]["eigenvalue"].as_f64().unwrap();
        let d = dense["modes"][j]["eigenvalue"].as_f64().unwrap();
        let want = closed_form(n, j + 1);
        assert!(
            (s - want).abs() <= 1e-10 * want,
            "sparse mode {}: {s} vs {want}",
            j + 1
        );
        assert!((s - d).abs() <= 1e-10 * want, "sparse {s} vs dense {d}");
        let phi = sparse["modes"][j]["shape_mass_normalized"]
            .as_array()
            .unwrap();
        assert_eq!(phi.len(), n);
    }
    // The modes above 1 Hz (ω² = 4π² rad²/s²) are numbered in the whole spectrum.
    let above = json(&[
        "modes", model, "--sparse", "--count", "2", "--above", "1", "--json",
    ]);
    let first = above["modes"][0]["index"].as_u64().unwrap() as usize;
    assert!(closed_form(n, first) >= 4.0 * PI * PI);
    assert!(closed_form(n, first - 1) < 4.0 * PI * PI);
}

#[test]
fn large_models_are_refused_clearly_where_they_cannot_work() {
    let dir = tempfile::tempdir().unwrap();
    let model = chain(dir.path(), 5001);
    let model = model.to_str().unwrap();
    fails(
        &["modes", model],
        &["--count is required on the sparse path"],
    );
    for args in [
        vec!["sweep", model, "--param", "x=1:2:3"],
        vec!["simulate", model, "--x0", "0"],
        vec![
            "frf", model, "--input", "q1", "--output", "q2", "--freq", "1:2:3",
        ],
    ] {
        let out = beatlab().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty());
    }
    fails(
        &["simulate", model, "--x0", "0"],
        &["5001 degrees of freedom", "n ≤ 5000"],
    );
    fails(&["modes", model, "--count", "0"], &["--count = 0"]);
    let small = chain(dir.path(), 10);
    fails(
        &[
            "modes",
            small.to_str().unwrap(),
            "--above",
            "1",
            "--count",
            "2",
        ],
        &["--above", "--sparse"],
    );
}

/// The chain on an elastic foundation: a ground spring kg at every mass adds
/// kg to every eigenvalue, λ_j = (4k/m)·sin²(jπ/(2(n + 1))) + kg/m. Past the
/// dense limit `sweep` takes the sparse path by itself, with one symbolic
/// factorisation for all points. With kg ≫ λ₂ − λ₁ ≈ 1.2e-3 the lowest
/// eigenvalues cluster far above 0: σ = 0 would not converge (their θ differ
/// by parts in 10⁶); the Gershgorin shift σ = (1 − 10⁻³)·kg makes them
/// well separated (docs/METHODS.md).
#[test]
fn sweep_on_the_sparse_path_follows_the_closed_form() {
    let dir = tempfile::tempdir().unwrap();
    let n = 5001;
    let model = chain(dir.path(), n);
    let mut text = std::fs::read_to_string(&model).unwrap();
    text.push_str("\n[parameters]\nkg = \"10 N/m\"\n");
    for i in 1..=n {
        let _ = write!(
            text,
            "\n[[spring]]\nvalue = \"kg\"\nstretch = {{ q{i} = 1 }}\n"
        );
    }
    std::fs::write(&model, text).unwrap();
    let model = model.to_str().unwrap();
    let csv = dir.path().join("sweep.csv");
    let v = json(&[
        "sweep",
        model,
        "--param",
        "kg=0:500:3",
        "--count",
        "3",
        "--out",
        csv.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["path"], "sparse-shift-invert-lanczos");
    assert_eq!(v["symbolic_factorizations"], 1);
    assert_eq!(v["degrees_of_freedom"], n);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 3);
    for p in points {
        let kg = p["value"].as_f64().unwrap();
        // The Gershgorin bound of this pencil is kg itself.
        assert_eq!(p["shift_rad2_s2"].as_f64().unwrap(), (1.0 - 1e-3) * kg);
        for j in 0..3 {
            let got = p["modes"][j]["eigenvalue"].as_f64().unwrap();
            let want = closed_form(n, j + 1) + kg;
            assert!(
                (got - want).abs() <= 1e-10 * want,
                "kg = {kg}, mode {}: {got} vs {want}",
                j + 1
            );
            assert!(p["modes"][j].get("shape_mass_normalized").is_none());
        }
        let (w1, w2) = (closed_form(n, 1) + kg, closed_form(n, 2) + kg);
        let tb = 2.0 * PI / (w2.sqrt() - w1.sqrt());
        let got = p["beat_period_s"].as_f64().unwrap();
        assert!((got - tb).abs() <= 1e-8 * tb, "T_b {got} vs {tb}");
    }
    let table = std::fs::read_to_string(&csv).unwrap();
    let mut lines = table.lines();
    assert_eq!(
        lines.next().unwrap(),
        "kg,omega1_rad_s,omega2_rad_s,omega3_rad_s,frequency1_hz,frequency2_hz,\
         frequency3_hz,beat_period_s,degenerate"
    );
    let last: Vec<f64> = lines
        .nth(2)
        .unwrap()
        .split(',')
        .take(4)
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(last[0], 500.0);
    assert!((last[1] - (closed_form(n, 1) + 500.0).sqrt()).abs() <= 1e-10 * last[1]);
    // The text table names the path and the one factorisation.
    let out = beatlab()
        .args(["sweep", model, "--param", "kg=0:500:2", "--count", "2"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("sparse path (2 lowest modes, 1 symbolic factorisation)"),
        "{text}"
    );
    fails(
        &["sweep", model, "--param", "kg=0:500:2"],
        &["--count is required on the sparse path"],
    );
    let small = chain(dir.path(), 10);
    let mut text = std::fs::read_to_string(&small).unwrap();
    text.push_str(
        "\n[parameters]\nkg = \"10 N/m\"\n[[spring]]\nvalue = \"kg\"\nstretch = { q1 = 1 }\n",
    );
    std::fs::write(&small, text).unwrap();
    fails(
        &[
            "sweep",
            small.to_str().unwrap(),
            "--param",
            "kg=0:1:2",
            "--count",
            "2",
        ],
        &["--count", "--sparse"],
    );
    // The sparse path on a small model equals the dense sweep.
    let s = json(&[
        "sweep",
        small.to_str().unwrap(),
        "--param",
        "kg=0:1:2",
        "--count",
        "2",
        "--sparse",
        "--json",
    ]);
    let d = json(&[
        "sweep",
        small.to_str().unwrap(),
        "--param",
        "kg=0:1:2",
        "--json",
    ]);
    for i in 0..2 {
        for j in 0..2 {
            let a = s["points"][i]["modes"][j]["omega_rad_s"].as_f64().unwrap();
            let b = d["points"][i]["modes"][j]["omega_rad_s"].as_f64().unwrap();
            assert!((a - b).abs() <= 1e-12 * b, "point {i} mode {j}: {a} vs {b}");
        }
    }
}
