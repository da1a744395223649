//! Frequency-domain panels: FFT amplitude spectra with the analytic
//! frequencies marked (7), and analytic-vs-numerical frequency errors (8).

use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::{LineKind, Simulation};
use beatlab_plot::{escape, round_end, Annotation, LinePanel, Series, Style};

/// Panel 7: one-sided amplitude spectrum of each coordinate up to 2·f_max
/// (log amplitude), with vertical lines at the natural frequencies.
pub fn spectrum(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let fmax = modes
        .modes
        .iter()
        .fold(0.0f64, |m, x| m.max(x.frequency_hz));
    // The axis ends at the tick at or above 2·f_max (12 Hz, not 11.4 Hz).
    let f_hi = if fmax > 0.0 {
        round_end(0.0, 2.0 * fmax)
    } else {
        f64::INFINITY
    };
    let mut p = LinePanel::new(
        format!(
            "(7) FFT amplitude spectra ({} window, Δf = {:.3} Hz)",
            match sim.summary.window.as_str() {
                "hann" => "Hann",
                "rect" | "rectangular" => "rectangular",
                other => other,
            },
            sim.summary.spectrum_resolution_hz
        ),
        "frequency f (Hz)",
        "amplitude (m)",
    )
    .log_y();
    if f_hi.is_finite() {
        p = p.x_range(0.0, f_hi);
    }
    for (j, (q, s)) in modes.coordinates.iter().zip(&sim.spectra).enumerate() {
        let keep: Vec<usize> = (0..s.frequency_hz.len())
            .filter(|&k| s.frequency_hz[k] <= f_hi && s.amplitude[k] > 0.0)
            .collect();
        let f = keep.iter().map(|&k| s.frequency_hz[k]).collect();
        let a = keep.iter().map(|&k| s.amplitude[k]).collect();
        p = p.series(Series::new(escape(q), f, a).color(j).width(1));
    }
    // The lines the peaks were matched with: f_i, or f_d,i for a damped run.
    let lines = &sim.summary.spectral_lines;
    let name = match lines.natural_kind {
        LineKind::DampedMode => "d,",
        _ => "",
    };
    for m in &lines.natural {
        p = p.annotation(Annotation::vline(
            m.frequency_hz,
            format!("f_{{{name}{}}} = {:.3} Hz", m.mode, m.frequency_hz),
        ));
    }
    for f in &lines.forcing_hz {
        p = p.annotation(Annotation::vline(*f, format!("forcing {f:.3} Hz")));
    }
    p
}

/// Panel 8: |f − f_i|/f_i for each mode: the plain FFT bin (what the paper
/// did) and the refined peak, per coordinate (log scale).
pub fn frequency_errors(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let mut p = LinePanel::new(
        "(8) Frequency errors: FFT vs analytic",
        "mode i (a stem per coordinate whose spectrum shows the mode)",
        "relative error |f − f_i|/f_i",
    )
    .log_y()
    .index_x();
    let n = modes.coordinates.len();
    for (j, q) in modes.coordinates.iter().enumerate() {
        // Natural lines only (a forcing line has no mode).
        let peaks: Vec<(usize, _)> = sim
            .summary
            .spectrum_peaks
            .iter()
            .filter(|pk| &pk.coordinate == q)
            .filter_map(|pk| pk.mode.map(|m| (m, pk)))
            .collect();
        let offset = (j as f64 - (n as f64 - 1.0) / 2.0) * 0.08;
        let xs: Vec<f64> = peaks.iter().map(|(m, _)| *m as f64 + offset).collect();
        let plain: Vec<f64> = peaks
            .iter()
            .map(|(_, pk)| pk.bin_relative_error.max(1e-17))
            .collect();
        let refined: Vec<f64> = peaks
            .iter()
            .map(|(_, pk)| pk.relative_error.max(1e-17))
            .collect();
        p = p.series(
            Series::new(format!("{}: plain FFT bin", escape(q)), xs.clone(), plain)
                .style(Style::Stems)
                .color(j),
        );
        p = p.series(
            Series::new(format!("{}: refined peak", escape(q)), xs, refined)
                .style(Style::Markers)
                .color(j),
        );
    }
    let top = modes.modes.len() as f64 + 0.5;
    p.series(
        Series::new(
            if super::is_paper(modes) {
                "2 % (the paper's bound)"
            } else {
                "2 %"
            },
            vec![0.5, top],
            vec![0.02, 0.02],
        )
        .style(Style::Dashed)
        .color(7),
    )
    .x_range(0.5, top)
}
