//! clap value lists made from the library's [`Choice`] enums: the names
//! and their `--help` lines come from the library (one list of names), the
//! CLI only offers them.

use beatlab::facade::Choice;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};

/// A value parser accepting exactly `T`'s names (shown with their
/// descriptions in `--help`, as a derived `ValueEnum` shows its variants).
pub fn choice<T: Choice + Send + Sync>() -> impl TypedValueParser<Value = T> {
    PossibleValuesParser::new(
        T::ALL
            .iter()
            .map(|c| PossibleValue::new(c.name()).help(c.describe())),
    )
    .map(|name| match T::from_name(&name) {
        Some(c) => c,
        // PossibleValuesParser passes only the names it was given.
        None => unreachable!("`{name}` is not one of {:?}", T::names()),
    })
}
