//! Eigenvalues of small pencils K φ = λ M φ at every grid point, without
//! allocating: the engine of maps and of the coalescence search.
//!
//! General path (any n): M = L Lᵀ (Cholesky), C = L⁻¹ K L⁻ᵀ (two triangular
//! solves, symmetrised), eigenvalues of C by cyclic Jacobi rotations — the
//! method is backward stable (absolute error a small multiple of ε‖C‖) and
//! needs no workspace beyond C, which is why it is hand-written here: faer's
//! dense eigensolver allocates and is built for large matrices, and for
//! n ≤ [`JACOBI_MAX_DOF`] its fixed cost per call is most of the work. Larger
//! models use faer. κ(M) comes from the Jacobi eigenvalues of M.
//!
//! For n = 3 the closed form of [`super::sym3`] is tried first; it declines
//! (and Jacobi runs) wherever it would be less accurate.
//!
//! Fast path (n = 2): the closed form of [`CharacteristicPolynomial`], the
//! same formula `modes` cross-checks its solver with.
//!
//! Both apply the rules of [`crate::modal`]: κ(M) ≤ [`MASS_CONDITION_LIMIT`];
//! |λ| ≤ τ₀ = 64·n·ε·‖K‖_F/λ_min(M) is a rigid-body zero; λ < −τ₀ is an error.
//! Units: λ = k² = ω² in rad²/s².

use crate::error::{Error, Result};
use crate::modal::{CharacteristicPolynomial, MASS_CONDITION_LIMIT};

/// Largest n solved by the Jacobi kernel; larger pencils go to faer.
pub const JACOBI_MAX_DOF: usize = 12;

/// A reusable solver for pencils of one size.
#[derive(Debug, Clone)]
pub(crate) struct Pencil {
    n: usize,
    l: Vec<f64>,
    x: Vec<f64>,
    c: Vec<f64>,
    mass_min: f64,
    mass_known: bool,
}

impl Pencil {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            l: vec![0.0; n * n],
            x: vec![0.0; n * n],
            c: vec![0.0; n * n],
            mass_min: 0.0,
            mass_known: false,
        }
    }

    /// Factors M (row-major) and checks it: positive definite, κ(M) ≤ 1e12.
    ///
    /// # Errors
    /// [`Error::MassNotPositiveDefinite`], [`Error::IllConditioned`].
    pub(crate) fn set_mass(&mut self, m: &[f64]) -> Result<()> {
        let n = self.n;
        self.c.copy_from_slice(m);
        let (lo, hi) = extreme_eigenvalues(&mut self.c, n, &mut self.x);
        if !cholesky(m, n, &mut self.l) || lo <= 0.0 {
            return Err(Error::MassNotPositiveDefinite { min_eigenvalue: lo });
        }
        let condition = hi / lo;
        if condition > MASS_CONDITION_LIMIT {
            return Err(Error::IllConditioned {
                condition,
                limit: MASS_CONDITION_LIMIT,
            });
        }
        self.mass_min = lo;
        self.mass_known = true;
        Ok(())
    }

    /// λ_min(M) of the matrix last given to [`Pencil::set_mass`], kg.
    pub(crate) fn mass_min(&self) -> f64 {
        self.mass_min
    }

    /// L⁻¹ (row-major, lower triangular) of the matrix last given to [`Pencil::set_mass`].
    pub(crate) fn cholesky_inverse(&self) -> Vec<f64> {
        let n = self.n;
        let mut inv = vec![0.0; n * n];
        for c in 0..n {
            for i in c..n {
                let mut s = if i == c { 1.0 } else { 0.0 };
                for p in c..i {
                    s -= self.l[i * n + p] * inv[p * n + c];
                }
                inv[i * n + c] = s / self.l[i * n + i];
            }
        }
        inv
    }

    /// Eigenvalues of (K, M) ascending into `out` (length n), with M the
    /// matrix last given to [`Pencil::set_mass`].
    ///
    /// # Errors
    /// [`Error::NegativeEigenvalue`], [`Error::Solver`] (n > [`JACOBI_MAX_DOF`] only).
    pub(crate) fn eigenvalues(&mut self, k: &[f64], out: &mut [f64]) -> Result<()> {
        debug_assert!(self.mass_known);
        let n = self.n;
        // X = L⁻¹ K, then C = L⁻¹ Xᵀ = L⁻¹ K L⁻ᵀ.
        for j in 0..n {
            for i in 0..n {
                let mut s = k[i * n + j];
                for p in 0..i {
                    s -= self.l[i * n + p] * self.x[p * n + j];
                }
                self.x[i * n + j] = s / self.l[i * n + i];
            }
        }
        for j in 0..n {
            for i in 0..n {
                let mut s = self.x[j * n + i];
                for p in 0..i {
                    s -= self.l[i * n + p] * self.c[p * n + j];
                }
                self.c[i * n + j] = s / self.l[i * n + i];
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                let v = 0.5 * (self.c[i * n + j] + self.c[j * n + i]);
                self.c[i * n + j] = v;
                self.c[j * n + i] = v;
            }
        }
        if let Some(ev) = (n == 3)
            .then(|| super::sym3::eigenvalues(&self.c))
            .flatten()
        {
            out.copy_from_slice(&ev);
        } else if n <= JACOBI_MAX_DOF {
            jacobi_eigenvalues(&mut self.c, n, out);
        } else {
            let c = faer::Mat::from_fn(n, n, |i, j| self.c[i * n + j]);
            let ev = c
                .self_adjoint_eigenvalues(faer::Side::Lower)
                .map_err(|e| Error::Solver {
                    message: format!("{e:?}"),
                })?;
            out.copy_from_slice(&ev);
        }
        let tol = zero_tolerance(n, k, self.mass_min);
        clean_eigenvalues(out, tol)
    }
}

/// The two eigenvalues of a 2 × 2 pencil by the closed form (fast path),
/// with the checks of the general path; `mass_checked` skips the checks of M
/// when it was validated before.
///
/// # Errors
/// [`Error::MassNotPositiveDefinite`], [`Error::IllConditioned`], [`Error::NegativeEigenvalue`].
#[inline]
pub(crate) fn closed_form(m: &[f64], k: &[f64], mass_min: Option<f64>) -> Result<[f64; 2]> {
    let mass_min = match mass_min {
        Some(v) => v,
        None => check_mass_2x2(m)?,
    };
    let p =
        CharacteristicPolynomial::new([[m[0], m[1]], [m[2], m[3]]], [[k[0], k[1]], [k[2], k[3]]]);
    let mut out = p.roots;
    let tol = zero_tolerance(2, k, mass_min);
    clean_eigenvalues(&mut out, tol)?;
    Ok(out)
}

/// Checks a 2 × 2 mass matrix (positive definite, κ ≤ 1e12); returns λ_min(M).
///
/// # Errors
/// [`Error::MassNotPositiveDefinite`], [`Error::IllConditioned`].
pub(crate) fn check_mass_2x2(m: &[f64]) -> Result<f64> {
    let (a, b, d) = (m[0], m[1], m[3]);
    let half_tr = 0.5 * (a + d);
    let r = (0.25 * (a - d) * (a - d) + b * b).sqrt();
    let hi = half_tr + r;
    // λ_lo = det/λ_hi avoids cancellation.
    let lo = if hi > 0.0 {
        (a * d - b * b) / hi
    } else {
        half_tr - r
    };
    if !(lo > 0.0 && a > 0.0) {
        return Err(Error::MassNotPositiveDefinite { min_eigenvalue: lo });
    }
    let condition = hi / lo;
    if condition > MASS_CONDITION_LIMIT {
        return Err(Error::IllConditioned {
            condition,
            limit: MASS_CONDITION_LIMIT,
        });
    }
    Ok(lo)
}

fn zero_tolerance(n: usize, k: &[f64], mass_min: f64) -> f64 {
    let norm = k.iter().map(|v| v * v).sum::<f64>().sqrt();
    64.0 * n as f64 * f64::EPSILON * norm / mass_min
}

pub(crate) fn clean_eigenvalues(out: &mut [f64], tol: f64) -> Result<()> {
    for (i, v) in out.iter_mut().enumerate() {
        if *v < -tol || v.is_nan() {
            return Err(Error::NegativeEigenvalue {
                index: i + 1,
                eigenvalue: *v,
                tolerance: tol,
            });
        }
        if v.abs() <= tol {
            *v = 0.0;
        }
    }
    Ok(())
}

/// Lower Cholesky factor of the symmetric n × n `a` into `l`; false if `a`
/// is not positive definite.
fn cholesky(a: &[f64], n: usize, l: &mut [f64]) -> bool {
    l.fill(0.0);
    for j in 0..n {
        let mut d = a[j * n + j];
        for p in 0..j {
            d -= l[j * n + p] * l[j * n + p];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        l[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for p in 0..j {
                s -= l[i * n + p] * l[j * n + p];
            }
            l[i * n + j] = s / d;
        }
    }
    true
}

/// Smallest and largest eigenvalue of the symmetric `a` (destroyed).
fn extreme_eigenvalues(a: &mut [f64], n: usize, out: &mut [f64]) -> (f64, f64) {
    let ev = &mut out[..n];
    if n <= JACOBI_MAX_DOF {
        jacobi_eigenvalues(a, n, ev);
    } else {
        let m = faer::Mat::from_fn(n, n, |i, j| a[i * n + j]);
        match m.self_adjoint_eigenvalues(faer::Side::Lower) {
            Ok(v) => ev.copy_from_slice(&v),
            Err(_) => return (f64::NAN, f64::NAN),
        }
    }
    (ev[0], ev[n - 1])
}

/// Eigenvalues (ascending, into `out`) of the symmetric n × n `a`
/// (row-major, destroyed) by cyclic Jacobi rotations.
///
/// Rotation (p, q) with θ = (a_qq − a_pp)/(2a_pq), t = sgn θ/(|θ| + √(θ² + 1)),
/// c = 1/√(t² + 1), s = t·c annihilates a_pq. Threshold strategy of
/// Rutishauser: in the first three sweeps only entries above 0.2·Σ|a_pq|/n²
/// are rotated; later, entries negligible next to both diagonal entries are
/// set to zero. The iteration ends when the off-diagonal part is exactly 0.
pub(crate) fn jacobi_eigenvalues(a: &mut [f64], n: usize, out: &mut [f64]) {
    for sweep in 0..64 {
        let mut off = 0.0;
        for p in 0..n {
            for q in p + 1..n {
                off += a[p * n + q].abs();
            }
        }
        if off == 0.0 {
            break;
        }
        let thresh = if sweep < 3 {
            0.2 * off / (n * n) as f64
        } else {
            0.0
        };
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                let g = 100.0 * apq.abs();
                let (app, aqq) = (a[p * n + p], a[q * n + q]);
                if sweep > 3 && app.abs() + g == app.abs() && aqq.abs() + g == aqq.abs() {
                    a[p * n + q] = 0.0;
                    a[q * n + p] = 0.0;
                    continue;
                }
                if apq.abs() <= thresh || apq == 0.0 {
                    continue;
                }
                let h = aqq - app;
                let t = if h.abs() + g == h.abs() {
                    apq / h
                } else {
                    let theta = 0.5 * h / apq;
                    let t = 1.0 / (theta.abs() + (theta * theta + 1.0).sqrt());
                    if theta < 0.0 {
                        -t
                    } else {
                        t
                    }
                };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                let tau = s / (1.0 + c);
                a[p * n + p] = app - t * apq;
                a[q * n + q] = aqq + t * apq;
                a[p * n + q] = 0.0;
                a[q * n + p] = 0.0;
                for r in 0..n {
                    if r == p || r == q {
                        continue;
                    }
                    let arp = a[r * n + p];
                    let arq = a[r * n + q];
                    let new_rp = arp - s * (arq + tau * arp);
                    let new_rq = arq + s * (arp - tau * arq);
                    a[r * n + p] = new_rp;
                    a[p * n + r] = new_rp;
                    a[r * n + q] = new_rq;
                    a[q * n + r] = new_rq;
                }
            }
        }
    }
    for i in 0..n {
        out[i] = a[i * n + i];
    }
    out[..n].sort_by(f64::total_cmp);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::Matrix;
    use crate::modal::ModalAnalysis;

    /// splitmix64 in [-1, 1).
    fn rng(state: &mut u64) -> f64 {
        *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = *state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }

    fn spd(state: &mut u64, n: usize, shift: f64) -> Vec<f64> {
        let b: Vec<f64> = (0..n * n).map(|_| rng(state)).collect();
        let mut m = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                m[i * n + j] = (0..n).map(|p| b[i * n + p] * b[j * n + p]).sum::<f64>();
            }
            m[i * n + i] += shift;
        }
        m
    }

    #[test]
    fn agrees_with_the_modal_solver() {
        let mut st = 7u64;
        for n in [2usize, 3, 4, 7, 13] {
            for _ in 0..20 {
                let m = spd(&mut st, n, 0.5);
                let k = spd(&mut st, n, 0.0);
                let mut pencil = Pencil::new(n);
                pencil.set_mass(&m).unwrap();
                let mut ev = vec![0.0; n];
                pencil.eigenvalues(&k, &mut ev).unwrap();
                let rows = |a: &[f64]| {
                    Matrix::from_rows(&a.chunks(n).map(|r| r.to_vec()).collect::<Vec<_>>())
                };
                let reference = ModalAnalysis::from_matrices(&rows(&m), &rows(&k)).unwrap();
                let top = reference.modes[n - 1].eigenvalue;
                for (a, b) in ev.iter().zip(&reference.modes) {
                    assert!(
                        (a - b.eigenvalue).abs() <= 1e-13 * top,
                        "n={n}: {a} vs {}",
                        b.eigenvalue
                    );
                }
                if n == 2 {
                    let cf = closed_form(&m, &k, None).unwrap();
                    for (a, b) in cf.iter().zip(&ev) {
                        assert!((a - b).abs() <= 1e-13 * top, "{a} vs {b}");
                    }
                }
            }
        }
    }

    #[test]
    fn refuses_bad_pencils() {
        let mut p = Pencil::new(2);
        let e = p.set_mass(&[1.0, 2.0, 2.0, 1.0]).unwrap_err();
        assert!(matches!(e, Error::MassNotPositiveDefinite { .. }), "{e}");
        assert!(matches!(
            p.set_mass(&[1.0, 0.0, 0.0, 1e-13]),
            Err(Error::IllConditioned { .. })
        ));
        p.set_mass(&[1.0, 0.0, 0.0, 1.0]).unwrap();
        let mut ev = [0.0; 2];
        let e = p.eigenvalues(&[1.0, 2.0, 2.0, 1.0], &mut ev).unwrap_err();
        assert!(
            matches!(e, Error::NegativeEigenvalue { index: 1, .. }),
            "{e}"
        );
        assert!(closed_form(&[1.0, 0.0, 0.0, 1.0], &[1.0, 2.0, 2.0, 1.0], None).is_err());
        assert!(closed_form(&[1.0, 2.0, 2.0, 1.0], &[1.0, 0.0, 0.0, 1.0], None).is_err());
        // A rigid-body mode is a clean zero.
        p.eigenvalues(&[1.0, -1.0, -1.0, 1.0], &mut ev).unwrap();
        assert_eq!(ev, [0.0, 2.0]);
    }
}
