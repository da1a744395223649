//! Contour lines (isolines) of a gridded field by marching squares.
//!
//! The `contour` crate (a port of d3-contour) traces and joins the line
//! segments with linear interpolation along cell edges. Its grid works in
//! index space and closes every line along the outer border; this module
//! converts back to the caller's (possibly non-uniform) coordinates by
//! piecewise-linear interpolation of `x` and `y`, drops the artificial
//! border pieces and every segment in a cell with a non-finite corner (so no
//! line is invented through `NaN` or `±inf` cells), and returns polylines.

use contour::ContourBuilder;

use crate::error::PlotError;

/// A polyline in grid coordinates.
pub type Polyline = Vec<(f64, f64)>;

/// Contour lines of `values` (row-major `y.len() × x.len()`, row `i` at
/// `y[i]`) at `level`, in the coordinates of `x` and `y` (both strictly
/// ascending, at least two entries). Cells with a non-finite corner get no
/// line.
///
/// ```
/// let x: Vec<f64> = (0..41).map(|j| -2.0 + 0.1 * j as f64).collect();
/// let v: Vec<f64> = x.iter().flat_map(|&y| x.iter().map(move |&x| x * x + y * y)).collect();
/// let lines = beatlab_plot::contour_lines(&x, &x, &v, 1.0).unwrap();
/// assert_eq!(lines.len(), 1); // one closed circle of radius 1
/// ```
pub fn contour_lines(
    x: &[f64],
    y: &[f64],
    values: &[f64],
    level: f64,
) -> Result<Vec<Polyline>, PlotError> {
    let name = "contour_lines";
    check_grid(name, x, y, values.len())?;
    if !level.is_finite() {
        return Err(PlotError::NotFinite {
            panel: name.into(),
            what: "contour level".into(),
            value: level,
        });
    }
    Ok(lines_at(x, y, values, &[level]).pop().unwrap_or_default())
}

/// Checks grid sizes and ordering (shared with map panels).
pub fn check_grid(name: &str, x: &[f64], y: &[f64], len: usize) -> Result<(), PlotError> {
    let (nx, ny) = (x.len(), y.len());
    if len != nx * ny {
        return Err(PlotError::GridMismatch {
            panel: name.into(),
            nx,
            ny,
            len,
        });
    }
    for (axis, c) in [("x", x), ("y", y)] {
        if c.len() < 2 {
            let reason = format!("{axis} has {} coordinates, need at least 2", c.len());
            return Err(PlotError::InvalidGrid {
                panel: name.into(),
                reason,
            });
        }
        if c.iter().any(|v| !v.is_finite()) || c.windows(2).any(|w| w[1] <= w[0]) {
            let reason = format!("{axis} coordinates must be finite and strictly ascending");
            return Err(PlotError::InvalidGrid {
                panel: name.into(),
                reason,
            });
        }
    }
    Ok(())
}

/// Contour polylines for each level (grid already checked).
pub fn lines_at(x: &[f64], y: &[f64], values: &[f64], levels: &[f64]) -> Vec<Vec<Polyline>> {
    let (nx, ny) = (x.len(), y.len());
    let valid: Vec<bool> = values.iter().map(|v| v.is_finite()).collect();
    let cell_ok = |cx: i64, cy: i64| {
        if cx < 0 || cy < 0 || cx as usize + 1 >= nx || cy as usize + 1 >= ny {
            return false;
        }
        let (i, j) = (cy as usize, cx as usize);
        valid[i * nx + j]
            && valid[i * nx + j + 1]
            && valid[(i + 1) * nx + j]
            && valid[(i + 1) * nx + j + 1]
    };
    let min = values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(f64::INFINITY, f64::min);
    let builder = ContourBuilder::new(nx, ny, true);
    levels
        .iter()
        .map(|&level| {
            // Invalid nodes get a value below the level; segments next to
            // them are discarded below anyway.
            let filler = min.min(level) - 1.0;
            let vals: Vec<f64> = values
                .iter()
                .map(|&v| if v.is_finite() { v } else { filler })
                .collect();
            let Ok(lines) = builder.lines(&vals, &[level]) else {
                return Vec::new();
            };
            let mut out = Vec::new();
            for line in lines {
                for ring in line.geometry().0.iter() {
                    let pts: Vec<(f64, f64)> =
                        ring.0.iter().map(|p| (p.x - 0.5, p.y - 0.5)).collect();
                    split_ring(&pts, &cell_ok, &mut out);
                }
            }
            out.into_iter()
                .map(|pl: Polyline| {
                    pl.into_iter()
                        .map(|(i, j)| (interp(x, i), interp(y, j)))
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// Splits an index-space ring into polylines of segments in valid cells.
fn split_ring(pts: &[(f64, f64)], cell_ok: &dyn Fn(i64, i64) -> bool, out: &mut Vec<Polyline>) {
    if pts.len() < 2 {
        return;
    }
    let n = pts.len() - 1;
    let keep = |k: usize| {
        let (a, b) = (pts[k], pts[k + 1]);
        let (mx, my) = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        mx.is_finite() && my.is_finite() && cell_ok(mx.floor() as i64, my.floor() as i64)
    };
    let kept: Vec<bool> = (0..n).map(keep).collect();
    let closed = pts[0] == pts[n];
    // Start a closed ring right after a dropped segment, so that its pieces
    // are not cut at the arbitrary ring start.
    let start = if closed {
        kept.iter().position(|k| !k).map_or(0, |d| d + 1)
    } else {
        0
    };
    let mut current: Polyline = Vec::new();
    for step in 0..n {
        let k = (start + step) % n;
        if kept[k] {
            if current.is_empty() {
                current.push(pts[k]);
            }
            current.push(pts[k + 1]);
        } else if current.len() >= 2 {
            out.push(std::mem::take(&mut current));
        } else {
            current.clear();
        }
    }
    if current.len() >= 2 {
        out.push(current);
    }
}

/// Piecewise-linear interpolation of ascending coordinates at fractional
/// index `t`.
fn interp(c: &[f64], t: f64) -> f64 {
    let j = (t.floor().max(0.0) as usize).min(c.len() - 2);
    c[j] + (t - j as f64) * (c[j + 1] - c[j])
}
