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
