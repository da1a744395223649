//! Matrix files: every fixture in `tests/fixtures/matrices` (written by
//! `tools/make_matrix_fixtures.py` with scipy and numpy) reads back as the
//! reference in `reference.json`, and every malformed one is refused with
//! its place (line or byte) and the reason.

use beatlab::error::MatrixFileError;
use beatlab::model::matrix_file::{parse_matrix_market, read_matrix, MatrixData};
use beatlab::Error;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/matrices")
}

fn reference() -> Value {
    let text = std::fs::read_to_string(dir().join("reference.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The 5 × 5 SPD matrix of the fixtures, row-major, by its formula.
fn spd() -> Vec<f64> {
    let mut a = vec![0.0; 25];
    for i in 0..5 {
        for j in 0..5 {
            a[i * 5 + j] = if i == j {
                2.0 + 1.0 / (2 * i + 1) as f64
            } else if i.abs_diff(j) <= 2 {
                -1.0 / (i + j + 1) as f64
            } else {
                0.0
            };
        }
    }
    a
}

/// The 5 × 5 integer matrix of the fixtures, row-major, by its formula.
fn int() -> Vec<f64> {
    let mut a = vec![0.0; 25];
    for i in 0..5 {
        for j in 0..5 {
            a[i * 5 + j] = match i.abs_diff(j) {
                0 => 10.0,
                1 => -((i + j + 1) as f64),
                _ => 0.0,
            };
        }
    }
    a
}

#[test]
fn the_formulas_are_the_reference() {
    let r = reference();
    for (name, formula) in [("spd", spd()), ("int", int())] {
        let rows = r["matrices"][name].as_array().unwrap();
        let json: Vec<f64> = rows
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
            .collect();
        assert_eq!(json.len(), formula.len());
        for (a, b) in json.iter().zip(&formula) {
            assert!((a - b).abs() <= 1e-15 * b.abs(), "{name}: {a} vs {b}");
        }
    }
}

#[test]
fn every_valid_fixture_reads_as_its_reference() {
    let r = reference();
    let files = r["files"].as_object().unwrap();
    assert!(files.len() >= 13);
    for (name, entry) in files {
        let path = dir().join(name);
        let m =
            read_matrix(&path).unwrap_or_else(|e| panic!("{name}: {}", Error::from(e).report()));
        let key = entry["matrix"].as_str().unwrap();
        let want: Vec<f64> = r["matrices"][key]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()))
            .collect();
        let n = (want.len() as f64).sqrt() as usize;
        assert_eq!(m.dim(), n, "{name}");
        assert_eq!(m.is_sparse(), entry["sparse"].as_bool().unwrap(), "{name}");
        assert_eq!(m.nnz() as u64, entry["nnz"].as_u64().unwrap(), "{name}");
        let got = m.to_dense().unwrap();
        for (k, (a, b)) in got.iter().zip(&want).enumerate() {
            assert!(
                (a - b).abs() <= 1e-15 * b.abs(),
                "{name}: entry ({}, {}) = {a}, reference {b}",
                k / n + 1,
                k % n + 1
            );
        }
        // Against the formula, bit for bit: scipy and numpy write every
        // binary64 exactly, and the readers round-trip it.
        let formula = match key {
            "spd" => Some(spd()),
            "int" => Some(int()),
            _ => None,
        };
        if let Some(f) = formula {
            assert!(
                got.iter().zip(&f).all(|(a, b)| a.to_bits() == b.to_bits()),
                "{name}"
            );
        }
    }
}

#[test]
fn every_form_of_one_matrix_reads_the_same() {
    let read = |name: &str| read_matrix(&dir().join(name)).unwrap();
    // Coordinate symmetric is expanded to exactly the general file's entries.
    let general = read("spd_coordinate_general.mtx");
    assert_eq!(read("spd_coordinate_symmetric.mtx"), general);
    assert!(general.is_symmetric());
    let MatrixData::Sparse {
        n, row_ptr, cols, ..
    } = &general
    else {
        panic!("coordinate files are sparse");
    };
    assert!(general.check_structure().is_ok());
    assert_eq!((*n, row_ptr.len(), row_ptr[*n]), (5, 6, cols.len()));
    assert!(
        (0..*n).all(|i| cols[row_ptr[i]..row_ptr[i + 1]]
            .windows(2)
            .all(|w| w[0] < w[1])),
        "the columns of each row increasing, each position once"
    );
    let dense = MatrixData::Dense {
        n: 5,
        values: spd(),
    };
    for name in [
        "spd_array_general.mtx",
        "spd_array_symmetric.mtx",
        "spd_c.npy",
        "spd_fortran.npy",
        "spd_v2.npy",
        "spd_v3.npy",
    ] {
        assert_eq!(read(name), dense, "{name}");
    }
}

#[test]
fn every_malformed_fixture_is_refused_with_its_place_and_reason() {
    let r = reference();
    let errors = r["errors"].as_object().unwrap();
    assert!(errors.len() >= 30);
    for (name, entry) in errors {
        let path = dir().join(name);
        let err = match read_matrix(&path) {
            Ok(m) => panic!("{name} was read: {m:?}"),
            Err(e) => e,
        };
        let message = err.to_string();
        let at = entry["at"].as_str().unwrap();
        let reason = entry["reason"].as_str().unwrap();
        let place = format!("{}, {at}: ", path.display());
        assert!(
            message.starts_with(&place),
            "{name}: `{message}` should start with `{place}`"
        );
        assert!(
            message.contains(reason),
            "{name}: `{message}` should say `{reason}`"
        );
        // Through the library's error, the message is the same, once.
        let report = Error::from(err).report();
        assert_eq!(report, message, "{name}");
    }
}

#[test]
fn every_fixture_is_in_the_reference() {
    let r = reference();
    for entry in std::fs::read_dir(dir()).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name != "reference.json" {
            assert!(
                r["files"].get(&name).is_some() || r["errors"].get(&name).is_some(),
                "{name} is not in reference.json"
            );
        }
    }
}

#[test]
fn extensions_choose_the_reader_case_insensitively() {
    let tmp = tempfile::tempdir().unwrap();
    let want = read_matrix(&dir().join("spd_coordinate_symmetric.mtx")).unwrap();
    for name in ["k.mm", "k.MTX", "k.Mm"] {
        let path = tmp.path().join(name);
        std::fs::copy(dir().join("spd_coordinate_symmetric.mtx"), &path).unwrap();
        assert_eq!(read_matrix(&path).unwrap(), want, "{name}");
    }
    let path = tmp.path().join("k.NPY");
    std::fs::copy(dir().join("spd_c.npy"), &path).unwrap();
    assert_eq!(read_matrix(&path).unwrap().to_dense().unwrap(), spd());
    // The extension decides, not the content.
    let path = tmp.path().join("k.npy");
    std::fs::copy(dir().join("spd_coordinate_symmetric.mtx"), &path).unwrap();
    let e = read_matrix(&path).unwrap_err();
    assert!(
        matches!(e, MatrixFileError::NpyHeader { offset: 0, .. }),
        "{e}"
    );
}

#[test]
fn unknown_extensions_and_missing_files() {
    let e = read_matrix(&dir().join("spd.csv")).unwrap_err();
    assert!(matches!(e, MatrixFileError::Extension { .. }), "{e}");
    let message = e.to_string();
    assert!(
        message.contains("`.csv`") && message.contains(".mtx, .mm") && message.contains(".npy"),
        "{message}"
    );
    let e = read_matrix(&dir().join("absent.MTX")).unwrap_err();
    assert!(matches!(e, MatrixFileError::Io { .. }), "{e}");
    let report = Error::from(e).report();
    assert!(report.contains("absent.MTX: "), "{report}");
}

/// Parse time of a large Matrix Market file, e.g. a 10⁶ tridiagonal one:
/// `BEATLAB_TIMING_MTX=/tmp/tridiag.mtx cargo test --release -p beatlab
/// --test all matrix_files:: -- --ignored --nocapture`.
#[test]
#[ignore = "needs BEATLAB_TIMING_MTX, the path of a large .mtx file"]
fn parse_time_of_a_large_file() {
    let Some(path) = std::env::var_os("BEATLAB_TIMING_MTX") else {
        panic!("set BEATLAB_TIMING_MTX to the path of a large .mtx file");
    };
    let path = PathBuf::from(path);
    for _ in 0..3 {
        let start = std::time::Instant::now();
        let bytes = std::fs::read(&path).unwrap();
        let read = start.elapsed().as_secs_f64();
        let m = parse_matrix_market(&bytes, &path.display().to_string()).unwrap();
        println!(
            "{}: n = {}, nnz = {}: read {:.3} s, parsed {:.3} s",
            path.display(),
            m.dim(),
            m.nnz(),
            read,
            start.elapsed().as_secs_f64() - read
        );
    }
}

// ---------------------------------------------------------------------------
// Issue 24: files that are not regular files, and the .npy magic first.
// ---------------------------------------------------------------------------

/// `read_matrix(path)` on another thread, failing the test (not hanging
/// it) if it takes more than 20 s.
fn read_in_time(path: &Path) -> Result<MatrixData, MatrixFileError> {
    let (tx, rx) = std::sync::mpsc::channel();
    let p = path.to_path_buf();
    std::thread::spawn(move || {
        let _ = tx.send(read_matrix(&p));
    });
    rx.recv_timeout(std::time::Duration::from_secs(20))
        .unwrap_or_else(|_| panic!("reading {} did not return within 20 s", path.display()))
}

/// A FIFO with no writer (which blocked in open() for ever) and /dev/zero
/// named `.mtx` or `.npy` (read without end: 2.1 GB, then out of memory)
/// are refused before they are opened, naming what they are.
#[test]
fn fifos_and_devices_are_refused_unread() {
    let d = tempfile::tempdir().unwrap();
    let fifo = d.path().join("K.mtx");
    assert!(std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap()
        .success());
    let mut cases = vec![(fifo.clone(), "a FIFO")];
    for name in ["Z.mtx", "Z.npy"] {
        let link = d.path().join(name);
        std::os::unix::fs::symlink("/dev/zero", &link).unwrap();
        cases.push((link, "a character device"));
    }
    for (path, kind) in cases {
        let e = read_in_time(&path).unwrap_err();
        assert!(matches!(e, MatrixFileError::Io { .. }), "{e:?}");
        let r = Error::from(e).report();
        assert_eq!(
            r,
            format!(
                "{}: not a regular file ({kind}); only regular files are read",
                path.display()
            )
        );
    }
}

/// A sparse file of 1 TiB named `.npy` that is not one (all zeros) is
/// refused by its first six bytes at once (the reader used to read all of
/// it first: here an allocation of 1 TiB, which aborts).
#[test]
fn the_npy_magic_is_checked_first() {
    let d = tempfile::tempdir().unwrap();
    let path = d.path().join("big.npy");
    std::fs::File::create(&path)
        .unwrap()
        .set_len(1 << 40)
        .unwrap();
    let e = read_in_time(&path).unwrap_err();
    assert!(
        matches!(e, MatrixFileError::NpyHeader { offset: 0, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("not a .npy file"), "{e}");
}
