//! `beatlab sweep`: args → [`SweepOptions`] → [`Study::sweep`] → the text
//! table, the JSON of the one [`SweepResult`], or the CSV of `--out`. The
//! solver is the facade's: dense up to 5000 coordinates (every mode, with
//! veering and crossings), sparse above (the `--count` lowest modes, one
//! symbolic factorisation for the sweep); `--sparse` prefers the sparse one
//! (a damped model still gets the dense sweep, which says why).

use super::{load_study, parse_range};
use crate::cli::SweepArgs;
use crate::export::write_sweep_csv;
use crate::format::{g, opt};
use beatlab::facade::{Solver, SolverChoice, Spacing, SweepOptions, SweepResult, SweepSolution};
use std::fmt::Write as _;

pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    let study = load_study(&args.model)?;
    let model = study.model();
    let spacing = if args.log {
        Spacing::Log
    } else {
        Spacing::Linear
    };
    let range = parse_range("--param", &args.param, spacing, model)?;
    let options = SweepOptions {
        count: args.count,
        solver: if args.sparse {
            SolverChoice::PreferSparse
        } else {
            SolverChoice::Auto
        },
    };
    match (study.sweep_solver(&options), args.count) {
        (Solver::Dense(None), Some(_)) => anyhow::bail!(
            "--count chooses how many modes the sparse path computes: add --sparse \
             (the dense sweep reports all {} modes)",
            model.dof()
        ),
        (Solver::Sparse, None) => anyhow::bail!(
            "--count is required on the sparse path (model {} has {} coordinates): \
             say how many of the lowest modes to follow, e.g. --count 10",
            model.name(),
            model.dof()
        ),
        _ => {}
    }
    let sweep = study.sweep(&range, &options)?;
    super::emit_sweep(
        args,
        &sweep,
        |w| write_sweep_csv(w, &sweep),
        || text(&sweep, model.dof()),
    )
}

/// The text of either solver's sweep of a model of `n` coordinates.
fn text(s: &SweepResult, n: usize) -> String {
    match s.solution {
        SweepSolution::Dense { chosen: None } => dense(s),
        SweepSolution::Dense {
            chosen: Some(reason),
        } => format!(
            "dense solver instead of the sparse path (all {n} modes at every value): {}\n{}",
            reason.describe(n, n),
            dense(s)
        ),
        SweepSolution::Sparse {
            degrees_of_freedom,
            count,
            symbolic_factorizations,
        } => sparse(s, degrees_of_freedom, count, symbolic_factorizations),
    }
}

/// The table of a dense sweep, then its veering and crossings.
fn dense(s: &SweepResult) -> String {
    let mut out = String::new();
    let spacing = match s.spacing {
        Spacing::Linear => "linear",
        Spacing::Log => "log",
        Spacing::Explicit => "explicit",
    };
    let _ = writeln!(
        out,
        "sweep of {} ({}) in model {}: {} values, {spacing} spacing",
        s.parameter,
        s.unit,
        s.model,
        s.values.len()
    );
    let n = s.points.first().map_or(0, |p| p.modes.len());
    let mut head = format!("  {:>14}", format!("{} ({})", s.parameter, s.unit));
    for i in 1..=n {
        let _ = write!(head, "  {:>13}", format!("ω{i} (rad/s)"));
    }
    let _ = write!(head, "  {:>13}", "T_b (s)");
    // Damped models: ζ of the damped modes and the damped beat period.
    let nd = if s.points.iter().any(|p| p.damped.is_some()) {
        n
    } else {
        0
    };
    for i in 1..=nd {
        let _ = write!(head, "  {:>9}", format!("ζ{i}"));
    }
    if nd > 0 {
        let _ = write!(head, "  {:>13}", "damped T_b (s)");
    }
    let _ = writeln!(out, "{head}");
    for p in &s.points {
        let mut line = format!("  {:>14}", g(p.value, 9));
        for m in &p.modes {
            let _ = write!(line, "  {:>13}", g(m.omega_rad_s, 9));
        }
        let _ = write!(line, "  {:>13}", opt(p.beat_period_s, 9, "∞"));
        if let Some(d) = &p.damped {
            for i in 0..nd {
                let z = d.damping_ratios.get(i).copied().flatten();
                let _ = write!(line, "  {:>9}", opt(z, 5, "—"));
            }
            let _ = write!(line, "  {:>13}", opt(d.damped_beat_period_s, 9, "∞"));
        }
        let _ = writeln!(out, "{line}");
    }
    if s.veering.is_empty() && s.crossings.is_empty() {
        let _ = writeln!(
            out,
            "\nno veering and no crossing of neighbouring modes in this range"
        );
    }
    for v in &s.veering {
        let _ = writeln!(
            out,
            "\nveering of modes {}–{} between {p} = {} and {} {u}: shapes exchange (MAC {}), \
             smallest gap ω{} − ω{} = {} rad/s ({} relative) at {p} = {} {u}{}",
            v.modes[0],
            v.modes[1],
            g(v.start_value, 9),
            g(v.end_value, 9),
            g(v.exchange_mac, 3),
            v.modes[1],
            v.modes[0],
            g(v.min_gap_rad_s, 6),
            g(v.min_gap_relative, 3),
            g(v.min_gap_value, 9),
            if v.under_resolved() {
                " — under-resolved: refine the range"
            } else {
                ""
            },
            p = s.parameter,
            u = s.unit,
        );
    }
    for c in &s.crossings {
        let _ = writeln!(
            out,
            "\ncrossing of modes {}–{} at {} = {} {}: ω = {} rad/s (relative gap {})",
            c.modes[0],
            c.modes[1],
            s.parameter,
            g(c.value, 12),
            s.unit,
            g(c.omega_rad_s, 10),
            g(c.gap_relative, 3)
        );
    }
    out
}

/// The table of a sparse sweep (`n` coordinates, `count` modes, `symbolic`
/// factorisations), then the worst self-checks.
fn sparse(s: &SweepResult, n: usize, count: usize, symbolic: usize) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "sweep of {} ({}) in model {}: {} values, {} degrees of freedom, \
         sparse path ({} lowest modes, {} symbolic factorisation{})",
        s.parameter,
        s.unit,
        s.model,
        s.values.len(),
        n,
        count,
        symbolic,
        if symbolic == 1 { "" } else { "s" }
    );
    let mut head = format!("  {:>14}", format!("{} ({})", s.parameter, s.unit));
    for i in 1..=count {
        let _ = write!(head, "  {:>13}", format!("ω{i} (rad/s)"));
    }
    let _ = write!(head, "  {:>13}  {:>9}", "T_b (s)", "max bound");
    let _ = writeln!(out, "{head}");
    let mut residual = 0.0f64;
    let mut orthogonality = 0.0f64;
    for p in &s.points {
        let checks = p.lanczos.as_ref().map(|l| &l.checks);
        let mut line = format!("  {:>14}", g(p.value, 9));
        for m in &p.modes {
            let _ = write!(line, "  {:>13}", g(m.omega_rad_s, 9));
        }
        let bound = checks
            .into_iter()
            .flat_map(|c| c.relative_bounds.iter().flatten())
            .fold(0.0f64, |a, b| a.max(*b));
        let _ = write!(
            line,
            "  {:>13}  {:>9}",
            opt(p.beat_period_s, 9, "∞"),
            g(bound, 2)
        );
        let _ = writeln!(out, "{line}");
        if let Some(c) = checks {
            residual = residual.max(c.residual_max);
            orthogonality = orthogonality.max(c.orthogonality_max);
        }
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
