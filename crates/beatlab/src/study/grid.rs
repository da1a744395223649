//! Chunks of map rows: parallel computation, per-row statistics, and their
//! merge in row order.
//!
//! Each row is one rayon task: it is assembled and solved by the row kernels
//! of [`super::rows`] when the model allows it (falling back to per-cell
//! assembly, which also reports any error exactly), and it records its own
//! extremes, its count of degenerate cells and the columns where the relative
//! gap is ≤ both horizontal neighbours (coalescence seed candidates, checked
//! against the rows above and below by [`super::coalescence::Seeds`]).
//! Extremes keep the first cell in row-major order.

use super::map::{BeatMap, MapChunk, MapPath, Workspace};
use super::rows::RowBuf;
use crate::error::Result;
use rayon::prelude::*;
use std::ops::Range;

/// What one row found: (column, value) of its extremes.
#[derive(Debug, Clone, Default)]
pub(crate) struct RowStats {
    min: Option<(usize, f64)>,
    max: Option<(usize, f64)>,
    max_finite: Option<(usize, f64)>,
    degenerate: usize,
    /// Columns whose gap is ≤ their left and right neighbours'.
    pub(crate) candidates: Vec<usize>,
}

impl RowStats {
    fn record(&mut self, values: &[f64], gaps: &[f64]) {
        // Extremes by value first (branch-free folds), then their first column.
        // Eight independent lanes so that the folds vectorise (min and max are
        // exact, so the lane order does not change the result).
        const L: usize = 8;
        let (mut mx, mut mn, mut mxf) = (
            [f64::NEG_INFINITY; L],
            [f64::INFINITY; L],
            [f64::NEG_INFINITY; L],
        );
        let mut deg = [0usize; L];
        let mut fold = |l: usize, v: f64, g: f64| {
            mx[l] = if v > mx[l] { v } else { mx[l] };
            let finite = v.is_finite();
            mn[l] = if finite && v < mn[l] { v } else { mn[l] };
            mxf[l] = if finite && v > mxf[l] { v } else { mxf[l] };
            deg[l] += usize::from(g == 0.0);
        };
        let (vc, gc) = (values.chunks_exact(L), gaps.chunks_exact(L));
        let (vr, gr) = (vc.remainder(), gc.remainder());
        for (v, g) in vc.zip(gc) {
            for l in 0..L {
                fold(l, v[l], g[l]);
            }
        }
        for (&v, &g) in vr.iter().zip(gr) {
            fold(0, v, g);
        }
        let max = mx.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        let min_f = mn.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let max_f = mxf.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        let degenerate: usize = deg.iter().sum();
        let first = |x: f64| values.iter().position(|&v| v == x).map(|j| (j, x));
        self.max = first(max);
        self.min = if min_f.is_finite() {
            first(min_f)
        } else {
            None
        };
        self.max_finite = if max_f.is_finite() {
            first(max_f)
        } else {
            None
        };
        self.degenerate = degenerate;
        self.candidates.clear();
        let nx = gaps.len();
        for j in 0..nx {
            let g = gaps[j];
            let left = if j > 0 { gaps[j - 1] } else { f64::INFINITY };
            let right = if j + 1 < nx {
                gaps[j + 1]
            } else {
                f64::INFINITY
            };
            if g <= left && g <= right {
                self.candidates.push(j);
            }
        }
    }
}

/// Running extremes of the whole map: (row, column, value).
#[derive(Debug, Default)]
pub(crate) struct Stats {
    pub(crate) min: Option<(usize, usize, f64)>,
    pub(crate) max: Option<(usize, usize, f64)>,
    pub(crate) max_finite: Option<(usize, usize, f64)>,
    pub(crate) degenerate: usize,
}

impl Stats {
    /// Merges the rows of a chunk, in order.
    pub(crate) fn merge(&mut self, chunk: &ChunkBuf) {
        for (k, s) in chunk.stats[..chunk.rows.len()].iter().enumerate() {
            let i = chunk.rows.start + k;
            self.degenerate += s.degenerate;
            if let Some((j, v)) = s.min {
                if self.min.is_none_or(|m| v < m.2) {
                    self.min = Some((i, j, v));
                }
            }
            if let Some((j, v)) = s.max {
                if self.max.is_none_or(|m| v > m.2) {
                    self.max = Some((i, j, v));
                }
            }
            if let Some((j, v)) = s.max_finite {
                if self.max_finite.is_none_or(|m| v > m.2) {
                    self.max_finite = Some((i, j, v));
                }
            }
        }
    }
}

/// The buffers of one chunk of rows.
#[derive(Debug)]
pub(crate) struct ChunkBuf {
    pub(crate) rows: Range<usize>,
    pub(crate) nx: usize,
    pub(crate) values: Vec<f64>,
    pub(crate) gaps: Vec<f64>,
    pub(crate) stats: Vec<RowStats>,
}

impl ChunkBuf {
    pub(crate) fn new(rows: usize, nx: usize) -> Self {
        Self {
            rows: 0..0,
            nx,
            values: vec![0.0; rows * nx],
            gaps: vec![0.0; rows * nx],
            stats: vec![RowStats::default(); rows],
        }
    }

    /// Computes `rows` of `map` into this buffer.
    pub(crate) fn compute(&mut self, map: &BeatMap<'_>, rows: Range<usize>) -> Result<()> {
        let cells = rows.len() * self.nx;
        let nrows = rows.len();
        self.rows = rows.clone();
        map.compute_chunk(
            rows,
            &mut self.values[..cells],
            &mut self.gaps[..cells],
            &mut self.stats[..nrows],
        )
    }

    /// The chunk handed to the sink.
    pub(crate) fn chunk(&self) -> MapChunk<'_> {
        MapChunk {
            rows: self.rows.clone(),
            nx: self.nx,
            values: &self.values[..self.rows.len() * self.nx],
        }
    }

    /// The relative gaps of row k of the chunk.
    pub(crate) fn gap_row(&self, k: usize) -> &[f64] {
        &self.gaps[k * self.nx..(k + 1) * self.nx]
    }
}

impl BeatMap<'_> {
    /// Computes rows `rows` into `values`, `gaps` and `stats`, one rayon task per row.
    pub(crate) fn compute_chunk(
        &self,
        rows: Range<usize>,
        values: &mut [f64],
        gaps: &mut [f64],
        stats: &mut [RowStats],
    ) -> Result<()> {
        let nx = self.xs().len();
        let r0 = rows.start;
        values
            .par_chunks_mut(nx)
            .zip(gaps.par_chunks_mut(nx))
            .zip(stats.par_iter_mut())
            .enumerate()
            .try_for_each_init(
                || {
                    let rb = self.plan.as_ref().map(|p| p.buffer(&self.sys, nx));
                    (self.workspace(), rb)
                },
                |(ws, rb), (k, ((vrow, grow), st))| {
                    self.row(r0 + k, vrow, grow, ws, rb)?;
                    st.record(vrow, grow);
                    Ok(())
                },
            )
    }

    fn row(
        &self,
        i: usize,
        vrow: &mut [f64],
        grow: &mut [f64],
        ws: &mut Workspace,
        rb: &mut Option<RowBuf>,
    ) -> Result<()> {
        let y = self.ys()[i];
        if let (Some(plan), Some(rb)) = (&self.plan, rb.as_mut()) {
            let reduced = self.path() == MapPath::General;
            plan.fill(i, y, self.xs(), rb, reduced, &|x, y| self.point_name(x, y))?;
            let bad = match self.path() {
                MapPath::ClosedForm2Dof => {
                    plan.closed_form_row(self.quantity(), self.mass_min, rb, vrow, grow)
                }
                MapPath::General => {
                    let mass_min = self.pencil.as_ref().map(|p| p.mass_min());
                    plan.general_row(self.quantity(), ws.pencil_mut(), mass_min, rb, vrow, grow)
                }
            };
            if !bad {
                return Ok(());
            }
        }
        for (j, &x) in self.xs().iter().enumerate() {
            (vrow[j], grow[j]) = self.cell(self.eigenvalues_at(x, y, ws)?);
        }
        Ok(())
    }
}
