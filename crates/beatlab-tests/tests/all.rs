//! Every integration test of the library, in one test binary: one compile
//! and one link instead of one per file (issue 27: each binary linked the
//! whole dependency tree again). Each file is a module loaded by path, so its
//! own `mod common;` still finds `tests/common/`; run one file's tests with
//! `cargo test --release -p beatlab-tests --test all <file>::`.
//!
//! `autotests = false` in Cargo.toml: a file in `tests/` is compiled only if
//! it is listed here, which `every_test_file_is_a_module_here` checks.

// Each file's `mod common;` loads its own copy of `tests/common/`, as when
// each file was its own binary.
#![allow(clippy::duplicate_mod)]

#[path = "choice.rs"]
mod choice;
#[path = "closed_form.rs"]
mod closed_form;
#[path = "damped_backward_error.rs"]
mod damped_backward_error;
#[path = "damped_simulation.rs"]
mod damped_simulation;
#[path = "damped_studies.rs"]
mod damped_studies;
#[path = "damping.rs"]
mod damping;
#[path = "design_absorber.rs"]
mod design_absorber;
#[path = "design_multistart.rs"]
mod design_multistart;
#[path = "design_responses.rs"]
mod design_responses;
#[path = "design_secant.rs"]
mod design_secant;
#[path = "design_sensitivity.rs"]
mod design_sensitivity;
#[path = "design_targets.rs"]
mod design_targets;
#[path = "design_tolerance.rs"]
mod design_tolerance;
#[path = "design_tolerance_fast.rs"]
mod design_tolerance_fast;
#[path = "design_tune_fast.rs"]
mod design_tune_fast;
#[path = "energies.rs"]
mod energies;
#[path = "fe_matrices.rs"]
mod fe_matrices;
#[path = "forced.rs"]
mod forced;
#[path = "frf.rs"]
mod frf;
#[path = "fuzz_energies.rs"]
mod fuzz_energies;
#[path = "fuzz_parsers.rs"]
mod fuzz_parsers;
#[path = "graded.rs"]
mod graded;
#[path = "identify_freq.rs"]
mod identify_freq;
#[path = "identify_freq_variance.rs"]
mod identify_freq_variance;
#[path = "identify_records.rs"]
mod identify_records;
#[path = "identify_sensors.rs"]
mod identify_sensors;
#[path = "identify_stabilise.rs"]
mod identify_stabilise;
#[path = "identify_time.rs"]
mod identify_time;
#[path = "identify_update.rs"]
mod identify_update;
#[path = "identify_variance.rs"]
mod identify_variance;
#[path = "identities.rs"]
mod identities;
#[path = "large_models.rs"]
mod large_models;
#[path = "matrix_files.rs"]
mod matrix_files;
#[path = "modal_form.rs"]
mod modal_form;
#[path = "model_files.rs"]
mod model_files;
#[path = "paper.rs"]
mod paper;
#[path = "parser_regressions.rs"]
mod parser_regressions;
#[path = "simulate.rs"]
mod simulate;
#[path = "sparse_lanczos.rs"]
mod sparse_lanczos;
#[path = "study.rs"]
mod study;

#[path = "unit.rs"]
mod unit;

#[path = "common/listed.rs"]
mod listed;

#[test]
fn every_test_file_is_a_module_here() {
    listed::every_test_file_is_listed(env!("CARGO_MANIFEST_DIR"), include_str!("all.rs"));
}
