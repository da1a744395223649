//! The streamed dense sweep ([`Study::sweep_plan`], [`SweepPlan::run`]): the
//! columns of the sweep's table — ω_i (rad/s) and f_i (Hz) of every mode,
//! T_b of the two lowest (s), the degenerate flag, and for a damped model
//! its [`DampedPoint`] — computed chunk by chunk and handed to a sink, so a
//! sweep of up to [`MAX_STREAMED_SWEEP_POINTS`] points runs in memory of one
//! chunk, whatever its length.
//!
//! - Undamped models: the eigenvalues by the map engine's kernels
//!   ([`super::points`]: closed form for n = 2 and 3, the swept terms alone
//!   updated per point, M factored once when constant), in parallel blocks
//!   of [`BLOCK_POINTS`] with one workspace per task; ω = √λ, f = ω/2π and
//!   T_b by [`BeatPeriod::from_eigenvalues`], the rules `modes` applies.
//! - Damped models: the full modal and damped analysis of
//!   [`super::dense`] per point (the damped columns need it), in parallel.
//!
//! Veering and crossings: the valleys of the eigenvalue gaps are found while
//! streaming ([`super::valleys`]); after the last chunk each is examined as
//! [`crate::study::veering`] does it, with the full modal analysis for the
//! golden-section refinement (so the minima are those of [`Study::sweep`])
//! and the shapes recomputed at the points the MAC scans visit, in parallel
//! blocks ([`super::points::PointSolver::shapes`]).
//!
//! Memory: one chunk (values, n eigenvalues, ω, f per point), O(n) for the
//! valley tracking, and up to 16 MB of shapes of two modes per valley
//! (blocks of them, at least four).
//!
//! # Errors
//! As the dense [`Study::sweep`], the limit being
//! [`MAX_STREAMED_SWEEP_POINTS`]; the sparse solver is refused
//! ([`ModelError::OutOfRange`], field `solver`: use [`Study::sweep`]); the
//! sink's own errors end the run.

use super::dense::{at_point, damped_at, modal_at};
use super::points::{PointSolver, PointWorkspace};
use super::valleys::ValleyFinder;
use super::{DampedPoint, SweepOptions, SweepSolution};
use crate::error::{ModelError, Result, StudyError};
use crate::facade::modes::{DenseReason, Solver};
use crate::facade::Study;
use crate::modal::BeatPeriod;
use crate::model::Model;
use crate::study::range::{ParamRange, Spacing};
use crate::study::veering::{self, Crossing, Finding, Valley, Veering};
use rayon::prelude::*;
use std::f64::consts::PI;
use std::ops::Range;

/// Largest number of points of a streamed sweep (that of one range axis).
pub const MAX_STREAMED_SWEEP_POINTS: usize = crate::study::range::MAX_AXIS_POINTS;

/// Points per parallel task.
pub const BLOCK_POINTS: usize = 1024;

/// Points per chunk handed to the sink by default.
pub const CHUNK_POINTS: usize = 64 * BLOCK_POINTS;

/// A prepared streamed sweep.
#[derive(Debug)]
pub struct SweepPlan<'s> {
    model: &'s Model,
    range: ParamRange,
    chosen: Option<DenseReason>,
}

/// The columns of a run of consecutive points.
#[derive(Debug, Clone)]
pub struct SweepChunk<'a> {
    /// The points' indices in the sweep.
    pub points: Range<usize>,
    /// Modes per point (n).
    pub modes: usize,
    /// The parameter's values, SI.
    pub values: &'a [f64],
    /// ω of every mode, rad/s, point-major (`n` per point).
    pub omega_rad_s: &'a [f64],
    /// f = ω/2π of every mode, Hz, point-major.
    pub frequency_hz: &'a [f64],
    /// T_b of the two lowest modes, s (`None`: degenerate, or n = 1).
    pub beat_period_s: &'a [Option<f64>],
    /// Whether their frequencies coincide.
    pub degenerate: &'a [bool],
    /// One per point for a damped model, else empty.
    pub damped: &'a [DampedPoint],
}

/// What a streamed sweep reports besides its columns.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepSummary {
    /// The model's name.
    pub model: String,
    /// The swept parameter.
    pub parameter: String,
    /// SI unit of the values.
    pub unit: String,
    /// Linear, logarithmic or explicit spacing.
    pub spacing: Spacing,
    /// Number of points.
    pub points: usize,
    /// Modes per point.
    pub modes: usize,
    /// Whether the model is damped (the chunks carry [`DampedPoint`]s).
    pub damped: bool,
    /// Intervals where neighbouring modes veer.
    pub veering: Vec<Veering>,
    /// Values where neighbouring frequencies truly coincide.
    pub crossings: Vec<Crossing>,
    /// Always [`SweepSolution::Dense`].
    pub solution: SweepSolution,
}

impl Study {
    /// Prepares the streamed dense sweep of `range` (module doc).
    ///
    /// # Errors
    /// [`StudyError::RangeNotOfModel`], [`StudyError::TooManyPoints`] past
    /// [`MAX_STREAMED_SWEEP_POINTS`], `solver` when `o` leads to the sparse
    /// solver and `count` when one is given ([`ModelError::OutOfRange`]).
    pub fn sweep_plan(&self, range: &ParamRange, o: &SweepOptions) -> Result<SweepPlan<'_>> {
        let model = self.model();
        let chosen = match (self.sweep_solver(o), o.count) {
            (Solver::Dense(chosen), None) => chosen,
            (Solver::Dense(chosen @ Some(_)), Some(_)) => chosen,
            (Solver::Dense(None), Some(_)) => {
                return Err(out_of_range(
                    "count",
                    "none with the dense sweep, which reports every mode",
                ))
            }
            (Solver::Sparse, _) => {
                return Err(out_of_range(
                    "solver",
                    "the dense solver: the sparse sweep is not streamed (use Study::sweep)",
                ))
            }
        };
        range.check_model(model)?;
        if range.count() > MAX_STREAMED_SWEEP_POINTS {
            return Err(StudyError::TooManyPoints {
                what: format!("sweep of {}", range.parameter()),
                points: range.count() as u64,
                limit: MAX_STREAMED_SWEEP_POINTS,
            }
            .into());
        }
        Ok(SweepPlan {
            model,
            range: range.clone(),
            chosen,
        })
    }
}

/// [`ModelError::OutOfRange`] for the option `field`.
fn out_of_range(field: &str, allowed: &str) -> crate::Error {
    ModelError::OutOfRange {
        field: field.into(),
        value: "given".into(),
        allowed: allowed.into(),
    }
    .into()
}

/// The buffers of one chunk.
#[derive(Default)]
struct ChunkBuf {
    values: Vec<f64>,
    eigenvalues: Vec<f64>,
    omega: Vec<f64>,
    frequency: Vec<f64>,
    beat: Vec<Option<f64>>,
    degenerate: Vec<bool>,
    damped: Vec<DampedPoint>,
}

impl SweepPlan<'_> {
    /// Number of points.
    pub fn points(&self) -> usize {
        self.range.count()
    }

    /// The swept parameter.
    pub fn parameter(&self) -> &str {
        self.range.parameter()
    }

    /// Modes per point.
    pub fn modes(&self) -> usize {
        self.model.dof()
    }

    /// Whether the model is damped (the chunks carry [`DampedPoint`]s).
    pub fn damped(&self) -> bool {
        self.model.is_damped()
    }

    /// Runs the sweep, handing the columns to `sink` in order, `chunk`
    /// points at a time (≥ 1; [`CHUNK_POINTS`] is a good size).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn run<E: From<crate::Error>>(
        &self,
        chunk: usize,
        mut sink: impl FnMut(SweepChunk<'_>) -> std::result::Result<(), E>,
    ) -> std::result::Result<SweepSummary, E> {
        let (model, range) = (self.model, &self.range);
        let n = model.dof();
        let damped = model.is_damped();
        let solver = (!damped)
            .then(|| PointSolver::new(model, range))
            .transpose()?;
        let mut valleys = ValleyFinder::new(n);
        let mut b = ChunkBuf::default();
        let count = range.count();
        for start in (0..count).step_by(chunk.max(1)) {
            let points = start..(start + chunk.max(1)).min(count);
            self.compute(points.clone(), solver.as_ref(), &mut b)?;
            for ev in b.eigenvalues.chunks(n) {
                valleys.push(ev);
            }
            sink(SweepChunk {
                points,
                modes: n,
                values: &b.values,
                omega_rad_s: &b.omega,
                frequency_hz: &b.frequency,
                beat_period_s: &b.beat,
                degenerate: &b.degenerate,
                damped: &b.damped,
            })?;
        }
        drop(b);
        let found = self.assess(valleys.finish(), solver.as_ref())?;
        let (veering, crossings) = veering::split(found);
        Ok(SweepSummary {
            model: model.name().to_string(),
            parameter: range.parameter().to_string(),
            unit: range.unit().to_string(),
            spacing: range.spacing(),
            points: count,
            modes: n,
            damped,
            veering,
            crossings,
            solution: SweepSolution::Dense {
                chosen: self.chosen,
            },
        })
    }

    /// The columns of `points` into `b`.
    fn compute(
        &self,
        points: Range<usize>,
        solver: Option<&PointSolver<'_>>,
        b: &mut ChunkBuf,
    ) -> Result<()> {
        let (model, range) = (self.model, &self.range);
        let n = model.dof();
        let len = points.len();
        b.values.clear();
        b.values.extend(points.map(|i| range.value(i)));
        b.eigenvalues.resize(len * n, 0.0);
        b.damped.clear();
        if let Some(solver) = solver {
            b.values
                .par_chunks(BLOCK_POINTS)
                .zip(b.eigenvalues.par_chunks_mut(BLOCK_POINTS * n))
                .try_for_each_init(
                    || solver.workspace(),
                    |ws: &mut PointWorkspace, (vs, evs)| -> Result<()> {
                        crate::interrupt::check()?;
                        for (&v, ev) in vs.iter().zip(evs.chunks_mut(n)) {
                            solver.eigenvalues(v, ws, ev)?;
                        }
                        Ok(())
                    },
                )?;
        } else {
            // Damped: the full analyses, as the dense sweep makes them.
            let full: Vec<(Vec<f64>, DampedPoint)> = b
                .values
                .par_iter()
                .map(|&v| {
                    crate::interrupt::check()?;
                    let m = modal_at(model, range, v)?;
                    let d = damped_at(model, range, v, &m)?;
                    Ok((m.modes.iter().map(|m| m.eigenvalue).collect(), d))
                })
                .collect::<Result<_>>()?;
            for ((ev, d), dst) in full.into_iter().zip(b.eigenvalues.chunks_mut(n)) {
                dst.copy_from_slice(&ev);
                b.damped.push(d);
            }
        }
        b.omega.clear();
        b.omega.extend(b.eigenvalues.iter().map(|l| l.sqrt()));
        b.frequency.clear();
        b.frequency.extend(b.omega.iter().map(|w| w / (2.0 * PI)));
        b.beat.clear();
        b.degenerate.clear();
        for ev in b.eigenvalues.chunks(n) {
            let beat = (n >= 2).then(|| BeatPeriod::from_eigenvalues([1, 2], ev[0], ev[1]));
            b.beat.push(beat.and_then(|b| b.beat_period_s));
            b.degenerate.push(beat.is_some_and(|b| b.degenerate));
        }
        Ok(())
    }

    /// Veerings and crossings of the valleys found (module doc).
    fn assess(
        &self,
        valleys: Vec<Valley>,
        solver: Option<&PointSolver<'_>>,
    ) -> Result<Vec<Finding>> {
        let (model, range) = (self.model, &self.range);
        let eigenvalues = |v: f64| -> Result<Vec<f64>> {
            crate::interrupt::check()?;
            Ok(modal_at(model, range, v)?
                .modes
                .iter()
                .map(|m| m.eigenvalue)
                .collect())
        };
        let mut found = Vec::new();
        for valley in valleys {
            let mut cache = ShapeBlocks::new(valley.pair, model.dof());
            let mut shape = |q: usize, j: usize| cache.shape(q, j, range, model, solver);
            found.extend(veering::assess(
                &valley,
                &|q| range.value(q),
                &mut shape,
                &eigenvalues,
            )?);
        }
        Ok(found)
    }
}

/// The unit shapes of modes `pair`, `pair + 1` at the points the MAC scans
/// visit, computed a block of [`BLOCK_POINTS`] at a time in parallel; the
/// last blocks are kept, as many as fit in [`KEPT_BYTES`] (at least
/// [`KEPT_BLOCKS`]), so that the scans of one valley — back from its
/// minimum, then forward over the interval found — compute each block once.
struct ShapeBlocks {
    pair: usize,
    kept: usize,
    blocks: Vec<(usize, Vec<[Vec<f64>; 2]>)>,
    /// The block of the last look-up (the scans move point by point).
    last: usize,
}

/// Blocks of shapes kept per valley, at least.
const KEPT_BLOCKS: usize = 4;

/// Memory for the kept blocks of shapes, bytes (beyond [`KEPT_BLOCKS`]).
const KEPT_BYTES: usize = 16 << 20;

impl ShapeBlocks {
    /// The cache of a valley of modes `pair`, `pair + 1` of `n` coordinates.
    fn new(pair: usize, n: usize) -> Self {
        // Two shapes a point: n values and the vector's header and
        // allocation (≈ 40 bytes) each.
        let block_bytes = BLOCK_POINTS * 2 * (8 * n + 40);
        Self {
            pair,
            kept: (KEPT_BYTES / block_bytes).max(KEPT_BLOCKS),
            blocks: Vec::new(),
            last: 0,
        }
    }

    /// The unit shape of mode `j` (`pair` or `pair + 1`) at point `q`.
    fn shape(
        &mut self,
        q: usize,
        j: usize,
        range: &ParamRange,
        model: &Model,
        solver: Option<&PointSolver<'_>>,
    ) -> Result<Vec<f64>> {
        let block = q / BLOCK_POINTS;
        let hit = match self.blocks.get(self.last) {
            Some((b, _)) if *b == block => Some(self.last),
            _ => self.blocks.iter().position(|(b, _)| *b == block),
        };
        let k = match hit {
            Some(k) => k,
            None => {
                let pts = block * BLOCK_POINTS..((block + 1) * BLOCK_POINTS).min(range.count());
                let i = self.pair;
                let shapes: Vec<[Vec<f64>; 2]> = pts
                    .into_par_iter()
                    .map_init(
                        || solver.map(PointSolver::workspace),
                        |ws, p| {
                            let v = range.value(p);
                            match (solver, ws.as_mut()) {
                                (Some(s), Some(ws)) => s.shapes(v, i, ws),
                                _ => {
                                    let m = modal_at(model, range, v)?;
                                    Ok([i, i + 1].map(|j| m.modes[j].shape_unit.clone()))
                                }
                            }
                        },
                    )
                    .collect::<Result<_>>()
                    .map_err(|e| match e {
                        e @ crate::Error::AtPoint { .. } => e,
                        e => at_point(range, range.value(q), e),
                    })?;
                if self.blocks.len() == self.kept {
                    self.blocks.remove(0);
                }
                self.blocks.push((block, shapes));
                self.blocks.len() - 1
            }
        };
        self.last = k;
        Ok(self.blocks[k].1[q % BLOCK_POINTS][j - self.pair].clone())
    }
}
