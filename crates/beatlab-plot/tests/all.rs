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

// The unit tests of the modules of src/ (issue 27), in tests/unit/.
#[path = "unit.rs"]
mod unit;

#[path = "../../beatlab-tests/tests/common/listed.rs"]
mod listed;

#[test]
fn every_test_file_is_a_module_here() {
    listed::every_test_file_is_listed(env!("CARGO_MANIFEST_DIR"), include_str!("all.rs"));
}

#[test]
fn every_unit_test_file_is_a_module() {
    listed::every_unit_file_is_listed(env!("CARGO_MANIFEST_DIR"), 10);
}
