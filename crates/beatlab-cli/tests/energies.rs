//! The CLI on models written as energies: `modes --equations`, the
//! equilibrium in text and JSON, `simulate --nonlinear`, sweeps and maps,
//! and the errors (exit 2, nothing written).

mod common;

use common::{beatlab, fails, json, model};
use std::io::Write;

fn text(args: &[&str]) -> String {
    let out = beatlab().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn modes_prints_the_derived_coefficients_and_equations() {
    let s = text(&["modes", &model("paper-energies"), "--equations"]);
    for needle in [
        "T = 1/2*m1*x1'^2",
        "linearised about the equilibrium q*: x1 = 0, x2 = 0",
        "a11 = 14   a12 = 6   a22 = 6",
        "c11 = 5000   c12 = 1500   c22 = 4750",
        "a11·x1'' + a12·x2'' + c11·x1 + c12·x2 = 0",
        "a12·x1'' + a22·x2'' + c12·x1 + c22·x2 = 0",
        "14·x1'' + 6·x2'' + 5000·x1 + 1500·x2 = 0",
        "6·x1'' + 6·x2'' + 1500·x1 + 4750·x2 = 0",
        "2.96852322",
    ] {
        assert!(s.contains(needle), "lacks {needle:?}:\n{s}");
    }
    // The element preset gives the same numbers, without an equilibrium line.
    let p = text(&["modes", "paper", "--equations"]);
    assert!(p.contains("14·x1'' + 6·x2'' + 5000·x1 + 1500·x2 = 0"));
    assert!(!p.contains("equilibrium"));
    // Negative coefficients are written with a minus sign.
    let c = text(&["modes", &model("pendulums-energies"), "--equations"]);
    assert!(c.contains("1·th1'' + 12.31·th1 − 2.5·th2 = 0"), "{c}");
}

#[test]
fn the_equilibrium_is_reported_in_json_and_text() {
    let v = json(&["modes", &model("pendulum-pushed"), "--json"]);
    let th = v["equilibrium"]["th"].as_f64().unwrap();
    assert!((th - (5.0f64 / 9.81).atan()).abs() < 1e-14, "{th}");
    let s = text(&["modes", &model("pendulum-pushed"), "--equations"]);
    assert!(
        s.contains("about the equilibrium q* (th = 0.471364758806"),
        "{s}"
    );
    assert!(s.contains("1 degree of freedom"), "{s}");
    // Element models have no equilibrium field (their JSON is unchanged).
    let v = json(&["modes", "paper", "--json"]);
    assert!(v.get("equilibrium").is_none());
}

#[test]
fn simulate_nonlinear_writes_the_full_motion() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("dp");
    let v = json(&[
        "simulate",
        &model("double-pendulum"),
        "--nonlinear",
        "--x0",
        "2,2.5",
        "--duration",
        "5",
        "--dt",
        "0.01",
        "--rtol",
        "1e-11",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["method"], "rk45");
    assert_eq!(v["equations"], "nonlinear");
    assert!(v["max_error_vs_exact"].is_null());
    assert_eq!(v["equilibrium"]["th1"], 0.0);
    assert!(v["energy"]["max_relative_drift"].as_f64().unwrap() < 1e-8);
    let csv = std::fs::read_to_string(out.join("response.csv")).unwrap();
    assert_eq!(csv.lines().count(), 502);
    assert!(csv.starts_with("t,th1,th2,v_th1,v_th2,a_th1,a_th2,T,U,E\n0.0,2.0,2.5,0.0,0.0,"));
    // Linear runs of the same file still default to the exact solution.
    let v = json(&[
        "simulate",
        &model("double-pendulum"),
        "--duration",
        "1",
        "--out",
        dir.path().join("lin").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["method"], "exact");
    assert!(v.get("equations").is_none());
}

#[test]
fn simulate_nonlinear_refusals() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never");
    let o = out.to_str().unwrap();
    fails(
        &["simulate", "paper", "--nonlinear", "--out", o],
        &["--nonlinear", "energy expressions"],
    );
    fails(
        &[
            "simulate",
            &model("double-pendulum"),
            "--nonlinear",
            "--method",
            "exact",
            "--out",
            o,
        ],
        &["--method exact cannot integrate --nonlinear", "rk45"],
    );
    fails(
        &[
            "simulate",
            &model("double-pendulum"),
            "--nonlinear",
            "--method",
            "verlet",
            "--out",
            o,
        ],
        &["--method verlet"],
    );
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn sweeps_and_maps_of_energy_models() {
    let dir = tempfile::tempdir().unwrap();
    let v = json(&[
        "sweep",
        &model("pendulum-pushed"),
        "--param",
        "F=0:20:5",
        "--out",
        dir.path().join("s").to_str().unwrap(),
        "--json",
    ]);
    let points = v["points"].as_array().unwrap();
    let last = points[4]["modes"][0]["omega_rad_s"].as_f64().unwrap();
    let want = (9.81f64.powi(2) + 400.0).sqrt().sqrt();
    assert!((last - want).abs() < 1e-12 * want, "{last} vs {want}");
    let status = beatlab()
        .args([
            "map",
            &model("double-pendulum"),
            "--x",
            "m2=0.5:2:20",
            "--y",
            "L2=0.5:2:20",
            "--out",
            dir.path().join("m").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
}

#[test]
fn energy_model_errors_name_the_file_and_the_problem() {
    let bad = |body: &str| {
        let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
        f.write_all(body.as_bytes()).unwrap();
        f
    };
    let head = "coordinates = [\"x\"]\n";
    let f = bad(&format!(
        "{head}kinetic = \"1/2*m*x'^2 + m*x'\"\n[parameters]\nm = 1\n"
    ));
    let p = f.path().to_str().unwrap();
    fails(&["modes", p], &[p, "linear in x'", "gyroscopic"]);
    let f = bad(&format!(
        "{head}kinetic = \"1/2*x'^2\"\npotential = \"1/2*x^2 - x\"\nequilibrium = {{ x = 0.5 }}\n"
    ));
    let p = f.path().to_str().unwrap();
    fails(
        &["modes", p],
        &[p, "∂U/∂x = -0.5 at x = 0.5", "equilibrium = \"solve\""],
    );
    let f = bad(&format!(
        "{head}kinetic = \"1/2*x'^2\"\npotential = \"cos(x)\"\nequilibrium = {{ x = 0 }}\n"
    ));
    fails(
        &["modes", f.path().to_str().unwrap()],
        &["unstable", "-1.0"],
    );
    let f = bad(&format!(
        "{head}kinetic = \"1/2*x'^2\"\nequilibrium = \"maybe\"\n"
    ));
    fails(
        &["modes", f.path().to_str().unwrap()],
        &["equilibrium = \"maybe\"", "\"solve\""],
    );
    let f = bad(&format!("{head}kinetic = \"1/2*y'^2\"\n"));
    fails(
        &["modes", f.path().to_str().unwrap()],
        &["unknown name `y'`", "x'"],
    );
}
