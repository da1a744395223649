//! `beatlab sweep` and `beatlab map`: outputs agree with `modes`, files are
//! complete and readable, and every bad input exits 2 leaving no file.

mod common;

use common::{beatlab, json, model, read_npy_f8};
use serde_json::Value;
use std::f64::consts::PI;
use std::path::Path;

/// Two unit masses on springs ka, kb to the ground, not coupled.
const PAIR: &str = r#"
name = "pair"
coordinates = ["x1", "x2"]
[parameters]
ka = 100
kb = 400
[[inertia]]
value = 1
velocity = { x1 = 1 }
[[inertia]]
value = 1
velocity = { x2 = 1 }
[[spring]]
value = "ka"
stretch = { x1 = 1 }
[[spring]]
value = "kb"
stretch = { x2 = 1 }
"#;

fn files_in(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

/// T_b = 2π/(ω2 − ω1) of the paper's system from Eq. (11),
/// A k⁴ − B k² + C = 0, with a11 = 14, a12 = 6, a22 = 6 kg and
/// c11 = c1 + c3, c12 = c3/2, c22 = c2 + c3/4 N/m.
fn paper_beat_period(c1: f64, c2: f64, c3: f64) -> f64 {
    let (a11, a12, a22) = (14.0, 6.0, 6.0);
    let (c11, c12, c22) = (c1 + c3, c3 / 2.0, c2 + c3 / 4.0);
    let a = a11 * a22 - a12 * a12;
    let b = a11 * c22 + a22 * c11 - 2.0 * a12 * c12;
    let c = c11 * c22 - c12 * c12;
    let r = (b * b - 4.0f64 * a * c).sqrt();
    let (w1, w2) = (((b - r) / (2.0 * a)).sqrt(), ((b + r) / (2.0 * a)).sqrt());
    2.0 * std::f64::consts::PI / (w2 - w1)
}

#[test]
fn sweep_json_equals_modes_at_each_value() {
    let s = json(&["sweep", "--param", "c3=1 N/cm:1000 N/cm:9", "--json"]);
    assert_eq!(s["parameter"], "c3");
    assert_eq!(s["values"].as_array().unwrap().len(), 9);
    for p in s["points"].as_array().unwrap().iter().step_by(4) {
        let v = p["value"].as_f64().unwrap();
        let m = json(&["modes", "--set", &format!("c3={v:?}"), "--json"]);
        for (a, b) in p["modes"]
            .as_array()
            .unwrap()
            .iter()
            .zip(m["modes"].as_array().unwrap())
        {
            let (a, b) = (
                a["omega_rad_s"].as_f64().unwrap(),
                b["omega_rad_s"].as_f64().unwrap(),
            );
            assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
        }
        let (a, b) = (
            p["beat_period_s"].as_f64().unwrap(),
            m["beat_period_s"].as_f64().unwrap(),
        );
        assert!((a - b).abs() <= 1e-12 * b, "{a} vs {b}");
    }
}

#[test]
fn sweep_csv_and_crossing() {
    let dir = tempfile::tempdir().unwrap();
    let model = dir.path().join("pair.toml");
    std::fs::write(&model, PAIR).unwrap();
    let csv = dir.path().join("s.csv");
    let out = beatlab()
        .args([
            "sweep",
            model.to_str().unwrap(),
            "--param",
            "ka=200:600:5",
            "--out",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("crossing of modes 1–2 at ka = 400 SI"),
        "{text}"
    );
    let table = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(
        lines[0],
        "ka,omega1_rad_s,omega2_rad_s,frequency1_hz,frequency2_hz,beat_period_s,degenerate"
    );
    assert_eq!(lines.len(), 6);
    // ka = 400 = kb: coincident frequencies, T_b = inf.
    assert!(
        lines[3].starts_with("400.0,20.0,20.0,") && lines[3].ends_with(",inf,true"),
        "{}",
        lines[3]
    );
}

#[test]
fn map_writes_npy_csv_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("m");
    // The grid holds the coalescence point (500, 750) N/m exactly.
    let args = [
        "map",
        "--x",
        "c1=250:750:3",
        "--y",
        "c2=375:1125:3",
        "--quiet",
        "--json",
        "--out",
    ];
    let o = beatlab().args(args).arg(&out).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let printed: Value = serde_json::from_slice(&o.stdout).unwrap();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(printed, summary);
    assert_eq!(summary["shape"], serde_json::json!([3, 3]));
    assert_eq!(summary["quantity"], "beat-period");
    assert_eq!(summary["unit"], "s");
    assert_eq!(summary["path"], "closed-form-2dof");
    assert!(summary["max"].is_null());
    assert_eq!(summary["argmax"]["x"], 500.0);
    let c = &summary["coalescence"][0];
    assert!((c["x"].as_f64().unwrap() - 500.0).abs() < 1e-9 * 500.0);
    assert!((c["y"].as_f64().unwrap() - 750.0).abs() < 1e-9 * 750.0);

    // map.npy read by the format's specification, not by beatlab's reader.
    let bytes = std::fs::read(out.join("map.npy")).unwrap();
    let (shape, v) = read_npy_f8(&bytes);
    assert_eq!(shape, vec![3, 3]);
    // Row i is c2 = 375 + 375 i, column j is c1 = 250 + 250 j: T_b from the
    // paper's Eq. (11) with c3 = 3000 N/m, a = (14, 6, 6) kg,
    // c11 = c1 + c3, c12 = c3/2, c22 = c2 + c3/4; ∞ at (500, 750).
    for i in 0..3 {
        for j in 0..3 {
            let (c1, c2) = (250.0 + 250.0 * j as f64, 375.0 + 375.0 * i as f64);
            let got = v[i * 3 + j];
            if (i, j) == (1, 1) {
                assert_eq!(got, f64::INFINITY, "the coalescence cell");
                continue;
            }
            let want = paper_beat_period(c1, c2, 3000.0);
            assert!(
                (got - want).abs() <= 1e-9 * want,
                "cell ({i}, {j}): {got} vs {want}"
            );
        }
    }

    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "c1,c2,beat_period_s");
    assert_eq!(lines.len(), 10);
    assert_eq!(lines[5], "500.0,750.0,inf");
    // Row-major: row i is y[i], column j is x[j].
    let first: Vec<f64> = lines[2].split(',').map(|t| t.parse().unwrap()).collect();
    assert_eq!((first[0], first[1]), (500.0, 375.0));
    assert_eq!(first[2], v[1]);
    // Every CSV value is the .npy value, exactly.
    for (k, line) in lines[1..].iter().enumerate() {
        let value: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert_eq!(value, v[k], "cell {k}: {line}");
    }
}

#[test]
fn map_text_summary_names_the_coalescence() {
    let dir = tempfile::tempdir().unwrap();
    let o = beatlab()
        .args([
            "map",
            "--x",
            "c1=100:8000:101",
            "--y",
            "c2=100:8000:90",
            "--out",
        ])
        .arg(dir.path())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success());
    assert!(
        text.contains("c1 = 500 N/m, c2 = 750 N/m: ω = 15.8113883 rad/s"),
        "{text}"
    );
    assert!(
        o.stderr.is_empty(),
        "no progress bar when stderr is not a terminal"
    );
}

/// Runs beatlab with `args` (plus `--out`/file into a fresh folder) and checks
/// exit 2, empty stdout, stderr containing `needles`, and no file written.
#[track_caller]
fn fails(args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let target = dir.path().join("out");
    let mut cmd = beatlab();
    cmd.args(args);
    if args[0] == "map" {
        cmd.arg("--out").arg(&target);
    } else {
        cmd.arg("--out").arg(target.join("s.csv"));
    }
    let o = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(o.stdout.is_empty(), "{args:?}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}: {err}");
    }
    assert!(
        files_in(&target).is_empty(),
        "{args:?} left {:?}",
        files_in(&target)
    );
}

#[test]
fn bad_ranges_exit_2_and_write_nothing() {
    let y = ["--y", "c2=1:2:3"];
    let map = |x: &'static str| -> Vec<&'static str> { [&["map", "--x", x][..], &y[..]].concat() };
    fails(&map("c1=1:2:1"), &["--x: c1: COUNT = 1 must be at least 2"]);
    fails(&map("c1=5:5:3"), &["START = STOP = 5"]);
    fails(&map("c1=inf:5:3"), &["not finite"]);
    fails(&map("c1=1:5:x"), &["COUNT = \"x\""]);
    fails(&map("c1=1:5"), &["expected START:STOP:COUNT"]);
    fails(
        &map("c4=1:5:3"),
        &["--x: unknown parameter `c4` in the range; did you mean `c1`?"],
    );
    fails(&map("c2=1:5:3"), &["both axes are `c2`"]);
    fails(
        &["map", "--x", "c1=1:2:20000", "--y", "c2=1:2:20000"],
        &["400000000 points", "limit of 100000000"],
    );
    fails(&map("c1=1 kg:2 kg:3"), &["must be a stiffness (N/m)"]);
    // An error inside the grid: a negative mass at one cell.
    fails(
        &["map", "--x", "m1=1:-1:3", "--y", "c2=1:2:3"],
        &["at m1 = 0 kg: ", "must be > 0"],
    );
    fails(
        &["sweep", "--param", "c1=0:5:3", "--log"],
        &["log-spaced range needs START > 0"],
    );
    // The streamed sweep (CSV, text) takes up to 10⁶ points, the whole
    // result (--json, the sparse path) up to 10⁵.
    fails(
        &["sweep", "--param", "c1=1:5:100001", "--json"],
        &["100001 points", "limit of 100000"],
    );
    fails(
        &["sweep", "--param", "c1=1:5:1000001"],
        &["--param", "1000001 points, more than the limit of 1000000"],
    );
    fails(
        &["sweep", "--param", "c1x=1:5:3"],
        &["--param: unknown parameter `c1x` in the range; did you mean `c1`?"],
    );
    fails(
        &["sweep", "chain", "--param", "k=1:5:2", "--set", "m=0"],
        &["must be > 0"],
    );
}

/// `--files npy` writes no CSV and removes the CSV of an earlier run, so the
/// folder never mixes two runs.
#[test]
fn map_files_option_keeps_the_folder_consistent() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    json(&[
        "map",
        "--x",
        "c1=100:8000:10",
        "--y",
        "c2=100:8000:10",
        "--out",
        out,
        "--json",
    ]);
    assert!(dir.path().join("map.csv").exists());
    let s = json(&[
        "map",
        "--x",
        "c1=100:200:3",
        "--y",
        "c2=100:200:3",
        "--files",
        "npy",
        "--out",
        out,
        "--json",
    ]);
    assert_eq!(s["shape"], serde_json::json!([3, 3]));
    assert!(!dir.path().join("map.csv").exists(), "stale map.csv left");
    let npy = std::fs::read(dir.path().join("map.npy")).unwrap();
    assert_eq!(npy.len(), 128 + 9 * 8);
    let run = beatlab()
        .args([
            "map",
            "--x",
            "c1=100:200:3",
            "--y",
            "c2=100:200:3",
            "--files",
            "",
            "--out",
            out,
        ])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
}

/// Uncoupled pendulums (k = 0) have ω1 = ω2 for every length: the text says
/// it is a line of coalescence; the JSON lists every located point on it.
#[test]
fn map_reports_a_line_of_coalescence_as_a_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let run = beatlab()
        .args([
            "map",
            "pendulums",
            "--x",
            "k=0:10:20",
            "--y",
            "L=0.5:2:12",
            "--out",
            out,
        ])
        .output()
        .unwrap();
    assert!(run.status.success());
    let text = String::from_utf8(run.stdout).unwrap();
    assert!(
        text.contains("12 points, all on the line k = 0 N/m"),
        "{text}"
    );
    let s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("summary.json")).unwrap()).unwrap();
    let points = s["coalescence"].as_array().unwrap();
    assert_eq!(points.len(), 12);
    for p in points {
        assert_eq!(p["x"].as_f64().unwrap(), 0.0);
        // ω = √(g/L) there.
        let (l, w) = (p["y"].as_f64().unwrap(), p["omega_rad_s"].as_f64().unwrap());
        assert!((w - (9.81 / l).sqrt()).abs() <= 1e-12 * w, "{p}");
    }
}

#[test]
fn map_of_the_damping_ratio_is_the_rayleigh_closed_form() {
    // models/paper-damped.toml: ζ = 2 % at fa, fb, so α = 2ζωaωb/(ωa + ωb),
    // β = 2ζ/(ωa + ωb) and ζ1 = α/(2ω1) + βω1/2 in every cell.
    let dir = tempfile::tempdir().unwrap();
    let grid = |q: &str| {
        let out = dir.path().join(q);
        let o = beatlab()
            .args([
                "map",
                &model("paper-damped"),
                "--x",
                "c1=500:6000:7",
                "--y",
                "c2=800:9000:5",
                "--quantity",
                q,
                "--files",
                "npy",
                "--quiet",
                "--json",
                "--out",
            ])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let summary: Value = serde_json::from_slice(&o.stdout).unwrap();
        let (shape, v) = read_npy_f8(&std::fs::read(out.join("map.npy")).unwrap());
        assert_eq!(shape, vec![5, 7]);
        (summary, v)
    };
    let (s, zeta) = grid("zeta1");
    assert_eq!(
        (s["quantity"].as_str(), s["unit"].as_str()),
        (Some("zeta1"), Some("1"))
    );
    let (_, omega) = grid("omega1");
    let (wa, wb) = (2.0 * PI * 2.96852322, 2.0 * PI * 5.71081938);
    let (alpha, beta) = (0.04 * wa * wb / (wa + wb), 0.04 / (wa + wb));
    for (z, w) in zeta.iter().zip(&omega) {
        let want = alpha / (2.0 * w) + beta * w / 2.0;
        assert!((z - want).abs() <= 1e-12 * want, "ζ1 {z} vs {want}");
    }
    // An undamped model is refused, naming the quantity; nothing is written.
    fails(
        &[
            "map",
            "--x",
            "c1=500:600:2",
            "--y",
            "c2=500:600:2",
            "--quantity",
            "zeta2",
        ],
        &["zeta2 needs a damped model", "paper"],
    );
}

#[test]
fn map_of_frequencies_in_hz_and_in_rpm() {
    let dir = tempfile::tempdir().unwrap();
    let run = |quantity: &str, units: Option<&str>, out: &str| -> (Value, String) {
        let out = dir.path().join(out);
        let mut cmd = beatlab();
        cmd.args(["map", "--x", "c1=250:750:3", "--y", "c2=375:1125:3"])
            .args(["--quantity", quantity, "--quiet", "--json", "--out"])
            .arg(&out);
        if let Some(u) = units {
            cmd.args(["--units", u]);
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
        (serde_json::from_slice(&o.stdout).unwrap(), csv)
    };
    let values = |csv: &str| -> Vec<f64> {
        csv.lines()
            .skip(1)
            .map(|l| l.rsplit(',').next().unwrap().parse().unwrap())
            .collect()
    };
    let (w, w_csv) = run("omega1", None, "w");
    let (f, f_csv) = run("frequency1", None, "f");
    let (rpm, rpm_csv) = run("frequency1", Some("rpm"), "rpm");
    let (wrpm, wrpm_csv) = run("omega1", Some("rpm"), "wrpm");
    assert_eq!(
        (w["unit"].as_str(), f["unit"].as_str()),
        (Some("rad/s"), Some("Hz"))
    );
    assert_eq!(
        (rpm["unit"].as_str(), wrpm["unit"].as_str()),
        (Some("rpm"), Some("rpm"))
    );
    assert_eq!(f["quantity"], "frequency1");
    assert_eq!(w_csv.lines().next(), Some("c1,c2,omega1_rad_s"));
    assert_eq!(f_csv.lines().next(), Some("c1,c2,frequency1_hz"));
    assert_eq!(rpm_csv.lines().next(), Some("c1,c2,frequency1_rpm"));
    assert_eq!(wrpm_csv.lines().next(), Some("c1,c2,omega1_rpm"));
    // f = ω/2π and rpm = 60·f, cell by cell; ω1 in rpm is f1 in rpm.
    let (w, f, rpm) = (values(&w_csv), values(&f_csv), values(&rpm_csv));
    for k in 0..9 {
        assert_eq!(f[k], w[k] / (2.0 * PI), "cell {k}");
        assert_eq!(rpm[k], 60.0 * f[k], "cell {k}");
    }
    assert_eq!(values(&wrpm_csv), rpm);
    // The beat frequency is 1/T_b (0 at the coalescence cell, where T_b = ∞).
    let (_, fb) = run("beat-frequency", None, "fb");
    let (_, tb) = run("beat-period", None, "tb");
    for (f, t) in values(&fb).iter().zip(values(&tb)) {
        if t.is_infinite() {
            assert_eq!(*f, 0.0);
        } else {
            assert!((f * t - 1.0).abs() < 1e-12, "{f} · {t}");
        }
    }
    // A unit of frequency on a time: refused, exit 2, nothing written.
    let bad = dir.path().join("bad");
    let o = beatlab()
        .args([
            "map",
            "--x",
            "c1=250:750:3",
            "--y",
            "c2=375:1125:3",
            "--units",
            "rpm",
        ])
        .arg("--out")
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("--units rpm") && err.contains("beat-period"),
        "{err}"
    );
    assert!(!bad.exists());
}

/// Issue 27 item 4: `sweep --units`: the CSV's f and damped f columns in
/// rpm or cpm (`frequency1_rpm` = 60·`frequency1_hz`, value by value; the ω
/// columns and the rest unchanged; hz and rad/s are there already and
/// change no byte), the text's mode columns in the unit, and in the JSON
/// every mode gains `frequency_rpm`; an unknown unit exits 2 naming the
/// allowed ones.
#[test]
fn sweep_in_rpm_hz_and_rad_s() {
    let dir = tempfile::tempdir().unwrap();
    let damped = model("paper-damped");
    let run = |units: Option<&str>, extra: &[&str]| -> (String, String) {
        let csv = dir.path().join("s.csv");
        let mut cmd = beatlab();
        cmd.args(["sweep", &damped, "--param", "c1=1000:3000:5", "--out"])
            .arg(&csv)
            .args(extra);
        if let Some(u) = units {
            cmd.args(["--units", u]);
        }
        let o = cmd.output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let table = std::fs::read_to_string(&csv).unwrap();
        (String::from_utf8(o.stdout).unwrap(), table)
    };
    let (text, csv) = run(None, &[]);
    assert_eq!(run(Some("rad/s"), &[]), (text.clone(), csv.clone()));
    assert_eq!(run(Some("hz"), &[]).1, csv);
    let cells = |csv: &str| -> (Vec<String>, Vec<Vec<String>>) {
        let mut lines = csv
            .lines()
            .map(|l| l.split(',').map(String::from).collect());
        (lines.next().unwrap(), lines.collect())
    };
    let (head, rows) = cells(&csv);
    for u in ["rpm", "cpm"] {
        let (_, got) = run(Some(u), &[]);
        let (got_head, got_rows) = cells(&got);
        assert_eq!(got_rows.len(), 5);
        for (j, name) in head.iter().enumerate() {
            let hz_column = name.starts_with("frequency") || name.starts_with("damped_frequency");
            if !hz_column {
                assert_eq!(&got_head[j], name);
                for (g, r) in got_rows.iter().zip(&rows) {
                    assert_eq!(g[j], r[j], "{name}");
                }
                continue;
            }
            assert_eq!(got_head[j], name.replace("_hz", &format!("_{u}")));
            for (g, r) in got_rows.iter().zip(&rows) {
                let (g, hz): (f64, f64) = (g[j].parse().unwrap(), r[j].parse().unwrap());
                assert_eq!(g, 60.0 * hz, "{name} in {u}");
            }
        }
        assert!(got_head
            .iter()
            .any(|h| h == &format!("damped_frequency2_{u}")));
    }
    // The text: ω_i (rad/s) by default, f_i = ω_i/2π (Hz), 60·f_i (rpm).
    let column = |text: &str, head: &str| -> Vec<f64> {
        let lines: Vec<&str> = text.lines().collect();
        let h = lines[1]
            .split("  ")
            .filter(|c| !c.is_empty())
            .map(str::trim);
        let j = h
            .clone()
            .position(|c| c == head)
            .unwrap_or_else(|| panic!("{head}: {text}"));
        lines[2..7]
            .iter()
            .map(|l| l.split_whitespace().nth(j).unwrap().parse().unwrap())
            .collect()
    };
    let w = column(&text, "ω2 (rad/s)");
    for (u, factor, head) in [
        ("hz", 1.0 / (2.0 * PI), "f2 (Hz)"),
        ("rpm", 60.0 / (2.0 * PI), "f2 (rpm)"),
    ] {
        let (t, _) = run(Some(u), &[]);
        for (f, w) in column(&t, head).iter().zip(&w) {
            assert!(
                (f / (factor * w) - 1.0).abs() < 1e-8,
                "{u}: {f} vs {w} rad/s"
            );
        }
    }
    // The JSON: a field per mode, the rest as without --units.
    let json_of = |units: Option<&str>| -> Value {
        let mut args = vec![
            "sweep",
            damped.as_str(),
            "--param",
            "c1=1000:3000:3",
            "--json",
        ];
        args.extend(units.map(|u| ["--units", u]).into_iter().flatten());
        json(&args)
    };
    let base = json_of(None);
    assert_eq!(json_of(Some("hz")), base);
    let mut v = json_of(Some("rpm"));
    for (p, q) in v["points"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .zip(base["points"].as_array().unwrap())
    {
        for (m, n) in p["modes"]
            .as_array_mut()
            .unwrap()
            .iter_mut()
            .zip(q["modes"].as_array().unwrap())
        {
            let hz = n["frequency_hz"].as_f64().unwrap();
            let rpm = m.as_object_mut().unwrap().remove("frequency_rpm");
            // To 1 ulp: serde_json's parser may round the last bit.
            let rpm = rpm.and_then(|r| r.as_f64()).unwrap();
            assert!(
                (rpm - 60.0 * hz).abs() <= 2.0 * f64::EPSILON * rpm,
                "{rpm} vs 60·{hz}"
            );
        }
    }
    assert_eq!(v, base);
    common::fails(
        &["sweep", "--param", "c1=1000:3000:3", "--units", "rps"],
        &["rps", "--units", "hz", "rad/s", "rpm", "cpm"],
    );
}

/// `sweep --json --layout columns`: one array per mode, the CSV's numbers
/// (the same kernels, one run writing both): every ω, f, f in rpm, T_b and
/// damping ratio equal to the CSV's cell, bit for bit; the layout refused
/// without `--json` and on the sparse path (exit 2, nothing written).
#[test]
fn sweep_json_columns_are_the_csv() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let o = beatlab()
        .args(["sweep", &model("paper-damped"), "--param", "c1=1000:3000:5"])
        .args(["--json", "--layout", "columns", "--units", "rpm", "--out"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["layout"], "columns");
    let table = std::fs::read_to_string(&csv).unwrap();
    let mut lines = table.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines
        .map(|l| {
            l.split(',')
                .map(|c| match c {
                    "true" => 1.0,
                    "false" => 0.0,
                    c => c.parse().unwrap(),
                })
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 5);
    let column = |name: &str| -> Vec<f64> {
        let k = head
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{name} in {head:?}"));
        rows.iter().map(|r| r[k]).collect()
    };
    let numbers = |v: &Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    assert_eq!(numbers(&j["values"]), column("c1"));
    for i in 0..2 {
        assert_eq!(
            numbers(&j["omega_rad_s"][i]),
            column(&format!("omega{}_rad_s", i + 1))
        );
        assert_eq!(
            numbers(&j["frequency_rpm"][i]),
            column(&format!("frequency{}_rpm", i + 1))
        );
        let f = numbers(&j["frequency_hz"][i]);
        for (f, rpm) in f.iter().zip(numbers(&j["frequency_rpm"][i])) {
            assert_eq!(rpm, 60.0 * f);
        }
        let zeta: Vec<f64> = j["damped"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["damping_ratios"][i].as_f64().unwrap())
            .collect();
        assert_eq!(zeta, column(&format!("zeta{}", i + 1)));
    }
    assert_eq!(numbers(&j["beat_period_s"]), column("beat_period_s"));
    fails(
        &["sweep", "--param", "c1=1:5:3", "--layout", "columns"],
        &["--json"],
    );
    fails(
        &[
            "sweep", "--param", "c1=1:5:3", "--json", "--layout", "columns", "--sparse", "--count",
            "1",
        ],
        &["--layout points"],
    );
}
