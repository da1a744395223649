//! The CLI's own tests of its modules' internals, moved out of
//! `crates/beatlab-cli/src` (issue 27): as `#[cfg(test)]` modules of the
//! binary they made `cargo test` compile the whole CLI a second time, as its
//! unit-test harness; here they link the `beatlab_cli` library the first
//! build made. Each file is the test module of one CLI module (named by its
//! path, `output_atomic` for `output::atomic`) and reaches that module's
//! tested items through `beatlab_cli::__internals` (not a stable API).
//! `tests_stay_out_of_the_library` (crates/beatlab-tests/tests/unit.rs) fails on
//! any test left in `src/`.
#[path = "unit/cli.rs"]
mod cli;
#[path = "unit/commands_modes_extent.rs"]
mod commands_modes_extent;
#[path = "unit/export.rs"]
mod export;
#[path = "unit/export_csv_tests.rs"]
mod export_csv_tests;
#[path = "unit/figures.rs"]
mod figures;
#[path = "unit/output_atomic.rs"]
mod output_atomic;
#[path = "unit/output_commit_tests.rs"]
mod output_commit_tests;
#[path = "unit/output_stale.rs"]
mod output_stale;
