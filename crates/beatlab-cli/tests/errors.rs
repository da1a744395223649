//! Bad inputs: each gives a message naming the field, the value and what is
//! allowed, exit status 2, and nothing on stdout.

mod common;

use common::{beatlab, json};
use std::io::Write;

/// A good two-mass model: parameters m1, m2 and k (shared with hostile_input.rs).
const GOOD: &str = include_str!("fixtures/two-mass.toml");

/// Runs `beatlab modes <args>` and checks exit 2, empty stdout and that
/// stderr contains every `needles`.
#[track_caller]
fn fails(args: &[&str], needles: &[&str]) {
    let out = beatlab().arg("modes").args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "args {args:?}: status {:?}, stderr {err}",
        out.status
    );
    assert!(
        out.stdout.is_empty(),
        "args {args:?}: stdout not empty: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    for n in needles {
        assert!(err.contains(n), "args {args:?}: stderr lacks {n:?}:\n{err}");
    }
}

/// A model file: GOOD with `from` replaced by `to`.
fn file_with(from: &str, to: &str) -> tempfile::NamedTempFile {
    assert!(GOOD.contains(from), "fixture lacks {from:?}");
    let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    f.write_all(GOOD.replacen(from, to, 1).as_bytes()).unwrap();
    f
}

#[track_caller]
fn file_fails(from: &str, to: &str, needles: &[&str]) {
    let f = file_with(from, to);
    fails(&[f.path().to_str().unwrap()], needles);
}

#[test]
fn the_fixture_itself_is_good() {
    let f = file_with("name", "name");
    beatlab()
        .args(["modes", f.path().to_str().unwrap()])
        .assert()
        .success();
}

#[test]
fn unknown_preset() {
    fails(
        &["papr"],
        &["`papr`", "did you mean `paper`", "presets: paper"],
    );
}

/// The operating system's message is the I/O error's source, printed once.
#[test]
fn an_io_error_is_printed_once() {
    let out = beatlab()
        .args(["modes", "no/such/model.toml"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(err.matches("No such file or directory").count(), 1, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}

#[test]
fn missing_file() {
    fails(
        &["no/such/model.toml"],
        &["no/such/model.toml", "No such file"],
    );
}

#[test]
fn override_unknown_parameter() {
    fails(
        &["--set", "m4=2"],
        &[
            "unknown parameter `m4`",
            "did you mean `m1`",
            "m1, m2, m3, R, c1, c2, c3",
        ],
    );
}

#[test]
fn override_without_equals() {
    fails(
        &["--set", "c1"],
        &["--set: override \"c1\"", "expected NAME=VALUE"],
    );
}

#[test]
fn override_unknown_unit() {
    fails(
        &["--set", "c1=20 N/cn"],
        &["unknown unit `cn`", "did you mean `cm`", "known units:"],
    );
}

#[test]
fn override_not_a_number() {
    fails(
        &["--set", "c1=abc"],
        &[
            "--set: override c1 = \"abc\" is not a number",
            "\"20 N/cm\"",
        ],
    );
}

#[test]
fn override_not_finite() {
    fails(
        &["--set", "c1=inf"],
        &["--set: override c1 = inf is not finite"],
    );
}

#[test]
fn negative_mass() {
    fails(
        &["--set", "m1=-2"],
        &["[[inertia]] \"m1\"", "value = -2", "must be > 0"],
    );
}

#[test]
fn negative_spring() {
    fails(
        &["--set", "c2=-1 N/cm"],
        &["[[spring]] \"c2\"", "value = -100", "must be ≥ 0"],
    );
}

#[test]
fn unknown_top_level_key() {
    file_fails(
        "coordinates =",
        "coordinate =",
        &[
            "unknown key `coordinate`",
            "did you mean `coordinates`",
            "allowed keys:",
        ],
    );
}

#[test]
fn unknown_element_key() {
    file_fails(
        "stretch = { x1 = 1, x2",
        "strech = { x1 = 1, x2",
        &[
            "unknown key `strech` in [[spring]] #1",
            "did you mean `stretch`",
        ],
    );
}

#[test]
fn unknown_coordinate() {
    file_fails(
        "velocity = { x2 = 1 }",
        "velocity = { y2 = 1 }",
        &[
            "unknown coordinate `y2`",
            "[[inertia]] #2",
            "did you mean `x2`",
            "coordinates: x1, x2",
        ],
    );
}

#[test]
fn unknown_parameter_in_expression() {
    file_fails(
        "value = \"m2\"",
        "value = \"m3*2\"",
        &[
            "unknown parameter `m3`",
            "value = \"m3*2\"",
            "parameters: m1, m2, k",
        ],
    );
}

#[test]
fn bad_expression() {
    file_fails(
        "value = \"m2\"",
        "value = \"m2*(1+\"",
        &["cannot parse expression \"m2*(1+\"", "column"],
    );
}

#[test]
fn toml_syntax_error() {
    file_fails(
        "coordinates = [\"x1\", \"x2\"]",
        "coordinates = [\"x1\", \"x2\"",
        &["not valid TOML"],
    );
}

#[test]
fn unknown_unit_in_file() {
    file_fails(
        "m1 = \"2 kg\"",
        "m1 = \"2 kilo\"",
        &["unknown unit `kilo`", "parameters.m1"],
    );
}

#[test]
fn reserved_parameter_name() {
    file_fails(
        "m2 = 3",
        "pi = 3",
        &["parameter name `pi` is not allowed", "reserved"],
    );
}

#[test]
fn duplicate_coordinate() {
    file_fails(
        "[\"x1\", \"x2\"]",
        "[\"x1\", \"x1\"]",
        &["coordinate `x1` is defined twice"],
    );
}

#[test]
fn wrong_type() {
    file_fails(
        "coordinates = [\"x1\", \"x2\"]",
        "coordinates = \"x1\"",
        &["`coordinates` must be an array", "string"],
    );
}

#[test]
fn coordinate_without_inertia() {
    file_fails(
        "velocity = { x2 = 1 }",
        "velocity = { x1 = 1 }",
        &[
            "mass matrix is not positive definite",
            // Named by its diagonal entry (M_ii = 0), not an eigenvalue.
            "M[x2, x2] = 0e0 (coordinate 2 has no inertia)",
        ],
    );
}

#[test]
fn unstable_stiffness() {
    file_fails(
        "coordinates = [\"x1\", \"x2\"]",
        "coordinates = [\"x1\", \"x2\"]\nstiffness_matrix = [[-5000, 0], [0, 0]]",
        &[
            "stiffness matrix is not positive semidefinite",
            "smallest eigenvalue -",
        ],
    );
}

#[test]
fn asymmetric_matrix_and_wrong_shape() {
    let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    f.write_all(b"name = \"m\"\ncoordinates = [\"a\", \"b\"]\nmass_matrix = [[1, 0.5], [0.4, 1]]\nstiffness_matrix = [[1, 0], [0, 1]]\n").unwrap();
    fails(
        &[f.path().to_str().unwrap()],
        &[
            "mass matrix is not symmetric",
            "(1,2) = 0.5 but (2,1) = 0.4",
        ],
    );
    let mut f = tempfile::Builder::new().suffix(".toml").tempfile().unwrap();
    f.write_all(b"name = \"m\"\ncoordinates = [\"a\", \"b\"]\nmass_matrix = [[1, 0], [0, 1]]\nstiffness_matrix = [[1, 0]]\n").unwrap();
    fails(
        &[f.path().to_str().unwrap()],
        &["stiffness_matrix has 1 rows, expected 2"],
    );
}

#[test]
fn missing_name_is_the_file_stem() {
    let f = file_with("name = \"t\"", "");
    let stem = f.path().file_stem().unwrap().to_str().unwrap().to_string();
    let out = beatlab()
        .args(["modes", f.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.starts_with(&format!("model {stem} — ")), "{stdout}");
}

#[test]
fn model_errors_name_the_file_once() {
    let f = file_with("name = \"t\"", "name = \"t\"\ncolour = 1");
    let path = f.path().to_str().unwrap();
    fails(&[path], &[&format!("{path}: unknown key `colour`")]);
    let out = beatlab().args(["modes", path]).output().unwrap();
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).matches(path).count(),
        1
    );
}

#[test]
fn unknown_option_is_a_usage_error() {
    fails(&["--frequency", "3"], &["--frequency"]);
}

/// An override keeps the dimension the model wrote the parameter with: a
/// bare number is SI, a unit of another dimension is refused (it was once
/// taken silently, `c1=3 kg` setting a stiffness to 3 N/m).
#[test]
fn overrides_keep_the_parameters_dimension() {
    fails(
        &["paper", "--set", "c1=3 kg"],
        &["override c1", "is a mass (kg)", "must be a stiffness (N/m)"],
    );
    let v = json(&["modes", "paper", "--set", "c1=25 N/cm", "--json"]);
    assert_eq!(v["parameters"]["c1"], 2500.0);
    // After a bare-number override the range still knows the unit.
    let s = json(&[
        "sweep",
        "paper",
        "--set",
        "c3=5000",
        "--param",
        "c3=1 N/cm:2 N/cm:2",
        "--json",
    ]);
    assert_eq!(s["unit"], "N/m");
}

#[test]
fn override_in_imperial_units() {
    // 25 lbf/in = 25·0.45359237·9.80665/0.0254 N/m exactly as defined.
    let lbf_in = 0.45359237 * 9.80665 / 0.0254;
    let imperial = json(&["modes", "--set", "c1=25 lbf/in", "--json"]);
    let si = json(&["modes", "--set", &format!("c1={}", 25.0 * lbf_in), "--json"]);
    assert_eq!(imperial["modes"], si["modes"]);
    // Unknown imperial spellings suggest the known symbol and list them all.
    fails(
        &["--set", "c1=25 lbs/in"],
        &[
            "unknown unit `lbs`",
            "did you mean `lb",
            "known units:",
            "slug",
            "take the prefixes",
        ],
    );
    // A mass for a stiffness: the dimension names both.
    fails(
        &["--set", "c1=25 lb"],
        &[
            "override c1 = \"25 lb\"",
            "a mass (kg)",
            "a stiffness (N/m)",
        ],
    );
}
