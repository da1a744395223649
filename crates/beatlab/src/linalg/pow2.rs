//! Exact scaling by powers of two: the one definition of a double's binary
//! exponent and of x·2ᵏ, shared by the unit-size scaling before faer's
//! eigensolver ([`super::eigh`]) and the overflow-free dynamic stiffness of
//! [`crate::frf`].
//!
//! ```text
//! binary_exponent(x) = e  with 2^e ≤ |x| < 2^(e+1)   (normal x; None otherwise)
//! ldexp(x, k)        = x·2ᵏ                           (exact unless it leaves the normal range)
//! ```
//!
//! Multiplying by a power of two changes only the exponent field, so a
//! scaled computation rounds exactly as the unscaled one would, wherever
//! neither overflows nor underflows.

/// The e with 2^e ≤ |x| < 2^(e+1) for a normal `x`; `None` for zero,
/// subnormal, infinite or NaN `x`.
pub(crate) fn binary_exponent(x: f64) -> Option<i32> {
    // The biased exponent field of a normal binary64 number.
    x.is_normal()
        .then(|| ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023)
}

/// x·2ᵏ for any k (in steps of at most 2¹⁰⁰⁰, so that no factor overflows);
/// exact unless the result leaves the normal range.
pub(crate) fn ldexp(mut x: f64, mut k: i32) -> f64 {
    const STEP: i32 = 1000;
    let two = |e: i32| f64::from_bits(((e + 1023) as u64) << 52);
    while k > STEP {
        x *= two(STEP);
        k -= STEP;
    }
    while k < -STEP {
        x *= two(-STEP);
        k += STEP;
    }
    x * two(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponent_brackets_the_value() {
        for x in [
            1e-300,
            -3e-7,
            1.0,
            1.5,
            2.0,
            -7e11,
            1e300,
            f64::MIN_POSITIVE,
        ] {
            let e = binary_exponent(x).unwrap();
            let m = x.abs() / 2f64.powi(e);
            assert!((1.0..2.0).contains(&m), "{x}: {m}");
        }
        for x in [0.0, f64::from_bits(1), f64::INFINITY, f64::NAN] {
            assert_eq!(binary_exponent(x), None, "{x}");
        }
    }

    #[test]
    fn ldexp_is_exact_across_the_range() {
        assert_eq!(ldexp(1.0, -1074), f64::from_bits(1));
        assert_eq!(ldexp(3.0, 2000), f64::INFINITY);
        assert_eq!(ldexp(ldexp(1e-300, 1200), -1200), 1e-300);
        assert_eq!(ldexp(1.5, 10), 1536.0);
    }
}
