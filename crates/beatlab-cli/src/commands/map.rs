//! `beatlab map`: a quantity over two parameters, streamed to map.npy and
//! map.csv chunk by chunk, with summary.json; all three files appear only
//! when the whole run succeeded.

use super::progress::Progress;
use super::{load_study, parse_range};
use crate::cli::{LogAxes, MapArgs, MapFile};
use crate::export::MapCsv;
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use anyhow::Context;
use beatlab::facade::{
    Axis, Coalescence, CoalescenceLine, Location, MapChunk, MapOptions, MapSummary, NpyWriter,
    Quantity, Spacing,
};
use std::fmt::Write as _;
use std::io::Write;

pub fn run(args: &MapArgs) -> anyhow::Result<()> {
    let study = load_study(&args.model)?;
    let model = study.model();
    let spacing = |log: bool| if log { Spacing::Log } else { Spacing::Linear };
    let (log_x, log_y) = match args.log {
        None => (false, false),
        Some(LogAxes::X) => (true, false),
        Some(LogAxes::Y) => (false, true),
        Some(LogAxes::Both) => (true, true),
    };
    let x = parse_range("--x", &args.x, spacing(log_x), model)?;
    let y = parse_range("--y", &args.y, spacing(log_y), model)?;
    let quantity: Quantity = args.quantity;
    let units = args.units;
    let map = study.map_plan(&MapOptions {
        x,
        y,
        quantity,
        units,
    })?;
    let [ny, nx] = map.shape();

    let want = |f: MapFile| args.files.contains(&f);
    let mut npy_file = want(MapFile::Npy)
        .then(|| AtomicFile::create(&args.out.join("map.npy")))
        .transpose()?;
    let mut csv_file = want(MapFile::Csv)
        .then(|| AtomicFile::create(&args.out.join("map.csv")))
        .transpose()?;
    let (xr, yr) = map.ranges();
    let csv_format = MapCsv::new(
        xr.parameter(),
        yr.parameter(),
        (quantity, units),
        map.xs(),
        map.ys(),
    );
    if let Some(csv) = csv_file.as_mut() {
        csv_format.write_header(csv.writer())?;
    }
    let progress = Progress::new(ny as u64, "rows", args.quiet);
    let summary = {
        let mut npy = npy_file
            .as_mut()
            .map(|f| NpyWriter::new(f.writer(), &[ny, nx]))
            .transpose()?;
        let mut csv = csv_file.as_mut().map(|f| f.writer());
        let summary = map.run(|chunk: MapChunk<'_>| -> anyhow::Result<()> {
            if let Some(npy) = npy.as_mut() {
                npy.write(chunk.values)?;
            }
            if let Some(csv) = csv.as_mut() {
                csv_format.write_chunk(*csv, &chunk)?;
            }
            progress.advance(chunk.rows.len() as u64);
            Ok(())
        })?;
        if let Some(npy) = npy {
            npy.finish()?;
        }
        summary
    };
    progress.finish();
    let json = serde_json::to_string_pretty(&summary)?;
    let mut summary_file = AtomicFile::create(&args.out.join("summary.json"))?;
    writeln!(summary_file.writer(), "{json}")?;
    let files: Vec<AtomicFile> = npy_file
        .into_iter()
        .chain(csv_file)
        .chain(std::iter::once(summary_file))
        .collect();
    let paths: Vec<String> = files
        .iter()
        .map(|f| f.path().display().to_string())
        .collect();
    commit_all(files)?;
    // A data file of an earlier run that this run did not write would no
    // longer match summary.json: remove it.
    for (kind, name) in [(MapFile::Npy, "map.npy"), (MapFile::Csv, "map.csv")] {
        let stale = args.out.join(name);
        if !want(kind) && stale.is_file() {
            std::fs::remove_file(&stale)
                .with_context(|| format!("cannot remove the stale {}", stale.display()))?;
        }
    }
    if args.json {
        println!("{json}");
    } else {
        print!("{}", render(&summary, &paths));
    }
    Ok(())
}

fn render(s: &MapSummary, paths: &[String]) -> String {
    let mut out = String::new();
    let axis = |a: &Axis| {
        format!(
            "{} = {} … {} {} ({} values)",
            a.range.parameter(),
            g(a.range.start(), 9),
            g(a.range.stop(), 9),
            a.range.unit(),
            a.range.count()
        )
    };
    let _ = writeln!(
        out,
        "map of {} ({}) in model {}, {} path",
        s.quantity.name(),
        s.unit,
        s.model,
        serde_json::to_value(s.path)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    );
    let _ = writeln!(out, "  x: {}", axis(&s.x));
    let _ = writeln!(out, "  y: {}", axis(&s.y));
    let (xn, yn) = (&s.x.range.parameter(), &s.y.range.parameter());
    let at = |l: &Location| format!("at {xn} = {}, {yn} = {}", g(l.x, 9), g(l.y, 9));
    let _ = writeln!(out, "  min          {} {}", opt_g(s.min), s.unit);
    if let Some(l) = &s.argmax {
        let _ = writeln!(
            out,
            "  max          {} {} {}",
            opt_g(l.value),
            s.unit,
            at(l)
        );
    }
    if s.max.is_none() {
        if let Some(l) = &s.argmax_finite {
            let _ = writeln!(
                out,
                "  max (finite) {} {} {}",
                opt_g(l.value),
                s.unit,
                at(l)
            );
        }
    }
    let _ = writeln!(out, "  degenerate cells (ω1 = ω2): {}", s.degenerate_cells);
    if s.coalescence.is_empty() {
        let _ = writeln!(out, "no coalescence (ω1 = ω2) inside the domain");
    } else {
        let _ = writeln!(
            out,
            "coalescence (ω1 = ω2, T_b → ∞), located by solving K = λM:"
        );
        // Many points on one grid line are a curve of coalescence (e.g. an
        // uncoupled parameter value): say so, and show its two ends.
        let n = s.coalescence.len();
        let line = s.coalescence_line().map(|l| match l {
            CoalescenceLine::X(x) => format!("{xn} = {} {}", g(x, 12), s.x.range.unit()),
            CoalescenceLine::Y(y) => format!("{yn} = {} {}", g(y, 12), s.y.range.unit()),
        });
        let shown: Vec<&Coalescence> = match &line {
            Some(l) => {
                let _ = writeln!(
                    out,
                    "  {n} points, all on the line {l}: ω1 = ω2 along it (a curve of coalescence, not isolated points); its ends:"
                );
                vec![&s.coalescence[0], &s.coalescence[n - 1]]
            }
            None => s.coalescence.iter().collect(),
        };
        for c in shown {
            let _ = writeln!(
                out,
                "  {xn} = {} {}, {yn} = {} {}: ω = {} rad/s (relative gap {})",
                g(c.x, 12),
                s.x.range.unit(),
                g(c.y, 12),
                s.y.range.unit(),
                g(c.omega_rad_s, 10),
                g(c.gap_relative, 2)
            );
        }
    }
    let _ = writeln!(out, "wrote {}", paths.join(", "));
    out
}

fn opt_g(v: Option<f64>) -> String {
    v.map_or_else(|| "∞".to_string(), |x| g(x, 9))
}
