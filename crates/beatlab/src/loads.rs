//! Prescribed loads as expressions of time: forces on coordinates
//! (`x1=10*sin(2*pi*3*t)`, N or N·m) and base motions of the model's inputs
//! (`road=0.01*sin(2*pi*t)`, m or rad).
//!
//! ```text
//! f(t) = Σ F_k(t)·e_k − (M_u·ü(t) + C_u·u̇(t) + K_u·u(t))
//! ```
//!
//! The expressions may use `t` (s) and the model's parameters; u̇ and ü are
//! their exact symbolic derivatives in t ([`crate::symbolic`]), and every
//! expression is compiled to one tape evaluated per call.

use crate::damping::Damping;
use crate::error::{join_names, ModelError, Result};
use crate::expr::Expr;
use crate::model::Model;
use crate::symbolic::{Graph, Tape, Work};
use std::sync::Mutex;

/// Forces and base motions of one run.
#[derive(Debug)]
pub struct Loads {
    n: usize,
    tape: Tape,
    /// The tape's registers, its inputs (parameter values and, last, t) and
    /// its outputs: one set of buffers, so an evaluation allocates nothing.
    buffers: Mutex<(Work, Vec<f64>, Vec<f64>)>,
    /// Coordinate of each force (tape outputs 0..forces.len()).
    forces: Vec<usize>,
    /// Per base motion, the columns M_u, C_u, K_u of its input (tape
    /// outputs u, u̇, ü after the forces).
    bases: Vec<[Vec<f64>; 3]>,
}

impl Loads {
    /// Parses `forces` (`COORD=EXPR`) and `bases` (`INPUT=EXPR`).
    ///
    /// # Errors
    /// [`ModelError::BadOverride`]-style messages for a text without `=`,
    /// unknown coordinates or inputs, bad expressions, a parameter named `t`.
    pub fn new(
        model: &Model,
        damping: &Damping,
        forces: &[String],
        bases: &[String],
    ) -> Result<Self> {
        let p = model.parameters().len();
        let loaded = !forces.is_empty() || !bases.is_empty();
        if loaded && model.parameters().iter().any(|q| q.name == "t") {
            return Err(ModelError::Duplicate {
                kind: "name (a parameter and the time t of --force/--base)",
                name: "t".into(),
            }
            .into());
        }
        let mut names: Vec<&str> = model.parameters().iter().map(|q| q.name.as_str()).collect();
        names.push("t");
        let mut g = Graph::new();
        let mut outputs = Vec::new();
        let split = |field: &str, text: &str| -> Result<(String, String)> {
            let Some((name, expr)) = text.split_once('=') else {
                return Err(ModelError::OutOfRange {
                    field: field.into(),
                    value: format!("\"{text}\""),
                    allowed: "NAME=EXPR, an expression of t (s) and the parameters, e.g. \"x1=10*sin(2*pi*3*t)\"".into(),
                }
                .into());
            };
            Ok((name.trim().to_string(), expr.to_string()))
        };
        let mut force_coords = Vec::new();
        for text in forces {
            let (name, expr) = split("--force", text)?;
            let i = model.coordinate_index(&name, "--force")?;
            let e = Expr::parse(&format!("--force {name}"), &expr, &names)?;
            outputs.push(e.lower(&mut g));
            force_coords.push(i);
        }
        let mut base_cols = Vec::new();
        for text in bases {
            let (name, expr) = split("--base", text)?;
            let Some(r) = model.inputs().iter().position(|s| *s == name) else {
                return Err(ModelError::UnknownCoordinate {
                    name: name.clone(),
                    field: "--base".into(),
                    suggestion: crate::error::Suggestion::closest(
                        &name,
                        model.inputs().iter().map(String::as_str),
                    ),
                    allowed: format!(
                        "inputs: {}",
                        join_names(model.inputs().iter().map(String::as_str))
                    ),
                }
                .into());
            };
            let e = Expr::parse(&format!("--base {name}"), &expr, &names)?;
            let u = e.lower(&mut g);
            let ud = g.derivative(u, p);
            let udd = g.derivative(ud, p);
            outputs.extend([u, ud, udd]);
            let cols = damping
                .coupling
                .as_ref()
                .map(|c| c.column(r))
                .unwrap_or_default();
            base_cols.push(cols);
        }
        let tape = Tape::compile(&g, &outputs);
        let mut inputs = model.parameter_values();
        inputs.push(0.0);
        let values = vec![0.0; tape.outputs()];
        Ok(Self {
            n: model.dof(),
            buffers: Mutex::new((tape.work(), inputs, values)),
            tape,
            forces: force_coords,
            bases: base_cols,
        })
    }

    /// Whether there is no load.
    pub fn is_empty(&self) -> bool {
        self.forces.is_empty() && self.bases.is_empty()
    }

    /// f(t) into `out` (length n).
    pub fn eval(&self, t: f64, out: &mut [f64]) {
        out[..self.n].fill(0.0);
        if self.is_empty() {
            return;
        }
        let mut guard = self.buffers.lock().unwrap_or_else(|e| e.into_inner());
        let (work, inputs, values) = &mut *guard;
        *inputs.last_mut().expect("t") = t;
        self.tape.eval(inputs, work, values);
        for (k, &i) in self.forces.iter().enumerate() {
            out[i] += values[k];
        }
        let base = self.forces.len();
        for (b, [mu, cu, ku]) in self.bases.iter().enumerate() {
            let (u, ud, udd) = (
                values[base + 3 * b],
                values[base + 3 * b + 1],
                values[base + 3 * b + 2],
            );
            for i in 0..self.n {
                out[i] -= mu[i] * udd + cu[i] * ud + ku[i] * u;
            }
        }
    }
}
