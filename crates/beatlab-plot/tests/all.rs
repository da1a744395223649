//! Every integration test of the plotting layer, in one test binary: one
//! compile and one link instead of one per file (issue 27: each binary linked
//! the whole dependency tree again). Each file is a module loaded by path, so its
//! own `mod common;` still finds `tests/common/`; run one file's tests with
//! `cargo test --release -p beatlab-plot --test all <file>::`.
//!
//! `autotests = false` in Cargo.toml: a file in `tests/` is compiled only if
//! it is listed here, which `every_test_file_is_a_module_here` checks.

// Each file's `mod common;` loads its own copy of `tests/common/`, as when
// each file was its own binary.
#![allow(clippy::duplicate_mod)]

#[path = "maps.rs"]
mod maps;
#[path = "render.rs"]
mod render;

#[test]
fn every_test_file_is_a_module_here() {
    let listing = include_str!("all.rs");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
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
