//! `beatlab modes` on graded models: the issue's example to full relative
//! accuracy, and a refusal (exit 2, the mode named, nothing on stdout) where
//! relative accuracy cannot be guaranteed.

mod common;

use std::path::PathBuf;

/// Writes `text` to a fresh model file in the temporary folder.
fn model(stem: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("beatlab-graded-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{stem}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn the_issues_graded_mass_example_is_right_to_1e_12() {
    let path = model(
        "graded-mass",
        r#"name = "graded-mass"
coordinates = ["x1", "x2"]
mass_matrix = [["m1", 0], [0, "m2"]]
stiffness_matrix = [["2*k", "-k"], ["-k", "2*k"]]

[parameters]
m1 = "1e-6 kg"
m2 = "1e6 kg"
k = "1 N/m"
"#,
    );
    let v = common::json(&["modes", path.to_str().unwrap(), "--json"]);
    let _ = std::fs::remove_file(&path);
    // 50-digit reference (tools/graded_reference.py, first case).
    let want = [
        "1.49999999999962499999999981252e-6",
        "2000000.00000050009050377672323",
    ];
    for (i, w) in want.iter().enumerate() {
        let w: f64 = w.parse().unwrap();
        let got = v["modes"][i]["eigenvalue"].as_f64().unwrap();
        assert!(
            ((got - w) / w).abs() <= 1e-12,
            "mode {}: {got} vs {w}",
            i + 1
        );
    }
}

#[test]
fn an_eigenvalue_set_by_cancellation_is_refused_naming_the_mode() {
    // K = R(0.3) diag(2, 2e-11) R(0.3)ᵀ in binary64: λ₁ ≈ 2e-11 is left to
    // cancellation in every scaling.
    let path = model(
        "cancel",
        r#"name = "cancel"
coordinates = ["x1", "x2"]
mass_matrix = [["m", 0], [0, "m"]]
stiffness_matrix = [["1.8253356149114248", "0.5646424733893889"], ["0.5646424733893889", "0.17466438510857502"]]

[parameters]
m = "1 kg"
"#,
    );
    let out = common::beatlab()
        .args(["modes", path.to_str().unwrap()])
        .output()
        .unwrap();
    let _ = std::fs::remove_file(&path);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("mode 1: relative accuracy") && err.contains("cannot be guaranteed"),
        "{err}"
    );
}
