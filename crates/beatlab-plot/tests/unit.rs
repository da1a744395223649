//! The plotting layer's own tests of its modules' internals, moved out of
//! `crates/beatlab-plot/src` (issue 27): as `#[cfg(test)]` modules they made
//! `cargo test` compile the whole crate a second time, as its unit-test
//! harness; here they link the library the first build made. Each file is the
//! test module of one library module (named as it) and reaches that module's
//! tested items through `beatlab_plot::__internals` (not a stable API) or the
//! public API; `testkit` is their shared support (a canvas that measures text
//! with the bundled fonts, a check that boxes do not overlap).
//! `tests_stay_out_of_the_library` (crates/beatlab-tests/tests/unit.rs) fails on
//! any test left in `src/`.
#[path = "unit/axes.rs"]
mod axes;
#[path = "unit/colorbar.rs"]
mod colorbar;
#[path = "unit/contours.rs"]
mod contours;
#[path = "unit/encode.rs"]
mod encode;
#[path = "unit/geom.rs"]
mod geom;
#[path = "unit/legend.rs"]
mod legend;
#[path = "unit/map_panel.rs"]
mod map_panel;
#[path = "unit/marks.rs"]
mod marks;
#[path = "unit/markup.rs"]
mod markup;
#[path = "unit/palette.rs"]
mod palette;
#[path = "unit/phase.rs"]
mod phase;
#[path = "unit/raster.rs"]
mod raster;
#[path = "unit/testkit.rs"]
mod testkit;
#[path = "unit/ticks.rs"]
mod ticks;
