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
