//! Moved from `crates/beatlab-cli/src/commands/modes/extent.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::commands::modes::extent::*;

/// The `--help` of `--all` and `--matrices` (cli.rs, doc comments, so
/// literal) states these numbers: changing one means changing it.
#[test]
fn the_help_text_states_the_rules() {
    use clap::CommandFactory;
    let cmd = beatlab_cli::__internals::cli::Cli::command();
    let modes = cmd.find_subcommand("modes").unwrap();
    let help = |name: &str| {
        let a = modes.get_arguments().find(|a| a.get_id() == name).unwrap();
        a.get_help().unwrap().to_string()
    };
    let all = help("all");
    let small = beatlab::facade::SMALL_MODEL_MAX_DOF;
    assert!(all.contains(&format!("above {small} coordinates")), "{all}");
    assert!(all.contains(&format!(
        "the {SUMMARY_LOWEST} lowest and {SUMMARY_HIGHEST} highest"
    )));
    assert!(help("matrices").contains(&format!("up to {small} coordinates")));
}

#[test]
fn a_summary_lists_the_lowest_and_highest_and_says_how_many_are_left_out() {
    let e = Extent::of(false, 3000);
    assert_eq!(e, Extent::Summary);
    assert_eq!(e.listed(Items::Modes, 3000), [0..10, 2995..3000]);
    assert!(e.omits(Items::Modes, 3000) && !e.omits(Items::Modes, 15));
    assert_eq!(e.listed(Items::Modes, 15), [0..15, 15..15]);
    // The pairs of the listed modes: 1–2 … 9–10 and 2995–2996 … 2999–3000.
    assert_eq!(e.listed(Items::Pairs, 2999), [0..9, 2995..2999]);
    // 15 modes are listed whole, and so are their 14 pairs.
    assert_eq!(e.listed(Items::Pairs, 14), [0..14, 14..14]);
    assert_eq!(e.listed(Items::Pairs, 15), [0..9, 11..15]);
    let mut s = String::new();
    each_listed(&mut s, e, Items::Modes, 3000, |s, i| {
        let _ = writeln!(s, "{}", i + 1);
    });
    assert_eq!(s.lines().count(), 16);
    assert!(s.contains("… 2985 modes omitted (11–2995); --all prints them"));
    let mut s = String::new();
    each_listed(&mut s, e, Items::Pairs, 2999, |_, _| {});
    assert_eq!(
        s,
        "  … 2986 pairs omitted (modes 10–11 to 2995–2996); --all prints them\n"
    );
    let every = Extent::of(true, 3000);
    assert_eq!(every.listed(Items::Modes, 3000), [0..3000, 3000..3000]);
    assert_eq!(Extent::of(false, 50), Extent::Every);
    assert_eq!(Extent::of(false, 51), Extent::Summary);
}
