//! Empty: the explorer's tests (over HTTP and in a real browser) are this
//! package's one test binary, `tests/all.rs` (see Cargo.toml for why they
//! live in a package of their own).
