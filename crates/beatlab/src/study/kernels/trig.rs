//! Branch-free arctangent and sine/cosine on the short ranges the 3 × 3
//! closed form needs, written so that a loop over map cells vectorises
//! (libm's `atan2` and `sin_cos` are opaque calls that keep it scalar).
//!
//! ```text
//! atan(y/w), 0 ≤ y ≤ w:  y > tan(π/8)·w ⇒ atan(y/w) = π/4 + atan u,  u = (y − w)/(y + w);
//!                      atan u = u + u·z·q(z),  z = u² ≤ tan²(π/8),  q of degree 10,
//! sin x = x + x·z·s(z),  cos x = 1 + z·c(z),  z = x² ≤ (π/3)²,  s of degree 6, c of 7.
//! ```
//!
//! The coefficients are least-squares fits on Chebyshev nodes in 50-digit
//! arithmetic (`tools/trig_coefficients.py` prints them with their errors):
//! the approximation errors are 7e-18 (arctangent), 1.2e-17 (sine) and
//! 2.7e-18 (cosine) relative — about half the terms of the Taylor series for
//! the same accuracy. The polynomials are summed by Estrin's scheme (powers
//! z², z⁴, z⁸ and pairwise sums), whose dependency chain is much shorter
//! than Horner's: a row of cells is latency-bound otherwise. What remains is
//! rounding: the tests measure at most 2 ulp against libm over the whole
//! ranges. Outside them the results are not meant to be accurate.

use std::f64::consts::FRAC_PI_4;

/// q(z) of the arctangent (module docs).
const ATAN_Q: [f64; 11] = [
    -0.3333333333333333,
    0.19999999999995652,
    -0.1428571428469138,
    0.11111111017100327,
    -0.0909090464769568,
    0.07692184699371778,
    -0.06664531369805009,
    0.05858311810501153,
    -0.05086254885823143,
    0.039253696320618564,
    -0.01920252926841228,
];

/// s(z) of the sine (module docs).
const SIN_S: [f64; 7] = [
    -0.16666666666666666,
    0.008333333333333276,
    -0.00019841269841185469,
    2.755731917780168e-06,
    -2.5052096344313274e-08,
    1.6057431560085375e-10,
    -7.539993124327618e-13,
];

/// c(z) of the cosine (module docs).
const COS_C: [f64; 8] = [
    -0.5,
    0.041666666666666664,
    -0.0013888888888888668,
    2.48015873014266e-05,
    -2.7557319166389135e-07,
    2.087674577543965e-09,
    -1.1469535853977563e-11,
    4.711434414289913e-14,
];

/// tan(π/8) = √2 − 1 (only a switch point: its rounding does not matter).
const TAN_PI_8: f64 = std::f64::consts::SQRT_2 - 1.0;

/// atan(y/w) for 0 ≤ y ≤ w, w > 0, rad (≤ 2 ulp; see the module docs),
/// with one division: the reduced argument (y − w)/(y + w) is divided
/// directly rather than from t = y/w.
#[inline(always)]
pub(crate) fn atan_ratio(y: f64, w: f64) -> f64 {
    let reduce = y > TAN_PI_8 * w;
    let (num, den) = if reduce { (y - w, y + w) } else { (y, w) };
    let u = num / den;
    let z = u * u;
    let (z2, c) = (z * z, &ATAN_Q);
    let (z4, pair) = (z2 * z2, |i: usize| c[i] + c[i + 1] * z);
    let z8 = z4 * z4;
    // q(z) by Estrin's scheme: pairs, then pairs of pairs.
    let q = (pair(0) + pair(2) * z2) + (pair(4) + pair(6) * z2) * z4 + (pair(8) + c[10] * z2) * z8;
    let a = u + (u * z) * q;
    if reduce {
        FRAC_PI_4 + a
    } else {
        a
    }
}

/// (sin x, cos x) for 0 ≤ x ≤ π/3 (≤ 2 ulp; see the module docs).
#[inline(always)]
pub(crate) fn sin_cos_third(x: f64) -> (f64, f64) {
    let z = x * x;
    let (z2, z4) = (z * z, z * z * z * z);
    let (s, c) = (&SIN_S, &COS_C);
    // s(z) and c(z) by Estrin's scheme.
    let ps = (s[0] + s[1] * z) + (s[2] + s[3] * z) * z2 + ((s[4] + s[5] * z) + s[6] * z2) * z4;
    let pc = (c[0] + c[1] * z)
        + (c[2] + c[3] * z) * z2
        + ((c[4] + c[5] * z) + (c[6] + c[7] * z) * z2) * z4;
    (x + (x * z) * ps, 1.0 + z * pc)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place of `want`.
    fn ulps(got: f64, want: f64) -> f64 {
        let ulp = if want == 0.0 {
            f64::from_bits(1)
        } else {
            let e = want.abs().log2().floor();
            2f64.powf(e - 52.0)
        };
        (got - want).abs() / ulp
    }

    #[test]
    fn arctangent_is_within_two_ulp_of_libm_on_the_unit_interval() {
        let mut worst = 0.0f64;
        for i in 0..=200_000 {
            let t = i as f64 / 200_000.0;
            worst = worst.max(ulps(atan_ratio(t, 1.0), t.atan()));
            // As a ratio y/w with w in [1, 2], as the closed form uses it.
            let w = 1.0 + t;
            worst = worst.max(ulps(atan_ratio(t * w, w), (t * w / w).atan()));
        }
        // Near the switch point and the ends.
        for t in [0.0, 1e-300, 1e-8, TAN_PI_8, TAN_PI_8.next_up(), 1.0] {
            worst = worst.max(ulps(atan_ratio(t, 1.0), t.atan()));
        }
        eprintln!("atan worst {worst} ulp");
        assert!(worst <= 2.0, "atan: {worst} ulp");
    }

    #[test]
    fn sine_and_cosine_are_within_two_ulp_of_libm_up_to_a_third_of_pi() {
        let third = std::f64::consts::FRAC_PI_3;
        let (mut ws, mut wc) = (0.0f64, 0.0f64);
        for i in 0..=200_000 {
            let x = third * i as f64 / 200_000.0;
            let (s, c) = sin_cos_third(x);
            let (s0, c0) = x.sin_cos();
            ws = ws.max(ulps(s, s0));
            wc = wc.max(ulps(c, c0));
        }
        eprintln!("sin {ws} cos {wc} ulp");
        assert!(ws <= 2.0 && wc <= 2.0, "sin {ws} ulp, cos {wc} ulp");
        assert_eq!(sin_cos_third(0.0), (0.0, 1.0));
    }
}
