//! Checking of [`MapPanel`]s into axis/colour space: the [`Checked`] map that
//! the map drawing ([`crate::map_panel`]) and its colour bar
//! ([`crate::colorbar`]) both read.
//!
//! Checks: `values.len() == nx·ny`, grid coordinates finite, strictly
//! ascending and positive on log axes, at least one drawable value, contour
//! levels finite (and positive on a log colour scale), marked points finite
//! (and positive on log axes). Cells are classified as values, `+inf`
//! (hatched) or missing (grey); the colour range is the finite values'
//! extent (widened when constant) unless given.

use crate::contours::check_grid;
use crate::error::{panel_name, PlotError};
use crate::panel::{MapFill, MapPanel};
use crate::raster::{ColorMap, Node};
use crate::series::{to_axis, Scale};
use crate::ticks::nondegenerate;

/// A checked map in axis/colour space.
pub struct Checked<'a> {
    pub p: &'a MapPanel,
    pub tx: Vec<f64>,
    pub ty: Vec<f64>,
    pub nodes: Vec<Node>,
    pub cmap: ColorMap,
    /// Contour levels in colour space, sorted.
    pub levels: Vec<f64>,
    pub has_inf: bool,
    pub has_missing: bool,
}

fn on_axis(name: &str, axis: &'static str, scale: Scale, v: f64) -> Result<f64, PlotError> {
    if !v.is_finite() {
        return Err(PlotError::NotFinite {
            panel: name.into(),
            what: format!("{axis} value"),
            value: v,
        });
    }
    to_axis(scale, v).ok_or(PlotError::NonPositiveOnLogAxis {
        panel: name.into(),
        axis,
        value: v,
    })
}

/// Checks a map panel.
pub fn check(index: usize, p: &MapPanel) -> Result<Checked<'_>, PlotError> {
    let name = panel_name(index, &p.title);
    check_grid(&name, &p.x, &p.y, p.values.len())?;
    let tx =
        p.x.iter()
            .map(|&v| on_axis(&name, "x", p.x_scale, v))
            .collect::<Result<Vec<_>, _>>()?;
    let ty =
        p.y.iter()
            .map(|&v| on_axis(&name, "y", p.y_scale, v))
            .collect::<Result<Vec<_>, _>>()?;
    let nodes: Vec<Node> = p
        .values
        .iter()
        .map(|&v| match to_axis(p.color_scale, v) {
            Some(t) => Node::Value(t),
            None if v == f64::INFINITY => Node::Inf,
            None => Node::Missing,
        })
        .collect();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for n in &nodes {
        if let Node::Value(t) = *n {
            lo = lo.min(t);
            hi = hi.max(t);
        }
    }
    if lo > hi {
        let finite = p.values.iter().find(|v| v.is_finite());
        return Err(match finite {
            Some(&value) => PlotError::NonPositiveOnLogAxis {
                panel: name,
                axis: "colour",
                value,
            },
            None => PlotError::EmptyData { panel: name },
        });
    }
    let (lo, hi) = match p.color_range {
        Some((a, b)) => {
            if !(a.is_finite() && b.is_finite() && a < b) {
                return Err(PlotError::InvalidRange {
                    panel: name,
                    axis: "colour",
                    lo: a,
                    hi: b,
                });
            }
            (
                on_axis(&name, "colour", p.color_scale, a)?,
                on_axis(&name, "colour", p.color_scale, b)?,
            )
        }
        None => nondegenerate(p.color_scale, lo, hi),
    };
    let mut levels = p
        .contour_levels
        .iter()
        .map(|&v| on_axis(&name, "colour", p.color_scale, v))
        .collect::<Result<Vec<_>, _>>()?;
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    for a in &p.points {
        on_axis(&name, "x", p.x_scale, a.x)?;
        if let Some(y) = a.y {
            on_axis(&name, "y", p.y_scale, y)?;
        }
    }
    let bands = if p.fill == MapFill::Bands {
        levels.clone()
    } else {
        Vec::new()
    };
    let has_inf = nodes.contains(&Node::Inf);
    let has_missing = nodes.contains(&Node::Missing);
    Ok(Checked {
        p,
        tx,
        ty,
        nodes,
        cmap: ColorMap { lo, hi, bands },
        levels,
        has_inf,
        has_missing,
    })
}
