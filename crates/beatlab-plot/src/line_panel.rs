//! Checking and drawing of [`LinePanel`]s.
//!
//! Checks (before anything is drawn): equal x/y lengths; on a log axis a
//! series whose finite values are all `<= 0` is an error (single
//! non-positive points are skipped and break the line); annotations and
//! explicit ranges must be finite and positive on log axes; a panel without
//! any drawable point, annotation or explicit range is empty.
//!
//! Automatic ranges cover all drawable points and annotations (and 0 for
//! stems on a linear y axis), padded by 5 %.

use plotters::prelude::DrawingBackend;
use plotters::style::{Color, WHITE};

use crate::axes::{self, AxisSpec, Frame};
use crate::canvas::{Canvas, Rect};
use crate::error::{panel_name, PlotError};
use crate::legend::{self, marker_radius, Entry, Placement};
use crate::marks::{self, MarkColors};
use crate::palette::{marker_for, series_color, ANNOTATION};
use crate::panel::LinePanel;
use crate::series::{to_axis, Annotation, LegendPos, Scale, Style};
use crate::ticks::padded_range;

/// A checked line panel with its axis-space ranges.
pub struct Checked<'a> {
    pub p: &'a LinePanel,
    pub x: (f64, f64),
    pub y: (f64, f64),
}

/// Running min/max.
#[derive(Default, Clone, Copy)]
struct Extent(Option<(f64, f64)>);

impl Extent {
    fn add(&mut self, v: f64) {
        self.0 = Some(match self.0 {
            None => (v, v),
            Some((a, b)) => (a.min(v), b.max(v)),
        });
    }
}

fn axis_name(is_x: bool) -> &'static str {
    if is_x {
        "x"
    } else {
        "y"
    }
}

fn explicit(
    name: &str,
    axis: &'static str,
    scale: Scale,
    r: (f64, f64),
) -> Result<(f64, f64), PlotError> {
    let (lo, hi) = r;
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(PlotError::InvalidRange {
            panel: name.into(),
            axis,
            lo,
            hi,
        });
    }
    match (to_axis(scale, lo), to_axis(scale, hi)) {
        (Some(a), Some(b)) => Ok((a, b)),
        _ => Err(PlotError::NonPositiveOnLogAxis {
            panel: name.into(),
            axis,
            value: lo,
        }),
    }
}

/// Checks a panel and computes its ranges.
pub fn check(index: usize, p: &LinePanel) -> Result<Checked<'_>, PlotError> {
    let name = panel_name(index, &p.title);
    let (mut ex, mut ey) = (Extent::default(), Extent::default());
    for s in &p.series {
        if s.x.len() != s.y.len() {
            return Err(PlotError::LengthMismatch {
                panel: name,
                series: s.label.clone(),
                x_len: s.x.len(),
                y_len: s.y.len(),
            });
        }
        for (is_x, scale, vals) in [(true, p.x_scale, &s.x), (false, p.y_scale, &s.y)] {
            if scale == Scale::Log10 {
                let mut finite = vals.iter().filter(|v| v.is_finite()).peekable();
                if let Some(&&first) = finite.peek() {
                    if finite.all(|&v| v <= 0.0) {
                        let axis = axis_name(is_x);
                        return Err(PlotError::NonPositiveOnLogAxis {
                            panel: name,
                            axis,
                            value: first,
                        });
                    }
                }
            }
        }
        for (&x, &y) in s.x.iter().zip(&s.y) {
            if let (Some(tx), Some(ty)) = (to_axis(p.x_scale, x), to_axis(p.y_scale, y)) {
                ex.add(tx);
                ey.add(ty);
            }
        }
        if s.style == Style::Stems && p.y_scale == Scale::Linear && ey.0.is_some() {
            ey.add(0.0);
        }
    }
    for a in &p.annotations {
        for (is_x, scale, v) in [(true, p.x_scale, Some(a.x)), (false, p.y_scale, a.y)] {
            let Some(v) = v else { continue };
            let axis = axis_name(is_x);
            if !v.is_finite() {
                let what = format!("annotation {:?} {axis}", a.label);
                return Err(PlotError::NotFinite {
                    panel: name,
                    what,
                    value: v,
                });
            }
            match to_axis(scale, v) {
                Some(t) if is_x => ex.add(t),
                Some(t) => ey.add(t),
                None => {
                    return Err(PlotError::NonPositiveOnLogAxis {
                        panel: name,
                        axis,
                        value: v,
                    })
                }
            }
        }
    }
    let x = match p.x_range {
        Some(r) => Some(explicit(&name, "x", p.x_scale, r)?),
        None => ex.0.map(|(a, b)| padded_range(p.x_scale, a, b)),
    };
    let y = match p.y_range {
        Some(r) => Some(explicit(&name, "y", p.y_scale, r)?),
        None => ey.0.map(|(a, b)| padded_range(p.y_scale, a, b)),
    };
    match (x, y) {
        (Some(x), Some(y)) => Ok(Checked { p, x, y }),
        (Some(x), None) if !p.annotations.is_empty() => Ok(Checked {
            p,
            x,
            y: (0.0, 1.0),
        }),
        _ => Err(PlotError::EmptyData { panel: name }),
    }
}

type DevicePoints = Vec<Vec<Option<(f64, f64)>>>;

/// Device positions of every point of every series (`None` = skipped).
fn device_points(f: &Frame, p: &LinePanel) -> DevicePoints {
    p.series
        .iter()
        .map(|s| {
            s.x.iter()
                .zip(&s.y)
                .map(|(&x, &y)| Some((f.x.data(x)?, f.y.data(y)?)))
                .collect()
        })
        .collect()
}

/// A subsample (≤ ~2000 per series) of the drawn points inside the plot,
/// plus points along vertical annotation lines and around point
/// annotations, for the legend to avoid.
fn visible(f: &Frame, pts: &DevicePoints, marks: &[Annotation]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = pts
        .iter()
        .flat_map(|s| s.iter().step_by((s.len() / 2000).max(1)).flatten().copied())
        .collect();
    let p = &f.plot;
    for a in marks {
        let Some(x) = f.x.data(a.x) else { continue };
        match a.y.and_then(|y| f.y.data(y)) {
            None if a.y.is_none() => {
                out.extend((0..=40).map(|i| (x, p.y0 + p.h() * f64::from(i) / 40.0)));
            }
            Some(y) => out.extend((0..20).map(|i| (x + f64::from(i) * 4.0, y))),
            None => {}
        }
    }
    out.retain(|&q| p.contains(q));
    out
}

fn entries(p: &LinePanel) -> Vec<Entry> {
    p.series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.label.is_empty())
        .map(|(i, s)| {
            let ci = s.color.unwrap_or(i);
            Entry {
                label: s.label.clone(),
                color: series_color(ci),
                style: s.style,
                marker: marker_for(ci),
                width: f64::from(s.width.max(1)),
            }
        })
        .collect()
}

/// Draws a checked panel into `area` (device pixels).
pub fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    area: Rect,
    k: &Checked<'_>,
) -> Result<(), PlotError> {
    let p = k.p;
    let xs = AxisSpec {
        label: &p.x_label,
        scale: p.x_scale,
        lo: k.x.0,
        hi: k.x.1,
    };
    let ys = AxisSpec {
        label: &p.y_label,
        scale: p.y_scale,
        lo: k.y.0,
        hi: k.y.1,
    };
    let has_title = !p.title.is_empty();
    let mut f = axes::layout(c, area, has_title, &xs, &ys, 0.0, p.equal_aspect)?;
    let mut pts = device_points(&f, p);
    let entries = entries(p);
    let show = p.legend != LegendPos::Hidden && !entries.is_empty();
    let mut placement = None;
    if show {
        let can_grow = p.y_range.is_none();
        let plan = legend::plan(
            c,
            &entries,
            &f.plot,
            p.legend,
            &visible(&f, &pts, &p.annotations),
            can_grow,
        )?;
        match plan {
            Placement::Outside(w) => {
                f = axes::layout(c, area, has_title, &xs, &ys, w, p.equal_aspect)?;
                pts = device_points(&f, p);
            }
            Placement::Headroom(_, fraction) => {
                let hi = ys.lo + (ys.hi - ys.lo) / (1.0 - fraction);
                let ys = AxisSpec { hi, ..ys.clone() };
                f = axes::layout(c, area, has_title, &xs, &ys, 0.0, p.equal_aspect)?;
                pts = device_points(&f, p);
            }
            Placement::Inside(_) => {}
        }
        placement = Some(plan);
    }
    axes::draw_grid(c, &f)?;
    let plot = f.plot;
    // Markers may overhang the frame a little; lines are clipped exactly.
    let slack = c.px(1.0);
    let marker_clip = Rect {
        x0: plot.x0 - slack,
        y0: plot.y0 - slack,
        x1: plot.x1 + slack,
        y1: plot.y1 + slack,
    };
    marks::draw_vlines(c, &f, &p.annotations, ANNOTATION)?;
    for (i, (s, pts)) in p.series.iter().zip(&pts).enumerate() {
        let ci = s.color.unwrap_or(i);
        let color = series_color(ci).to_rgba();
        let w = c.px(f64::from(s.width.max(1)));
        if s.style.has_line() {
            let dash = (s.style == Style::Dashed).then(|| (c.px(6.0) + 1.5 * w, c.px(3.5) + w));
            for run in pts.split(Option::is_none) {
                let run: Vec<(f64, f64)> = run.iter().flatten().copied().collect();
                c.polyline(&run, &plot, color, w, dash)?;
            }
        }
        if s.style == Style::Stems {
            let base = match p.y_scale {
                Scale::Linear | Scale::Index => f.y.at(0.0).clamp(plot.y0, plot.y1),
                Scale::Log10 => plot.y1,
            };
            for &(x, y) in pts.iter().flatten() {
                c.polyline(&[(x, base), (x, y)], &plot, color, w, None)?;
            }
        }
        if s.style.has_markers() {
            let r = marker_radius(c, f64::from(s.width.max(1)));
            let outline = Some((WHITE.mix(0.9), c.px(0.8)));
            for &q in pts.iter().flatten().filter(|&&q| marker_clip.contains(q)) {
                c.marker(marker_for(ci), q, r, color, outline)?;
            }
        }
    }
    let colors = MarkColors {
        ink: ANNOTATION,
        outline: WHITE,
    };
    let legend_box = match &placement {
        Some(pl) => vec![legend::rect(c, &entries, &plot, pl)?],
        None => Vec::new(),
    };
    marks::draw(c, &f, &p.annotations, colors, &legend_box)?;
    axes::draw_axes(c, &f, &p.title, &p.x_label, &p.y_label)?;
    if let Some(placement) = placement {
        legend::draw(c, &entries, &plot, &placement)?;
    }
    Ok(())
}
