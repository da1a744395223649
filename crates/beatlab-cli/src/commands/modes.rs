//! `beatlab modes`: args → [`ModesOptions`] → [`Study::into_modes`] → the
//! text of `render.rs`, the JSON of the one [`ModalResult`], or the shapes
//! to `--shapes-out`. The solver is the facade's: dense up to 5000
//! coordinates, sparse above; `--sparse` prefers the sparse one (the rule
//! may still choose the dense solver, and says why).
//!
//! Outputs are sized to what was asked: shapes not asked for are neither
//! kept nor formatted (`--shapes-out` with `--no-shapes` keeps only the
//! mass-normalised ones, for the file); above a small model
//! ([`beatlab::facade::SMALL_MODEL_MAX_DOF`] coordinates) the JSON leaves M and K out unless
//! `--matrices DIR` writes them as `.npy`, and the text summarises the modes
//! unless `--all` (`render.rs`). The files of a run (`--shapes-out`,
//! `--matrices`) are committed together before anything is printed: all
//! or none, and nothing on stdout when one cannot be written.

use super::load_study;
use crate::cli::ModesArgs;
use crate::output::{commit_all, AtomicFile};
use anyhow::Context as _;
use beatlab::facade::{
    FrequencyUnit, Matrices, ModalResult, ModesOptions, Shapes, Solver, SolverChoice,
};
use std::io::Write as _;

mod damped;
pub(crate) mod extent;
mod files;
mod matrix_text;
mod render;
mod sensitivity;

use extent::Extent;

pub fn run(args: &ModesArgs) -> anyhow::Result<()> {
    let study = load_study(&args.model)?;
    let n = study.model().dof();
    check_count(args.count, n)?;
    let sensitivity = sensitivity::options(args, &study)?;
    let mut options = ModesOptions {
        count: args.count,
        // Only whether it is given matters to the choice of solver.
        above_hz: args.above.as_ref().map(|_| 0.0),
        shapes: match (args.no_shapes, args.shapes_out.is_some()) {
            (false, _) => Shapes::Include,
            (true, true) => Shapes::MassNormalized,
            (true, false) => Shapes::Omit,
        },
        solver: if args.sparse {
            SolverChoice::PreferSparse
        } else {
            SolverChoice::Auto
        },
    };
    let solver = study.modes_solver(&options);
    match solver {
        Solver::Dense(_) => {
            if args.above.is_some() {
                anyhow::bail!("--above selects modes on the sparse path: add --sparse");
            }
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
            if args.matrices.is_some() {
                anyhow::bail!(
                    "--matrices writes the dense M and K and needs the dense path \
                     (the sparse path reads them from the model's files)"
                );
            }
            options.above_hz = above_hz(args)?;
        }
    }
    // The output files are created before the solve, so that a path that
    // cannot be written is refused at once, not after minutes of work.
    let mut shapes_file = args
        .shapes_out
        .as_deref()
        .map(files::create_shapes)
        .transpose()?;
    let mut sensitivity_file = args
        .sensitivity_csv
        .as_deref()
        .map(|p| {
            AtomicFile::create(p).with_context(|| format!("--sensitivity-csv {}", p.display()))
        })
        .transpose()?;
    let matrix_paths = args.matrices.as_deref().map(files::matrix_paths);
    let mut matrix_files = matrix_paths
        .as_ref()
        .map(|[m, k]| anyhow::Ok([files::create_matrix(m)?, files::create_matrix(k)?]))
        .transpose()?;
    // Before the solve, which may spend the study (sparse).
    let sensitivities = sensitivity.map(|o| study.sensitivities(&o)).transpose()?;
    let (result, study) = match solver {
        Solver::Dense(_) => (study.modes(&options)?, Some(study)),
        // The study is spent: the model's file matrices become M and K
        // without a copy.
        Solver::Sparse => (study.into_modes(&options)?, None),
    };
    let mut written: Vec<AtomicFile> = Vec::new();
    if let Some(mut file) = shapes_file.take() {
        let columns: Vec<&[f64]> = result
            .modes
            .iter()
            .map(|m| m.shape_mass_normalized.as_slice())
            .collect();
        files::write_shapes(&mut file, &columns)?;
        written.push(file);
    }
    if let (Some([mut mf, mut kf]), Some(d)) = (matrix_files.take(), result.dense()) {
        files::write_matrix(&mut mf, &d.mass_matrix)?;
        files::write_matrix(&mut kf, &d.stiffness_matrix)?;
        written.extend([mf, kf]);
    }
    if let (Some(mut file), Some(s)) = (sensitivity_file.take(), &sensitivities) {
        sensitivity::write_csv(&mut file, s)?;
        written.push(file);
    }
    commit_all(written)?;
    let result = if args.no_shapes {
        result.select(None, Shapes::Omit)
    } else {
        result
    };
    if args.json {
        let matrices = match &matrix_paths {
            Some([mass, stiffness]) => Matrices::Files { mass, stiffness },
            None => Matrices::BySize,
        };
        // Streamed through a buffer: the JSON of a large model (n = 1000
        // with shapes holds 3·10⁶ numbers) is never held whole in memory.
        let mut out = std::io::BufWriter::with_capacity(1 << 20, std::io::stdout().lock());
        let json = beatlab::facade::ModesJson {
            units: args.units,
            ..result.json(matrices)
        };
        match &sensitivities {
            None => serde_json::to_writer_pretty(&mut out, &json)?,
            Some(s) => serde_json::to_writer_pretty(
                &mut out,
                &sensitivity::WithSensitivities {
                    modes: json,
                    sensitivities: s,
                },
            )?,
        }
        writeln!(out)?;
        out.flush()?;
    } else {
        let mut out = std::io::BufWriter::with_capacity(1 << 20, std::io::stdout().lock());
        text(
            &mut out,
            args,
            &result,
            study.as_ref().map(|s| s.model()),
            matrix_paths.as_ref(),
        )?;
        if let Some(r) = &sensitivities {
            let mut s = IoText {
                out: &mut out,
                error: None,
            };
            sensitivity::text(&mut s, r);
            if let Some(e) = s.error {
                return Err(e.into());
            }
        }
        out.flush()?;
    }
    Ok(())
}

/// The text output to `out`; `model` is there for a dense solve, `files`
/// where `--matrices` wrote M and K.
///
/// # Errors
/// The writer's (a closed stdout).
fn text(
    out: &mut dyn std::io::Write,
    args: &ModesArgs,
    r: &ModalResult,
    model: Option<&beatlab::facade::Model>,
    files: Option<&[std::path::PathBuf; 2]>,
) -> std::io::Result<()> {
    use std::fmt::Write as _;
    let mut s = IoText { out, error: None };
    let extent = Extent::of(args.all, r.degrees_of_freedom());
    let f_unit = FrequencyUnit::beside_hz_and_rad_s(args.units);
    match (r.dense(), r.sparse(), model) {
        (Some(d), _, Some(model)) => {
            if let Some(reason) = d.chosen {
                let _ = writeln!(
                    s,
                    "dense solver instead of the sparse path: {}",
                    reason.describe(r.modes.len(), r.degrees_of_freedom())
                );
            }
            render::dense(&mut s, model, r, d, (extent, f_unit), files);
            if args.equations {
                let _ = s.write_str(&super::equations::render(r, d));
            }
        }
        (_, Some(p), _) => render::sparse(&mut s, r, p, (extent, f_unit)),
        // `into_modes` spends the study only for a sparse solve.
        _ => unreachable!("a dense solve keeps its model"),
    }
    s.error.map_or(Ok(()), Err)
}

/// Text formatted straight into a writer, the first error kept (and every
/// later write refused).
struct IoText<'a> {
    out: &'a mut dyn std::io::Write,
    error: Option<std::io::Error>,
}

impl std::fmt::Write for IoText<'_> {
    fn write_str(&mut self, text: &str) -> std::fmt::Result {
        if self.error.is_some() {
            return Err(std::fmt::Error);
        }
        self.out.write_all(text.as_bytes()).map_err(|e| {
            self.error = Some(e);
            std::fmt::Error
        })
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
