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
                assert!(String::from_utf8(bytes).unwrap().contains("</svg>"));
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
    let f = dir.path().join("chain-2.png");
    beatlab()
        .args(["plot", "2", "chain", "--param", "k=10:1000:50", "--out"])
        .arg(&f)
        .assert()
        .success();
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
