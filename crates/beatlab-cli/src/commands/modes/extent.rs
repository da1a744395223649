//! How much of a modal result the text prints: every number for a small
//! model ([`beatlab::facade::is_small_model`]) or with `--all`; above it a
//! summary of [`SUMMARY_LOWEST`] lowest and [`SUMMARY_HIGHEST`] highest
//! modes (and the beats of the adjacent pairs among them), no shape
//! vectors, and a line saying what was left out and that `--all` prints
//! it. The checks are always printed whole.

use beatlab::facade::is_small_model;
use std::fmt::Write;
use std::ops::Range;

/// The lowest modes a summary lists (the paper's beats are among them).
pub const SUMMARY_LOWEST: usize = 10;
/// The highest modes a summary lists (the top of the spectrum: the
/// stiffest, least accurate relative to ‖K‖ modes).
pub const SUMMARY_HIGHEST: usize = 5;

/// What a list holds: modes, or the adjacent pairs of modes (pair i of
/// modes i + 1 and i + 2), listed where both modes are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Items {
    /// Modes, listed by [`SUMMARY_LOWEST`] and [`SUMMARY_HIGHEST`].
    Modes,
    /// Adjacent pairs of the listed modes: one fewer at each end.
    Pairs,
}

impl Items {
    /// How many of the lowest and of the highest a summary lists, and the
    /// most it lists whole (of all the modes listed, all their pairs).
    fn ends(self) -> (usize, usize, usize) {
        let (lowest, highest) = (SUMMARY_LOWEST, SUMMARY_HIGHEST);
        match self {
            Items::Modes => (lowest, highest, lowest + highest),
            Items::Pairs => (lowest - 1, highest - 1, lowest + highest - 1),
        }
    }
}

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
    pub fn listed(self, items: Items, count: usize) -> [Range<usize>; 2] {
        let (lowest, highest, whole) = items.ends();
        if self == Self::Every || count <= whole {
            [0..count, count..count]
        } else {
            [0..lowest, count - highest..count]
        }
    }

    /// Whether some of `count` items are left out.
    pub fn omits(self, items: Items, count: usize) -> bool {
        !self.listed(items, count)[1].is_empty()
    }
}

/// Writes `rows` for the positions `extent` lists of `count` items, with
/// the line of [`omitted`] between the lowest and the highest.
pub fn each_listed(
    s: &mut dyn Write,
    extent: Extent,
    items: Items,
    count: usize,
    mut row: impl FnMut(&mut dyn Write, usize),
) {
    let [lowest, highest] = extent.listed(items, count);
    lowest.clone().for_each(|i| row(s, i));
    if !highest.is_empty() {
        omitted(s, items, lowest.end..highest.start);
        highest.for_each(|i| row(s, i));
    }
}

/// `  … 2985 modes omitted (11–2995); --all prints them`, or for pairs
/// `  … 2987 pairs omitted (modes 10–11 to 2996–2997); …`.
fn omitted(s: &mut dyn Write, items: Items, left_out: Range<usize>) {
    let (first, last) = (left_out.start + 1, left_out.end);
    let _ = match items {
        Items::Modes => writeln!(
            s,
            "  … {} modes omitted ({first}–{last}); --all prints them",
            left_out.len()
        ),
        Items::Pairs => writeln!(
            s,
            "  … {} pairs omitted (modes {first}–{} to {last}–{}); --all prints them",
            left_out.len(),
            first + 1,
            last + 1
        ),
    };
}
