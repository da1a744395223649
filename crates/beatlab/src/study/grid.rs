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
    /// The statistics of one row. The extremes are reduced in eight
    /// independent lanes of plain values (the loop vectorises), then the
    /// first column holding each extreme is found by a scan — the same
    /// result as a sequential scan with strict comparisons.
    fn record(&mut self, values: &[f64], gaps: &[f64]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { self.record_avx2(values, gaps) };
        }
        self.record_kernel::<false>(values, gaps);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn record_avx2(&mut self, values: &[f64], gaps: &[f64]) {
        self.record_kernel::<true>(values, gaps);
    }

    /// `AVX2`: find the interior minima with [`interior_minima_avx2`]
    /// (only from [`RowStats::record_avx2`]).
    #[inline(always)]
    fn record_kernel<const AVX2: bool>(&mut self, values: &[f64], gaps: &[f64]) {
        const L: usize = 8;
        let mut mx = [f64::NEG_INFINITY; L];
        let mut mn = [f64::INFINITY; L];
        let mut mxf = [f64::NEG_INFINITY; L];
        let mut deg = [0u64; L];
        let (vc, gc) = (values.chunks_exact(L), gaps.chunks_exact(L));
        let (vr, gr) = (vc.remainder(), gc.remainder());
        let mut fold = |l: usize, v: f64, g: f64| {
            // NaN is skipped, like the scan (f64::max/min ignore it).
            let finite = v.abs() < f64::INFINITY;
            mx[l] = mx[l].max(v);
            mn[l] = mn[l].min(if finite { v } else { f64::INFINITY });
            mxf[l] = mxf[l].max(if finite { v } else { f64::NEG_INFINITY });
            deg[l] += u64::from(g == 0.0);
        };
        for (v, g) in vc.zip(gc) {
            for l in 0..L {
                fold(l, v[l], g[l]);
            }
        }
        for (&v, &g) in vr.iter().zip(gr) {
            fold(0, v, g);
        }
        let top = |lanes: [f64; L], better: fn(f64, f64) -> bool| {
            lanes
                .into_iter()
                .reduce(|a, b| if better(b, a) { b } else { a })
                .unwrap_or(f64::NAN)
        };
        let first = |x: f64| -> Option<(usize, f64)> {
            if x == f64::NEG_INFINITY {
                return None;
            }
            first_equal(values, x).map(|j| (j, values[j]))
        };
        let (max, min, max_f) = (
            top(mx, |a, b| a > b),
            top(mn, |a, b| a < b),
            top(mxf, |a, b| a > b),
        );
        self.max = first(max);
        self.min = if min < f64::INFINITY {
            first(min)
        } else {
            None
        };
        self.max_finite = first(max_f);
        self.degenerate = deg.iter().sum::<u64>() as usize;
        // Local minima of the gap along the row (the ends compare with their
        // one neighbour).
        self.candidates.clear();
        let nx = gaps.len();
        if nx < 3 {
            let at = |j: usize| {
                (j == 0 || gaps[j] <= gaps[j - 1]) && (j + 1 == nx || gaps[j] <= gaps[j + 1])
            };
            self.candidates.extend((0..nx).filter(|&j| at(j)));
            return;
        }
        if gaps[0] <= gaps[1] {
            self.candidates.push(0);
        }
        #[cfg(target_arch = "x86_64")]
        if AVX2 {
            // SAFETY: only instantiated from `record_avx2`, on a CPU with AVX2.
            unsafe { interior_minima_avx2(gaps, &mut self.candidates) };
        } else {
            interior_minima(gaps, 1, &mut self.candidates);
        }
        #[cfg(not(target_arch = "x86_64"))]
        interior_minima(gaps, 1, &mut self.candidates);
        if gaps[nx - 1] <= gaps[nx - 2] {
            self.candidates.push(nx - 1);
        }
    }
}

/// Appends the interior columns from `j` to nx−2 whose gap is ≤ both
/// neighbours', in order.
fn interior_minima(gaps: &[f64], j: usize, out: &mut Vec<usize>) {
    let nx = gaps.len();
    out.extend(
        (j..nx.saturating_sub(1)).filter(|&j| gaps[j] <= gaps[j - 1] && gaps[j] <= gaps[j + 1]),
    );
}

/// Appends the interior columns 1 … nx−2 whose gap is ≤ both neighbours',
/// in order, comparing four columns at a time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn interior_minima_avx2(gaps: &[f64], out: &mut Vec<usize>) {
    use std::arch::x86_64::{
        _mm256_and_pd, _mm256_cmp_pd, _mm256_loadu_pd, _mm256_movemask_pd, _CMP_LE_OQ,
    };
    let nx = gaps.len();
    let mut j = 1;
    while j + 5 <= nx {
        // SAFETY: j − 1 ≥ 0 and j + 4 < nx, so all three loads of four
        // values are inside `gaps`.
        let mask = unsafe {
            let p = gaps.as_ptr();
            let (l, m, r) = (
                _mm256_loadu_pd(p.add(j - 1)),
                _mm256_loadu_pd(p.add(j)),
                _mm256_loadu_pd(p.add(j + 1)),
            );
            _mm256_movemask_pd(_mm256_and_pd(
                _mm256_cmp_pd::<_CMP_LE_OQ>(m, l),
                _mm256_cmp_pd::<_CMP_LE_OQ>(m, r),
            ))
        };
        let mut mask = mask as u32;
        while mask != 0 {
            out.push(j + mask.trailing_zeros() as usize);
            mask &= mask - 1;
        }
        j += 4;
    }
    interior_minima(gaps, j, out);
}

#[inline(always)]
/// The first index holding x: whole blocks of eight are tested with one
/// branch each (the comparisons vectorise), then the block is searched.
fn first_equal(values: &[f64], x: f64) -> Option<usize> {
    const L: usize = 8;
    let blocks = values.chunks_exact(L);
    let tail = blocks.remainder();
    for (b, c) in blocks.enumerate() {
        if c.iter().fold(false, |hit, &v| hit | (v == x)) {
            return c.iter().position(|&v| v == x).map(|p| b * L + p);
        }
    }
    let start = values.len() - tail.len();
    tail.iter().position(|&v| v == x).map(|p| start + p)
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
            let point = |x, y| self.point_name(x, y);
            plan.fill(i, y, self.xs(), rb, reduced, &point)?;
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

#[cfg(test)]
mod tests {
    use super::RowStats;

    /// The plain sequential definition the lane version must equal.
    fn reference(values: &[f64], gaps: &[f64]) -> RowStats {
        let first = |x: f64| values.iter().position(|&v| v == x).map(|j| (j, x));
        let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let fin: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
        let nx = gaps.len();
        RowStats {
            max: if values.is_empty() { None } else { first(max) },
            min: fin.iter().copied().reduce(f64::min).and_then(first),
            max_finite: fin.iter().copied().reduce(f64::max).and_then(first),
            degenerate: gaps.iter().filter(|g| **g == 0.0).count(),
            candidates: (0..nx)
                .filter(|&j| {
                    let g = gaps[j];
                    (j == 0 || g <= gaps[j - 1]) && (j + 1 == nx || g <= gaps[j + 1])
                })
                .collect(),
        }
    }

    #[test]
    fn lane_statistics_equal_a_sequential_scan() {
        let mut seed = 3u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as f64 / (1u64 << 31) as f64
        };
        for nx in [0usize, 1, 2, 3, 7, 8, 9, 10, 16, 17, 31, 64, 100, 257] {
            for _ in 0..50 {
                // Few distinct values (ties), some infinities, some zero gaps.
                let values: Vec<f64> = (0..nx)
                    .map(|_| match (next() * 10.0) as u32 {
                        0 => f64::INFINITY,
                        k => f64::from(k % 4),
                    })
                    .collect();
                let gaps: Vec<f64> = (0..nx).map(|_| f64::from((next() * 3.0) as u32)).collect();
                let want = reference(&values, &gaps);
                // The dispatched version (AVX2 here) and the portable one.
                let (mut fast, mut plain) = (RowStats::default(), RowStats::default());
                fast.record(&values, &gaps);
                plain.record_kernel::<false>(&values, &gaps);
                for got in [fast, plain] {
                    assert_eq!(got.max, want.max, "{values:?}");
                    assert_eq!(got.min, want.min, "{values:?}");
                    assert_eq!(got.max_finite, want.max_finite, "{values:?}");
                    assert_eq!(got.degenerate, want.degenerate);
                    assert_eq!(got.candidates, want.candidates, "{gaps:?}");
                }
            }
        }
    }
}
