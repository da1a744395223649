//! Damping and prescribed motions of a model.
//!
//! ```text
//! [[damper]]  D += ½·value·(h·q̇ + h_u·u̇)²    ⇒  C += value·h hᵀ,  C_u += value·h h_uᵀ   (N·s/m, N·m·s/rad)
//! damping_matrix = [[…]]                      ⇒  C += the matrix
//! rayleigh = { alpha, beta }                  ⇒  C += α·M + β·K,  C_u += α·M_u + β·K_u
//! rayleigh = { zeta = [ζa, ζb], at_hz = [fa, fb] }   α, β solved from ζ(ω) = α/(2ω) + β·ω/2
//! modal_damping = ζ or [ζ1, …, ζn]            ⇒  C += M Φ diag(2ζᵢωᵢ) Φᵀ M   (Φ mass-normalised; C_u unchanged)
//! loss_factor = η                             ⇒  K(1 + iη) in the frequency domain only
//! inputs = ["road", …]                        prescribed motions u that maps may use like coordinates
//! ```
//!
//! The model holds these as expressions; [`Model::assemble_viscous`] and
//! [`Model::input_coupling`] evaluate what needs no modal analysis, and
//! [`crate::damping`] adds Rayleigh and modal damping, which need M, K and
//! the modes. With inputs the equations of motion read
//! M q̈ + C q̇ + K q = f − M_u ü − C_u u̇ − K_u u.

use super::walk::{damper_value, finite};
use super::Model;
use crate::error::{join_names, ModelError, Result, Suggestion};
use crate::expr::Expr;
use crate::linalg::Matrix;

/// (index, coefficient) pairs of a linear map over coordinates or inputs.
pub(super) type LinearMap = Vec<(usize, Expr)>;

/// A viscous damper: D = ½·value·(h·q̇ + h_u·u̇)².
#[derive(Debug, Clone, PartialEq)]
pub struct Damper {
    /// A label for messages.
    pub label: String,
    /// The damping coefficient (N·s/m, N·m·s/rad), ≥ 0.
    pub value: Expr,
    /// (coordinate index, coefficient) pairs: the rate map h.
    pub map: Vec<(usize, Expr)>,
    /// (input index, coefficient) pairs: h_u.
    pub input_map: Vec<(usize, Expr)>,
}

/// Rayleigh damping C = α·M + β·K, given or from two target ratios.
#[derive(Debug, Clone, PartialEq)]
pub enum Rayleigh {
    /// α (1/s) and β (s) given.
    Coefficients {
        /// α, 1/s.
        alpha: Expr,
        /// β, s.
        beta: Expr,
    },
    /// ζ(2π·fa) = ζa and ζ(2π·fb) = ζb.
    Targets {
        /// ζa, ζb.
        zeta: [Expr; 2],
        /// fa, fb, Hz.
        at_hz: [Expr; 2],
    },
}

/// Modal damping ratios.
#[derive(Debug, Clone, PartialEq)]
pub enum ModalDamping {
    /// The same ζ for every mode.
    Uniform(Expr),
    /// One ζ per mode, in ascending order of frequency.
    PerMode(Vec<Expr>),
}

/// Everything a model says about damping besides its dampers.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DampingSpec {
    /// `damping_matrix`, entries as expressions.
    pub matrix: Option<Vec<Vec<Expr>>>,
    /// `rayleigh`.
    pub rayleigh: Option<Rayleigh>,
    /// `modal_damping`.
    pub modal: Option<ModalDamping>,
    /// `loss_factor` η (hysteretic, frequency domain only).
    pub loss_factor: Option<Expr>,
}

/// How prescribed motions u enter the equations: M_u, C_u, K_u (n × r,
/// row-major), so that the generalised force is −(M_u ü + C_u u̇ + K_u u).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct InputCoupling {
    /// The inputs' names (r of them).
    pub inputs: Vec<String>,
    /// M_u, kg (n × r).
    pub mass: Vec<f64>,
    /// C_u, N·s/m (n × r).
    pub damping: Vec<f64>,
    /// K_u, N/m (n × r).
    pub stiffness: Vec<f64>,
}

impl InputCoupling {
    /// Column `r` (input r) of M_u, C_u and K_u.
    pub fn column(&self, r: usize) -> [Vec<f64>; 3] {
        let cols = self.inputs.len();
        let n = self.mass.len() / cols.max(1);
        let col = |a: &[f64]| (0..n).map(|i| a[i * cols + r]).collect();
        [col(&self.mass), col(&self.damping), col(&self.stiffness)]
    }
}

impl Model {
    /// Declares prescribed motions (base or support excitation) that element
    /// maps may use like coordinates.
    ///
    /// # Errors
    /// Bad or duplicate names (also against the coordinates).
    pub fn with_inputs(mut self, names: &[&str]) -> Result<Self> {
        for name in names {
            super::names::check_name("input", name)?;
            if self.inputs.iter().any(|s| s == name) || self.coordinates.position(name).is_some() {
                return Err(ModelError::Duplicate {
                    kind: "input or coordinate",
                    name: name.to_string(),
                }
                .into());
            }
            self.inputs.push(name.to_string());
        }
        Ok(self)
    }

    /// The prescribed motions, in order.
    pub fn inputs(&self) -> &[String] {
        &self.inputs
    }

    /// The index of input `name`, or an error naming `field`.
    pub fn input_index(&self, name: &str, field: &str) -> Result<usize> {
        self.inputs.iter().position(|c| c == name).ok_or_else(|| {
            ModelError::UnknownCoordinate {
                name: name.to_string(),
                field: field.to_string(),
                suggestion: Suggestion::closest(name, self.inputs.iter().map(String::as_str)),
                allowed: format!(
                    "inputs: {}",
                    join_names(self.inputs.iter().map(String::as_str))
                ),
            }
            .into()
        })
    }

    /// Splits a map's (name, coefficient) pairs into coordinate and input parts.
    pub(super) fn split_map(
        &self,
        field: &str,
        key: &str,
        map: &[(&str, &str)],
    ) -> Result<(LinearMap, LinearMap)> {
        let (mut q, mut u) = (Vec::new(), Vec::new());
        for (name, coef) in map {
            if let Some(r) = self.inputs.iter().position(|s| s == name) {
                u.push((r, self.expr(&format!("{field}: {key}.{name}"), coef)?));
                continue;
            }
            let i = self.coordinates.position(name).ok_or_else(|| {
                let names = self.coordinates.iter().chain(&self.inputs);
                crate::Error::from(ModelError::UnknownCoordinate {
                    name: name.to_string(),
                    field: format!("{field}: {key}"),
                    suggestion: Suggestion::closest(name, names.clone().map(String::as_str)),
                    allowed: join_names(names.map(String::as_str)),
                })
            })?;
            q.push((i, self.expr(&format!("{field}: {key}.{name}"), coef)?));
        }
        Ok((q, u))
    }

    /// Adds a viscous damper; `value` and the rate coefficients are expressions.
    ///
    /// # Errors
    /// Unknown parameters, coordinates or inputs; bad expressions.
    pub fn with_damper(mut self, label: &str, value: &str, map: &[(&str, &str)]) -> Result<Self> {
        let field = format!("[[damper]] {label}");
        let value = self.expr(&format!("{field}: value"), value)?;
        let (map, input_map) = self.split_map(&field, "rate", map)?;
        self.dampers.push(Damper {
            label: label.to_string(),
            value,
            map,
            input_map,
        });
        Ok(self)
    }

    /// The dampers, in file order.
    pub fn dampers(&self) -> &[Damper] {
        &self.dampers
    }

    /// Rayleigh, modal and hysteretic damping and the damping matrix.
    pub fn damping_spec(&self) -> &DampingSpec {
        &self.damping
    }

    /// Sets the damping specification.
    pub fn with_damping_spec(mut self, spec: DampingSpec) -> Self {
        self.damping = spec;
        self
    }

    /// Whether the model has any damping (dampers, a damping matrix,
    /// Rayleigh, modal, hysteretic or a dissipation function).
    pub fn is_damped(&self) -> bool {
        !self.damping_keys().is_empty()
    }

    /// The model-file keys of the damping the model has, in file order:
    /// `damper`, `damping_matrix`, `rayleigh`, `modal_damping`,
    /// `loss_factor`, `dissipation` (empty when undamped).
    pub fn damping_keys(&self) -> Vec<&'static str> {
        let d = &self.damping;
        let dissipation = self
            .energies
            .as_ref()
            .is_some_and(|e| e.dissipation().is_some());
        [
            ("damper", !self.dampers.is_empty()),
            (
                "damping_matrix",
                d.matrix.is_some() || self.file_matrices.damping.is_some(),
            ),
            ("rayleigh", d.rayleigh.is_some()),
            ("modal_damping", d.modal.is_some()),
            ("loss_factor", d.loss_factor.is_some()),
            ("dissipation", dissipation),
        ]
        .into_iter()
        .filter_map(|(key, present)| present.then_some(key))
        .collect()
    }

    /// C of the dampers, the damping matrix and the dissipation function
    /// (linearised at the equilibrium `q_star`), at `params`; `None` when
    /// none of them is given. Rayleigh and modal damping are added by
    /// [`crate::damping`].
    ///
    /// # Errors
    /// Non-finite values, negative dampers (naming the element).
    pub fn assemble_viscous(
        &self,
        params: &[f64],
        q_star: Option<&[f64]>,
    ) -> Result<Option<Matrix>> {
        let dissipation = self.energies.as_ref().filter(|e| e.dissipation().is_some());
        if self.dampers.is_empty()
            && self.damping.matrix.is_none()
            && self.file_matrices.damping.is_none()
            && dissipation.is_none()
        {
            return Ok(None);
        }
        let n = self.dof();
        let mut c = self.assemble_viscous_elements(params)?;
        if let Some(e) = dissipation {
            let zero = vec![0.0; n];
            e.add_linearised_damping(params, q_star.unwrap_or(&zero), c.as_mut_slice());
        }
        Ok(Some(c))
    }

    /// M_u, C_u and K_u of the inputs at `params` (`None` without inputs).
    ///
    /// # Errors
    /// Non-finite values.
    pub fn input_coupling(&self, params: &[f64]) -> Result<Option<InputCoupling>> {
        if self.inputs.is_empty() {
            return Ok(None);
        }
        let (n, r) = (self.dof(), self.inputs.len());
        let mut out = InputCoupling {
            inputs: self.inputs.clone(),
            mass: vec![0.0; n * r],
            damping: vec![0.0; n * r],
            stiffness: vec![0.0; n * r],
        };
        let add = |target: &mut Vec<f64>,
                   label: &str,
                   value: f64,
                   map: &[(usize, Expr)],
                   input_map: &[(usize, Expr)]|
         -> Result<()> {
            for (i, a) in map {
                for (k, b) in input_map {
                    let (a, b) = (a.eval(params), b.eval(params));
                    target[i * r + k] += finite(label, value * a * b)?;
                }
            }
            Ok(())
        };
        for el in &self.elements {
            if el.input_map.is_empty() {
                continue;
            }
            let value = el.value.eval(params);
            let target = match el.kind {
                super::ElementKind::Inertia => &mut out.mass,
                super::ElementKind::Spring => &mut out.stiffness,
            };
            let label = format!("{} {}: value", super::kind_section(el.kind), el.label);
            add(target, &label, value, &el.map, &el.input_map)?;
        }
        for d in &self.dampers {
            if d.input_map.is_empty() {
                continue;
            }
            let value = damper_value(d, params)?;
            add(
                &mut out.damping,
                &format!("[[damper]] {}", d.label),
                value,
                &d.map,
                &d.input_map,
            )?;
        }
        Ok(Some(out))
    }
}
