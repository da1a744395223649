//! **Not a stable API: for the crate's own tests** (`tests/unit/`).
//!
//! The unit tests of the plotting layer live in its integration-test binary
//! (issue 27: as `#[cfg(test)]` modules in `src/` they made `cargo test`
//! compile the whole crate a second time). They reach the items they test
//! through this module: each `__internals::a` re-exports the `pub` items of
//! the private module `a`. An item is `pub` inside its private module only
//! so that it can be re-exported here; outside the crate it is reachable only
//! through this hidden module, which may change in any release.
pub mod axes {
    pub use crate::axes::*;
}
pub mod canvas {
    pub use crate::canvas::*;
}
pub mod colorbar {
    pub use crate::colorbar::*;
}
pub mod contours {
    pub use crate::contours::*;
}
pub mod encode {
    pub use crate::encode::*;
}
pub mod error {
    pub use crate::error::*;
}
pub mod geom {
    pub use crate::geom::*;
}
pub mod legend {
    pub use crate::legend::*;
}
pub mod map_check {
    pub use crate::map_check::*;
}
pub mod map_panel {
    pub use crate::map_panel::*;
}
pub mod marks {
    pub use crate::marks::*;
}
pub mod markup {
    pub use crate::markup::*;
}
pub mod palette {
    pub use crate::palette::*;
}
pub mod panel {
    pub use crate::panel::*;
}
pub mod phase {
    pub use crate::phase::*;
}
pub mod raster {
    pub use crate::raster::*;
}
pub mod series {
    pub use crate::series::*;
}
pub mod ticks {
    pub use crate::ticks::*;
}
