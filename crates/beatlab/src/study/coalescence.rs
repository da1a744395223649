//! Coalescence points of a map: where ω₁ = ω₂ (T_b → ∞), found by solving.
//!
//! Two eigenvalues of a symmetric-definite pencil coincide at λ exactly when
//! K − λM vanishes on a two-dimensional subspace. For n = 2 that is
//!
//! ```text
//! K(x, y) − λ M(x, y) = 0:   c11 − λa11 = 0,  c12 − λa12 = 0,  c22 − λa22 = 0,
//! ```
//!
//! three equations in (x, y, λ) — equivalently the discriminant
//! Δ = (a11c22 − a22c11)² + 4(a11c12 − a12c11)(a22c12 − a12c22) = A²(k²₂ − k²₁)²
//! vanishes. Δ is a (non-negative) sum of squares near its zeros, so
//! minimising it on a grid only brackets the point to a cell; solving the
//! three equations locates it to rounding. For n ≥ 3 the same equations are
//! written for the pencil projected on the two lowest mass-normalised modes
//! Φ = [φ₁ φ₂] at the current iterate, Φᵀ(K − λM)Φ = 0, and Φ is renewed
//! after every step (at a solution Φ spans the double eigenspace).
//!
//! Seeds are the local minima of the relative gap (ω₂ − ω₁)/ω₂ on the grid
//! (each cell ≤ its 8 neighbours; the [`MAX_SEEDS`] smallest). From each, a
//! Levenberg–Marquardt iteration on the scaled unknowns (x/Δx, y/Δy, λ/λ₀)
//! minimises the residual (central differences in x and y, exact in λ). A
//! point is kept only when it lies in the domain and the gap recomputed there
//! by the map's own solver is ≤ [`ACCEPT_RELATIVE_GAP`]; a valley whose
//! gap stays open (a veering) converges to a positive residual and is
//! dropped. Two coalescences closer than a grid cell can be reported as one.

use super::engine::{Engine, Workspace};
use super::grid::ChunkBuf;
use crate::error::Result;
use crate::linalg::small::solve3;
use crate::linalg::Matrix;
use crate::modal::{relative_gap, ModalAnalysis};
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BinaryHeap;

/// Most seeds tried.
pub const MAX_SEEDS: usize = 64;
/// Largest (ω₂ − ω₁)/ω₂ at an accepted point.
pub const ACCEPT_RELATIVE_GAP: f64 = 1e-9;

/// A point where ω₁ = ω₂.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coalescence {
    /// x, SI.
    pub x: f64,
    /// y, SI.
    pub y: f64,
    /// The common frequency, rad/s.
    pub omega_rad_s: f64,
    /// (ω₂ − ω₁)/ω₂ recomputed at (x, y).
    pub gap_relative: f64,
}

/// Local minima of the relative gap, gathered chunk by chunk: each row's
/// candidates (≤ their left and right neighbours) are checked against the
/// rows above and below; those of a chunk's last row wait for the next chunk.
#[derive(Debug, Default)]
pub(crate) struct Seeds {
    previous: Vec<f64>,
    pending: Vec<Candidate>,
    heap: BinaryHeap<Candidate>,
}

#[derive(Debug, PartialEq)]
struct Candidate(f64, usize, usize);
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Candidate {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0
            .total_cmp(&o.0)
            .then((self.1, self.2).cmp(&(o.1, o.2)))
    }
}

/// Keeps the [`MAX_SEEDS`] smallest candidates.
fn keep(heap: &mut BinaryHeap<Candidate>, c: Candidate) {
    heap.push(c);
    if heap.len() > MAX_SEEDS {
        heap.pop();
    }
}

/// Whether `g` is ≤ row[j−1..=j+1].
fn not_above(g: f64, row: &[f64], j: usize) -> bool {
    let lo = j.saturating_sub(1);
    let hi = (j + 1).min(row.len() - 1);
    row[lo..=hi].iter().all(|&v| g <= v)
}

impl Seeds {
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// Adds a computed chunk (chunks arrive in row order).
    pub(crate) fn push_chunk(&mut self, chunk: &ChunkBuf) {
        let nrows = chunk.rows.len();
        if nrows == 0 {
            return;
        }
        let first = chunk.gap_row(0);
        for c in std::mem::take(&mut self.pending) {
            if not_above(c.0, first, c.2) {
                keep(&mut self.heap, c);
            }
        }
        for k in 0..nrows {
            let row = chunk.gap_row(k);
            let above = if k > 0 {
                Some(chunk.gap_row(k - 1))
            } else if !self.previous.is_empty() {
                Some(&self.previous[..])
            } else {
                None
            };
            for &j in &chunk.stats[k].candidates {
                let g = row[j];
                if !above.is_none_or(|r| not_above(g, r, j)) {
                    continue;
                }
                let c = Candidate(g, chunk.rows.start + k, j);
                if k + 1 < nrows {
                    if not_above(g, chunk.gap_row(k + 1), j) {
                        keep(&mut self.heap, c);
                    }
                } else {
                    self.pending.push(c);
                }
            }
        }
        self.previous.clear();
        self.previous.extend_from_slice(chunk.gap_row(nrows - 1));
    }

    /// The seeds, smallest gap first: (row, column).
    pub(crate) fn finish(mut self) -> Vec<(usize, usize)> {
        for c in std::mem::take(&mut self.pending) {
            keep(&mut self.heap, c);
        }
        let mut v = self.heap.into_vec();
        v.sort();
        v.into_iter().map(|c| (c.1, c.2)).collect()
    }
}

/// Solves from every seed; keeps the accepted, distinct points.
pub(crate) fn locate(map: &Engine<'_>, seeds: &[(usize, usize)]) -> Result<Vec<Coalescence>> {
    let found: Vec<Option<Coalescence>> = seeds
        .par_iter()
        .map(|&(i, j)| solve(map, map.xs[j], map.ys[i]))
        .collect::<Result<_>>()?;
    let (x, y) = (&map.x, &map.y);
    let (sx, sy) = (span(x.bounds()), span(y.bounds()));
    let mut out: Vec<Coalescence> = Vec::new();
    for c in found.into_iter().flatten() {
        let dup = out
            .iter()
            .any(|o| (o.x - c.x).abs() <= 1e-7 * sx && (o.y - c.y).abs() <= 1e-7 * sy);
        if !dup {
            out.push(c);
        }
    }
    out.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    Ok(out)
}

fn span((lo, hi): (f64, f64)) -> f64 {
    hi - lo
}

/// The residual Φᵀ(K − λM)Φ (upper triangle) at z = (x, y, λ), divided by `scale`.
struct Residual<'a, 'm> {
    map: &'a Engine<'m>,
    ws: Workspace,
    basis: Option<[Vec<f64>; 2]>,
}

impl Residual<'_, '_> {
    /// Projected (K, M) at (x, y): upper triangles [11, 12, 22].
    fn projected(&mut self, x: f64, y: f64) -> Result<([f64; 3], [f64; 3])> {
        let ws = &mut self.ws;
        self.map
            .sys
            .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
        let n = self.map.sys.dof();
        Ok(match &self.basis {
            None => ([ws.k[0], ws.k[1], ws.k[3]], [ws.m[0], ws.m[1], ws.m[3]]),
            Some([a, b]) => {
                let form = |s: &[f64], u: &[f64], v: &[f64]| -> f64 {
                    (0..n)
                        .map(|i| u[i] * (0..n).map(|j| s[i * n + j] * v[j]).sum::<f64>())
                        .sum()
                };
                (
                    [form(&ws.k, a, a), form(&ws.k, a, b), form(&ws.k, b, b)],
                    [form(&ws.m, a, a), form(&ws.m, a, b), form(&ws.m, b, b)],
                )
            }
        })
    }

    /// Renews Φ at (x, y) (n ≥ 3 only).
    fn renew_basis(&mut self, x: f64, y: f64) -> Result<()> {
        let n = self.map.sys.dof();
        if n == 2 {
            return Ok(());
        }
        let ws = &mut self.ws;
        self.map
            .sys
            .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
        let rows =
            |a: &[f64]| Matrix::from_rows(&a.chunks(n).map(<[f64]>::to_vec).collect::<Vec<_>>());
        let modal = ModalAnalysis::from_matrices(&rows(&ws.m), &rows(&ws.k))?;
        self.basis = Some([
            modal.modes[0].shape_mass_normalized.clone(),
            modal.modes[1].shape_mass_normalized.clone(),
        ]);
        Ok(())
    }

    fn eval(&mut self, z: [f64; 3], scale: f64) -> Result<[f64; 3]> {
        let (kp, mp) = self.projected(z[0], z[1])?;
        Ok([0, 1, 2].map(|e| (kp[e] - z[2] * mp[e]) / scale))
    }
}

/// Levenberg–Marquardt from the seed (x0, y0); `None` when no coalescence is there.
fn solve(map: &Engine<'_>, x0: f64, y0: f64) -> Result<Option<Coalescence>> {
    let mut ws = map.workspace();
    let ev = map.eigenvalues_at(x0, y0, &mut ws)?;
    let (xr, yr) = (&map.x, &map.y);
    let (xb, yb) = (xr.bounds(), yr.bounds());
    let lambda0 = 0.5 * (ev[0] + ev[1]);
    let scales = [span(xb), span(yb), lambda0.abs().max(f64::MIN_POSITIVE)];
    let mut res = Residual {
        map,
        ws,
        basis: None,
    };
    res.renew_basis(x0, y0)?;
    let (kp, _) = res.projected(x0, y0)?;
    let scale = kp
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let mut z = [x0, y0, lambda0];
    let mut r = res.eval(z, scale)?;
    let mut nu = 1e-3;
    for _ in 0..200 {
        let norm = norm3(&r);
        if norm <= 1e-15 {
            break;
        }
        // Jacobian in the scaled unknowns u = z / scales.
        let mut jac = [[0.0; 3]; 3];
        for (c, col) in derivative_columns(&mut res, z, scale, &scales)?
            .into_iter()
            .enumerate()
        {
            for e in 0..3 {
                jac[e][c] = col[e];
            }
        }
        let mut a = [[0.0; 3]; 3];
        let mut g = [0.0; 3];
        for p in 0..3 {
            for q in 0..3 {
                a[p][q] = (0..3).map(|e| jac[e][p] * jac[e][q]).sum();
            }
            g[p] = (0..3).map(|e| jac[e][p] * r[e]).sum();
        }
        let mut accepted = false;
        while nu < 1e12 {
            let mut damped = a;
            for p in 0..3 {
                damped[p][p] += nu * a[p][p].max(1e-30);
            }
            let Some(step) = solve3(damped, g.map(|v| -v)) else {
                nu *= 10.0;
                continue;
            };
            let trial = [0, 1, 2].map(|p| z[p] + step[p] * scales[p]);
            if let Ok(rt) = res.eval(trial, scale) {
                if norm3(&rt) < norm {
                    let tiny = norm3(&step) <= 1e-15;
                    z = trial;
                    r = rt;
                    nu = (nu * 0.1).max(1e-15);
                    accepted = !tiny;
                    break;
                }
            }
            nu *= 10.0;
        }
        if !accepted {
            break;
        }
        if res.basis.is_some() {
            if res.renew_basis(z[0], z[1]).is_err() {
                break;
            }
            r = res.eval(z, scale)?;
        }
    }
    let [x, y, _] = z;
    let inside =
        |v: f64, (lo, hi): (f64, f64)| v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo);
    if !inside(x, xb) || !inside(y, yb) {
        return Ok(None);
    }
    let mut ws = map.workspace();
    let Ok(ev) = map.eigenvalues_at(x, y, &mut ws) else {
        return Ok(None);
    };
    let gap = relative_gap(ev[0], ev[1]);
    Ok((gap <= ACCEPT_RELATIVE_GAP).then(|| Coalescence {
        x,
        y,
        omega_rad_s: (0.5 * (ev[0] + ev[1])).sqrt(),
        gap_relative: gap.max(0.0),
    }))
}

/// ∂r/∂u for u = (x/Δx, y/Δy, λ/λ₀): central differences in x and y
/// (one-sided where the model is undefined on one side), exact in λ.
fn derivative_columns(
    res: &mut Residual<'_, '_>,
    z: [f64; 3],
    scale: f64,
    scales: &[f64; 3],
) -> Result<[[f64; 3]; 3]> {
    let mut cols = [[0.0; 3]; 3];
    for c in 0..2 {
        let h = 1e-6 * scales[c];
        let mut at = |d: f64| {
            let mut t = z;
            t[c] += d;
            res.eval(t, scale)
        };
        let r0 = at(0.0)?;
        let (plus, minus) = (at(h), at(-h));
        let d = match (plus, minus) {
            (Ok(p), Ok(m)) => [0, 1, 2].map(|e| (p[e] - m[e]) / (2.0 * h)),
            (Ok(p), Err(_)) => [0, 1, 2].map(|e| (p[e] - r0[e]) / h),
            (Err(_), Ok(m)) => [0, 1, 2].map(|e| (r0[e] - m[e]) / h),
            (Err(e), Err(_)) => return Err(e),
        };
        cols[c] = d.map(|v| v * scales[c]);
    }
    let (_, mp) = res.projected(z[0], z[1])?;
    cols[2] = mp.map(|v| -v * scales[2] / scale);
    Ok(cols)
}

fn norm3(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// A grid line on which every located coalescence point lies: ω₁ = ω₂ along
/// it (e.g. a parameter value that uncouples the system), a curve of
/// coalescence rather than isolated points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum CoalescenceLine {
    /// x = this value (SI) for every point.
    X(f64),
    /// y = this value (SI) for every point.
    Y(f64),
}

/// Fewest points that make a line rather than a few isolated coalescences.
pub const LINE_MIN_POINTS: usize = 5;

/// The line holding all `points`, if there are at least
/// [`LINE_MIN_POINTS`] and they share x (checked first) or y to a relative
/// 1e-9; its value is the first point's.
pub fn common_line(points: &[Coalescence]) -> Option<CoalescenceLine> {
    let first = points.first()?;
    let same = |v: fn(&Coalescence) -> f64| {
        let v0 = v(first);
        points
            .iter()
            .all(|c| (v(c) - v0).abs() <= 1e-9 * v0.abs().max(f64::MIN_POSITIVE))
    };
    if points.len() < LINE_MIN_POINTS {
        None
    } else if same(|c| c.x) {
        Some(CoalescenceLine::X(first.x))
    } else if same(|c| c.y) {
        Some(CoalescenceLine::Y(first.y))
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f64, y: f64) -> Coalescence {
        Coalescence {
            x,
            y,
            omega_rad_s: 1.0,
            gap_relative: 0.0,
        }
    }

    #[test]
    fn a_line_needs_five_points_sharing_one_coordinate() {
        let on_x: Vec<_> = (0..5).map(|i| at(2.0, f64::from(i))).collect();
        assert_eq!(common_line(&on_x), Some(CoalescenceLine::X(2.0)));
        assert_eq!(common_line(&on_x[..4]), None);
        let on_y: Vec<_> = (0..6)
            .map(|i| at(f64::from(i), 7.0 * (1.0 + 1e-12)))
            .collect();
        assert_eq!(
            common_line(&on_y),
            Some(CoalescenceLine::Y(7.0 * (1.0 + 1e-12)))
        );
        let mut scattered = on_x.clone();
        scattered[4].x = 2.0 * (1.0 + 1e-8);
        assert_eq!(common_line(&scattered), None);
        assert_eq!(common_line(&[]), None);
    }

    #[test]
    fn seeds_are_local_minima_across_chunks() {
        // A 4 × 3 gap field with minima at (1, 1) and (3, 0), split in two
        // chunks of two rows: the minimum on a chunk's last row is confirmed
        // by the next chunk.
        let gaps = [
            [5.0, 4.0, 5.0],
            [3.0, 0.5, 3.0],
            [2.0, 1.0, 2.0],
            [0.1, 3.0, 4.0],
        ];
        let mut seeds = Seeds::new();
        for rows in [0..2, 2..4] {
            let mut chunk = ChunkBuf::new(2, 3);
            chunk.rows = rows.clone();
            for (k, i) in rows.enumerate() {
                chunk.gaps[k * 3..(k + 1) * 3].copy_from_slice(&gaps[i]);
                let row = &gaps[i];
                chunk.stats[k].candidates = (0..3)
                    .filter(|&j| {
                        (j == 0 || row[j] <= row[j - 1]) && (j == 2 || row[j] <= row[j + 1])
                    })
                    .collect();
            }
            seeds.push_chunk(&chunk);
        }
        assert_eq!(seeds.finish(), vec![(3, 0), (1, 1)]);
    }
}
