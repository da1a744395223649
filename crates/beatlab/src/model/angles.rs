//! Which coordinates are angles and which are lengths.
//!
//! A model file lists its angular coordinates (`angles = ["th1", "th2"]`);
//! every other coordinate is a length. The numbers do not depend on it —
//! every analysis is in SI, so an angle is in rad, its rate in rad/s, its
//! inertia in kg·m² and its springs in N·m/rad — but the units printed with
//! them do:
//!
//! ```text
//! coordinate kind   q     q̇       q̈        (generalised force)
//! Length            m     m/s     m/s²      N
//! Angle             rad   rad/s   rad/s²    N·m
//! ```
//!
//! # Errors
//! [`ModelError::UnknownCoordinate`] for a name that is not a coordinate
//! (with the closest one); [`ModelError::Duplicate`] for a name listed
//! twice.

use super::Model;
use crate::error::{ModelError, Result};

/// What a coordinate measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoordinateKind {
    /// A displacement, m.
    Length,
    /// A rotation, rad.
    Angle,
}

impl CoordinateKind {
    /// The unit of the coordinate (`m`, `rad`).
    pub fn unit(self) -> &'static str {
        match self {
            Self::Length => "m",
            Self::Angle => "rad",
        }
    }

    /// The unit of its rate (`m/s`, `rad/s`).
    pub fn velocity_unit(self) -> &'static str {
        match self {
            Self::Length => "m/s",
            Self::Angle => "rad/s",
        }
    }

    /// The unit of its second derivative (`m/s²`, `rad/s²`).
    pub fn acceleration_unit(self) -> &'static str {
        match self {
            Self::Length => "m/s²",
            Self::Angle => "rad/s²",
        }
    }
}

impl Model {
    /// Marks the coordinates `names` as angles (rad); the others stay
    /// lengths (m).
    ///
    /// # Errors
    /// As the module doc.
    pub fn with_angles(mut self, names: &[&str]) -> Result<Self> {
        for name in names {
            let i = self.coordinate_index(name, "angles")?;
            if self.angles.contains(&i) {
                return Err(ModelError::Duplicate {
                    kind: "angle",
                    name: name.to_string(),
                }
                .into());
            }
            self.angles.push(i);
        }
        self.angles.sort_unstable();
        Ok(self)
    }

    /// What coordinate `i` (0-based) measures.
    pub fn coordinate_kind(&self, i: usize) -> CoordinateKind {
        if self.angles.binary_search(&i).is_ok() {
            CoordinateKind::Angle
        } else {
            CoordinateKind::Length
        }
    }

    /// The kind of every coordinate, in order, when any is an angle;
    /// `None` when all are lengths (so a model of 10⁷ lengths makes no
    /// list).
    pub fn coordinate_kinds(&self) -> Option<Vec<CoordinateKind>> {
        (!self.angles.is_empty())
            .then(|| (0..self.dof()).map(|i| self.coordinate_kind(i)).collect())
    }
}
