//! Helpers shared by the CLI tests.
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;

/// The `beatlab` binary under test.
pub fn beatlab() -> Command {
    Command::cargo_bin("beatlab").unwrap()
}

/// Runs `beatlab <args>`, asserts success and parses stdout as one JSON value.
#[track_caller]
pub fn json(args: &[&str]) -> Value {
    let out = beatlab().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is exactly one JSON object")
}
