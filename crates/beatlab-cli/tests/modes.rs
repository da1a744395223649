//! `beatlab modes`: text and JSON output.

mod common;

use serde_json::Value;

fn json(args: &[&str]) -> Value {
    let mut all = vec!["modes"];
    all.extend_from_slice(args);
    all.push("--json");
    common::json(&all)
}

#[test]
fn json_has_every_field_and_the_paper_numbers() {
    let v = json(&[]);
    for key in [
        "model",
        "coordinates",
        "parameters",
        "mass_matrix",
        "stiffness_matrix",
        "characteristic_polynomial",
        "modes",
        "beat_period_s",
        "degenerate",
        "checks",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["model"], "paper");
    assert_eq!(v["parameters"]["c1"], 2000.0);
    assert_eq!(
        v["mass_matrix"],
        serde_json::json!([[14.0, 6.0], [6.0, 6.0]])
    );
    assert_eq!(v["characteristic_polynomial"]["A"], 48.0);
    assert_eq!(v["characteristic_polynomial"]["B"], 78500.0);
    assert_eq!(v["characteristic_polynomial"]["C"], 21500000.0);
    let m = &v["modes"][0];
    for key in [
        "index",
        "eigenvalue",
        "omega_rad_s",
        "frequency_hz",
        "period_s",
        "shape_unit",
        "shape_mass_normalized",
        "amplitude_ratios",
        "rigid_body",
    ] {
        assert!(m.get(key).is_some(), "mode lacks {key}");
    }
    assert!((m["omega_rad_s"].as_f64().unwrap() - 18.6518).abs() < 5e-5);
    assert!((v["modes"][1]["amplitude_ratios"][1].as_f64().unwrap() + 2.09).abs() < 5e-3);
    assert!(v["checks"]["residual_max"].as_f64().unwrap() < 1e-14);
    assert!(v["checks"]["orthogonality_max"].as_f64().unwrap() < 1e-14);
    assert_eq!(v["degenerate"], false);
}

#[test]
fn degenerate_beat_is_null_in_json_and_infinity_in_text() {
    let v = json(&["--set", "c1=500", "--set", "c2=7.5 N/cm"]);
    assert_eq!(v["degenerate"], true);
    assert!(v["beat_period_s"].is_null());
    let out = common::beatlab()
        .args(["modes", "--set", "c1=500", "--set", "c2=750"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("T_b = ∞"), "{text}");
    assert!(!text.contains("NaN") && !text.contains("inf "), "{text}");
}

#[test]
fn rigid_body_mode_reported() {
    let v = json(&["free-pair"]);
    assert_eq!(v["modes"][0]["rigid_body"], true);
    assert_eq!(v["modes"][0]["omega_rad_s"], 0.0);
    assert!(v["modes"][0]["period_s"].is_null());
    assert!(v["characteristic_polynomial"].is_object());
    let v = json(&["chain"]);
    assert!(v["characteristic_polynomial"].is_null(), "n != 2");
    assert_eq!(v["modes"].as_array().unwrap().len(), 5);
}

#[test]
fn text_reads_like_the_paper() {
    let out = common::beatlab().arg("modes").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for needle in [
        "a11 = 14",
        "a12 = 6",
        "a22 = 6",
        "c11 = 5000",
        "c12 = 1500",
        "c22 = 4750",
        "= 48",
        "= 78500",
        "= 21500000",
        "347.888951",
        "1287.527715",
        "18.651781",
        "35.8821364",
        "2.96852",
        "5.710819",
        "0.220581",
        "-2.0923759",
        "T_b = 0.364657914 s",
        "all passed",
    ] {
        assert!(text.contains(needle), "text lacks {needle:?}:\n{text}");
    }
}

#[test]
fn help_explains_options_with_units() {
    let out = common::beatlab()
        .args(["modes", "--help"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("--set") && text.contains("N/cm") && text.contains("--json"),
        "{text}"
    );
    let out = common::beatlab().arg("--help").output().unwrap();
    assert!(out.status.success());
}

/// `beatlab modes <args>`'s stdout (it must succeed).
fn text(args: &[&str]) -> String {
    let out = common::beatlab().arg("modes").args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Issue 27 item 5: the amplitude ratios' note fits the model's size (the
/// paper's r_i is the entry j = 2, the last one only for n = 2).
#[test]
fn the_amplitude_ratio_note_fits_any_number_of_coordinates() {
    let three = text(&[&common::model("three-mass")]);
    assert!(
        three.contains("amplitude ratios φ_j/φ_1, j = 1 … 3 (the paper's r_i"),
        "{three}"
    );
    assert!(!three.contains("for n = 2"), "{three}");
    let paper = text(&[]);
    assert!(paper.contains("is the last entry for n = 2)"), "{paper}");
}

/// Issue 27 item 5: `--equations` writes the damping term and the inputs'
/// terms with their entries. The quarter car: M = diag(250, 35) kg,
/// C = cs·[[1, −1], [−1, 1]] with cs = 1000 N·s/m, K = [[16000, −16000],
/// [−16000, 176000]] N/m, and the road pushes the wheel through the tyre:
/// −K_u u = 160000·road on the wheel's row.
#[test]
fn equations_of_a_damped_model_with_an_input_have_every_term() {
    let s = text(&[&common::model("quarter-car"), "--equations"]);
    assert!(
        s.contains(
            "linearised equations of motion M x'' + C x' + K x = −(M_u u'' + C_u u' + K_u u)"
        ),
        "{s}"
    );
    assert!(
        s.contains("a11·body'' + a12·wheel'' + d11·body' + d12·wheel' + c11·body + c12·wheel = 0"),
        "{s}"
    );
    assert!(
        s.contains("  250·body'' + 1000·body' − 1000·wheel' + 16000·body − 16000·wheel = 0"),
        "{s}"
    );
    assert!(
        s.contains(
            "  35·wheel'' − 1000·body' + 1000·wheel' − 16000·body + 176000·wheel = 160000·road"
        ),
        "{s}"
    );
    // The undamped paper keeps Eq. 6 as it was.
    let paper = text(&["--equations"]);
    assert!(
        paper.contains("linearised equations of motion M x'' + K x = 0 (Eq. 6;"),
        "{paper}"
    );
    assert!(
        !paper.contains("x1' ") && !paper.contains("C x'"),
        "{paper}"
    );
}

/// Issue 27 item 4: `--units rpm|cpm` adds `frequency_rpm` = 60·f to every
/// mode of the JSON (the other fields unchanged) and replaces the text's
/// f (Hz) and f_d (Hz) columns; hz and rad/s are there already and change
/// no byte; an unknown unit exits 2 naming the allowed ones.
#[test]
fn modes_in_rpm_and_cpm() {
    let damped = common::model("paper-damped");
    for m in ["paper", damped.as_str()] {
        let base = json(&[m]);
        for u in ["hz", "rad/s"] {
            assert_eq!(json(&[m, "--units", u]), base, "{m} --units {u}");
            assert_eq!(text(&[m, "--units", u]), text(&[m]), "{m} --units {u}");
        }
        for u in ["rpm", "cpm"] {
            let v = json(&[m, "--units", u]);
            let field = format!("frequency_{u}");
            let modes = v["modes"].as_array().unwrap();
            assert_eq!(modes.len(), 2);
            for (got, want) in modes.iter().zip(base["modes"].as_array().unwrap()) {
                let hz = want["frequency_hz"].as_f64().unwrap();
                // To 1 ulp: serde_json's parser may round the last bit.
                let v = got[&field].as_f64().unwrap();
                assert!(
                    (v - 60.0 * hz).abs() <= 2.0 * f64::EPSILON * v,
                    "{m} {field}: {v}"
                );
                let mut rest = got.clone();
                rest.as_object_mut().unwrap().remove(&field);
                assert_eq!(&rest, want, "{m}: only {field} is added");
            }
            let mut rest = v.clone();
            rest["modes"] = base["modes"].clone();
            assert_eq!(rest, base, "{m}: nothing else changes");
            let t = text(&[m, "--units", u]);
            assert!(
                t.contains(&format!("f ({u})")) && !t.contains("f (Hz)"),
                "{t}"
            );
        }
    }
    let t = text(&[damped.as_str(), "--units", "rpm"]);
    assert!(t.contains("f_d (rpm)") && !t.contains("f_d (Hz)"), "{t}");
    common::fails(
        &["modes", "--units", "furlong/s"],
        &["furlong/s", "--units", "hz", "rad/s", "rpm", "cpm"],
    );
}

/// `--sensitivity`: ∂f/∂c1 and ∂T_b/∂c1 of the JSON against a central
/// difference of two independent `modes --set` runs (relative step 10⁻⁴:
/// truncation ≈ 10⁻⁹, rounding ≈ 10⁻¹², of the scale f/c1; allowed 10⁻⁷).
#[test]
fn sensitivity_json_matches_a_central_difference_of_two_runs() {
    let v = json(&["--sensitivity", "c1"]);
    let p = &v["sensitivities"]["parameters"][0];
    assert_eq!(p["parameter"], "c1");
    assert_eq!(p["unit"], "N/m");
    let h = 0.2; // 1e-4 of c1 = 2000 N/m
    let up = json(&["--set", "c1=2000.2"]);
    let down = json(&["--set", "c1=1999.8"]);
    for i in 0..2 {
        let f = |v: &Value| v["modes"][i]["frequency_hz"].as_f64().unwrap();
        let fd = (f(&up) - f(&down)) / (2.0 * h);
        let exact = p["modes"][i]["frequency_hz_per_si"].as_f64().unwrap();
        assert!(
            (exact - fd).abs() <= 1e-7 * f(&v) / 2000.0,
            "∂f{}/∂c1: {exact} vs {fd}",
            i + 1
        );
    }
    let t = |v: &Value| v["beat_period_s"].as_f64().unwrap();
    let fd = (t(&up) - t(&down)) / (2.0 * h);
    let exact = p["beat_period"]["beat_period_s_per_si"].as_f64().unwrap();
    assert!(
        (exact - fd).abs() <= 1e-7 * t(&v) / 2000.0,
        "∂T_b/∂c1: {exact} vs {fd}"
    );
    assert_eq!(p["beat_period"]["state"], "differentiable");
    // Without the flag the JSON is as before: no `sensitivities`.
    assert!(json(&[]).get("sensitivities").is_none());
}

#[test]
fn sensitivity_csv_has_a_row_per_parameter_quantity_and_mode() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    common::beatlab()
        .args([
            "modes",
            "paper",
            "--sensitivity",
            "c1,m3",
            "--sensitivity-csv",
        ])
        .arg(&csv)
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "parameter,unit,value_si,quantity,mode,value,derivative,derivative_unit,normalized,state"
    );
    // 2 parameters × (2 modes × 3 quantities + T_b).
    assert_eq!(lines.len(), 1 + 2 * 7);
    assert!(
        lines[3].starts_with("c1,N/m,2000.0,frequency,1,2.96852"),
        "{}",
        lines[3]
    );
    assert!(lines[3].contains(",Hz/(N/m),"));
    assert!(
        lines[14].starts_with("m3,kg,8.0,beat_period,,"),
        "{}",
        lines[14]
    );
}

#[test]
fn sensitivity_bad_input_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    let csv_arg = csv.to_str().unwrap();
    common::fails(
        &[
            "modes",
            "paper",
            "--sensitivity",
            "c4",
            "--sensitivity-csv",
            csv_arg,
        ],
        &[
            "--sensitivity c4",
            "unknown parameter `c4`",
            "did you mean `c1`",
        ],
    );
    common::fails(
        &["modes", "paper", "--sensitivity", "c1,c1"],
        &["parameter c1 is named twice"],
    );
    common::fails(
        &["modes", "paper", "--sensitivity", "c1,,c2"],
        &["empty parameter name"],
    );
    common::fails(
        &["modes", "paper", "--sensitivity", "m3*R"],
        &["unknown parameter `m3*R`"],
    );
    common::fails(
        &["modes", "paper", "--sensitivity-csv", csv_arg],
        &["--sensitivity"],
    );
    assert!(!csv.exists());
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "a temporary was left"
    );
}

#[test]
fn a_damped_model_of_more_than_two_modes_lists_every_pairs_damped_beat() {
    // The four-mode absorber: the text gives T_b = 1/|f_d,j+1 − f_d,j| of
    // each adjacent pair, from the JSON's damped frequencies.
    let path = format!(
        "{}/tests/fixtures/absorber-3dof.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let v = json(&[&path]);
    let fd: Vec<f64> = v["damped"]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["damped_frequency_hz"].as_f64().unwrap())
        .collect();
    assert_eq!(fd.len(), 4);
    let out = common::beatlab().args(["modes", &path]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    for j in 0..3 {
        let line = text
            .lines()
            .find(|l| {
                l.trim_start()
                    .starts_with(&format!("damped modes {}–{}:", j + 1, j + 2))
            })
            .unwrap_or_else(|| panic!("no pair {}–{} in {text}", j + 1, j + 2));
        let tb: f64 = line
            .split("T_b = ")
            .nth(1)
            .and_then(|r| r.trim_end_matches(" s").parse().ok())
            .unwrap();
        let want = 1.0 / (fd[j + 1] - fd[j]).abs();
        assert!((tb - want).abs() <= 1e-8 * want, "{line}: {want}");
    }
}

/// `coordinate_units` says which coordinates are angles (the model's
/// `angles`) and is absent when every one is a length; the text names the
/// units of M's and K's entries accordingly.
#[test]
fn coordinate_units_follow_the_models_angles() {
    let cart = json(&[&common::model("pendulum-cart")]);
    assert_eq!(cart["coordinate_units"], serde_json::json!(["m", "rad"]));
    let pendulums = json(&["pendulums"]);
    assert_eq!(
        pendulums["coordinate_units"],
        serde_json::json!(["rad", "rad"])
    );
    assert!(json(&["paper"]).get("coordinate_units").is_none());
    let out = common::beatlab()
        .args(["modes", "pendulums"])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("inertia coefficients a_ij (kg·m²;"), "{text}");
    assert!(
        text.contains("stiffness coefficients c_ij (N·m/rad;"),
        "{text}"
    );
}
