//! Eigenvalues of small symmetric matrices by cyclic Jacobi rotations.
//!
//! Rotation (p, q) with θ = (a_qq − a_pp)/(2a_pq), t = sgn θ/(|θ| + √(θ² + 1)),
//! c = 1/√(t² + 1), s = t·c annihilates a_pq. Threshold strategy of
//! Rutishauser: in the first three sweeps only entries above 0.2·Σ|a_pq|/n²
//! are rotated; later, entries negligible next to both diagonal entries are
//! set to zero. The iteration has converged when the off-diagonal part is
//! exactly 0, which takes 3–6 sweeps in practice (quadratic convergence);
//! after [`JACOBI_MAX_SWEEPS`] it gives up and says so ([`NotConverged`]) rather
//! than return the diagonal of a matrix that is not yet diagonal.

use std::fmt;

/// Largest n for which the callers use Jacobi; larger matrices go to faer
/// (faster from n ≈ 7; why 12, see the module doc of [`super`]).
pub const JACOBI_MAX_DOF: usize = 12;

/// Largest n for which the modal analysis's reduced eigenproblem (values
/// and vectors, [`crate::linalg::symmetric_eigen`]) takes [`jacobi_eigen`]
/// rather than faer: the measured crossover (bench/README.md, "Small dense
/// eigenvalues"): 0.17 µs against 2.1 µs at n = 2, 7.5 µs against 11.4 µs
/// at n = 6, 19 µs against 16 µs at n = 8.
pub const JACOBI_VECTORS_MAX_DOF: usize = 6;

/// Sweeps before giving up.
pub const JACOBI_MAX_SWEEPS: usize = 64;

/// Jacobi did not reach a diagonal matrix within [`JACOBI_MAX_SWEEPS`] sweeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NotConverged {
    /// Sweeps made.
    pub sweeps: usize,
    /// Σ|a_pq| (p < q) left.
    pub off_diagonal: f64,
}

impl fmt::Display for NotConverged {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Jacobi eigenvalue iteration did not converge in {} sweeps (off-diagonal sum {:.3e} left)",
            self.sweeps, self.off_diagonal
        )
    }
}

impl std::error::Error for NotConverged {}

/// Σ|a_pq| over p < q.
fn off_diagonal(a: &[f64], n: usize) -> f64 {
    let mut off = 0.0;
    for p in 0..n {
        for q in p + 1..n {
            off += a[p * n + q].abs();
        }
    }
    off
}

/// Eigenvalues (ascending, into `out[..n]`) of the symmetric n × n `a`
/// (row-major, destroyed: left diagonal).
///
/// Non-finite entries propagate to the eigenvalues (the callers' checks
/// refuse them).
///
/// # Errors
/// [`NotConverged`] when the off-diagonal part is not 0 after
/// [`JACOBI_MAX_SWEEPS`] sweeps; `out` is then filled with the diagonal as
/// it stands.
pub fn jacobi_eigenvalues(a: &mut [f64], n: usize, out: &mut [f64]) -> Result<(), NotConverged> {
    jacobi_sweeps(a, n, out, JACOBI_MAX_SWEEPS)
}

/// [`jacobi_eigenvalues`] with at most `max_sweeps` sweeps.
pub fn jacobi_sweeps(
    a: &mut [f64],
    n: usize,
    out: &mut [f64],
    max_sweeps: usize,
) -> Result<(), NotConverged> {
    let result = sweeps(a, n, max_sweeps, None);
    for i in 0..n {
        out[i] = a[i * n + i];
    }
    out[..n].sort_by(f64::total_cmp);
    result
}

/// Eigenvalues (ascending, into `values[..n]`) and orthonormal eigenvectors
/// (column j of the row-major `vectors`, n × n, belongs to `values[j]`) of
/// the symmetric `a` (destroyed). The rotations are those of
/// [`jacobi_eigenvalues`] (same eigenvalues, bit for bit), accumulated as
/// V ← V·J(p, q, θ) from V = I; `work` (length ≥ n²) is scratch.
///
/// # Errors
/// As [`jacobi_eigenvalues`].
pub fn jacobi_eigen(
    a: &mut [f64],
    n: usize,
    values: &mut [f64],
    vectors: &mut [f64],
    work: &mut [f64],
) -> Result<(), NotConverged> {
    let v = &mut work[..n * n];
    v.fill(0.0);
    for i in 0..n {
        v[i * n + i] = 1.0;
    }
    let result = sweeps(a, n, JACOBI_MAX_SWEEPS, Some(&mut *v));
    for c in 0..n {
        values[c] = a[c * n + c];
    }
    vectors[..n * n].copy_from_slice(v);
    // Insertion sort of the pairs by eigenvalue (columns move with values).
    for c in 1..n {
        let mut j = c;
        while j > 0 && values[j - 1].total_cmp(&values[j]).is_gt() {
            values.swap(j - 1, j);
            for r in 0..n {
                vectors.swap(r * n + j - 1, r * n + j);
            }
            j -= 1;
        }
    }
    result
}

/// Cyclic sweeps on `a` until it is diagonal, rotating `v` (V ← V·J) too.
fn sweeps(
    a: &mut [f64],
    n: usize,
    max_sweeps: usize,
    mut v: Option<&mut [f64]>,
) -> Result<(), NotConverged> {
    let mut converged = false;
    for sweep in 0..max_sweeps {
        let off = off_diagonal(a, n);
        if off == 0.0 {
            converged = true;
            break;
        }
        let thresh = if sweep < 3 {
            0.2 * off / (n * n) as f64
        } else {
            0.0
        };
        for p in 0..n {
            for q in p + 1..n {
                if let Some((s, tau)) = rotate(a, n, p, q, sweep, thresh) {
                    if let Some(v) = v.as_deref_mut() {
                        for r in 0..n {
                            let (vrp, vrq) = (v[r * n + p], v[r * n + q]);
                            v[r * n + p] = vrp - s * (vrq + tau * vrp);
                            v[r * n + q] = vrq + s * (vrp - tau * vrq);
                        }
                    }
                }
            }
        }
    }
    let off = off_diagonal(a, n);
    if converged || off == 0.0 {
        Ok(())
    } else {
        Err(NotConverged {
            sweeps: max_sweeps,
            off_diagonal: off,
        })
    }
}

/// One Jacobi rotation annihilating a_pq (or skipping it); returns the
/// rotation's (s, τ = s/(1 + c)) when it rotated.
#[inline(always)]
fn rotate(
    a: &mut [f64],
    n: usize,
    p: usize,
    q: usize,
    sweep: usize,
    thresh: f64,
) -> Option<(f64, f64)> {
    let apq = a[p * n + q];
    let g = 100.0 * apq.abs();
    let (app, aqq) = (a[p * n + p], a[q * n + q]);
    if sweep > 3 && app.abs() + g == app.abs() && aqq.abs() + g == aqq.abs() {
        a[p * n + q] = 0.0;
        a[q * n + p] = 0.0;
        return None;
    }
    if apq.abs() <= thresh || apq == 0.0 {
        return None;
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
    Some((s, tau))
}

/// Smallest and largest eigenvalue of the symmetric `a` (destroyed), by
/// Jacobi for n ≤ [`JACOBI_MAX_DOF`] and faer beyond; `out` (length ≥ n)
/// receives all eigenvalues, ascending.
///
/// # Errors
/// [`NotConverged`] when the eigenvalue iteration (Jacobi or faer's) fails.
pub fn extreme_eigenvalues(
    a: &mut [f64],
    n: usize,
    out: &mut [f64],
) -> Result<(f64, f64), NotConverged> {
    let ev = &mut out[..n];
    if n <= JACOBI_MAX_DOF {
        jacobi_eigenvalues(a, n, ev)?;
    } else {
        let m = faer::Mat::from_fn(n, n, |i, j| a[i * n + j]);
        match m.self_adjoint_eigenvalues(faer::Side::Lower) {
            Ok(v) => ev.copy_from_slice(&v),
            Err(_) => {
                return Err(NotConverged {
                    sweeps: 0,
                    off_diagonal: off_diagonal(a, n),
                })
            }
        }
    }
    Ok((ev[0], ev[n - 1]))
}
