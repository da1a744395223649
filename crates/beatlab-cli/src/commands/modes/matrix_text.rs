//! The text of M and K in `beatlab modes`: the units of their entries (by
//! the coordinates' kinds: kg and N/m between lengths, kg·m² and N·m/rad
//! between angles, kg·m and N/rad between a length and an angle), the
//! upper-triangle coefficients a_ij, c_ij and the matrices.

use crate::format::g;
use beatlab::facade::{Matrix, ModalResult};
use std::fmt::Write;

/// The units of M's and K's entries: kg and N/m between lengths, kg·m²
/// and N·m/rad between angles, kg·m and N/rad between one of each.
pub fn coefficient_units(r: &ModalResult) -> (String, String) {
    use beatlab::facade::CoordinateKind::{Angle, Length};
    let kinds: Vec<_> = (0..r.coordinates.len())
        .map(|i| r.coordinate_kind(i))
        .collect();
    match (kinds.contains(&Length), kinds.contains(&Angle)) {
        (_, false) => ("kg".into(), "N/m".into()),
        (false, true) => ("kg·m²".into(), "N·m/rad".into()),
        (true, true) => {
            let angles: Vec<&str> = r
                .coordinates
                .iter()
                .zip(&kinds)
                .filter(|(_, k)| **k == Angle)
                .map(|(q, _)| q.as_str())
                .collect();
            let which = format!(
                "for 0, 1, 2 angles among i, j; angles: {}",
                angles.join(", ")
            );
            (
                format!("kg, kg·m, kg·m² {which}"),
                format!("N/m, N/rad, N·m/rad {which}"),
            )
        }
    }
}

/// Upper-triangle coefficients; for n > 3 the zero off-diagonal ones are omitted.
pub fn coefficients(s: &mut dyn Write, letter: &str, m: &Matrix) {
    let n = m.dim();
    let mut parts = Vec::new();
    for i in 0..n {
        for j in i..n {
            if n > 3 && i != j && m[(i, j)] == 0.0 {
                continue;
            }
            parts.push(format!("{letter}{}{} = {}", i + 1, j + 1, g(m[(i, j)], 12)));
        }
    }
    if n > 3 {
        parts.push("(others 0)".into());
    }
    for chunk in parts.chunks(4) {
        let _ = writeln!(s, "  {}", chunk.join("   "));
    }
}

/// The matrix as rows of right-aligned numbers.
pub fn matrix(s: &mut dyn Write, m: &Matrix) {
    let cells: Vec<Vec<String>> = m
        .to_rows()
        .iter()
        .map(|r| r.iter().map(|v| g(*v, 10)).collect())
        .collect();
    let width = cells
        .iter()
        .flatten()
        .map(|c| c.chars().count())
        .max()
        .unwrap_or(1);
    for row in cells {
        let row: Vec<String> = row.iter().map(|c| format!("{c:>width$}")).collect();
        let _ = writeln!(s, "  [ {} ]", row.join("  "));
    }
}
