//! Exact sensitivities: derivatives of M, K, C and of the modal quantities
//! with respect to a named parameter p, at the model's current values.
//!
//! ```text
//! ∂M/∂p, ∂K/∂p, ∂C/∂p                         matrices.rs (elements, matrices, dampers, Rayleigh)
//!                                              energy.rs   (T, U, D linearised about a moving q*)
//! ∂λᵢ/∂p = φᵢᵀ(∂K/∂p − λᵢ ∂M/∂p)φᵢ             eigen.rs    (φᵢᵀMφᵢ = 1; a cluster by its subspace)
//! ∂ωᵢ/∂p = ∂λᵢ/∂p / (2ωᵢ),  ∂fᵢ/∂p = ∂ωᵢ/∂p / 2π
//! ∂T_b/∂p = −2π (∂ω_b/∂p − ∂ω_a/∂p)/(ω_b − ω_a)²  (T_b = 2π/|ω_b − ω_a|, crate::modal::beat)
//! ∂(f_j/f_i)/∂p, ∂(f_j − f_i)/∂p                pairs.rs
//! ∂λ/∂p = −φᵀ(λ²M′ + λC′ + K′)φ / φᵀ(2λM + C)φ   damped.rs (damped modes, ωₙ, ζ, ω_d)
//! ∂φᵢ/∂p (Nelson)                                 vectors.rs (distinct eigenvalues)
//! ∂|H|/∂p at an FRF peak = ∂|H|/∂p at fixed ω*     frf_peak.rs (envelope theorem; ∂H = −H Z′ H)
//! ```
//!
//! Every derivative is exact up to the rounding of its own evaluation: the
//! element values, map coefficients and matrix entries are expressions
//! ([`crate::expr::Expr`]) lowered to a [`crate::symbolic::Graph`] and
//! differentiated symbolically — never by finite differences. Units: SI
//! units of the quantity per SI unit of the parameter (kg/kg, (N/m)/(N/m),
//! rad²/s² per N/m, Hz per kg, s per N/m, …).
//!
//! # Errors
//! [`crate::error::ModelError::UnknownParameter`] (with the closest name);
//! the assembly walk's checks; [`crate::error::NumericError::NotDifferentiable`]
//! where a quantity has no derivative (naming the model, the parameter and
//! the reason).

mod damped;
mod eigen;
mod energy;
mod frf_peak;
mod matrices;
mod pairs;
mod terms;
mod unit;
mod vectors;

pub use damped::DampedModeDerivative;
pub(crate) use damped::{damped_derivative, Pencil};
pub(crate) use eigen::{clusters, eigenvalue_derivatives, eigenvalue_derivatives_of};
pub use eigen::{EigenvalueDerivative, EigenvalueState};
pub(crate) use frf_peak::{receptance_derivative, refine_peak, Impedance};
pub(crate) use matrices::{constant_terms, derivative_terms};
pub use matrices::{matrix_derivatives, MatrixDerivatives};
pub use pairs::{
    frequency_ratio, frequency_ratio_derivative, frequency_separation,
    frequency_separation_derivative,
};
pub use terms::DampingDerivative;
pub(crate) use terms::{expr_derivative, Terms};
pub use unit::si_unit;
pub(crate) use vectors::nelson;
