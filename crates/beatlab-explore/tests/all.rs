//! Every integration test of the explorer, in one test binary (as the other
//! crates: one compile and one link). Each file is a module loaded by path.
