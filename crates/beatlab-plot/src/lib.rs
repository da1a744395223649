//! # beatlab-plot
//!
//! A small, data-only plotting layer: multi-panel figures of line panels
//! (series, markers, stems, annotations, log axes, legends) and map panels
//! (a scalar field as a colour raster with colour bar, labelled contour
//! lines and marked points), rendered to PNG bytes or SVG text.
//!
//! It knows nothing about mechanics; callers hand it plain vectors. It
//! needs no system libraries: drawing is done with `plotters` (bitmap and
//! SVG backends only, no default features) and text with DejaVu Sans
//! compiled into the binary (crate `dejavu`, rasterised by `ab_glyph`), so
//! it works unchanged on a fresh machine without fontconfig, freetype or
//! installed fonts.
//!
//! ## Line panels
//!
//! ```
//! use beatlab_plot::{render_png, render_svg, Annotation, Figure, LinePanel, Series, Style};
//!
//! let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.01).collect();
//! let x: Vec<f64> = t.iter().map(|t| (30.0 * t).cos() + (33.0 * t).cos()).collect();
//! let env: Vec<f64> = t.iter().map(|t| 2.0 * (1.5 * t).cos().abs()).collect();
//! let panel = LinePanel::new("Displacement", "t (s)", "x (mm)")
//!     .series(Series::new("x₁", t.clone(), x).width(1))
//!     .series(Series::new("envelope", t, env).style(Style::Dashed))
//!     .annotation(Annotation::vline(2.094, "T_b"));
//! let fig = Figure::new(vec![panel.into()]).columns(1);
//! let png = render_png(&fig).unwrap();
//! assert_eq!(&png[1..4], b"PNG");
//! let svg = render_svg(&fig).unwrap();
//! assert!(svg.contains("\nDisplacement\n</text>"));
//! ```
//!
//! ## Maps
//!
//! ```
//! use beatlab_plot::{log_levels, render_svg, Annotation, Figure, MapPanel};
//!
//! let c: Vec<f64> = (0..50).map(|i| 10f64.powf(3.0 + i as f64 / 49.0)).collect();
//! let tb: Vec<f64> = c
//!     .iter()
//!     .flat_map(|&c2| c.iter().map(move |&c1| 6.28 / (c1.sqrt() - c2.sqrt()).abs()))
//!     .collect(); // +inf on the diagonal: hatched, listed as "∞"
//! let map = MapPanel::new("T_b(c₁, c₂)", "c₁ (N/m)", "c₂ (N/m)", c.clone(), c, tb)
//!     .log_x()
//!     .log_y()
//!     .log_color()
//!     .colorbar_label("T_b (s)")
//!     .contour_levels(log_levels(0.1, 10.0, 3))
//!     .point(Annotation::point(2000.0, 4000.0, "nominal"));
//! let svg = render_svg(&Figure::new(vec![map.into()]).columns(1)).unwrap();
//! assert!(svg.contains("<image")); // the raster is one embedded PNG
//! ```
//!
//! ## Conventions
//!
//! * Sizes are pixels. A figure is `columns × rows` panels of
//!   `panel_width × panel_height` (plus a title strip); all text scales with
//!   `font_size` (default 14 px).
//! * Non-finite points, and points `<= 0` on a log axis, are skipped and
//!   break lines; a series whose finite values on a log axis are all `<= 0`
//!   is an error ([`PlotError::NonPositiveOnLogAxis`]).
//! * Automatic ranges: data extent plus 5 % padding, constant data widened;
//!   maps span exactly their grid.
//! * Map cells: `+inf` is hatched and listed as "∞" beside the colour bar;
//!   `NaN`, `-inf` and non-positive values on a log colour scale are grey
//!   ("n/a"). Contour lines avoid such cells.
//! * PNG is drawn at twice the size and downsampled (antialiasing). SVG keeps
//!   text as `<text>` elements (font family "DejaVu Sans, Verdana,
//!   sans-serif"); map rasters are embedded as PNG `<image>`s at plot
//!   resolution, so a 400×400 grid costs a few hundred kilobytes, not
//!   160 000 `<rect>`s.
//! * Every text (titles, axis and colour-bar labels, legend entries,
//!   annotation labels) takes a small subscript markup: `T_b`, `f_{d,1}`,
//!   `ω_2` are drawn with the subscript smaller and lower; [`escape`] makes
//!   a name from a model file literal (`markup`).
//! * Helpers for callers: [`unwrap_degrees`] (a continuous phase for phase
//!   plots, jump rule in `phase`), [`Series::envelope_pair`] (±|a(t)|, never
//!   crossing), [`round_end`] (an axis end on a round tick: 11.3 → 12),
//!   [`format_value`] and [`format_sci`] (numbers as the tick labels write
//!   them, `2×10⁻¹⁵`).
//! * Vertical-line labels keep clear of the legend box and of each other.
//! * Ten-colour palette (tab10) with marker shapes cycling per colour;
//!   viridis for maps.
//!
//! ## What plotters does, and what is hand-written
//!
//! `plotters` (0.3.7, no default features) provides the drawing backends
//! (bitmap and SVG), text measurement and rasterisation through `ab_glyph`,
//! and the primitives (paths, polygons, rectangles, circles, text, bitmap
//! blits). The chart parts on top of them are this crate's own, each in one
//! module: axes and layout (`axes`), tick choice and labels (`ticks`),
//! legends (`legend`), clipping and dashes (`geom`), annotation labels
//! (`marks`), contour labels (`map_panel`) and the colour bar (`colorbar`).
//! plotters' chart API (`ChartBuilder`, `configure_mesh`,
//! `configure_series_labels`) is not used, because:
//!
//! * the figures of `beatlab paper` must stay byte-identical (issue 9), and
//!   drawing them through `ChartBuilder` would change their layout and
//!   bytes;
//! * its mesh picks ticks from a maximum label count (`x_labels(n)`) without
//!   measuring the labels, so it cannot drop a tick set whose labels would
//!   collide; here the densest 1-2-2.5-5 set whose measured labels keep
//!   1.2 F apart is taken, with one "×10ᵏ" multiplier for huge or tiny
//!   values;
//! * its log axis (`LogCoord`) gives powers of the base and evenly spaced
//!   light points, labelled by formatting the value; here log axes get 10ᵏ labels
//!   every n-th decade with minor ticks at 2…9 × 10ᵏ, or 1, 2, 5 × 10ᵏ on
//!   narrow ranges;
//! * its legend is one column at one of nine fixed positions (or a given
//!   coordinate); here the corner that hides no data is chosen, the y range
//!   grows to make headroom, long legends wrap into columns or move outside;
//! * its `DashedPathElement` takes whole-pixel dash and gap lengths and
//!   hands each dash to the backend as one path (a wide path is filled as
//!   one polygon there); here dash lengths are fractional (scaled with the
//!   line width and the 2× supersampling), and each dash is clipped to the
//!   frame and drawn by the same wide-line code as solid lines, so PNG and
//!   SVG show the same pattern;
//! * it has no colour bar (with hatched "∞" and grey "n/a" swatches) and no
//!   contour labels that avoid each other and the marked points.
//!
//! Each part has unit tests of its own (`tests/unit/<module>.rs`, through
//! the hidden `__internals` module: tick steps, counts and labels;
//! data ↔ pixel mapping; tick-label, contour-label and annotation-label
//! collisions; legend sizes and placement; colour-bar ticks and swatches;
//! clipping and dash lengths), and `tests/render.rs` checks whole figures.

mod axes;
mod canvas;
mod colorbar;
mod contours;
mod encode;
mod error;
mod figure;
mod geom;
mod legend;
mod line_panel;
mod map_check;
mod map_panel;
mod marks;
mod markup;
mod palette;
mod panel;
mod phase;
mod raster;
mod series;
mod ticks;

#[doc(hidden)]
#[path = "internals.rs"]
pub mod __internals;

pub use contours::{contour_lines, Polyline};
pub use error::PlotError;
pub use figure::{log_levels, render_png, render_svg, Figure};
pub use markup::escape;
pub use panel::{LinePanel, MapFill, MapPanel, Panel};
pub use phase::{undamped_limit_degrees, unwrap_degrees};
pub use series::{Annotation, LegendPos, Scale, Series, Style};
pub use ticks::{format_sci, format_value, round_end};
