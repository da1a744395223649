//! Branch-free arctangent and sine/cosine on the short ranges the 3 × 3
//! closed form needs, written so that a loop over map cells vectorises
//! (libm's `atan2` and `sin_cos` are opaque calls that keep it scalar).
//!
//! ```text
//! atan(y/w), 0 ≤ y ≤ w:  y > tan(π/8)·w ⇒ atan(y/w) = π/4 + atan u,  u = (y − w)/(y + w);
//!                      atan u = u·Σ_{k=0}^{19} (−z)ᵏ/(2k+1),  z = u²,
//! sin x, cos x,  0 ≤ x ≤ π/3:  Taylor series to x¹⁹ and x²⁰.
//! ```
//!
//! The series are summed by Estrin's scheme (powers z², z⁴, z⁸, z¹⁶ and
//! pairwise sums), whose dependency chain is about a quarter of Horner's:
//! a row of cells is latency-bound otherwise.
//!
//! With |u| ≤ tan(π/8) ≈ 0.414 the first omitted term of the arctangent
//! series is below 1.2e-17 relative; on [0, π/3] those of sine and cosine
//! are below 1e-19. What remains is rounding: the tests measure at most
//! 2 ulp against libm over the whole ranges. Outside them the results are
//! not meant to be accurate.

use std::f64::consts::FRAC_PI_4;

/// (−1)ᵏ/(2k+1), k = 0 … 19.
const ATAN: [f64; 20] = {
    let mut c = [0.0; 20];
    let mut k = 0;
    while k < 20 {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        c[k] = sign / (2 * k + 1) as f64;
        k += 1;
    }
    c
};

/// (−1)ᵏ/(2k+1)! (sine) and (−1)ᵏ/(2k)! (cosine), k = 0 … 10.
const SIN_COS: ([f64; 11], [f64; 11]) = {
    let (mut s, mut c) = ([0.0; 11], [0.0; 11]);
    let mut fact = 1.0; // (2k)!
    let mut k = 0;
    while k < 11 {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        if k > 0 {
            fact *= ((2 * k - 1) * (2 * k)) as f64;
        }
        c[k] = sign / fact;
        s[k] = sign / (fact * (2 * k + 1) as f64);
        k += 1;
    }
    (s, c)
};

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
    let (z2, c) = (z * z, &ATAN);
    let (z4, pair) = (z2 * z2, |i: usize| c[i] + c[i + 1] * z);
    let (z8, z16) = (z4 * z4, z4 * z4 * z4 * z4);
    // q = Σ_{i=0}^{18} c[i+1]·zⁱ by Estrin's scheme (short dependency chains).
    let r0 = pair(1) + pair(3) * z2;
    let r1 = pair(5) + pair(7) * z2;
    let r2 = pair(9) + pair(11) * z2;
    let r3 = pair(13) + pair(15) * z2;
    let r4 = pair(17) + c[19] * z2;
    let q = (r0 + r1 * z4) + (r2 + r3 * z4) * z8 + r4 * z16;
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
    let (s, c) = (&SIN_COS.0, &SIN_COS.1);
    let z = x * x;
    let (z2, z4) = (z * z, z * z * z * z);
    let z8 = z4 * z4;
    // Σ_{k=1}^{10} t[k]·z^{k−1} by Estrin's scheme (short dependency chains).
    let series = |t: &[f64; 11]| {
        let pair = |i: usize| t[i] + t[i + 1] * z;
        (pair(1) + pair(3) * z2) + (pair(5) + pair(7) * z2) * z4 + pair(9) * z8
    };
    (x + (x * z) * series(s), 1.0 + z * series(c))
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
