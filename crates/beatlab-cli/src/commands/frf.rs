//! `beatlab frf`: frequency response functions of a damped, excited model.

use super::{flagged, load_model};
use crate::cli::{FrfArgs, FrfKindArg};
use crate::export::write_frf_csv;
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use anyhow::{bail, Context, Result};
use beatlab::damping::Damping;
use beatlab::frf::{frequency_grid, Excitation, Frf, FrfKind, FrfNames, FrfSummary};
use beatlab::modal::ModalAnalysis;
use beatlab::study::Spacing;
use beatlab::units::{parse_quantity, Dimension};
use std::io::Write;

/// An FRF computed for the command line: the outputs' names, the grid, H
/// per output and the summary.
pub struct Computed {
    pub names: Vec<String>,
    pub freqs: Vec<f64>,
    pub values: Vec<Vec<beatlab::frf::c64>>,
    pub summary: FrfSummary,
}

/// What `frf` and `plot frf`/`plot nyquist` share.
pub struct Request<'a> {
    pub model: &'a crate::cli::ModelArgs,
    pub input: &'a str,
    pub outputs: &'a [String],
    pub freq: &'a str,
    pub log: bool,
    pub kind: FrfKindArg,
}

/// Loads the model and computes H (arguments checked first).
pub fn compute(r: &Request<'_>) -> Result<Computed> {
    let model = load_model(r.model)?;
    let system = model.assemble()?;
    let modal = ModalAnalysis::new(&system)?;
    let damping = Damping::new(&model, &system, &modal)?;
    let coords = &system.coordinates;
    let excitation =
        Excitation::named(&model, r.input).with_context(|| format!("--input {}", r.input))?;
    let outputs = beatlab::frf::output_indices(&model, r.outputs)
        .with_context(|| format!("--output {}", r.outputs.join(" ")))?;
    let spacing = if r.log { Spacing::Log } else { Spacing::Linear };
    let freqs = parse_grid(r.freq, spacing)?;
    let kind: FrfKind = r.kind;
    let frf = Frf::new(&system, &modal, &damping, excitation, &outputs, kind)?;
    let values = frf.compute(&freqs);
    let names: Vec<String> = outputs.iter().map(|&j| coords[j].clone()).collect();
    let summary = FrfSummary::new(
        &frf,
        &FrfNames {
            model: model.name(),
            input: r.input,
            outputs: &names,
            excitation,
            spacing,
        },
        damping.class,
        &freqs,
        &values,
    );
    Ok(Computed {
        names,
        freqs,
        values,
        summary,
    })
}

pub fn run(args: &FrfArgs) -> Result<()> {
    let c = compute(&Request {
        model: &args.model,
        input: &args.input,
        outputs: &args.outputs,
        freq: &args.freq,
        log: args.log,
        kind: args.kind,
    })?;
    let (names, freqs, values, summary) = (&c.names, &c.freqs, &c.values, &c.summary);
    let json = serde_json::to_string_pretty(&summary)?;
    let mut csv = AtomicFile::create(&args.out.join("frf.csv"))?;
    let mut sum = AtomicFile::create(&args.out.join("summary.json"))?;
    write_frf_csv(csv.writer(), names, freqs, values)?;
    writeln!(sum.writer(), "{json}")?;
    commit_all(vec![csv, sum])?;
    if args.json {
        println!("{json}");
        return Ok(());
    }
    println!(
        "{} {} of {} to {} on {}: {} frequencies {}–{} Hz ({} damping, {} path, {})",
        summary.input_kind,
        summary.kind.name(),
        names.join(", "),
        args.input,
        summary.model,
        freqs.len(),
        g(freqs[0], 6),
        g(freqs[freqs.len() - 1], 6),
        summary.damping.name(),
        match summary.path {
            beatlab::frf::FrfPath::Modal => "modal",
            beatlab::frf::FrfPath::Direct => "direct",
        },
        summary.unit
    );
    for p in &summary.peaks {
        println!(
            "peak {:>6}: {} Hz, |H| = {}, half-power bandwidth {}, ζ ≈ {}",
            p.output,
            g(p.frequency_hz, 9),
            g(p.magnitude, 6),
            p.half_power_bandwidth_hz
                .map_or("—".into(), |b| format!("{} Hz", g(b, 6))),
            p.damping_ratio_estimate.map_or("—".into(), |z| g(z, 4))
        );
    }
    for a in &summary.antiresonances {
        println!(
            "antiresonance {:>6}: {} Hz, |H| = {}",
            a.output,
            g(a.frequency_hz, 9),
            g(a.magnitude, 6)
        );
    }
    println!("wrote {}", args.out.display());
    Ok(())
}

/// A frequency in Hz (a bare number, or with a unit of frequency; rad/s is
/// refused so that ω is never taken for f).
pub(super) fn parse_hz(field: &str, v: &str) -> Result<f64> {
    if v.contains("rad") {
        bail!(
            "{field} = \"{}\": give frequencies in Hz (or kHz), not rad/s",
            v.trim()
        );
    }
    let q = parse_quantity(field, v, None)?;
    if let Some(d) = q.dimension {
        if d != Dimension::FREQUENCY {
            bail!(
                "{field} = \"{}\" is {}, but must be a frequency",
                v.trim(),
                d.describe()
            );
        }
    }
    Ok(q.si)
}

/// START:STOP:COUNT, frequencies in Hz unless a unit is given.
fn parse_grid(text: &str, spacing: Spacing) -> Result<Vec<f64>> {
    let Ok([a, b, c]) = beatlab::grid::split(text) else {
        bail!("--freq = \"{text}\": expected START:STOP:COUNT, e.g. 0.1:50:2000 (Hz)");
    };
    let q = parse_hz;
    let start = q("--freq START", a)?;
    let stop = q("--freq STOP", b)?;
    let count = beatlab::grid::parse_count(c).map_err(|e| {
        let what = format!("--freq COUNT = \"{}\" is not a whole number", c.trim());
        match e.source() {
            Some(source) => anyhow::Error::new(source.clone()).context(what),
            None => anyhow::anyhow!(what),
        }
    })?;
    frequency_grid(start, stop, count, spacing)
        .map_err(flagged)
        .map_err(Into::into)
}
