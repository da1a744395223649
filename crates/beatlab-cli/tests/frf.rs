//! `beatlab frf`, `plot frf`/`nyquist`, damped `modes` and forced `simulate`
//! on the command line: files, JSON, closed forms and refusals (exit 2,
//! nothing written).

mod common;

use common::{beatlab, fails, json, model};

#[test]
fn frf_writes_csv_and_summary_with_refined_peaks() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f");
    let v = json(&[
        "frf",
        &model("paper-damped"),
        "--input",
        "x1",
        "--output",
        "x1",
        "x2",
        "--freq",
        "0:10:2001",
        "--kind",
        "mobility",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["kind"], "mobility");
    assert_eq!(v["unit"], "m/(N·s)");
    assert_eq!(v["damping"], "classical");
    assert_eq!(v["path"], "modal");
    // Rayleigh targets put ζ = 2 % on both modes: each peak's half-power
    // estimate finds it (mobility peaks of light, separated modes).
    let peaks = v["peaks"].as_array().unwrap();
    let x1: Vec<_> = peaks.iter().filter(|p| p["output"] == "x1").collect();
    assert_eq!(x1.len(), 2, "{peaks:?}");
    for (p, f) in x1.iter().zip([2.96852322, 5.71081938]) {
        let fp = p["frequency_hz"].as_f64().unwrap();
        assert!((fp - f).abs() < 2e-3 * f, "{fp} vs {f}");
        let z = p["damping_ratio_estimate"].as_f64().unwrap();
        assert!((z - 0.02).abs() < 2e-3, "ζ ≈ {z}");
    }
    let csv = std::fs::read_to_string(out.join("frf.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "f_hz,x1_re,x1_im,x1_abs,x1_phase_deg,x2_re,x2_im,x2_abs,x2_phase_deg"
    );
    assert_eq!(lines.count(), 2001);
}

#[test]
fn frf_of_an_undamped_model_has_infinite_peaks_at_the_natural_frequencies() {
    let dir = tempfile::tempdir().unwrap();
    let v = json(&[
        "frf",
        "paper",
        "--input",
        "x1",
        "--output",
        "x1",
        "--freq",
        "0:10:101",
        "--out",
        dir.path().join("u").to_str().unwrap(),
        "--json",
    ]);
    let peaks = v["peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 2);
    assert!(peaks[0]["magnitude"].is_null(), "∞ is null in JSON");
    // Exactly the natural frequencies of `modes`.
    let modes = json(&["modes", "paper", "--json"]);
    assert_eq!(peaks[0]["frequency_hz"], modes["modes"][0]["frequency_hz"]);
    assert_eq!(peaks[1]["frequency_hz"], modes["modes"][1]["frequency_hz"]);
    assert_eq!(v["damping"], "none");
}

#[test]
fn frf_refusals() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let o = out.to_str().unwrap();
    fails(
        &[
            "frf", "paper", "--input", "x9", "--output", "x1", "--freq", "0:10:11", "--out", o,
        ],
        &["--input x9", "x1, x2"],
    );
    fails(
        &[
            "frf", "paper", "--input", "x1", "--output", "y", "--freq", "0:10:11", "--out", o,
        ],
        &["--output y"],
    );
    fails(
        &[
            "frf", "paper", "--input", "x1", "--output", "x1", "--freq", "10:1:11", "--out", o,
        ],
        &["--freq", "START < STOP"],
    );
    fails(
        &[
            "frf", "paper", "--input", "x1", "--output", "x1", "--freq", "0:10:11", "--log",
            "--out", o,
        ],
        &["START > 0"],
    );
    fails(
        &[
            "frf",
            "paper",
            "--input",
            "x1",
            "--output",
            "x1",
            "--freq",
            "0:10 m:11",
            "--out",
            o,
        ],
        &[
            "--freq STOP = \"10 m\"",
            "must be a frequency (Hz, rad/s, rpm, cpm)",
        ],
    );
    assert!(!out.exists());
}

#[test]
fn damped_modes_in_text_and_json() {
    let v = json(&["modes", &model("quarter-car"), "--json"]);
    assert_eq!(v["damping"], "non-classical");
    let m = &v["damped"]["modes"][0];
    assert!(m["damping_ratio"].as_f64().unwrap() > 0.1);
    assert!(m["shape_complex"].is_array());
    let undamped = json(&["modes", "paper", "--json"]);
    assert_eq!(undamped["damping"], "none");
    assert!(undamped.get("damped").is_none());
    let out = beatlab()
        .args(["modes", &model("quarter-car")])
        .output()
        .unwrap();
    let s = String::from_utf8(out.stdout).unwrap();
    assert!(s.contains("damping: non-classical"), "{s}");
    assert!(s.contains("damped beat period"), "{s}");
}

#[test]
fn forced_simulation_reports_work_and_refuses_exact() {
    let dir = tempfile::tempdir().unwrap();
    let o = dir.path().join("s");
    let v = json(&[
        "simulate",
        &model("quarter-car"),
        "--x0",
        "0,0",
        "--base",
        "road=0.01*sin(2*pi*1.2*t)",
        "--duration",
        "5",
        "--out",
        o.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["method"], "rk45");
    let w = &v["work"];
    assert!(w["input_energy_j"].as_f64().unwrap() > 0.0);
    assert!(w["power_balance_relative_error"].as_f64().unwrap() < 1e-5);
    let never = dir.path().join("never");
    fails(
        &[
            "simulate",
            &model("quarter-car"),
            "--force",
            "body=10",
            "--method",
            "exact",
            "--out",
            never.to_str().unwrap(),
        ],
        &["--method exact is the free response"],
    );
    fails(
        &[
            "simulate",
            &model("quarter-car"),
            "--force",
            "roof=10",
            "--out",
            never.to_str().unwrap(),
        ],
        &["roof", "body, wheel"],
    );
    fails(
        &[
            "simulate",
            &model("quarter-car"),
            "--base",
            "sky=1",
            "--out",
            never.to_str().unwrap(),
        ],
        &["sky", "road"],
    );
    assert!(!never.exists());
}

#[test]
fn a_half_power_estimate_spoiled_by_a_nearby_zero_is_withheld() {
    // paper-damped's driving point x2: mode 1 (ζ = 0.02) peaks at 2.93 Hz
    // with an antiresonance at 3.05 Hz, so |H| falls through the
    // half-power level 0.1 Hz above the peak but 0.4 Hz below it — the
    // estimate would be ζ ≈ 0.088. Mode 2's peak is isolated: ζ ≈ 0.02.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x2");
    let driving_point = |json: bool| {
        let mut cmd = beatlab();
        cmd.args([
            "frf",
            &model("paper-damped"),
            "--input",
            "x2",
            "--output",
            "x2",
        ])
        .args(["--freq", "0.5:10:2000", "--out", out.to_str().unwrap()]);
        if json {
            cmd.arg("--json");
        }
        let r = cmd.output().unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        String::from_utf8_lossy(&r.stdout).into_owned()
    };
    let v: serde_json::Value = serde_json::from_str(&driving_point(true)).unwrap();
    let peaks = v["peaks"].as_array().unwrap();
    assert_eq!(peaks.len(), 2, "{peaks:?}");
    assert!(peaks[0]["half_power_bandwidth_hz"].as_f64().is_some());
    assert!(peaks[0]["damping_ratio_estimate"].is_null(), "{}", peaks[0]);
    let z = peaks[1]["damping_ratio_estimate"].as_f64().unwrap();
    assert!((z - 0.02).abs() < 1e-3, "ζ ≈ {z}");
    let text = driving_point(false);
    assert!(
        text.contains("withheld: the half-power points are lopsided"),
        "{text}"
    );
}

#[test]
fn plots_of_the_frf() {
    let dir = tempfile::tempdir().unwrap();
    for panel in ["frf", "nyquist"] {
        let out = dir.path().join(format!("{panel}.svg"));
        let status = beatlab()
            .args([
                "plot",
                panel,
                &model("quarter-car"),
                "--input",
                "road",
                "--output",
                "body",
                "--freq",
                "0.1:30:500",
                "--log",
                "--out",
                out.to_str().unwrap(),
            ])
            .output()
            .unwrap();
        assert!(
            status.status.success(),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(svg.contains("quarter-car"), "the title is drawn");
        if panel == "frf" {
            assert!(
                svg.contains("Phase of H (unwrapped)"),
                "the phase is unwrapped"
            );
        }
    }
}

#[test]
fn plot_frf_defaults_its_outputs_to_what_fits_the_input() {
    // Issue 27 item 3: a base input is no coordinate, so its default
    // outputs are every coordinate (never an `--output road` not typed); a
    // force's is its own coordinate. An undamped H's phase is the ζ → 0
    // limit, said in the title.
    let dir = tempfile::tempdir().unwrap();
    // `plot PANEL MODEL --input INPUT [EXTRA…]` as SVG, its text.
    let plot = |panel: &str, model_name: &str, input: &str, extra: &[&str]| {
        let out = dir
            .path()
            .join(format!("{panel}-{model_name}-{input}-{}.svg", extra.len()));
        let r = beatlab()
            .args(["plot", panel, &model(model_name), "--input", input])
            .args(extra)
            .args(["--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        std::fs::read_to_string(&out).unwrap()
    };
    let run =
        |model_name: &str, input: &str| plot("frf", model_name, input, &["--freq", "0.5:20:300"]);
    // The legend's entries: a text element's whole line.
    let legend = |svg: &str, name: &str| svg.lines().any(|l| l.trim() == name);
    let base = run("quarter-car", "road");
    for name in ["body", "wheel"] {
        assert!(legend(&base, name), "{name} in the legend");
    }
    assert!(base.contains("Phase of H (unwrapped)"));
    let undamped = run("paper", "x1");
    assert!(legend(&undamped, "x1") && !legend(&undamped, "x2"));
    assert!(
        undamped.contains("the ζ → 0 limit"),
        "the undamped phase says what it is"
    );
    // The peaks: a damped one is a point on its own curve, named by its
    // output; an undamped resonance one line however many outputs share it.
    assert!(legend(&base, "body 1.178 Hz") && legend(&base, "wheel 1.121 Hz"));
    assert!(legend(&undamped, "x1 2.969 Hz"), "one output: named");
    let both = plot(
        "frf",
        "paper",
        "x1",
        &["--output", "x1", "x2", "--freq", "0.5:10:300"],
    );
    let lines = |svg: &str, text: &str| svg.lines().filter(|l| l.trim() == text).count();
    assert_eq!((lines(&both, "2.969 Hz"), lines(&both, "5.711 Hz")), (1, 1));
    assert!(!both.contains("x2 2.969 Hz") && !both.contains("x1 2.969 Hz"));
    // The Nyquist plot: where f starts (once) and the peaks' frequencies.
    let ny = plot(
        "nyquist",
        "paper-damped",
        "x1",
        &["--output", "x1", "x2", "--freq", "0.5:10:600"],
    );
    assert_eq!(lines(&ny, "f from 0.5 Hz"), 1);
    assert_eq!(lines(&ny, "2.974 Hz"), 2, "mode 1's peak on both curves");
    // An undamped H is real: no Nyquist plot, said why, no file.
    let never = dir.path().join("undamped-nyquist.png");
    fails(
        &[
            "plot",
            "nyquist",
            &model("paper"),
            "--input",
            "x1",
            "--freq",
            "0.5:10:300",
            "--out",
            never.to_str().unwrap(),
        ],
        &["undamped", "H is real", "plot frf"],
    );
    assert!(!never.exists());
}

#[test]
fn three_dof_figures_name_the_mode_pairs_of_their_beats() {
    // The displacement panel marks every adjacent pair's T_b within the
    // window (three-mass: 0.322 s of modes 1–2, 1.620 s of modes 2–3), and
    // the T_b map says it is of modes 1–2.
    let dir = tempfile::tempdir().unwrap();
    let svg = |args: &[&str], name: &str| {
        let out = dir.path().join(name);
        let r = beatlab()
            .args(args)
            .args(["--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        std::fs::read_to_string(&out).unwrap()
    };
    let d = svg(&["plot", "displacement", &model("three-mass")], "d.svg");
    let texts: Vec<&str> = d.lines().map(str::trim).collect();
    assert!(texts.contains(&"(1,2) = 0.322 s") && texts.contains(&"(2,3) = 1.620 s"));
    // A pair with a rigid-body mode has no beat: free-pair's "T_b" would
    // be its elastic mode's period, 0.157 s.
    let free = svg(&["plot", "displacement", "free-pair"], "free.svg");
    assert!(
        !free.lines().any(|l| l.trim().starts_with("= ")),
        "no T_b on free-pair"
    );
    let paper = svg(&["plot", "displacement", "paper"], "paper.svg");
    assert!(
        paper.lines().any(|l| l.trim() == "= 0.365 s"),
        "the paper's T_b stays"
    );
    let m = svg(
        &[
            "plot",
            "beat-period-map",
            &model("three-mass"),
            "--x",
            "k1=100:1e4:20",
            "--y",
            "k2=100:1e4:20",
        ],
        "m.svg",
    );
    assert!(m.contains("of modes 1–2, model three-mass"));
}

// ---- issue 24 (item 5): H where Ω² or |Z|² overflows ----

/// The first output's (re, im) per row of frf.csv.
fn csv_first_output(path: &std::path::Path) -> Vec<(f64, f64)> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (c[1], c[2])
        })
        .collect()
}

#[test]
fn frf_at_extreme_frequencies_takes_its_high_frequency_limit() {
    let dir = tempfile::tempdir().unwrap();
    // paper: accelerance → (M⁻¹)₁₁ = 6/48 = 0.125 (was inf at 1e77 Hz).
    // quarter-car (direct path): → 1/ms = 0.004 (was 0.0 at 1e80 Hz).
    for (m, input, output, freq, want) in [
        ("paper", "x1", "x1", "1e77:2e77:2", 0.125),
        ("paper", "x1", "x1", "1e200:1e300:3", 0.125),
        ("quarter-car", "body", "body", "1e80:2e80:2", 0.004),
    ] {
        let out = dir.path().join(m);
        json(&[
            "frf",
            &model(m),
            "--input",
            input,
            "--output",
            output,
            "--kind",
            "accelerance",
            "--freq",
            freq,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ]);
        for (re, im) in csv_first_output(&out.join("frf.csv")) {
            assert!((re - want).abs() <= 1e-12 * want, "{m} {freq}: {re}");
            assert!(im.abs() <= 1e-12 * want, "{m} {freq}: {im}");
        }
    }
    // Receptance → −(M⁻¹)₁₁/Ω² (was inf from 1e154 Hz; 0 from 1e77 Hz).
    let out = dir.path().join("rec");
    json(&[
        "frf",
        &model("paper"),
        "--input",
        "x1",
        "--output",
        "x1",
        "--kind",
        "receptance",
        "--freq",
        "1e100:2e100:2",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    for ((re, _), f) in csv_first_output(&out.join("frf.csv"))
        .into_iter()
        .zip([1e100, 2e100])
    {
        let w = 2.0 * std::f64::consts::PI * f;
        let want = -0.125 / w / w;
        assert!((re - want).abs() <= 1e-12 * want.abs(), "{re} vs {want}");
    }
    // Ω = 2πf itself must be finite.
    fails(
        &[
            "frf",
            &model("paper"),
            "--input",
            "x1",
            "--output",
            "x1",
            "--freq",
            "1:1e308:2",
            "--out",
            dir.path().join("x").to_str().unwrap(),
        ],
        &["--freq", "Ω = 2πf"],
    );
}

// ---- Issue 27 item 5: antiresonance or minimum between peaks ----

/// The minima of |H| by the undamped zeros. For two coordinates Cramer's
/// rule gives H₁₁ = (k₂₂ − ω²m₂₂)/det and H₂₁ = −(k₁₂ − ω²m₁₂)/det: the
/// undamped zeros ω² = k₂₂/m₂₂ and k₁₂/m₁₂. The paper's damped model
/// (M = [[14, 6], [6, 6]] kg, K = [[5000, 1500], [1500, 4750]] N/m): x1 has
/// its antiresonance at √(4750/6)/2π Hz between the peaks, x2 its zero at
/// √(1500/6)/2π = 2.5165 Hz below the first peak, so the dip of x2 between
/// the peaks (≈ 3.79 Hz) is only a minimum between peaks. The quarter car's
/// road-to-body numerator is the constant kt·ks (no zero: a minimum), its
/// road-to-wheel one kt(ks − ω²ms) (the zero √(ks/ms) = 8 rad/s).
#[test]
fn a_minimum_is_an_antiresonance_only_at_an_undamped_zero() {
    let two_pi = 2.0 * std::f64::consts::PI;
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("f");
    let run = |args: &[&str]| {
        let mut all = vec!["frf"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--out", out.to_str().unwrap(), "--json"]);
        json(&all)
    };
    let kinds = |v: &serde_json::Value| -> Vec<(String, String, Option<f64>)> {
        v["antiresonances"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                (
                    a["output"].as_str().unwrap().to_string(),
                    a["kind"].as_str().unwrap().to_string(),
                    a["undamped_zero_hz"].as_f64(),
                )
            })
            .collect()
    };
    let close = |got: Option<f64>, want: f64| {
        let got = got.expect("an undamped zero");
        assert!((got - want).abs() <= 1e-9 * want, "{got} vs {want}");
    };
    let v = run(&[
        &model("paper-damped"),
        "--input",
        "x1",
        "--output",
        "x1",
        "x2",
        "--freq",
        "0.1:20:2000",
    ]);
    let k = kinds(&v);
    assert_eq!(k.len(), 3, "{k:?}");
    assert_eq!((k[0].0.as_str(), k[0].1.as_str()), ("x1", "antiresonance"));
    close(k[0].2, (4750.0f64 / 6.0).sqrt() / two_pi);
    assert_eq!((k[1].0.as_str(), k[1].1.as_str()), ("x2", "antiresonance"));
    close(k[1].2, (1500.0f64 / 6.0).sqrt() / two_pi);
    assert_eq!(
        (k[2].0.as_str(), k[2].1.as_str(), k[2].2),
        ("x2", "minimum-between-peaks", None)
    );
    let f = v["antiresonances"][2]["frequency_hz"].as_f64().unwrap();
    assert!(f > 2.97 && f < 5.71, "{f}: between the peaks");
    let v = run(&[
        &model("quarter-car"),
        "--input",
        "road",
        "--output",
        "body",
        "wheel",
        "--freq",
        "0.1:30:3000",
        "--log",
    ]);
    let k = kinds(&v);
    assert_eq!(k.len(), 2, "{k:?}");
    assert_eq!(
        (k[0].0.as_str(), k[0].1.as_str(), k[0].2),
        ("body", "minimum-between-peaks", None)
    );
    assert_eq!(
        (k[1].0.as_str(), k[1].1.as_str()),
        ("wheel", "antiresonance")
    );
    close(k[1].2, 8.0 / two_pi);
    // The text says which is which, and an undamped model's path in words.
    let o = beatlab()
        .args([
            "frf",
            &model("paper-damped"),
            "--input",
            "x1",
            "--output",
            "x2",
            "--freq",
            "0.1:20:2000",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("minimum           x2: 3.7"), "{text}");
    assert!(
        text.contains("(between peaks, not an antiresonance: the undamped H has no zero there)"),
        "{text}"
    );
    assert!(text.contains("antiresonance     x2: 2.5"), "{text}");
    let o = beatlab()
        .args([
            "frf",
            &model("three-mass"),
            "--input",
            "x1",
            "--output",
            "x1",
            "--freq",
            "0.1:20:200",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.contains("(undamped model: modal superposition, no damping, m/N)"),
        "{text}"
    );
}

#[test]
fn frf_grid_in_rad_s_and_rpm_is_the_grid_in_hz() {
    let dir = tempfile::tempdir().unwrap();
    let tau = 2.0 * std::f64::consts::PI;
    let run = |freq: &str, out: &str| {
        let out = dir.path().join(out);
        json(&[
            "frf",
            &model("paper-damped"),
            "--input",
            "x1",
            "--output",
            "x1",
            "--freq",
            freq,
            "--out",
            out.to_str().unwrap(),
            "--json",
        ])
    };
    let hz = run("0.5:10:400", "hz");
    let rad = run(
        &format!("{} rad/s:{} rad/s:400", 0.5 * tau, 10.0 * tau),
        "rad",
    );
    let rpm = run("30 rpm:600 rpm:400", "rpm");
    let cpm = run("30 cpm:0.6e3 cpm:400", "cpm");
    let close = |a: &serde_json::Value, b: &serde_json::Value, what: &str| {
        let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
        assert!((a - b).abs() <= 1e-14 * b.abs(), "{what}: {a} vs {b}");
    };
    for other in [&rad, &rpm, &cpm] {
        close(
            &other["frequencies"]["start_hz"],
            &hz["frequencies"]["start_hz"],
            "start",
        );
        close(
            &other["frequencies"]["stop_hz"],
            &hz["frequencies"]["stop_hz"],
            "stop",
        );
        assert_eq!(other["peaks"].as_array().unwrap().len(), 2);
        for (p, q) in other["peaks"]
            .as_array()
            .unwrap()
            .iter()
            .zip(hz["peaks"].as_array().unwrap())
        {
            let (a, b) = (
                p["frequency_hz"].as_f64().unwrap(),
                q["frequency_hz"].as_f64().unwrap(),
            );
            assert!((a - b).abs() < 1e-9 * b, "peak {a} vs {b}");
        }
    }
}

/// Issue 27 item 4: `frf --units`: the CSV's first column in the unit
/// (`f_rpm` = 60·f_hz, `f_rad_s` = 2π·f_hz, value by value; every other
/// column unchanged), the text's frequencies in it; summary.json keeps Hz;
/// an unknown unit exits 2 naming the allowed ones.
#[test]
fn frf_in_rpm_and_rad_s() {
    let dir = tempfile::tempdir().unwrap();
    let run = |units: Option<&str>| -> (String, String, String) {
        // One folder for every run: the text's last line names it.
        let out = dir.path().join("f");
        let mut cmd = beatlab();
        cmd.args([
            "frf",
            &model("paper-damped"),
            "--input",
            "x1",
            "--output",
            "x1",
            "x2",
        ])
        .args(["--freq", "0.5:10:200", "--out"])
        .arg(&out);
        if let Some(u) = units {
            cmd.args(["--units", u]);
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap();
        (
            String::from_utf8(o.stdout).unwrap(),
            read("frf.csv"),
            read("summary.json"),
        )
    };
    let (text_hz, csv_hz, sum_hz) = run(None);
    assert_eq!(
        run(Some("hz")),
        (text_hz.clone(), csv_hz.clone(), sum_hz.clone())
    );
    let split = |csv: &str| -> (String, Vec<f64>, Vec<String>) {
        let mut lines = csv.lines();
        let head = lines.next().unwrap().to_string();
        let (fs, rest) = lines
            .map(|l| {
                let (f, rest) = l.split_once(',').unwrap();
                (f.parse::<f64>().unwrap(), rest.to_string())
            })
            .unzip();
        (head, fs, rest)
    };
    let (head_hz, f_hz, rest_hz) = split(&csv_hz);
    assert!(head_hz.starts_with("f_hz,"));
    let peak_hz = |text: &str, unit: &str| -> Vec<f64> {
        text.lines()
            .filter_map(|l| l.strip_prefix("peak "))
            .map(|l| {
                let v = l.split(": ").nth(1).unwrap();
                let (number, rest) = v.split_once(' ').unwrap();
                assert!(rest.starts_with(&format!("{unit}, |H|")), "{l}");
                number.parse::<f64>().unwrap()
            })
            .collect()
    };
    let peaks = peak_hz(&text_hz, "Hz");
    assert_eq!(peaks.len(), 4);
    for (u, factor, column) in [
        ("rpm", 60.0, "f_rpm"),
        ("rad/s", 2.0 * std::f64::consts::PI, "f_rad_s"),
    ] {
        let (text, csv, sum) = run(Some(u));
        assert_eq!(sum, sum_hz, "summary.json keeps Hz");
        let (head, f, rest) = split(&csv);
        assert_eq!(head, head_hz.replacen("f_hz", column, 1));
        assert_eq!(rest, rest_hz);
        for (got, hz) in f.iter().zip(&f_hz) {
            assert_eq!(*got, factor * hz, "{u}");
        }
        let first = text.lines().next().unwrap();
        assert!(first.contains(&format!(" {u} (")), "{first}");
        // The text's peaks: the same frequencies in the unit (9 digits).
        for (got, hz) in peak_hz(&text, u).iter().zip(&peaks) {
            assert!(
                (got / (factor * hz) - 1.0).abs() < 1e-8,
                "{u}: {got} vs {hz} Hz"
            );
        }
    }
    fails(
        &[
            "frf", "paper", "--input", "x1", "--output", "x1", "--freq", "1:2:3", "--units", "Hz/2",
        ],
        &["Hz/2", "--units", "hz", "rad/s", "rpm", "cpm"],
    );
}
