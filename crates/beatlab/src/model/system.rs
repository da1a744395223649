//! An assembled, validated system M q̈ + K q = 0.
//!
//! Invariants established by [`System::new`]:
//! - every entry is finite;
//! - M and K are symmetric (entries that differ by more than 16·ε·max|a| are
//!   an error; smaller differences are averaged away);
//! - M is positive definite (its Cholesky factorisation exists);
//! - K is positive semidefinite: its smallest eigenvalue is ≥ −τ_K with
//!   τ_K = 64·n·ε·‖K‖_F. Zero eigenvalues are allowed (rigid-body modes).
//!
//! Units: M in kg (or kg·m² for rotational coordinates), K in N/m (or N·m/rad).

use crate::error::{ModelError, NumericError, Result};
use crate::linalg::Matrix;
use crate::rules::zero_eigenvalue_tolerance;

/// Relative tolerance factor for symmetry checks, in units of ε·max|a|.
const SYMMETRY_ULPS: f64 = 16.0;

/// M and K of a model, with the coordinate names.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct System {
    /// Coordinate names.
    pub coordinates: Vec<String>,
    /// Mass matrix M (kg, kg·m²).
    pub mass_matrix: Matrix,
    /// Stiffness matrix K (N/m, N·m/rad).
    pub stiffness_matrix: Matrix,
}

impl System {
    /// Validates and wraps M and K.
    ///
    /// # Errors
    /// [`ModelError::WrongLength`] for mismatched sizes, [`ModelError::NonFinite`],
    /// [`ModelError::NotSymmetric`], [`NumericError::MassNotPositiveDefinite`] and
    /// [`NumericError::StiffnessIndefinite`].
    pub fn new(coordinates: Vec<String>, mass: Matrix, stiffness: Matrix) -> Result<Self> {
        let n = coordinates.len();
        for (name, m) in [("mass_matrix", &mass), ("stiffness_matrix", &stiffness)] {
            if m.dim() != n {
                return Err(ModelError::WrongLength {
                    field: name.into(),
                    what: "rows",
                    found: m.dim(),
                    expected: n,
                }
                .into());
            }
            if let Some(i) = m.as_slice().iter().position(|v| !v.is_finite()) {
                return Err(ModelError::NonFinite {
                    field: format!("{name}[{}][{}]", i / n + 1, i % n + 1),
                    value: m.as_slice()[i],
                }
                .into());
            }
        }
        let mass = symmetrise("mass", mass)?;
        let stiffness = symmetrise("stiffness", stiffness)?;
        check_mass(&coordinates, &mass)?;
        check_stiffness(&stiffness)?;
        Ok(Self {
            coordinates,
            mass_matrix: mass,
            stiffness_matrix: stiffness,
        })
    }

    /// Number of degrees of freedom.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Kinetic energy T = ½ vᵀ M v, J.
    pub fn kinetic_energy(&self, v: &[f64]) -> f64 {
        0.5 * crate::linalg::dot(v, &self.mass_matrix.mul_vec(v))
    }

    /// Potential energy U = ½ xᵀ K x, J.
    pub fn potential_energy(&self, x: &[f64]) -> f64 {
        0.5 * crate::linalg::dot(x, &self.stiffness_matrix.mul_vec(x))
    }
}

fn symmetrise(matrix: &'static str, mut a: Matrix) -> Result<Matrix> {
    let tol = SYMMETRY_ULPS * f64::EPSILON * a.max_abs();
    // Tile by tile (a[(j, i)] is a column walk in row-major storage); the
    // first offending entry in row order is found only if there is one.
    if !for_each_tile_pair(&mut a, |x, y| (*x - *y).abs() <= tol) {
        let (i, j) = a.asymmetry(tol).expect("an entry exceeded the tolerance");
        return Err(ModelError::NotSymmetric {
            matrix,
            row: i + 1,
            col: j + 1,
            a_ij: a[(i, j)],
            a_ji: a[(j, i)],
        }
        .into());
    }
    for_each_tile_pair(&mut a, |x, y| {
        let v = 0.5 * (*x + *y);
        (*x, *y) = (v, v);
        true
    });
    Ok(a)
}

/// Calls `f(a_ij, a_ji)` for every i < j, in 32 × 32 tiles (so that both
/// walks stay in cache); stops at, and returns false on, the first false.
fn for_each_tile_pair(a: &mut Matrix, mut f: impl FnMut(&mut f64, &mut f64) -> bool) -> bool {
    const TILE: usize = 32;
    let n = a.dim();
    for bi in (0..n).step_by(TILE) {
        for bj in (bi..n).step_by(TILE) {
            for i in bi..(bi + TILE).min(n) {
                for j in bj.max(i + 1)..(bj + TILE).min(n) {
                    let (x, y) = (a[(i, j)], a[(j, i)]);
                    let (mut x2, mut y2) = (x, y);
                    if !f(&mut x2, &mut y2) {
                        return false;
                    }
                    a[(i, j)] = x2;
                    a[(j, i)] = y2;
                }
            }
        }
    }
    true
}

fn check_mass(coordinates: &[String], m: &Matrix) -> Result<()> {
    if crate::linalg::profile::band::has_cholesky_factor(m, 0.0) {
        return Ok(());
    }
    // A coordinate without inertia is named at O(n) cost; the smallest
    // eigenvalue (O(n³)) is left for an M whose diagonal is positive.
    if let Some(i) = (0..m.dim()).find(|&i| !(m[(i, i)] > 0.0)) {
        return Err(NumericError::MassWithoutInertia {
            coordinate: coordinates[i].clone(),
            index: i + 1,
            value: m[(i, i)],
        }
        .into());
    }
    let min = smallest_eigenvalue(m)?;
    Err(NumericError::MassNotPositiveDefinite {
        min_eigenvalue: min,
    }
    .into())
}

fn check_stiffness(k: &Matrix) -> Result<()> {
    // The rigid-body rule with M = I.
    let tolerance = zero_eigenvalue_tolerance(k.dim(), k.norm_fro(), 1.0);
    // Fast accept: a Cholesky factor of K + τI exists for any PSD K.
    if crate::linalg::profile::band::has_cholesky_factor(k, tolerance.max(f64::MIN_POSITIVE)) {
        return Ok(());
    }
    let min = smallest_eigenvalue(k)?;
    if min >= -tolerance {
        return Ok(());
    }
    Err(NumericError::StiffnessIndefinite {
        min_eigenvalue: min,
        tolerance,
    }
    .into())
}

fn smallest_eigenvalue(a: &Matrix) -> Result<f64> {
    let ev = a
        .to_faer()
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|e| NumericError::Eigensolver {
            what: "a system matrix (its smallest eigenvalue)",
            source: e.into(),
        })?;
    Ok(ev.first().copied().unwrap_or(0.0))
}
