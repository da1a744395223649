//! Moved from `crates/beatlab-cli/src/cli.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::cli::{Cli, Command};
use clap::Parser;

/// Each mode of `tune` parses: its three groups are flattened into one
/// command, so an argument id used by two groups (once `seed`) breaks
/// the parse of every mode but the last — clap checks ids only in debug
/// builds, and the tests run in release.
#[test]
fn every_tune_mode_parses() {
    for line in [
        "beatlab tune paper --vary c3=100:20000 --target beat-period=0.4s --seed 3",
        "beatlab tune m.toml --absorber xa --input x1 --output x1 --criterion h2",
        "beatlab tune paper --tolerance c1=5% --samples 100 --seed 3",
    ] {
        let parsed = Cli::try_parse_from(line.split(' '));
        let cli = parsed.unwrap_or_else(|e| panic!("{line}: {e}"));
        let Command::Tune(args) = cli.command else {
            panic!("{line}: not tune");
        };
        // The shared --seed reaches the shared field.
        let seed = line.contains("--seed 3").then_some(3);
        assert_eq!(args.seed, seed, "{line}");
    }
}
