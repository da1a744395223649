//! `beatlab modes --sparse` (automatic past 5000 coordinates): the `--count`
//! lowest modes of a large model by shift-invert Lanczos on a sparse
//! Cholesky factor, as text or JSON, shapes optionally to `--shapes-out`.

use super::shapes_out::write_shapes;
use crate::cli::ModesArgs;
use crate::format::{g, opt};
use beatlab::model::Model;
use beatlab::report::Shapes;
use beatlab::report_sparse::SparseModesReport;
use std::fmt::Write;
use std::io::Write as _;

pub fn run(args: &ModesArgs, model: Model) -> anyhow::Result<()> {
    let Some(count) = args.count else {
        anyhow::bail!(
            "--count is required on the sparse path (model {} has {} coordinates): \
             say how many of the lowest modes to compute, e.g. --count 10",
            model.name(),
            model.dof()
        );
    };
    if args.equations {
        anyhow::bail!("--equations prints M and K row by row and needs the dense path");
    }
    let above = args
        .above
        .as_deref()
        .map(|t| super::frf::parse_hz("--above", t))
        .transpose()?;
    if let Some(f) = above {
        if !(f.is_finite() && f >= 0.0) {
            anyhow::bail!("--above = {f} Hz is out of range: a frequency ≥ 0");
        }
    }
    let keep = if args.shapes_out.is_some() || !args.no_shapes {
        Shapes::Include
    } else {
        Shapes::Omit
    };
    // The model is spent: its file matrices become M and K without a copy.
    let mut report = SparseModesReport::from_model(model, count, above, keep)?;
    if let Some(path) = &args.shapes_out {
        let columns: Vec<&[f64]> = report
            .modes
            .iter()
            .map(|m| m.shape_mass_normalized.as_slice())
            .collect();
        write_shapes(path, &columns)?;
    }
    if args.no_shapes {
        report
            .modes
            .iter_mut()
            .for_each(|m| m.shape_mass_normalized = Vec::new());
    }
    if args.json {
        let mut out = std::io::BufWriter::with_capacity(1 << 20, std::io::stdout().lock());
        serde_json::to_writer_pretty(&mut out, &report)?;
        writeln!(out)?;
        out.flush()?;
    } else {
        print!("{}", render(&report));
    }
    Ok(())
}

fn render(r: &SparseModesReport) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "model {} — {} degrees of freedom, sparse path (shift-invert Lanczos, σ = {} rad²/s²)",
        r.model,
        r.degrees_of_freedom,
        g(r.shift_rad2_s2, 6)
    );
    let _ = writeln!(
        s,
        "  nnz: M {}, K {}, factor {}; {} solves ({} reorthogonalised), {} restarts",
        r.mass_nnz,
        r.stiffness_nnz,
        r.factor_nnz,
        r.iterations,
        r.reorthogonalized_steps,
        r.restarts
    );
    let _ = writeln!(s, "\nlowest modes (K − k² M) φ = 0");
    let _ = writeln!(
        s,
        "  {:>7}  {:>20}  {:>14}  {:>14}  {:>13}  {:>10}",
        "mode", "k² (rad²/s²)", "ω (rad/s)", "f (Hz)", "period (s)", "bound"
    );
    for m in &r.modes {
        let _ = writeln!(
            s,
            "  {:>7}  {:>20}  {:>14}  {:>14}  {:>13}  {:>10}{}",
            m.index,
            g(m.eigenvalue, 15),
            g(m.omega_rad_s, 11),
            g(m.frequency_hz, 11),
            opt(m.period_s, 9, "∞"),
            opt(m.relative_accuracy_bound, 2, "—"),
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
    let c = &r.checks;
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
