//! The files of `beatlab identify --out DIR`, each an [`AtomicFile`] that
//! the command commits with the others (none on an error):
//!
//! - `stabilisation.csv`: one row per pole of the diagram, columns
//!   `order,frequency_hz,damping_ratio,status` (status: new, frequency,
//!   frequency-damping, frequency-shape, stable);
//! - `modes.csv`: one row per physical mode, columns `mode,frequency_hz,
//!   damped_frequency_hz,damping_ratio,mpc,sigma_frequency_hz,
//!   sigma_damping_ratio,stable_orders`, then `NAME_re,NAME_im` per channel
//!   (the complex shape, largest component 1 + 0i);
//! - `summary.json`: the run's result (what `--json` prints);
//! - the figures, PNG and SVG ([`crate::figures::identify`]).
//!
//! Numbers are shortest round-trip (as every CSV of the CLI).

use crate::export::push_f64;
use crate::figures::identify;
use crate::output::AtomicFile;
use anyhow::Result;
use beatlab::facade::{
    Choice, Comparison, FrfRecord, IdentifiedMode, IdentifyResult, Measurement,
    StabilisationDiagram,
};
use beatlab_plot::{render_png, render_svg, Figure};
use std::io::Write;
use std::path::Path;

/// `stabilisation.csv`.
pub fn write_diagram_csv(w: &mut dyn Write, d: &StabilisationDiagram) -> std::io::Result<()> {
    let mut line = Vec::new();
    let mut buf = zmij::Buffer::new();
    w.write_all(b"order,frequency_hz,damping_ratio,status\n")?;
    for o in &d.orders {
        for p in &o.poles {
            line.clear();
            line.extend_from_slice(o.order.to_string().as_bytes());
            line.push(b',');
            push_f64(&mut line, p.frequency_hz, &mut buf);
            line.push(b',');
            push_f64(&mut line, p.damping_ratio, &mut buf);
            line.push(b',');
            line.extend_from_slice(p.status.name().as_bytes());
            line.push(b'\n');
            w.write_all(&line)?;
        }
    }
    Ok(())
}

/// `modes.csv`.
pub fn write_modes_csv(
    w: &mut dyn Write,
    channels: &[String],
    modes: &[IdentifiedMode],
) -> std::io::Result<()> {
    let mut head = String::from(
        "mode,frequency_hz,damped_frequency_hz,damping_ratio,mpc,sigma_frequency_hz,sigma_damping_ratio,stable_orders",
    );
    for c in channels {
        head.push_str(&format!(",{c}_re,{c}_im"));
    }
    writeln!(w, "{head}")?;
    let mut line = Vec::new();
    let mut buf = zmij::Buffer::new();
    for (i, m) in modes.iter().enumerate() {
        line.clear();
        line.extend_from_slice((i + 1).to_string().as_bytes());
        for v in [
            m.undamped_frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio,
            m.mpc,
            m.uncertainty.frequency_hz,
            m.uncertainty.damping_ratio,
        ] {
            line.push(b',');
            push_f64(&mut line, v, &mut buf);
        }
        line.push(b',');
        line.extend_from_slice(m.stable_orders.to_string().as_bytes());
        for z in &m.shape {
            line.push(b',');
            push_f64(&mut line, z.re, &mut buf);
            line.push(b',');
            push_f64(&mut line, z.im, &mut buf);
        }
        line.push(b'\n');
        w.write_all(&line)?;
    }
    Ok(())
}

/// `DIR/STEM.png` and `DIR/STEM.svg` of `figure`, rendered in parallel.
pub fn figure(dir: &Path, stem: &str, figure: &Figure) -> Result<[AtomicFile; 2]> {
    let (png, svg) = rayon::join(|| render_png(figure), || render_svg(figure));
    let mut p = AtomicFile::create(&dir.join(format!("{stem}.png")))?;
    p.writer().write_all(&png?)?;
    let mut s = AtomicFile::create(&dir.join(format!("{stem}.svg")))?;
    s.writer().write_all(svg?.as_bytes())?;
    Ok([p, s])
}

/// A file of `dir` filled by `fill`.
pub fn file(
    dir: &Path,
    name: &str,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<AtomicFile> {
    let mut f = AtomicFile::create(&dir.join(name))?;
    fill(f.writer())?;
    Ok(f)
}

/// What `--out DIR` draws and writes.
pub struct Parts<'a> {
    pub measurement: &'a Measurement,
    pub result: &'a IdentifyResult,
    pub comparison: Option<&'a Comparison>,
    /// The frequencies drawn, Hz.
    pub band: (f64, f64),
    /// The record's name (the figures' titles).
    pub record: &'a str,
    /// summary.json's text.
    pub json: &'a str,
}

/// Every file of `--out DIR` (module documentation).
pub fn write_dir(dir: &Path, p: &Parts<'_>) -> Result<Vec<AtomicFile>> {
    let (m, r) = (p.measurement, p.result);
    let channels = super::spec::channels(m);
    let mut out = vec![
        file(dir, "stabilisation.csv", |w| {
            write_diagram_csv(w, &r.diagram)
        })?,
        file(dir, "modes.csv", |w| write_modes_csv(w, channels, &r.modes))?,
        file(dir, "summary.json", |w| writeln!(w, "{}", p.json))?,
    ];
    let title = p.record.to_string();
    let diagram = identify::stabilisation(r, &m.spectrum(), p.band, &title);
    out.extend(figure(dir, "stabilisation", &diagram)?);
    if let (Measurement::Frf(measured), Some(fit)) = (m, &r.synthesized) {
        out.extend(figure(dir, "frf-fit", &frf_fit(measured, fit))?);
    }
    if let Some(c) = p.comparison {
        out.extend(figure(
            dir,
            "comparison",
            &identify::comparison(&comparison(c)),
        )?);
    }
    Ok(out)
}

/// The figure's view of a [`Comparison`]: the paired modes by model mode.
fn comparison(c: &Comparison) -> identify::Comparison<'_> {
    identify::Comparison {
        model: &c.model,
        pairs: c
            .pairs
            .iter()
            .map(|p| identify::Pair {
                model_mode: p.model_mode,
                model_hz: p.model_frequency_hz,
                identified_hz: p.identified_frequency_hz,
                sigma_hz: p.identified_frequency_sigma_hz,
            })
            .collect(),
        mac: &c.mac,
        beat_period_s: c.poles_beat_period_s.zip(c.model_beat_period_s),
    }
}

/// The measured FRFs on the lines the fit was made on (those of
/// `fit.frequencies_hz`, copies of measured lines) beside the fit.
fn frf_fit(measured: &FrfRecord, fit: &FrfRecord) -> Figure {
    let split = |r: &FrfRecord, rows: &[usize]| -> Vec<Vec<(f64, f64)>> {
        let p = r.outputs.len();
        (0..p)
            .map(|j| {
                rows.iter()
                    .map(|&k| (r.values[k * p + j].re, r.values[k * p + j].im))
                    .collect()
            })
            .collect()
    };
    let lines: Vec<usize> = fit
        .frequencies_hz
        .iter()
        .filter_map(|f| measured.frequencies_hz.iter().position(|g| g == f))
        .collect();
    let all: Vec<usize> = (0..fit.frequencies_hz.len()).collect();
    let (m, s) = if lines.len() == all.len() {
        (split(measured, &lines), split(fit, &all))
    } else {
        // Lines that are not the measured ones: draw the fit alone.
        (
            vec![vec![(f64::NAN, f64::NAN); all.len()]; fit.outputs.len()],
            split(fit, &all),
        )
    };
    identify::frf_fit(&identify::FrfFit {
        outputs: &fit.outputs,
        frequencies_hz: &fit.frequencies_hz,
        measured: &m,
        synthesized: &s,
        kind: fit.kind.name(),
        unit: beatlab::facade::measured_frf_unit(fit.kind),
    })
}
