//! The input and outputs of an FRF, by name: a coordinate is driven by a
//! unit harmonic force on it, a base input (`[inputs]` of the model) by a
//! unit harmonic motion; outputs are coordinates.
//!
//! # Errors
//! [`ModelError::UnknownName`] for an input that is neither (naming both
//! lists and the closest name), [`ModelError::UnknownCoordinate`] for an
//! output that is not a coordinate, [`ModelError::EmptyModel`] for no output.

use super::Excitation;
use crate::error::{ModelError, Result, Suggestion};
use crate::model::Model;

impl Excitation {
    /// The excitation `name` of `model`: a force on that coordinate, or
    /// the motion of that base input.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn named(model: &Model, name: &str) -> Result<Self> {
        let coords = model.coordinates();
        if let Some(i) = coords.iter().position(|c| c == name) {
            return Ok(Self::Force(i));
        }
        if let Some(k) = model.inputs().iter().position(|c| c == name) {
            return Ok(Self::Base(k));
        }
        let inputs = if model.inputs().is_empty() {
            "none".to_string()
        } else {
            model.inputs().join(", ")
        };
        let names = coords.iter().chain(model.inputs()).map(String::as_str);
        Err(ModelError::UnknownName {
            name: name.to_string(),
            field: format!("the input of an FRF of model {}", model.name()),
            suggestion: Suggestion::closest(name, names),
            allowed: format!(
                "coordinates {} (a force), base inputs {inputs} (a motion)",
                coords.join(", ")
            ),
        }
        .into())
    }
}

/// The indices of the coordinates `names` of `model` (FRF outputs), in order.
///
/// # Errors
/// See the module documentation.
pub fn output_indices(model: &Model, names: &[String]) -> Result<Vec<usize>> {
    if names.is_empty() {
        return Err(ModelError::EmptyModel {
            what: "an FRF needs at least one output coordinate".into(),
        }
        .into());
    }
    let coords = model.coordinates();
    names
        .iter()
        .map(|o| {
            coords.iter().position(|c| c == o).ok_or_else(|| {
                ModelError::UnknownCoordinate {
                    name: o.clone(),
                    field: format!("the outputs of an FRF of model {}", model.name()),
                    suggestion: Suggestion::closest(o, coords.iter().map(String::as_str)),
                    allowed: coords.join(", "),
                }
                .into()
            })
        })
        .collect()
}
