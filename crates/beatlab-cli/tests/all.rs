//! Every integration test of the command-line tool, in one test binary: one
//! compile and one link instead of one per file (issue 27: each binary linked
//! the whole dependency tree again). Each file is a module loaded by path, so its
//! own `mod common;` still finds `tests/common/`; run one file's tests with
//! `cargo test --release -p beatlab-cli --test all <file>::`.
//!
//! `autotests = false` in Cargo.toml: a file in `tests/` is compiled only if
//! it is listed here, which `every_test_file_is_a_module_here` checks.

// Each file's `mod common;` loads its own copy of `tests/common/`, as when
// each file was its own binary.
#![allow(clippy::duplicate_mod)]

#[path = "energies.rs"]
mod energies;
#[path = "errors.rs"]
mod errors;
#[path = "frf.rs"]
mod frf;
#[path = "golden.rs"]
mod golden;
#[path = "graded.rs"]
mod graded;
#[path = "hostile_input.rs"]
mod hostile_input;
#[path = "hostile_output.rs"]
mod hostile_output;
#[path = "identify.rs"]
mod identify;
#[path = "large.rs"]
mod large;
#[path = "measurement.rs"]
mod measurement;
#[path = "modes.rs"]
mod modes;
#[path = "modes_outputs.rs"]
mod modes_outputs;
#[path = "paper.rs"]
mod paper;
#[path = "simulate.rs"]
mod simulate;
#[path = "study.rs"]
mod study;
#[path = "tune.rs"]
mod tune;
#[path = "tune_absorber.rs"]
mod tune_absorber;
#[path = "tune_responses.rs"]
mod tune_responses;
#[path = "tune_tolerance.rs"]
mod tune_tolerance;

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
    listed::every_unit_file_is_listed(env!("CARGO_MANIFEST_DIR"), 5);
}
