//! Modal panels: ω vs a swept parameter (2), amplitude ratios vs it (3),
//! normalised mode shapes (9), and ω vs the masses and R.

use super::FigureData;
use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::Spacing;
use beatlab::facade::SweepResult as Sweep;
use beatlab_plot::{escape, Annotation, LinePanel, Panel, Series, Style};

fn omega(sw: &Sweep, i: usize) -> Vec<f64> {
    sw.points.iter().map(|p| p.modes[i].omega_rad_s).collect()
}

fn with_nominal(mut p: LinePanel, d: &FigureData, sw: &Sweep) -> LinePanel {
    if let Some(v) = d.parameter(&sw.parameter) {
        p = p.annotation(Annotation::vline(
            v,
            format!(
                "model {} = {} {}",
                escape(&sw.parameter),
                super::number(v, 6),
                sw.unit
            ),
        ));
    }
    if sw.spacing == Spacing::Log {
        p = p.log_x();
    }
    p
}

/// Every ω_i against the swept parameter, titled `title`.
fn omega_panel(title: String, d: &FigureData, sw: &Sweep) -> LinePanel {
    let mut p = LinePanel::new(
        title,
        format!("{} ({})", escape(&sw.parameter), sw.unit),
        "ω (rad/s)",
    );
    for i in 0..d.modes.modes.len() {
        p = p.series(
            Series::new(format!("ω_{}", i + 1), sw.values.clone(), omega(sw, i))
                .color(i)
                .width(2),
        );
    }
    p
}

/// Panel 2: every ω_i against the swept parameter, with any veering marked.
pub fn frequencies(d: &FigureData, sw: &Sweep) -> LinePanel {
    let mut p = omega_panel(
        format!("(2) Natural frequencies vs {}", escape(&sw.parameter)),
        d,
        sw,
    );
    for v in &sw.veering {
        p = p.annotation(Annotation::vline(
            v.min_gap_value,
            format!(
                "veering of modes {}–{} at {} {}",
                v.modes[0],
                v.modes[1],
                super::number(v.min_gap_value, 3),
                sw.unit
            ),
        ));
    }
    with_nominal(p, d, sw)
}

/// Panel 3: the last amplitude ratio φ_n/φ_1 of every mode (r_i for n = 2).
pub fn ratios(d: &FigureData, sw: &Sweep) -> LinePanel {
    let n = d.modes.coordinates.len();
    let q = &d.modes.coordinates;
    let label = format!("r = {}/{}", escape(&q[n - 1]), escape(&q[0]));
    let mut p = LinePanel::new(
        format!("(3) Mode amplitude ratios vs {}", escape(&sw.parameter)),
        format!("{} ({})", escape(&sw.parameter), sw.unit),
        label,
    );
    // Near a veering φ_1 of a mode passes through zero and its ratio through
    // ±∞; the axis is limited to twice the most negative and the largest
    // ratios at the ends of the sweep (at least −2 to 2) so that the
    // asymptotes stay readable without empty room on a side no ratio goes.
    let (mut lo, mut hi) = (-1.0f64, 1.0f64);
    for i in 0..d.modes.modes.len() {
        let r: Vec<f64> = sw
            .points
            .iter()
            .map(|pt| pt.modes[i].amplitude_ratios[n - 1].unwrap_or(f64::NAN))
            .collect();
        for end in [r[0], r[r.len() - 1]] {
            if end.is_finite() {
                (lo, hi) = (lo.min(end), hi.max(end));
            }
        }
        let (x, r) = break_at_poles(&sw.values, &r);
        p = p.series(Series::new(format!("r_{}", i + 1), x, r).color(i).width(2));
    }
    // One legend entry for both limits.
    let limits = if super::is_paper(d.modes) {
        "r = ±1 (the paper's limits)"
    } else {
        "r = ±1"
    };
    for (y, l) in [(1.0, limits), (-1.0, "")] {
        p = p.series(
            Series::new(
                l,
                vec![sw.values[0], sw.values[sw.values.len() - 1]],
                vec![y, y],
            )
            .style(Style::Dashed)
            .color(7),
        );
    }
    with_nominal(p.y_range(2.0 * lo, 2.0 * hi), d, sw)
}

/// Inserts a gap (NaN) where the ratio jumps through ±∞ between two
/// samples (a sign change with both magnitudes above 1), so that no vertical
/// line joins the two branches of the pole.
fn break_at_poles(x: &[f64], r: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut xo = Vec::with_capacity(x.len() + 4);
    let mut ro = Vec::with_capacity(r.len() + 4);
    for k in 0..r.len() {
        if k > 0 && r[k - 1] * r[k] < 0.0 && r[k - 1].abs() > 1.0 && r[k].abs() > 1.0 {
            xo.push(0.5 * (x[k - 1] + x[k]));
            ro.push(f64::NAN);
        }
        xo.push(x[k]);
        ro.push(r[k]);
    }
    (xo, ro)
}

/// Panel 9: unit-length mode shapes against the coordinate index.
pub fn mode_shapes(modes: &ModesReport) -> LinePanel {
    let x: Vec<f64> = (1..=modes.coordinates.len()).map(|j| j as f64).collect();
    let mut p = LinePanel::new(
        "(9) Normalised mode shapes",
        coordinate_axis(&modes.coordinates),
        "unit-length shape φ",
    );
    for m in &modes.modes {
        let label = format!("mode {} ({:.3} Hz)", m.index, m.frequency_hz);
        p = p.series(
            Series::new(label, x.clone(), m.shape_unit.clone())
                .style(Style::LineMarkers)
                .color(m.index - 1)
                .width(2),
        );
    }
    p.series(
        Series::new("", vec![0.8, x.len() as f64 + 0.2], vec![0.0, 0.0])
            .style(Style::Dashed)
            .color(7),
    )
    .x_range(0.8, x.len() as f64 + 0.2)
    .index_x()
}

/// ω_i against one swept parameter (mass or length).
pub fn parameter_sweep(d: &FigureData, sw: &Sweep) -> LinePanel {
    let p = omega_panel(
        format!("Natural frequencies vs {}", escape(&sw.parameter)),
        d,
        sw,
    );
    with_nominal(p, d, sw)
}

/// The first parameter sweep as a panel (for `beatlab plot parameter-sweeps`
/// the whole set is drawn by [`super::parameter_figure`]).
pub fn parameter_panel(d: &FigureData, sweeps: &[&Sweep]) -> Panel {
    parameter_sweep(d, sweeps.first().expect("panel needs a parameter sweep")).into()
}

/// "coordinate (1 = x1, 2 = x2)" — or the first and last for long lists.
fn coordinate_axis(q: &[String]) -> String {
    if q.len() <= 4 {
        let named: Vec<String> = q
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{} = {}", i + 1, escape(c)))
            .collect();
        format!("coordinate ({})", named.join(", "))
    } else {
        format!(
            "coordinate (1 = {}, …, {} = {})",
            escape(&q[0]),
            q.len(),
            escape(&q[q.len() - 1])
        )
    }
}
