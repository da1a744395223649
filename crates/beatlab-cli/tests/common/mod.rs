//! Helpers shared by the CLI tests.
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;

/// The `beatlab` binary under test.
pub fn beatlab() -> Command {
    Command::cargo_bin("beatlab").unwrap()
}

/// Runs `beatlab <args>`, asserts success and parses stdout as one JSON value.
#[track_caller]
pub fn json(args: &[&str]) -> Value {
    let out = beatlab().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is exactly one JSON object")
}

/// Runs `beatlab <args>` and checks exit status 2, empty stdout and that
/// stderr contains every one of `needles`.
#[track_caller]
pub fn fails(args: &[&str], needles: &[&str]) {
    let out = beatlab().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr lacks {n:?}:\n{err}");
    }
}

/// The path of a shipped model file, `models/<name>.toml`.
pub fn model(name: &str) -> String {
    format!("{}/../../models/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

/// Reads a version 1.0 `.npy` file of little-endian float64 by the format's
/// specification (numpy's NEP 1): the magic `\x93NUMPY`, version 1.0, a
/// little-endian u16 header length, an ASCII dict literal padded with spaces
/// and ended by `\n` so that the data start at a multiple of 64, with exactly
/// the keys `descr` = `'<f8'`, `fortran_order` = `False` and `shape`; then
/// the data, C order, exactly prod(shape) values. Panics on any deviation.
pub fn read_npy_f8(bytes: &[u8]) -> (Vec<usize>, Vec<f64>) {
    assert_eq!(&bytes[..6], b"\x93NUMPY", "magic");
    assert_eq!((bytes[6], bytes[7]), (1, 0), "version");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let start = 10 + len;
    assert_eq!(start % 64, 0, "data offset {start} is not a multiple of 64");
    let header = std::str::from_utf8(&bytes[10..start]).expect("ASCII header");
    assert!(header.ends_with('\n'), "header ends with a newline");
    let dict = header.trim_end_matches('\n').trim_end_matches(' ');
    let body = dict
        .strip_prefix('{')
        .and_then(|d| d.strip_suffix('}'))
        .unwrap_or_else(|| panic!("not a dict: {dict:?}"));
    // Entries `'key': value`, split at the commas outside parentheses.
    let (mut entries, mut depth, mut from) = (Vec::new(), 0, 0);
    for (k, ch) in body.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                entries.push(&body[from..k]);
                from = k + 1;
            }
            _ => {}
        }
    }
    entries.push(&body[from..]);
    let mut fields = std::collections::BTreeMap::new();
    for e in entries.iter().map(|e| e.trim()).filter(|e| !e.is_empty()) {
        let (key, value) = e.split_once(':').unwrap_or_else(|| panic!("entry {e:?}"));
        let key = key
            .trim()
            .strip_prefix('\'')
            .and_then(|k| k.strip_suffix('\''));
        let key = key.unwrap_or_else(|| panic!("unquoted key in {e:?}"));
        assert!(
            fields.insert(key, value.trim()).is_none(),
            "key {key} twice"
        );
    }
    let keys: Vec<&str> = fields.keys().copied().collect();
    assert_eq!(keys, ["descr", "fortran_order", "shape"], "{dict:?}");
    assert_eq!(fields["descr"], "'<f8'");
    assert_eq!(fields["fortran_order"], "False");
    let shape: Vec<usize> = fields["shape"]
        .strip_prefix('(')
        .and_then(|s| s.strip_suffix(')'))
        .unwrap_or_else(|| panic!("shape {:?}", fields["shape"]))
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect();
    let data = &bytes[start..];
    let count: usize = shape.iter().product();
    assert_eq!(data.len(), 8 * count, "data length for shape {shape:?}");
    let values = data
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
        .collect();
    (shape, values)
}

/// Writes the Matrix Market texts `mm` and `kk` as `dir/M.mtx` and
/// `dir/K.mtx` and a model `dir/chain.toml` of `n` coordinates that reads
/// them; returns the model's path.
pub fn matrix_model(dir: &std::path::Path, n: usize, mm: &str, kk: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("M.mtx"), mm).unwrap();
    std::fs::write(dir.join("K.mtx"), kk).unwrap();
    let model = dir.join("chain.toml");
    std::fs::write(
        &model,
        format!(
            "coordinates = {{ count = {n} }}\nmass_matrix = {{ file = \"M.mtx\" }}\n\
             stiffness_matrix = {{ file = \"K.mtx\" }}\n"
        ),
    )
    .unwrap();
    model
}
