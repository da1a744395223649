//! The three reductions of K φ = λ M φ to C y = λ y, each in one n × n
//! buffer for C (no copies of M or K, no explicit inverse):
//!
//! ```text
//! Diagonal  r_i = 1/√m_ii,  c_ij = ½((k_ji r_j) r_i + (k_ij r_i) r_j),  φ_ij = y_ij r_i   4n²
//! Banded    M = L Lᵀ (band b_M),  X = L⁻¹ K  (column j starts at row j − b_K),
//!           C = L⁻¹ Xᵀ,  symmetrised,  φ = L⁻ᵀ y                     n·b_M² + 3·n²·b_M
//! Dense     M = L Lᵀ (faer, blocked),  the same two solves and φ = L⁻ᵀ y         n³/3 + 3n³
//! ```
//!
//! (Xᵀ = K L⁻ᵀ because K is symmetric, so C = L⁻¹ K L⁻ᵀ; the transpose is
//! done in place.) Rounding: in the diagonal reduction each c_ij is within
//! 6u·|c_ij| of the exact D⁻¹KD⁻¹ (r_i within 1.5u: a square root and a
//! reciprocal, u = 2⁻⁵³; two products and the average), a componentwise
//! relative perturbation; φ within 2.5u relatively. The arithmetic is the
//! one faer's triangular solves do with a diagonal factor (they multiply by
//! the reciprocal of the pivot), so a diagonal-M pencil gives the bits of
//! the dense reduction. The banded and dense reductions are backward
//! stable in the normwise sense of the dense Cholesky reduction (Higham §10,
//! with n replaced by b + 1 in the band case, `linalg/profile/band.rs`):
//! C is the exact reduction of a pencil (K + ΔK, M + ΔM) with
//! ‖ΔM‖ ≲ (b+1)u‖M‖ and ‖ΔK‖ ≲ (b+1)u·κ(M)‖K‖ in the worst case. In all
//! three C is then scaled by an exact power of two so that max|c_ij| lies in
//! [1, 2) (what [`crate::linalg::symmetric_eigen`] would otherwise do on a
//! copy) and the eigenvalues are scaled back exactly.

use super::spectrum;
use crate::error::{NumericError, Result};
use crate::linalg::profile::band::Band;
use crate::linalg::{binary_exponent, ldexp, Matrix};
use crate::modal::GeneralizedEigen;
use faer::Mat;

const WHAT: &str = "the reduced stiffness matrix L⁻¹KL⁻ᵀ";

/// Index map of a symmetric permutation: new k is old `p(order, k)`.
fn p(order: Option<&[usize]>, k: usize) -> usize {
    order.map_or(k, |o| o[k])
}

/// M diagonal (any order): C = D⁻¹ P K Pᵀ D⁻¹, exactly symmetric.
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`] when some m_ii ≤ 0 (the
/// smallest diagonal entry is the smallest eigenvalue), or the eigensolver's.
pub fn diagonal(
    mass: &Matrix,
    stiffness: &Matrix,
    order: Option<&[usize]>,
) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    let m: Vec<f64> = (0..n).map(|k| mass[(p(order, k), p(order, k))]).collect();
    let (lo, hi) = m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if m.iter().any(|v| !(*v > 0.0 && v.is_finite())) {
        let min_eigenvalue = if m.iter().any(|v| v.is_nan()) {
            f64::NAN
        } else {
            lo
        };
        return Err(NumericError::MassNotPositiveDefinite { min_eigenvalue }.into());
    }
    // r_i = 1/√m_ii, applied as faer's triangular solves apply the
    // reciprocal of a diagonal factor (so that the result is the one of the
    // dense reduction, bit for bit): x_ij = k_ij·r_i, c_ij = x_ji·r_i, then
    // the two triangles averaged.
    let r: Vec<f64> = m.iter().map(|v| v.sqrt().recip()).collect();
    let c = Mat::from_fn(n, n, |i, j| {
        let (pi, pj) = (p(order, i), p(order, j));
        let upper = (stiffness[(pj, pi)] * r[j]) * r[i];
        let lower = (stiffness[(pi, pj)] * r[i]) * r[j];
        // (x + y = y + x exactly: both triangles get the same value.)
        if i == j {
            upper
        } else {
            0.5 * (upper + lower)
        }
    });
    let (values, mut y) = eigen_unit(c, WHAT)?;
    for j in 0..n {
        let col = column(&mut y, j);
        col.iter_mut().zip(&r).for_each(|(v, r)| *v *= r);
    }
    Ok(GeneralizedEigen {
        values,
        vectors: unpermute(y, order),
        mass_min_eigenvalue: lo,
        mass_max_eigenvalue: hi,
        scaled_mass_condition: None,
        mass_factor: None,
    })
}

/// M banded with half-bandwidth `b_mass`, K with `b_stiffness` (in the
/// order `order`).
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`], or the eigensolver's.
pub fn banded(
    mass: &Matrix,
    stiffness: &Matrix,
    b_mass: usize,
    b_stiffness: usize,
    order: Option<&[usize]>,
) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    let m = Band::from_dense(mass, b_mass, order);
    let mut l = m.clone();
    if l.factor().is_err() {
        return Err(spectrum::not_positive_definite(mass));
    }
    let (mass_min, mass_max) = if n <= spectrum::EXACT_MAX_DOF {
        spectrum::exact(mass)?
    } else {
        spectrum::estimate(
            n,
            |x, y| m.mul_vec(x, y),
            |x, y| {
                y.copy_from_slice(x);
                l.solve_lower(y, 0);
                l.solve_upper(y);
            },
        )
    };
    drop(m);
    let mut c = crate::linalg::tiled_from_fn(n, n, |i, j| stiffness[(p(order, i), p(order, j))]);
    l.solve_lower_columns(c.as_mut(), |j| j.saturating_sub(b_stiffness));
    transpose_in_place(&mut c);
    l.solve_lower_columns(c.as_mut(), |_| 0);
    symmetrise(&mut c);
    let (values, mut y) = eigen_unit(c, WHAT)?;
    l.solve_upper_columns(y.as_mut());
    Ok(GeneralizedEigen {
        values,
        vectors: unpermute(y, order),
        mass_min_eigenvalue: mass_min,
        mass_max_eigenvalue: mass_max,
        scaled_mass_condition: None,
        mass_factor: None,
    })
}

/// The exact diagonal scaling and ordering of the graded reduction:
/// M̃ = P S M S Pᵀ, K̃ = P S K S Pᵀ, φ = S Pᵀ φ̃.
pub enum Scaling<'a> {
    /// M̃ = M.
    None,
    /// s_i (powers of two) and the order (new k is old `order[k]`).
    Graded { s: &'a [f64], order: &'a [usize] },
}

/// Dense reduction with faer's blocked Cholesky and triangular solves, of
/// the pencil scaled by `scaling`; `scaled_mass_condition` is κ(M̃) when
/// graded.
///
/// # Errors
/// [`NumericError::MassNotPositiveDefinite`], or the eigensolver's.
pub fn dense(mass: &Matrix, stiffness: &Matrix, scaling: &Scaling<'_>) -> Result<GeneralizedEigen> {
    let n = mass.dim();
    let (s, order) = match *scaling {
        Scaling::None => (None, None),
        Scaling::Graded { s, order } => (Some(s), Some(order)),
    };
    let at = |a: &Matrix, i: usize, j: usize| {
        let (pi, pj) = (p(order, i), p(order, j));
        match s {
            Some(s) => s[pi] * a[(pi, pj)] * s[pj],
            None => a[(pi, pj)],
        }
    };
    let exact = if n <= spectrum::EXACT_MAX_DOF {
        Some(spectrum::exact(mass)?)
    } else {
        None
    };
    let mut l =
        crate::linalg::tiled_from_fn(n, n, |i, j| if i >= j { at(mass, i, j) } else { 0.0 });
    if !spectrum::cholesky_in_place(&mut l) {
        return Err(match exact {
            Some((min_eigenvalue, _)) => {
                NumericError::MassNotPositiveDefinite { min_eigenvalue }.into()
            }
            None => spectrum::not_positive_definite(mass),
        });
    }
    let (mass_min, mass_max) = match exact {
        Some(e) => e,
        None => spectrum::estimate(
            n,
            |x, y| y.copy_from_slice(&mass.mul_vec(x)),
            |x, y| {
                // M⁻¹ = S Pᵀ M̃⁻¹ P S.
                for k in 0..n {
                    y[k] = x[p(order, k)] * s.map_or(1.0, |s| s[p(order, k)]);
                }
                spectrum::solve_factor(&l, y);
                let z = y.to_vec();
                for k in 0..n {
                    y[p(order, k)] = z[k] * s.map_or(1.0, |s| s[p(order, k)]);
                }
            },
        ),
    };
    let scaled_mass_condition = match s {
        Some(_) => Some(spectrum::factor_condition(&l, |i, j| at(mass, i, j))?),
        None => None,
    };
    let mut c = crate::linalg::tiled_from_fn(n, n, |i, j| at(stiffness, i, j));
    l.solve_lower_triangular_in_place(c.as_mut());
    transpose_in_place(&mut c);
    l.solve_lower_triangular_in_place(c.as_mut());
    symmetrise(&mut c);
    let what = match scaling {
        Scaling::None => WHAT,
        Scaling::Graded { .. } => "the scaled reduced stiffness matrix L̃⁻¹K̃L̃⁻ᵀ",
    };
    let (values, mut y) = eigen_unit(c, what)?;
    l.transpose().solve_upper_triangular_in_place(y.as_mut());
    // M's factor, for the certificate, when it is M's own (not M̃'s).
    let mass_factor = match s {
        None => Some(l),
        Some(_) => None,
    };
    if let Some(s) = s {
        for j in 0..n {
            let col = column(&mut y, j);
            for (k, v) in col.iter_mut().enumerate() {
                *v *= s[p(order, k)];
            }
        }
    }
    Ok(GeneralizedEigen {
        values,
        vectors: unpermute(y, order),
        mass_min_eigenvalue: mass_min,
        mass_max_eigenvalue: mass_max,
        scaled_mass_condition,
        mass_factor,
    })
}

/// Eigenpairs of C after scaling it in place by the exact power of two that
/// puts max|c_ij| in [1, 2); C is consumed (freed before the caller's
/// back-transformation).
fn eigen_unit(mut c: Mat<f64>, what: &'static str) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = c.nrows();
    let top = (0..n).fold(0.0f64, |m, j| {
        column(&mut c, j)[j..].iter().fold(m, |m, v| m.max(v.abs()))
    });
    let e = binary_exponent(top).map_or(0, |e| e.clamp(-1000, 1000));
    if e != 0 {
        for j in 0..n {
            column(&mut c, j)
                .iter_mut()
                .for_each(|v| *v = ldexp(*v, -e));
        }
    }
    let (mut values, y) =
        crate::linalg::symmetric_eigen(&c).map_err(|err| NumericError::Eigensolver {
            what,
            source: err.into(),
        })?;
    drop(c);
    values.iter_mut().for_each(|v| *v = ldexp(*v, e));
    Ok((values, y))
}

/// Column j of a faer matrix as a slice (faer columns are contiguous).
pub(super) fn column(m: &mut Mat<f64>, j: usize) -> &mut [f64] {
    m.col_mut(j)
        .try_as_col_major_mut()
        .expect("faer columns are contiguous")
        .as_slice_mut()
}

/// Side of the square tiles of [`transpose_in_place`] and [`symmetrise`]
/// (two 32 × 32 tiles of f64 fit in L1).
const TILE: usize = 32;

/// f(a_ij, a_ji) for every pair i > j, tile by tile (the column-major
/// access to a_ji stays within a tile).
fn pairs(a: &mut Mat<f64>, f: impl Fn(&mut f64, &mut f64)) {
    let n = a.nrows();
    for jb in (0..n).step_by(TILE) {
        for ib in (jb..n).step_by(TILE) {
            for j in jb..(jb + TILE).min(n) {
                for i in ib.max(j + 1)..(ib + TILE).min(n) {
                    let (mut x, mut y) = (a[(i, j)], a[(j, i)]);
                    f(&mut x, &mut y);
                    a[(i, j)] = x;
                    a[(j, i)] = y;
                }
            }
        }
    }
}

/// A := Aᵀ in place (square).
fn transpose_in_place(a: &mut Mat<f64>) {
    pairs(a, std::mem::swap);
}

/// A := (A + Aᵀ)/2 in place.
fn symmetrise(a: &mut Mat<f64>) {
    pairs(a, |x, y| {
        let v = 0.5 * (*x + *y);
        *x = v;
        *y = v;
    });
}

/// Rows of `y` back in the original order: row `order[k]` of the result is
/// row k of `y` (in place, one column of scratch).
fn unpermute(mut y: Mat<f64>, order: Option<&[usize]>) -> Mat<f64> {
    if let Some(order) = order {
        let mut scratch = vec![0.0; y.nrows()];
        for j in 0..y.ncols() {
            let col = column(&mut y, j);
            scratch.copy_from_slice(col);
            for (k, &o) in order.iter().enumerate() {
                col[o] = scratch[k];
            }
        }
    }
    y
}
