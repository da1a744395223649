//! `beatlab modes`: args → [`ModesOptions`] → [`Study::into_modes`] → the
//! text of `render.rs`, the JSON of the one [`ModalResult`], or the shapes
//! to `--shapes-out`. The solver is the facade's: dense up to 5000
//! coordinates, sparse above; `--sparse` prefers the sparse one (the rule
//! may still choose the dense solver, and says why).

use super::load_study;
use super::shapes_out::write_shapes;
use crate::cli::ModesArgs;
use beatlab::facade::{ModalResult, ModesOptions, Shapes, Solver, SolverChoice};
use std::io::Write as _;

mod render;

pub fn run(args: &ModesArgs) -> anyhow::Result<()> {
    let study = load_study(&args.model)?;
    let n = study.model().dof();
    check_count(args.count, n)?;
    let mut options = ModesOptions {
        count: args.count,
        // Only whether it is given matters to the choice of solver.
        above_hz: args.above.as_ref().map(|_| 0.0),
        shapes: if args.shapes_out.is_some() || !args.no_shapes {
            Shapes::Include
        } else {
            Shapes::Omit
        },
        solver: if args.sparse {
            SolverChoice::PreferSparse
        } else {
            SolverChoice::Auto
        },
    };
    let (result, study) = match study.modes_solver(&options) {
        Solver::Dense(_) => {
            if args.above.is_some() {
                anyhow::bail!("--above selects modes on the sparse path: add --sparse");
            }
            (study.modes(&options)?, Some(study))
        }
        Solver::Sparse => {
            if args.count.is_none() {
                anyhow::bail!(
                    "--count is required on the sparse path (model {} has {n} coordinates): \
                     say how many of the lowest modes to compute, e.g. --count 10",
                    study.model().name(),
                );
            }
            if args.equations {
                anyhow::bail!("--equations prints M and K row by row and needs the dense path");
            }
            options.above_hz = above_hz(args)?;
            // The study is spent: the model's file matrices become M and K
            // without a copy.
            (study.into_modes(&options)?, None)
        }
    };
    if let Some(path) = &args.shapes_out {
        let columns: Vec<&[f64]> = result
            .modes
            .iter()
            .map(|m| m.shape_mass_normalized.as_slice())
            .collect();
        write_shapes(path, &columns)?;
    }
    let result = if args.no_shapes {
        result.select(None, Shapes::Omit)
    } else {
        result
    };
    if args.json {
        // Streamed through a buffer: the JSON of a large model (n = 1000
        // holds 4·10⁶ numbers) is never held whole in memory.
        let mut out = std::io::BufWriter::with_capacity(1 << 20, std::io::stdout().lock());
        serde_json::to_writer_pretty(&mut out, &result)?;
        writeln!(out)?;
        out.flush()?;
    } else {
        print!("{}", text(args, &result, study.as_ref().map(|s| s.model())));
    }
    Ok(())
}

/// The text output; `model` is there for a dense solve.
fn text(args: &ModesArgs, r: &ModalResult, model: Option<&beatlab::facade::Model>) -> String {
    match (r.dense(), r.sparse(), model) {
        (Some(d), _, Some(model)) => {
            let mut s = String::new();
            if let Some(reason) = d.chosen {
                s += &format!(
                    "dense solver instead of the sparse path: {}\n",
                    reason.describe(r.modes.len(), r.degrees_of_freedom())
                );
            }
            s += &render::dense(model, r, d);
            if args.equations {
                s += &super::equations::render(r, d);
            }
            s
        }
        (_, Some(p), _) => render::sparse(r, p),
        // `into_modes` spends the study only for a sparse solve.
        _ => unreachable!("a dense solve keeps its model"),
    }
}

/// `--above` in Hz, checked ≥ 0.
fn above_hz(args: &ModesArgs) -> anyhow::Result<Option<f64>> {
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
    Ok(above)
}

/// Refuses `--count 0` and a count above the number of modes.
fn check_count(count: Option<usize>, n: usize) -> anyhow::Result<()> {
    match count {
        Some(0) => anyhow::bail!("--count = 0 is out of range: ask for at least 1 mode"),
        Some(c) if c > n => {
            anyhow::bail!("--count = {c} is out of range: the model has {n} modes")
        }
        _ => Ok(()),
    }
}
