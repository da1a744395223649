//! `beatlab paper` and `beatlab plot`: every file is there and readable, the
//! figures are real pictures, the HTML is self-contained, and `results.json`
//! says exactly what `modes`, `simulate`, `sweep` and `map` say.

mod common;

use common::{beatlab, json};
use serde_json::Value;
use std::path::Path;
use std::sync::OnceLock;

/// One run of `beatlab paper` shared by the tests of this file.
fn paper_dir() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("report");
        let run = beatlab()
            .args(["paper", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "{}",
            String::from_utf8_lossy(&run.stderr)
        );
        let stdout = String::from_utf8(run.stdout).unwrap();
        assert!(
            stdout.contains("21 of 21 printed numbers match"),
            "{stdout}"
        );
        dir
    })
    .path()
}

fn out() -> std::path::PathBuf {
    paper_dir().join("report")
}

const FIG2: [&str; 10] = [
    "panel-01-displacement",
    "panel-02-frequencies",
    "panel-03-ratios",
    "panel-04-phase-portrait",
    "panel-05-orbit",
    "panel-06-energy",
    "panel-07-spectrum",
    "panel-08-frequency-errors",
    "panel-09-mode-shapes",
    "panel-10-velocity-acceleration",
];

/// Every file below `dir`, recursively.
fn all_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                files.push(p);
            }
        }
    }
    files
}

/// Decodes a PNG; returns (width, height, RGBA or RGB pixels, channels).
fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>, usize) {
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    let channels = info.color_type.samples();
    (info.width, info.height, buf, channels)
}

/// A picture, not a blank page: enough ink and enough colours.
fn assert_not_blank(name: &str, bytes: &[u8]) {
    let (w, h, px, ch) = decode(bytes);
    let mut ink = 0usize;
    let mut colours = std::collections::HashSet::new();
    for p in px.chunks(ch) {
        if p[0] < 200 || p[1] < 200 || p[2] < 200 {
            ink += 1;
        }
        colours.insert([p[0] >> 3, p[1] >> 3, p[2] >> 3]);
    }
    let frac = ink as f64 / (w as f64 * h as f64);
    assert!(
        frac > 0.01,
        "{name}: only {frac:.4} of the pixels are drawn"
    );
    assert!(colours.len() > 20, "{name}: only {} colours", colours.len());
}

#[test]
fn every_file_exists() {
    let o = out();
    let mut files = vec![
        "report.md".to_string(),
        "report.html".into(),
        "results.json".into(),
        "data/response.csv".into(),
        "data/spectrum.csv".into(),
        "data/map.npy".into(),
        "data/map.csv".into(),
    ];
    for p in ["c3", "m1", "m2", "m3", "R"] {
        files.push(format!("data/sweep_{p}.csv"));
    }
    for stem in ["figure", "beat_period_map", "parameter_sweeps"]
        .into_iter()
        .map(String::from)
        .chain(FIG2.iter().map(|p| format!("panels/{p}")))
    {
        files.push(format!("{stem}.png"));
        files.push(format!("{stem}.svg"));
    }
    for f in &files {
        let meta = std::fs::metadata(o.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(meta.len() > 100, "{f} has {} bytes", meta.len());
    }
    // Nothing else: no temporary file is left behind.
    let mut found: Vec<String> = all_files(&o)
        .iter()
        .map(|p| p.strip_prefix(&o).unwrap().to_string_lossy().into_owned())
        .collect();
    found.sort();
    let mut want = files.clone();
    want.sort();
    assert_eq!(found, want);
}

#[test]
fn pngs_decode_with_the_expected_size_and_are_not_blank() {
    let o = out();
    // Single panels are 760 × 520 px; Fig. 2 is 2 × 620 px wide and
    // 5 × 430 px plus a 36 px title high; the parameter figure 2 × 2 panels.
    let mut expected = vec![
        ("figure.png".to_string(), (1240, 2186)),
        ("beat_period_map.png".into(), (760, 520)),
        ("parameter_sweeps.png".into(), (1240, 896)),
    ];
    expected.extend(FIG2.iter().map(|p| (format!("panels/{p}.png"), (760, 520))));
    for (f, (w, h)) in expected {
        let bytes = std::fs::read(o.join(&f)).unwrap();
        let (gw, gh, _, _) = decode(&bytes);
        assert_eq!((gw, gh), (w, h), "{f}");
        assert_not_blank(&f, &bytes);
    }
}

#[test]
fn svgs_are_svg_with_text() {
    for p in FIG2 {
        let s = std::fs::read_to_string(out().join(format!("panels/{p}.svg"))).unwrap();
        assert!(s.starts_with("<svg") || s.starts_with("<?xml"), "{p}");
        assert!(s.trim_end().ends_with("</svg>"), "{p}");
        assert!(s.contains("<text") || s.contains("<path"), "{p}");
    }
}

#[test]
fn html_is_self_contained_with_every_figure_and_table() {
    let html = std::fs::read_to_string(out().join("report.html")).unwrap();
    // 3 figures + 10 panels, each inline as a PNG data URI.
    assert_eq!(
        html.matches("<img src=\"data:image/png;base64,").count(),
        13
    );
    assert!(!html.contains("src=\"http"), "no network fetches");
    assert!(!html.contains("href=\"http"), "no network fetches");
    assert!(!html.contains("<script"), "no scripts");
    assert_eq!(
        html.matches("<table>").count(),
        3,
        "numbers, claims, integrators"
    );
    let results: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    for c in results["claims"].as_array().unwrap() {
        let quoted = c["claim"].as_str().unwrap();
        let escaped = quoted
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        assert!(html.contains(&escaped), "claim missing: {quoted}");
    }
    for n in results["paper_numbers"].as_array().unwrap() {
        let q = n["quantity"].as_str().unwrap();
        assert!(
            html.contains(&q.replace('&', "&amp;")),
            "number missing: {q}"
        );
    }
    let md = std::fs::read_to_string(out().join("report.md")).unwrap();
    assert!(md.contains("![") && md.contains("(figure.png)"));
    assert!(md.contains("| quantity | paper | beatlab | match |"));
}

#[test]
fn results_json_has_verdicts_computed_for_every_claim() {
    let r: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    let numbers = r["paper_numbers"].as_array().unwrap();
    assert_eq!(numbers.len(), 21);
    for n in numbers {
        assert_eq!(n["match"], true, "{n}");
        assert!(n["paper"].is_number() && n["beatlab"].is_number());
    }
    let claims = r["claims"].as_array().unwrap();
    assert!(claims.len() >= 10);
    for c in claims {
        let v = c["verdict"].as_str().unwrap();
        assert!(
            ["holds", "partly holds", "does not hold"].contains(&v),
            "{v}"
        );
        assert!(c["evidence"].as_str().unwrap().len() > 40);
    }
    // The paper's central claim (c1 ≈ c2 gives the long beat) is refuted by
    // the coalescence point at c2/c1 = 1.5.
    let first = claims
        .iter()
        .find(|c| {
            c["claim"]
                .as_str()
                .unwrap()
                .starts_with("When c1 and c2 are close")
        })
        .unwrap();
    assert_eq!(first["verdict"], "does not hold");
}

/// Numbers are compared as JSON values: equal to the last bit.
#[test]
fn results_json_equals_modes() {
    let r: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    assert_eq!(r["modes"], json(&["modes", "--json"]));
}

/// |a − b| ≤ c·ε·|b|.
#[track_caller]
fn near(a: f64, b: f64, c: f64, what: &str) {
    assert!(
        (a - b).abs() <= c * f64::EPSILON * b.abs(),
        "{what}: {a} vs {b} ({:.1} ε)",
        (a - b).abs() / (f64::EPSILON * b.abs())
    );
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// The modes in `results.json` are the paper's system's: M and K are the
/// paper's a_ij and c_ij (Eqs. 1, 3), A, B, C its characteristic polynomial
/// det(K − λM) = Aλ² − Bλ + C, the eigenvalues its roots (closed form, to
/// a few ε), the printed values to their printed digits, and every derived
/// field the identity that defines it.
#[test]
fn results_json_modes_are_the_papers_closed_form_and_printed_numbers() {
    let r: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    let m = &r["modes"];
    let (a, c) = (
        [[14.0, 6.0], [6.0, 6.0]],
        [[5000.0, 1500.0], [1500.0, 4750.0]],
    );
    for i in 0..2 {
        assert_eq!(f64s(&m["mass_matrix"][i]), a[i]);
        assert_eq!(f64s(&m["stiffness_matrix"][i]), c[i]);
    }
    let p = &m["characteristic_polynomial"];
    let (pa, pb, pc): (f64, f64, f64) = (48.0, 78_500.0, 21_500_000.0);
    assert_eq!(p["A"], pa);
    assert_eq!(p["B"], pb);
    assert_eq!(p["C"], pc);
    assert_eq!(p["discriminant"], pb * pb - 4.0 * pa * pc);
    // The roots without cancellation: λ₁ = 2C/(B + √D), λ₂ = (B + √D)/(2A).
    let sd = (pb * pb - 4.0 * pa * pc).sqrt();
    let closed = [2.0 * pc / (pb + sd), (pb + sd) / (2.0 * pa)];
    let printed_lambda = [347.88895, 1287.52772];
    let printed_omega = [18.6518, 35.8821];
    let printed_f = [2.97, 5.71];
    // Unit shapes up to sign (the paper prints Φ₁ negative) and A2/A1.
    let printed_shape = [[0.9765, 0.2154], [0.4312, -0.9023]];
    let printed_ratio = [(0.2206, 4), (-2.09, 2)];
    let modes = m["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 2);
    let mut omega = [0.0; 2];
    for (j, mode) in modes.iter().enumerate() {
        let what = |f: &str| format!("mode {}: {f}", j + 1);
        let l = mode["eigenvalue"].as_f64().unwrap();
        near(l, closed[j], 8.0, &what("λ (closed form)"));
        near(
            p["roots"][j].as_f64().unwrap(),
            closed[j],
            8.0,
            &what("root"),
        );
        assert!(
            (l - printed_lambda[j]).abs() <= 0.5e-5,
            "{}",
            what("λ printed")
        );
        let w = mode["omega_rad_s"].as_f64().unwrap();
        omega[j] = w;
        near(w, l.sqrt(), 2.0, &what("ω = √λ"));
        assert!(
            (w - printed_omega[j]).abs() <= 0.5e-4,
            "{}",
            what("ω printed")
        );
        let f = mode["frequency_hz"].as_f64().unwrap();
        near(f, w / (2.0 * std::f64::consts::PI), 2.0, &what("f = ω/2π"));
        assert!((f - printed_f[j]).abs() <= 0.5e-2, "{}", what("f printed"));
        near(
            mode["period_s"].as_f64().unwrap(),
            1.0 / f,
            2.0,
            &what("T = 1/f"),
        );
        // (K − λM)φ = 0: A2/A1 = −(c11 − λa11)/(c12 − λa12).
        let ratio = -(c[0][0] - l * a[0][0]) / (c[0][1] - l * a[0][1]);
        let r = f64s(&mode["amplitude_ratios"]);
        assert_eq!(r[0], 1.0);
        near(r[1], ratio, 1e3, &what("A2/A1 from the first row"));
        let (want, digits) = printed_ratio[j];
        assert!(
            (r[1] - want).abs() <= 0.5 * 10f64.powi(-digits),
            "{}",
            what("ratio printed")
        );
        let u = f64s(&mode["shape_unit"]);
        near(u[0].hypot(u[1]), 1.0, 4.0, &what("|Φ| = 1"));
        near(u[1] / u[0], ratio, 1e3, &what("Φ ∝ (1, A2/A1)"));
        assert!(u[0] > 0.0, "{}", what("first component positive"));
        for (k, want) in printed_shape[j].iter().enumerate() {
            assert!((u[k] - want).abs() <= 0.5e-4, "{}", what("Φ printed"));
        }
        // Mass-normalised: φᵀMφ = 1, parallel to the unit shape.
        let v = f64s(&mode["shape_mass_normalized"]);
        let mass = a[0][0] * v[0] * v[0] + 2.0 * a[0][1] * v[0] * v[1] + a[1][1] * v[1] * v[1];
        near(mass, 1.0, 16.0, &what("φᵀMφ = 1"));
        near(v[1] / v[0], u[1] / u[0], 8.0, &what("φ ∥ Φ"));
    }
    near(
        m["beat_period_s"].as_f64().unwrap(),
        2.0 * std::f64::consts::PI / (omega[1] - omega[0]),
        4.0,
        "T_b = 2π/(ω₂ − ω₁)",
    );
    // The table of printed numbers quotes these fields.
    let numbers = r["paper_numbers"].as_array().unwrap();
    let beatlab: Vec<f64> = numbers
        .iter()
        .map(|n| n["beatlab"].as_f64().unwrap())
        .collect();
    let paper: Vec<f64> = numbers
        .iter()
        .map(|n| n["paper"].as_f64().unwrap())
        .collect();
    let field = |j: usize, f: &str| modes[j][f].as_f64().unwrap();
    let shape = |j: usize, k: usize| modes[j]["shape_unit"][k].as_f64().unwrap();
    let ratio = |j: usize| modes[j]["amplitude_ratios"][1].as_f64().unwrap();
    assert_eq!(
        beatlab,
        [
            14.0,
            6.0,
            6.0,
            5000.0,
            1500.0,
            4750.0,
            pa,
            pb,
            pc,
            field(0, "eigenvalue"),
            field(1, "eigenvalue"),
            field(0, "omega_rad_s"),
            field(1, "omega_rad_s"),
            field(0, "frequency_hz"),
            field(1, "frequency_hz"),
            -shape(0, 0),
            -shape(0, 1),
            shape(1, 0),
            shape(1, 1),
            ratio(0),
            ratio(1),
        ]
    );
    assert_eq!(
        paper,
        [
            14.0,
            6.0,
            6.0,
            5000.0,
            1500.0,
            4750.0,
            48.0,
            78500.0,
            21_500_000.0,
            347.88895,
            1287.52772,
            18.6518,
            35.8821,
            2.97,
            5.71,
            -0.9765,
            -0.2154,
            0.4312,
            -0.9023,
            0.2206,
            -2.09,
        ]
    );
}

#[test]
fn results_json_equals_simulate() {
    let r: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().to_str().unwrap();
    assert_eq!(
        r["simulation"],
        json(&["simulate", "--json", "--out", out_dir])
    );
    // And the data files are the same bytes.
    for f in ["response.csv", "spectrum.csv"] {
        let a = std::fs::read(dir.path().join(f)).unwrap();
        let b = std::fs::read(out().join("data").join(f)).unwrap();
        assert!(a == b, "{f} differs");
    }
    let rk = r["integrators"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["method"] == "rk45")
        .unwrap();
    assert_eq!(
        *rk,
        json(&["simulate", "--json", "--method", "rk45", "--out", out_dir])
    );
}

#[test]
fn results_json_equals_sweep_and_map() {
    let r: Value =
        serde_json::from_slice(&std::fs::read(out().join("results.json")).unwrap()).unwrap();
    let c3 = &r["sweeps"][0];
    assert_eq!(c3["parameter"], "c3");
    assert_eq!(
        *c3,
        json(&["sweep", "--param", "c3=100:1e6:241", "--log", "--json"])
    );
    let dir = tempfile::tempdir().unwrap();
    let map = json(&[
        "map",
        "--x",
        "c1=100:1e4:400",
        "--y",
        "c2=100:1e4:400",
        "--log",
        "both",
        "--json",
        "--out",
        dir.path().to_str().unwrap(),
    ]);
    assert_eq!(r["map"], map);
    for f in ["map.npy", "map.csv"] {
        let a = std::fs::read(dir.path().join(f)).unwrap();
        let b = std::fs::read(out().join("data").join(f)).unwrap();
        assert!(a == b, "{f} differs");
    }
    let c = &map["coalescence"][0];
    assert!((c["x"].as_f64().unwrap() - 500.0).abs() < 1e-9 * 500.0);
    assert!((c["y"].as_f64().unwrap() - 750.0).abs() < 1e-9 * 750.0);
}

#[test]
fn paper_into_a_file_path_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("taken");
    std::fs::write(&blocker, b"keep me").unwrap();
    let run = beatlab()
        .args(["paper", "--out"])
        .arg(&blocker)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(run.stdout.is_empty());
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("taken"), "{err}");
    assert_eq!(std::fs::read(&blocker).unwrap(), b"keep me");
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn plot_draws_every_panel_of_the_paper_in_both_formats() {
    let dir = tempfile::tempdir().unwrap();
    let panels: Vec<String> = (1..=10)
        .map(|k| k.to_string())
        .chain(["beat-period-map".into(), "parameter-sweeps".into()])
        .collect();
    for p in &panels {
        for ext in ["png", "svg"] {
            let f = dir.path().join(format!("{p}.{ext}"));
            beatlab()
                .args(["plot", p, "--out"])
                .arg(&f)
                .assert()
                .success();
            let bytes = std::fs::read(&f).unwrap();
            if ext == "png" {
                assert_not_blank(p, &bytes);
            } else {
                assert!(String::from_utf8(bytes.clone()).unwrap().contains("</svg>"));
            }
            // The same picture as `beatlab paper` draws with the same
            // defaults; the parameter sweeps (paper's figure has four of
            // them) one 620 × 430 panel for each of the 7 parameters, two
            // per row, under a 36 px title.
            let k: Option<usize> = p.parse().ok();
            let paper = match (k, p.as_str()) {
                (Some(k), _) => Some(format!("panels/{}.{ext}", FIG2[k - 1])),
                (None, "beat-period-map") => Some(format!("beat_period_map.{ext}")),
                _ => None,
            };
            match paper {
                Some(name) => assert!(
                    bytes == std::fs::read(out().join(&name)).unwrap(),
                    "plot {p}.{ext} differs from paper's {name}"
                ),
                None if ext == "png" => {
                    let (w, h, _, _) = decode(&bytes);
                    assert_eq!((w, h), (2 * 620, 36 + 430 * 7_u32.div_ceil(2)), "{p}");
                }
                None => {}
            }
        }
    }
    // A panel by name equals the same panel by number.
    let a = dir.path().join("named.png");
    beatlab()
        .args(["plot", "spectrum", "--out"])
        .arg(&a)
        .assert()
        .success();
    assert!(std::fs::read(&a).unwrap() == std::fs::read(dir.path().join("7.png")).unwrap());
}

#[test]
fn plot_handles_a_five_mass_chain() {
    let dir = tempfile::tempdir().unwrap();
    for p in ["1", "4", "5", "6", "7", "8", "9", "10"] {
        let f = dir.path().join(format!("chain-{p}.png"));
        beatlab()
            .args(["plot", p, "chain", "--out"])
            .arg(&f)
            .assert()
            .success();
        assert_not_blank(p, &std::fs::read(&f).unwrap());
    }
    // Panel 2 over a swept k: a picture of its own size, drawn from the
    // range (the same range written with units draws the same bytes, a
    // shorter one other bytes), whose values are the chain's closed form
    // ω_j = 2·√(k/m)·sin(jπ/12) at every point of the same sweep.
    let panel2 = |range: &str, name: &str| {
        let f = dir.path().join(name);
        beatlab()
            .args(["plot", "2", "chain", "--param", range, "--out"])
            .arg(&f)
            .assert()
            .success();
        std::fs::read(&f).unwrap()
    };
    let swept = panel2("k=10:1000:50", "chain-2.png");
    assert_not_blank("chain-2", &swept);
    assert_eq!(decode(&swept).0, 760);
    assert_eq!(decode(&swept).1, 520);
    assert!(swept == panel2("k=10 N/m:1000 N/m:50", "chain-2-units.png"));
    assert!(swept != panel2("k=10:100:50", "chain-2-shorter.png"));
    let sweep = json(&[
        "sweep",
        "chain",
        "--param",
        "k=10:1000:50",
        "--log",
        "--json",
    ]);
    let points = sweep["points"].as_array().unwrap();
    assert_eq!(points.len(), 50);
    for (i, point) in points.iter().enumerate() {
        let k = point["value"].as_f64().unwrap();
        let log = 1.0 + 2.0 * i as f64 / 49.0;
        assert!((k.log10() - log).abs() <= 1e-14, "k[{i}] = {k}");
        for (j, mode) in point["modes"].as_array().unwrap().iter().enumerate() {
            let exact = 2.0 * k.sqrt() * ((j + 1) as f64 * std::f64::consts::PI / 12.0).sin();
            let w = mode["omega_rad_s"].as_f64().unwrap();
            assert!(
                (w - exact).abs() <= 64.0 * 5.0 * f64::EPSILON * exact,
                "k = {k}: ω_{} = {w} vs {exact}",
                j + 1
            );
        }
    }
    let f = dir.path().join("chain-map.png");
    beatlab()
        .args([
            "plot",
            "beat-period-map",
            "chain",
            "--x",
            "k=10:1000:40",
            "--y",
            "m=0.1:10:40",
            "--out",
        ])
        .arg(&f)
        .assert()
        .success();
    assert_not_blank("chain map", &std::fs::read(&f).unwrap());
    // The map it draws: T_b = 2π/(ω₂ − ω₁) = π/(√(k/m)·(sin(π/6) − sin(π/12))),
    // largest at the stiffest-per-mass corner's opposite (k = 10, m = 10).
    let map = json(&[
        "map",
        "chain",
        "--x",
        "k=10:1000:40",
        "--y",
        "m=0.1:10:40",
        "--log",
        "both",
        "--json",
        "--out",
        dir.path().join("map").to_str().unwrap(),
    ]);
    let pi = std::f64::consts::PI;
    let beat = |k: f64, m: f64| pi / ((k / m).sqrt() * ((pi / 6.0).sin() - (pi / 12.0).sin()));
    for (key, want) in [("max", beat(10.0, 10.0)), ("min", beat(1000.0, 0.1))] {
        let got = map[key].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 1e-12 * want,
            "{key} T_b = {got} vs {want}"
        );
    }
    assert_eq!(map["argmax"]["x"], 10.0);
    assert_eq!(map["argmax"]["y"], 10.0);
    assert_eq!(map["degenerate_cells"], 0);
}

fn plot_fails(args: &[&str], needle: &str) {
    let dir = tempfile::tempdir().unwrap();
    let run = beatlab()
        .current_dir(dir.path())
        .args(args)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2), "{args:?}");
    assert!(run.stdout.is_empty(), "{args:?}");
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "{args:?} left a file"
    );
}

#[test]
fn plot_rejects_bad_input_without_writing() {
    plot_fails(&["plot", "11"], "unknown panel `11`");
    plot_fails(&["plot", "spectrun"], "beat-period-map");
    plot_fails(&["plot", "1", "--out", "x.jpg"], "allowed: .png or .svg");
    plot_fails(&["plot", "2", "chain"], "model chain has no parameter c3");
    plot_fails(&["plot", "2", "--param", "c9=1:2:3"], "c9");
    plot_fails(&["plot", "1", "--x0", "0.01"], "--x0");
    plot_fails(&["plot", "1", "--dt", "-1"], "dt = -1");
}

/// Ten coordinates: every panel still draws (one colour and marker per
/// coordinate or mode; the palette cycles through ten).
#[test]
fn plot_handles_ten_degrees_of_freedom() {
    let dir = tempfile::tempdir().unwrap();
    let n = 10;
    let coords: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let mut toml = format!(
        "name = \"chain10\"\ncoordinates = [{}]\n[parameters]\nm = \"1 kg\"\nk = \"100 N/m\"\n",
        coords.join(", ")
    );
    for i in 1..=n {
        toml += &format!("[[inertia]]\nvalue = \"m\"\nvelocity = {{ x{i} = 1 }}\n");
    }
    toml += "[[spring]]\nvalue = \"k\"\nstretch = { x1 = 1 }\n";
    for i in 1..n {
        toml += &format!(
            "[[spring]]\nvalue = \"k\"\nstretch = {{ x{i} = -1, x{} = 1 }}\n",
            i + 1
        );
    }
    toml += &format!("[[spring]]\nvalue = \"k\"\nstretch = {{ x{n} = -1 }}\n");
    let model = dir.path().join("chain10.toml");
    std::fs::write(&model, toml).unwrap();
    for p in 1..=10 {
        let f = dir.path().join(format!("{p}.png"));
        beatlab()
            .args(["plot", &p.to_string()])
            .arg(&model)
            .args(["--param", "k=10:1000:40", "--out"])
            .arg(&f)
            .assert()
            .success();
        assert_not_blank(&format!("n = 10, panel {p}"), &std::fs::read(&f).unwrap());
    }
}

/// A run that fails while committing leaves the previous report exactly as it
/// was (the review's case: a folder in the way of report.html).
#[test]
fn a_failed_paper_run_keeps_the_previous_report() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("r");
    beatlab()
        .args(["paper", "--out"])
        .arg(&out)
        .assert()
        .success();
    // Mark every file so that a rewrite would show.
    let files = all_files(&out);
    for f in &files {
        std::fs::write(f, b"previous").unwrap();
    }
    std::fs::remove_file(out.join("report.html")).unwrap();
    std::fs::create_dir_all(out.join("report.html").join("x")).unwrap();
    let run = beatlab()
        .args(["paper", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("report.html"), "{err}");
    for f in files.iter().filter(|f| !f.ends_with("report.html")) {
        assert_eq!(
            std::fs::read(f).unwrap(),
            b"previous",
            "{} was touched",
            f.display()
        );
    }
    // No temporary or backup file is left.
    for e in std::fs::read_dir(&out).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(!name.starts_with('.'), "left behind: {name}");
    }
}
