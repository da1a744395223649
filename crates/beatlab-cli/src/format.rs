//! Number formatting for text output: [`g`] (the library's one rule for
//! numbers as text, `beatlab::facade::text::g`) and the CLI's compositions of it.

pub use beatlab::facade::text::g;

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
pub fn residual_and_orthogonality(
    s: &mut dyn std::fmt::Write,
    residual_max: f64,
    orthogonality_max: f64,
) {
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
