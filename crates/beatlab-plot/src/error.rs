//! The library's error type.
//!
//! Every check on the input data reports which panel it concerns. Panels are
//! named by their position in [`Figure::panels`](crate::Figure), counting
//! from one, followed by their title, e.g. `panel 3 ("Spectrum")`, so that a
//! message points at the offending data without a debugger.

use thiserror::Error;

/// What can go wrong while checking or rendering a figure.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlotError {
    /// The figure has no panels.
    #[error("the figure has no panels")]
    EmptyFigure,

    /// The figure layout cannot be drawn (zero columns, panels too small).
    #[error("invalid figure layout: {reason}")]
    InvalidLayout {
        /// Why the layout is unusable.
        reason: String,
    },

    /// A panel has nothing to draw: no series with at least one drawable
    /// point (and no fixed axis ranges), or a map without finite values.
    #[error("{panel}: no drawable data")]
    EmptyData {
        /// The panel concerned.
        panel: String,
    },

    /// A series has different numbers of x and y values.
    #[error("{panel}: series {series:?} has {x_len} x values but {y_len} y values")]
    LengthMismatch {
        /// The panel concerned.
        panel: String,
        /// The label of the series.
        series: String,
        /// Number of x values.
        x_len: usize,
        /// Number of y values.
        y_len: usize,
    },

    /// A value that must be drawn on a logarithmic axis is not positive: a
    /// series whose finite values on that axis are all `<= 0`, an annotation,
    /// a fixed range bound, a grid coordinate or a contour level.
    #[error("{panel}: value {value} cannot be shown on the logarithmic {axis} axis")]
    NonPositiveOnLogAxis {
        /// The panel concerned.
        panel: String,
        /// `"x"`, `"y"` or `"colour"`.
        axis: &'static str,
        /// The first offending value.
        value: f64,
    },

    /// An explicit axis range is empty, reversed or not finite.
    #[error("{panel}: invalid {axis} range ({lo}, {hi})")]
    InvalidRange {
        /// The panel concerned.
        panel: String,
        /// `"x"`, `"y"` or `"colour"`.
        axis: &'static str,
        /// Lower bound as given.
        lo: f64,
        /// Upper bound as given.
        hi: f64,
    },

    /// A map's `values` do not have `nx * ny` entries.
    #[error("{panel}: map has {len} values, expected nx * ny = {nx} * {ny}")]
    GridMismatch {
        /// The panel concerned.
        panel: String,
        /// Number of x grid coordinates.
        nx: usize,
        /// Number of y grid coordinates.
        ny: usize,
        /// Number of values given.
        len: usize,
    },

    /// A map's grid is unusable (fewer than two coordinates on an axis,
    /// coordinates not finite or not strictly ascending).
    #[error("{panel}: invalid map grid: {reason}")]
    InvalidGrid {
        /// The panel concerned.
        panel: String,
        /// What is wrong with the grid.
        reason: String,
    },

    /// A contour level or annotation coordinate is not finite.
    #[error("{panel}: {what} must be finite, got {value}")]
    NotFinite {
        /// The panel concerned.
        panel: String,
        /// What the value is.
        what: String,
        /// The value given.
        value: f64,
    },

    /// The drawing backend or the PNG encoder failed.
    #[error("rendering failed: {0}")]
    Backend(String),
}

/// Name of a panel for error messages: 1-based position and title.
pub fn panel_name(index: usize, title: &str) -> String {
    if title.is_empty() {
        format!("panel {}", index + 1)
    } else {
        format!("panel {} ({title:?})", index + 1)
    }
}

/// Converts any displayable backend error into [`PlotError::Backend`].
pub fn backend<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Backend(e.to_string())
}
