//! (being written: see facade/mod.rs)
