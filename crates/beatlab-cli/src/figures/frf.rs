//! FRF figures: the Bode plot (|H| and phase against f, log axes) and the
//! Nyquist plot (Im H against Re H), one curve per output.

use beatlab::facade::{Complex, FrfPeak, FrfSummary};
use beatlab_plot::{
    escape, undamped_limit_degrees, unwrap_degrees, Annotation, Figure, LinePanel, Series,
};

/// What the FRF figures draw: output names, the grid (Hz), H per output
/// and the run's summary.
pub struct FrfData<'a> {
    pub names: &'a [String],
    pub freqs: &'a [f64],
    pub values: &'a [Vec<Complex>],
    pub summary: &'a FrfSummary,
}

/// Points with f > 0 (for the log axis) and finite values.
fn finite_log(freqs: &[f64], y: impl Iterator<Item = f64>) -> (Vec<f64>, Vec<f64>) {
    freqs
        .iter()
        .zip(y)
        .filter(|(f, v)| **f > 0.0 && v.is_finite())
        .map(|(f, v)| (*f, v))
        .unzip()
}

/// What drives H, for a title: "a force at x1" or "the motion of road"
/// ("receptance to x1" read as the response at x1).
fn excitation(s: &FrfSummary) -> String {
    match s.input_kind {
        "base" => format!("the motion of {}", escape(&s.input)),
        _ => format!("a force at {}", escape(&s.input)),
    }
}

/// `s` with its first letter upper-case (a title's first word).
fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next()
        .map_or(String::new(), |f| f.to_uppercase().chain(c).collect())
}

/// |H| (log–log) above the phase (degrees, log f), peaks marked.
pub fn bode(c: &FrfData<'_>) -> Figure {
    let s = c.summary;
    let title = format!(
        "{} ({}): the response to {}, model {}",
        capitalised(s.kind.name()),
        s.unit,
        excitation(s),
        escape(&s.model)
    );
    let mut mag = LinePanel::new(title, "f (Hz)", format!("|H| ({})", s.unit))
        .log_x()
        .log_y();
    // An undamped H is real: its phase is drawn as the limit of light
    // damping (beatlab_plot::undamped_limit_degrees), said in the title.
    let real = c.values.iter().flatten().all(|z| z.im == 0.0);
    let phase_title = if real {
        "Phase of H (undamped: the ζ → 0 limit, −180° at each resonance, +180° at each antiresonance)"
    } else {
        "Phase of H (unwrapped)"
    };
    let mut phase = LinePanel::new(phase_title, "f (Hz)", "phase ∠H (°)").log_x();
    for (i, (name, h)) in c.names.iter().zip(c.values).enumerate() {
        let (f, m) = finite_log(c.freqs, h.iter().map(|z| z.norm()));
        let (f, m): (Vec<f64>, Vec<f64>) = f.into_iter().zip(m).filter(|(_, m)| *m > 0.0).unzip();
        mag = mag.series(Series::new(escape(name), f, m).color(i).width(2));
        let (f, p) = if real {
            let (f, re) = finite_log(c.freqs, h.iter().map(|z| z.re));
            (f, undamped_limit_degrees(&re))
        } else {
            let (f, p) = finite_log(c.freqs, h.iter().map(|z| z.im.atan2(z.re).to_degrees()));
            (f, unwrap_degrees(&p))
        };
        phase = phase.series(Series::new(escape(name), f, p).color(i).width(2));
    }
    for a in peak_marks(&s.peaks) {
        mag = mag.annotation(a);
    }
    Figure::new(vec![mag.into(), phase.into()])
        .columns(1)
        .panel_size(760, 420)
}

/// The peaks' marks: a finite peak is a point on its own curve, labelled
/// with its output and frequency (a damped mode peaks at a slightly
/// different f in each output, so one line per output stacked 2–3 dashed
/// lines on one mode); an undamped resonance (|H| = ∞) is one dashed line
/// per frequency, however many outputs share it, named by its output only
/// when it is the only one.
fn peak_marks(peaks: &[FrfPeak]) -> Vec<Annotation> {
    let label = |output: Option<&str>, f: f64| match output {
        Some(o) => format!("{} {} Hz", escape(o), super::number(f, 4)),
        None => format!("{} Hz", super::number(f, 4)),
    };
    let mut marks: Vec<Annotation> = peaks
        .iter()
        .filter(|p| p.magnitude.is_finite() && p.magnitude > 0.0)
        .map(|p| {
            Annotation::point(
                p.frequency_hz,
                p.magnitude,
                label(Some(&p.output), p.frequency_hz),
            )
        })
        .collect();
    let mut lines: Vec<(f64, Vec<&str>)> = Vec::new();
    for p in peaks.iter().filter(|p| !p.magnitude.is_finite()) {
        match lines
            .iter_mut()
            .find(|(f, _)| (f - p.frequency_hz).abs() <= 1e-9 * f.abs())
        {
            Some((_, outputs)) => outputs.push(&p.output),
            None => lines.push((p.frequency_hz, vec![&p.output])),
        }
    }
    marks.extend(lines.into_iter().map(|(f, outputs)| {
        Annotation::vline(f, label((outputs.len() == 1).then(|| outputs[0]), f))
    }));
    marks
}

/// Im H against Re H, equal axes.
pub fn nyquist(c: &FrfData<'_>) -> Figure {
    let s = c.summary;
    let mut p = LinePanel::new(
        format!(
            "Nyquist plot of the {}: the response to {}, model {}",
            s.kind.name(),
            excitation(s),
            escape(&s.model)
        ),
        format!("Re H ({})", s.unit),
        format!("Im H ({})", s.unit),
    )
    .equal_aspect();
    for (i, (name, h)) in c.names.iter().zip(c.values).enumerate() {
        let (re, im): (Vec<f64>, Vec<f64>) = h
            .iter()
            .filter(|z| z.re.is_finite() && z.im.is_finite())
            .map(|z| (z.re, z.im))
            .unzip();
        p = p.series(Series::new(escape(name), re, im).color(i).width(2));
        for a in nyquist_marks(name, c.freqs, h, &s.peaks, i == 0) {
            p = p.annotation(a);
        }
    }
    Figure::new(vec![p.into()]).columns(1).panel_size(760, 620)
}

/// Frequencies on a Nyquist curve: the sample nearest each finite peak of
/// `name`, and on the `first` curve its first finite sample ("f from …
/// Hz": where f starts, so the direction of increasing f reads off the
/// curves; every curve starts at the same f, often at the same point).
fn nyquist_marks(
    name: &str,
    freqs: &[f64],
    h: &[Complex],
    peaks: &[FrfPeak],
    first: bool,
) -> Vec<Annotation> {
    let finite = |k: usize| h[k].re.is_finite() && h[k].im.is_finite();
    let mut marks = Vec::new();
    if let Some(k) = (0..h.len().min(freqs.len())).find(|&k| first && finite(k)) {
        let label = format!("f from {} Hz", super::number(freqs[k], 3));
        marks.push(Annotation::point(h[k].re, h[k].im, label));
    }
    for peak in peaks
        .iter()
        .filter(|q| q.output == name && q.magnitude.is_finite())
    {
        let nearest = (0..h.len().min(freqs.len()))
            .filter(|&k| finite(k))
            .min_by(|&a, &b| {
                (freqs[a] - peak.frequency_hz)
                    .abs()
                    .total_cmp(&(freqs[b] - peak.frequency_hz).abs())
            });
        if let Some(k) = nearest {
            let label = format!("{} Hz", super::number(freqs[k], 4));
            marks.push(Annotation::point(h[k].re, h[k].im, label));
        }
    }
    marks
}
