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
