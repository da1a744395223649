//! `beatlab modes` outputs sized to what was asked (issue 26): above a small
//! model (n > 50) the JSON leaves M and K out and says so, `--matrices DIR`
//! writes them as `.npy` (read back here by the format's specification and
//! compared with the model's matrices entry by entry) and the JSON names
//! the files; the text summarises a large model unless `--all`; a bad
//! `--matrices` path fails with status 2 and leaves no file at all. Small
//! models keep their bytes: the golden test pins them.

mod common;

use common::{beatlab, fails, json, matrix_model, read_npy_f8};
use serde_json::Value;
use std::fmt::Write;
use std::path::{Path, PathBuf};

/// A chain of n coordinates from Matrix Market files: M = diag(1 + i/n)
/// with a coupling 0.25 between neighbours (consistent-mass-like, not
/// diagonal), K = tridiag(−1000, 2000 + 10 i, −1000). Returns the model and
/// the dense M and K it defines (every entry exact in binary).
fn chain(dir: &Path, n: usize) -> (PathBuf, Vec<f64>, Vec<f64>) {
    let (mut m, mut k) = (vec![0.0; n * n], vec![0.0; n * n]);
    let mut mm = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    let mut kk = mm.clone();
    for i in 0..n {
        let (mi, ki) = (1.0 + i as f64 / 64.0, 2000.0 + 10.0 * i as f64);
        m[i * n + i] = mi;
        k[i * n + i] = ki;
        let _ = writeln!(mm, "{} {} {mi}", i + 1, i + 1);
        let _ = writeln!(kk, "{} {} {ki}", i + 1, i + 1);
        if i + 1 < n {
            for (a, v) in [(&mut m, 0.25), (&mut k, -1000.0)] {
                a[i * n + i + 1] = v;
                a[(i + 1) * n + i] = v;
            }
            let _ = writeln!(mm, "{} {} 0.25", i + 2, i + 1);
            let _ = writeln!(kk, "{} {} -1000", i + 2, i + 1);
        }
    }
    let model = matrix_model(dir, n, &mm, &kk);
    (model, m, k)
}

/// Every entry of `dir`, hidden ones too, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

fn text(args: &[&str]) -> String {
    let out = beatlab().arg("modes").args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn above_50_coordinates_the_json_leaves_m_and_k_out_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    for (n, rows) in [(50, true), (51, false), (60, false)] {
        let sub = dir.path().join(n.to_string());
        std::fs::create_dir(&sub).unwrap();
        let (model, m, _) = chain(&sub, n);
        let v = json(&["modes", model.to_str().unwrap(), "--json", "--no-shapes"]);
        assert_eq!(v.get("mass_matrix").is_some(), rows, "n = {n}");
        assert_eq!(v.get("stiffness_matrix").is_some(), rows, "n = {n}");
        assert_eq!(v.get("matrices").is_some(), !rows, "n = {n}");
        if rows {
            assert_eq!(v["mass_matrix"][0][0], m[0]);
            assert_eq!(v["mass_matrix"][0][1], m[1]);
        } else {
            let why = v["matrices"]["omitted"].as_str().unwrap();
            assert!(why.starts_with(&format!("n = {n} > 50: ")), "{why}");
            assert!(why.contains("--matrices DIR"), "{why}");
        }
        // Everything else is there.
        assert_eq!(v["modes"].as_array().unwrap().len(), n);
        assert!(v["checks"]["residual_max"].as_f64().unwrap() < 1e-12);
    }
}

#[test]
fn matrices_writes_m_and_k_as_npy_and_the_json_names_them() {
    let dir = tempfile::tempdir().unwrap();
    let n = 60;
    let (model, m, k) = chain(dir.path(), n);
    let out = dir.path().join("new/mats");
    let v = json(&[
        "modes",
        model.to_str().unwrap(),
        "--json",
        "--no-shapes",
        "--matrices",
        out.to_str().unwrap(),
    ]);
    assert!(v.get("mass_matrix").is_none() && v.get("stiffness_matrix").is_none());
    for (key, want) in [("mass_matrix", &m), ("stiffness_matrix", &k)] {
        let path = out.join(format!("{key}.npy"));
        assert_eq!(v["matrices"][key], path.display().to_string());
        let (shape, got) = read_npy_f8(&std::fs::read(&path).unwrap());
        assert_eq!(shape, [n, n], "{key}");
        assert_eq!(&got, want, "{key}: row-major (C order), every entry exact");
    }
    assert_eq!(names(&out), ["mass_matrix.npy", "stiffness_matrix.npy"]);
    // The text run writes the same files and says where.
    let out2 = dir.path().join("text");
    let t = text(&[
        model.to_str().unwrap(),
        "--matrices",
        out2.to_str().unwrap(),
    ]);
    assert!(t.contains(&format!(
        "written to {}",
        out2.join("mass_matrix.npy").display()
    )));
    for name in ["mass_matrix.npy", "stiffness_matrix.npy"] {
        assert_eq!(
            std::fs::read(out.join(name)).unwrap(),
            std::fs::read(out2.join(name)).unwrap()
        );
    }
}

#[test]
fn matrices_of_a_small_model_are_files_too_when_asked() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    let v = json(&[
        "modes",
        "paper",
        "--json",
        "--matrices",
        out.to_str().unwrap(),
    ]);
    assert!(v.get("mass_matrix").is_none());
    let (shape, got) = read_npy_f8(&std::fs::read(out.join("mass_matrix.npy")).unwrap());
    assert_eq!((shape, got), (vec![2, 2], vec![14.0, 6.0, 6.0, 6.0]));
    let (_, got) = read_npy_f8(&std::fs::read(out.join("stiffness_matrix.npy")).unwrap());
    assert_eq!(got, [5000.0, 1500.0, 1500.0, 4750.0]);
    // Without the flag the paper's JSON has the rows, as always.
    let v = json(&["modes", "paper", "--json"]);
    assert_eq!(
        v["mass_matrix"],
        serde_json::json!([[14.0, 6.0], [6.0, 6.0]])
    );
    assert!(v.get("matrices").is_none());
}

/// The rows of the table under `header` up to the first blank line.
fn table<'a>(t: &'a str, header: &str) -> Vec<&'a str> {
    let start = t
        .find(header)
        .unwrap_or_else(|| panic!("no {header:?}:\n{t}"));
    t[start..]
        .lines()
        .skip(1)
        .take_while(|l| !l.is_empty())
        .collect()
}

#[test]
fn the_text_summarises_a_large_model_and_all_prints_every_line() {
    let dir = tempfile::tempdir().unwrap();
    let n = 60;
    let (model, _, _) = chain(dir.path(), n);
    let model = model.to_str().unwrap();
    let summary = text(&[model]);
    let all = text(&[model, "--all"]);
    // The modes table: header, 10 lowest, the omitted line, 5 highest, the
    // line about the shapes.
    let rows = table(&summary, "modes (K − k² M) φ = 0");
    assert_eq!(rows.len(), 1 + 10 + 1 + 5 + 1, "{summary}");
    assert!(rows[1].trim_start().starts_with("1 "));
    assert!(rows[10].trim_start().starts_with("10 "));
    assert_eq!(rows[11], "  … 45 modes omitted (11–55); --all prints them");
    assert!(rows[12].trim_start().starts_with("56 "));
    assert!(rows[16].trim_start().starts_with("60 "));
    assert!(rows[17].contains("--shapes-out FILE.npy writes them, --all prints them"));
    // The beats of the adjacent listed modes (1–2 … 9–10, 56–57 … 59–60)
    // and the longest.
    let beats = table(&summary, "beat period T_b");
    assert_eq!(beats.len(), 9 + 1 + 4 + 1, "{summary}");
    assert!(beats[0].starts_with("  modes 1–2: "));
    assert!(beats[8].starts_with("  modes 9–10: "));
    assert_eq!(
        beats[9],
        "  … 46 pairs omitted (modes 10–11 to 55–56); --all prints them"
    );
    assert!(beats[10].starts_with("  modes 56–57: "));
    assert!(beats[14].starts_with("  longest (the closest pair): modes "));
    assert!(!summary.contains("mass-normalised shapes"));
    // --all: every mode with its shape, every shape and ratio, every beat.
    assert_eq!(table(&all, "modes (K − k² M) φ = 0").len(), 1 + n);
    assert_eq!(table(&all, "mass-normalised shapes").len(), n);
    assert_eq!(table(&all, "amplitude ratios").len(), n);
    assert_eq!(table(&all, "beat period T_b").len(), n - 1);
    assert!(!all.contains("omitted"));
    // Every self-check in both, the same lines.
    assert_eq!(table(&summary, "self-checks"), table(&all, "self-checks"));
    assert!(summary.ends_with("  all passed\n"));
    assert!(summary.lines().count() < 80 && all.lines().count() > 4 * n);
    // The lines both print are the same.
    let first = |t: &str| {
        table(t, "modes (K − k² M) φ = 0")[1]
            .split("  [")
            .next()
            .map(str::to_owned)
    };
    assert_eq!(
        first(&summary).unwrap().trim_end(),
        first(&all).unwrap().trim_end()
    );
    // A small model prints everything without --all, byte for byte the same.
    assert_eq!(text(&["paper"]), text(&["paper", "--all"]));
}

#[test]
fn a_bad_matrices_path_fails_with_status_2_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let (model, _, _) = chain(dir.path(), 60);
    let model = model.to_str().unwrap();
    let before = names(dir.path());
    // DIR below a regular file: its folder cannot be made.
    let under_file = dir.path().join("M.mtx/mats");
    let shapes = dir.path().join("S.npy");
    let (u, s) = (under_file.to_str().unwrap(), shapes.to_str().unwrap());
    fails(
        &["modes", model, "--json", "--shapes-out", s, "--matrices", u],
        &["--matrices", "M.mtx/mats/mass_matrix.npy"],
    );
    assert_eq!(names(dir.path()), before, "no shapes file, no temporary");
    // A folder in the way of the second file: the first is not kept either.
    let mats = dir.path().join("mats");
    std::fs::create_dir_all(mats.join("stiffness_matrix.npy")).unwrap();
    fails(
        &[
            "modes",
            model,
            "--shapes-out",
            s,
            "--matrices",
            mats.to_str().unwrap(),
        ],
        &[
            "stiffness_matrix.npy",
            "a folder of that name is in the way",
        ],
    );
    assert_eq!(names(&mats), ["stiffness_matrix.npy"]);
    assert!(!shapes.exists());
    // Refused before the solve: a model whose solve fails (M not positive
    // definite) is not solved at all when the path cannot be written.
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        "coordinates = [\"a\", \"b\"]\nmass_matrix = [[1, 2], [2, 1]]\n\
         stiffness_matrix = [[1, 0], [0, 1]]\n",
    )
    .unwrap();
    let bad = bad.to_str().unwrap();
    fails(&["modes", bad, "--matrices", u], &["--matrices"]);
    fails(&["modes", bad], &["mass matrix is not positive definite"]);
    std::fs::remove_file(dir.path().join("bad.toml")).unwrap();
    // The sparse path has no dense M and K to write.
    let v: Vec<&str> = vec!["modes", model, "--sparse", "--count", "2", "--matrices", u];
    fails(
        &v,
        &["--matrices writes the dense M and K and needs the dense path"],
    );
    assert!(!dir.path().join("M.mtx").is_dir());
}

#[test]
fn shapes_out_without_shapes_keeps_only_the_file_and_its_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let (model, _, _) = chain(dir.path(), 60);
    let model = model.to_str().unwrap();
    let (a, b) = (dir.path().join("a.npy"), dir.path().join("b.npy"));
    let with: Value = json(&[
        "modes",
        model,
        "--json",
        "--shapes-out",
        a.to_str().unwrap(),
    ]);
    let without = json(&[
        "modes",
        model,
        "--json",
        "--no-shapes",
        "--shapes-out",
        b.to_str().unwrap(),
    ]);
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(with["modes"][0].get("shape_unit").is_some());
    for key in ["shape_unit", "shape_mass_normalized", "amplitude_ratios"] {
        assert!(without["modes"][0].get(key).is_none(), "{key}");
    }
    assert_eq!(
        with["modes"][59]["eigenvalue"],
        without["modes"][59]["eigenvalue"]
    );
}
