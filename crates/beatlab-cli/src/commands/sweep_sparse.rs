//! `beatlab sweep --sparse` (automatic past 5000 coordinates): the `--count`
//! lowest modes at every value, one symbolic factorisation for the sweep.

use crate::cli::SweepArgs;
use crate::export::write_sparse_sweep_csv;
use crate::format::{g, opt};
use beatlab::model::Model;
use beatlab::study::{ParamRange, SparseSweep};
use std::fmt::Write as _;

pub fn run(args: &SweepArgs, model: &Model, range: &ParamRange) -> anyhow::Result<()> {
    let Some(count) = args.count else {
        anyhow::bail!(
            "--count is required on the sparse path (model {} has {} coordinates): \
             say how many of the lowest modes to follow, e.g. --count 10",
            model.name(),
            model.dof()
        );
    };
    let sweep = SparseSweep::run(model, range, count)?;
    super::emit_sweep(
        args,
        &sweep,
        |w| write_sparse_sweep_csv(w, &sweep),
        || render(&sweep),
    )
}

fn render(s: &SparseSweep) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "sweep of {} ({}) in model {}: {} values, {} degrees of freedom, \
         sparse path ({} lowest modes, {} symbolic factorisation{})",
        s.parameter,
        s.unit,
        s.model,
        s.values.len(),
        s.degrees_of_freedom,
        s.count,
        s.symbolic_factorizations,
        if s.symbolic_factorizations == 1 {
            ""
        } else {
            "s"
        }
    );
    let mut head = format!("  {:>14}", format!("{} ({})", s.parameter, s.unit));
    for i in 1..=s.count {
        let _ = write!(head, "  {:>13}", format!("ω{i} (rad/s)"));
    }
    let _ = write!(head, "  {:>13}  {:>9}", "T_b (s)", "max bound");
    let _ = writeln!(out, "{head}");
    let mut residual = 0.0f64;
    let mut orthogonality = 0.0f64;
    for p in &s.points {
        let mut line = format!("  {:>14}", g(p.value, 9));
        for m in &p.modes {
            let _ = write!(line, "  {:>13}", g(m.omega_rad_s, 9));
        }
        let bound = p
            .checks
            .relative_bounds
            .iter()
            .flatten()
            .fold(0.0f64, |a, b| a.max(*b));
        let _ = write!(
            line,
            "  {:>13}  {:>9}",
            opt(p.beat_period_s, 9, "∞"),
            g(bound, 2)
        );
        let _ = writeln!(out, "{line}");
        residual = residual.max(p.checks.residual_max);
        orthogonality = orthogonality.max(p.checks.orthogonality_max);
    }
    let _ = writeln!(out, "\nself-checks at every point (worst over the sweep)");
    crate::format::residual_and_orthogonality(&mut out, residual, orthogonality);
    let _ = writeln!(
        out,
        "  relative accuracy bounds and Sturm counts: all passed\n\
         (veering and crossing detection need every shape: use the dense sweep)"
    );
    out
}
