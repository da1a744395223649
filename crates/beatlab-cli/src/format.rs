//! Number formatting for text output.

/// `v` with `sig` significant digits, trailing zeros trimmed, exponent form
/// for very large or small magnitudes (like C's `%g`).
pub fn g(v: f64, sig: usize) -> String {
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "∞".into()
        } else {
            "-∞".into()
        };
    }
    let exp = v.abs().log10().floor() as i32;
    if exp < -4 || exp >= sig as i32 {
        let s = format!("{:.*e}", sig.saturating_sub(1), v);
        let (mant, e) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{}", trim(mant), e);
    }
    let decimals = (sig as i32 - 1 - exp).max(0) as usize;
    trim(&format!("{v:.decimals$}"))
}

fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// A vector as `[a, b, c]` with `sig` digits.
pub fn vec(v: &[f64], sig: usize) -> String {
    format!(
        "[{}]",
        v.iter().map(|x| g(*x, sig)).collect::<Vec<_>>().join(", ")
    )
}

/// An optional value, `—` when absent.
pub fn opt(v: Option<f64>, sig: usize, none: &str) -> String {
    v.map_or_else(|| none.to_string(), |x| g(x, sig))
}

/// The two self-check lines every modal report prints: the largest
/// backward error and the M-orthogonality, each to 3 digits.
pub fn residual_and_orthogonality(s: &mut String, residual_max: f64, orthogonality_max: f64) {
    use std::fmt::Write;
    let _ = writeln!(
        s,
        "  residual max ‖Kφ − k²Mφ‖/((‖K‖ + k²‖M‖)‖φ‖) = {}",
        g(residual_max, 3)
    );
    let _ = writeln!(
        s,
        "  orthogonality max |ΦᵀMΦ − I|              = {}",
        g(orthogonality_max, 3)
    );
}

#[cfg(test)]
mod tests {
    use super::g;

    #[test]
    fn general_format() {
        assert_eq!(g(14.0, 6), "14");
        assert_eq!(g(347.888951297, 9), "347.888951");
        assert_eq!(g(21_500_000.0, 9), "21500000");
        assert_eq!(g(1.2345e-17, 3), "1.23e-17");
        assert_eq!(g(-0.5, 4), "-0.5");
        assert_eq!(g(f64::INFINITY, 4), "∞");
    }
}
