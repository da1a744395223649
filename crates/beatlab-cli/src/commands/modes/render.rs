//! The text of `beatlab modes`: [`dense`] (the paper's derivation for any model:
//! parameters, energies, M, K, Eq. 11 for n = 2, modes, shapes, beats, damped
//! modes, self-checks) and [`sparse`] (a partial spectrum, its shift and work),
//! written as they are formatted (no whole text in memory), as much of them
//! as the [`Extent`] says.

use super::extent::{each_listed, Extent, Items};
use super::matrix_text::{coefficient_units, coefficients, matrix};
use crate::format::{g, opt, vec};
use beatlab::facade::{
    is_small_model, AngleCount, DenseSolution, FrequencyUnit, ModalResult, Model, SparseSolution,
    SMALL_MODEL_MAX_DOF,
};
use std::fmt::Write;
use std::path::PathBuf;

/// The most coordinates whose M and K the text prints.
const TEXT_MATRIX_MAX_DOF: usize = 12;

/// The text of a dense solve (`d`: its part of `r`); `files`: where
/// `--matrices` wrote M and K.
pub fn dense(
    s: &mut dyn Write,
    model: &Model,
    r: &ModalResult,
    d: &DenseSolution,
    (extent, f_unit): (Extent, FrequencyUnit),
    files: Option<&[PathBuf; 2]>,
) {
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
        let (mass_unit, stiffness_unit) = coefficient_units(r);
        let _ = writeln!(
            s,
            "\ninertia coefficients a_ij ({mass_unit}; T = ½ Σ a_ij ẋ_i ẋ_j)"
        );
        coefficients(s, "a", &d.mass_matrix);
        let _ = writeln!(
            s,
            "stiffness coefficients c_ij ({stiffness_unit}; U = ½ Σ c_ij x_i x_j)"
        );
        coefficients(s, "c", &d.stiffness_matrix);
        let _ = writeln!(s, "\nM =");
        matrix(s, &d.mass_matrix);
        let _ = writeln!(s, "K =");
        matrix(s, &d.stiffness_matrix);
    } else {
        let _ = writeln!(
            s,
            "\nM and K: {n} × {n}, not printed above {TEXT_MATRIX_MAX_DOF} coordinates ({})",
            match files {
                Some([m, k]) => format!("written to {} and {}", m.display(), k.display()),
                None if is_small_model(n) => "--json has them".into(),
                None => format!(
                    "--matrices DIR writes them as .npy; --json has them up to \
                     {SMALL_MODEL_MAX_DOF} coordinates"
                ),
            }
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
    let has_shapes = r.modes.first().is_some_and(|m| !m.shape_unit.is_empty());
    let shapes = has_shapes && extent == Extent::Every;
    let _ = writeln!(
        s,
        "  {:>4}  {:>16}  {:>13}  {:>12}  {:>12}{}",
        "mode",
        "k² (rad²/s²)",
        "ω (rad/s)",
        format!("f ({f_unit})"),
        "period (s)",
        if shapes { "  shape (unit length)" } else { "" }
    );
    each_listed(s, extent, Items::Modes, r.modes.len(), |s, i| {
        let m = &r.modes[i];
        let _ = writeln!(
            s,
            "  {:>4}  {:>16}  {:>13}  {:>12}  {:>12}{}{}",
            m.index,
            g(m.eigenvalue, 12),
            g(m.omega_rad_s, 10),
            g(f_unit.convert(m.frequency_hz, AngleCount::Turns), 9),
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
    });
    if has_shapes && !shapes {
        let _ = writeln!(
            s,
            "  shapes ({n} components each) not printed in this summary: \
             --shapes-out FILE.npy writes them, --all prints them"
        );
    }
    if shapes {
        mass_normalised_and_ratios(s, r);
    }
    beats(s, d, extent);
    if let Some(damped_modes) = &d.damped {
        super::damped::render(s, damped_modes, (extent, f_unit));
    }
    checks(s, d);
}

fn mass_normalised_and_ratios(s: &mut dyn Write, r: &ModalResult) {
    let _ = writeln!(s, "\nmass-normalised shapes (φᵀ M φ = 1)");
    for m in &r.modes {
        let _ = writeln!(
            s,
            "  φ{} = {}",
            m.index,
            vec(&clean(&m.shape_mass_normalized), 9)
        );
    }
    let _ = writeln!(s, "\n{}", ratios_heading(r.coordinates.len()));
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

/// The heading of the amplitude ratios of a model with `n` coordinates:
/// the paper's r_i is the entry j = 2, the last one only for n = 2 (and
/// there is none for one coordinate).
fn ratios_heading(n: usize) -> String {
    if n == 2 {
        "amplitude ratios φ_j/φ_1 (the paper's r_i = A₂⁽ⁱ⁾/A₁⁽ⁱ⁾ is the last entry for n = 2)"
            .to_string()
    } else if n < 2 {
        "amplitude ratios φ_j/φ_1 (one coordinate: φ_1/φ_1 = 1)".to_string()
    } else {
        format!(
            "amplitude ratios φ_j/φ_1, j = 1 … {n} (the paper's r_i = A₂⁽ⁱ⁾/A₁⁽ⁱ⁾ of its two coordinates is the entry j = 2)"
        )
    }
}

/// The beats of adjacent pairs: every one, or in a summary those of the
/// listed modes and the longest (the closest pair) wherever it is.
fn beats(s: &mut dyn Write, d: &DenseSolution, extent: Extent) {
    let _ = writeln!(s, "\nbeat period T_b = 2π/|ω_{{i+1}} − ω_i|");
    if d.beat_periods.is_empty() {
        let _ = writeln!(s, "  (one mode: no beat)");
    }
    let pairs = d.beat_periods.len();
    each_listed(s, extent, Items::Pairs, pairs, |s, i| {
        beat(s, &d.beat_periods[i], "")
    });
    if extent.omits(Items::Pairs, pairs) {
        let closest = d.beat_periods.iter().min_by(|a, b| {
            a.omega_difference_rad_s
                .total_cmp(&b.omega_difference_rad_s)
        });
        if let Some(b) = closest {
            beat(s, b, "longest (the closest pair): ");
        }
    }
}

/// One line of [`beats`], `label` before it.
fn beat(s: &mut dyn Write, b: &beatlab::facade::BeatPeriod, label: &str) {
    let tb = if b.degenerate {
        "∞ (coincident frequencies)".to_string()
    } else {
        format!("{} s", opt(b.beat_period_s, 9, "∞"))
    };
    let _ = writeln!(
        s,
        "  {label}modes {}–{}: |Δω| = {} rad/s, T_b = {}",
        b.modes[0],
        b.modes[1],
        g(b.omega_difference_rad_s, 9),
        tb
    );
}

fn checks(s: &mut dyn Write, d: &DenseSolution) {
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

/// Shape components below 1e-12·max|φ| shown as 0 (rounding noise of
/// components that vanish exactly, e.g. nodes of symmetric modes).
pub(super) fn clean(v: &[f64]) -> Vec<f64> {
    let top = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    v.iter()
        .map(|x| if x.abs() <= 1e-12 * top { 0.0 } else { *x })
        .collect()
}

/// The text of a sparse solve (`p`: its part of `r`).
pub fn sparse(
    s: &mut dyn Write,
    r: &ModalResult,
    p: &SparseSolution,
    (extent, f_unit): (Extent, FrequencyUnit),
) {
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
        "mode",
        "k² (rad²/s²)",
        "ω (rad/s)",
        format!("f ({f_unit})"),
        "period (s)",
        "bound"
    );
    each_listed(s, extent, Items::Modes, r.modes.len(), |s, i| {
        let m = &r.modes[i];
        let bound = p.checks.relative_bounds.get(i).copied().flatten();
        let _ = writeln!(
            s,
            "  {:>7}  {:>20}  {:>14}  {:>14}  {:>13}  {:>10}{}",
            m.index,
            g(m.eigenvalue, 15),
            g(m.omega_rad_s, 11),
            g(f_unit.convert(m.frequency_hz, AngleCount::Turns), 11),
            opt(m.period_s, 9, "∞"),
            opt(bound, 2, "—"),
            if m.rigid_body {
                "  (rigid-body mode)"
            } else {
                ""
            }
        );
    });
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
    crate::format::residual_and_orthogonality(s, c.residual_max, c.orthogonality_max);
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
}
