//! `beatlab identify` (issue 30): a refused record or option exits with
//! status 2, names the file, line and column (or the option) and what is
//! allowed, and writes nothing; a run's `--out` files say what `--json`
//! says (read back independently: the CSVs against the JSON); a refused
//! run keeps the previous files of its folder.
//!
//! The record `tests/fixtures/identify/free-decay.csv` is `beatlab simulate
//! models/paper-damped.toml --duration 2 --dt 0.005`'s t, x1, x2 with
//! Gaussian noise at 40 dB SNR per channel (Python `random.seed(30)`, six
//! significant digits).

mod common;

use common::{beatlab, fails, model};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> String {
    format!(
        "{}/tests/fixtures/identify/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// A record file with `text` in a fresh folder (kept alive by the guard).
fn record(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("rec.csv");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

/// Runs `identify` with `args` writing into `dir/out`; asserts status 2,
/// every needle in stderr, and that `dir/out` was not created.
#[track_caller]
fn refused_without_output(dir: &Path, args: &[&str], needles: &[&str]) {
    let out = dir.join("out");
    let mut all = vec!["identify"];
    all.extend_from_slice(args);
    let out_s = out.display().to_string();
    all.extend_from_slice(&["--out", &out_s]);
    fails(&all, needles);
    assert!(!out.exists(), "{args:?}: created {}", out.display());
}

#[test]
fn a_bad_cell_names_the_file_line_and_column_and_writes_nothing() {
    let (dir, path) = record("t,x1,x2\n0,0.01,0\n0.005,0.0099,abc\n0.01,0.0098,0.001\n");
    let p = path.display().to_string();
    refused_without_output(dir.path(), &[&p], &[&p, "line 3", "column 3", "abc"]);
}

#[test]
fn non_uniform_sampling_is_named() {
    let mut text = String::from("t,x1\n");
    for k in 0..400 {
        let t = if k == 200 { 1.0013 } else { k as f64 * 0.005 };
        text.push_str(&format!("{t},{}\n", (20.0 * t).cos()));
    }
    let (dir, path) = record(&text);
    let p = path.display().to_string();
    refused_without_output(dir.path(), &[&p], &[&p, "line 202", "column 1"]);
}

#[test]
fn a_missing_file_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("none.csv").display().to_string();
    refused_without_output(dir.path(), &[&p], &[&p]);
}

#[test]
fn bad_options_name_the_option_and_what_is_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let rec = fixture("free-decay.csv");
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["--orders", "2:x:2"],
            &["--orders MAX", "\"x\"", "whole number"],
        ),
        (&["--orders", "2:40"], &["--orders", "MIN:MAX:STEP"]),
        (&["--orders", "0:40:2"], &["--orders MIN = 0", "at least 1"]),
        (
            &["--orders", "2:40:0"],
            &["--orders STEP = 0", "at least 1"],
        ),
        (&["--band", "20:5"], &["--band", "0 ≤ low < high"]),
        (&["--band", "5"], &["--band", "LO:HI"]),
        (&["--band", "1:2 kg"], &["--band HI", "frequency"]),
        (&["--rate", "fast"], &["--rate"]),
        (&["--method", "lscf"], &["--method", "lscf", "era, ssi-cov"]),
        (&["--method", "pca"], &["pca", "era", "ssi-cov", "lscf"]),
        (&["--kind", "mobility"], &["--kind", "time record"]),
        (&["--vary", "c3=100:2000"], &["--model"]),
        (&["--write-model", "m.toml"], &["--vary"]),
    ];
    for (extra, needles) in cases {
        let mut args = vec![rec.as_str()];
        args.extend_from_slice(extra);
        refused_without_output(dir.path(), &args, needles);
    }
}

#[test]
fn a_model_that_cannot_be_updated_writes_neither_the_folder_nor_the_model() {
    let dir = tempfile::tempdir().unwrap();
    let rec = fixture("free-decay.csv");
    let m = model("paper-damped");
    let written = dir.path().join("m.toml");
    let w = written.display().to_string();
    refused_without_output(
        dir.path(),
        &[
            &rec,
            "--model",
            &m,
            "--vary",
            "nope=1:2",
            "--write-model",
            &w,
        ],
        &["--vary", "nope"],
    );
    assert!(!written.exists());
}

/// `a` and `b` within one unit in the last place: the CSV holds the
/// shortest round-trip digits, but serde_json's default parser (without its
/// `float_roundtrip` feature) may read the JSON's digits one ulp off.
#[track_caller]
fn same(a: f64, b: f64) {
    assert!(
        (a - b).abs() <= f64::EPSILON * a.abs().max(b.abs()),
        "{a} vs {b}"
    );
}

/// Parses a CSV of numbers (after its header) into rows.
fn rows(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut lines = text.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let body = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    (head, body)
}

#[test]
fn the_files_of_out_hold_what_json_prints() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let rec = fixture("free-decay.csv");
    let run = beatlab()
        .args(["identify", &rec, "--json", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: Value = serde_json::from_slice(&run.stdout).unwrap();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(json, summary);
    assert_eq!(json["channels"], serde_json::json!(["x1", "x2"]));
    // modes.csv: one row per mode, the same numbers as the JSON's.
    let (head, body) = rows(&std::fs::read_to_string(out.join("modes.csv")).unwrap());
    assert_eq!(head[1], "frequency_hz");
    assert_eq!(head[8..], ["x1_re", "x1_im", "x2_re", "x2_im"]);
    let modes = json["modes"].as_array().unwrap();
    assert!(modes.len() >= 2);
    assert_eq!(body.len(), modes.len());
    for (row, m) in body.iter().zip(modes) {
        let num = |i: usize| row[i].parse::<f64>().unwrap();
        same(num(1), m["undamped_frequency_hz"].as_f64().unwrap());
        same(num(3), m["damping_ratio"].as_f64().unwrap());
        same(num(5), m["uncertainty"]["frequency_hz"].as_f64().unwrap());
        assert_eq!(row[7], m["stable_orders"].to_string());
        same(num(10), m["shape"][1][0].as_f64().unwrap());
    }
    // stabilisation.csv: every pole of every order, in order.
    let (head, body) = rows(&std::fs::read_to_string(out.join("stabilisation.csv")).unwrap());
    assert_eq!(head, ["order", "frequency_hz", "damping_ratio", "status"]);
    let poles: Vec<(String, f64, String)> = json["diagram"]["orders"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|o| {
            o["poles"].as_array().unwrap().iter().map(move |p| {
                (
                    o["order"].to_string(),
                    p["frequency_hz"].as_f64().unwrap(),
                    p["status"].as_str().unwrap().to_string(),
                )
            })
        })
        .collect();
    assert_eq!(body.len(), poles.len());
    for (row, (order, f, status)) in body.iter().zip(&poles) {
        assert_eq!((&row[0], &row[3]), (order, status));
        same(row[1].parse::<f64>().unwrap(), *f);
    }
    for f in ["stabilisation.png", "stabilisation.svg"] {
        assert!(std::fs::metadata(out.join(f)).unwrap().len() > 1000, "{f}");
    }
}

#[test]
fn a_refused_run_keeps_the_previous_files() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("summary.json"), "previous").unwrap();
    let mut text = String::from("t,x1\n");
    for k in 0..100 {
        let x = if k == 40 {
            f64::NAN
        } else {
            (0.3 * k as f64).cos()
        };
        text.push_str(&format!("{},{x}\n", k as f64 * 0.01));
    }
    let (_keep, bad) = record(&text);
    fails(
        &[
            "identify",
            &bad.display().to_string(),
            "--out",
            &out.display().to_string(),
        ],
        &["line 42", "not finite"],
    );
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "previous"
    );
    let names: Vec<_> = std::fs::read_dir(&out).unwrap().collect();
    assert_eq!(names.len(), 1, "only the previous file: {names:?}");
}

#[test]
fn the_model_comparison_pairs_the_modes_and_writes_its_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o");
    let written = dir.path().join("updated.toml");
    let rec = fixture("free-decay.csv");
    let m = model("paper-damped");
    let run = beatlab()
        .args([
            "identify",
            &rec,
            "--model",
            &m,
            "--vary",
            "c3=1000:10000",
            "--json",
        ])
        .arg("--write-model")
        .arg(&written)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: Value = serde_json::from_slice(&run.stdout).unwrap();
    // The model's own frequencies, from an independent `modes` run.
    let modes = common::json(&["modes", &m, "--json"]);
    let pairs = json["comparison"]["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 2);
    for p in pairs {
        let i = p["model_mode"].as_u64().unwrap() as usize - 1;
        let f = modes["modes"][i]["frequency_hz"].as_f64().unwrap();
        assert_eq!(p["model_frequency_hz"].as_f64().unwrap(), f);
    }
    let text = std::fs::read_to_string(&written).unwrap();
    let c3 = json["update"]["parameters"][0]["updated_si"]
        .as_f64()
        .unwrap();
    // The written model is the updated one: its modes are the update's.
    let updated = common::json(&["modes", &written.display().to_string(), "--json"]);
    let after = &json["update"]["after"]["modes"];
    for m in after.as_array().unwrap() {
        let i = m["model_mode"].as_u64().unwrap() as usize - 1;
        let f = updated["modes"][i]["frequency_hz"].as_f64().unwrap();
        let g = m["model_frequency_hz"].as_f64().unwrap();
        assert!(
            (f - g).abs() <= 1e-9 * g,
            "mode {i}: {f} vs {g} (c3 = {c3}, {text})"
        );
    }
    for f in ["comparison.png", "comparison.svg"] {
        assert!(out.join(f).exists(), "{f}");
    }
}

#[test]
fn simulates_response_csv_is_refused_with_the_file_to_use_instead() {
    // `simulate`'s response.csv has `t` and the energies `T`, `U`, `E`: two
    // time columns by the header rule, and the message names the
    // measurement-like file that identify reads.
    let dir = tempfile::tempdir().unwrap();
    let sim = dir.path().join("sim");
    let sim_s = sim.display().to_string();
    beatlab()
        .args([
            "simulate",
            "paper",
            "--duration",
            "1",
            "--quiet",
            "--out",
            &sim_s,
        ])
        .assert()
        .success();
    let response = sim.join("response.csv").display().to_string();
    refused_without_output(
        dir.path(),
        &[&response],
        &[
            &response,
            "column 8",
            "two time columns",
            "simulate --sensors",
        ],
    );
}
