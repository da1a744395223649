//! `beatlab modes --equations`: the linearised equations of motion
//! M x'' + K x = 0 written out row by row, as the paper's Eq. 6.

use crate::format::g;
use beatlab::facade::{DenseSolution, ModalResult};
use std::fmt::Write;

/// The equations, symbolic (a_ij, c_ij, for up to 9 coordinates) and with
/// the numbers (`d`: the dense solve of `r`); x is the displacement from the equilibrium q* when the
/// model is written as energies.
pub fn render(r: &ModalResult, d: &DenseSolution) -> String {
    let mut s = String::new();
    let names = &r.coordinates;
    let n = names.len();
    let about = match &d.equilibrium {
        Some(q) => format!(", x = q − q* about the equilibrium q* ({q})"),
        None => String::new(),
    };
    let _ = writeln!(
        s,
        "\nlinearised equations of motion M x'' + K x = 0 (Eq. 6; x'' = d²x/dt²{about})"
    );
    if n <= 9 {
        for i in 0..n {
            let mut terms = Vec::new();
            for (j, q) in names.iter().enumerate() {
                let (a, b) = (i.min(j) + 1, i.max(j) + 1);
                terms.push(format!("a{a}{b}·{q}''"));
            }
            for (j, q) in names.iter().enumerate() {
                let (a, b) = (i.min(j) + 1, i.max(j) + 1);
                terms.push(format!("c{a}{b}·{q}"));
            }
            let _ = writeln!(s, "  {} = 0", terms.join(" + "));
        }
        let _ = writeln!(s, "with the coefficients above:");
    }
    for i in 0..n {
        let mut line = String::new();
        let mass = (0..n).map(|j| (d.mass_matrix[(i, j)], format!("{}''", names[j])));
        let stiffness = (0..n).map(|j| (d.stiffness_matrix[(i, j)], names[j].clone()));
        for (v, q) in mass.chain(stiffness).filter(|(v, _)| *v != 0.0) {
            let magnitude = g(v.abs(), 12);
            if line.is_empty() {
                let sign = if v < 0.0 { "−" } else { "" };
                let _ = write!(line, "{sign}{magnitude}·{q}");
            } else {
                let sign = if v < 0.0 { "−" } else { "+" };
                let _ = write!(line, " {sign} {magnitude}·{q}");
            }
        }
        if line.is_empty() {
            line.push('0');
        }
        let _ = writeln!(s, "  {line} = 0");
    }
    s
}
