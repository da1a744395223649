//! `GET /api/model`: what the page needs to build its controls — the
//! model's name, coordinates, inputs, whether it is damped, which drawing
//! suits it, each parameter with its SI value, unit, dimension and slider
//! range, and the server's [`Limits`].
//!
//! The slider range of a parameter (the model files have none): a
//! positive quantity with a unit spans a factor of [`RANGE_FACTOR`] each
//! way on a log scale (stiffnesses and masses vary over decades); any other
//! value spans ±[`RANGE_FACTOR`]·max(|v|, 1) linearly, around v.

use crate::limits::Limits;
use beatlab::facade::{Dimension, Model};
use serde::Serialize;

/// The factor each way of a parameter's default slider range.
pub const RANGE_FACTOR: f64 = 10.0;

/// The answer of `GET /api/model`.
#[derive(Debug, Clone, Serialize)]
pub struct ModelInfo {
    /// The model's name (a preset's, or the file's).
    pub model: String,
    /// The coordinates' names, in order.
    pub coordinates: Vec<String>,
    /// Each coordinate's unit, `m` or `rad` (the model's `angles`).
    pub coordinate_units: Vec<&'static str>,
    /// The parameters, in file order.
    pub parameters: Vec<ParameterInfo>,
    /// Whether the model has damping (the FRF and damped modes apply).
    pub damped: bool,
    /// The drawing of the animation: `paper` (two carts and the rolling
    /// body) for the paper's model, else `chain` (masses and springs).
    pub drawing: Drawing,
    /// The prescribed base motions (inputs of the FRF besides the
    /// coordinates).
    pub inputs: Vec<String>,
    /// The request bounds.
    pub limits: Limits,
}

/// The animation's drawing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Drawing {
    /// The paper's two carts and rolling body.
    Paper,
    /// Masses in a row with springs between them.
    Chain,
}

/// How a slider maps to a value.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    /// Logarithmic.
    Log,
    /// Linear.
    Linear,
}

/// One parameter of `GET /api/model`.
#[derive(Debug, Clone, Serialize)]
pub struct ParameterInfo {
    /// Its name (the key of `set`).
    pub name: String,
    /// Its value, SI.
    pub value_si: f64,
    /// Its value as the model writes it (`"20 N/cm"`).
    pub written: String,
    /// The SI unit (`N/m`; `""` for a bare number).
    pub unit: String,
    /// The dimension's name (`stiffness`, `mass`; `dimensionless`).
    pub dimension: String,
    /// The slider's lower end, SI.
    pub min_si: f64,
    /// The slider's upper end, SI.
    pub max_si: f64,
    /// The slider's scale.
    pub scale: Scale,
}

impl ModelInfo {
    /// The description of `model` (the paper's preset is named `paper`).
    pub fn of(model: &Model, limits: Limits) -> Self {
        let parameters = model
            .parameters()
            .iter()
            .map(|p| {
                let dimension = p.dimension.unwrap_or(Dimension::NONE);
                let (min_si, max_si, scale) = range(p.value_si, dimension);
                ParameterInfo {
                    name: p.name.clone(),
                    value_si: p.value_si,
                    written: p.written.clone(),
                    unit: if dimension == Dimension::NONE {
                        String::new()
                    } else {
                        dimension.si_unit()
                    },
                    dimension: dimension_name(dimension),
                    min_si,
                    max_si,
                    scale,
                }
            })
            .collect();
        Self {
            model: model.name().to_string(),
            coordinates: model.coordinates().to_vec(),
            coordinate_units: (0..model.dof())
                .map(|i| model.coordinate_kind(i).unit())
                .collect(),
            parameters,
            damped: model.is_damped(),
            drawing: if model.name() == "paper" {
                Drawing::Paper
            } else {
                Drawing::Chain
            },
            inputs: model.inputs().to_vec(),
            limits,
        }
    }
}

/// The default slider range of a value `v` of dimension `d` (module doc).
pub fn range(v: f64, d: Dimension) -> (f64, f64, Scale) {
    if v > 0.0 && d != Dimension::NONE {
        (v / RANGE_FACTOR, v * RANGE_FACTOR, Scale::Log)
    } else {
        let half = RANGE_FACTOR * v.abs().max(1.0);
        (v - half, v + half, Scale::Linear)
    }
}

/// `stiffness` of "a stiffness (N/m)", the library's name of `d` without
/// its article and unit.
fn dimension_name(d: Dimension) -> String {
    let text = d.describe();
    let text = text.split(" (").next().unwrap_or(&text);
    let text = text
        .strip_prefix("a ")
        .or_else(|| text.strip_prefix("an "))
        .unwrap_or(text);
    text.to_string()
}
