//! The figures of `beatlab identify`:
//!
//! - [`stabilisation`]: the measured spectrum (amplitude spectra of a time
//!   record, or |H| of measured FRFs; log scale) above the stabilisation
//!   diagram — model order against frequency, one marker (shape and colour)
//!   per pole status, the selected modes f_i marked on both panels;
//! - [`frf_fit`]: measured against synthesized FRFs (LSCF/LSFD), |H| and
//!   phase, log frequency;
//! - [`comparison`]: the identified frequencies' relative error against
//!   the model's per mode (±2σ drawn as a bar), and the MAC matrix of identified against model shapes as a
//!   heat map with each cell's value written in it.
//!
//! Each takes plain vectors (the command adapts the facade's results), so
//! it draws exactly what the text and the CSVs report.

use super::number;
use beatlab::facade::{Choice, IdentifyResult, MeasuredSpectrum, PoleStatus, SpectrumOf};
use beatlab_plot::{
    escape, unwrap_degrees, Annotation, Figure, LinePanel, MapPanel, Scale, Series, Style,
};

/// The most points a spectrum curve keeps: above, each group of lines is
/// drawn as its largest value (peaks stay, the files stay small).
const MAX_CURVE_POINTS: usize = 4000;

/// The palette index of each status (the marker's shape follows it): grey
/// for new poles, then olive, purple, cyan, and red for stable ones.
fn status_color(s: PoleStatus) -> usize {
    match s {
        PoleStatus::New => 7,
        PoleStatus::Frequency => 8,
        PoleStatus::FrequencyDamping => 4,
        PoleStatus::FrequencyShape => 9,
        PoleStatus::Stable => 3,
    }
}

/// `(f, y)` reduced to at most [`MAX_CURVE_POINTS`] by keeping the largest
/// `y` of each group of consecutive points (positive finite values only).
fn peaks_kept(f: &[f64], y: &[f64], band: (f64, f64)) -> (Vec<f64>, Vec<f64>) {
    let pts: Vec<(f64, f64)> = f
        .iter()
        .zip(y)
        .filter(|(f, y)| **f >= band.0 && **f <= band.1 && y.is_finite() && **y > 0.0)
        .map(|(f, y)| (*f, *y))
        .collect();
    let group = pts.len().div_ceil(MAX_CURVE_POINTS).max(1);
    pts.chunks(group)
        .map(|c| {
            c.iter().copied().fold(
                (f64::NAN, f64::NEG_INFINITY),
                |m, p| if p.1 > m.1 { p } else { m },
            )
        })
        .unzip()
}

/// The spectrum above the stabilisation diagram, over `band` (Hz).
pub fn stabilisation(
    r: &IdentifyResult,
    spectrum: &MeasuredSpectrum,
    band: (f64, f64),
    title: &str,
) -> Figure {
    let (y_label, what) = match (spectrum.of, spectrum.unit()) {
        (SpectrumOf::FrfMagnitude(kind), Some(unit)) => {
            (format!("|H| ({unit})"), format!("measured {}", kind.name()))
        }
        _ => (
            "amplitude (SI: m, m/s or m/s²)".to_string(),
            "amplitude spectra (Hann window)".to_string(),
        ),
    };
    let mut top = LinePanel::new(
        format!("{} — {what}", escape(title)),
        "frequency f (Hz)",
        y_label,
    )
    .log_y()
    .x_range(band.0, band.1);
    for (j, (name, m)) in spectrum
        .channels
        .iter()
        .zip(&spectrum.magnitude)
        .enumerate()
    {
        let (f, y) = peaks_kept(&spectrum.frequencies_hz, m, band);
        if !f.is_empty() {
            top = top.series(Series::new(escape(name), f, y).color(j).width(1));
        }
    }
    let mut diagram = LinePanel::new(
        format!("Stabilisation diagram ({})", r.method.name()),
        "frequency f (Hz)",
        "model order",
    )
    .x_range(band.0, band.1);
    for status in PoleStatus::ALL.iter().copied() {
        let (f, o): (Vec<f64>, Vec<f64>) = r
            .diagram
            .orders
            .iter()
            .flat_map(|o| {
                o.poles
                    .iter()
                    .filter(move |p| p.status == status)
                    .map(move |p| (p.frequency_hz, o.order as f64))
            })
            .filter(|(f, _)| *f >= band.0 && *f <= band.1)
            .unzip();
        if !f.is_empty() {
            diagram = diagram.series(
                Series::new(status.name(), f, o)
                    .style(Style::Markers)
                    .color(status_color(status))
                    .width(1),
            );
        }
    }
    for (i, m) in r.modes.iter().enumerate() {
        let label = format!("f_{} = {} Hz", i + 1, number(m.undamped_frequency_hz, 5));
        top = top.annotation(Annotation::vline(m.undamped_frequency_hz, label.clone()));
        diagram = diagram.annotation(Annotation::vline(m.undamped_frequency_hz, ""));
    }
    Figure::new(vec![top.into(), diagram.into()])
        .columns(1)
        .panel_size(820, 400)
}

/// Measured and synthesized FRFs of each output: `measured[j]` and
/// `synthesized[j]` are (re, im) at `frequencies_hz`; `unit` is H's.
pub struct FrfFit<'a> {
    pub outputs: &'a [String],
    pub frequencies_hz: &'a [f64],
    pub measured: &'a [Vec<(f64, f64)>],
    pub synthesized: &'a [Vec<(f64, f64)>],
    pub kind: &'a str,
    pub unit: &'a str,
}

/// |H| (log–log) above the phase: measured solid, synthesized dashed.
pub fn frf_fit(c: &FrfFit<'_>) -> Figure {
    let mut mag = LinePanel::new(
        format!(
            "Measured and synthesized {} (LSCF poles, LSFD residues)",
            c.kind
        ),
        "f (Hz)",
        format!("|H| ({})", c.unit),
    )
    .log_x()
    .log_y();
    let mut phase = LinePanel::new("Phase of H (unwrapped)", "f (Hz)", "phase ∠H (°)").log_x();
    for (j, name) in c.outputs.iter().enumerate() {
        for (h, what, style) in [
            (&c.measured[j], "measured", Style::Line),
            (&c.synthesized[j], "synthesized", Style::Dashed),
        ] {
            let keep: Vec<usize> = (0..c.frequencies_hz.len())
                .filter(|&k| c.frequencies_hz[k] > 0.0 && h[k].0.is_finite() && h[k].1.is_finite())
                .collect();
            let f: Vec<f64> = keep.iter().map(|&k| c.frequencies_hz[k]).collect();
            let m: Vec<f64> = keep.iter().map(|&k| h[k].0.hypot(h[k].1)).collect();
            let p: Vec<f64> = keep
                .iter()
                .map(|&k| h[k].1.atan2(h[k].0).to_degrees())
                .collect();
            let label = format!("{} {what}", escape(name));
            mag = mag.series(
                Series::new(label.clone(), f.clone(), m)
                    .style(style)
                    .color(j)
                    .width(2),
            );
            phase = phase.series(
                Series::new(label, f, unwrap_degrees(&p))
                    .style(style)
                    .color(j)
                    .width(2),
            );
        }
    }
    Figure::new(vec![mag.into(), phase.into()])
        .columns(1)
        .panel_size(820, 420)
}

/// One identified mode paired with a model mode.
pub struct Pair {
    /// The model's mode, 1-based.
    pub model_mode: usize,
    /// The model's frequency, Hz.
    pub model_hz: f64,
    /// The identified undamped frequency, Hz, and its σ.
    pub identified_hz: f64,
    pub sigma_hz: f64,
}

/// The identified modes against a model's.
pub struct Comparison<'a> {
    /// The model's name.
    pub model: &'a str,
    /// The paired modes.
    pub pairs: Vec<Pair>,
    /// `mac[i][j]`: model mode i + 1 against identified mode j + 1, in [0, 1].
    pub mac: &'a [Vec<f64>],
    /// The beat period T_b measured (poles) and the model's, s.
    pub beat_period_s: Option<(f64, f64)>,
}

/// Cells of the MAC heat map drawn per matrix entry (the map interpolates
/// between nodes; this many nodes per cell keep its edges sharp).
const NODES_PER_CELL: usize = 24;

/// Frequencies per paired mode (left) and the MAC matrix (right).
pub fn comparison(c: &Comparison<'_>) -> Figure {
    let mut title = format!("Identified vs model {}", escape(c.model));
    if let Some((measured, model)) = c.beat_period_s {
        title.push_str(&format!(
            ": T_b = {} s measured, {} s model",
            number(measured, 4),
            number(model, 4)
        ));
    }
    // The relative error (f̂ − f)/f in %, its ±2σ bar, each point named by
    // the model's frequency.
    let pct = |f: f64, p: &Pair| 100.0 * (f - p.model_hz) / p.model_hz;
    let x: Vec<f64> = c.pairs.iter().map(|p| p.model_mode as f64).collect();
    let top = c.pairs.iter().map(|p| p.model_mode).max().unwrap_or(1) as f64 + 0.5;
    let mut freq = LinePanel::new(title, "model mode i", "(f̂_i − f_i)/f_i (%)")
        .index_x()
        .x_range(0.5, top)
        .series(
            Series::new(
                "identified",
                x,
                c.pairs.iter().map(|p| pct(p.identified_hz, p)).collect(),
            )
            .style(Style::Markers)
            .color(1)
            .width(2),
        )
        .series(
            Series::new("model", vec![0.5, top], vec![0.0, 0.0])
                .style(Style::Dashed)
                .color(0)
                .width(1),
        );
    for (k, p) in c.pairs.iter().enumerate() {
        let x = p.model_mode as f64;
        let (lo, hi) = (
            pct(p.identified_hz - 2.0 * p.sigma_hz, p),
            pct(p.identified_hz + 2.0 * p.sigma_hz, p),
        );
        freq = freq
            .series(
                Series::new(
                    if k == 0 { "identified ± 2σ" } else { "" },
                    vec![x, x],
                    vec![lo, hi],
                )
                .color(1)
                .width(2),
            )
            .annotation(Annotation::point(
                x,
                pct(p.identified_hz, p),
                format!("f_{} = {} Hz", p.model_mode, number(p.model_hz, 5)),
            ));
    }
    let mut panels = vec![freq.into()];
    let (nm, ni) = (c.mac.len(), c.mac.first().map_or(0, Vec::len));
    if nm > 0 && ni > 0 {
        panels.push(mac_map(c.mac, nm, ni).into());
    }
    let columns = panels.len();
    Figure::new(panels).columns(columns).panel_size(620, 480)
}

/// The MAC matrix (`mac[i][j]`, model i, identified j) as flat cells:
/// [`NODES_PER_CELL`]² nodes per cell, each holding its cell's value;
/// colour range [0, 1], each cell's value written at its centre.
fn mac_map(mac: &[Vec<f64>], nm: usize, ni: usize) -> MapPanel {
    let nodes = |n: usize| -> Vec<f64> {
        (0..n * NODES_PER_CELL)
            .map(|k| 0.5 + (k as f64 + 0.5) / NODES_PER_CELL as f64)
            .collect()
    };
    let (x, y) = (nodes(ni), nodes(nm));
    let cell = |v: f64, n: usize| ((v - 0.5).floor() as usize).min(n - 1);
    let values: Vec<f64> = y
        .iter()
        .flat_map(|&yv| x.iter().map(move |&xv| (xv, yv)))
        .map(|(xv, yv)| mac[cell(yv, nm)][cell(xv, ni)])
        .collect();
    let mut p = MapPanel::new(
        "MAC of model and identified shapes",
        "identified mode j",
        "model mode i",
        x,
        y,
        values,
    )
    .color_range(0.0, 1.0)
    .colorbar_label("MAC");
    p.x_scale = Scale::Index;
    p.y_scale = Scale::Index;
    for (i, row) in mac.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            p = p.point(Annotation::point(
                (j + 1) as f64,
                (i + 1) as f64,
                number(*v, 3),
            ));
        }
    }
    p
}
