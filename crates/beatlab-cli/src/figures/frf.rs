//! FRF figures: the Bode plot (|H| and phase against f, log axes) and the
//! Nyquist plot (Im H against Re H), one curve per output.

use beatlab::facade::{Complex, FrfSummary};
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
        "{} {} to {} ({}), model {}",
        capitalised(s.input_kind),
        s.kind.name(),
        escape(&s.input),
        s.unit,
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
    for p in &s.peaks {
        mag = mag.annotation(Annotation::vline(
            p.frequency_hz,
            format!(
                "{} {} Hz",
                escape(&p.output),
                super::number(p.frequency_hz, 4)
            ),
        ));
    }
    Figure::new(vec![mag.into(), phase.into()])
        .columns(1)
        .panel_size(760, 420)
}

/// Im H against Re H, equal axes.
pub fn nyquist(c: &FrfData<'_>) -> Figure {
    let s = c.summary;
    let mut p = LinePanel::new(
        format!(
            "Nyquist plot of the {} to {}, model {}",
            s.kind.name(),
            escape(&s.input),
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
    }
    Figure::new(vec![p.into()]).columns(1).panel_size(760, 620)
}
