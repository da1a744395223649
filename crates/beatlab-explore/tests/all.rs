//! Every integration test of the explorer, in one test binary (as the other
//! crates: one compile and one link). Each file is a module loaded by path.

/// The browser tests' harness (DevTools client, fixtures, the server under test).
#[path = "browser/mod.rs"]
mod browser;
#[path = "browser_harness.rs"]
mod browser_harness;

#[path = "../../beatlab/tests/common/listed.rs"]
mod listed;

#[test]
fn every_test_file_is_a_module_here() {
    listed::every_test_file_is_listed(env!("CARGO_MANIFEST_DIR"), include_str!("all.rs"));
}
