//! Self-checks carried by every modal result.
//!
//! ```text
//! residual_max      = maxᵢ ‖K φᵢ − k²ᵢ M φᵢ‖₂ / ((‖K‖_F + |k²ᵢ|·‖M‖_F)·‖φᵢ‖₂)
//! orthogonality_max = max_ij |(Φᵀ M Φ − I)_ij|     (Φ mass-normalised)
//! symmetry_max      = max_ij |a_ij − a_ji| / max|a|  over M and K
//! ```
//!
//! The residual is the normwise backward error of each eigenpair (it is
//! ‖Kφ − k²Mφ‖/(‖K‖‖φ‖) of the issue with |k²|‖M‖ added to the scale, so that
//! it stays meaningful when K = 0). Tolerances grow with n, ε and κ(M),
//! the quantities rounding errors of the Cholesky reduction scale with:
//! τ_res = τ_orth = 256·n·ε·max(1, κ(M)). For n = 2 the roots of the
//! characteristic polynomial must agree with the solver's eigenvalues to
//! τ_poly = 64·ε·max(1, κ(M)) relative to the largest eigenvalue.

use super::products::ModeProducts;
use super::{CharacteristicPolynomial, Mode};
use crate::error::{NumericError, Result};
use crate::linalg::Matrix;
use serde::Serialize;

/// The values of the self-checks and the tolerances they met.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SelfChecks {
    /// Largest normwise backward error of an eigenpair.
    pub residual_max: f64,
    /// Largest |ΦᵀMΦ − I| entry.
    pub orthogonality_max: f64,
    /// Largest relative asymmetry of M and K.
    pub symmetry_max: f64,
    /// κ₂(M) = λ_max(M)/λ_min(M).
    pub mass_condition_number: f64,
    /// For n = 2: max |k²_poly − k²_solver| / k²_max.
    pub characteristic_polynomial_max_relative_difference: Option<f64>,
    /// Tolerance of the residual and orthogonality checks.
    pub tolerance: f64,
}

impl SelfChecks {
    pub(super) fn compute(
        mass: &Matrix,
        stiffness: &Matrix,
        modes: &[Mode],
        products: &ModeProducts,
        condition: f64,
        poly: Option<&CharacteristicPolynomial>,
    ) -> Result<Self> {
        let n = mass.dim();
        let (mn, kn) = (mass.norm_fro(), stiffness.norm_fro());
        // From KΦ and MΦ of the solver's vectors (the modes' shapes are the
        // same up to sign, which neither check sees).
        let p = products;
        let mut residual_max = 0.0f64;
        for (j, m) in modes.iter().enumerate() {
            let lambda = m.eigenvalue;
            let r2: f64 = (0..n)
                .map(|i| (p.kphi[(i, j)] - lambda * p.mphi[(i, j)]).powi(2))
                .sum();
            let scale = (kn + lambda.abs() * mn) * p.phi.col(j).norm_l2();
            if scale > 0.0 {
                residual_max = residual_max.max(r2.sqrt() / scale);
            }
        }
        // ΦᵀMΦ − I as one product.
        let gram = p.phi.transpose() * &p.mphi;
        let mut orthogonality_max = 0.0f64;
        for i in 0..gram.nrows() {
            for j in i..gram.ncols() {
                let target = if i == j { 1.0 } else { 0.0 };
                orthogonality_max = orthogonality_max.max((gram[(i, j)] - target).abs());
            }
        }
        let symmetry_max = [mass, stiffness]
            .iter()
            .map(|a| {
                let s = a.max_abs();
                let mut worst = 0.0f64;
                for i in 0..n {
                    for j in i + 1..n {
                        worst = worst.max((a[(i, j)] - a[(j, i)]).abs());
                    }
                }
                if s > 0.0 {
                    worst / s
                } else {
                    0.0
                }
            })
            .fold(0.0, f64::max);
        let scale = condition.max(1.0);
        let tolerance = crate::rules::residual_tolerance(n, condition);
        let poly_diff = poly.map(|p| {
            let top = modes
                .last()
                .map_or(0.0, |m| m.eigenvalue.abs())
                .max(f64::MIN_POSITIVE);
            modes
                .iter()
                .zip(p.roots)
                .map(|(m, r)| (m.eigenvalue - r).abs() / top)
                .fold(0.0, f64::max)
        });
        let checks = Self {
            residual_max,
            orthogonality_max,
            symmetry_max,
            mass_condition_number: condition,
            characteristic_polynomial_max_relative_difference: poly_diff,
            tolerance,
        };
        checks.enforce(64.0 * f64::EPSILON * scale)?;
        Ok(checks)
    }

    fn enforce(&self, poly_tolerance: f64) -> Result<()> {
        let fail = |check, value, tolerance| {
            Err(NumericError::SelfCheckFailed {
                check,
                value,
                tolerance,
            }
            .into())
        };
        if exceeds(self.residual_max, self.tolerance) {
            return fail(
                "residual ‖Kφ − k²Mφ‖ (relative)",
                self.residual_max,
                self.tolerance,
            );
        }
        if exceeds(self.orthogonality_max, self.tolerance) {
            return fail(
                "orthogonality max|ΦᵀMΦ − I|",
                self.orthogonality_max,
                self.tolerance,
            );
        }
        if exceeds(self.symmetry_max, 16.0 * f64::EPSILON) {
            return fail(
                "symmetry max|a_ij − a_ji|/max|a|",
                self.symmetry_max,
                16.0 * f64::EPSILON,
            );
        }
        if let Some(d) = self.characteristic_polynomial_max_relative_difference {
            if exceeds(d, poly_tolerance) {
                return fail(
                    "characteristic polynomial vs solver (relative)",
                    d,
                    poly_tolerance,
                );
            }
        }
        Ok(())
    }
}

/// True when `value` is above `tolerance` or NaN (a NaN never passes).
fn exceeds(value: f64, tolerance: f64) -> bool {
    !matches!(
        value.partial_cmp(&tolerance),
        Some(std::cmp::Ordering::Less | std::cmp::Ordering::Equal)
    )
}
