//! The guard of each crate's `tests/all.rs` (one integration-test binary
//! per crate, `autotests = false`): a file in `tests/` that `all.rs` does
//! not list as a module is never compiled, so each crate's `all.rs` runs
//! [`every_test_file_is_listed`] on itself.

/// Asserts that every `tests/*.rs` of the crate at `manifest_dir` other
/// than `all.rs` appears in `listing` (the text of `all.rs`) as
/// `#[path = "NAME.rs"]` followed by `mod NAME;`.
///
/// # Panics
/// On the first file not listed (naming the line to add), or when
/// `tests/` holds no test file.
pub fn every_test_file_is_listed(manifest_dir: &str, listing: &str) {
    let dir = std::path::Path::new(manifest_dir).join("tests");
    let mut files = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".rs") && name != "all.rs" {
            files += 1;
            let line = format!("#[path = \"{name}\"]\nmod {};", &name[..name.len() - 3]);
            assert!(
                listing.contains(&line),
                "tests/{name} is not compiled: add `{line}` to tests/all.rs"
            );
        }
    }
    assert!(files > 0, "no test files in {}", dir.display());
}

/// Asserts that every file of the crate's `tests/unit/` is compiled: named
/// by a `#[path = "unit/NAME.rs"]` in `tests/unit.rs` or by a
/// `#[path = "NAME.rs"]` in another file of `tests/unit/` (a test module's
/// own submodule), and that `tests/unit/` holds more than `min_files` files.
///
/// # Panics
/// On the first file not listed (naming the line to add), or when there
/// are `min_files` files or fewer.
// Unused by the crates without a tests/unit/ (beatlab-explore).
#[allow(dead_code)]
pub fn every_unit_file_is_listed(manifest_dir: &str, min_files: usize) {
    let tests = std::path::Path::new(manifest_dir).join("tests");
    let mut listing = std::fs::read_to_string(tests.join("unit.rs")).unwrap();
    let mut names = Vec::new();
    for entry in std::fs::read_dir(tests.join("unit")).unwrap() {
        let path = entry.unwrap().path();
        listing += &std::fs::read_to_string(&path).unwrap();
        names.push(path.file_name().unwrap().to_str().unwrap().to_string());
    }
    assert!(
        names.len() > min_files,
        "only {} files in tests/unit/",
        names.len()
    );
    for name in names {
        let here = format!("#[path = \"unit/{name}\"]");
        let nested = format!("#[path = \"{name}\"]");
        assert!(
            listing.contains(&here) || listing.contains(&nested),
            "tests/unit/{name} is not compiled: add `{here}` and its `mod` line to tests/unit.rs"
        );
    }
}
