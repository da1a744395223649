//! The Monte Carlo run: N samples of the toleranced parameters, the
//! quantities at each, in parallel and reproducible bit for bit.
//!
//! Sample i (0-based) of parameter j (of d) is
//!
//! ```text
//! p_ij = p₀_j + s_j·z_ij,   z_ij = 2u − 1 (uniform)  or  Φ⁻¹ of the ±3-truncated normal (normal),
//! u = random::uniform(seed, i·d + j)
//! ```
//!
//! (`random.rs`: a counter-based SplitMix64). Every sample is a function of
//! (seed, i) only, so the samples — and the statistics computed from them
//! in index order — are the same bits for any number of threads and any
//! split of [0, N) into ranges (the way `beatlab.distributed` spreads a run
//! over a Dask cluster). The quantities are kept one column per quantity
//! (q = [`PointEngine::quantities`] columns of N; [`run`] gives the
//! row-major N × q table), computed in chunks of [`CHUNK_SAMPLES`] by rayon
//! — by the batched kernel of `batch.rs` where it applies, with the same
//! bits — and the first error, by sample index, is the one reported.
//!
//! # Errors
//! [`ModelError::OutOfRange`] for N = 0, more than [`MAX_SAMPLES`] samples
//! or a table over [`MAX_TABLE_VALUES`] values; the errors of the points
//! (`points.rs`) at the first failing sample, naming it.

use super::batch::Batch;
use super::blocks::{first_passes, Block};
use super::points::PointEngine;
use super::random::{truncated_normal, uniform};
use super::spec::{Distribution, ResolvedTolerance};
use super::statistics::BLOCK;
use crate::error::{Error, ModelError, Result};
use rayon::prelude::*;
use std::ops::Range;

/// Samples per parallel task (fixed: the work split, not the result, depends
/// on it); one block of the statistics' sums.
pub const CHUNK_SAMPLES: usize = 4096;
const _: () = assert!(CHUNK_SAMPLES == BLOCK);
/// Most samples of one run (the counter i·d + j stays far below 2⁶⁴).
pub const MAX_SAMPLES: u64 = 1 << 32;
/// Most values N × q kept in memory (8 bytes each: 1 GiB).
pub const MAX_TABLE_VALUES: u64 = 1 << 27;

/// The parameter values of sample `i`, SI, into `out` (one per tolerance).
#[inline]
pub fn sample_point(
    tolerances: &[ResolvedTolerance],
    distribution: Distribution,
    seed: u64,
    i: u64,
    out: &mut [f64],
) {
    let d = tolerances.len() as u64;
    for (j, (t, o)) in tolerances.iter().zip(out.iter_mut()).enumerate() {
        let u = uniform(seed, i.wrapping_mul(d).wrapping_add(j as u64));
        let z = match distribution {
            Distribution::Uniform => 2.0 * u - 1.0,
            Distribution::Normal => truncated_normal(u),
        };
        *o = t.nominal_si + t.scale_si * z;
    }
}

/// The quantities of samples `range` (row-major, `range.len()` × q): the
/// columns of [`run_columns`] interleaved.
///
/// # Errors
/// See the module documentation.
pub fn run(
    engine: &PointEngine<'_>,
    tolerances: &[ResolvedTolerance],
    distribution: Distribution,
    seed: u64,
    range: Range<u64>,
) -> Result<Vec<f64>> {
    let columns = run_columns(engine, tolerances, distribution, seed, range)?;
    Ok(interleave(&columns))
}

/// The row-major table of `columns` (q columns of equal length).
pub fn interleave(columns: &[Vec<f64>]) -> Vec<f64> {
    let rows = columns.first().map_or(0, Vec::len);
    let mut table = Vec::with_capacity(rows * columns.len());
    for r in 0..rows {
        table.extend(columns.iter().map(|c| c[r]));
    }
    table
}

/// The quantities of samples `range`, one column per quantity (f_1 … f_n,
/// T_b): what the statistics read. Chunks of [`CHUNK_SAMPLES`] in parallel;
/// each by the batched kernel (`batch.rs`) when it applies and no sample of
/// the chunk fails a check, else sample by sample.
///
/// # Errors
/// See the module documentation.
pub fn run_columns(
    engine: &PointEngine<'_>,
    tolerances: &[ResolvedTolerance],
    distribution: Distribution,
    seed: u64,
    range: Range<u64>,
) -> Result<Vec<Vec<f64>>> {
    run_summarised(engine, tolerances, distribution, seed, range).map(|s| s.columns)
}

/// What [`run_summarised`] gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Summarised {
    /// The columns of [`run_columns`].
    pub columns: Vec<Vec<f64>>,
    /// Per column, the first pass of each of its blocks, in order.
    pub blocks: Vec<Vec<Block>>,
}

/// [`run_columns`] and, per column, the first pass of its statistics
/// ([`super::blocks::first_pass_of`] of each block of [`BLOCK`] values, in order), made
/// chunk by chunk while the chunk is in cache.
///
/// # Errors
/// See the module documentation.
pub fn run_summarised(
    engine: &PointEngine<'_>,
    tolerances: &[ResolvedTolerance],
    distribution: Distribution,
    seed: u64,
    range: Range<u64>,
) -> Result<Summarised> {
    let count = range.end.saturating_sub(range.start);
    check_count(count, range.end, engine.quantities())?;
    let q = engine.quantities();
    // One fresh buffer per column (huge pages where the kernel allows:
    // their first-touch faults were as much time as the sampling).
    let mut columns: Vec<Vec<f64>> = (0..q)
        .map(|_| crate::buffer::zeroed(count as usize))
        .collect();
    // Per chunk, its slice of every column.
    let mut chunks: Vec<Vec<&mut [f64]>> = Vec::new();
    for column in &mut columns {
        for (c, part) in column.chunks_mut(CHUNK_SAMPLES).enumerate() {
            if c == chunks.len() {
                chunks.push(Vec::with_capacity(q));
            }
            chunks[c].push(part);
        }
    }
    let batch = Batch::new(engine, tolerances);
    let results: Vec<Result<Vec<Block>>> = chunks
        .into_par_iter()
        .enumerate()
        .map_init(
            || batch.as_ref().map(|b| b.buffers(CHUNK_SAMPLES)),
            |buffers, (c, mut parts)| {
                let first = range.start + (c * CHUNK_SAMPLES) as u64;
                let done = batch
                    .as_ref()
                    .zip(buffers.as_mut())
                    .is_some_and(|(b, buffers)| {
                        b.run(tolerances, distribution, seed, first, buffers, &mut parts)
                    });
                if !done {
                    per_sample(engine, tolerances, distribution, seed, first, &mut parts)?;
                }
                if crate::interrupt::requested() {
                    return Err(Error::Interrupted);
                }
                let offset = c * CHUNK_SAMPLES;
                let views: Vec<&[f64]> = parts.iter().map(|p| &**p).collect();
                Ok(first_passes(&views, offset))
            },
        )
        .collect();
    let mut blocks = vec![Vec::with_capacity(results.len()); q];
    for chunk in results {
        for (column, b) in blocks.iter_mut().zip(chunk?) {
            column.push(b);
        }
    }
    Ok(Summarised { columns, blocks })
}

/// Samples `first ..` of one chunk by the per-sample path, into its column slices.
fn per_sample(
    engine: &PointEngine<'_>,
    tolerances: &[ResolvedTolerance],
    distribution: Distribution,
    seed: u64,
    first: u64,
    parts: &mut [&mut [f64]],
) -> Result<()> {
    let mut ws = engine.workspace();
    let mut at = vec![0.0; tolerances.len()];
    let mut row = vec![0.0; parts.len()];
    for r in 0..parts[0].len() {
        let i = first + r as u64;
        sample_point(tolerances, distribution, seed, i, &mut at);
        engine
            .evaluate(&at, &mut ws, &mut row)
            .map_err(|e| at_sample(i, e))?;
        for (part, v) in parts.iter_mut().zip(&row) {
            part[r] = *v;
        }
    }
    Ok(())
}

/// Refuses N = 0 and runs too large to keep.
fn check_count(count: u64, end: u64, q: usize) -> Result<()> {
    let refuse = |allowed: String| -> Error {
        ModelError::OutOfRange {
            field: "samples".into(),
            value: count.to_string(),
            allowed,
        }
        .into()
    };
    if count == 0 {
        return Err(refuse("give at least 1 sample".into()));
    }
    if end > MAX_SAMPLES {
        return Err(refuse(format!("at most {MAX_SAMPLES} samples")));
    }
    if count.saturating_mul(q as u64) > MAX_TABLE_VALUES {
        return Err(refuse(format!(
            "at most {} samples of this model's {q} quantities ({MAX_TABLE_VALUES} values kept)",
            MAX_TABLE_VALUES / q as u64
        )));
    }
    Ok(())
}

/// `e` (already at a point) as the error of sample `i`.
fn at_sample(i: u64, e: Error) -> Error {
    match e {
        Error::AtPoint { point, cause } => Error::AtPoint {
            point: format!("sample {i} ({point})"),
            cause,
        },
        other => other,
    }
}
