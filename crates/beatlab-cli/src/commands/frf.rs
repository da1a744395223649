//! `beatlab frf`: frequency response functions of an excited model, damped
//! or not.

use super::{flagged, load_study};
use crate::cli::{FrfArgs, FrfKindArg};
use crate::export::write_frf_csv;
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use anyhow::{bail, Result};
use beatlab::error::OptionError;
use beatlab::facade::{
    grid, parse_frequency, AngleCount, DampingClass, Frequencies, FrequencyUnit, FrfKind,
    FrfOptions, FrfPath, FrfResult, MinimumKind, Spacing,
};
use std::io::Write;

/// What `frf` and `plot frf`/`plot nyquist` share.
pub struct Request<'a> {
    pub study: &'a beatlab::Study,
    pub input: &'a str,
    pub outputs: &'a [String],
    pub freq: &'a str,
    pub log: bool,
    pub kind: FrfKindArg,
}

/// Computes H: the arguments read into [`FrfOptions`],
/// [`beatlab::Study::frf`], its errors named by the flags.
pub fn compute(r: &Request<'_>) -> Result<FrfResult> {
    let spacing = if r.log { Spacing::Log } else { Spacing::Linear };
    let frequencies = parse_grid(r.freq, spacing)?;
    let kind: FrfKind = r.kind;
    let options = FrfOptions {
        kind,
        ..FrfOptions::new(r.input, r.outputs, frequencies)
    };
    r.study.frf(&options).map_err(|e| match e {
        beatlab::Error::Options(OptionError::Invalid { option, cause }) => match option {
            "input" => anyhow::Error::from(*cause).context(format!("--input {}", r.input)),
            "outputs" => {
                anyhow::Error::from(*cause).context(format!("--output {}", r.outputs.join(" ")))
            }
            _ => flagged(*cause).into(),
        },
        e => e.into(),
    })
}

pub fn run(args: &FrfArgs) -> Result<()> {
    let study = load_study(&args.model)?;
    let c = compute(&Request {
        study: &study,
        input: &args.input,
        outputs: &args.outputs,
        freq: &args.freq,
        log: args.log,
        kind: args.kind,
    })?;
    let (names, freqs, values, summary) = (&c.names, &c.frequencies_hz, &c.values, &c.summary);
    let json = serde_json::to_string_pretty(&summary)?;
    let mut csv = AtomicFile::create(&args.out.join("frf.csv"))?;
    let mut sum = AtomicFile::create(&args.out.join("summary.json"))?;
    let unit = args.units.unwrap_or(FrequencyUnit::Hz);
    let f = |hz: f64| unit.convert(hz, AngleCount::Turns);
    write_frf_csv(csv.writer(), names, (freqs, unit), values)?;
    writeln!(sum.writer(), "{json}")?;
    commit_all(vec![csv, sum])?;
    if args.json {
        println!("{json}");
        return Ok(());
    }
    let how = match (summary.damping, summary.path) {
        (DampingClass::None, _) => "undamped model: modal superposition, no damping".to_string(),
        (class, path) => format!(
            "{} damping, {} path",
            class.name(),
            match path {
                FrfPath::Modal => "modal",
                FrfPath::Direct => "direct",
            }
        ),
    };
    println!(
        "{} {} of {} to {} on {}: {} frequencies {}–{} {unit} ({how}, {})",
        summary.input_kind,
        summary.kind.name(),
        names.join(", "),
        args.input,
        summary.model,
        freqs.len(),
        g(f(freqs[0]), 6),
        g(f(freqs[freqs.len() - 1]), 6),
        summary.unit
    );
    for p in &summary.peaks {
        println!(
            "peak {:>6}: {} {unit}, |H| = {}, half-power bandwidth {}, ζ ≈ {}",
            p.output,
            g(f(p.frequency_hz), 9),
            g(p.magnitude, 6),
            p.half_power_bandwidth_hz
                .map_or("—".into(), |b| format!("{} {unit}", g(f(b), 6))),
            match (p.half_power_bandwidth_hz, p.damping_ratio_estimate) {
                (_, Some(z)) => g(z, 4),
                (Some(_), None) => "— (withheld: the half-power points are lopsided, \
                                    not an isolated mode's)"
                    .to_string(),
                (None, None) => "—".to_string(),
            }
        );
    }
    for a in &summary.antiresonances {
        match a.kind {
            MinimumKind::Antiresonance => println!(
                "antiresonance {:>6}: {} {unit}, |H| = {}",
                a.output,
                g(f(a.frequency_hz), 9),
                g(a.magnitude, 6)
            ),
            MinimumKind::MinimumBetweenPeaks => println!(
                "minimum       {:>6}: {} {unit}, |H| = {} (between peaks, not an antiresonance: the undamped H has no zero there)",
                a.output,
                g(f(a.frequency_hz), 9),
                g(a.magnitude, 6)
            ),
        }
    }
    println!("wrote {}", args.out.display());
    Ok(())
}

/// A frequency in Hz: a bare number, or with any unit of frequency (Hz,
/// kHz, rpm, cpm, rad/s, deg/s), converted into Hz (`"6.2832 rad/s"` is 1 Hz).
pub(super) fn parse_hz(field: &str, v: &str) -> Result<f64> {
    Ok(parse_frequency(field, v, AngleCount::Turns)?)
}

/// START:STOP:COUNT, frequencies in Hz unless a unit is given.
fn parse_grid(text: &str, spacing: Spacing) -> Result<Frequencies> {
    let Ok([a, b, c]) = grid::split(text) else {
        bail!("--freq = \"{text}\": expected START:STOP:COUNT, e.g. 0.1:50:2000 (Hz)");
    };
    let q = parse_hz;
    let start = q("--freq START", a)?;
    let stop = q("--freq STOP", b)?;
    let count = grid::parse_count(c).map_err(|e| {
        let what = format!("--freq COUNT = \"{}\" is not a whole number", c.trim());
        match e.source() {
            Some(source) => anyhow::Error::new(source.clone()).context(what),
            None => anyhow::anyhow!(what),
        }
    })?;
    Ok(Frequencies::Range {
        start_hz: start,
        stop_hz: stop,
        count,
        spacing,
    })
}
