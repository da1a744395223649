//! Two-parameter maps of the beat period and the two lowest frequencies:
//! the public API of the map engine.
//!
//! Over the grid x_j (j < nx) × y_i (i < ny) of two [`ParamRange`]s, with
//! every other parameter as in the model, each cell holds one [`Quantity`]
//! (T_b, ω₁, ω₂ or ω₂ − ω₁; the rules of one cell, `study::cell`). Row i of the map
//! is y_i, so the grid is stored (ny, nx) in C order.
//!
//! Engine (`super::engine`): M and K are assembled from the model at every
//! cell, so every model works (the general path); for n = 2 the closed form
//! of the characteristic polynomial is used instead
//! ([`MapPath::ClosedForm2Dof`], picked automatically; a test holds it to
//! the general path at 1e-12). Rows are computed in parallel (rayon) in
//! chunks of about [`CHUNK_CELLS`] cells (`super::grid`) that are handed to a
//! sink one after the other, so memory stays bounded whatever the grid size.
//! The summary (extremes, and the coalescence points ω₁ = ω₂ located by
//! [`super::coalescence`]) is gathered on the way. [`MapData`] keeps a whole
//! map (summary and values) for plots and files.
//!
//! Imports run one way: cell rules ← kernels ← engine ← grid ← coalescence ←
//! map.

pub use super::cell::Quantity;
use super::coalescence::{self, Coalescence, CoalescenceLine, Seeds};
use super::engine::Engine;
pub use super::engine::MapPath;
pub use super::grid::MapChunk;
use super::grid::{ChunkBuf, Stats};
use super::range::ParamRange;
use crate::error::{Error, Result, StudyError};
use crate::model::{Model, Parameter};
use serde::Serialize;
use std::ops::Range;

/// Largest number of cells of one map.
pub const MAX_MAP_POINTS: usize = 100_000_000;
/// Cells computed per chunk (rounded to whole rows).
pub const CHUNK_CELLS: usize = 1 << 18;

/// A map's axis: its range and values.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Axis {
    /// The range.
    #[serde(flatten)]
    pub range: ParamRange,
    /// The values, SI.
    pub values: Vec<f64>,
}

/// A cell of the map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Location {
    /// x, SI.
    pub x: f64,
    /// y, SI.
    pub y: f64,
    /// Row index i (y_i).
    pub row: usize,
    /// Column index j (x_j).
    pub column: usize,
    /// The value there (null when infinite).
    pub value: Option<f64>,
}

/// `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapSummary {
    /// Model name.
    pub model: String,
    /// The quantity mapped.
    pub quantity: Quantity,
    /// Its unit: SI, or the unit of frequency asked for (`--units`).
    pub unit: &'static str,
    /// Closed form or general path.
    pub path: MapPath,
    /// [ny, nx].
    pub shape: [usize; 2],
    /// Columns.
    pub x: Axis,
    /// Rows.
    pub y: Axis,
    /// Every parameter (the swept ones at their model values), SI.
    #[serde(serialize_with = "crate::model::parameters_as_map")]
    pub parameters: Vec<Parameter>,
    /// Smallest finite value.
    pub min: Option<f64>,
    /// Largest value; null when it is infinite (a degenerate cell).
    pub max: Option<f64>,
    /// Where the largest value is (the first such cell).
    pub argmax: Option<Location>,
    /// Largest finite value.
    pub max_finite: Option<f64>,
    /// Where the largest finite value is.
    pub argmax_finite: Option<Location>,
    /// Cells with ω₁ = ω₂ (within the degenerate threshold).
    pub degenerate_cells: usize,
    /// Every point of the domain where ω₁ = ω₂, located by solving.
    pub coalescence: Vec<Coalescence>,
}

impl MapSummary {
    /// The grid line holding every coalescence point, when there are at
    /// least [`coalescence::LINE_MIN_POINTS`] of them and they share x or y
    /// (a curve of coalescence, not isolated points); see
    /// [`coalescence::common_line`].
    pub fn coalescence_line(&self) -> Option<CoalescenceLine> {
        coalescence::common_line(&self.coalescence)
    }
}

/// A computed map with all its values: the summary and the values
/// row-major, ny × nx (row i = y_i), each in the quantity's unit (T_b in s,
/// +inf where ω₁ = ω₂; ω in rad/s). For plots and files of a whole map; a
/// large map can be streamed instead ([`BeatMap::run`]).
#[derive(Debug, Clone)]
pub struct MapData {
    /// The summary (axes, extremes, coalescence points).
    pub summary: MapSummary,
    /// The values, row-major (ny × nx).
    pub values: Vec<f64>,
}

impl MapData {
    /// Runs `map` and keeps all its values.
    ///
    /// # Errors
    /// Any error of [`BeatMap::run`].
    pub fn compute(map: &BeatMap<'_>) -> Result<Self> {
        let [ny, nx] = map.shape();
        let mut values = Vec::with_capacity(ny * nx);
        let summary = map.run(|chunk| {
            values.extend_from_slice(chunk.values);
            Ok::<(), Error>(())
        })?;
        Ok(Self { summary, values })
    }
}

/// A map of one model: the prepared engine.
#[derive(Debug, Clone)]
pub struct BeatMap<'m> {
    engine: Engine<'m>,
}

impl<'m> BeatMap<'m> {
    /// Prepares the map of `quantity` over `x` × `y`.
    ///
    /// # Errors
    /// [`StudyError::SameAxis`], [`StudyError::TooFewDof`] (n < 2),
    /// [`StudyError::TooManyPoints`] past [`MAX_MAP_POINTS`], and the model's
    /// errors for the parts that do not depend on x and y.
    pub fn new(model: &'m Model, x: ParamRange, y: ParamRange, quantity: Quantity) -> Result<Self> {
        x.check_model(model)?;
        y.check_model(model)?;
        if x.index() == y.index() {
            return Err(StudyError::SameAxis {
                name: x.parameter().to_string(),
            }
            .into());
        }
        if model.dof() < 2 {
            return Err(StudyError::TooFewDof {
                what: "a map of ω₁, ω₂ or T_b".into(),
                model: model.name().into(),
                needed: 2,
                found: model.dof(),
            }
            .into());
        }
        if quantity.is_damped() && !model.is_damped() {
            return Err(StudyError::NotDamped {
                quantity: quantity.name(),
                model: model.name().into(),
            }
            .into());
        }
        let points = x.count() as u64 * y.count() as u64;
        if points > MAX_MAP_POINTS as u64 {
            return Err(StudyError::TooManyPoints {
                what: format!("map {} × {}", x.parameter(), y.parameter()),
                points,
                limit: MAX_MAP_POINTS,
            }
            .into());
        }
        Ok(Self {
            engine: Engine::new(model, x, y, quantity)?,
        })
    }

    /// Gives a frequency quantity in `unit` (rad/s, Hz, rpm, cpm) instead
    /// of its own (rad/s for ω, Hz for f): every value, extreme and the
    /// summary's `unit` ([`crate::units::FrequencyUnit::convert`]).
    ///
    /// # Errors
    /// [`StudyError::NotAFrequency`] for T_b, ζ and the damped T_b.
    pub fn with_units(mut self, unit: crate::units::FrequencyUnit) -> Result<Self> {
        let q = self.engine.quantity;
        if q.frequency_unit().is_none() {
            return Err(StudyError::NotAFrequency {
                quantity: q.name(),
                what: if q.unit() == "s" {
                    "a time (s)"
                } else {
                    "dimensionless"
                },
                unit: unit.name(),
            }
            .into());
        }
        self.engine.unit = Some(unit);
        Ok(self)
    }

    /// The unit of the values: the quantity's, or that of [`BeatMap::with_units`].
    pub fn unit(&self) -> &'static str {
        let e = &self.engine;
        e.unit.map_or(e.quantity.unit(), |u| u.symbol())
    }

    /// Forces a path; [`MapPath::ClosedForm2Dof`] is ignored unless n = 2.
    pub fn with_path(self, path: MapPath) -> Self {
        Self {
            engine: self.engine.with_path(path),
        }
    }

    /// The path in use.
    pub fn path(&self) -> MapPath {
        self.engine.path
    }

    /// [ny, nx].
    pub fn shape(&self) -> [usize; 2] {
        [self.engine.ys.len(), self.engine.xs.len()]
    }

    /// x values (columns), SI.
    pub fn xs(&self) -> &[f64] {
        &self.engine.xs
    }

    /// y values (rows), SI.
    pub fn ys(&self) -> &[f64] {
        &self.engine.ys
    }

    /// The quantity mapped.
    pub fn quantity(&self) -> Quantity {
        self.engine.quantity
    }

    /// The x and y ranges.
    pub fn ranges(&self) -> (&ParamRange, &ParamRange) {
        (&self.engine.x, &self.engine.y)
    }

    /// Computes rows `rows` into `values` and `gaps` (row-major, in parallel):
    /// the quantity, and the squared relative gap ((ω₂ − ω₁)/ω₂)², exactly 0
    /// where ω₁ = ω₂ (degenerate; see `study::cell`).
    ///
    /// # Errors
    /// Any error at a cell, wrapped in [`Error::AtPoint`].
    pub fn compute_rows(
        &self,
        rows: Range<usize>,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> Result<()> {
        super::grid::compute_chunk(&self.engine, rows, values, gaps, None)
    }

    /// The quantity in rows `rows` (row-major, `rows.len()` × nx), without
    /// the gaps: [`BeatMap::values_into`] a new vector.
    ///
    /// # Errors
    /// As [`BeatMap::values_into`].
    pub fn values(&self, rows: Range<usize>) -> Result<Vec<f64>> {
        let mut values = vec![0.0; rows.len() * self.shape()[1]];
        self.values_into(rows, &mut values)?;
        Ok(values)
    }

    /// Writes the quantity in rows `rows` into `out` (row-major,
    /// `rows.len()` × nx; every element is written, so it may come
    /// uninitialised from its owner, e.g. `numpy.empty`): [`BeatMap::compute_rows`]
    /// in blocks of about [`CHUNK_CELLS`] cells, the gaps in one small
    /// buffer. Equal, bit for bit, to the same rows of any other call.
    ///
    /// # Errors
    /// As [`BeatMap::compute_rows`]; [`StudyError::BadRows`] when `rows`
    /// is empty or past the last row, or `out` has another length.
    pub fn values_into(&self, rows: Range<usize>, out: &mut [f64]) -> Result<()> {
        let [ny, nx] = self.shape();
        if rows.start >= rows.end || rows.end > ny || out.len() != rows.len() * nx {
            return Err(StudyError::BadRows {
                start: rows.start,
                stop: rows.end,
                rows: ny,
            }
            .into());
        }
        let block = (CHUNK_CELLS / nx).max(1);
        let mut gaps = vec![0.0; block.min(rows.len()) * nx];
        for (b, part) in out.chunks_mut(block * nx).enumerate() {
            let start = rows.start + b * block;
            let cells = part.len();
            self.compute_rows(start..start + cells / nx, part, &mut gaps[..cells])?;
        }
        Ok(())
    }

    /// Computes the whole map chunk by chunk, handing each chunk to `sink`
    /// in row order (while the next chunk is computed), then locates the
    /// coalescence points.
    ///
    /// # Errors
    /// Any error at a cell, or the sink's.
    pub fn run<E: From<Error> + Send>(
        &self,
        mut sink: impl FnMut(MapChunk<'_>) -> std::result::Result<(), E> + Send,
    ) -> std::result::Result<MapSummary, E> {
        let engine = &self.engine;
        let [ny, nx] = self.shape();
        let per_chunk = (CHUNK_CELLS / nx).clamp(1, ny);
        let starts: Vec<usize> = (0..ny).step_by(per_chunk).collect();
        let rows = |s: usize| s..(s + per_chunk).min(ny);
        let mut bufs = [ChunkBuf::new(per_chunk, nx), ChunkBuf::new(per_chunk, nx)];
        let mut stats = Stats::default();
        let mut seeds = Seeds::new();
        bufs[0].compute(engine, rows(0))?;
        for (c, _) in starts.iter().enumerate() {
            let (a, b) = bufs.split_at_mut(1);
            let (cur, next) = if c % 2 == 0 {
                (&mut a[0], &mut b[0])
            } else {
                (&mut b[0], &mut a[0])
            };
            let next_rows = starts.get(c + 1).map(|&s| rows(s));
            let cur: &ChunkBuf = cur;
            let (computed, sunk) = rayon::join(
                || next_rows.map_or(Ok(()), |r| next.compute(engine, r)),
                || {
                    stats.merge(cur);
                    seeds.push_chunk(cur);
                    sink(cur.chunk())
                },
            );
            sunk?;
            computed?;
        }
        let coalescence = coalescence::locate(engine, &seeds.finish())?;
        Ok(self.summary(stats, coalescence))
    }

    fn summary(&self, s: Stats, coalescence: Vec<Coalescence>) -> MapSummary {
        let e = &self.engine;
        let loc = |(i, j, v): (usize, usize, f64)| Location {
            x: e.xs[j],
            y: e.ys[i],
            row: i,
            column: j,
            value: v.is_finite().then_some(v),
        };
        MapSummary {
            model: e.sys.model().name().to_string(),
            quantity: e.quantity,
            unit: self.unit(),
            path: e.path,
            shape: self.shape(),
            x: Axis {
                range: e.x.clone(),
                values: e.xs.clone(),
            },
            y: Axis {
                range: e.y.clone(),
                values: e.ys.clone(),
            },
            parameters: e.sys.model().parameters().to_vec(),
            min: s.min.map(|m| m.2),
            max: s.max.and_then(|m| m.2.is_finite().then_some(m.2)),
            argmax: s.max.map(loc),
            max_finite: s.max_finite.map(|m| m.2),
            argmax_finite: s.max_finite.map(loc),
            degenerate_cells: s.degenerate,
            coalescence,
        }
    }
}
