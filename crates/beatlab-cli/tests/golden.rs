//! Golden outputs: the bytes of every figure, data file and printed document
//! of `beatlab paper` and of `modes`, `frf`, `simulate`, `sweep`, `map` and
//! `plot` on the presets and the shipped models, pinned by a hash in
//! `tests/golden/manifest.txt`.
//!
//! A refactor must change no output: any difference fails this test, names
//! the case and the file, and leaves the new bytes in
//! `target/golden-actual/<case>/` to diff against a run of the old binary.
//! Exit status, stdout and stderr are pinned too (with the repository and
//! temporary paths replaced by `$REPO` and `$DIR`), so a changed message or
//! a changed refusal is also caught.
//!
//! When an output is meant to change, rerun with `BEATLAB_BLESS=1`, which
//! rewrites the manifest; the diff of the manifest is then part of the
//! commit and says which outputs changed.
//!
//! Every case runs with `RAYON_NUM_THREADS=2`: the blocked decompositions
//! of faer split their work by the thread count, so a result's last bits
//! depend on it (identify's ERA on the 401-sample fixture differs in the
//! 16th digit between 1 and 2 threads; 2, 3 and 4 agree). Pinning it makes
//! the manifest hold on a runner of any size; the numbers' accuracy is not
//! at stake (tests/identify.rs and the library's tests bound it).
//!
//! The hash is 64-bit FNV-1a, written here (ten lines) rather than taken from
//! a crate: this is change detection, not security, and a dependency for it
//! would lengthen every build.

mod common;

use common::{beatlab, model};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// 64-bit FNV-1a.
fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

/// Replaces the machine-dependent paths in a text output.
fn normalise(bytes: &[u8], dir: &Path) -> Vec<u8> {
    match std::str::from_utf8(bytes) {
        Ok(text) => text
            .replace(&dir.display().to_string(), "$DIR")
            .replace(&repo().display().to_string(), "$REPO")
            .into_bytes(),
        Err(_) => bytes.to_vec(),
    }
}

/// Every regular file under `root`, by relative path.
fn files(root: &Path, rel: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(root.join(rel)) else {
        return;
    };
    for e in entries {
        let e = e.unwrap();
        let p = rel.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            files(root, &p, out);
        } else {
            out.push(p);
        }
    }
}

/// Runs one case in a fresh folder and returns file → bytes (`status`,
/// `stdout`, `stderr` and every file written under the folder).
fn run(args: &[String]) -> BTreeMap<String, Vec<u8>> {
    let dir = tempfile::tempdir().unwrap();
    let dir_path = dir.path().canonicalize().unwrap();
    let out = beatlab()
        .current_dir(&dir_path)
        .env("RAYON_NUM_THREADS", "2")
        .args(args)
        .output()
        .unwrap();
    let mut got = BTreeMap::new();
    got.insert(
        "status".to_string(),
        format!("{:?}", out.status.code()).into_bytes(),
    );
    got.insert("stdout".to_string(), normalise(&out.stdout, &dir_path));
    got.insert("stderr".to_string(), normalise(&out.stderr, &dir_path));
    let mut written = Vec::new();
    files(&dir_path, Path::new(""), &mut written);
    for rel in written {
        let bytes = std::fs::read(dir_path.join(&rel)).unwrap();
        let key = rel.to_string_lossy().replace('\\', "/");
        got.insert(key, normalise(&bytes, &dir_path));
    }
    got
}

/// The models every analysis runs on: the presets by name, then the shipped
/// files (their two-parameter choices for sweeps and maps).
fn models() -> Vec<(String, String, [&'static str; 2])> {
    let presets = [
        ("paper", ["c3=1000:20000", "c1=1000:4000"]),
        ("chain", ["k=50:200", "m=0.5:2"]),
        ("pendulums", ["k=5:20", "a=0.25:1"]),
        ("free-pair", ["k=600:2400", "m2=1.5:6"]),
    ];
    let files = [
        ("double-pendulum", ["L2=0.5:2", "m2=0.5:2"]),
        ("paper-damped", ["c3=1000:20000", "c1=1000:4000"]),
        ("paper-energies", ["c3=1000:20000", "c1=1000:4000"]),
        ("pendulum-cart", ["k=100:400", "L=0.4:1.6"]),
        ("quarter-car", ["ks=8000:32000", "kt=80000:320000"]),
        ("three-mass", ["k2=250:1000", "m2=1:4"]),
    ];
    let mut all: Vec<_> = presets
        .iter()
        .map(|(n, p)| (n.to_string(), n.to_string(), *p))
        .collect();
    all.extend(files.iter().map(|(n, p)| (n.to_string(), model(n), *p)));
    all
}

/// A fixed–fixed chain of n unit masses on springs of 1000 N/m (Matrix
/// Market files) grounded by springs `kg` = 10 N/m, written once to
/// `target/golden-models/`; returns the model's path.
fn sparse_chain(n: usize) -> String {
    let dir = repo().join(format!("target/golden-models/chain-{n}"));
    std::fs::create_dir_all(&dir).unwrap();
    let mut mm = format!("%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {n}\n");
    let mut kk = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    for i in 1..=n {
        writeln!(mm, "{i} {i} 1").unwrap();
        writeln!(kk, "{i} {i} 2000").unwrap();
        if i < n {
            writeln!(kk, "{} {i} -1000", i + 1).unwrap();
        }
    }
    let mut toml = format!(
        "coordinates = {{ count = {n} }}\nmass_matrix = {{ file = \"M.mtx\" }}\n\
         stiffness_matrix = {{ file = \"K.mtx\" }}\n[parameters]\nkg = \"10 N/m\"\n"
    );
    for i in 1..=n {
        write!(
            toml,
            "\n[[spring]]\nvalue = \"kg\"\nstretch = {{ q{i} = 1 }}\n"
        )
        .unwrap();
    }
    std::fs::write(dir.join("M.mtx"), mm).unwrap();
    std::fs::write(dir.join("K.mtx"), kk).unwrap();
    let model = dir.join("chain.toml");
    std::fs::write(&model, toml).unwrap();
    model.display().to_string()
}

/// (case name, arguments).
fn cases() -> Vec<(String, Vec<String>)> {
    let s = |v: &[&str]| v.iter().map(|a| a.to_string()).collect::<Vec<_>>();
    let mut cases = vec![("paper".to_string(), s(&["paper", "--out", "p"]))];
    for (name, path, [p1, p2]) in models() {
        let m = path.as_str();
        let first = if name == "pendulums" || name == "double-pendulum" {
            "th1"
        } else if name == "quarter-car" {
            "body"
        } else if name == "pendulum-cart" {
            "x"
        } else {
            "x1"
        };
        let frf_input = if name == "quarter-car" { "road" } else { first };
        let sweep = format!("{p1}:21");
        cases.extend([
            (format!("{name}/modes"), s(&["modes", m])),
            (format!("{name}/modes-json"), s(&["modes", m, "--json"])),
            (
                format!("{name}/modes-equations"),
                s(&["modes", m, "--equations"]),
            ),
            (
                format!("{name}/modes-sparse"),
                s(&["modes", m, "--sparse", "--count", "2", "--json"]),
            ),
            (
                format!("{name}/frf"),
                s(&[
                    "frf",
                    m,
                    "--input",
                    frf_input,
                    "--output",
                    first,
                    "--freq",
                    "0.1:40:300",
                    "--json",
                    "--out",
                    "d",
                ]),
            ),
            (
                format!("{name}/simulate"),
                s(&["simulate", m, "--duration", "2", "--json", "--out", "d"]),
            ),
            (
                format!("{name}/simulate-mode2"),
                s(&[
                    "simulate",
                    m,
                    "--mode",
                    "2",
                    "--duration",
                    "1",
                    "--method",
                    "rk45",
                    "--json",
                    "--out",
                    "d",
                ]),
            ),
            (
                format!("{name}/sweep"),
                s(&["sweep", m, "--param", &sweep, "--json", "--out", "s.csv"]),
            ),
            (
                format!("{name}/map"),
                s(&[
                    "map",
                    m,
                    "--x",
                    &format!("{p1}:12"),
                    "--y",
                    &format!("{p2}:9"),
                    "--json",
                    "--quiet",
                    "--out",
                    "d",
                ]),
            ),
        ]);
    }
    for panel in ["displacement", "mode-shapes", "parameter-sweeps"] {
        cases.push((
            format!("three-mass/plot-{panel}"),
            s(&[
                "plot",
                panel,
                &model("three-mass"),
                "--x0",
                "0.01,0,0",
                "--out",
                "f.svg",
            ]),
        ));
    }
    cases.push((
        "three-mass/plot-beat-period-map".to_string(),
        s(&[
            "plot",
            "beat-period-map",
            &model("three-mass"),
            "--x",
            "k2=250:1000:20",
            "--y",
            "m2=1:4:15",
            "--out",
            "f.png",
        ]),
    ));
    let extra: [(&str, Vec<String>); 4] = [
        (
            "three-mass/simulate-x0",
            s(&[
                "simulate",
                &model("three-mass"),
                "--x0",
                "0.01,0,-0.005",
                "--method",
                "newmark",
                "--duration",
                "1",
                "--json",
                "--out",
                "d",
            ]),
        ),
        (
            "paper-damped/simulate-forced",
            s(&[
                "simulate",
                &model("paper-damped"),
                "--force",
                "x1=5*sin(20*t)",
                "--duration",
                "1",
                "--json",
                "--out",
                "d",
            ]),
        ),
        (
            "quarter-car/simulate-base",
            s(&[
                "simulate",
                &model("quarter-car"),
                "--x0",
                "0,0",
                "--base",
                "road=0.01*sin(2*pi*1.5*t)",
                "--duration",
                "2",
                "--json",
                "--out",
                "d",
            ]),
        ),
        (
            "pendulums/simulate-nonlinear",
            s(&[
                "simulate",
                &model("pendulums-energies"),
                "--x0",
                "0.5,0",
                "--nonlinear",
                "--method",
                "rk45",
                "--duration",
                "2",
                "--json",
                "--out",
                "d",
            ]),
        ),
    ];
    cases.extend(extra.into_iter().map(|(n, a)| (n.to_string(), a)));
    // `modes --sensitivity` (issue 28): text, JSON with the CSV, a damped
    // model and a solved equilibrium.
    cases.extend([
        (
            "paper/modes-sensitivity".to_string(),
            s(&[
                "modes",
                "paper",
                "--sensitivity",
                "c1,c3,m1,R",
                "--no-shapes",
            ]),
        ),
        (
            "paper/modes-sensitivity-json".to_string(),
            s(&[
                "modes",
                "paper",
                "--sensitivity",
                "all",
                "--json",
                "--sensitivity-csv",
                "s.csv",
            ]),
        ),
        (
            "paper-damped/modes-sensitivity".to_string(),
            s(&[
                "modes",
                &model("paper-damped"),
                "--sensitivity",
                "c3,m2",
                "--no-shapes",
            ]),
        ),
        (
            "pendulum-pushed/modes-sensitivity".to_string(),
            s(&[
                "modes",
                &model("pendulum-pushed"),
                "--sensitivity",
                "F,L",
                "--no-shapes",
            ]),
        ),
    ]);
    let big = sparse_chain(6000);
    let mid = sparse_chain(600);
    cases.extend([
        (
            "sparse-6000/modes".to_string(),
            s(&[
                "modes",
                &big,
                "--count",
                "4",
                "--json",
                "--shapes-out",
                "S.npy",
            ]),
        ),
        (
            "sparse-6000/modes-text".to_string(),
            s(&["modes", &big, "--count", "3", "--no-shapes"]),
        ),
        (
            "sparse-6000/modes-above".to_string(),
            s(&["modes", &big, "--count", "3", "--above", "5", "--json"]),
        ),
        (
            "sparse-6000/sweep".to_string(),
            s(&[
                "sweep",
                &big,
                "--param",
                "kg=0:500:3",
                "--count",
                "3",
                "--json",
                "--out",
                "s.csv",
            ]),
        ),
        (
            "sparse-600/modes-sparse".to_string(),
            s(&["modes", &mid, "--sparse", "--count", "3", "--json"]),
        ),
        (
            "sparse-600/modes-dense".to_string(),
            s(&["modes", &mid, "--json", "--no-shapes"]),
        ),
    ]);
    cases.push((
        "quarter-car/plot-frf".to_string(),
        s(&[
            "plot",
            "frf",
            &model("quarter-car"),
            "--input",
            "road",
            "--output",
            "body",
            "--freq",
            "0.5:30:200",
            "--log",
            "--out",
            "f.png",
        ]),
    ));
    // beatlab tune, the targets mode (issue 28): a square case with
    // --write-model, a curve with every file of --out, an unmet target.
    cases.extend([
        (
            "paper/tune-beat-period".to_string(),
            s(&[
                "tune",
                "paper",
                "--vary",
                "c3=100:20000",
                "--target",
                "beat-period=0.4s",
                "--write-model",
                "tuned.toml",
            ]),
        ),
        (
            "paper/tune-curve-json".to_string(),
            s(&[
                "tune",
                "paper",
                "--vary",
                "c1=500:8000",
                "--vary",
                "c3=500:8000",
                "--target",
                "beat-period=0.4s",
                "--json",
                "--out",
                "d",
            ]),
        ),
        (
            "paper/tune-unmet".to_string(),
            s(&[
                "tune",
                "paper",
                "--vary",
                "c3=100:200",
                "--target",
                "frequency1=10Hz",
            ]),
        ),
    ]);
    // tune --tolerance (issue 28): text, JSON with every file, a fragile
    // design (status 1), a coalescence in the box.
    let tol = |extra: &[&str]| {
        let mut a = s(&[
            "tune",
            "paper",
            "--tolerance",
            "c1=5%",
            "--tolerance",
            "c3=±1 N/cm",
        ]);
        a.extend(s(extra));
        a
    };
    cases.extend([
        (
            "tune-tolerance/text".to_string(),
            tol(&["--samples", "2000", "--seed", "3"]),
        ),
        (
            "tune-tolerance/json-out".to_string(),
            tol(&[
                "--distribution",
                "uniform",
                "--samples",
                "500",
                "--json",
                "--out",
                "t",
                "--samples-out",
                "csv",
            ]),
        ),
        (
            "tune-tolerance/fragile".to_string(),
            tol(&[
                "--samples",
                "2000",
                "--limit",
                "T_b=1%",
                "--limit",
                "f1=10%",
            ]),
        ),
        (
            "tune-tolerance/coalescence".to_string(),
            s(&[
                "tune",
                "paper",
                "--set",
                "c1=520",
                "--set",
                "c2=770",
                "--tolerance",
                "c1=10%",
                "--tolerance",
                "c2=10%",
                "--distribution",
                "uniform",
                "--samples",
                "1000",
            ]),
        ),
    ]);
    cases.extend(absorber_cases());
    cases.extend(identify_cases());
    cases.extend(measurement_cases());
    cases
}

/// `beatlab identify` (issue 30) on the checked-in free-decay record of
/// the damped paper model (tests/fixtures/identify/free-decay.csv, see
/// tests/identify.rs): the text with every file of `--out`, the JSON over a
/// band and fewer orders, the comparison and update with `--write-model`,
/// and a refused method (status 2, nothing written); LSCF on the FRF
/// fixture (text with `--out`, JSON).
fn identify_cases() -> Vec<(String, Vec<String>)> {
    let rec = format!(
        "{}/tests/fixtures/identify/free-decay.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let frf = format!(
        "{}/tests/fixtures/identify/frf.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    let s = |v: &[&str]| v.iter().map(|a| a.to_string()).collect::<Vec<_>>();
    vec![
        (
            "identify/era-out".into(),
            s(&["identify", &rec, "--out", "d"]),
        ),
        (
            "identify/era-json-band".into(),
            s(&[
                "identify", &rec, "--orders", "2:30:2", "--band", "1:20", "--json",
            ]),
        ),
        (
            "identify/model-update".into(),
            s(&[
                "identify",
                &rec,
                "--model",
                &model("paper-damped"),
                "--vary",
                "c3=1000:10000",
                "--write-model",
                "updated.toml",
                "--out",
                "d",
            ]),
        ),
        (
            "identify/refused-method".into(),
            s(&["identify", &rec, "--method", "lscf", "--out", "d"]),
        ),
        // LSCF (f30-freq2) on tests/fixtures/identify/frf.csv: the
        // receptances x1→x1, x1→x2 of models/paper-damped.toml on 120 lines
        // over 0.5–10 Hz with noise (rms ~0.3 %, its size growing with |H|:
        // not the equal-per-line noise the variance assumes, the frequency
        // errors against the exact modes are ~3.7 σ), seven significant digits
        // (checked in with the cases above, d04d7c6): the text with every
        // file of `--out` (frf-fit figure included), and the JSON.
        (
            "identify/lscf-out".into(),
            s(&["identify", &frf, "--method", "lscf", "--out", "d"]),
        ),
        (
            "identify/lscf-json".into(),
            s(&["identify", &frf, "--method", "lscf", "--json"]),
        ),
    ]
}

/// `tune --absorber` on the absorber fixtures (issue 28): H∞ and H2 text,
/// JSON, the files of `--out`, a refusal.
fn absorber_cases() -> Vec<(String, Vec<String>)> {
    let fixture = |n: &str| format!("{}/tests/fixtures/{n}.toml", env!("CARGO_MANIFEST_DIR"));
    let (sdof, chain) = (fixture("absorber"), fixture("absorber-3dof"));
    let tune = |m: &str, rest: &[&str]| {
        let mut a = vec![
            "tune".to_string(),
            m.to_string(),
            "--absorber".into(),
            "xa".into(),
        ];
        a.extend(rest.iter().map(|s| s.to_string()));
        a
    };
    vec![
        (
            "absorber/tune-hinf".into(),
            tune(&sdof, &["--input", "x1", "--output", "x1"]),
        ),
        (
            "absorber/tune-hinf-json".into(),
            tune(&sdof, &["--input", "x1", "--output", "x1", "--json"]),
        ),
        (
            "absorber/tune-h2-base".into(),
            tune(
                &sdof,
                &["--input", "ground", "--output", "x1", "--criterion", "h2"],
            ),
        ),
        (
            "absorber/tune-refused".into(),
            tune(&sdof, &["--input", "x1", "--output", "y1", "--out", "o"]),
        ),
        (
            "absorber-3dof/tune-hinf-out".into(),
            tune(&chain, &["--input", "x3", "--output", "x3", "--out", "t"]),
        ),
        // tune --target frf-peak (issue 28): met (JSON), and a bound below
        // the H∞ optimum (the closest point, status 1).
        (
            "absorber/tune-frf-peak-json".into(),
            frf_peak(&sdof, "frf-peak[x1]<=1.7e-4 m/N", &["--json"]),
        ),
        (
            "absorber/tune-frf-peak-unmet".into(),
            frf_peak(&sdof, "frf-peak[x1]<=1.5e-4 m/N", &[]),
        ),
        // tune --target transfer (issue 28), with --write-model.
        (
            "paper/tune-transfer".into(),
            [
                "tune",
                "paper",
                "--vary",
                "c3=100:20000",
                "--target",
                "transfer[x1->x2]=0.5",
                "--write-model",
                "tuned.toml",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        ),
    ]
}

/// `tune MODEL --vary ka --vary ca --target TARGET` on the absorber fixture.
fn frf_peak(model: &str, target: &str, rest: &[&str]) -> Vec<String> {
    let mut a: Vec<String> = [
        "tune",
        model,
        "--vary",
        "ka=500:8000",
        "--vary",
        "ca=0.5:100",
        "--target",
        target,
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    a.extend(rest.iter().map(|s| s.to_string()));
    a
}

#[test]
fn every_output_is_byte_identical_to_the_pinned_one() {
    let manifest_path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/manifest.txt");
    let actual_root = repo().join("target/golden-actual");
    let mut manifest = String::new();
    for (case, args) in cases() {
        writeln!(
            manifest,
            "# {case}: beatlab {}",
            args.join(" ")
                .replace(&repo().display().to_string(), "$REPO")
        )
        .unwrap();
        for (file, bytes) in run(&args) {
            writeln!(
                manifest,
                "{:016x} {:>9} {case}/{file}",
                fnv1a(&bytes),
                bytes.len()
            )
            .unwrap();
            let dest = actual_root.join(&case).join(&file);
            std::fs::create_dir_all(dest.parent().unwrap()).unwrap();
            std::fs::write(dest, &bytes).unwrap();
        }
    }
    if std::env::var_os("BEATLAB_BLESS").is_some() {
        std::fs::create_dir_all(manifest_path.parent().unwrap()).unwrap();
        std::fs::write(&manifest_path, &manifest).unwrap();
        return;
    }
    let pinned = std::fs::read_to_string(&manifest_path)
        .expect("tests/golden/manifest.txt (create it with BEATLAB_BLESS=1)");
    let diff: Vec<String> = {
        let want: Vec<&str> = pinned.lines().collect();
        let got: Vec<&str> = manifest.lines().collect();
        let only = |a: &[&str], b: &[&str], tag: &str| -> Vec<String> {
            a.iter()
                .filter(|l| !b.contains(l))
                .map(|l| format!("{tag} {l}"))
                .collect()
        };
        let mut d = only(&want, &got, "pinned:");
        d.extend(only(&got, &want, "now:   "));
        d
    };
    assert!(
        diff.is_empty(),
        "{} output lines differ from tests/golden/manifest.txt (new bytes in {}):\n{}",
        diff.len(),
        actual_root.display(),
        diff.join("\n")
    );
}

/// `simulate --sensors/--sensor-kind/--noise-snr-db/--seed` (issue 30): the
/// measurement-like record (CSV, npy, JSON) with seeded noise, without
/// noise, with the defaults, and a refused sensor.
fn measurement_cases() -> Vec<(String, Vec<String>)> {
    let s = |args: &[&str]| args.iter().map(|a| a.to_string()).collect::<Vec<_>>();
    let three = model("three-mass");
    vec![
        (
            "paper/simulate-sensors-noise".into(),
            s(&[
                "simulate",
                "paper",
                "--duration",
                "2",
                "--sensors",
                "x1,x2",
                "--sensor-kind",
                "acceleration",
                "--noise-snr-db",
                "40",
                "--seed",
                "1",
                "--out",
                "d",
            ]),
        ),
        (
            "three-mass/simulate-sensors-velocity".into(),
            s(&[
                "simulate",
                &three,
                "--duration",
                "1",
                "--sensors",
                "x3,x1",
                "--sensor-kind",
                "velocity",
                "--json",
                "--out",
                "d",
            ]),
        ),
        (
            "paper/simulate-noise-defaults".into(),
            s(&[
                "simulate",
                "paper",
                "--duration",
                "1",
                "--noise-snr-db",
                "20",
                "--out",
                "d",
            ]),
        ),
        (
            "paper/simulate-sensors-unknown".into(),
            s(&["simulate", "paper", "--sensors", "x1,x9", "--out", "d"]),
        ),
    ]
}
