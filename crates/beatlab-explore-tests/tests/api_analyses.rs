//! The analyses of the API answer with the CLI's values: each answer's
//! summary is compared with what `beatlab <command> --json` prints for the
//! same model and overrides (as JSON values: the API's large answers are
//! compact), and its series or grid with closed forms and independent runs.

use crate::api_support::{beatlab, Served};
use beatlab_explore::Limits;
use serde_json::Value;

/// `beatlab ARGS --json` (with `--out` in a temporary folder when `out`),
/// parsed.
fn cli_json(args: &[&str], out: bool) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let mut cmd = std::process::Command::new(beatlab());
    cmd.args(args).arg("--json");
    if out {
        cmd.arg("--out").arg(dir.path());
    }
    let run = cmd.output().unwrap();
    assert!(
        run.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    serde_json::from_slice(&run.stdout).unwrap()
}

fn fixture(name: &str) -> String {
    format!(
        "{}/../beatlab-cli/tests/fixtures/{name}",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn simulate_has_the_cli_summary_and_series_that_keep_their_laws() {
    let s = Served::paper();
    let a = s.post(
        "/api/simulate",
        r#"{"set": {"c1": "2500 N/m"}, "duration_s": 4, "dt_s": 0.01}"#,
    );
    assert_eq!(a.status, 200, "{}", a.text());
    let v = a.json();
    let cli = cli_json(
        &[
            "simulate",
            "paper",
            "--set",
            "c1=2500 N/m",
            "--duration",
            "4",
            "--dt",
            "0.01",
        ],
        true,
    );
    assert_eq!(v["summary"], cli);
    let series = &v;
    let t: Vec<f64> = serde_json::from_value(series["time_s"].clone()).unwrap();
    assert_eq!(t.len(), 401);
    let dt = cli["dt_s"].as_f64().unwrap();
    for (k, tk) in t.iter().enumerate() {
        assert!(
            (tk - k as f64 * dt).abs() <= 1e-15 * (k as f64),
            "t{k} = {tk}"
        );
    }
    // The default start: x1 = 0.01 m, x2 = 0, at rest (the exact run's
    // modal sum at t = 0, to rounding).
    let at0 = |f: &str, j: usize| series[f][j][0].as_f64().unwrap();
    assert!((at0("x", 0) - 0.01).abs() <= 1e-15, "{}", at0("x", 0));
    for (f, j) in [("x", 1), ("v", 0), ("v", 1)] {
        assert!(at0(f, j).abs() <= 1e-14, "{f}{} = {}", j + 1, at0(f, j));
    }
    // The exact run conserves T + U to its reported drift.
    let e0 = cli["energy"]["initial_j"].as_f64().unwrap();
    let drift = cli["energy"]["max_relative_drift"].as_f64().unwrap();
    let (kin, pot) = (
        series["kinetic_j"].as_array().unwrap(),
        series["potential_j"].as_array().unwrap(),
    );
    for (k, u) in kin.iter().zip(pot) {
        let e = k.as_f64().unwrap() + u.as_f64().unwrap();
        assert!(
            ((e - e0) / e0).abs() <= drift * (1.0 + 1e-12) + 1e-300,
            "{e} vs {e0}"
        );
    }
    // The envelope bounds each coordinate and touches it (Eq. 13).
    for j in 0..2 {
        let x = series["x"][j].as_array().unwrap();
        let env = series["envelope"][j].as_array().unwrap();
        let mut touch = 0.0f64;
        for (x, e) in x.iter().zip(env) {
            let (x, e) = (x.as_f64().unwrap(), e.as_f64().unwrap());
            assert!(x.abs() <= e + 1e-12, "{x} > {e}");
            touch = touch.max(x.abs() / e.max(1e-300));
        }
        assert!(
            touch > 0.99,
            "x{} never reaches its envelope: {touch}",
            j + 1
        );
    }
    // A 100-coordinate chain has no two-mode envelope.
    let (_dir, file) = crate::api_support::chain_file(100);
    let chain = Served::model_with_limits(&file, Limits::DEFAULT);
    let a = chain.post("/api/simulate", r#"{"duration_s": 1, "dt_s": 0.01}"#);
    assert_eq!(a.status, 200, "{}", a.text());
    let v = a.json();
    assert_eq!(v["x"].as_array().unwrap().len(), 100);
    assert!(v["envelope"].is_null());
}

/// `series` answers the series named and no other (the page's four); the
/// energy at each coordinate sums to T + U of the full answer, sample by
/// sample, and the paper's start x1 = 10 mm holds all of it at t = 0; an
/// unknown series is a 400 naming the allowed ones.
#[test]
fn simulate_answers_the_series_asked_and_the_energy_at_each_coordinate() {
    let s = Served::paper();
    let full = s.post("/api/simulate", r#"{"duration_s": 2, "dt_s": 0.01}"#);
    assert_eq!(full.status, 200, "{}", full.text());
    let full = full.json();
    let asked = r#"{"duration_s": 2, "dt_s": 0.01, "series": ["x", "coordinate_energy_j", "envelope", "spectra"]}"#;
    let lean = s.post("/api/simulate", asked);
    assert_eq!(lean.status, 200, "{}", lean.text());
    let lean = lean.json();
    let keys: Vec<&String> = lean.as_object().unwrap().keys().collect();
    // (serde_json's map is sorted by key)
    assert_eq!(
        keys,
        [
            "coordinate_energy_j",
            "envelope",
            "spectra",
            "summary",
            "time_s",
            "x"
        ]
    );
    for f in [
        "summary",
        "time_s",
        "x",
        "coordinate_energy_j",
        "envelope",
        "spectra",
    ] {
        assert_eq!(lean[f], full[f], "{f}");
    }
    let e = full["coordinate_energy_j"].as_array().unwrap();
    assert_eq!(e.len(), 2);
    let e0 = full["summary"]["energy"]["initial_j"].as_f64().unwrap();
    let at = |f: &str, k: usize| full[f][k].as_f64().unwrap();
    let mut moved = 0.0f64;
    for k in 0..full["time_s"].as_array().unwrap().len() {
        let (e1, e2) = (e[0][k].as_f64().unwrap(), e[1][k].as_f64().unwrap());
        let total = at("kinetic_j", k) + at("potential_j", k);
        assert!(
            (e1 + e2 - total).abs() <= 1e-14 * e0,
            "sample {k}: {e1} + {e2} against {total}"
        );
        moved = moved.max(e2 / e0);
    }
    // All at x1 at the start (x2 = 0, at rest); then a part of it moves
    // to x2 and back each beat (0.32 of E for the paper's unequal pair).
    assert!((e[0][0].as_f64().unwrap() - e0).abs() <= 1e-14 * e0);
    assert!((0.3..0.34).contains(&moved), "E(x2) reached {moved} of E");
    let bad = s.post("/api/simulate", r#"{"series": ["x", "velocity"]}"#);
    assert_eq!(bad.status, 400, "{}", bad.text());
    assert!(
        bad.error().contains("\"velocity\"") && bad.error().contains("coordinate_energy_j"),
        "{}",
        bad.text()
    );
}

#[test]
fn simulate_starts_from_modal_amplitudes_and_phases_and_reports_them_back() {
    let s = Served::paper();
    // Mode 1 alone at 5 mm, phase π/2: x0 = 5 mm · ψ1, v0 = 0.
    let body = r#"{"modal": {"amplitudes": [0.005, 0.002], "phases_rad": [1.5707963267948966, 0.3]},
                   "duration_s": 2, "dt_s": 0.01}"#;
    let a = s.post("/api/simulate", body);
    assert_eq!(a.status, 200, "{}", a.text());
    let modal = &a.json()["summary"]["modal"];
    for (i, (amp, phase)) in [(0.005, std::f64::consts::FRAC_PI_2), (0.002, 0.3)]
        .into_iter()
        .enumerate()
    {
        let got_a = modal["amplitudes"][i].as_f64().unwrap();
        let got_p = modal["phases_rad"][i].as_f64().unwrap();
        assert!((got_a - amp).abs() <= 1e-12, "A{} = {got_a}", i + 1);
        assert!((got_p - phase).abs() <= 1e-9, "β{} = {got_p}", i + 1);
    }
    let a = s.post(
        "/api/simulate",
        r#"{"modal": {"amplitudes": [0.005], "phases_rad": [0, 0]}}"#,
    );
    assert_eq!(a.status, 422);
    assert!(a.error().contains("amplitudes"), "{}", a.text());
    let a = s.post(
        "/api/simulate",
        r#"{"x0": [0, 0], "modal": {"amplitudes": [0, 0], "phases_rad": [0, 0]}}"#,
    );
    assert_eq!(a.status, 400);
}

#[test]
fn simulate_refuses_a_wrong_start_and_too_many_samples() {
    let s = Served::paper();
    for (body, names) in [
        (r#"{"x0": [0.01]}"#, "x0 has 1 components"),
        (r#"{"duration_s": 1000, "dt_s": 0.001}"#, "at most 200000"),
        (r#"{"dt_s": -1}"#, "dt"),
        (r#"{"method": "euler"}"#, "exact, rk45, verlet, newmark"),
        (r#"{"mode": 3}"#, "mode"),
    ] {
        let a = s.post("/api/simulate", body);
        assert!(matches!(a.status, 400 | 422), "{body}: {}", a.text());
        assert!(a.error().contains(names), "{body}: {}", a.text());
    }
}

#[test]
fn map_is_the_cli_summary_and_its_cells_are_the_modes_beat_periods() {
    let s = Served::paper();
    let body = r#"{"x": "c1=1000:4000:7", "y": "c3=100:2000:5"}"#;
    let a = s.post("/api/map", body);
    assert_eq!(a.status, 200, "{}", a.text());
    let v = a.json();
    let cli = cli_json(
        &[
            "map",
            "paper",
            "--x",
            "c1=1000:4000:7",
            "--y",
            "c3=100:2000:5",
        ],
        true,
    );
    assert_eq!(v["summary"], cli);
    assert_eq!(v["summary"]["shape"], serde_json::json!([5, 7]));
    let values = v["values"].as_array().unwrap();
    assert_eq!(values.len(), 35);
    // Cell (i, j) is T_b of the model at x_j, y_i: row-major, as documented.
    let xs = cli["x"]["values"].as_array().unwrap();
    let ys = cli["y"]["values"].as_array().unwrap();
    for (i, j) in [(0, 0), (2, 3), (4, 6)] {
        let modes = s
            .post(
                "/api/modes",
                &format!(r#"{{"set": {{"c1": {}, "c3": {}}}}}"#, xs[j], ys[i]),
            )
            .json();
        let tb = modes["beat_period_s"].as_f64().unwrap();
        let cell = values[i * 7 + j].as_f64().unwrap();
        assert!((cell - tb).abs() <= 1e-9 * tb, "({i}, {j}): {cell} vs {tb}");
    }
}

#[test]
fn map_bounds_its_cells_and_names_a_bad_range() {
    let s = Served::paper();
    let a = s.post(
        "/api/map",
        r#"{"x": "c1=1000:4000:501", "y": "c3=100:2000:500"}"#,
    );
    assert_eq!(a.status, 400);
    assert!(a.error().contains("at most 250000"), "{}", a.text());
    let a = s.post("/api/map", r#"{"x": "c1=1000:4000", "y": "c3=100:2000:5"}"#);
    assert_eq!(a.status, 422);
    assert!(a.error().starts_with("x: "), "{}", a.text());
    let a = s.post(
        "/api/map",
        r#"{"x": "c1=1:2:3", "y": "c3=1:2:3", "quantity": "nope"}"#,
    );
    assert_eq!(a.status, 400);
    assert!(a.error().contains("beat-period"), "{}", a.text());
    let a = s.post("/api/map", r#"{"y": "c3=1:2:3"}"#);
    assert_eq!(a.status, 400);
    assert!(a.error().contains("`x`"), "{}", a.text());
}

/// `beatlab sweep paper --set c1=2500 N/m --param c3=100:20000:40 EXTRA --json`.
fn cli_sweep(extra: &[&str]) -> Value {
    let mut args = vec![
        "sweep",
        "paper",
        "--set",
        "c1=2500 N/m",
        "--param",
        "c3=100:20000:40",
    ];
    args.extend_from_slice(extra);
    cli_json(&args, false)
}

#[test]
fn sweep_is_the_cli_json() {
    let s = Served::paper();
    let a = s.post(
        "/api/sweep",
        r#"{"set": {"c1": "2500 N/m"}, "param": "c3=100:20000:40"}"#,
    );
    assert_eq!(a.status, 200, "{}", a.text());
    let cli = cli_sweep(&[]);
    assert_eq!(a.json(), cli);
    // "shapes": false is `sweep --no-shapes`: the same object less the
    // three shape fields of every mode (the veering still found from them).
    let lean = s.post(
        "/api/sweep",
        r#"{"set": {"c1": "2500 N/m"}, "param": "c3=100:20000:40", "shapes": false}"#,
    );
    assert_eq!(lean.status, 200, "{}", lean.text());
    let cli_lean = cli_sweep(&["--no-shapes"]);
    assert_eq!(lean.json(), cli_lean);
    let mut stripped = cli;
    let mut modes = 0;
    for point in stripped["points"].as_array_mut().unwrap() {
        for mode in point["modes"].as_array_mut().unwrap() {
            let m = mode.as_object_mut().unwrap();
            for field in ["shape_unit", "shape_mass_normalized", "amplitude_ratios"] {
                assert!(m.remove(field).is_some(), "{field} in the full sweep");
            }
            modes += 1;
        }
    }
    assert_eq!(modes, 80);
    assert!(!stripped["veering"].as_array().unwrap().is_empty());
    assert_eq!(lean.json(), stripped);
    let (lean_bytes, full_bytes) = (lean.text().len(), a.text().len());
    assert!(
        lean_bytes * 3 < full_bytes * 2,
        "{lean_bytes} bytes without shapes, {full_bytes} with"
    );
    let a = s.post("/api/sweep", r#"{"param": "c3=100:20000:10", "count": 1}"#);
    assert_eq!(a.status, 400);
    assert!(a.error().contains("sparse"), "{}", a.text());
    let a = s.post("/api/sweep", r#"{"param": "c3=100:20000:20001"}"#);
    assert_eq!(a.status, 400);
    assert!(a.error().contains("at most 20000"));
}

#[test]
fn sweep_columns_are_the_cli_json_and_the_points_values() {
    let s = Served::paper();
    let body = |extra: &str| {
        format!(
            r#"{{"set": {{"c1": "2500 N/m"}}, "param": "c3=100:20000:40", "log": true{extra}}}"#
        )
    };
    let a = s.post("/api/sweep", &body(r#", "layout": "columns""#));
    assert_eq!(a.status, 200, "{}", a.text());
    let cli = cli_sweep(&["--log", "--layout", "columns"]);
    assert_eq!(a.json(), cli);
    // The same numbers as the per-point layout's full modal analyses (the
    // kernels' own rounding apart), the same veering.
    let points = s.post("/api/sweep", &body(r#", "shapes": false"#)).json();
    let columns = a.json();
    assert_eq!(columns["layout"], "columns");
    assert_eq!(columns["values"], points["values"]);
    let close = |a: &serde_json::Value, b: &serde_json::Value, what: &str| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!((a - b).abs() <= 1e-12 * b.abs(), "{what}: {a} against {b}");
    };
    for (q, p) in points["points"].as_array().unwrap().iter().enumerate() {
        for (i, m) in p["modes"].as_array().unwrap().iter().enumerate() {
            close(&columns["frequency_hz"][i][q], &m["frequency_hz"], "f");
            close(&columns["omega_rad_s"][i][q], &m["omega_rad_s"], "ω");
        }
        close(&columns["beat_period_s"][q], &p["beat_period_s"], "T_b");
        assert_eq!(columns["degenerate"][q], p["degenerate"]);
    }
    assert_eq!(columns["frequency_hz"].as_array().unwrap().len(), 2);
    let (vc, vp) = (&columns["veering"][0], &points["veering"][0]);
    assert_eq!(vc["modes"], vp["modes"]);
    assert_eq!(vc["start_value"], vp["start_value"]);
    assert_eq!(vc["end_value"], vp["end_value"]);
    close(
        &vc["min_gap_value"],
        &vp["min_gap_value"],
        "the veering's minimum",
    );
    assert!(
        a.text().len() * 2
            < s.post("/api/sweep", &body(r#", "shapes": false"#))
                .text()
                .len(),
        "columns {} bytes",
        a.text().len()
    );
    for (extra, says) in [
        (
            r#", "layout": "columns", "shapes": true"#,
            "no shape vectors",
        ),
        (r#", "layout": "column""#, "columns"),
        (
            r#", "layout": "columns", "sparse": true, "count": 1"#,
            "dense",
        ),
    ] {
        let bad = s.post("/api/sweep", &body(extra));
        assert_eq!(bad.status, 400, "{extra}: {}", bad.text());
        assert!(bad.error().contains(says), "{extra}: {}", bad.text());
    }
}

#[test]
fn frf_has_the_cli_summary_and_its_peak_is_at_the_largest_value() {
    let model = fixture("absorber.toml");
    let s = Served::model_with_limits(&model, Limits::DEFAULT);
    let body =
        r#"{"input": "x1", "outputs": ["x1", "xa"], "from_hz": 1, "to_hz": 20, "points": 400}"#;
    let a = s.post("/api/frf", body);
    assert_eq!(a.status, 200, "{}", a.text());
    let v = a.json();
    let cli = cli_json(
        &[
            "frf", &model, "--input", "x1", "--output", "x1", "xa", "--freq", "1:20:400",
        ],
        true,
    );
    assert_eq!(v["summary"], cli);
    // The grid's largest |H| of x1 lies next to the refined peak of x1.
    let f: Vec<f64> = serde_json::from_value(v["frequencies_hz"].clone()).unwrap();
    let h: Vec<f64> = v["values"][0]
        .as_array()
        .unwrap()
        .iter()
        .map(|z| z["re"].as_f64().unwrap().hypot(z["im"].as_f64().unwrap()))
        .collect();
    let k = (0..h.len()).max_by(|a, b| h[*a].total_cmp(&h[*b])).unwrap();
    let df = f[1] - f[0];
    let peaks = cli["peaks"].as_array().unwrap();
    assert!(
        peaks.iter().any(
            |p| p["output"] == "x1" && (p["frequency_hz"].as_f64().unwrap() - f[k]).abs() <= df
        ),
        "{} Hz among {peaks:?}",
        f[k]
    );
    let a = s.post(
        "/api/frf",
        r#"{"input": "x9", "outputs": ["x1"], "from_hz": 1, "to_hz": 2, "points": 3}"#,
    );
    assert_eq!(a.status, 422);
    assert!(a.error().contains("x9"), "{}", a.text());
}

#[test]
fn tune_meets_a_beat_period_that_the_modes_confirm() {
    let s = Served::paper();
    let a = s.post(
        "/api/tune",
        r#"{"vary": ["c3=100:20000"], "targets": ["beat-period=4s"]}"#,
    );
    assert_eq!(a.status, 200, "{}", a.text());
    let v = a.json();
    assert_eq!(v["status"], "met", "{v}");
    let c3 = v["answer"]["parameters_si"]["c3"].as_f64().unwrap();
    let modes = s
        .post("/api/modes", &format!(r#"{{"set": {{"c3": {c3:?}}}}}"#))
        .json();
    let tb = modes["beat_period_s"].as_f64().unwrap();
    assert!((tb - 4.0).abs() <= 1e-9, "T_b = {tb}");
    let a = s.post(
        "/api/tune",
        r#"{"vary": ["c9=1:2"], "targets": ["beat-period=4s"]}"#,
    );
    assert_eq!(a.status, 422);
    assert!(a.error().contains("c9"), "{}", a.text());
}

#[test]
fn the_model_toml_is_a_download_that_reads_back_as_the_same_model() {
    for model in ["paper".to_string(), fixture("absorber.toml")] {
        let s = Served::model_with_limits(&model, Limits::DEFAULT);
        let set = if model == "paper" { "c1" } else { "ka" };
        let body = format!(r#"{{"set": {{"{set}": 2345.5}}}}"#);
        let a = s.post("/api/model.toml", &body);
        assert_eq!(a.status, 200, "{}", a.text());
        assert_eq!(a.header("content-type"), Some("text/plain; charset=utf-8"));
        assert!(a
            .header("content-disposition")
            .unwrap()
            .starts_with("attachment; filename="));
        // Written to a file and read by the CLI, it has the modes of the
        // model with the override.
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("exported.toml");
        std::fs::write(&file, &a.body).unwrap();
        let out = std::process::Command::new(beatlab())
            .args(["modes", file.to_str().unwrap(), "--json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let exported: Value = serde_json::from_slice(&out.stdout).unwrap();
        let served = s.post("/api/modes", &body).json();
        for k in 0..2 {
            assert_eq!(
                exported["modes"][k]["omega_rad_s"], served["modes"][k]["omega_rad_s"],
                "{model}"
            );
        }
    }
}
