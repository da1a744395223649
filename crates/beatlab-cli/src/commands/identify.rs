//! `beatlab identify RECORD`: args → the record ([`Measurement`]) and
//! [`IdentifyOptions`] → [`identify`] (and, with `--model`, the comparison
//! and the update) → text or `--json`, `--out DIR` (figures, CSVs,
//! summary.json) and `--write-model`, every file committed together and
//! none on an error.

use crate::cli::IdentifyArgs;
use crate::output::{commit_all, AtomicFile};
use anyhow::Result;
use beatlab::facade::{identify, IdentifyResult, Measurement};
use std::io::Write;

mod files;
mod render;
mod spec;

/// The record of `args` (the reader names the file, line and column of
/// what it cannot read).
fn load(args: &IdentifyArgs) -> Result<Measurement> {
    let _rate = spec::rate(args)?;
    let _ = args.kind;
    anyhow::bail!(
        "{}: cannot read records yet (helper io's Measurement::load)",
        args.record.display()
    )
}

pub fn run(args: &IdentifyArgs) -> Result<()> {
    let (options, band) = spec::options(args)?;
    let measurement = load(args)?;
    let result = identify(&measurement, &options).map_err(named)?;
    let source = source(args, &measurement);
    let band = band.unwrap_or_else(|| whole_band(&measurement));
    let json = serde_json::to_string_pretty(&result)?;
    let mut out: Vec<AtomicFile> = Vec::new();
    if let Some(dir) = &args.out {
        out.extend(write_dir(dir, &measurement, &result, band, &json)?);
    }
    let paths: Vec<String> = out.iter().map(|f| f.path().display().to_string()).collect();
    commit_all(out)?;
    if args.json {
        println!("{json}");
    } else {
        let mut text = String::new();
        render::modes(&mut text, &source, &result);
        print!("{text}");
        if let Some(dir) = &args.out {
            println!("\nwrote {} files to {}", paths.len(), dir.display());
        }
    }
    std::io::stdout().flush()?;
    Ok(())
}

/// The files of `--out DIR`.
fn write_dir(
    dir: &std::path::Path,
    m: &Measurement,
    r: &IdentifyResult,
    band: (f64, f64),
    json: &str,
) -> Result<Vec<AtomicFile>> {
    let channels = channels(m);
    let mut out = vec![
        files::file(dir, "stabilisation.csv", |w| {
            files::write_diagram_csv(w, &r.diagram)
        })?,
        files::file(dir, "modes.csv", |w| {
            files::write_modes_csv(w, channels, &r.modes)
        })?,
        files::file(dir, "summary.json", |w| writeln!(w, "{json}"))?,
    ];
    let title = dir
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let diagram = crate::figures::identify::stabilisation(r, &m.spectrum(), band, &title);
    out.extend(files::figure(dir, "stabilisation", &diagram)?);
    Ok(out)
}

/// The channel (or output) names of `m`.
fn channels(m: &Measurement) -> &[String] {
    match m {
        Measurement::Time(r) => &r.channels,
        Measurement::Frf(r) => &r.outputs,
    }
}

/// The frequencies a record covers: 0 to the Nyquist frequency, or the
/// FRF's first to last line.
fn whole_band(m: &Measurement) -> (f64, f64) {
    match m {
        Measurement::Time(r) => (0.0, r.rate_hz / 2.0),
        Measurement::Frf(r) => (
            r.frequencies_hz.first().copied().unwrap_or(0.0),
            r.frequencies_hz.last().copied().unwrap_or(0.0),
        ),
    }
}

/// What the header says about the record.
fn source<'a>(args: &'a IdentifyArgs, m: &'a Measurement) -> render::Source<'a> {
    let file = args.record.to_str().unwrap_or("RECORD");
    let g = crate::format::g;
    let extent = match m {
        Measurement::Time(r) => format!("{} samples at {} Hz", r.samples(), g(r.rate_hz, 9)),
        Measurement::Frf(r) => format!(
            "{} lines {}–{} Hz, {}",
            r.frequencies_hz.len(),
            g(r.frequencies_hz.first().copied().unwrap_or(0.0), 6),
            g(r.frequencies_hz.last().copied().unwrap_or(0.0), 6),
            r.kind.name()
        ),
    };
    render::Source {
        file,
        channels: channels(m),
        extent,
    }
}

/// The library's errors with the CLI's option names.
fn named(e: beatlab::Error) -> anyhow::Error {
    anyhow::Error::new(e)
}
