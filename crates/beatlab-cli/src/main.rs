//! The `beatlab` binary: all of the command is the `beatlab_cli` library
//! (`src/lib.rs`), compiled once and linked by this binary and by the
//! integration tests (issue 27).

/// The system allocator, over-aligned blocks as ordinary ones
/// (`beatlab::alloc`: faer's small matrices without `posix_memalign`).
#[global_allocator]
static ALLOCATOR: beatlab::alloc::Allocator = beatlab::alloc::Allocator;

fn main() -> std::process::ExitCode {
    beatlab_cli::main()
}
