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
//! Element values and map coefficients are [`Expr`]essions over the
//! parameters, which are stored in SI units, so any parameter can be changed
//! ([`Model::set_parameter`]) and the model re-assembled.

mod file;
mod presets;
mod system;

pub use presets::{preset, PRESETS};
pub use system::System;

use crate::error::{join_names, Error, ModelError, Result, Suggestion};
use crate::expr::{Expr, RESERVED};
use crate::units::parse_quantity;

/// A named parameter with its value in SI units.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Parameter {
    /// The name, usable in expressions.
    pub name: String,
    /// The value in SI units (kg, m, N/m, …).
    pub value_si: f64,
    /// The value as written (`"20 N/cm"`), or the SI number.
    pub written: String,
}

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
}

/// A model: coordinates, parameters, elements and optional direct matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    name: String,
    description: String,
    coordinates: Vec<String>,
    parameters: Vec<Parameter>,
    elements: Vec<Element>,
    mass_matrix: Option<Vec<Vec<Expr>>>,
    stiffness_matrix: Option<Vec<Vec<Expr>>>,
}

impl Model {
    /// Reads a model from TOML text (see the README for the format).
    ///
    /// # Errors
    /// Syntax errors, unknown keys, parameters, coordinates or units, bad
    /// expressions and malformed values, each naming the field.
    pub fn from_toml(text: &str) -> Result<Self> {
        file::parse(text)
    }

    /// Reads a model from a TOML file.
    ///
    /// # Errors
    /// As [`Model::from_toml`], plus [`Error::Io`].
    pub fn from_path(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: path.display().to_string(),
            source,
        })?;
        Self::from_toml(&text)
    }

    /// A preset name (`paper`, …) or a path to a TOML file.
    ///
    /// # Errors
    /// [`ModelError::UnknownPreset`] if `spec` is neither; otherwise as [`Model::from_path`].
    pub fn load(spec: &str) -> Result<Self> {
        let path = std::path::Path::new(spec);
        if path.exists() || spec.ends_with(".toml") {
            return Self::from_path(path);
        }
        preset(spec)
    }

    /// Starts a model with the given coordinate names and no parameters.
    ///
    /// # Errors
    /// [`ModelError::InvalidName`], [`ModelError::Duplicate`] or [`ModelError::EmptyModel`].
    pub fn new(name: &str, coordinates: &[&str]) -> Result<Self> {
        if coordinates.is_empty() {
            return Err(ModelError::EmptyModel {
                what: "`coordinates` is empty: a model needs at least one coordinate".into(),
            }
            .into());
        }
        let mut seen: Vec<String> = Vec::new();
        for c in coordinates {
            check_name("coordinate", c)?;
            if seen.iter().any(|s| s == c) {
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
            coordinates: seen,
            parameters: Vec::new(),
            elements: Vec::new(),
            mass_matrix: None,
            stiffness_matrix: None,
        })
    }

    /// Adds a parameter; `value` is a number (SI) or a quantity with unit.
    ///
    /// # Errors
    /// Bad name, duplicate, or a value that does not parse.
    pub fn with_parameter(mut self, name: &str, value: &str) -> Result<Self> {
        check_name("parameter", name)?;
        if self.parameters.iter().any(|p| p.name == name) {
            return Err(ModelError::Duplicate {
                kind: "parameter",
                name: name.to_string(),
            }
            .into());
        }
        let q = parse_quantity(&format!("parameters.{name}"), value, None)?;
        self.parameters.push(Parameter {
            name: name.to_string(),
            value_si: q.si,
            written: value.to_string(),
        });
        Ok(self)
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
        let mut m = Vec::new();
        for (coord, coef) in map {
            let idx = self.coordinate_index(coord, &format!("{field}: {}", map_key(kind)))?;
            let e = self.expr(&format!("{field}: {}.{coord}", map_key(kind)), coef)?;
            m.push((idx, e));
        }
        self.elements.push(Element {
            kind,
            label: label.to_string(),
            value,
            map: m,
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
        self.coordinates
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| {
                ModelError::UnknownCoordinate {
                    name: name.to_string(),
                    field: field.to_string(),
                    suggestion: Suggestion::closest(
                        name,
                        self.coordinates.iter().map(String::as_str),
                    ),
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
        &self.coordinates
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

    /// The index of parameter `name`.
    ///
    /// # Errors
    /// [`ModelError::UnknownParameter`] with the closest name.
    pub fn parameter_index(&self, name: &str) -> Result<usize> {
        self.parameters
            .iter()
            .position(|p| p.name == name)
            .ok_or_else(|| {
                ModelError::UnknownParameter {
                    name: name.to_string(),
                    field: "the model".to_string(),
                    suggestion: Suggestion::closest(
                        name,
                        self.parameters.iter().map(|p| p.name.as_str()),
                    ),
                    allowed: join_names(self.parameters.iter().map(|p| p.name.as_str())),
                }
                .into()
            })
    }

    /// The SI value of every parameter, in order (the slice expressions index).
    pub fn parameter_values(&self) -> Vec<f64> {
        self.parameters.iter().map(|p| p.value_si).collect()
    }

    /// Sets parameter `name` to `value_si` (SI units).
    ///
    /// # Errors
    /// Unknown parameter or non-finite value.
    pub fn set_parameter(&mut self, name: &str, value_si: f64) -> Result<()> {
        let i = self.parameter_index(name)?;
        if !value_si.is_finite() {
            return Err(ModelError::NonFinite {
                field: format!("parameter {name}"),
                value: value_si,
            }
            .into());
        }
        self.parameters[i].value_si = value_si;
        self.parameters[i].written = format!("{value_si}");
        Ok(())
    }

    /// Applies a `NAME=VALUE` override, VALUE a number (SI) or a quantity with unit.
    ///
    /// # Errors
    /// [`ModelError::BadOverride`] for a malformed text, or the errors of
    /// [`Model::parameter_index`] and [`parse_quantity`].
    pub fn apply_override(&mut self, text: &str) -> Result<()> {
        let Some((name, value)) = text.split_once('=') else {
            return Err(ModelError::BadOverride {
                text: text.to_string(),
                reason: "expected NAME=VALUE, e.g. c1=2500 or \"c1=25 N/cm\"".into(),
            }
            .into());
        };
        let name = name.trim();
        let i = self.parameter_index(name)?;
        let q = parse_quantity(&format!("override {name}"), value, None)?;
        self.parameters[i].value_si = q.si;
        self.parameters[i].written = value.trim().to_string();
        Ok(())
    }

    /// Assembles and validates M and K at the current parameter values.
    ///
    /// # Errors
    /// See [`System::new`], plus non-positive inertia, negative springs and
    /// non-finite values, each naming the element.
    pub fn assemble(&self) -> Result<System> {
        let (m, k) = self.assemble_with(&self.parameter_values())?;
        System::new(self.coordinates.clone(), m, k)
    }

    /// Assembles M and K for the given parameter values (indexed as
    /// [`Model::parameters`]) without the definiteness checks of [`System::new`]:
    /// the fast path of sweeps, whose modal solve checks the eigenvalues itself.
    ///
    /// # Errors
    /// Non-finite values, non-positive inertia, negative springs.
    pub fn assemble_with(
        &self,
        params: &[f64],
    ) -> Result<(crate::linalg::Matrix, crate::linalg::Matrix)> {
        let n = self.dof();
        let mut m = crate::linalg::Matrix::zeros(n);
        let mut k = crate::linalg::Matrix::zeros(n);
        for (kind, rows) in [
            (ElementKind::Inertia, &self.mass_matrix),
            (ElementKind::Spring, &self.stiffness_matrix),
        ] {
            let Some(rows) = rows else { continue };
            let target = if kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            for (i, row) in rows.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    let v = finite(
                        &format!("{}[{}][{}]", matrix_key(kind), i + 1, j + 1),
                        e.eval(params),
                    )?;
                    target[(i, j)] += v;
                }
            }
        }
        let mut g = Vec::with_capacity(n);
        for el in &self.elements {
            let section = format!("{} {}", kind_section(el.kind), el.label);
            let value = finite(&format!("{section}: value"), el.value.eval(params))?;
            match el.kind {
                ElementKind::Inertia if value <= 0.0 => {
                    return Err(ModelError::NonPositiveInertia {
                        element: section,
                        value,
                    }
                    .into())
                }
                ElementKind::Spring if value < 0.0 => {
                    return Err(ModelError::NegativeStiffness {
                        element: section,
                        value,
                    }
                    .into())
                }
                _ => {}
            }
            g.clear();
            for (idx, coef) in &el.map {
                let field = format!("{section}: {}.{}", map_key(el.kind), self.coordinates[*idx]);
                g.push((*idx, finite(&field, coef.eval(params))?));
            }
            let target = if el.kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            target.add_rank_one(value, &g);
        }
        Ok((m, k))
    }
}

fn finite(field: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ModelError::NonFinite {
            field: field.to_string(),
            value: v,
        }
        .into())
    }
}

pub(crate) fn kind_section(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "[[inertia]]",
        ElementKind::Spring => "[[spring]]",
    }
}

pub(crate) fn map_key(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "velocity",
        ElementKind::Spring => "stretch",
    }
}

pub(crate) fn matrix_key(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "mass_matrix",
        ElementKind::Spring => "stiffness_matrix",
    }
}

/// Names are identifiers (letter or `_` first, then letters, digits, `_`),
/// and not one of the expression language's reserved words.
fn check_name(kind: &'static str, name: &str) -> Result<()> {
    let mut chars = name.chars();
    let ok_first = chars.next().is_some_and(|c| c.is_alphabetic() || c == '_');
    if !ok_first || !chars.all(|c| c.is_alphanumeric() || c == '_') {
        return Err(ModelError::InvalidName {
            kind,
            name: name.to_string(),
            reason: "names start with a letter or '_' and contain only letters, digits and '_'"
                .into(),
        }
        .into());
    }
    if RESERVED.contains(&name) {
        return Err(ModelError::InvalidName {
            kind,
            name: name.to_string(),
            reason: format!("it is reserved ({})", RESERVED.join(", ")),
        }
        .into());
    }
    Ok(())
}
