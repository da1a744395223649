//! The rules of one map cell — the bottom of the map engine, which every
//! other part of it (kernels, engine, grid, coalescence) applies.
//!
//! From the two lowest eigenvalues k²₁ ≤ k²₂ (rad²/s²) of a cell, a map
//! holds one [`Quantity`]:
//!
//! ```text
//! beat-period   T_b = 2π/|ω₂ − ω₁|  (s; +∞ when degenerate)
//! omega1        ω₁                   (rad/s)
//! omega2        ω₂                   (rad/s)
//! separation    ω₂ − ω₁              (rad/s; 0 when degenerate)
//! ```
//!
//! with ω₂ − ω₁ = (k²₂ − k²₁)/(ω₁ + ω₂) and the degenerate rule of
//! [`crate::modal::is_degenerate`] (ω₂ − ω₁ ≤ 1e-9·ω₂), exactly as `modes`
//! applies them ([`BeatPeriod::from_eigenvalues`]). Each cell also carries its
//! squared relative gap ((ω₂ − ω₁)/ω₂)² ([`crate::modal::relative_gap`]),
//! exactly 0 where degenerate: only its order and its zeros matter (the
//! coalescence seeds are its local minima), and the n = 2 kernel then needs
//! no square root for it. The zero-eigenvalue tolerance of a cell is that of
//! [`crate::rules`].

use crate::modal::{relative_gap, BeatPeriod};
use serde::Serialize;

/// What a map holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Quantity {
    /// T_b = 2π/|ω₂ − ω₁|, s.
    BeatPeriod,
    /// ω₁, rad/s.
    Omega1,
    /// ω₂, rad/s.
    Omega2,
    /// ω₂ − ω₁, rad/s.
    Separation,
}

impl Quantity {
    /// Every quantity.
    pub const ALL: [Self; 4] = [
        Self::BeatPeriod,
        Self::Omega1,
        Self::Omega2,
        Self::Separation,
    ];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::BeatPeriod => "beat-period",
            Self::Omega1 => "omega1",
            Self::Omega2 => "omega2",
            Self::Separation => "separation",
        }
    }

    /// Its SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::BeatPeriod => "s",
            _ => "rad/s",
        }
    }
}

/// (value of `q`, squared relative gap ((ω₂ − ω₁)/ω₂)² — exactly 0 when
/// degenerate) from the two lowest eigenvalues k²₁ ≤ k²₂ (rad²/s²), with the
/// rules of [`BeatPeriod::from_eigenvalues`].
#[inline(always)]
pub(crate) fn cell_value(q: Quantity, ev: [f64; 2]) -> (f64, f64) {
    let b = BeatPeriod::from_eigenvalues([1, 2], ev[0], ev[1]);
    let gap = if b.degenerate {
        0.0
    } else {
        relative_gap(ev[0], ev[1])
    };
    let gap = gap * gap;
    let value = match q {
        Quantity::BeatPeriod => b.beat_period_s.unwrap_or(f64::INFINITY),
        Quantity::Omega1 => ev[0].sqrt(),
        Quantity::Omega2 => ev[1].sqrt(),
        Quantity::Separation if b.degenerate => 0.0,
        Quantity::Separation => b.omega_difference_rad_s,
    };
    (value, gap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn cell_values_are_the_closed_forms() {
        // ω = 10 and 11 rad/s: T_b = 2π s, Δω = 1 rad/s, gap² = 1/121.
        let ev = [100.0, 121.0];
        let want = [2.0 * PI, 10.0, 11.0, 1.0];
        for (q, w) in Quantity::ALL.into_iter().zip(want) {
            let (v, g) = cell_value(q, ev);
            assert!((v - w).abs() <= 4.0 * f64::EPSILON * w, "{q:?}: {v} vs {w}");
            assert!((g - 1.0 / 121.0).abs() <= 4.0 * f64::EPSILON / 121.0);
        }
        // Coincident: T_b = ∞, separation 0, gap exactly 0.
        assert_eq!(
            cell_value(Quantity::BeatPeriod, [4.0, 4.0]),
            (f64::INFINITY, 0.0)
        );
        assert_eq!(cell_value(Quantity::Separation, [4.0, 4.0]), (0.0, 0.0));
    }
}
