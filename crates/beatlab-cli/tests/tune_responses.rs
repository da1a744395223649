//! `beatlab tune --target frf-peak[IN->OUT]<=P` and `--target
//! transfer[FROM->TO]=τ`: designs met and checked by an independent
//! `beatlab frf` / `beatlab modes` run on the written model; an infeasible
//! peak bound (exit 1, the closest point); bad input (exit 2, naming it, no
//! file written).

mod common;

use common::{beatlab, fails, json, model};

fn absorber() -> String {
    format!(
        "{}/tests/fixtures/absorber.toml",
        env!("CARGO_MANIFEST_DIR")
    )
}

#[test]
fn frf_peak_design_is_checked_by_an_frf_run_on_the_written_model() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tuned.toml");
    let o = out.to_str().unwrap();
    let r = json(&[
        "tune",
        &absorber(),
        "--vary",
        "ka=500:8000",
        "--vary",
        "ca=0.5:100",
        "--target",
        "frf-peak[x1]<=1.7e-4 m/N",
        "--json",
        "--write-model",
        o,
    ]);
    assert_eq!(r["status"], "met");
    assert_eq!(r["targets"][0]["kind"], "frf-peak");
    assert_eq!(r["targets"][0]["frf"], "receptance");
    // An independent FRF of the written model on a fine grid, and its
    // refined peaks: none above the bound.
    let frf = dir.path().join("frf");
    let f = frf.to_str().unwrap();
    beatlab()
        .args([
            "frf",
            o,
            "--input",
            "x1",
            "--output",
            "x1",
            "--freq",
            "0:40:20001",
            "--out",
            f,
        ])
        .assert()
        .success();
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(frf.join("summary.json")).unwrap()).unwrap();
    let peaks: Vec<f64> = summary["peaks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["magnitude"].as_f64().unwrap())
        .collect();
    assert_eq!(peaks.len(), 2, "{summary}");
    let largest = peaks.iter().copied().fold(0.0, f64::max);
    assert!(largest <= 1.7e-4 * (1.0 + 1e-10), "{peaks:?}");
    let achieved = r["answer"]["targets"][0]["achieved_si"].as_f64().unwrap();
    assert!(
        (achieved / largest - 1.0).abs() < 1e-10,
        "{achieved} vs {largest}"
    );
}

#[test]
fn transfer_design_is_checked_by_a_modes_run_on_the_written_model() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tuned.toml");
    let o = out.to_str().unwrap();
    let r = json(&[
        "tune",
        "paper",
        "--vary",
        "c3=100:20000",
        "--target",
        "transfer[x1->x2]=0.5",
        "--json",
        "--write-model",
        o,
    ]);
    assert_eq!(r["status"], "met");
    let modes = json(&["modes", o, "--json"]);
    // Two modes: τ = 4c₁²/(M₁₁(M⁻¹)₂₂), c₁ = φ₂₁(Mφ₁)₁, with the paper's
    // M = [[14, 6], [6, 6]] kg (c3 does not enter M).
    let phi: Vec<f64> = modes["modes"][0]["shape_mass_normalized"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let c1 = phi[1] * (14.0 * phi[0] + 6.0 * phi[1]);
    let tau = 4.0 * c1 * c1 / (14.0 * 14.0 / 48.0);
    assert!((tau / 0.5 - 1.0).abs() < 1e-10, "{tau}");
}

#[test]
fn an_infeasible_frf_peak_bound_prints_the_closest_point_and_exits_1() {
    // Below the H∞ optimum 1.602e-4 m/N of this absorber.
    let out = beatlab()
        .args([
            "tune",
            &absorber(),
            "--vary",
            "ka=500:8000",
            "--vary",
            "ca=0.5:100",
            "--target",
            "frf-peak[x1]<=1.5e-4 m/N",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("NOT met within the bounds: the closest achievable point"),
        "{text}"
    );
    assert!(text.contains("target frf-peak[x1]<=1.5e-4 m/N"), "{text}");
}

#[test]
fn bad_response_targets_are_refused_naming_them_and_write_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t.toml");
    let o = out.to_str().unwrap();
    let (a, paper) = (absorber(), model("paper"));
    let cases: [(&str, &str, &str, &[&str]); 6] = [
        (
            &a,
            "ka=500:8000",
            "frf-peak[x1->x7]<=2e-4 m/N",
            &["--target", "x7", "xa"],
        ),
        (
            &a,
            "ka=500:8000",
            "frf-peak[x1]<=2e-4 N",
            &["--target", "m/N"],
        ),
        (
            &a,
            "ka=500:8000",
            "frf-peak[x1]>=2e-4 m/N",
            &["--target", "<=P"],
        ),
        (
            &paper,
            "c3=100:20000",
            "frf-peak[x1]<=2e-4 m/N",
            &["--target", "undamped"],
        ),
        (
            &paper,
            "c3=100:20000",
            "transfer=1.2",
            &["--target", "0 < τ ≤ 1"],
        ),
        (
            &paper,
            "c3=100:20000",
            "transfer[x1->z]=0.9",
            &["--target", "z", "x2"],
        ),
    ];
    for (m, vary, target, needles) in cases {
        fails(
            &[
                "tune",
                m,
                "--vary",
                vary,
                "--target",
                target,
                "--write-model",
                o,
            ],
            needles,
        );
        assert!(!out.exists(), "{target} wrote {o}");
    }
}
