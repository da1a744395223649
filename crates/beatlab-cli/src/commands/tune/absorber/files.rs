//! The files of `tune --absorber --out DIR`:
//!
//! | file | what it holds |
//! |---|---|
//! | `summary.json` | the result (as `--json` prints it) |
//! | `frf_before.csv`, `frf_after.csv` | H of the output before and after (f in Hz; re, im, abs, phase) |
//! | `frf.png` | \|H\| before and after (log–log), the optimum's peaks marked |

use crate::export::write_frf_csv;
use crate::output::AtomicFile;
use beatlab::facade::{AbsorberResult, Criterion, FrequencyUnit, FrfResult};
use beatlab_plot::{escape, render_png, Annotation, Figure, LinePanel, Series, Style};
use std::io::Write;
use std::path::Path;

/// The files, uncommitted.
pub fn files(dir: &Path, r: &AbsorberResult) -> anyhow::Result<Vec<AtomicFile>> {
    let mut summary = AtomicFile::create(&dir.join("summary.json"))?;
    writeln!(summary.writer(), "{}", serde_json::to_string_pretty(r)?)?;
    let mut out = vec![summary];
    for (name, frf) in [
        ("frf_before.csv", &r.frf_before),
        ("frf_after.csv", &r.frf_after),
    ] {
        let mut csv = AtomicFile::create(&dir.join(name))?;
        write_frf_csv(
            csv.writer(),
            &frf.names,
            (&frf.frequencies_hz, FrequencyUnit::Hz),
            &frf.values,
        )?;
        out.push(csv);
    }
    let mut png = AtomicFile::create(&dir.join("frf.png"))?;
    png.writer().write_all(&render_png(&figure(r))?)?;
    out.push(png);
    Ok(out)
}

/// (f, |H|) of the points with f > 0 and a finite, positive |H|.
fn magnitude(frf: &FrfResult) -> (Vec<f64>, Vec<f64>) {
    frf.frequencies_hz
        .iter()
        .zip(&frf.values[0])
        .map(|(f, z)| (*f, z.norm()))
        .filter(|(f, m)| *f > 0.0 && m.is_finite() && *m > 0.0)
        .unzip()
}

/// |H| before (dashed) and after (solid), the optimum's peaks marked.
fn figure(r: &AbsorberResult) -> Figure {
    let criterion = match r.criterion {
        Criterion::Hinf => "H∞",
        Criterion::H2 => "H2",
    };
    let title = format!(
        "{criterion} absorber: |H| of {} to a force at {} ({}), model {}",
        escape(&r.output),
        escape(&r.input),
        r.unit,
        escape(&r.model)
    );
    let (fb, mb) = magnitude(&r.frf_before);
    let (fa, ma) = magnitude(&r.frf_after);
    let mut panel = LinePanel::new(title, "f (Hz)", format!("|H| ({})", r.unit))
        .log_x()
        .log_y()
        .series(
            Series::new("before", fb, mb)
                .color(1)
                .width(2)
                .style(Style::Dashed),
        )
        .series(Series::new("after", fa, ma).color(0).width(2));
    for p in &r.after.peaks {
        panel = panel.annotation(Annotation::vline(
            p.frequency_hz,
            format!("{} Hz", crate::figures::number(p.frequency_hz, 4)),
        ));
    }
    Figure::new(vec![panel.into()])
        .columns(1)
        .panel_size(760, 460)
}
