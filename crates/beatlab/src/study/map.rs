//! Two-parameter maps of the beat period and the two lowest frequencies.
//!
//! Over the grid x_j (j < nx) × y_i (i < ny) of two [`ParamRange`]s, with
//! every other parameter as in the model, each cell holds one [`Quantity`]:
//!
//! ```text
//! beat-period   T_b = 2π/|ω₂ − ω₁|  (s; +∞ when degenerate)
//! omega1        ω₁                   (rad/s)
//! omega2        ω₂                   (rad/s)
//! separation    ω₂ − ω₁              (rad/s; 0 when degenerate)
//! ```
//!
//! with ω₂ − ω₁ = (k²₂ − k²₁)/(ω₁ + ω₂) and "degenerate" meaning
//! ω₂ − ω₁ ≤ [`crate::modal::DEGENERATE_RELATIVE_GAP`]·ω₂, as in `modes`. Row i of the map
//! is y_i, so the grid is stored (ny, nx) in C order.
//!
//! Engine: M and K are assembled from the model at every cell
//! ([`super::assembly`]), so every model works (the general path, eigenvalues
//! by [`super::pencil`]). For n = 2 the closed form of the characteristic
//! polynomial is used instead ([`MapPath::ClosedForm2Dof`], picked
//! automatically; a test holds it to the general path at 1e-12). Rows are
//! computed in parallel (rayon) in chunks of about [`CHUNK_CELLS`] cells that
//! are handed to a sink one after the other, so memory stays bounded whatever
//! the grid size. The summary (extremes, and the coalescence points ω₁ = ω₂
//! located by [`super::coalescence`]) is gathered on the way.

use super::assembly::{Parametric, Scratch};
use super::coalescence::{self, Coalescence, Seeds};
use super::grid::{ChunkBuf, RowStats, Stats};
use super::pencil::{self, Pencil};
use super::range::ParamRange;
use super::rows::RowPlan;
use crate::error::{Error, Result};
use crate::modal::BeatPeriod;
use crate::model::{Model, Parameter};
use serde::Serialize;
use std::ops::Range;

/// Largest number of cells of one map.
pub const MAX_MAP_POINTS: usize = 100_000_000;
/// Cells computed per chunk (rounded to whole rows).
pub const CHUNK_CELLS: usize = 1 << 18;

/// What a map holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Quantity {
    /// T_b = 2π/|ω₂ − ω₁|, s.
    BeatPeriod,
    /// ω₁, rad/s.
    Omega1,
    /// ω₂, rad/s.
    Omega2,
    /// ω₂ − ω₁, rad/s.
    Separation,
}

impl Quantity {
    /// Every quantity.
    pub const ALL: [Self; 4] = [
        Self::BeatPeriod,
        Self::Omega1,
        Self::Omega2,
        Self::Separation,
    ];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::BeatPeriod => "beat-period",
            Self::Omega1 => "omega1",
            Self::Omega2 => "omega2",
            Self::Separation => "separation",
        }
    }

    /// Its SI unit.
    pub fn unit(self) -> &'static str {
        match self {
            Self::BeatPeriod => "s",
            _ => "rad/s",
        }
    }
}

/// How the cells are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapPath {
    /// Closed form of A k⁴ − B k² + C = 0 (n = 2 only).
    #[serde(rename = "closed-form-2dof")]
    ClosedForm2Dof,
    /// Cholesky reduction and a symmetric eigensolver (any n ≥ 2).
    General,
}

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
    /// Its SI unit.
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
    #[serde(serialize_with = "crate::report::parameters_as_map")]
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

/// One chunk of rows handed to the sink.
#[derive(Debug)]
pub struct MapChunk<'a> {
    /// The rows (y indices).
    pub rows: Range<usize>,
    /// Columns per row.
    pub nx: usize,
    /// The values, row-major, `rows.len() * nx`.
    pub values: &'a [f64],
}

/// A map of one model: the prepared engine.
#[derive(Debug, Clone)]
pub struct BeatMap<'m> {
    pub(crate) sys: Parametric<'m>,
    x: ParamRange,
    y: ParamRange,
    xs: Vec<f64>,
    ys: Vec<f64>,
    quantity: Quantity,
    path: MapPath,
    pub(crate) pencil: Option<Pencil>,
    pub(crate) mass_min: Option<f64>,
    pub(crate) plan: Option<RowPlan<'m>>,
}

/// Per-thread buffers.
pub(crate) struct Workspace {
    pub(crate) scratch: Scratch,
    pub(crate) m: Vec<f64>,
    pub(crate) k: Vec<f64>,
    ev: Vec<f64>,
    pencil: Pencil,
}

impl Workspace {
    pub(crate) fn pencil_mut(&mut self) -> &mut Pencil {
        &mut self.pencil
    }
}

impl<'m> BeatMap<'m> {
    /// Prepares the map of `quantity` over `x` × `y`.
    ///
    /// # Errors
    /// [`Error::SameAxis`], [`Error::TooFewDof`] (n < 2),
    /// [`Error::TooManyPoints`] past [`MAX_MAP_POINTS`], and the model's
    /// errors for the parts that do not depend on x and y.
    pub fn new(model: &'m Model, x: ParamRange, y: ParamRange, quantity: Quantity) -> Result<Self> {
        if x.index == y.index {
            return Err(Error::SameAxis { name: x.parameter });
        }
        if model.dof() < 2 {
            return Err(Error::TooFewDof {
                what: "a map of ω₁, ω₂ or T_b".into(),
                model: model.name().into(),
                needed: 2,
                found: model.dof(),
            });
        }
        let points = x.count as u64 * y.count as u64;
        if points > MAX_MAP_POINTS as u64 {
            return Err(Error::TooManyPoints {
                what: format!("map {} × {}", x.parameter, y.parameter),
                points,
                limit: MAX_MAP_POINTS,
            });
        }
        let sys = Parametric::new(model, &[x.index, y.index])?;
        let mut map = Self {
            sys,
            xs: x.values(),
            ys: y.values(),
            x,
            y,
            quantity,
            path: MapPath::General,
            pencil: None,
            mass_min: None,
            plan: None,
        };
        if map.sys.mass_constant() {
            let n = map.sys.dof();
            let mut ws = map.workspace();
            map.sys.assemble(
                &[map.xs[0], map.ys[0]],
                &mut ws.scratch,
                &mut ws.m,
                &mut ws.k,
            )?;
            let mut pencil = Pencil::new(n);
            pencil.set_mass(&ws.m)?;
            map.pencil = Some(pencil);
            if n == 2 {
                map.mass_min = Some(pencil::check_mass_2x2(&ws.m)?);
            }
        }
        let linv = map.pencil.as_ref().map(Pencil::cholesky_inverse);
        let plan = RowPlan::new(&map.sys, &map.xs, &map.ys, linv.as_deref(), &|x, y| {
            map.point_name(x, y)
        })?;
        map.plan = plan;
        Ok(map.with_path(if model.dof() == 2 {
            MapPath::ClosedForm2Dof
        } else {
            MapPath::General
        }))
    }

    /// Forces a path; [`MapPath::ClosedForm2Dof`] is ignored unless n = 2.
    pub fn with_path(mut self, path: MapPath) -> Self {
        self.path = if self.sys.dof() == 2 {
            path
        } else {
            MapPath::General
        };
        self
    }

    /// The path in use.
    pub fn path(&self) -> MapPath {
        self.path
    }

    /// [ny, nx].
    pub fn shape(&self) -> [usize; 2] {
        [self.ys.len(), self.xs.len()]
    }

    /// x values (columns), SI.
    pub fn xs(&self) -> &[f64] {
        &self.xs
    }

    /// y values (rows), SI.
    pub fn ys(&self) -> &[f64] {
        &self.ys
    }

    /// The quantity mapped.
    pub fn quantity(&self) -> Quantity {
        self.quantity
    }

    /// `x = …, y = …` for messages (either may be absent).
    pub(crate) fn point_name(&self, x: Option<f64>, y: Option<f64>) -> String {
        let mut parts = Vec::new();
        if let Some(x) = x {
            parts.push(format!("{} = {x} {}", self.x.parameter, self.x.unit));
        }
        if let Some(y) = y {
            parts.push(format!("{} = {y} {}", self.y.parameter, self.y.unit));
        }
        parts.join(", ")
    }

    /// The x and y ranges.
    pub fn ranges(&self) -> (&ParamRange, &ParamRange) {
        (&self.x, &self.y)
    }

    pub(crate) fn workspace(&self) -> Workspace {
        let n = self.sys.dof();
        Workspace {
            scratch: self.sys.scratch(),
            m: vec![0.0; n * n],
            k: vec![0.0; n * n],
            ev: vec![0.0; n],
            pencil: self.pencil.clone().unwrap_or_else(|| Pencil::new(n)),
        }
    }

    /// The two lowest eigenvalues k²₁ ≤ k²₂ (rad²/s²) at (x, y).
    pub(crate) fn eigenvalues_at(&self, x: f64, y: f64, ws: &mut Workspace) -> Result<[f64; 2]> {
        let run = |ws: &mut Workspace| -> Result<[f64; 2]> {
            self.sys
                .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
            match self.path {
                MapPath::ClosedForm2Dof => pencil::closed_form(&ws.m, &ws.k, self.mass_min),
                MapPath::General => {
                    if self.pencil.is_none() {
                        ws.pencil.set_mass(&ws.m)?;
                    }
                    ws.pencil.eigenvalues(&ws.k, &mut ws.ev)?;
                    Ok([ws.ev[0], ws.ev[1]])
                }
            }
        };
        run(ws).map_err(|e| Error::AtPoint {
            point: self.point_name(Some(x), Some(y)),
            cause: Box::new(e),
        })
    }

    /// (value of the quantity, squared relative gap) of a cell; see [`cell_value`].
    #[inline]
    pub(crate) fn cell(&self, ev: [f64; 2]) -> (f64, f64) {
        cell_value(self.quantity, ev)
    }

    /// Computes rows `rows` into `values` and `gaps` (row-major, in parallel):
    /// the quantity, and the squared relative gap ((ω₂ − ω₁)/ω₂)², exactly 0
    /// where ω₁ = ω₂ (degenerate). Squared, because only its order and its
    /// zeros matter (the coalescence seeds are its local minima) and the
    /// n = 2 kernel then needs no square root for it.
    ///
    /// # Errors
    /// Any error at a cell, wrapped in [`Error::AtPoint`].
    pub fn compute_rows(
        &self,
        rows: Range<usize>,
        values: &mut [f64],
        gaps: &mut [f64],
    ) -> Result<()> {
        let mut stats = vec![RowStats::default(); rows.len()];
        self.compute_chunk(rows, values, gaps, &mut stats)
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
        let [ny, nx] = self.shape();
        let per_chunk = (CHUNK_CELLS / nx).clamp(1, ny);
        let starts: Vec<usize> = (0..ny).step_by(per_chunk).collect();
        let rows = |s: usize| s..(s + per_chunk).min(ny);
        let mut bufs = [ChunkBuf::new(per_chunk, nx), ChunkBuf::new(per_chunk, nx)];
        let mut stats = Stats::default();
        let mut seeds = Seeds::new();
        bufs[0].compute(self, rows(0))?;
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
                || next_rows.map_or(Ok(()), |r| next.compute(self, r)),
                || {
                    stats.merge(cur);
                    seeds.push_chunk(cur);
                    sink(cur.chunk())
                },
            );
            sunk?;
            computed?;
        }
        let coalescence = coalescence::locate(self, &seeds.finish())?;
        Ok(self.summary(stats, coalescence))
    }

    fn summary(&self, s: Stats, coalescence: Vec<Coalescence>) -> MapSummary {
        let loc = |(i, j, v): (usize, usize, f64)| Location {
            x: self.xs[j],
            y: self.ys[i],
            row: i,
            column: j,
            value: v.is_finite().then_some(v),
        };
        MapSummary {
            model: self.sys.model().name().to_string(),
            quantity: self.quantity,
            unit: self.quantity.unit(),
            path: self.path,
            shape: self.shape(),
            x: Axis {
                range: self.x.clone(),
                values: self.xs.clone(),
            },
            y: Axis {
                range: self.y.clone(),
                values: self.ys.clone(),
            },
            parameters: self.sys.model().parameters().to_vec(),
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

/// (value of `q`, squared relative gap ((ω₂ − ω₁)/ω₂)² — exactly 0 when
/// degenerate) from the two lowest eigenvalues k²₁ ≤ k²₂ (rad²/s²), with the
/// rules of [`BeatPeriod::from_eigenvalues`].
#[inline(always)]
pub(crate) fn cell_value(q: Quantity, ev: [f64; 2]) -> (f64, f64) {
    let b = BeatPeriod::from_eigenvalues([1, 2], ev[0], ev[1]);
    let w2 = ev[1].sqrt();
    let gap = if b.degenerate {
        0.0
    } else {
        b.omega_difference_rad_s / w2
    };
    let gap = gap * gap;
    let value = match q {
        Quantity::BeatPeriod => b.beat_period_s.unwrap_or(f64::INFINITY),
        Quantity::Omega1 => ev[0].sqrt(),
        Quantity::Omega2 => w2,
        Quantity::Separation if b.degenerate => 0.0,
        Quantity::Separation => b.omega_difference_rad_s,
    };
    (value, gap)
}
