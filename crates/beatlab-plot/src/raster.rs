//! Rasterisation of a map: grid cells → RGB pixels, and the colour map that
//! turns colour-space values into viridis colours (smooth or banded).
//!
//! Each pixel centre is located in the grid (binary search in axis space,
//! so non-uniform and logarithmic grids work). When all four surrounding
//! nodes hold a value, the colour-space value is bilinearly interpolated;
//! otherwise the nearest node decides: a value, `+inf` (white with grey
//! diagonal hatching) or missing (light grey). The same code renders the
//! PNG and the PNG embedded in SVG, so both outputs match.

use crate::axes::Mapping;
use crate::palette::{viridis, INF_FILL, INF_HATCH, NAN_FILL};

/// One grid node, classified for colouring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Node {
    /// A drawable value in colour space (log10 on a log colour scale).
    Value(f64),
    /// `+inf`: a degenerate node, drawn hatched.
    Inf,
    /// `NaN`, `-inf`, or `<= 0` on a log colour scale: drawn grey.
    Missing,
}

/// Colour-space range and optional band boundaries.
#[derive(Debug, Clone)]
pub struct ColorMap {
    pub lo: f64,
    pub hi: f64,
    /// Sorted band boundaries (colour space); empty = smooth.
    pub bands: Vec<f64>,
}

impl ColorMap {
    fn norm(&self, t: f64) -> f64 {
        (t - self.lo) / (self.hi - self.lo)
    }

    /// Colour of a colour-space value.
    pub fn rgb(&self, t: f64) -> [u8; 3] {
        if self.bands.is_empty() {
            return viridis(self.norm(t));
        }
        let k = self.bands.partition_point(|&b| b <= t);
        let below = if k == 0 {
            self.lo.min(self.bands[0])
        } else {
            self.bands[k - 1]
        };
        let above = match self.bands.get(k) {
            Some(&b) => b,
            None => self.hi.max(self.bands[k - 1]),
        };
        viridis(self.norm(0.5 * (below + above)))
    }
}

/// Pixel of a hatched `+inf` cell; `period` in device pixels.
pub fn hatch(px: usize, py: usize, period: usize) -> [u8; 3] {
    let on = (px + py) % period.max(2) < (period / 4).max(1);
    let c = if on { INF_HATCH } else { INF_FILL };
    [c.0, c.1, c.2]
}

/// Grid position of an axis-space coordinate: lower node index and the
/// fraction towards the next one, or `None` outside the grid.
fn locate(c: &[f64], t: f64) -> Option<(usize, f64)> {
    if !(t >= c[0] && t <= c[c.len() - 1]) {
        return None;
    }
    let j = c.partition_point(|&v| v <= t).clamp(1, c.len() - 1) - 1;
    Some((j, (t - c[j]) / (c[j + 1] - c[j])))
}

/// A map grid in axis space.
pub struct Grid<'a> {
    pub tx: &'a [f64],
    pub ty: &'a [f64],
    pub nodes: &'a [Node],
}

/// Renders the grid into a `w × h` RGB image whose top-left pixel is at
/// device `(x0, y0)`; pixels outside the grid are white.
#[allow(clippy::too_many_arguments)]
pub fn rasterise(
    g: &Grid<'_>,
    cmap: &ColorMap,
    xm: &Mapping,
    ym: &Mapping,
    (x0, y0): (i32, i32),
    (w, h): (u32, u32),
    hatch_period: usize,
) -> Vec<u8> {
    let nx = g.tx.len();
    let cols: Vec<Option<(usize, f64)>> = (0..w)
        .map(|c| locate(g.tx, xm.inverse(f64::from(x0) + f64::from(c) + 0.5)))
        .collect();
    let mut out = vec![255u8; (w * h * 3) as usize];
    for r in 0..h {
        let Some((i, fy)) = locate(g.ty, ym.inverse(f64::from(y0) + f64::from(r) + 0.5)) else {
            continue;
        };
        let row = &mut out[(r * w * 3) as usize..((r + 1) * w * 3) as usize];
        for (c, loc) in cols.iter().enumerate() {
            let Some((j, fx)) = *loc else { continue };
            let at = |di: usize, dj: usize| g.nodes[(i + di) * nx + j + dj];
            let corners = [at(0, 0), at(0, 1), at(1, 0), at(1, 1)];
            let rgb = match corners {
                [Node::Value(a), Node::Value(b), Node::Value(cc), Node::Value(d)] => {
                    let v =
                        (1.0 - fy) * ((1.0 - fx) * a + fx * b) + fy * ((1.0 - fx) * cc + fx * d);
                    cmap.rgb(v)
                }
                _ => {
                    let k = usize::from(fy >= 0.5) * 2 + usize::from(fx >= 0.5);
                    match corners[k] {
                        Node::Value(v) => cmap.rgb(v),
                        Node::Inf => hatch(x0 as usize + c, y0 as usize + r as usize, hatch_period),
                        Node::Missing => [NAN_FILL.0, NAN_FILL.1, NAN_FILL.2],
                    }
                }
            };
            row[3 * c..3 * c + 3].copy_from_slice(&rgb);
        }
    }
    out
}
