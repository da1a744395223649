//! The 2-DOF characteristic polynomial, Eqs. (10)–(11) of the paper.
//!
//! With M = [[a11, a12], [a12, a22]] and K = [[c11, c12], [c12, c22]],
//! det(K − k² M) = 0 expands to
//!
//! ```text
//! A k⁴ − B k² + C = 0,   A = a11·a22 − a12²            (kg²)
//!                         B = a11·c22 + a22·c11 − 2·a12·c12   (kg·N/m)
//!                         C = c11·c22 − c12²            (N²/m²)
//! ```
//!
//! (The paper prints A = a11·c22 − a12², a typo: its own value A = 48 is
//! a11·a22 − a12² = 14·6 − 6².) The roots k²₁,₂ = (B ∓ √Δ)/(2A) use the
//! discriminant in the form
//!
//! ```text
//! Δ = B² − 4AC = (a11·c22 − a22·c11)² + 4·(a11·c12 − a12·c11)·(a22·c12 − a12·c22),
//! ```
//!
//! whose terms all vanish together when K = λM (coincident frequencies), so
//! Δ keeps its accuracy near coalescence; the larger root is q/A with
//! q = (B + √Δ)/2 and the smaller C/q (no cancellation).

use serde::Serialize;

/// A, B, C of Eq. (11) and the two roots k² (rad²/s²).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CharacteristicPolynomial {
    /// A = det M, kg².
    #[serde(rename = "A")]
    pub a: f64,
    /// B = a11c22 + a22c11 − 2a12c12, kg·N/m.
    #[serde(rename = "B")]
    pub b: f64,
    /// C = det K, N²/m².
    #[serde(rename = "C")]
    pub c: f64,
    /// Δ = B² − 4AC (≥ 0 for a symmetric-definite pencil; clamped at 0).
    pub discriminant: f64,
    /// k²₁ ≤ k²₂, rad²/s².
    pub roots: [f64; 2],
}

impl CharacteristicPolynomial {
    /// From the entries of M and K (2 × 2, symmetric).
    #[inline]
    pub fn new(m: [[f64; 2]; 2], k: [[f64; 2]; 2]) -> Self {
        let (a11, a12, a22) = (m[0][0], m[0][1], m[1][1]);
        let (c11, c12, c22) = (k[0][0], k[0][1], k[1][1]);
        let a = a11 * a22 - a12 * a12;
        let b = a11 * c22 + a22 * c11 - 2.0 * a12 * c12;
        let c = c11 * c22 - c12 * c12;
        let d1 = a11 * c22 - a22 * c11;
        let disc = (d1 * d1 + 4.0 * (a11 * c12 - a12 * c11) * (a22 * c12 - a12 * c22)).max(0.0);
        let q = 0.5 * (b + disc.sqrt());
        let roots = if q > 0.0 { [c / q, q / a] } else { [0.0, 0.0] };
        Self {
            a,
            b,
            c,
            discriminant: disc,
            roots,
        }
    }
}
