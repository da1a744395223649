//! # beatlab
//!
//! Vibration analysis of coupled, lumped-parameter mechanical oscillators:
//! models assembled from kinetic and potential energy (Lagrange's equations of
//! the second kind), modal analysis of K φ = k² M φ with self-checks, beat
//! periods, and the exact free response by modal superposition.
//!
//! All quantities are SI: kg, m, s, N/m, rad/s, Hz, J.
//!
//! ```
//! use beatlab::{model::Model, modal::ModalAnalysis};
//! let model = Model::load("paper")?;
//! let system = model.assemble()?;
//! let modes = ModalAnalysis::new(&system)?;
//! assert!((modes.modes[0].omega_rad_s - 18.6518).abs() < 5e-5);
//! # Ok::<(), beatlab::Error>(())
//! ```

#![deny(clippy::undocumented_unsafe_blocks)]

pub mod alloc;
pub(crate) mod buffer;
pub mod choice;
pub mod damping;
pub mod design;
pub mod error;
pub mod expr;
pub mod facade;
pub mod frf;
pub mod grid;
pub mod identify;
pub mod integrate;
pub mod interrupt;
pub mod lagrange;
pub mod linalg;
pub mod loads;
pub mod modal;
pub mod model;
pub mod npy;
pub mod response;
pub mod rules;
pub(crate) mod simd;
pub mod simulation;
pub mod sparse;
pub mod spectrum;
pub mod study;
pub mod symbolic;
pub mod text;
pub mod units;

// Not a stable API: the items the crate's own tests (tests/unit/) reach;
// see `internals.rs` and docs/ARCHITECTURE.md.
#[doc(hidden)]
#[path = "internals.rs"]
pub mod __internals;

pub use error::{Error, Result};
pub use facade::Study;
