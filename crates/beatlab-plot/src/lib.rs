//! # beatlab-plot
//!
//! A small, data-only plotting layer: multi-panel figures of line panels
//! (series, markers, stems, annotations, log axes, legends) and map panels
//! (a scalar field as a colour raster with colour bar, labelled contour
//! lines and marked points), rendered to PNG bytes or SVG text.
//!
//! It knows nothing about mechanics; callers hand it plain vectors. It
//! needs no system libraries: drawing is done with `plotters` (bitmap and
//! SVG backends only) and text with the DejaVu Sans font compiled into the
//! binary (crate `dejavu`, rendered by `ab_glyph`), so it works unchanged on
//! a fresh machine without fontconfig or installed fonts.
//!
//! ```
//! use beatlab_plot::{render_png, render_svg, Figure, LinePanel, Series, Style};
//!
//! let t: Vec<f64> = (0..200).map(|i| i as f64 * 0.05).collect();
//! let x: Vec<f64> = t.iter().map(|t| (3.0 * t).sin() * (0.2 * t).cos()).collect();
//! let panel = LinePanel::new("Displacement", "t (s)", "x (m)")
//!     .series(Series::new("x₁", t.clone(), x.clone()))
//!     .series(Series::new("envelope", t, x.iter().map(|v| v.abs()).collect()).style(Style::Dashed));
//! let fig = Figure::new(vec![panel.into()]).columns(1);
//! let png = render_png(&fig).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! assert!(render_svg(&fig).unwrap().contains(">Displacement</text>"));
//! ```
//!
//! Conventions:
//! * Non-finite points, and points `<= 0` on a log axis, are skipped and
//!   break lines; a series whose finite values on a log axis are all `<= 0`
//!   is an error ([`PlotError::NonPositiveOnLogAxis`]).
//! * Map cells: `+inf` is hatched and listed as "∞" by the colour bar,
//!   `NaN` (and non-positive values on a log colour scale) is grey ("n/a").
//! * SVG keeps text as `<text>`; map rasters are embedded as PNG images so a
//!   400×400 grid stays a few hundred kilobytes.
//!
//! Modules: [`series`] and [`panel`] hold the data model, [`figure`] the
//! layout and the `render_*` entry points, [`contours`] the public contour
//! extraction; the rest is internal drawing machinery.

mod axes;
mod canvas;
mod colorbar;
pub mod contours;
mod encode;
mod error;
pub mod figure;
mod geom;
mod legend;
mod line_panel;
mod map_panel;
mod marks;
pub mod palette;
pub mod panel;
mod raster;
pub mod series;
mod ticks;

pub use contours::{contour_lines, Polyline};
pub use error::PlotError;
pub use figure::{log_levels, render_png, render_svg, Figure};
pub use panel::{LinePanel, MapFill, MapPanel, Panel};
pub use series::{Annotation, LegendPos, Scale, Series, Style};
