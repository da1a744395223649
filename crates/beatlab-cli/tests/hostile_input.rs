//! Hostile input through the real binary, for every command and every input
//! path (model files, `--set`, ranges, initial conditions, durations and
//! steps, option values). Each case must exit 2, name the culprit in
//! stderr, print nothing on stdout and leave its working folder exactly as
//! it was: the command runs in a fresh folder holding the model files and
//! a previous output at the `--out` it is given, and every file there is
//! compared byte for byte afterwards (so nothing is created or changed).
//! errors.rs covers the plain cases; these are the nasty values.

mod common;

use common::beatlab;
use std::collections::BTreeMap;
use std::path::Path;

/// A good two-mass model: parameters m1, m2 and k.
const GOOD: &str = include_str!("fixtures/two-mass.toml");

/// GOOD with `from` replaced by `to` (once).
fn good_with(from: &str, to: &str) -> Vec<u8> {
    assert!(GOOD.contains(from), "fixture lacks {from:?}");
    GOOD.replacen(from, to, 1).into_bytes()
}

/// Every file under `dir` (relative path → bytes; folders as empty entries).
fn snapshot(dir: &Path) -> BTreeMap<String, Option<Vec<u8>>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            let rel = p.strip_prefix(dir).unwrap().display().to_string();
            if p.is_dir() {
                out.insert(rel, None);
                stack.push(p);
            } else {
                out.insert(rel, Some(std::fs::read(&p).unwrap()));
            }
        }
    }
    out
}

/// Runs `beatlab <args>` in a fresh folder holding `files` and a previous
/// output at the command's `--out` (added unless given), and asserts exit 2,
/// every needle in stderr, empty stdout and an unchanged folder.
#[track_caller]
fn hostile(files: &[(&str, &[u8])], args: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path();
    for (name, bytes) in files {
        let p = work.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(p, bytes).unwrap();
    }
    std::fs::create_dir_all(work.join("prev")).unwrap();
    std::fs::write(work.join("prev/response.csv"), "old response\n").unwrap();
    std::fs::write(work.join("prev/map.csv"), "old map\n").unwrap();
    std::fs::write(work.join("prev.csv"), "old sweep\n").unwrap();
    std::fs::write(work.join("prev.png"), "old plot\n").unwrap();
    let mut args: Vec<&str> = args.to_vec();
    if !args.contains(&"--out") {
        match args[0] {
            "simulate" | "map" | "paper" => args.extend(["--out", "prev"]),
            "sweep" => args.extend(["--out", "prev.csv"]),
            "plot" => args.extend(["--out", "prev.png"]),
            _ => {}
        }
    }
    let before = snapshot(work);
    let out = beatlab().args(&args).current_dir(work).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?}: status {:?}, stderr {err}",
        out.status
    );
    assert!(
        out.stdout.is_empty(),
        "{args:?}: stdout not empty: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}:\n{err}");
    }
    assert!(err.len() < 2000, "{args:?}: a {} byte message", err.len());
    assert_eq!(before, snapshot(work), "{args:?}: the folder changed");
}

/// A case with one model file `m.toml`.
#[track_caller]
fn model_case(text: &[u8], args: &[&str], needles: &[&str]) {
    hostile(&[("m.toml", text)], args, needles);
}

// ------------------------------------------------------------------ model files

#[test]
fn toml_syntax_error_gives_file_line_and_column_once() {
    let text = good_with("m2 = 3", "m2 = = 3");
    model_case(
        &text,
        &["modes", "m.toml"],
        &["m.toml: model is not valid TOML: line 5, column 6: "],
    );
    model_case(
        &text,
        &["sweep", "m.toml", "--param", "k=1:2:3"],
        &["line 5"],
    );
}

#[test]
fn unterminated_string_in_simulate() {
    model_case(
        &good_with("\"2 kg\"", "\"2 kg"),
        &["simulate", "m.toml"],
        &["m.toml: model is not valid TOML: line 4, column"],
    );
}

#[test]
fn unknown_key_in_map() {
    model_case(
        &good_with("[parameters]", "colour = \"red\"\n[parameters]"),
        &["map", "m.toml", "--x", "k=1:2:3", "--y", "m1=1:2:3"],
        &["m.toml: unknown key `colour` in the model"],
    );
}

#[test]
fn wrong_type_of_coordinates_in_plot() {
    model_case(
        &good_with("coordinates = [\"x1\", \"x2\"]", "coordinates = \"x1\""),
        &["plot", "displacement", "m.toml"],
        &["m.toml: `coordinates` must be an array", "\"x1\""],
    );
}

#[test]
fn wrong_type_of_parameter() {
    model_case(
        &good_with("m2 = 3", "m2 = [3]"),
        &["modes", "m.toml"],
        &["m.toml: `parameters.m2` must be a number"],
    );
}

#[test]
fn bad_unit_power_in_file() {
    model_case(
        &good_with("\"1 kN/m\"", "\"1 kN/m^-128\""),
        &["sweep", "m.toml", "--param", "m2=1:2:3"],
        &["m.toml: parameters.k = \"1 kN/m^-128\"", "unit powers"],
    );
}

#[test]
fn bad_expression_in_simulate() {
    model_case(
        &good_with("value = \"m2\"", "value = \"m2 ** 2\""),
        &["simulate", "m.toml"],
        &["m.toml: [[inertia]] #2: value: cannot parse expression \"m2 ** 2\" at column 5"],
    );
}

#[test]
fn deeply_nested_parentheses() {
    let deep = format!("{}m2{}", "(".repeat(100_000), ")".repeat(100_000));
    model_case(
        &good_with("value = \"m2\"", &format!("value = \"{deep}\"")),
        &["modes", "m.toml"],
        &[
            "m.toml: [[inertia]] #2: value",
            "nested more than 256 levels deep",
        ],
    );
}

#[test]
fn deeply_nested_unary_minus_in_map() {
    let deep = format!("{}1", "-".repeat(100_000));
    model_case(
        &good_with("x2 = -1", &format!("x2 = \"{deep}\"")),
        &["map", "m.toml", "--x", "k=1:2:3", "--y", "m1=1:2:3"],
        &["m.toml: [[spring]] #1: stretch.x2", "nested more than 256"],
    );
}

#[test]
fn deep_power_chain_in_plot() {
    let deep = vec!["1"; 100_000].join("^");
    model_case(
        &good_with("value = \"k\"", &format!("value = \"{deep}\"")),
        &["plot", "displacement", "m.toml"],
        &["m.toml: [[spring]] #1: value", "nested more than 256"],
    );
}

#[test]
fn deeply_nested_toml_arrays() {
    let deep = format!("x = {}{}\n", "[".repeat(100_000), "]".repeat(100_000));
    model_case(
        deep.as_bytes(),
        &["sweep", "m.toml", "--param", "k=1:2:3"],
        &["m.toml: model is not valid TOML: line 1, column 69: arrays and tables are nested more than 64 levels deep"],
    );
}

#[test]
fn deeply_nested_inline_tables() {
    let deep = format!("{}{}\n", "a = {b = ".repeat(50_000), "}".repeat(50_000));
    model_case(
        deep.as_bytes(),
        &["simulate", "m.toml"],
        &[
            "m.toml: model is not valid TOML: line 1",
            "nested more than 64",
        ],
    );
}

#[test]
fn huge_number_overflows_in_si() {
    model_case(
        &good_with("\"1 kN/m\"", "\"1e308 kN/m\""),
        &["modes", "m.toml"],
        &["m.toml: parameters.k = inf is not finite"],
    );
}

#[test]
fn huge_toml_integer() {
    model_case(
        &good_with("m2 = 3", "m2 = 99999999999999999999999"),
        &["modes", "m.toml"],
        &["m.toml: model is not valid TOML: line 5, column 6"],
    );
}

#[test]
fn nan_parameter_in_map() {
    model_case(
        &good_with("m2 = 3", "m2 = nan"),
        &["map", "m.toml", "--x", "k=1:2:3", "--y", "m1=1:2:3"],
        &["m.toml: parameters.m2 = NaN is not finite"],
    );
}

#[test]
fn infinite_coefficient_in_plot() {
    model_case(
        &good_with("velocity = { x1 = 1 }", "velocity = { x1 = -inf }"),
        &["plot", "displacement", "m.toml"],
        &["m.toml: [[inertia]] #1: velocity.x1 = -inf is not finite"],
    );
}

#[test]
fn expression_that_overflows_at_assembly() {
    model_case(
        &good_with("value = \"m2\"", "value = \"m2*1e308\""),
        &["simulate", "m.toml"],
        &["[[inertia]] #2: value = inf is not finite"],
    );
}

#[test]
fn empty_file_in_sweep() {
    model_case(
        b"",
        &["sweep", "m.toml", "--param", "k=1:2:3"],
        &["m.toml: missing key `coordinates` in the model"],
    );
}

#[test]
fn whitespace_and_comments_only() {
    model_case(
        b"\n\n   # nothing here\n\t\n",
        &["modes", "m.toml"],
        &["m.toml: missing key `coordinates`"],
    );
}

#[test]
fn binary_garbage_in_map() {
    model_case(
        b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe",
        &["map", "m.toml", "--x", "k=1:2:3", "--y", "m1=1:2:3"],
        &["m.toml", "valid UTF-8"],
    );
}

#[test]
fn nul_bytes_in_plot() {
    model_case(
        &good_with("m2 = 3", "m2 = 3\u{0}"),
        &["plot", "displacement", "m.toml"],
        &["m.toml: model is not valid TOML: line 5, column 6"],
    );
}

#[test]
fn missing_file_in_simulate() {
    hostile(
        &[],
        &["simulate", "no/such/m.toml"],
        &["no/such/m.toml", "No such file"],
    );
}

#[test]
fn missing_file_in_plot() {
    hostile(
        &[],
        &["plot", "1", "gone.toml"],
        &["gone.toml", "No such file"],
    );
}

#[test]
fn a_directory_as_model() {
    hostile(
        &[("d.toml/inside", b"x")],
        &["sweep", "d.toml", "--param", "k=1:2:3"],
        &["d.toml", "directory"],
    );
}

#[test]
fn too_many_coordinates() {
    // Past the dense limit a matrix written out as rows is refused before
    // its 6000 × 6000 entries are read; past 10⁷ names, any model.
    let names: Vec<String> = (0..6000).map(|i| format!("\"q{i}\"")).collect();
    let text = format!("coordinates = [{}]\nmass_matrix = [[1]]\n", names.join(","));
    model_case(
        text.as_bytes(),
        &["modes", "m.toml"],
        &["m.toml: coordinates = 6000 degrees of freedom is out of range: mass_matrix forms dense n × n matrices and needs n ≤ 5000"],
    );
    model_case(
        b"coordinates = { count = 10000001 }\n",
        &["modes", "m.toml"],
        &["m.toml: coordinates.count = 10000001 is out of range: an integer from 1 to 10000000"],
    );
}

#[test]
fn matrix_of_the_wrong_shape() {
    model_case(
        &good_with("[parameters]", "mass_matrix = [[1, 0], [0]]\n[parameters]"),
        &["simulate", "m.toml"],
        &["m.toml: mass_matrix[2] has 1 entries, expected 2"],
    );
}

#[test]
fn non_string_name() {
    model_case(
        &good_with("name = \"t\"", "name = 7"),
        &["modes", "m.toml"],
        &["m.toml: `name` must be a string, found integer 7"],
    );
}

// ------------------------------------------------------------------------ --set

#[test]
fn set_overflowing_unit() {
    hostile(
        &[],
        &["sweep", "--set", "c1=1e308 MN/m", "--param", "c3=1:2:3"],
        &["--set: override c1 = inf is not finite"],
    );
}

#[test]
fn set_unit_power_out_of_range() {
    hostile(
        &[],
        &["simulate", "--set", "c1=1 N/m^100"],
        &["--set: override c1 = \"1 N/m^100\"", "unit powers"],
    );
}

#[test]
fn set_empty_name() {
    hostile(
        &[],
        &["map", "--set", "=5", "--x", "c1=1:2:3", "--y", "c2=1:2:3"],
        &["--set", "unknown parameter ``"],
    );
}

#[test]
fn set_empty_value_in_plot() {
    hostile(
        &[],
        &["plot", "1", "--set", "c1="],
        &["--set: override c1 = \"\" is not a number"],
    );
}

#[test]
fn set_nan_in_modes() {
    hostile(
        &[],
        &["modes", "--set", "m1=NaN kg"],
        &["--set: override m1 = NaN is not finite"],
    );
}

// ---------------------------------------------------------------------- ranges

#[test]
fn range_whose_span_overflows() {
    hostile(
        &[],
        &["sweep", "--param", "c1=-1e308:1e308:3"],
        &["--param", "c1 STOP − START", "must be finite"],
    );
}

#[test]
fn range_with_an_astronomical_count() {
    hostile(
        &[],
        &[
            "map",
            "--x",
            "c1=1:2:99999999999999999999999",
            "--y",
            "c2=1:2:3",
        ],
        &[
            "--x: range \"c1=1:2:99999999999999999999999\"",
            "COUNT = 99999999999999999999999 is more than the limit of 1000000 points",
        ],
    );
}

#[test]
fn range_of_the_wrong_dimension() {
    hostile(
        &[],
        &["map", "--x", "c1=1:2:3", "--y", "c2=1 kg:2 kg:3"],
        &["--y", "c2 START = \"1 kg\"", "a stiffness"],
    );
}

#[test]
fn log_range_through_zero() {
    hostile(
        &[],
        &["sweep", "--param", "c1=0:1:5", "--log"],
        &["--param", "c1"],
    );
}

#[test]
fn range_of_an_unknown_parameter_in_plot() {
    hostile(
        &[],
        &["plot", "parameter-sweeps", "--param", "zz=1:2:3"],
        &["--param", "unknown parameter `zz`"],
    );
}

#[test]
fn range_with_four_parts() {
    hostile(
        &[],
        &["sweep", "--param", "c1=1:2:3:4"],
        &["--param", "c1=1:2:3:4", "found 4 part(s)"],
    );
}

#[test]
fn range_with_nan_end_in_plot() {
    hostile(
        &[],
        &["plot", "beat-period-map", "--x", "c1=nan:2:3"],
        &["--x", "c1 START = NaN is not finite"],
    );
}

// ------------------------------------------------------ initial conditions

#[test]
fn x0_with_too_many_components() {
    hostile(&[], &["simulate", "--x0", "1,2,3"], &["--x0", "3", "2"]);
}

#[test]
fn x0_not_finite() {
    hostile(&[], &["simulate", "--x0", "nan,0"], &["--x0", "NaN"]);
}

#[test]
fn x0_overflowing_in_plot() {
    hostile(
        &[],
        &["plot", "orbit", "--x0", "1e308 km,0"],
        &["--x0", "inf"],
    );
}

#[test]
fn v0_of_the_wrong_dimension() {
    hostile(&[], &["simulate", "--v0", "1 kg,0"], &["--v0", "1 kg"]);
}

#[test]
fn v0_empty_component() {
    hostile(&[], &["simulate", "--v0", "1,,"], &["--v0"]);
}

#[test]
fn mode_zero() {
    hostile(&[], &["simulate", "--mode", "0"], &["--mode", "0"]);
}

#[test]
fn mode_past_the_last() {
    hostile(&[], &["simulate", "--mode", "3"], &["--mode", "3"]);
}

#[test]
fn mode_beyond_usize() {
    hostile(
        &[],
        &["simulate", "--mode", "99999999999999999999999"],
        &["--mode", "99999999999999999999999"],
    );
}

// ------------------------------------------------------- durations and steps

#[test]
fn negative_duration() {
    hostile(
        &[],
        &["simulate", "--duration", "-1"],
        &["--duration = -1 is out of range"],
    );
}

#[test]
fn duration_that_overflows() {
    hostile(
        &[],
        &["simulate", "--duration", "1e308 h"],
        &["--duration", "inf"],
    );
}

/// Finite initial displacements whose energy overflows are refused as
/// `--x0`, before any response is computed.
#[test]
fn initial_displacement_whose_energy_overflows() {
    hostile(
        &[],
        &["simulate", "--x0", "1e308,1e308"],
        &["--x0 = ", "is out of range", "energy"],
    );
}

#[test]
fn zero_step() {
    hostile(
        &[],
        &["simulate", "--dt", "0"],
        &["--dt = 0 is out of range"],
    );
}

#[test]
fn step_of_the_wrong_dimension_in_plot() {
    hostile(
        &[],
        &["plot", "spectrum", "--dt", "1 kg"],
        &["--dt", "1 kg", "a time"],
    );
}

#[test]
fn too_many_steps() {
    hostile(
        &[],
        &["simulate", "--duration", "1e9", "--dt", "1e-9"],
        &["--duration/--dt = 1000000000000000000 samples is out of range"],
    );
}

#[test]
fn nan_duration_in_plot() {
    hostile(
        &[],
        &["plot", "energy", "--duration", "nan"],
        &["--duration", "NaN"],
    );
}

#[test]
fn rk45_tolerance_out_of_range() {
    hostile(
        &[],
        &["simulate", "--method", "rk45", "--rtol", "2"],
        &["--rtol", "2"],
    );
    hostile(
        &[],
        &["simulate", "--method", "rk45", "--atol", "-1e-3"],
        &["--atol = -0.001", "out of range"],
    );
}

// -------------------------------------------------------------- option values

#[test]
fn unknown_quantity_of_map() {
    hostile(&[], &["map", "--quantity", "beat"], &["--quantity", "beat"]);
}

#[test]
fn unknown_file_kind_of_map() {
    hostile(&[], &["map", "--files", "npy,xls"], &["--files", "xls"]);
}

#[test]
fn unknown_log_axes_of_map() {
    hostile(&[], &["map", "--log", "z"], &["--log", "z"]);
}

#[test]
fn unknown_method_of_simulate() {
    hostile(
        &[],
        &["simulate", "--method", "euler"],
        &["--method", "euler"],
    );
}

#[test]
fn paper_takes_no_model() {
    hostile(&[], &["paper", "chain"], &["chain"]);
}

#[test]
fn paper_unknown_option() {
    hostile(&[], &["paper", "--set", "c1=1"], &["--set"]);
}

#[test]
fn plot_unknown_format() {
    hostile(&[], &["plot", "1", "--out", "prev.pdf"], &["prev.pdf"]);
}

#[test]
fn modes_json_with_a_value() {
    hostile(&[], &["modes", "--json=yes"], &["--json"]);
}

// ------------------------------ sparse path, --above and damping (issue 24, `sparse`)

/// models/chain.toml: ω_j = 20·sin(jπ/12) rad/s, the highest f₅ = 3.074637 Hz.
const CHAIN: &[u8] = include_bytes!("../../../models/chain.toml");

#[test]
fn sparse_above_beyond_the_spectrum_names_the_highest_frequency() {
    let top = 20.0 * (5.0 * std::f64::consts::PI / 12.0).sin() / (2.0 * std::f64::consts::PI);
    assert_eq!(format!("{top:.6}"), "3.074637");
    hostile(
        &[("m.toml", CHAIN)],
        &[
            "modes", "m.toml", "--sparse", "--count", "1", "--above", "1e3",
        ],
        &[
            "no modes lie at or above f = 1000 Hz",
            "all 5 natural frequencies are below it",
            "the highest is 3.074637 Hz",
        ],
    );
}

#[test]
fn sparse_above_with_fewer_modes_above_than_asked() {
    // f₄ = 2.757 Hz < 3 Hz < f₅: one mode lies above.
    hostile(
        &[("m.toml", CHAIN)],
        &[
            "modes", "m.toml", "--sparse", "--count", "2", "--above", "3",
        ],
        &["only 1 of the 5 eigenvalues lie there", "ask for at most 1"],
    );
}

#[test]
fn sparse_above_on_a_damped_model_is_refused() {
    let car = include_bytes!("../../../models/quarter-car.toml");
    hostile(
        &[("m.toml", car)],
        &[
            "modes", "m.toml", "--sparse", "--count", "1", "--above", "1",
        ],
        &["undamped modes", "has damping (damper)", "dense path"],
    );
}

// ---------------------------------------------------------------------------
// Issue 24 (cliio): input files that are not regular files, clap errors on
// one line, negative option values, numbers in messages, long expressions.
// ---------------------------------------------------------------------------

/// A two-coordinate model whose stiffness matrix is read from `file`.
fn model_reading(file: &str) -> String {
    format!(
        "coordinates = [\"x1\", \"x2\"]\n\
         mass_matrix = [[1, 0], [0, 1]]\n\
         stiffness_matrix = {{ file = \"{file}\" }}\n"
    )
}

/// Runs `beatlab args` in `dir` with a 20 s limit and asserts exit 2 within
/// it, every needle on stderr (one line), nothing on stdout.
#[track_caller]
fn fails_in_time(dir: &Path, args: &[&str], needles: &[&str]) {
    let start = std::time::Instant::now();
    let out = beatlab()
        .current_dir(dir)
        .args(args)
        .timeout(std::time::Duration::from_secs(20))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?}: {:?} {err}",
        out.status
    );
    assert!(
        start.elapsed().as_secs() < 20,
        "{args:?}: took {:?}",
        start.elapsed()
    );
    assert!(out.stdout.is_empty(), "{args:?}");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("beatlab: error: "), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}:\n{err}");
    }
}

fn mkfifo(path: &Path) {
    let status = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .unwrap();
    assert!(status.success());
}

/// A FIFO with no writer as a matrix file or as the model file: refused at
/// once (it used to wait in open() for ever).
#[test]
fn a_fifo_without_writer_is_refused_not_waited_for() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    mkfifo(&d.join("K.mtx"));
    mkfifo(&d.join("fifo.toml"));
    std::fs::write(d.join("m.toml"), model_reading("K.mtx")).unwrap();
    fails_in_time(
        d,
        &["modes", "m.toml"],
        &["K.mtx: not a regular file (a FIFO); only regular files are read"],
    );
    fails_in_time(
        d,
        &["modes", "fifo.toml"],
        &["fifo.toml: not a regular file (a FIFO)"],
    );
}

/// /dev/zero as a `.mtx` or `.npy` file (through a symlink with that name)
/// and a FIFO fed by `yes`: refused unread (they used to be read without
/// limit, 2.1 GB and then out of memory).
#[test]
fn endless_matrix_files_are_refused_unread() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for name in ["K.mtx", "K.npy"] {
        std::os::unix::fs::symlink("/dev/zero", d.join(name)).unwrap();
        std::fs::write(d.join("m.toml"), model_reading(name)).unwrap();
        fails_in_time(
            d,
            &["modes", "m.toml"],
            &[
                &format!("{name}: not a regular file (a character device)"),
                "only regular files are read",
            ],
        );
    }
    mkfifo(&d.join("yes.mtx"));
    let mut yes = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec yes > yes.mtx")
        .current_dir(d)
        .spawn()
        .unwrap();
    std::fs::write(d.join("m.toml"), model_reading("yes.mtx")).unwrap();
    fails_in_time(
        d,
        &["modes", "m.toml"],
        &["yes.mtx: not a regular file (a FIFO)"],
    );
    yes.kill().unwrap();
    yes.wait().unwrap();
}

/// A sparse `.npy` file of 1 TiB that does not start with the magic is
/// refused at once with the magic's message (read first, before the rest,
/// which used to be read whole: an allocation of 1 TiB, an abort).
#[test]
fn a_large_file_without_the_npy_magic_is_refused_by_its_first_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let f = std::fs::File::create(d.join("K.npy")).unwrap();
    f.set_len(1 << 40).unwrap();
    std::fs::write(d.join("m.toml"), model_reading("K.npy")).unwrap();
    fails_in_time(
        d,
        &["modes", "m.toml"],
        &["K.npy, byte 0: bad .npy header: not a .npy file"],
    );
}

/// clap's own errors are one line with the prefix, exit 2; --help and
/// --version still print on stdout and succeed.
#[test]
fn usage_errors_are_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let cases: [(&[&str], &[&str]); 5] = [
        (
            &["simulate", "--window", "bogus"],
            &[
                "invalid value 'bogus' for '--window <WINDOW>'",
                "possible values: hann",
            ],
        ),
        (&["simulate", "--out", ""], &["--out <DIR>"]),
        (&["map", "--bogus"], &["unexpected argument '--bogus'"]),
        (
            &["modes", "--count", "-3"],
            &["invalid value '-3' for '--count <N>'"],
        ),
        (&[], &["give a command: modes, simulate"]),
    ];
    for (args, needles) in cases {
        fails_in_time(d, args, needles);
    }
    for flag in ["--help", "--version"] {
        let out = beatlab().arg(flag).output().unwrap();
        assert!(out.status.success());
        assert!(!out.stdout.is_empty() && out.stderr.is_empty());
        let text = String::from_utf8(out.stdout).unwrap();
        if flag == "--version" {
            assert_eq!(text, format!("beatlab {}\n", env!("CARGO_PKG_VERSION")));
        } else {
            assert!(text.contains("Usage: beatlab"), "{text}");
        }
    }
}

/// `--above -5` is a value (a negative frequency, refused as such), not an
/// unknown flag.
#[test]
fn a_negative_value_of_above_is_read_as_a_value() {
    let dir = tempfile::tempdir().unwrap();
    let out = beatlab()
        .current_dir(dir.path())
        .args(["modes", "--sparse", "--count", "1", "--above", "-5"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--above"), "{err}");
    assert!(!err.contains("unexpected argument"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
}

/// Numbers in messages are short: an equilibrium at x = 1e308 prints as
/// `1e308` (not 309 digits) and its tolerance is never NaN; a huge --set
/// value prints in scientific form.
#[test]
fn numbers_in_messages_are_short_and_limits_never_nan() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("e.toml"),
        "coordinates = [\"x\"]\n\
         kinetic = \"1/2*x'^2\"\n\
         potential = \"1/2*k*x^2\"\n\
         equilibrium = { x = 1e308 }\n\
         [parameters]\n\
         k = 1\n",
    )
    .unwrap();
    let out = beatlab()
        .current_dir(d)
        .args(["modes", "e.toml"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("x = 1e308"), "{err}");
    assert!(!err.contains("NaN") && !err.contains("00000000"), "{err}");
    assert!(!err.contains("≤ inf"), "{err}");
    assert!(err.len() < 400, "{} bytes: {err}", err.len());
    // 1e300 is finite: the message about it (a negative stiffness here)
    // shows it as 1e300, not 301 digits.
    let out = beatlab()
        .current_dir(d)
        .args(["modes", "--set", "c3=-1e300"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("-1e300"), "{err}");
    assert!(!err.contains("00000000"), "{err}");
}

/// Length is not nesting: a potential of 20 000 terms and a kinetic energy
/// with a 20 000-factor product are accepted end to end, with the closed
/// form ω² = k_total/m.
#[test]
fn twenty_thousand_terms_and_factors_are_not_too_deep() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // U = Σ 1/2·k·x² over 20 000 terms = 10 000·k·x²: K = 20 000 k.
    let potential = vec!["1/2*k*x^2"; 20_000].join(" + ");
    // T = 1/2·m·x'²·1·1·…·1 (20 000 factors of one): M = m.
    let kinetic = format!("1/2*m*x'^2*{}", vec!["1"; 20_000].join("*"));
    std::fs::write(
        d.join("long.toml"),
        format!(
            "coordinates = [\"x\"]\nkinetic = \"{kinetic}\"\n\
             potential = \"{potential}\"\n[parameters]\nk = 2\nm = 5\n"
        ),
    )
    .unwrap();
    let out = beatlab()
        .current_dir(d)
        .args(["modes", "long.toml", "--json"])
        .timeout(std::time::Duration::from_secs(120))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let w = v["modes"][0]["omega_rad_s"].as_f64().unwrap();
    let want = (20_000.0 * 2.0 / 5.0_f64).sqrt();
    assert!((w - want).abs() <= 1e-12 * want, "ω = {w}, want {want}");
}

#[test]
fn a_folder_named_like_a_preset_does_not_shadow_it() {
    // `paper/` in the working directory is not a model file: the preset is
    // meant (as for a name that does not exist at all).
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir(dir.path().join("paper")).unwrap();
    let out = beatlab()
        .current_dir(dir.path())
        .args(["modes", "paper", "--json", "--no-shapes"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    let f1 = v["modes"][0]["frequency_hz"].as_f64().unwrap();
    // The paper's f1 = ω1/2π, ω1² = 347.888951298 rad²/s² (Eqs. 10–11).
    let expected = 347.888_951_298_f64.sqrt() / std::f64::consts::TAU;
    assert!((f1 / expected - 1.0).abs() < 1e-11, "{f1}");
}
