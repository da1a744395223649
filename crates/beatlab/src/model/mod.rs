//! Lumped-parameter models: generalised coordinates q, named parameters, and
//! energy elements, assembled into M and K the Lagrange way.
//!
//! Kinetic and potential energy are sums of squares of linear forms:
//!
//! ```text
//! T = ½ Σ_e value_e · (g_e · q̇)²    ⇒  M = Σ_e value_e · g_e g_eᵀ     (kg, kg·m², …)
//! U = ½ Σ_s value_s · (h_s · q)²    ⇒  K = Σ_s value_s · h_s h_sᵀ     (N/m, N·m/rad, …)
//! ```
//!
//! Lagrange's equations of the second kind, d/dt(∂T/∂q̇) − ∂T/∂q = −∂U/∂q,
//! then give M q̈ + K q = 0 (T does not depend on q). An `inertia` element
//! is a mass with its velocity, or a rotary inertia with its angular velocity;
//! a `spring` element is a stiffness with its stretch (elongation or twist).
//! Matrices may also be given directly; they are added to the element sums.
//!
//! A model may also be written as the paper writes it: `kinetic` and
//! `potential` energy expressions of the coordinates and velocities, which
//! [`crate::lagrange`] differentiates exactly and linearises about an
//! equilibrium; they add to the elements and matrices.
//!
//! Element values and map coefficients are [`Expr`]essions over the
//! parameters, which are stored in SI units, so any parameter can be changed
//! ([`Model::set_parameter`]) and the model re-assembled.

mod angles;
pub(crate) mod assembly;
pub(crate) mod coordinates;
mod damping;
mod damping_file;
mod energy;
mod file;
mod file_matrices;
pub(crate) mod input_file;
pub mod matrix_file;
mod names;
mod parameters;
mod presets;
pub(crate) mod sparse_assembly;
pub(crate) mod system;
mod toml_values;
mod walk;

pub use angles::CoordinateKind;
pub use damping::{Damper, DampingSpec, InputCoupling, ModalDamping, Rayleigh};
pub use energy::EquilibriumText;
pub use file_matrices::{FileMatrices, FileMatrix, MatrixRole, MAX_DENSE_DOF};
pub use matrix_file::{MatrixData, Symmetry};
pub use parameters::{parameters_as_map, Parameter};
pub use presets::{model_source_text, names_a_file, preset, preset_source, PRESETS};
pub use system::System;

use crate::error::{join_names, Error, ModelError, Result, Suggestion};
use crate::expr::Expr;
use crate::units::parse_quantity;
pub(crate) use assembly::Dense;
use coordinates::Coordinates;
use names::check_name;
pub(crate) use names::{kind_section, map_key, matrix_key};
pub(crate) use walk::{damper_value, element_value, emit_entry, role_of, AssemblySink};

/// The name of a model read from text without `name` and without a file.
pub const DEFAULT_NAME: &str = "model";

/// The most coordinates a model may have. Dense commands accept at most
/// [`MAX_DENSE_DOF`] of them; larger models take the sparse path.
pub const MAX_COORDINATES: usize = 10_000_000;

/// Which energy an element contributes to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// T += ½·value·(g·q̇)².
    Inertia,
    /// U += ½·value·(h·q)².
    Spring,
}

/// One energy element: a value and a linear map from coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Inertia or spring.
    pub kind: ElementKind,
    /// A label for messages (defaults to `#k`).
    pub label: String,
    /// The value (kg, kg·m², N/m, N·m/rad).
    pub value: Expr,
    /// (coordinate index, coefficient) pairs: g for inertia, h for springs.
    pub map: Vec<(usize, Expr)>,
    /// (input index, coefficient) pairs: the prescribed motions the map
    /// also reads (a tyre's `road = -1`); empty without inputs.
    pub input_map: Vec<(usize, Expr)>,
}

/// A model: coordinates, parameters, elements and optional direct matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    name: String,
    description: String,
    coordinates: Coordinates,
    parameters: Vec<Parameter>,
    elements: Vec<Element>,
    mass_matrix: Option<Vec<Vec<Expr>>>,
    stiffness_matrix: Option<Vec<Vec<Expr>>>,
    energies: Option<crate::lagrange::Energies>,
    inputs: Vec<String>,
    /// The angular coordinates' indices, ascending (the rest are lengths).
    angles: Vec<usize>,
    dampers: Vec<Damper>,
    damping: DampingSpec,
    file_matrices: FileMatrices,
}

impl Model {
    /// Reads a model from TOML text (see the README for the format). A
    /// text without `name` is named [`DEFAULT_NAME`] (`model`), as there
    /// is no file to name it after.
    ///
    /// # Errors
    /// Syntax errors (with line and column), unknown keys, parameters,
    /// coordinates or units, bad expressions and malformed values, each
    /// naming the field.
    pub fn from_toml(text: &str) -> Result<Self> {
        file::parse(text, DEFAULT_NAME, None)
    }

    /// Reads a model from TOML text named `name` when the text has no `name`,
    /// with matrix files resolved against `base` (the folder the text came
    /// from; the working directory when `None`). [`Model::from_path`] is this
    /// with the file's text, stem and folder.
    ///
    /// # Errors
    /// As [`Model::from_toml`].
    pub fn from_toml_in(text: &str, name: &str, base: Option<&std::path::Path>) -> Result<Self> {
        file::parse(text, name, base)
    }

    /// Reads a model from a TOML file. A file without `name` is named
    /// after its stem (`models/foo.toml` is `foo`).
    ///
    /// # Errors
    /// [`Error::Io`] if the file cannot be read, is not a regular file (a
    /// FIFO or a device, refused before it is opened) or is not UTF-8; the
    /// errors of [`Model::from_toml`] wrapped in [`Error::InFile`], so that
    /// every message names the file.
    pub fn from_path(path: &std::path::Path) -> Result<Self> {
        let shown = path.display().to_string();
        let text = input_file::read_regular_to_string(path).map_err(|source| Error::Io {
            path: shown.clone(),
            source,
        })?;
        let stem = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .filter(|s| !s.is_empty())
            .unwrap_or_else(|| DEFAULT_NAME.to_string());
        file::parse(&text, &stem, path.parent()).map_err(|cause| Error::InFile {
            path: shown,
            cause: Box::new(cause),
        })
    }

    /// A preset name (`paper`, …) or a path to a TOML file; which one by
    /// [`names_a_file`].
    ///
    /// # Errors
    /// [`ModelError::UnknownPreset`] if `spec` is neither; otherwise as [`Model::from_path`].
    pub fn load(spec: &str) -> Result<Self> {
        if names_a_file(spec) {
            return Self::from_path(std::path::Path::new(spec));
        }
        preset(spec)
    }

    /// A model with the generated coordinates `prefix`1 … `prefix`N
    /// (`coordinates = { count = N, prefix = "q" }`): distinct by
    /// construction, so only the prefix is checked.
    ///
    /// # Errors
    /// As [`Model::new`].
    pub fn with_generated_coordinates(name: &str, prefix: &str, count: usize) -> Result<Self> {
        if count == 0 || count > MAX_COORDINATES {
            return Err(ModelError::OutOfRange {
                field: "coordinates.count".into(),
                value: count.to_string(),
                allowed: format!("an integer from 1 to {MAX_COORDINATES}"),
            }
            .into());
        }
        check_name("coordinate", &format!("{prefix}1"))?;
        let mut m = Self::new(name, &["q"])?;
        m.coordinates = Coordinates::generated(prefix, count);
        Ok(m)
    }

    /// Starts a model with the given coordinate names and no parameters.
    ///
    /// # Errors
    /// [`ModelError::InvalidName`], [`ModelError::Duplicate`], [`ModelError::EmptyModel`]
    /// or [`ModelError::OutOfRange`] past [`MAX_COORDINATES`].
    pub fn new(name: &str, coordinates: &[&str]) -> Result<Self> {
        if coordinates.is_empty() {
            return Err(ModelError::EmptyModel {
                what: "`coordinates` is empty: a model needs at least one coordinate".into(),
            }
            .into());
        }
        if coordinates.len() > MAX_COORDINATES {
            return Err(ModelError::OutOfRange {
                field: "coordinates".into(),
                value: format!("{} names", coordinates.len()),
                allowed: format!("a model has at most {MAX_COORDINATES} coordinates"),
            }
            .into());
        }
        let mut seen: Vec<String> = Vec::with_capacity(coordinates.len());
        let mut set = std::collections::HashSet::with_capacity(coordinates.len());
        for c in coordinates {
            check_name("coordinate", c)?;
            if !set.insert(*c) {
                return Err(ModelError::Duplicate {
                    kind: "coordinate",
                    name: c.to_string(),
                }
                .into());
            }
            seen.push(c.to_string());
        }
        Ok(Self {
            name: name.to_string(),
            description: String::new(),
            coordinates: Coordinates::written(seen),
            parameters: Vec::new(),
            elements: Vec::new(),
            mass_matrix: None,
            stiffness_matrix: None,
            energies: None,
            inputs: Vec::new(),
            angles: Vec::new(),
            dampers: Vec::new(),
            damping: DampingSpec::default(),
            file_matrices: FileMatrices::default(),
        })
    }

    /// Adds an element; `value` and the map coefficients are expressions.
    ///
    /// # Errors
    /// Unknown parameters or coordinates, bad expressions.
    pub fn with_element(
        mut self,
        kind: ElementKind,
        label: &str,
        value: &str,
        map: &[(&str, &str)],
    ) -> Result<Self> {
        let field = format!("{} {label}", kind_section(kind));
        let value = self.expr(&format!("{field}: value"), value)?;
        let (m, input_map) = self.split_map(&field, map_key(kind), map)?;
        self.elements.push(Element {
            kind,
            label: label.to_string(),
            value,
            map: m,
            input_map,
        });
        Ok(self)
    }

    /// Sets a direct mass or stiffness matrix (entries are expressions).
    pub(crate) fn set_matrix(&mut self, kind: ElementKind, rows: Vec<Vec<Expr>>) {
        match kind {
            ElementKind::Inertia => self.mass_matrix = Some(rows),
            ElementKind::Spring => self.stiffness_matrix = Some(rows),
        }
    }

    /// Parses an expression over this model's parameters.
    pub(crate) fn expr(&self, field: &str, text: &str) -> Result<Expr> {
        let names: Vec<&str> = self.parameters.iter().map(|p| p.name.as_str()).collect();
        match Expr::parse(field, text, &names) {
            Ok(e) => Ok(e),
            Err(err) => match parse_quantity(field, text, None) {
                Ok(q) => Ok(Expr::constant(q.si)),
                Err(_) => Err(err),
            },
        }
    }

    /// The index of coordinate `name`, or an error naming `field`.
    pub(crate) fn coordinate_index(&self, name: &str, field: &str) -> Result<usize> {
        self.coordinates.position(name).ok_or_else(|| {
            ModelError::UnknownCoordinate {
                name: name.to_string(),
                field: field.to_string(),
                suggestion: Suggestion::closest(name, self.coordinates.iter().map(String::as_str)),
                allowed: join_names(self.coordinates.iter().map(String::as_str)),
            }
            .into()
        })
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// A one-line description (may be empty).
    pub fn description(&self) -> &str {
        &self.description
    }

    /// Sets the description.
    pub fn with_description(mut self, text: &str) -> Self {
        self.description = text.to_string();
        self
    }

    /// Coordinate names, in order.
    pub fn coordinates(&self) -> &[String] {
        self.coordinates.names()
    }

    /// Whether the coordinate names exist as strings yet (generated names
    /// are made on first use; not a stable API: the crate's tests of what
    /// stays lazy).
    #[doc(hidden)]
    pub fn coordinate_names_made(&self) -> bool {
        self.coordinates.made()
    }

    /// Number of degrees of freedom.
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Parameters with their SI values.
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// The elements, in file order.
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// The mass and stiffness matrices given directly (entries are
    /// expressions), if any; they add to the element sums.
    pub(crate) fn direct_matrices(&self) -> [(ElementKind, Option<&[Vec<Expr>]>); 2] {
        [
            (ElementKind::Inertia, self.mass_matrix.as_deref()),
            (ElementKind::Spring, self.stiffness_matrix.as_deref()),
        ]
    }
}
