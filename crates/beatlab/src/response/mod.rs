//! Free response of M q̈ + K q = 0 (and, [`damped`], of M q̈ + C q̇ + K q = 0)
//! from initial conditions.
//!
//! [`modal::FreeResponse`] is the exact solution by modal superposition
//! (Eq. 13 of the paper), the reference against which numerical integrators
//! are measured.

pub mod damped;
pub mod modal;
pub mod trajectory;

pub use damped::DampedFreeResponse;
pub use modal::{FreeResponse, ModalTerm};
pub use trajectory::{
    coordinate_energies, coordinate_energies_of, EnergyHistory, TimeGrid, Trajectory,
};
