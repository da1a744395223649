//! The one rule for numbers in messages: [`fmt_value`].
//!
//! ```text
//! x = 0 or 1e-4 ≤ |x| < 1e6   →  plain, shortest round-trip digits   0.0015, 2500, -3.25
//! otherwise (finite)          →  shortest round-trip scientific      1e308, 1.5e-7, -2.5e6
//! ±∞, NaN                     →  inf, -inf, NaN
//! ```
//!
//! "Shortest round-trip" is Rust's own `{}` / `{:e}` of an `f64`: the fewest
//! significant digits that read back as the same `f64`, so a message shows
//! exactly the value that was used (a user's `2500` is `2500`, never
//! `2.5e3` or `2500.0000000000005`) and is never longer than about 24
//! characters (where plain `{}` writes 1e308 with 309 digits).

use std::fmt;

/// Magnitudes from this on are written in scientific form.
const PLAIN_BELOW: f64 = 1e6;
/// Magnitudes below this (other than 0) are written in scientific form.
const PLAIN_FROM: f64 = 1e-4;

/// `x` as the module documentation says.
pub fn fmt_value(x: f64) -> String {
    Shown(x).to_string()
}

/// An `f64` that displays by [`fmt_value`]'s rule (for format strings).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x.is_nan() {
            f.write_str("NaN")
        } else if x.is_infinite() {
            f.write_str(if x > 0.0 { "inf" } else { "-inf" })
        } else if x == 0.0 || (PLAIN_FROM..PLAIN_BELOW).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fmt_value;

    #[test]
    fn plain_in_the_middle_scientific_at_the_ends() {
        let cases: [(f64, &str); 14] = [
            (0.0, "0"),
            (-0.0, "-0"),
            (2500.0, "2500"),
            (0.1, "0.1"),
            (1e-4, "0.0001"),
            (9.99e-5, "9.99e-5"),
            (999_999.5, "999999.5"),
            (1e6, "1e6"),
            (-2.5e6, "-2.5e6"),
            (1e308, "1e308"),
            (f64::MAX, "1.7976931348623157e308"),
            (5e-324, "5e-324"),
            (f64::INFINITY, "inf"),
            (f64::NAN, "NaN"),
        ];
        for (x, want) in cases {
            assert_eq!(fmt_value(x), want, "{x:e}");
        }
    }

    /// Every printed value reads back as the same f64 and is short.
    #[test]
    fn every_value_round_trips_in_at_most_24_characters() {
        let mut x = 3.7e-320_f64;
        while x.is_finite() {
            for v in [x, -x, x * 1.000_000_000_000_1] {
                let s = fmt_value(v);
                assert_eq!(s.parse::<f64>().unwrap(), v, "{s}");
                assert!(s.len() <= 24, "{s}");
            }
            x *= 7.3;
        }
    }
}
