//! Closed sets of named choices: an FRF kind ([`crate::frf::FrfKind`]), a
//! map quantity ([`crate::study::Quantity`]), a spectral window
//! ([`crate::spectrum::Window`]), an output unit of frequency
//! ([`crate::units::FrequencyUnit`]). Each library enum is the one list of its
//! names and their one-line descriptions, which every front end offers as
//! is (the CLI's value lists and `--help`, the Python package's strings).
//!
//! Contract: [`Choice::ALL`] lists every variant once, in the order front
//! ends show them; names are distinct, lowercase, `-`-separated (a unit's
//! `/` as written: `rad/s`);
//! [`Choice::from_name`] is the inverse of [`Choice::name`] on them and
//! `None` elsewhere (no case folding, no abbreviations); `tests/choice.rs`
//! holds every list to this. (The enums import this module, not the other
//! way round.)

/// An enum whose variants are chosen by name.
pub trait Choice: Copy + PartialEq + 'static {
    /// Every variant, in the order they are offered.
    const ALL: &'static [Self];

    /// The name (`receptance`, `beat-period`, `hann`).
    fn name(self) -> &'static str;

    /// One line saying what it is, with its unit (no final period).
    fn describe(self) -> &'static str;

    /// The variant of `name`, if any.
    fn from_name(name: &str) -> Option<Self> {
        Self::ALL.iter().copied().find(|c| c.name() == name)
    }

    /// Every name, in [`Choice::ALL`]'s order.
    fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|c| c.name()).collect()
    }
}
