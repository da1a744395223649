//! ∂λᵢ/∂p of the undamped pencil K φ = λ M φ, for distinct and for
//! repeated (or nearly repeated) eigenvalues.
//!
//! ```text
//! distinct λᵢ:   ∂λᵢ/∂p = φᵢᵀ(∂K/∂p − λᵢ ∂M/∂p)φᵢ                (φᵢᵀMφᵢ = 1)
//! cluster c:     R = Φ_cᵀ(∂K/∂p − λ̄ ∂M/∂p)Φ_c   (s × s, λ̄ the cluster's mean)
//!                ∂λ/∂p along +p = eigenvalues of R, ascending, to the modes in order
//! ```
//!
//! A cluster is a run of adjacent modes linked by
//! [`crate::rules::in_sensitivity_cluster`]. Differentiating
//! (K − λM)φ = 0 gives φᵢᵀ(K′ − λM′)φⱼ = λ′δᵢⱼ only in a basis of the
//! cluster's subspace that diagonalises R, which the eigensolver has no
//! reason to return: the directional derivatives are R's eigenvalues μ₁ ≤ … ≤ μ_s
//! (Lancaster 1964; Seyranian, Lund & Olhoff 1994). λ(p + h) ≈ λ̄ + hμ
//! for h > 0 keeps the modes' ascending order, so μₐ is the right derivative
//! (p increasing) of the a-th mode of the cluster; for h < 0 the order
//! reverses, so an eigenvalue of a cluster whose μ differ is not
//! differentiable in the two-sided sense, and the result says so
//! ([`EigenvalueState::Cluster`]). Units: rad²/s² per SI unit of p.

use super::terms::Terms;
use crate::linalg::small::jacobi_eigenvalues;
use crate::model::MatrixRole;
use crate::rules::in_sensitivity_cluster;
use serde::Serialize;

/// ∂λ/∂p of one mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EigenvalueDerivative {
    /// The mode, 1-based.
    pub mode: usize,
    /// ∂λ/∂p, rad²/s² per SI unit of p (the right derivative in a cluster).
    pub derivative: f64,
    /// Distinct, or one of a cluster.
    pub state: EigenvalueState,
}

/// Whether an eigenvalue is distinct or one of a cluster.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
#[serde(tag = "state", rename_all = "kebab-case")]
pub enum EigenvalueState {
    /// A distinct eigenvalue: the two-sided derivative.
    Distinct,
    /// One of a cluster of modes (1-based, ascending) under the rule
    /// [`crate::rules::in_sensitivity_cluster`]: the derivative is the
    /// directional one along +p (module doc). It is also the two-sided
    /// derivative when the cluster's directional derivatives coincide
    /// (`split` false).
    Cluster {
        /// The cluster's modes, 1-based.
        modes: Vec<usize>,
        /// Whether the directional derivatives differ (the cluster splits
        /// as p moves, so the ordered eigenvalues have a kink).
        split: bool,
    },
}

/// The runs of adjacent modes of `eigenvalues` (ascending) that the cluster
/// rule links, as index ranges [lo, hi).
pub(crate) fn clusters(eigenvalues: &[f64]) -> Vec<std::ops::Range<usize>> {
    let mut out = Vec::new();
    let mut lo = 0;
    for i in 1..=eigenvalues.len() {
        if i == eigenvalues.len() || !in_sensitivity_cluster(eigenvalues[i - 1], eigenvalues[i]) {
            out.push(lo..i);
            lo = i;
        }
    }
    out
}

/// ∂λ/∂p of every mode (module doc): `eigenvalues` ascending (rad²/s²),
/// `shapes` mass-normalised, `numbers` the modes' 1-based indices.
pub(crate) fn eigenvalue_derivatives(
    eigenvalues: &[f64],
    shapes: &[&[f64]],
    numbers: &[usize],
    t: &Terms,
) -> Vec<EigenvalueDerivative> {
    let all = vec![true; eigenvalues.len()];
    eigenvalue_derivatives_of(eigenvalues, shapes, numbers, t, &all)
        .into_iter()
        .map(|d| d.expect("every mode asked for"))
        .collect()
}

/// [`eigenvalue_derivatives`] of the modes `needed` marks (by position),
/// with the whole cluster of each (its derivatives need every member);
/// `None` for a mode of a cluster no needed mode is in. The derivatives
/// given are [`eigenvalue_derivatives`]'s, bit for bit.
pub(crate) fn eigenvalue_derivatives_of(
    eigenvalues: &[f64],
    shapes: &[&[f64]],
    numbers: &[usize],
    t: &Terms,
    needed: &[bool],
) -> Vec<Option<EigenvalueDerivative>> {
    let mut out = Vec::with_capacity(eigenvalues.len());
    for c in clusters(eigenvalues) {
        let s = c.len();
        if !needed[c.clone()].iter().any(|&x| x) {
            out.extend(c.map(|_| None));
            continue;
        }
        if s == 1 {
            let (i, phi) = (c.start, shapes[c.start]);
            let d = t.quad(MatrixRole::Stiffness, phi, phi)
                - eigenvalues[i] * t.quad(MatrixRole::Mass, phi, phi);
            out.push(Some(EigenvalueDerivative {
                mode: numbers[i],
                derivative: d,
                state: EigenvalueState::Distinct,
            }));
            continue;
        }
        let mean = eigenvalues[c.clone()].iter().sum::<f64>() / s as f64;
        let mut r = vec![0.0; s * s];
        for a in 0..s {
            for b in a..s {
                let (x, y) = (shapes[c.start + a], shapes[c.start + b]);
                let v = t.quad(MatrixRole::Stiffness, x, y) - mean * t.quad(MatrixRole::Mass, x, y);
                let w = if a == b {
                    v
                } else {
                    // Symmetrised: the triplets are summed as stored.
                    let u =
                        t.quad(MatrixRole::Stiffness, y, x) - mean * t.quad(MatrixRole::Mass, y, x);
                    0.5 * (v + u)
                };
                r[a * s + b] = w;
                r[b * s + a] = w;
            }
        }
        let scale = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let mut mu = vec![0.0; s];
        // Jacobi converges on any small symmetric matrix; a failure leaves
        // the diagonal, the derivatives in the solver's basis.
        let _ = jacobi_eigenvalues(&mut r, s, &mut mu);
        let split = mu[s - 1] - mu[0] > 64.0 * f64::EPSILON * s as f64 * scale;
        let modes: Vec<usize> = numbers[c.clone()].to_vec();
        for (a, m) in mu.into_iter().enumerate() {
            out.push(Some(EigenvalueDerivative {
                mode: numbers[c.start + a],
                derivative: m,
                state: EigenvalueState::Cluster {
                    modes: modes.clone(),
                    split,
                },
            }));
        }
    }
    out
}
