//! Drawing of checked [`MapPanel`](crate::MapPanel)s (see
//! [`crate::map_check`]): colour raster, contour lines with inline labels,
//! marked points, axes and colour bar. The axes span exactly the grid.
//!
//! Contour labels (0.75 F, e.g. "2", "10³") are placed at the middle of the
//! longest pieces of each level, at most two per level, skipping spots where
//! they would collide with a label already placed.

use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, BLACK, WHITE};

use crate::axes::{self, AxisSpec, Frame};
use crate::canvas::{Canvas, Rect};
use crate::colorbar;
use crate::contours::lines_at;
use crate::error::PlotError;
use crate::map_check::Checked;
use crate::marks::{self, label_box, MarkColors};
use crate::raster::{rasterise, Grid, Node};
use crate::series::from_axis;
use crate::ticks::format_value;

/// Draws a checked map into `area` (device pixels).
pub fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    area: Rect,
    k: &Checked<'_>,
) -> Result<(), PlotError> {
    let p = k.p;
    let (nx, ny) = (k.tx.len(), k.ty.len());
    let xs = AxisSpec {
        label: &p.x_label,
        scale: p.x_scale,
        lo: k.tx[0],
        hi: k.tx[nx - 1],
    };
    let ys = AxisSpec {
        label: &p.y_label,
        scale: p.y_scale,
        lo: k.ty[0],
        hi: k.ty[ny - 1],
    };
    let reserve = colorbar::width(c, k, area.h())?;
    let f = axes::layout(c, area, !p.title.is_empty(), &xs, &ys, reserve, false)?;
    let plot = f.plot;
    let (x0, y0) = (plot.x0.round() as i32, plot.y0.round() as i32);
    let (w, h) = (
        (plot.x1.round() as i32 - x0).max(1) as u32,
        (plot.y1.round() as i32 - y0).max(1) as u32,
    );
    let grid = Grid {
        tx: &k.tx,
        ty: &k.ty,
        nodes: &k.nodes,
    };
    let hatch = c.px(7.0).round() as usize;
    let rgb = rasterise(&grid, &k.cmap, &f.x, &f.y, (x0, y0), (w, h), hatch);
    c.raster(x0, y0, w, h, rgb)?;
    let avoid = marks::occupied(c, &f, &p.points)?;
    draw_contours(c, &f, k, avoid)?;
    let colors = MarkColors {
        ink: BLACK,
        outline: WHITE,
    };
    marks::draw_vlines(c, &f, &p.points, colors.ink)?;
    marks::draw(c, &f, &p.points, colors, &[])?;
    axes::draw_axes(c, &f, &p.title, &p.x_label, &p.y_label)?;
    colorbar::draw(c, &f, k)
}

fn draw_contours<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    f: &Frame,
    k: &Checked<'_>,
    mut placed: Vec<Rect>,
) -> Result<(), PlotError> {
    if k.levels.is_empty() {
        return Ok(());
    }
    let values: Vec<f64> = k
        .nodes
        .iter()
        .map(|n| match *n {
            Node::Value(v) => v,
            Node::Inf => f64::INFINITY,
            Node::Missing => f64::NAN,
        })
        .collect();
    let all = lines_at(&k.tx, &k.ty, &values, &k.levels);
    let color = BLACK.mix(0.72);
    let fs = c.fs(0.75);
    let mut labels = Vec::new();
    for (level, lines) in k.levels.iter().zip(&all) {
        let mut device: Vec<Vec<(f64, f64)>> = lines
            .iter()
            .map(|l| l.iter().map(|&(a, b)| (f.x.at(a), f.y.at(b))).collect())
            .collect();
        for l in &device {
            c.polyline(l, &f.plot, color, c.px(1.0), None)?;
        }
        let text = format_value(from_axis(k.p.color_scale, *level));
        let tw = c.text_width(&text, fs, false)?;
        device.sort_by(|a, b| arc_length(b).total_cmp(&arc_length(a)));
        for (x, y) in label_spots(&device, tw, fs, &f.plot, &mut placed) {
            labels.push((text.clone(), x, y));
        }
    }
    for (text, x, y) in labels {
        label_box(c, &text, x, y, fs, HPos::Center)?;
    }
    Ok(())
}

/// Centres of the labels (`tw` wide, font size `fs`) of one level on its
/// pieces `device`, longest first: at most two, only on pieces at least
/// three label widths long, each at the first of the fractions 0.5, 0.3,
/// 0.7, 0.15, 0.85 of the piece's length where the label's box (1.2 × its
/// width, 1.4 × `fs` high) lies inside `plot` and clear of every box in
/// `placed` by 0.1 `fs`, to which it is then added.
pub fn label_spots(
    device: &[Vec<(f64, f64)>],
    tw: f64,
    fs: f64,
    plot: &Rect,
    placed: &mut Vec<Rect>,
) -> Vec<(f64, f64)> {
    let mut spots = Vec::new();
    for l in device {
        if spots.len() == 2 || arc_length(l) < 3.0 * tw {
            break;
        }
        for frac in [0.5, 0.3, 0.7, 0.15, 0.85] {
            let (x, y) = point_at(l, frac * arc_length(l));
            let r = Rect {
                x0: x - 0.6 * tw,
                y0: y - 0.7 * fs,
                x1: x + 0.6 * tw,
                y1: y + 0.7 * fs,
            };
            let inside = r.x0 > plot.x0 && r.x1 < plot.x1 && r.y0 > plot.y0 && r.y1 < plot.y1;
            // Clear of the others by a tenth of the font size.
            let spaced = r.grown(0.1 * fs);
            if inside && !placed.iter().any(|q| q.intersects(&spaced)) {
                placed.push(r);
                spots.push((x, y));
                break;
            }
        }
    }
    spots
}

pub fn arc_length(l: &[(f64, f64)]) -> f64 {
    l.windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum()
}

pub fn point_at(l: &[(f64, f64)], mut s: f64) -> (f64, f64) {
    for w in l.windows(2) {
        let d = (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1);
        if s <= d && d > 0.0 {
            let t = s / d;
            return (
                w[0].0 + t * (w[1].0 - w[0].0),
                w[0].1 + t * (w[1].1 - w[0].1),
            );
        }
        s -= d;
    }
    l[l.len() - 1]
}
