//! The `beatlab` binary: all of the command is the `beatlab_cli` library
//! (`src/lib.rs`), compiled once and linked by this binary and by the
//! integration tests (issue 27).

fn main() -> std::process::ExitCode {
    beatlab_cli::main()
}
