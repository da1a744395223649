//! Tests of `walk.rs`.
