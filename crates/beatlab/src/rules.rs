//! The numerical rules that every solver path applies — the modal analysis,
//! the map engine (per cell and row-wise kernels), the coalescence search and
//! the model's static checks — defined once here.
//!
//! ```text
//! κ(M) = λ_max(M)/λ_min(M) ≤ MASS_CONDITION_LIMIT = 1e12
//! τ₀ = 64·n·ε·‖K‖_F / λ_min(M)        (rad²/s²)
//! |k²| ≤ τ₀  → a rigid-body zero (k² := 0, ω = 0)
//! k² < −τ₀   → an error: the model is unstable
//! ```
//!
//! τ₀ bounds the absolute error of a backward-stable symmetric eigensolver on
//! the reduced matrix L⁻¹KL⁻ᵀ (‖L⁻¹KL⁻ᵀ‖₂ ≤ ‖K‖_F/λ_min(M)) with a safety
//! factor of 64·n. For K alone (its own positive semidefiniteness, with
//! M = I) the same rule is used with λ_min(M) = 1. The beat rules (T_b and
//! the degenerate pair) are [`crate::modal::BeatPeriod`] and [`crate::modal::relative_gap`].

/// Largest accepted condition number of M.
pub const MASS_CONDITION_LIMIT: f64 = 1e12;

/// τ₀/‖K‖_F = 64·n·ε/λ_min(M) (1/kg): the zero-eigenvalue tolerance per unit
/// Frobenius norm of K, for kernels that compare squares (τ₀² = s²·‖K‖²_F).
#[inline(always)]
pub fn zero_tolerance_per_stiffness(n: usize, mass_min_eigenvalue: f64) -> f64 {
    64.0 * n as f64 * f64::EPSILON / mass_min_eigenvalue
}

/// τ₀ = 64·n·ε·‖K‖_F/λ_min(M) (rad²/s²): eigenvalues with |k²| ≤ τ₀ are
/// rigid-body zeros, k² < −τ₀ is an error.
#[inline(always)]
pub fn zero_eigenvalue_tolerance(
    n: usize,
    stiffness_norm_fro: f64,
    mass_min_eigenvalue: f64,
) -> f64 {
    zero_tolerance_per_stiffness(n, mass_min_eigenvalue) * stiffness_norm_fro
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tolerance_scales_with_n_the_stiffness_and_the_lightest_mass() {
        let t = zero_eigenvalue_tolerance(2, 1.0, 1.0);
        assert_eq!(t, 128.0 * f64::EPSILON);
        assert!((zero_eigenvalue_tolerance(4, 3.0, 0.5) / t - 12.0).abs() < 1e-15);
        assert_eq!(zero_tolerance_per_stiffness(3, 2.0), 96.0 * f64::EPSILON);
    }
}
