//! Every integration test of the explorer, in one test binary (as the other
//! crates: one compile and one link). Each file is a module loaded by path.

#[path = "api_support.rs"]
mod api_support;

#[path = "api_analyses.rs"]
mod api_analyses;
#[path = "api_hostile.rs"]
mod api_hostile;
#[path = "api_process.rs"]
mod api_process;
#[path = "api_routes.rs"]
mod api_routes;
#[path = "api_update.rs"]
mod api_update;

/// The browser tests' harness (DevTools client, fixtures, the server under test).
#[path = "browser/mod.rs"]
mod browser;
#[path = "browser_explore.rs"]
mod browser_explore;
#[path = "browser_exports.rs"]
mod browser_exports;
#[path = "browser_harness.rs"]
mod browser_harness;
#[path = "browser_models.rs"]
mod browser_models;

#[path = "../../beatlab-tests/tests/common/listed.rs"]
mod listed;

#[test]
fn every_test_file_is_a_module_here() {
    listed::every_test_file_is_listed(env!("CARGO_MANIFEST_DIR"), include_str!("all.rs"));
}
