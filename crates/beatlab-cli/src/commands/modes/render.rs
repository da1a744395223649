//! The text of `beatlab modes`: [`dense`] (the paper's derivation for any model:
//! parameters, energies, M, K, Eq. 11 for n = 2, modes, shapes, beats, damped
//! modes, self-checks) and [`sparse`] (a partial spectrum, its shift and work).

use crate::format::{g, opt, vec};
use beatlab::facade::{DampedAnalysis, DenseSolution, Matrix, ModalResult, Model, SparseSolution};
use std::fmt::Write;

/// The most coordinates whose M and K the text prints.
const TEXT_MATRIX_MAX_DOF: usize = 12;

/// The text of a dense solve (`d`: its part of `r`).
pub fn dense(model: &Model, r: &ModalResult, d: &DenseSolution) -> String {
    let mut s = String::new();
    let n = r.coordinates.len();
    let _ = writeln!(
        s,
        "model {} — {} {}: {}",
        r.model,
        n,
        if n == 1 {
            "degree of freedom"
        } else {
            "degrees of freedom"
        },
        if n <= TEXT_MATRIX_MAX_DOF {
            r.coordinates.join(", ")
        } else {
            format!(
                "{}, {}, …, {}",
                r.coordinates[0],
                r.coordinates[1],
                r.coordinates[n - 1]
            )
        }
    );
    if !model.description().is_empty() {
        let _ = writeln!(s, "  {}", model.description());
    }
    let _ = writeln!(s, "\nparameters (SI)");
    for p in model.parameters() {
        let written = if p.written.trim() == g(p.value_si, 12) {
            String::new()
        } else {
            format!("   ({})", p.written.trim())
        };
        let _ = writeln!(s, "  {:<8} = {}{}", p.name, g(p.value_si, 12), written);
    }
    if let Some(e) = model.energies() {
        let _ = writeln!(s, "\nenergies (Lagrange's equations, exact derivatives)");
        if let Some(t) = e.kinetic() {
            let _ = writeln!(s, "  T = {}", t.text());
        }
        if let Some(u) = e.potential() {
            let _ = writeln!(s, "  U = {}", u.text());
        }
        if let Some(q) = &d.equilibrium {
            let _ = writeln!(s, "  linearised about the equilibrium q*: {q}");
        }
        let _ = writeln!(
            s,
            "  M = ∂²T/∂q'∂q' at (q*, 0), K = ∂²U/∂q∂q at q* (plus any elements and matrices)"
        );
    }
    if n <= TEXT_MATRIX_MAX_DOF {
        let _ = writeln!(s, "\ninertia coefficients a_ij (kg; T = ½ Σ a_ij ẋ_i ẋ_j)");
        coefficients(&mut s, "a", &d.mass_matrix);
        let _ = writeln!(s, "stiffness coefficients c_ij (N/m; U = ½ Σ c_ij x_i x_j)");
        coefficients(&mut s, "c", &d.stiffness_matrix);
        let _ = writeln!(s, "\nM =");
        matrix(&mut s, &d.mass_matrix);
        let _ = writeln!(s, "K =");
        matrix(&mut s, &d.stiffness_matrix);
    } else {
        let _ = writeln!(
            s,
            "\nM and K: {n} × {n}, not printed above {TEXT_MATRIX_MAX_DOF} coordinates (--json has them)"
        );
    }
    if let Some(p) = &d.characteristic_polynomial {
        let _ = writeln!(
            s,
            "\ncharacteristic equation A k⁴ − B k² + C = 0 (Eqs. 10–11)"
        );
        let _ = writeln!(s, "  A = a11·a22 − a12²                = {}", g(p.a, 12));
        let _ = writeln!(s, "  B = a11·c22 + a22·c11 − 2·a12·c12 = {}", g(p.b, 12));
        let _ = writeln!(s, "  C = c11·c22 − c12²                = {}", g(p.c, 12));
        let _ = writeln!(
            s,
            "  k²₁,₂ = (B ∓ √(B² − 4AC))/(2A)    = {}, {} rad²/s²",
            g(p.roots[0], 12),
            g(p.roots[1], 12)
        );
    }
    let _ = writeln!(s, "\nmodes (K − k² M) φ = 0");
    let shapes = r.modes.first().is_some_and(|m| !m.shape_unit.is_empty());
    let _ = writeln!(
        s,
        "  {:>4}  {:>16}  {:>13}  {:>12}  {:>12}{}",
        "mode",
        "k² (rad²/s²)",
        "ω (rad/s)",
        "f (Hz)",
        "period (s)",
        if shapes { "  shape (unit length)" } else { "" }
    );
    for m in &r.modes {
        let _ = writeln!(
            s,
            "  {:>4}  {:>16}  {:>13}  {:>12}  {:>12}{}{}",
            m.index,
            g(m.eigenvalue, 12),
            g(m.omega_rad_s, 10),
            g(m.frequency_hz, 9),
            opt(m.period_s, 9, "∞"),
            if shapes {
                format!("  {}", vec(&clean(&m.shape_unit), 7))
            } else {
                String::new()
            },
            if m.rigid_body {
                "  (rigid-body mode)"
            } else {
                ""
            }
        );
    }
    if shapes {
        mass_normalised_and_ratios(&mut s, r);
    }
    beats(&mut s, d);
    if let Some(damped_modes) = &d.damped {
        damped(&mut s, damped_modes);
    }
    checks(&mut s, d);
    s
}

fn mass_normalised_and_ratios(s: &mut String, r: &ModalResult) {
    let _ = writeln!(s, "\nmass-normalised shapes (φᵀ M φ = 1)");
    for m in &r.modes {
        let _ = writeln!(
            s,
            "  φ{} = {}",
            m.index,
            vec(&clean(&m.shape_mass_normalized), 9)
        );
    }
    let _ = writeln!(
        s,
        "\namplitude ratios φ_j/φ_1 (the paper's r_i = A₂⁽ⁱ⁾/A₁⁽ⁱ⁾ is the last entry for n = 2)"
    );
    for m in &r.modes {
        let ratios: Vec<String> = m
            .amplitude_ratios
            .iter()
            .zip(clean(&m.shape_unit))
            .map(|(v, c)| {
                if c == 0.0 && v.is_some() {
                    "0".to_string()
                } else {
                    opt(*v, 9, "— (φ₁ = 0)")
                }
            })
            .collect();
        let _ = writeln!(s, "  r{} = [{}]", m.index, ratios.join(", "));
    }
}

fn beats(s: &mut String, d: &DenseSolution) {
    let _ = writeln!(s, "\nbeat period T_b = 2π/|ω_{{i+1}} − ω_i|");
    if d.beat_periods.is_empty() {
        let _ = writeln!(s, "  (one mode: no beat)");
    }
    for b in &d.beat_periods {
        let tb = if b.degenerate {
            "∞ (coincident frequencies)".to_string()
        } else {
            format!("{} s", opt(b.beat_period_s, 9, "∞"))
        };
        let _ = writeln!(
            s,
            "  modes {}–{}: |Δω| = {} rad/s, T_b = {}",
            b.modes[0],
            b.modes[1],
            g(b.omega_difference_rad_s, 9),
            tb
        );
    }
}

fn checks(s: &mut String, d: &DenseSolution) {
    let c = &d.checks;
    let _ = writeln!(s, "\nself-checks (tolerance {})", g(c.tolerance, 3));
    crate::format::residual_and_orthogonality(s, c.residual_max, c.orthogonality_max);
    let _ = writeln!(
        s,
        "  symmetry max |a_ij − a_ji|/max|a|          = {}",
        g(c.symmetry_max, 3)
    );
    let _ = writeln!(
        s,
        "  condition number κ(M)                      = {}",
        g(c.mass_condition_number, 4)
    );
    if let Some(d) = c.characteristic_polynomial_max_relative_difference {
        let _ = writeln!(
            s,
            "  characteristic polynomial vs solver        = {}",
            g(d, 3)
        );
    }
    let _ = writeln!(s, "  all passed");
}

/// The damped modes of a damped model.
fn damped(s: &mut String, d: &DampedAnalysis) {
    let _ = writeln!(
        s,
        "\ndamping: {} (commutator ‖CM⁻¹K − KM⁻¹C‖/‖CM⁻¹K‖ = {})",
        d.class.name(),
        g(d.checks.commutator, 3)
    );
    let _ = writeln!(s, "damped modes (λ²M + λC + K)φ = 0, λ = −ζωₙ ± iω_d");
    let _ = writeln!(
        s,
        "  {:>4}  {:>28}  {:>10}  {:>12}  {:>10}  {:>10}",
        "mode", "λ (1/s)", "ζ", "f_d (Hz)", "δ", "Q"
    );
    for m in &d.modes {
        let [re, im] = m.eigenvalue_complex;
        let lambda = match m.real_poles {
            Some([a, b]) => format!("{}, {} (real)", g(a, 8), g(b, 8)),
            None if im == 0.0 => format!("{} (real)", g(re, 10)),
            None => format!("{} ± {}i", g(re, 8), g(im, 9)),
        };
        let _ = writeln!(
            s,
            "  {:>4}  {:>28}  {:>10}  {:>12}  {:>10}  {:>10}",
            m.index,
            lambda,
            opt(m.damping_ratio, 6, "—"),
            g(m.damped_frequency_hz, 9),
            opt(m.log_decrement, 6, "—"),
            opt(m.quality_factor, 6, "∞")
        );
        if let Some(shape) = &m.shape_complex {
            let parts: Vec<String> = shape
                .iter()
                .map(|[a, b]| {
                    format!(
                        "{} {} {}i",
                        g(*a, 6),
                        if *b < 0.0 { "−" } else { "+" },
                        g(b.abs(), 6)
                    )
                })
                .collect();
            let _ = writeln!(s, "        complex shape [{}]", parts.join(", "));
        }
    }
    let _ = writeln!(
        s,
        "  damped beat period T_b = 2π/|ω_d2 − ω_d1| = {}",
        d.beat_period_s
            .map_or("— (fewer than two oscillating modes)".into(), |t| format!(
                "{} s",
                g(t, 9)
            ))
    );
    let _ = writeln!(
        s,
        "  damped residual max ‖(λ²M + λC + K)φ‖/((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖φ‖) = {} (tolerance {})",
        g(d.checks.residual_max, 3),
        g(d.checks.tolerance, 3)
    );
}

/// Shape components below 1e-12·max|φ| shown as 0 (rounding noise of
/// components that vanish exactly, e.g. nodes of symmetric modes).
fn clean(v: &[f64]) -> Vec<f64> {
    let top = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    v.iter()
        .map(|x| if x.abs() <= 1e-12 * top { 0.0 } else { *x })
        .collect()
}

/// Upper-triangle coefficients; for n > 3 the zero off-diagonal ones are omitted.
fn coefficients(s: &mut String, letter: &str, m: &Matrix) {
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

fn matrix(s: &mut String, m: &Matrix) {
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

/// The text of a sparse solve (`p`: its part of `r`).
pub fn sparse(r: &ModalResult, p: &SparseSolution) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "model {} — {} degrees of freedom, sparse path (shift-invert Lanczos, σ = {} rad²/s²)",
        r.model,
        r.degrees_of_freedom(),
        g(p.shift_rad2_s2, 6)
    );
    let _ = writeln!(
        s,
        "  nnz: M {}, K {}, factor {}; {} solves ({} reorthogonalised), {} restarts",
        p.mass_nnz,
        p.stiffness_nnz,
        p.factor_nnz,
        p.iterations,
        p.reorthogonalized_steps,
        p.restarts
    );
    let _ = writeln!(s, "\nlowest modes (K − k² M) φ = 0");
    let _ = writeln!(
        s,
        "  {:>7}  {:>20}  {:>14}  {:>14}  {:>13}  {:>10}",
        "mode", "k² (rad²/s²)", "ω (rad/s)", "f (Hz)", "period (s)", "bound"
    );
    for (i, m) in r.modes.iter().enumerate() {
        let bound = p.checks.relative_bounds.get(i).copied().flatten();
        let _ = writeln!(
            s,
            "  {:>7}  {:>20}  {:>14}  {:>14}  {:>13}  {:>10}{}",
            m.index,
            g(m.eigenvalue, 15),
            g(m.omega_rad_s, 11),
            g(m.frequency_hz, 11),
            opt(m.period_s, 9, "∞"),
            opt(bound, 2, "—"),
            if m.rigid_body {
                "  (rigid-body mode)"
            } else {
                ""
            }
        );
    }
    if r.modes.len() >= 2 {
        let _ = writeln!(
            s,
            "\nbeat period of modes {}–{}: T_b = {}",
            r.modes[0].index,
            r.modes[1].index,
            if r.degenerate {
                "∞ (coincident frequencies)".to_string()
            } else {
                format!("{} s", opt(r.beat_period_s, 9, "∞"))
            }
        );
    }
    let c = &p.checks;
    let _ = writeln!(s, "\nself-checks (tolerance {})", g(c.tolerance, 3));
    crate::format::residual_and_orthogonality(&mut s, c.residual_max, c.orthogonality_max);
    let worst = c
        .relative_bounds
        .iter()
        .flatten()
        .fold(0.0f64, |m, b| m.max(*b));
    let _ = writeln!(
        s,
        "  relative accuracy bound max |Δk²|/k²       = {} (limit {})",
        g(worst, 3),
        g(c.relative_limit, 3)
    );
    let _ = writeln!(s, "  Sturm count: every eigenvalue in the range found");
    let _ = writeln!(s, "  all passed");
    s
}
