//! `beatlab simulate`: files, summary and bad inputs.

use assert_cmd::Command;
use serde_json::Value;
use std::f64::consts::PI;

fn run(dir: &std::path::Path, args: &[&str]) -> std::process::Output {
    Command::cargo_bin("beatlab")
        .unwrap()
        .arg("simulate")
        .arg("--out")
        .arg(dir)
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn default_run_writes_three_files_and_prints_the_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &["--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "method",
        "dt_s",
        "samples",
        "energy",
        "max_error_vs_exact",
        "modal",
        "spectrum_peaks",
        "phase_lead_acc_vs_vel_deg",
    ] {
        assert!(v.get(key).is_some(), "summary lacks {key}");
    }
    assert_eq!(v["method"], "exact");
    assert_eq!(v["samples"], 10001);
    assert_eq!(v["dt_s"], 0.001);
    assert!(v["energy"]["max_relative_drift"].as_f64().unwrap() < 1e-12);
    assert_eq!(v["modal"]["amplitudes"].as_array().unwrap().len(), 2);
    let peaks = v["spectrum_peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 4, "two peaks in each coordinate");
    for p in peaks {
        assert!(p["relative_error"].as_f64().unwrap() <= 1e-4, "{p}");
    }
    for lead in v["phase_lead_acc_vs_vel_deg"].as_array().unwrap() {
        assert!((lead.as_f64().unwrap() - 90.0).abs() < 1.0);
    }
    let csv = std::fs::read_to_string(dir.path().join("response.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next().unwrap(), "t,x1,x2,v1,v2,a1,a2,T,U,E");
    assert_eq!(csv.lines().count(), 10002);
    let first: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.parse().unwrap())
        .collect();
    // x(0) = x0 up to the rounding of the modal projection.
    assert_eq!(first[0], 0.0);
    assert!(
        (first[1] - 0.01).abs() < 1e-17 && first[2].abs() < 1e-17,
        "{first:?}"
    );
    let spec = std::fs::read_to_string(dir.path().join("spectrum.csv")).unwrap();
    assert_eq!(spec.lines().next().unwrap(), "f,x1,x2");
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary, v);
}

#[test]
fn integrators_report_their_error_against_exact() {
    let dir = tempfile::tempdir().unwrap();
    for (method, bound) in [("verlet", 1e-2), ("newmark", 1e-2), ("rk45", 1e-8)] {
        let out = run(
            dir.path(),
            &[
                "--method",
                method,
                "--duration",
                "2 s",
                "--dt",
                "1 ms",
                "--json",
            ],
        );
        assert!(
            out.status.success(),
            "{method}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let e = v["max_error_vs_exact"].as_f64().unwrap();
        assert!(e > 0.0 && e < bound, "{method}: {e}");
    }
}

#[test]
fn pure_mode_start() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &["--mode", "2", "--json"]);
    assert!(out.status.success());
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let amps: Vec<f64> = v["modal"]["amplitudes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a.as_f64().unwrap())
        .collect();
    assert!(amps[0] < 1e-15 * amps[1], "only mode 2 excited: {amps:?}");
}

#[track_caller]
fn fails(args: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("sim");
    let out = run(&target, args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty());
    assert!(
        err.contains(needle),
        "{args:?}: stderr lacks {needle:?}: {err}"
    );
    assert!(
        !target.exists(),
        "{args:?}: output folder was created on error"
    );
}

#[test]
fn bad_inputs_exit_2_and_write_nothing() {
    fails(&["--dt", "0"], "dt = 0 is out of range");
    fails(&["--dt", "-1 ms"], "dt = -0.001 is out of range");
    fails(&["--dt", "nan"], "not finite");
    fails(
        &["--dt", "1 cm"],
        "--dt = \"1 cm\" is a length (m), but --dt must be a time (s)",
    );
    fails(&["--duration", "1e9"], "samples");
    fails(
        &["--x0", "0.01"],
        "has 1 components, but the model has 2 coordinates",
    );
    fails(
        &["--x0", "0.01,1 kg"],
        "must be a length (m) or dimensionless",
    );
    fails(&["--method", "euler"], "invalid value 'euler'");
    fails(
        &["--rtol", "1e-8"],
        "--rtol and --atol apply only to --method rk45",
    );
    fails(
        &["--method", "rk45", "--rtol", "2"],
        "--rtol = 2 is out of range: 0 < rtol < 1",
    );
    fails(
        &["--method", "rk45", "--atol=-1"],
        "--atol = -1 is out of range: a finite atol ≥ 0",
    );
    fails(
        &["--mode", "3"],
        "--mode = 3 is out of range: the model has modes 1 to 2",
    );
    fails(
        &["--mode", "0"],
        "--mode = 0 is out of range: the model has modes 1 to 2",
    );
    fails(&["--mode", "1", "--v0", "0,0"], "cannot be used with");
}

/// The three files are replaced together or not at all: with a folder in
/// the way of spectrum.csv the run fails (exit 2) and the previous
/// response.csv and summary.json are untouched, with no temporary left.
/// A successful run then replaces them and leaves no backup behind.
#[test]
fn files_are_replaced_together_or_not_at_all() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["response.csv", "summary.json"] {
        std::fs::write(dir.path().join(name), "old").unwrap();
    }
    std::fs::create_dir(dir.path().join("spectrum.csv")).unwrap();
    let out = run(dir.path(), &["--duration", "1"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("spectrum.csv"));
    let names = |d: &std::path::Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        names(dir.path()),
        ["response.csv", "spectrum.csv", "summary.json"]
    );
    for name in ["response.csv", "summary.json"] {
        assert_eq!(
            std::fs::read_to_string(dir.path().join(name)).unwrap(),
            "old"
        );
    }
    std::fs::remove_dir(dir.path().join("spectrum.csv")).unwrap();
    let out = run(dir.path(), &["--duration", "1"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        names(dir.path()),
        ["response.csv", "spectrum.csv", "summary.json"]
    );
    assert!(std::fs::read_to_string(dir.path().join("response.csv"))
        .unwrap()
        .starts_with("t,x1,x2,"));
}

// ---- Issue 24 items 19 and 20 (damped runs; helper `damped`) ----

/// `plot` draws a damped model with the same (damped) response as
/// `simulate`: panel 6's total energy is labelled with simulate's energy
/// dissipated, and shows the balance line E + W_d (before: "drift 2.0e-15"
/// of an undamped run while simulate reported 99.9 % dissipated).
#[test]
fn plot_panels_of_a_damped_model_show_simulates_damped_response() {
    let dir = tempfile::tempdir().unwrap();
    let model = format!(
        "{}/../../models/paper-damped.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    // plot's default start is x0 = (0.01, 0) m, v0 = 0: simulate's too.
    let out = run(dir.path(), &[&model, "--x0", "0.01,0", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let w = &v["work"];
    let dissipated = w["dissipated_energy_j"].as_f64().unwrap();
    let fraction = w["dissipated_fraction"].as_f64().unwrap();
    assert!(fraction > 0.99, "{w}");
    assert!(
        w["power_balance_relative_error"].as_f64().unwrap() <= 1e-10,
        "{w}"
    );
    assert_eq!(
        v["energy"]["max_relative_drift"], w["power_balance_relative_error"],
        "drift is the energy unaccounted for"
    );
    for p in v["spectrum_peaks"].as_array().unwrap() {
        assert_eq!(p["line"], "damped-mode", "{p}");
    }
    let svg = dir.path().join("6.svg");
    let plot = Command::cargo_bin("beatlab")
        .unwrap()
        .args(["plot", "6", &model, "--out"])
        .arg(&svg)
        .output()
        .unwrap();
    assert!(
        plot.status.success(),
        "{}",
        String::from_utf8_lossy(&plot.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    // What the window (2 s) dissipated, then the whole record (10 s).
    let label = format!(
        " J by t = 2 s, {} J over the {} s record)",
        beatlab_plot::format_value(dissipated),
        beatlab_plot::format_value(v["duration_s"].as_f64().unwrap())
    );
    assert!(text.contains(&label), "panel 6 lacks {label:?}");
    let by_window: f64 = text
        .split("total E (dissipated ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|x| x.parse().ok())
        .expect("the window's dissipated energy");
    // E(0) = ½·c-weighted x0² is 0.25 J here; by 2 s most of it is gone,
    // not all of what the record dissipates.
    assert!(
        by_window > 0.5 * dissipated && by_window < dissipated,
        "{by_window} of {dissipated}"
    );
    // "E + W_d − W_{in}": the subscripts are runs of their own (issue 27).
    for run in ["E + W", "d", "− W", "in", "(balance error"] {
        let element = text.split("<text").any(|t| {
            t.split_once('>')
                .is_some_and(|(_, body)| body.trim_start().starts_with(run))
        });
        assert!(element, "panel 6 lacks the text run {run:?}");
    }
    assert!(
        !text.contains("drift"),
        "a damped run has no energy drift label"
    );
    // Panel 7 marks the damped frequencies the peaks were compared with.
    let svg7 = dir.path().join("7.svg");
    Command::cargo_bin("beatlab")
        .unwrap()
        .args(["plot", "7", &model, "--out"])
        .arg(&svg7)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg7).unwrap();
    for l in v["spectral_lines"]["natural"].as_array().unwrap() {
        // f_{d,i} = … Hz: "f", subscript "d,i", then the value.
        let sub = format!("\nd,{}\n", l["mode"].as_u64().unwrap());
        let value = format!("= {:.3} Hz", l["frequency_hz"].as_f64().unwrap());
        assert!(text.contains(&sub), "panel 7 lacks {sub:?}");
        assert!(text.contains(&value), "panel 7 lacks {value:?}");
    }
}

/// Panel 1 of a one-coordinate model (one mode: no beat envelope) is drawn;
/// it used to index a second mode and panic.
#[test]
fn plot_displacement_of_a_one_mode_model() {
    let dir = tempfile::tempdir().unwrap();
    let model = format!(
        "{}/../../models/pendulum-pushed.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let svg = dir.path().join("1.svg");
    Command::cargo_bin("beatlab")
        .unwrap()
        .args(["plot", "1", &model, "--out"])
        .arg(&svg)
        .assert()
        .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("\nth\n") && !text.contains("envelope"));
}

// ---- issue 24: aliasing (item 4) and the rk45 work bound (item 8) ----

#[test]
fn a_natural_frequency_above_nyquist_withholds_the_peak_comparison() {
    // Δt = 0.1 s: f_N = 5 Hz < f2 = 5.7108 Hz, which appears at
    // 10 − 5.7108 = 4.2892 Hz. That alias used to be matched to f1 (45 %
    // "error") and its a-over-v phase reported as −90°.
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &["--duration", "100", "--dt", "0.1", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("warning") && err.contains("Nyquist") && err.contains("f2"),
        "{err}"
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let ny = &v["nyquist"];
    assert_eq!(ny["nyquist_hz"], 5.0);
    assert_eq!(ny["peaks_and_phases"], "withheld");
    let above = ny["at_or_above_nyquist"].as_array().unwrap();
    assert_eq!(above.len(), 1, "{above:?}");
    assert_eq!(above[0]["mode"], 2);
    let f2 = above[0]["frequency_hz"].as_f64().unwrap();
    let alias = above[0]["alias_hz"].as_f64().unwrap();
    assert!(
        (alias - (10.0 - f2)).abs() < 1e-12,
        "{alias} vs {}",
        10.0 - f2
    );
    assert!(v["spectrum_peaks"].as_array().unwrap().is_empty());
    assert!(v["phase_lead_acc_vs_vel_deg"]
        .as_array()
        .unwrap()
        .iter()
        .all(Value::is_null));
    // The text says so too, and prints no comparison.
    let text = run(dir.path(), &["--duration", "100", "--dt", "0.1"]);
    let stdout = String::from_utf8_lossy(&text.stdout);
    assert!(
        stdout.contains("Nyquist") && !stdout.contains("relative error"),
        "{stdout}"
    );
    // Resolved (Δt = 0.05 s, f_N = 10 Hz): compared as before.
    let ok = run(dir.path(), &["--duration", "100", "--dt", "0.05", "--json"]);
    assert!(String::from_utf8_lossy(&ok.stderr).is_empty());
    let v: Value = serde_json::from_slice(&ok.stdout).unwrap();
    assert_eq!(v["nyquist"]["peaks_and_phases"], "made");
    // Both modes in both coordinates, at the closed-form frequencies
    // f_j = √λ_j/2π, λ = roots of 48λ² − 78500λ + 21.5·10⁶ (the paper's).
    let peaks = v["spectrum_peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 4, "{peaks:?}");
    let (a, b, c): (f64, f64, f64) = (48.0, 78_500.0, 21_500_000.0);
    let sd = (b * b - 4.0 * a * c).sqrt();
    let f = [2.0 * c / (b + sd), (b + sd) / (2.0 * a)].map(|l| l.sqrt() / (2.0 * PI));
    for p in peaks {
        let j = p["mode"].as_u64().unwrap() as usize;
        let analytic = p["analytic_hz"].as_f64().unwrap();
        assert!(
            (analytic - f[j - 1]).abs() <= 8.0 * f64::EPSILON * f[j - 1],
            "{p}"
        );
        let found = p["frequency_hz"].as_f64().unwrap();
        let rel = p["relative_error"].as_f64().unwrap();
        assert!(
            ((found - analytic).abs() / analytic - rel).abs() <= 1e-6 * rel + 1e-18,
            "{p}"
        );
        assert!(rel <= 1e-8, "{p}");
    }
}

/// `simulate` with a time limit, so that a run without a work bound fails
/// instead of hanging.
fn run_within(dir: &std::path::Path, args: &[&str], secs: u64) -> std::process::Output {
    Command::cargo_bin("beatlab")
        .unwrap()
        .arg("simulate")
        .arg("--out")
        .arg(dir)
        .args(args)
        .timeout(std::time::Duration::from_secs(secs))
        .output()
        .unwrap()
}

#[test]
fn an_rk45_run_beyond_the_step_limit_is_refused_before_it_starts() {
    // ω₁ = 2.40 rad/s over 10¹² s: at least ~10¹² steps. It used to run
    // forever (1001 samples pass the sample cap).
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("o");
    let started = std::time::Instant::now();
    let pendulum = format!(
        "{}/../../models/double-pendulum.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = run_within(
        &out_dir,
        &[
            &pendulum,
            "--nonlinear",
            "--x0",
            "0.1,0",
            "--duration",
            "1e12",
            "--dt",
            "1e9",
        ],
        60,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("max_steps = 10000000") && err.contains("--max-steps"),
        "{err}"
    );
    assert!(started.elapsed().as_secs() < 20, "not refused up front");
    assert!(!out_dir.exists(), "nothing written");
    // The linear free run too (exact is unaffected: it takes no steps).
    let out = run_within(
        &out_dir,
        &["--method", "rk45", "--duration", "1e12", "--dt", "1e9"],
        60,
    );
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = run_within(&out_dir, &["--duration", "1e12", "--dt", "1e9"], 60);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_forced_rk45_run_stops_at_the_step_limit() {
    // A forced run has no estimate up front (a slow load need not excite
    // the natural frequencies): it is stopped by the count.
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("o");
    let out = run_within(
        &out_dir,
        &[
            "--force",
            "x1=10*sin(2*pi*3*t)",
            "--duration",
            "1e9",
            "--dt",
            "1e6",
            "--max-steps",
            "20000",
        ],
        60,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("max_steps = 20000") && err.contains("reached t ="),
        "{err}"
    );
    assert!(!out_dir.exists());
    // Within the limit it runs (10 s need some 10⁴ steps).
    let out = run_within(
        &out_dir,
        &[
            "--force",
            "x1=10*sin(2*pi*3*t)",
            "--duration",
            "10",
            "--max-steps",
            "1000000",
            "--json",
        ],
        60,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let attempts =
        v["stats"]["steps"].as_u64().unwrap() + v["stats"]["rejected_steps"].as_u64().unwrap();
    assert!(attempts < 1_000_000, "{attempts}");
    // --max-steps belongs to rk45.
    let out = run_within(&out_dir, &["--method", "verlet", "--max-steps", "10"], 60);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-steps"));
}

// ---- Issue 27 item 3: defaults that fit any model ----

/// Without --x0 the start fits the model — x0 = (0.01, 0, 0) m on three
/// masses, (0.01) m on one coordinate (the library's `default_x0`) — and
/// the text says which start it took; its energy is ½x0ᵀKx0.
#[test]
fn the_default_start_fits_any_model_and_says_what_it_used() {
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.toml");
    std::fs::write(
        &one,
        "coordinates = [\"x\"]\n[parameters]\nm = \"2 kg\"\nk = \"800 N/m\"\n\
         [[inertia]]\nvalue = \"m\"\nvelocity = { x = 1 }\n\
         [[spring]]\nvalue = \"k\"\nstretch = { x = 1 }\n",
    )
    .unwrap();
    let three = format!(
        "{}/../../models/three-mass.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    // ½·(k1 + k2)·0.01² for the chain, ½·k·0.01² for the oscillator, J.
    let cases = [
        (
            three.as_str(),
            vec![0.01, 0.0, 0.0],
            0.5 * 1500.0 * 1e-4,
            "x1",
        ),
        (one.to_str().unwrap(), vec![0.01], 0.5 * 800.0 * 1e-4, "x"),
    ];
    for (model, x0, e0, first) in cases {
        let out = run(
            &dir.path().join("sim"),
            &[model, "--duration", "1", "--json"],
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let used: Vec<f64> = v["x0_m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(used, x0, "{model}");
        let e = v["energy"]["initial_j"].as_f64().unwrap();
        assert!((e - e0).abs() <= 1e-14 * e0, "{model}: E0 = {e}, want {e0}");
        let out = run(&dir.path().join("sim"), &[model, "--duration", "1"]);
        let text = String::from_utf8_lossy(&out.stdout);
        let shown: Vec<String> = x0.iter().map(|x| x.to_string()).collect();
        let want = format!(
            "start x0 = ({}): the default, 0.01 m (or rad) on {first} and 0 elsewhere; give --x0 to choose",
            shown.join(", ")
        );
        assert!(text.contains(&want), "{model}: lacks {want:?}:\n{text}");
    }
    // plot takes the same default start on one coordinate (it panicked
    // drawing a two-mode envelope for one mode).
    let out = Command::cargo_bin("beatlab")
        .unwrap()
        .args([
            "plot",
            "displacement",
            one.to_str().unwrap(),
            "--duration",
            "1",
            "--out",
        ])
        .arg(dir.path().join("d.svg"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A start given is not announced as a default.
    let out = run(
        &dir.path().join("sim"),
        &[&three, "--duration", "1", "--x0", "0,1 cm,0"],
    );
    assert!(out.status.success());
    assert!(!String::from_utf8_lossy(&out.stdout).contains("start x0"));
}

/// A wrong --x0 typed is still refused with the text typed; a default
/// that does not fit is called the default, never quoted as if typed.
#[test]
fn a_wrong_x0_quotes_the_typed_text_and_a_refused_default_says_so() {
    let three = format!(
        "{}/../../models/three-mass.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    fails(
        &[&three, "--x0", "0.01,0"],
        "--x0 = \"0.01,0\" has 2 components, but the model has 3 coordinates",
    );
    fails(
        &["--duration", "1e-4"],
        "--dt = 0.001 (the default) is out of range: a step no longer than the duration",
    );
    fails(
        &["--dt", "20"],
        "--dt = 20 is out of range: a step no longer than the duration 10 s (the default --duration)",
    );
}

#[test]
fn angular_initial_velocities_count_radians() {
    // An angle coordinate's v0 in Hz or rpm is 2π rad/s per turn/s (it was
    // taken as 1 rad/s per turn/s before turns were told from radians).
    let dir = tempfile::tempdir().unwrap();
    let text = |v0: &str| {
        let o = run(dir.path(), &["pendulums", "--v0", v0, "--duration", "1"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    let rad_s = text(&format!("{},0", 2.0 * PI));
    assert_eq!(text("1 Hz,0"), rad_s);
    assert_eq!(
        text("360 deg/s,0 rpm"),
        text(&format!("{} rad/s,0", 2.0 * PI))
    );
}

/// Issue 27 item 4: `simulate --units rpm`: spectrum.csv's first column is
/// `f_rpm` = 60·f value by value (the amplitudes unchanged), the text's
/// spectral peaks are in rpm; summary.json and response.csv unchanged; an
/// unknown unit exits 2 naming the allowed ones.
#[test]
fn spectrum_in_rpm() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let base = run(a.path(), &[]);
    let rpm = run(b.path(), &["--units", "rpm"]);
    assert!(base.status.success() && rpm.status.success());
    let read = |d: &tempfile::TempDir, f: &str| std::fs::read_to_string(d.path().join(f)).unwrap();
    for f in ["summary.json", "response.csv"] {
        assert_eq!(read(&a, f), read(&b, f), "{f}");
    }
    let (hz, per_min) = (read(&a, "spectrum.csv"), read(&b, "spectrum.csv"));
    assert_eq!(per_min.lines().next(), Some("f_rpm,x1,x2"));
    assert_eq!(hz.lines().count(), per_min.lines().count());
    for (h, r) in hz.lines().zip(per_min.lines()).skip(1) {
        let (fh, rest_h) = h.split_once(',').unwrap();
        let (fr, rest_r) = r.split_once(',').unwrap();
        assert_eq!(rest_h, rest_r);
        assert_eq!(
            fr.parse::<f64>().unwrap(),
            60.0 * fh.parse::<f64>().unwrap()
        );
    }
    let peaks = |o: &std::process::Output, unit: &str| -> Vec<f64> {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter(|l| l.starts_with("peak "))
            .map(|l| {
                let v = l.split(": ").nth(1).unwrap();
                let (n, rest) = v.split_once(' ').unwrap();
                assert!(rest.starts_with(&format!("{unit} (FFT bin")), "{l}");
                n.parse().unwrap()
            })
            .collect()
    };
    let (ph, pr) = (peaks(&base, "Hz"), peaks(&rpm, "rpm"));
    assert!(!ph.is_empty() && ph.len() == pr.len());
    for (h, r) in ph.iter().zip(&pr) {
        // Both printed to 6 decimals.
        assert!(
            (r - 60.0 * h).abs() <= 60.0 * 5e-7 + 5e-7,
            "{r} rpm vs {h} Hz"
        );
    }
    // The analytic lines name their quantity: f in Hz and rpm, ω in rad/s.
    let c = tempfile::tempdir().unwrap();
    let rad = run(c.path(), &["--units", "rad/s"]);
    assert!(rad.status.success());
    let named = |o: &std::process::Output, what: &str| {
        String::from_utf8_lossy(&o.stdout)
            .lines()
            .filter(|l| l.starts_with("peak "))
            .all(|l| l.contains(what))
    };
    assert!(named(&base, "analytic f") && named(&rpm, "analytic f"));
    assert!(
        named(&rad, "analytic ω"),
        "{}",
        String::from_utf8_lossy(&rad.stdout)
    );
    let (pw, ph2) = (peaks(&rad, "rad/s"), peaks(&base, "Hz"));
    for (w, h) in pw.iter().zip(&ph2) {
        assert!(
            (w - 2.0 * std::f64::consts::PI * h).abs() <= 2e-6 * w.max(1.0),
            "{w} vs {h}"
        );
    }
    let bad = run(a.path(), &["--units", "rev"]);
    assert_eq!(bad.status.code(), Some(2));
    let err = String::from_utf8_lossy(&bad.stderr);
    for n in ["rev", "hz", "rad/s", "rpm", "cpm"] {
        assert!(err.contains(n), "{err}");
    }
}

/// free-pair has a rigid-body mode: its drift and offset are low-frequency
/// content that is no line, not a peak of mode 2 at 100 % error (issue 27's
/// figure review: panel 8 drew it as a refined peak).
#[test]
fn a_rigid_body_modes_content_is_no_spectral_peak() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &["free-pair", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let peaks = v["spectrum_peaks"].as_array().unwrap();
    assert!(!peaks.is_empty());
    for p in peaks {
        assert_eq!(p["mode"], 2, "{p}");
        assert!(p["relative_error"].as_f64().unwrap() < 1e-6, "{p}");
    }
}

/// The coupled pendulums beat with T_b = 8.77 s (f1 = 0.4985, f2 = 0.6125
/// Hz): the default record is ⌈4·T_b⌉ = 36 s, the text says so, and each
/// coordinate's spectrum shows both lines within 1e-3 of the closed form
/// (a 10 s record merged them into one peak, 7–11 % off). `--duration`
/// given is used as given.
#[test]
fn a_slow_beat_gets_a_record_long_enough_to_resolve_its_lines() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(dir.path(), &["pendulums", "--json"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["duration_s"], 36.0);
    let peaks = v["spectrum_peaks"].as_array().unwrap();
    for q in ["th1", "th2"] {
        for mode in [1, 2] {
            let p = peaks
                .iter()
                .find(|p| p["coordinate"] == q && p["mode"] == mode)
                .unwrap_or_else(|| panic!("{q} has no peak of mode {mode}: {peaks:?}"));
            assert!(p["relative_error"].as_f64().unwrap() < 1e-3, "{p}");
        }
    }
    let text = run(dir.path(), &["pendulums"]);
    let text = String::from_utf8(text.stdout).unwrap();
    assert!(
        text.contains("duration 36 s: the default for this model"),
        "{text}"
    );
    let given = run(dir.path(), &["pendulums", "--duration", "10", "--json"]);
    let v: Value = serde_json::from_slice(&given.stdout).unwrap();
    assert_eq!(v["duration_s"], 10.0);
}

/// The 5-mass chain started in its mode 2: x3 is that mode's node and moves
/// by rounding only (~1e-18 m against 1e-2 m), so it has no peaks and a
/// null phase lead; every moving coordinate has its peak at f₂ and
/// a leading v by 90°.
#[test]
fn a_coordinate_at_a_node_has_no_peaks_and_no_phase() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(
        dir.path(),
        &["chain", "--mode", "2", "--duration", "1", "--json"],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let leads = v["phase_lead_acc_vs_vel_deg"].as_array().unwrap();
    assert_eq!(leads.len(), 5);
    for (j, lead) in leads.iter().enumerate() {
        if j == 2 {
            assert!(lead.is_null(), "x3's phase lead {lead}");
        } else {
            let deg = lead.as_f64().unwrap();
            assert!((deg - 90.0).abs() < 1.0, "x{}'s phase lead {deg}", j + 1);
        }
    }
    let peaks = v["spectrum_peaks"].as_array().unwrap();
    let f2 = v["modal"]["frequencies_hz"][1].as_f64().unwrap();
    let mut coordinates: Vec<&str> = peaks
        .iter()
        .map(|p| p["coordinate"].as_str().unwrap())
        .collect();
    coordinates.dedup();
    assert_eq!(coordinates, ["x1", "x2", "x4", "x5"], "{peaks:?}");
    for p in peaks {
        let f = p["frequency_hz"].as_f64().unwrap();
        assert!((f - f2).abs() < 0.05 * f2, "{p}");
    }
}
