//! `beatlab sweep`: args → [`SweepOptions`] → the text table, the JSON of
//! [`Study::sweep`]'s one [`SweepResult`], and the CSV of `--out`.
//!
//! - Dense solver (up to 5000 coordinates): the sweep is streamed
//!   ([`Study::sweep_plan`]): chunks of points by the map engine's kernels,
//!   each written to the CSV as it comes by a writer thread ([`CsvPipe`]:
//!   an atomic file, its writeback started per chunk, committed when the
//!   run succeeded) with the progress bar; the text keeps every row, or with
//!   `--out` past [`TEXT_ALL_ROWS`] points the first and last [`text::EDGE_ROWS`],
//!   then the veering and crossings (`text.rs`). `--json` also runs [`Study::sweep`]
//!   (every mode's shapes, at most 10⁵ points) for the JSON; `--no-shapes`
//!   drops them from it ([`SweepResult::with_shapes`]); `--json --layout
//!   columns` gathers the streamed chunks instead ([`ColumnCollector`]: one
//!   array per mode, no shapes), one run for the CSV and the JSON.
//! - Sparse solver (above, or `--sparse`): the `--count` lowest modes, one
//!   symbolic factorisation for the sweep, as one [`SweepResult`] (a damped
//!   model still gets the dense sweep, which says why).
//!
//! [`Study::sweep`]: beatlab::Study::sweep
//! [`SweepResult::with_shapes`]: beatlab::facade::SweepResult::with_shapes
//! [`Study::sweep_plan`]: beatlab::Study::sweep_plan

use super::csv_pipe::CsvPipe;
use super::progress::Progress;
use super::{load_study, parse_range};
use crate::cli::SweepArgs;
use crate::export::{write_sweep_csv, SweepCsv};
use crate::output::{commit_all, AtomicFile};
use beatlab::facade::{
    ColumnCollector, FrequencyUnit, Shapes, Solver, SolverChoice, Spacing, SweepLayout,
    SweepOptions, SweepSummary, BLOCK_POINTS, MAX_SWEEP_POINTS,
};
mod text;

use text::{streamed_text, text, TextRows};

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
        (Solver::Sparse, Some(_)) if layout(args) == SweepLayout::Columns => anyhow::bail!(
            "--layout columns is the dense sweep's (the map engine's kernels); \
             the sparse path's JSON has one object per point: leave out --layout or say --layout points"
        ),
        (Solver::Sparse, Some(_)) => {
            let sweep = study.sweep(&range, &options)?.with_shapes(shapes(args));
            return super::emit_sweep(
                args,
                &sweep.json(args.units),
                |w| write_sweep_csv(w, &sweep, args.units),
                || text(&sweep, model.dof(), frequency_unit(args)),
            );
        }
        _ => {}
    }
    let plan = study.sweep_plan(&range, &options)?;
    let mut columns = (args.json && layout(args) == SweepLayout::Columns)
        .then(|| ColumnCollector::new(&plan))
        .transpose()?;
    // The per-point JSON needs every mode's shape at every point: the
    // whole result.
    let json = (args.json && columns.is_none())
        .then(|| {
            study
                .sweep(&range, &options)
                .map(|r| r.with_shapes(shapes(args)))
        })
        .transpose()?;
    let mut file = args.out.as_deref().map(AtomicFile::create).transpose()?;
    let csv = SweepCsv::new(range.parameter(), plan.modes(), plan.damped(), args.units);
    if let Some(f) = file.as_mut() {
        csv.write_header(f.writer())?;
    }
    let mut rows = (!args.json).then(|| {
        let all = plan.points() <= TEXT_ALL_ROWS
            || (args.out.is_none() && plan.points() <= MAX_SWEEP_POINTS);
        TextRows::new(all)
    });
    let progress = Progress::new(plan.points() as u64, "points", args.quiet);
    let summary = std::thread::scope(|s| -> anyhow::Result<SweepSummary> {
        let mut pipe = file.as_mut().map(|f| CsvPipe::spawn(s, f));
        let summary = plan.run(STREAM_CHUNK_POINTS, |chunk| -> anyhow::Result<()> {
            if let Some(p) = pipe.as_mut() {
                let last = chunk.points.end == plan.points();
                p.send(last, |b| csv.format_chunk(&chunk, b))?;
            }
            if let Some(rows) = rows.as_mut() {
                rows.take(&chunk);
            }
            if let Some(c) = columns.as_mut() {
                c.take(&chunk);
            }
            progress.advance(chunk.values.len() as u64);
            Ok(())
        });
        // The writer's own error first: a failed send only says it stopped.
        if let Some(p) = pipe {
            p.finish()?;
        }
        summary
    })?;
    progress.finish();
    if let Some(f) = file {
        commit_all(vec![f])?;
    }
    if let Some(columns) = columns {
        let columns = columns.finish(summary);
        println!(
            "{}",
            serde_json::to_string_pretty(&columns.json(args.units))?
        );
        return Ok(());
    }
    match (json, rows) {
        (Some(json), _) => println!("{}", serde_json::to_string_pretty(&json.json(args.units))?),
        (None, Some(rows)) => {
            print!(
                "{}",
                streamed_text(&summary, &rows, args.out.as_deref(), frequency_unit(args))
            );
            if let Some(path) = &args.out {
                println!("wrote {}", path.display());
            }
        }
        (None, None) => {}
    }
    Ok(())
}

/// The JSON's layout: `--layout`, points by default.
fn layout(args: &SweepArgs) -> SweepLayout {
    args.layout.unwrap_or_default()
}

/// The shapes the JSON keeps: `--no-shapes` leaves them out.
fn shapes(args: &SweepArgs) -> Shapes {
    if args.no_shapes {
        Shapes::Omit
    } else {
        Shapes::Include
    }
}

/// The unit of the text's mode columns: `--units`, rad/s by default.
fn frequency_unit(args: &SweepArgs) -> FrequencyUnit {
    args.units.unwrap_or(FrequencyUnit::RadPerS)
}

/// Points per chunk of the streamed sweep here: ≈ 1 MB of CSV for the
/// paper's system, so that writing (and the disk's writeback) overlaps the
/// computing of the next chunks, in little memory.
const STREAM_CHUNK_POINTS: usize = 8 * BLOCK_POINTS;

/// With `--out`, sweeps of more points show only their first and last
/// [`text::EDGE_ROWS`] rows in the text (the CSV has every row).
const TEXT_ALL_ROWS: usize = 1000;
