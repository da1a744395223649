//! `beatlab sweep`: the modal result along one parameter.

use super::{load_model, parse_range};
use crate::cli::SweepArgs;
use crate::export::write_sweep_csv;
use crate::format::{g, opt};
use beatlab::model::Model;
use beatlab::report_sparse::{DenseReason, Solver};
use beatlab::study::{ParamRange, Spacing, Sweep};
use std::fmt::Write as _;

pub fn run(args: &SweepArgs) -> anyhow::Result<()> {
    let model = load_model(&args.model)?;
    let spacing = if args.log {
        Spacing::Log
    } else {
        Spacing::Linear
    };
    let range = parse_range("--param", &args.param, spacing, &model)?;
    if args.sparse || model.dof() > beatlab::model::MAX_DENSE_DOF {
        // A damped model within the dense limit gets its damped modes from
        // the dense sweep (the rule of `Solver`; the sparse path refuses it).
        if let Some(count) = args.count {
            if let Solver::Dense(reason @ DenseReason::Damped) = Solver::choose(&model, count, None)
            {
                return dense(args, &model, &range, Some(reason));
            }
        }
        return super::sweep_sparse::run(args, &model, &range);
    }
    if args.count.is_some() {
        anyhow::bail!(
            "--count chooses how many modes the sparse path computes: add --sparse \
             (the dense sweep reports all {} modes)",
            model.dof()
        );
    }
    dense(args, &model, &range, None)
}

/// The JSON of a dense sweep that `--sparse` asked for: the solver that ran
/// and why, then the dense sweep's fields.
#[derive(serde::Serialize)]
struct Chosen<'a> {
    path: &'static str,
    path_reason: DenseReason,
    #[serde(flatten)]
    sweep: &'a Sweep,
}

/// The dense sweep (`chosen`: the reason when `--sparse` asked and the rule
/// of [`beatlab::report_sparse::Solver`] chose it; every mode is reported).
fn dense(
    args: &SweepArgs,
    model: &Model,
    range: &ParamRange,
    chosen: Option<DenseReason>,
) -> anyhow::Result<()> {
    let sweep = Sweep::run(model, range)?;
    let csv = |w: &mut dyn std::io::Write| write_sweep_csv(w, &sweep);
    match chosen {
        None => super::emit_sweep(args, &sweep, csv, || render(&sweep)),
        Some(reason) => {
            let value = Chosen {
                path: "dense",
                path_reason: reason,
                sweep: &sweep,
            };
            let text = || {
                format!(
                    "dense solver instead of the sparse path (all {} modes at every value): {}\n{}",
                    model.dof(),
                    reason.describe(model.dof(), model.dof()),
                    render(&sweep)
                )
            };
            super::emit_sweep(args, &value, csv, text)
        }
    }
}

fn render(s: &Sweep) -> String {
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
