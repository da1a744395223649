//! `beatlab modes --equations`: the linearised equations of motion
//! M x'' + C x' + K x = −(M_u u'' + C_u u' + K_u u) written out row by row,
//! as the paper's Eq. 6 (M x'' + K x = 0 for its undamped model without
//! inputs): the damping term when the model has viscous damping, the
//! prescribed motions u of its inputs on the right, and the loss factor η
//! of K(1 + iη) named (it acts in harmonic motion only).

use crate::format::g;
use beatlab::facade::{DenseSolution, ModalResult};
use std::fmt::Write;

/// The equations, symbolic (a_ij, d_ij, c_ij, for up to 9 coordinates) and
/// with the numbers (`d`: the dense solve of `r`); x is the displacement
/// from the equilibrium q* when the model is written as energies.
pub fn render(r: &ModalResult, d: &DenseSolution) -> String {
    let mut s = String::new();
    let names = &r.coordinates;
    let n = names.len();
    let damped = d.damping_matrix.is_some();
    let about = match &d.equilibrium {
        Some(q) => format!(", x = q − q* about the equilibrium q* ({q})"),
        None => String::new(),
    };
    let lhs = if damped {
        "M x'' + C x' + K x"
    } else {
        "M x'' + K x"
    };
    let rhs = if d.input_coupling.is_some() {
        "−(M_u u'' + C_u u' + K_u u)"
    } else {
        "0"
    };
    let source = if damped || d.input_coupling.is_some() {
        "Eq. 6 with damping and inputs"
    } else {
        "Eq. 6"
    };
    let _ = writeln!(
        s,
        "\nlinearised equations of motion {lhs} = {rhs} ({source}; x'' = d²x/dt²{about})"
    );
    if let Some(u) = &d.input_coupling {
        let _ = writeln!(
            s,
            "  u: the prescribed motions of the inputs {}",
            u.inputs.join(", ")
        );
    }
    if d.loss_factor != 0.0 {
        let _ = writeln!(
            s,
            "  in harmonic motion K becomes K(1 + iη), loss factor η = {}",
            g(d.loss_factor, 6)
        );
    }
    if n <= 9 {
        for i in 0..n {
            let mut terms = Vec::new();
            let index = |j: usize| (i.min(j) + 1, i.max(j) + 1);
            for (j, q) in names.iter().enumerate() {
                let (a, b) = index(j);
                terms.push(format!("a{a}{b}·{q}''"));
            }
            if damped {
                for (j, q) in names.iter().enumerate() {
                    let (a, b) = index(j);
                    terms.push(format!("d{a}{b}·{q}'"));
                }
            }
            for (j, q) in names.iter().enumerate() {
                let (a, b) = index(j);
                terms.push(format!("c{a}{b}·{q}"));
            }
            let _ = writeln!(s, "  {} = {}", terms.join(" + "), symbolic_rhs(d, i));
        }
        if damped {
            let _ = writeln!(
                s,
                "with the coefficients above and d_ij the entries of C (N·s/m), in the rows below:"
            );
        } else {
            let _ = writeln!(s, "with the coefficients above:");
        }
    }
    for i in 0..n {
        let mut lhs: Vec<(f64, String)> = Vec::new();
        lhs.extend((0..n).map(|j| (d.mass_matrix[(i, j)], format!("{}''", names[j]))));
        if let Some(c) = &d.damping_matrix {
            lhs.extend((0..n).map(|j| (c[(i, j)], format!("{}'", names[j]))));
        }
        lhs.extend((0..n).map(|j| (d.stiffness_matrix[(i, j)], names[j].clone())));
        let mut rhs: Vec<(f64, String)> = Vec::new();
        if let Some(u) = &d.input_coupling {
            let r = u.inputs.len();
            for (k, name) in u.inputs.iter().enumerate() {
                let at = i * r + k;
                rhs.push((-u.mass[at], format!("{name}''")));
                rhs.push((-u.damping[at], format!("{name}'")));
                rhs.push((-u.stiffness[at], name.clone()));
            }
        }
        let _ = writeln!(s, "  {} = {}", sum(&lhs), sum(&rhs));
    }
    s
}

/// The right-hand side of symbolic row `i`: row i of the input terms when
/// an input acts on it, else 0.
fn symbolic_rhs(d: &DenseSolution, i: usize) -> String {
    let Some(u) = &d.input_coupling else {
        return "0".to_string();
    };
    let r = u.inputs.len();
    let acts = (i * r..(i + 1) * r)
        .any(|at| u.mass[at] != 0.0 || u.damping[at] != 0.0 || u.stiffness[at] != 0.0);
    if acts {
        format!("−(M_u u'' + C_u u' + K_u u)[{}]", i + 1)
    } else {
        "0".to_string()
    }
}

/// Σ v·q over the nonzero terms, signs written out (`2·x1'' − 3·x2`); 0
/// when every term is zero.
fn sum(terms: &[(f64, String)]) -> String {
    let mut line = String::new();
    for (v, q) in terms.iter().filter(|(v, _)| *v != 0.0) {
        let magnitude = g(v.abs(), 12);
        if line.is_empty() {
            let sign = if *v < 0.0 { "−" } else { "" };
            let _ = write!(line, "{sign}{magnitude}·{q}");
        } else {
            let sign = if *v < 0.0 { "−" } else { "+" };
            let _ = write!(line, " {sign} {magnitude}·{q}");
        }
    }
    if line.is_empty() {
        line.push('0');
    }
    line
}
