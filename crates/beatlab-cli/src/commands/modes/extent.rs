//! How much of a modal result the text prints: every number for a small
//! model ([`beatlab::facade::is_small_model`]) or with `--all`; above it a
//! summary of [`SUMMARY_LOWEST`] lowest and [`SUMMARY_HIGHEST`] highest
//! modes, no shape vectors, and a line saying what was left out and that
//! `--all` prints it. The checks are always printed whole.

use beatlab::facade::is_small_model;
use std::fmt::Write;
use std::ops::Range;

/// The lowest modes a summary lists (the paper's beats are among them).
pub const SUMMARY_LOWEST: usize = 10;
/// The highest modes a summary lists (the top of the spectrum: the
/// stiffest, least accurate relative to ‖K‖ modes).
pub const SUMMARY_HIGHEST: usize = 5;

/// Every line or a summary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Extent {
    /// Every mode, shape and beat (a small model, or `--all`).
    Every,
    /// The summary (module doc).
    Summary,
}

impl Extent {
    /// For a model of `n` coordinates; `all`: `--all`.
    pub fn of(all: bool, n: usize) -> Self {
        if all || is_small_model(n) {
            Self::Every
        } else {
            Self::Summary
        }
    }

    /// The positions (0-based) of `count` items listed: the lowest and the
    /// highest (empty when the lowest are all of them).
    pub fn listed(self, count: usize) -> [Range<usize>; 2] {
        if self == Self::Every || count <= SUMMARY_LOWEST + SUMMARY_HIGHEST {
            [0..count, count..count]
        } else {
            [0..SUMMARY_LOWEST, count - SUMMARY_HIGHEST..count]
        }
    }

    /// Whether some of `count` items are left out.
    pub fn omits(self, count: usize) -> bool {
        !self.listed(count)[1].is_empty()
    }
}

/// Writes `rows` for the positions `extent` lists of `count` items, with
/// the line of [`omitted`] between the lowest and the highest.
pub fn each_listed(
    s: &mut dyn Write,
    extent: Extent,
    count: usize,
    what: &str,
    mut row: impl FnMut(&mut dyn Write, usize),
) {
    let [lowest, highest] = extent.listed(count);
    lowest.clone().for_each(|i| row(s, i));
    if !highest.is_empty() {
        omitted(s, lowest.end..highest.start, what);
        highest.for_each(|i| row(s, i));
    }
}

/// `  … 2985 modes omitted (11–2995); --all prints them`.
pub fn omitted(s: &mut dyn Write, left_out: Range<usize>, what: &str) {
    let _ = writeln!(
        s,
        "  … {} {what} omitted ({}–{}); --all prints them",
        left_out.len(),
        left_out.start + 1,
        left_out.end
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `--help` of `--all` and `--matrices` (cli.rs, doc comments, so
    /// literal) states these numbers: changing one means changing it.
    #[test]
    fn the_help_text_states_the_rules() {
        use clap::CommandFactory;
        let cmd = crate::cli::Cli::command();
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
        assert_eq!(e.listed(3000), [0..10, 2995..3000]);
        assert!(e.omits(3000) && !e.omits(15));
        assert_eq!(e.listed(15), [0..15, 15..15]);
        let mut s = String::new();
        each_listed(&mut s, e, 3000, "modes", |s, i| {
            let _ = writeln!(s, "{}", i + 1);
        });
        assert_eq!(s.lines().count(), 16);
        assert!(s.contains("… 2985 modes omitted (11–2995); --all prints them"));
        assert_eq!(Extent::of(true, 3000).listed(3000), [0..3000, 3000..3000]);
        assert_eq!(Extent::of(false, 50), Extent::Every);
        assert_eq!(Extent::of(false, 51), Extent::Summary);
    }
}
