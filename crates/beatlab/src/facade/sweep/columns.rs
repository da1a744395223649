//! The streamed sweep's columns held together ([`Study::sweep_columns`],
//! [`ColumnCollector`]): the sweep as arrays over its values, one per mode,
//! the layout a plot or a data frame reads, by the kernels of
//! [`super::stream`] — what the CSV of `sweep --out` holds, with the
//! veering intervals and crossings.
//!
//! Units: values SI (their unit in `unit`), ω in rad/s, f in Hz, T_b in s
//! (of the two lowest modes; null when degenerate or n = 1). Ordering:
//! `omega_rad_s[i][q]` is mode i + 1 (ascending) at `values[q]`.
//!
//! The JSON ([`SweepLayout::Columns`]: `sweep --json --layout columns`, `/api/sweep` with
//! `"layout": "columns"`):
//!
//! ```text
//! model, [path: "dense", path_reason,] parameter, unit, spacing, layout: "columns",
//! values, omega_rad_s [[mode 1 …], [mode 2 …], …], frequency_hz [[…], …],
//! [frequency_rpm | frequency_cpm [[…], …],] beat_period_s, degenerate,
//! [damped [{damping, damping_ratios, …} per value],] veering, crossings
//! ```
//!
//! Against [`Study::sweep`]'s per-point layout: no shapes and none of a
//! mode's other fields, and each number is that of the map engine's kernels,
//! which agree with the full modal analysis to a few ulps (the CSV's
//! numbers; the tests hold them to 1e-12 relative).
//!
//! Memory: every column at once, so at most [`MAX_COLUMN_VALUES`] values of
//! ω (and as many of f) in all.
//!
//! # Errors
//! As [`Study::sweep_plan`]; [`StudyError::TooManyPoints`] when the points
//! times the modes exceed [`MAX_COLUMN_VALUES`].

use super::stream::{SweepChunk, SweepPlan, SweepSummary};
use super::{DampedPoint, SweepOptions, SweepSolution};
use crate::error::{Result, StudyError};
use crate::facade::modes::frequency_field;
use crate::facade::Study;
use crate::study::range::{ParamRange, Spacing};
use crate::study::veering::{Crossing, Veering};
use crate::units::{AngleCount, FrequencyUnit};
use serde::{Serialize, Serializer};

/// Most values of ω (points × modes) a column sweep holds: 160 MB of ω and
/// f together.
pub const MAX_COLUMN_VALUES: usize = 10_000_000;

/// How a sweep's JSON is laid out (`sweep --json --layout`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SweepLayout {
    /// One object per point with every mode's fields ([`super::SweepResult`]).
    #[default]
    Points,
    /// One array per mode over the values ([`SweepColumns`]).
    Columns,
}

impl crate::choice::Choice for SweepLayout {
    const ALL: &'static [Self] = &[Self::Points, Self::Columns];
    fn name(self) -> &'static str {
        match self {
            Self::Points => "points",
            Self::Columns => "columns",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Self::Points => "one object per point, every mode's fields (shapes unless --no-shapes)",
            Self::Columns => {
                "one array per mode over the values (ω, f, T_b, veering), by the CSV's kernels: no shapes"
            }
        }
    }
}

/// A streamed sweep's columns and what it found (module doc).
#[derive(Debug, Clone, PartialEq)]
pub struct SweepColumns {
    /// The model, the range, veering and crossings.
    pub summary: SweepSummary,
    /// The parameter's values, SI.
    pub values: Vec<f64>,
    /// ω of each mode over the values, rad/s (`omega_rad_s[i][q]`: mode
    /// i + 1 at `values[q]`).
    pub omega_rad_s: Vec<Vec<f64>>,
    /// f = ω/2π, Hz, the same layout.
    pub frequency_hz: Vec<Vec<f64>>,
    /// T_b of the two lowest modes at each value, s.
    pub beat_period_s: Vec<Option<f64>>,
    /// Whether their frequencies coincide at each value.
    pub degenerate: Vec<bool>,
    /// One per value for a damped model, else empty.
    pub damped: Vec<DampedPoint>,
}

/// Gathers the chunks of a [`SweepPlan`] run into [`SweepColumns`] (for a
/// front end that hands the same chunks to other sinks too).
#[derive(Debug)]
pub struct ColumnCollector {
    values: Vec<f64>,
    omega: Vec<Vec<f64>>,
    frequency: Vec<Vec<f64>>,
    beat: Vec<Option<f64>>,
    degenerate: Vec<bool>,
    damped: Vec<DampedPoint>,
}

impl ColumnCollector {
    /// A collector for the run of `plan`.
    ///
    /// # Errors
    /// [`StudyError::TooManyPoints`] past [`MAX_COLUMN_VALUES`] (module doc).
    pub fn new(plan: &SweepPlan<'_>) -> Result<Self> {
        let (count, n) = (plan.points(), plan.modes().max(1));
        if count.saturating_mul(n) > MAX_COLUMN_VALUES {
            return Err(StudyError::TooManyPoints {
                what: format!(
                    "sweep of {} as columns ({n} modes a point)",
                    plan.parameter()
                ),
                points: count as u64,
                limit: MAX_COLUMN_VALUES / n,
            }
            .into());
        }
        let column = || Vec::with_capacity(count);
        Ok(Self {
            values: column(),
            omega: (0..n).map(|_| column()).collect(),
            frequency: (0..n).map(|_| column()).collect(),
            beat: Vec::with_capacity(count),
            degenerate: Vec::with_capacity(count),
            damped: Vec::new(),
        })
    }

    /// Appends a chunk's points.
    pub fn take(&mut self, chunk: &SweepChunk<'_>) {
        let n = chunk.modes;
        self.values.extend_from_slice(chunk.values);
        for (i, (w, f)) in self.omega.iter_mut().zip(&mut self.frequency).enumerate() {
            w.extend(chunk.omega_rad_s.iter().skip(i).step_by(n));
            f.extend(chunk.frequency_hz.iter().skip(i).step_by(n));
        }
        self.beat.extend_from_slice(chunk.beat_period_s);
        self.degenerate.extend_from_slice(chunk.degenerate);
        self.damped.extend_from_slice(chunk.damped);
    }

    /// The columns, with the run's `summary`.
    pub fn finish(self, summary: SweepSummary) -> SweepColumns {
        SweepColumns {
            summary,
            values: self.values,
            omega_rad_s: self.omega,
            frequency_hz: self.frequency,
            beat_period_s: self.beat,
            degenerate: self.degenerate,
            damped: self.damped,
        }
    }
}

impl Study {
    /// The streamed dense sweep of `range` as columns (module doc).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn sweep_columns(&self, range: &ParamRange, o: &SweepOptions) -> Result<SweepColumns> {
        let plan = self.sweep_plan(range, o)?;
        let mut columns = ColumnCollector::new(&plan)?;
        let summary = plan.run(plan.points().max(1), |chunk| -> Result<()> {
            columns.take(&chunk);
            Ok(())
        })?;
        Ok(columns.finish(summary))
    }
}

impl SweepColumns {
    /// This sweep's JSON with a column of f in `units` (rpm or cpm; Hz
    /// and rad/s are there already).
    pub fn json(&self, units: Option<FrequencyUnit>) -> ColumnsJson<'_> {
        ColumnsJson {
            columns: self,
            units,
        }
    }
}

/// [`SweepColumns`]' JSON with a column of f in a unit (module doc).
#[derive(Debug, Clone, Copy)]
pub struct ColumnsJson<'a> {
    /// The sweep.
    pub columns: &'a SweepColumns,
    /// The unit of an extra column of f; `None`: none.
    pub units: Option<FrequencyUnit>,
}

/// The layout's fields.
#[derive(Serialize)]
struct Layout<'a> {
    model: &'a str,
    #[serde(skip_serializing_if = "Option::is_none")]
    path: Option<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    path_reason: Option<super::DenseReason>,
    parameter: &'a str,
    unit: &'a str,
    spacing: Spacing,
    layout: &'static str,
    values: &'a [f64],
    omega_rad_s: &'a [Vec<f64>],
    frequency_hz: &'a [Vec<f64>],
    #[serde(flatten)]
    in_unit: Option<InUnit<'a>>,
    beat_period_s: &'a [Option<f64>],
    degenerate: &'a [bool],
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    damped: &'a [DampedPoint],
    veering: &'a [Veering],
    crossings: &'a [Crossing],
}

/// The column of f in a unit other than Hz and rad/s: `frequency_<suffix>`.
struct InUnit<'a> {
    unit: FrequencyUnit,
    frequency_hz: &'a [Vec<f64>],
}

impl Serialize for InUnit<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let converted: Vec<Vec<f64>> = self
            .frequency_hz
            .iter()
            .map(|f| {
                f.iter()
                    .map(|&f| self.unit.convert(f, AngleCount::Turns))
                    .collect()
            })
            .collect();
        let mut map = s.serialize_map(Some(1))?;
        map.serialize_entry(&frequency_field(self.unit), &converted)?;
        map.end()
    }
}

impl Serialize for ColumnsJson<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        let c = self.columns;
        let chosen = match c.summary.solution {
            SweepSolution::Dense { chosen } => chosen,
            SweepSolution::Sparse { .. } => None,
        };
        let unit = FrequencyUnit::beside_hz_and_rad_s(self.units);
        Layout {
            model: &c.summary.model,
            path: chosen.map(|_| "dense"),
            path_reason: chosen,
            parameter: &c.summary.parameter,
            unit: &c.summary.unit,
            spacing: c.summary.spacing,
            layout: "columns",
            values: &c.values,
            omega_rad_s: &c.omega_rad_s,
            frequency_hz: &c.frequency_hz,
            in_unit: (unit != FrequencyUnit::Hz).then_some(InUnit {
                unit,
                frequency_hz: &c.frequency_hz,
            }),
            beat_period_s: &c.beat_period_s,
            degenerate: &c.degenerate,
            damped: &c.damped,
            veering: &c.summary.veering,
            crossings: &c.summary.crossings,
        }
        .serialize(s)
    }
}

impl Serialize for SweepColumns {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.json(None).serialize(s)
    }
}
