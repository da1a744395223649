//! `beatlab modes` on models from matrix files: `--count`, `--no-shapes`,
//! `--shapes-out`, the sparse path against the chain's closed form
//! λ_j = (4k/m)·sin²(jπ/(2(n + 1))) and the dense path, and the commands
//! that refuse models past the dense limit.

mod common;

use common::{beatlab, fails, json, matrix_model, read_npy_f8};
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
    matrix_model(dir, n, &mm, &kk)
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

// ---------------------------------------------------------------------------
// Issue 24, sparse path (helper `sparse`): damping, the solver rule, and
// shifts at, below and beyond the spectrum.
// ---------------------------------------------------------------------------

/// A model of unit masses and the symmetric K given by its lower triangle
/// (1-based (i, j, value), i ≥ j), as Matrix Market files in `dir`, with
/// `extra` appended to the model file.
fn pencil(dir: &Path, name: &str, n: usize, lower: &[(usize, usize, f64)], extra: &str) -> String {
    let mut mm = format!("%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {n}\n");
    for i in 1..=n {
        let _ = writeln!(mm, "{i} {i} 1");
    }
    let mut kk = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        lower.len()
    );
    for (i, j, v) in lower {
        let _ = writeln!(kk, "{i} {j} {v}");
    }
    std::fs::write(dir.join(format!("{name}-M.mtx")), mm).unwrap();
    std::fs::write(dir.join(format!("{name}-K.mtx")), kk).unwrap();
    let model = dir.join(format!("{name}.toml"));
    std::fs::write(
        &model,
        format!(
            "coordinates = {{ count = {n} }}\nmass_matrix = {{ file = \"{name}-M.mtx\" }}\n\
             stiffness_matrix = {{ file = \"{name}-K.mtx\" }}\n{extra}"
        ),
    )
    .unwrap();
    model.to_str().unwrap().to_string()
}

/// K of `copies` separate chains of `n` unit masses on springs of 1000 N/m,
/// fixed at both ends (`fixed`) or free.
fn chains(n: usize, copies: usize, fixed: bool) -> Vec<(usize, usize, f64)> {
    let mut k = Vec::new();
    for c in 0..copies {
        for i in 1..=n {
            let ends = usize::from(i == 1) + usize::from(i == n);
            let d = if fixed {
                2000.0
            } else {
                2000.0 - 1000.0 * ends as f64
            };
            k.push((c * n + i, c * n + i, d));
            if i < n {
                k.push((c * n + i + 1, c * n + i, -1000.0));
            }
        }
    }
    k
}

/// λ_j of a free–free chain of n unit masses, k = 1000 N/m: 4000·sin²((j − 1)π/(2n)).
fn free_free(n: usize, j: usize) -> f64 {
    4000.0 * ((j - 1) as f64 * PI / (2.0 * n as f64)).sin().powi(2)
}

/// The damped beat period of the quarter-car (models/quarter-car.toml), by
/// an independent route: the roots of det(λ²M + λC + K) = 0, a quartic in
/// λ (Durand–Kerner), T_b = 2π/|ω_d2 − ω_d1| with ω_d = |Im λ| of the two
/// oscillatory pairs.
fn quarter_car_damped_beat() -> f64 {
    let (ms, mu, ks, cs, kt) = (250.0, 35.0, 16e3, 1e3, 160e3);
    // a = ms λ² + cs λ + ks, d = mu λ² + cs λ + ks + kt, b = cs λ + ks;
    // det = a·d − b², coefficients of λ⁴ … λ⁰.
    let a = [ms, cs, ks];
    let d = [mu, cs, ks + kt];
    let b = [0.0, cs, ks];
    let mut p = [0.0f64; 5];
    for i in 0..3 {
        for j in 0..3 {
            p[i + j] += a[i] * d[j] - b[i] * b[j];
        }
    }
    let monic: Vec<f64> = p.iter().map(|c| c / p[0]).collect();
    type C = (f64, f64);
    let mul = |x: C, y: C| (x.0 * y.0 - x.1 * y.1, x.0 * y.1 + x.1 * y.0);
    let div = |x: C, y: C| {
        let d = y.0 * y.0 + y.1 * y.1;
        ((x.0 * y.0 + x.1 * y.1) / d, (x.1 * y.0 - x.0 * y.1) / d)
    };
    let eval = |z: C| {
        monic.iter().fold((0.0, 0.0), |acc, &c| {
            let t = mul(acc, z);
            (t.0 + c, t.1)
        })
    };
    let mut roots: Vec<C> = (0..4)
        .map(|i| {
            let w = 0.4 + 0.9 * i as f64;
            (30.0 * w.cos(), 30.0 * w.sin())
        })
        .collect();
    for _ in 0..500 {
        for i in 0..4 {
            let mut den = (1.0, 0.0);
            for j in 0..4 {
                if j != i {
                    den = mul(den, (roots[i].0 - roots[j].0, roots[i].1 - roots[j].1));
                }
            }
            let step = div(eval(roots[i]), den);
            roots[i] = (roots[i].0 - step.0, roots[i].1 - step.1);
        }
    }
    let mut w: Vec<f64> = roots.iter().map(|r| r.1).filter(|&im| im > 0.0).collect();
    w.sort_by(f64::total_cmp);
    assert_eq!(w.len(), 2, "two oscillatory pairs: {roots:?}");
    2.0 * PI / (w[1] - w[0])
}

#[test]
fn a_damped_model_on_the_sparse_path_gets_its_damped_modes_or_is_refused() {
    let car = common::model("quarter-car");
    let tb = quarter_car_damped_beat();
    let undamped = json(&["modes", &car, "--json"])["modes"].clone();
    let sparse = json(&["modes", &car, "--sparse", "--count", "2", "--json"]);
    assert_eq!(sparse["path"], "dense");
    assert_eq!(sparse["path_reason"], "damped");
    assert_eq!(sparse["damping"], "non-classical");
    let got = sparse["beat_period_s"].as_f64().unwrap();
    assert!((got - tb).abs() <= 1e-9 * tb, "T_b {got} vs {tb}");
    // (Today's main printed the undamped T_b, 0.09921 s, with no damping.)
    assert!((got - 0.10266).abs() < 1e-5, "{got}");
    assert_eq!(sparse["modes"], undamped);
    assert!(sparse["damped"]["modes"].as_array().unwrap().len() >= 2);
    let text = beatlab()
        .args(["modes", &car, "--sparse", "--count", "2"])
        .output()
        .unwrap();
    assert!(text.status.success());
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(text.starts_with("dense solver instead of the sparse path: the model is damped"));
    // The sweep too: the dense sweep, with the damped columns.
    let sweep = json(&[
        "sweep",
        &car,
        "--param",
        "cs=500:1500:3",
        "--sparse",
        "--count",
        "2",
        "--json",
    ]);
    assert_eq!(sweep["path"], "dense");
    assert_eq!(sweep["path_reason"], "damped");
    let p = &sweep["points"][1];
    let got = p["damped"]["damped_beat_period_s"].as_f64().unwrap();
    assert!((got - tb).abs() <= 1e-9 * tb, "sweep T_b {got} vs {tb}");
    // --above keeps the sparse path, which refuses the damped model.
    fails(
        &["modes", &car, "--sparse", "--count", "1", "--above", "1"],
        &["undamped modes", "damper", "dense path"],
    );
    // Past the dense limit: refused, naming the damping and the limit.
    let dir = tempfile::tempdir().unwrap();
    let n = 5001;
    let big = pencil(
        dir.path(),
        "damped",
        n,
        &chains(n, 1, true),
        "damping_matrix = { file = \"damped-M.mtx\" }\n[parameters]\nkg = \"10 N/m\"\n\
         [[spring]]\nvalue = \"kg\"\nstretch = { q1 = 1 }\n",
    );
    for args in [
        vec!["modes", &big, "--count", "2"],
        vec!["sweep", &big, "--param", "kg=1:2:2", "--count", "2"],
    ] {
        let out = beatlab().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8_lossy(&out.stderr);
        for needle in ["undamped modes", "damping_matrix", "n ≤ 5000", "5001"] {
            assert!(err.contains(needle), "{args:?}: {err}");
        }
    }
}

/// Item 9: a count of at least n/3 runs the dense solver (it computes every
/// mode in O(n³); the Lanczos basis of 2·count + 20 vectors costs more), and
/// the JSON says which solver ran; below n/3 the sparse path runs.
#[test]
fn a_count_of_a_third_of_n_or_more_runs_the_dense_solver() {
    let dir = tempfile::tempdir().unwrap();
    let n = 400;
    let model = chain(dir.path(), n);
    let model = model.to_str().unwrap();
    for count in ["134", "400"] {
        let r = json(&[
            "modes",
            model,
            "--sparse",
            "--count",
            count,
            "--no-shapes",
            "--json",
        ]);
        assert_eq!(r["path"], "dense", "count {count}");
        assert_eq!(r["path_reason"], "large-count");
        let modes = r["modes"].as_array().unwrap();
        assert_eq!(modes.len(), count.parse::<usize>().unwrap());
        for (j, m) in modes.iter().enumerate() {
            let want = closed_form(n, j + 1);
            let got = m["eigenvalue"].as_f64().unwrap();
            assert!(
                (got - want).abs() <= 1e-10 * want,
                "mode {}: {got} vs {want}",
                j + 1
            );
        }
    }
    let r = json(&[
        "modes",
        model,
        "--sparse",
        "--count",
        "133",
        "--no-shapes",
        "--json",
    ]);
    assert_eq!(r["path"], "sparse-shift-invert-lanczos");
    assert_eq!(r["modes"].as_array().unwrap().len(), 133);
    let text = beatlab()
        .args(["modes", model, "--sparse", "--count", "400", "--no-shapes"])
        .output()
        .unwrap();
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(
        text.starts_with("dense solver instead of the sparse path: 400 of 400 modes"),
        "{text}"
    );
}

/// Items 11 and 12 and `--above 0`: a shift exactly at a natural frequency
/// (a single chain, and two identical chains, whose eigenvalues are double)
/// is moved just below it and the mode at f is reported with its number;
/// beyond the spectrum the message says that no mode lies there and gives
/// the highest frequency; at 0 Hz on a free structure (K singular at σ = 0)
/// the lowest modes, rigid-body mode first.
#[test]
fn shifts_at_beyond_and_at_the_bottom_of_the_spectrum() {
    let dir = tempfile::tempdir().unwrap();
    let n = 1200;
    let one = pencil(dir.path(), "one", n, &chains(n, 1, true), "");
    let two = pencil(dir.path(), "two", 2 * n, &chains(n, 2, true), "");
    let hz = |lambda: f64| lambda.sqrt() / (2.0 * PI);
    for (model, copies) in [(&one, 1), (&two, 2)] {
        for j in [1, 7, 40] {
            let f = format!("{:.17e}", hz(closed_form(n, j)));
            let r = json(&[
                "modes",
                model,
                "--sparse",
                "--count",
                "3",
                "--above",
                &f,
                "--no-shapes",
                "--json",
            ]);
            let modes = r["modes"].as_array().unwrap();
            for (i, m) in modes.iter().enumerate() {
                // Mode (j − 1)·copies + 1 + i of the whole spectrum.
                let index = (j - 1) * copies + 1 + i;
                assert_eq!(
                    m["index"].as_u64().unwrap() as usize,
                    index,
                    "{model} j = {j}"
                );
                let want = closed_form(n, (index - 1) / copies + 1);
                let got = m["eigenvalue"].as_f64().unwrap();
                assert!(
                    (got - want).abs() <= 1e-10 * want,
                    "{model} j = {j}: {got} vs {want}"
                );
            }
        }
    }
    // Beyond the top: no modes, and the highest frequency (closed form).
    let top = hz(closed_form(n, n));
    let out = beatlab()
        .args(["modes", &one, "--sparse", "--count", "3", "--above", "11"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no modes lie at or above f = 11 Hz"), "{err}");
    let said: f64 = err
        .split("the highest is ")
        .nth(1)
        .and_then(|t| t.split(' ').next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("{err}"));
    assert!((said - top).abs() <= 1e-6 * top, "{said} vs {top}");
    // Inside, but fewer modes above than asked for: the count that lie there.
    let f = format!("{:.17e}", 0.5 * (hz(closed_form(n, n - 1)) + top));
    fails(
        &["modes", &one, "--sparse", "--count", "3", "--above", &f],
        &["only 1 of the 1200 eigenvalues", "ask for at most 1"],
    );
    // 0 Hz on a free–free chain: K is singular at σ = 0; the lowest modes.
    let free = pencil(dir.path(), "free", n, &chains(n, 1, false), "");
    let r = json(&[
        "modes",
        &free,
        "--sparse",
        "--count",
        "8",
        "--above",
        "0",
        "--no-shapes",
        "--json",
    ]);
    let modes = r["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 8);
    assert_eq!(modes[0]["rigid_body"], true);
    assert_eq!(modes[0]["eigenvalue"].as_f64().unwrap(), 0.0);
    for (j, m) in modes.iter().enumerate().skip(1) {
        let want = free_free(n, j + 1);
        let got = m["eigenvalue"].as_f64().unwrap();
        assert_eq!(m["index"].as_u64().unwrap() as usize, j + 1);
        assert!(
            (got - want).abs() <= 1e-10 * want,
            "mode {}: {got} vs {want}",
            j + 1
        );
    }
}

/// Issue 27 item 4 on the sparse path: `--units cpm` adds `frequency_cpm` =
/// 60·`frequency_hz` to every mode (nothing else changes) and the text's
/// f column is in cpm.
#[test]
fn sparse_modes_in_cpm() {
    let dir = tempfile::tempdir().unwrap();
    let model = chain(dir.path(), 1200);
    let model = model.to_str().unwrap();
    let args = ["modes", model, "--sparse", "--count", "3", "--no-shapes"];
    let base = json(&[&args[..], &["--json"]].concat());
    let mut v = json(&[&args[..], &["--json", "--units", "cpm"]].concat());
    assert_eq!(v["path"], "sparse-shift-invert-lanczos");
    for (m, b) in v["modes"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .zip(base["modes"].as_array().unwrap())
    {
        let cpm = m.as_object_mut().unwrap().remove("frequency_cpm");
        let hz = b["frequency_hz"].as_f64().unwrap();
        // (serde_json's parser may round the last bit of either.)
        let cpm = cpm.and_then(|c| c.as_f64()).unwrap();
        assert!(
            (cpm - 60.0 * hz).abs() <= 2.0 * f64::EPSILON * cpm,
            "{cpm} vs 60·{hz}"
        );
    }
    assert_eq!(v, base);
    let out = common::beatlab()
        .args(args)
        .args(["--units", "cpm"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("f (cpm)") && !text.contains("f (Hz)"),
        "{text}"
    );
}
