//! ∂M/∂p, ∂K/∂p and ∂C/∂p of a model at its current parameter values,
//! exact: every contribution of the assembly walk ([`crate::model`]'s
//! `walk`) that p enters is kept as a term and differentiated
//! symbolically.
//!
//! ```text
//! element, damper  A += v·g gᵀ       ⇒  ∂A/∂p = v′·g gᵀ + v·(g′ gᵀ + g g′ᵀ)
//! expression matrix entry a_ij(p)    ⇒  ∂a_ij/∂p, entrywise
//! file matrix (numbers)              ⇒  0
//! Rayleigh C = α M + β K             ⇒  ∂C/∂p = α′M + α ∂M/∂p + β′K + β ∂K/∂p
//!   (α, β from targets ζa, ζb, fa, fb: their closed form, differentiated)
//! energies T, U, D about q*          ⇒  energy.rs (q* moves with p)
//! ```
//!
//! (′ = ∂/∂p, of the symbolic derivative of the expression, [`Graph::derivative`];
//! units: those of the matrix per SI unit of p.) The walk runs with a sink
//! that [`keeps`](crate::model::AssemblySink::keeps) exactly the
//! expressions mentioning p, so the contributions p does not enter are only
//! checked, as in every assembly, and cost nothing more. Derivatives are
//! collected as triplets ([`Terms`]), which serve a dense model (as the n × n
//! [`MatrixDerivatives`]) and a sparse one (φᵀ ∂A/∂p ψ without a dense matrix)
//! alike.
//!
//! Modal damping (C = MΦ diag(2ζᵢωᵢ) ΦᵀM) depends on the eigenvectors; its
//! ∂C/∂p is not formed: [`DampingDerivative::Unavailable`] says so, and the
//! mass and stiffness derivatives are still given.
//!
//! # Errors
//! [`ModelError::UnknownParameter`] with the closest name; the walk's
//! checks (non-finite values, non-positive inertia, negative springs);
//! a model past [`MAX_DENSE_DOF`] for the dense [`MatrixDerivatives`];
//! the energies' (energy.rs).

use super::energy;
use super::terms::{expr_derivative, DampingDerivative, Terms};
use crate::error::{ModelError, Result};
use crate::expr::Expr;
use crate::lagrange::Energies;
use crate::model::{
    element_value, AssemblySink, Element, MatrixRole, Model, Rayleigh, MAX_DENSE_DOF,
};
use crate::symbolic::Graph;
use serde::Serialize;

/// Exact ∂M/∂p, ∂K/∂p, ∂C/∂p at the model's current parameter values:
/// dense row-major n × n, SI units per SI unit of p (kg/kg, (N/m)/(N/m),
/// (N·s/m)/(N·m·s/rad), …).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MatrixDerivatives {
    /// p, as named in the model.
    pub parameter: String,
    /// Degrees of freedom.
    pub n: usize,
    /// ∂M/∂p, row-major n × n.
    pub mass: Vec<f64>,
    /// ∂K/∂p, row-major n × n.
    pub stiffness: Vec<f64>,
    /// ∂C/∂p, row-major n × n (zeros without viscous damping; empty when
    /// [`DampingDerivative::Unavailable`]).
    pub damping: Vec<f64>,
    /// What `damping` is.
    pub damping_state: DampingDerivative,
}

/// The walk's sink: keeps what mentions p, drops the rest (module doc).
struct Collect<'m> {
    p: usize,
    entries: Vec<(MatrixRole, usize, usize, &'m Expr)>,
    elements: Vec<&'m Element>,
}

impl<'m> AssemblySink<'m> for Collect<'m> {
    fn entry(&mut self, _role: MatrixRole, _i: usize, _j: usize, _v: f64) {}

    fn rank_one(&mut self, _role: MatrixRole, _value: f64, _g: &[(usize, f64)]) {}

    fn energies(&mut self, _energies: &'m Energies, _params: &[f64]) -> Result<()> {
        Ok(())
    }

    fn takes_file(&self, _role: MatrixRole) -> bool {
        false
    }

    fn keeps(&self, e: &Expr) -> bool {
        e.depends_on(self.p)
    }

    fn keep_entry(&mut self, role: MatrixRole, i: usize, j: usize, e: &'m Expr) {
        self.entries.push((role, i, j, e));
    }

    fn keep_element(&mut self, el: &'m Element) {
        self.elements.push(el);
    }
}

/// Adds ∂(v·g gᵀ)/∂p = v′ g gᵀ + v (g′ gᵀ + g g′ᵀ) to `out`.
fn rank_one_derivative(
    out: &mut Vec<(usize, usize, f64)>,
    value: f64,
    value_prime: f64,
    g: &[(usize, f64, f64)],
) {
    for &(i, gi, di) in g {
        for &(j, gj, dj) in g {
            let v = value_prime * gi * gj + value * (di * gj + gi * dj);
            if v != 0.0 {
                out.push((i, j, v));
            }
        }
    }
}

/// The derivatives of `model`'s M, K (and C) with respect to parameter
/// `p` (an index of [`Model::parameters`]) at `params`, as triplets.
///
/// # Errors
/// The walk's checks; the energies' (energy.rs).
pub(crate) fn derivative_terms(model: &Model, p: usize, params: &[f64]) -> Result<Terms> {
    let mut sink = Collect {
        p,
        entries: Vec::new(),
        elements: Vec::new(),
    };
    model.walk(params, &mut sink)?;
    let mut t = Terms::new(model.dof());
    for &(role, i, j, e) in &sink.entries {
        t.part(role).push((i, j, expr_derivative(e, p, params)));
    }
    let mut g = Vec::new();
    for el in &sink.elements {
        let value = element_value(el, params)?;
        g.clear();
        for (idx, c) in &el.map {
            let v = model.coefficient(el, *idx, c.eval(params))?;
            g.push((*idx, v, expr_derivative(c, p, params)));
        }
        let role = crate::model::role_of(el.kind);
        rank_one_derivative(
            t.part(role),
            value,
            expr_derivative(&el.value, p, params),
            &g,
        );
    }
    if let Some(e) = model.energies() {
        energy::add_derivatives(model, e, p, params, &mut t)?;
    }
    // After the energies: Rayleigh damping reads the whole ∂M/∂p and ∂K/∂p.
    damping_terms(model, p, params, &mut t)?;
    Ok(t)
}

/// [`derivative_terms`] when they do not depend on the parameter values
/// at all, so that one evaluation serves every point (`None` otherwise).
/// Provably constant: an undamped model without energies or expression
/// matrix entries that mention p, each element p enters having p itself
/// as its value (v′ = 1) and map coefficients that mention no parameter
/// (g′ = 0, g fixed) — then ∂A/∂p = Σ g gᵀ, the same bits at any point.
///
/// # Errors
/// As [`derivative_terms`].
pub(crate) fn constant_terms(model: &Model, p: usize, params: &[f64]) -> Result<Option<Terms>> {
    if model.energies().is_some() || model.is_damped() {
        return Ok(None);
    }
    let mut sink = Collect {
        p,
        entries: Vec::new(),
        elements: Vec::new(),
    };
    model.walk(params, &mut sink)?;
    let fixed = |e: &Expr| (0..params.len()).all(|q| !e.depends_on(q));
    let linear = sink.entries.is_empty()
        && sink
            .elements
            .iter()
            .all(|el| el.value.bare_parameter() == Some(p) && el.map.iter().all(|(_, c)| fixed(c)));
    if !linear {
        return Ok(None);
    }
    derivative_terms(model, p, params).map(Some)
}

/// The viscous part of ∂C/∂p: dampers, the damping matrix, Rayleigh
/// (dissipation functions are the energies', energy.rs).
fn damping_terms(model: &Model, p: usize, params: &[f64], t: &mut Terms) -> Result<()> {
    let spec = model.damping_spec();
    let keys = model.damping_keys();
    if keys.iter().any(|k| *k != "loss_factor") {
        t.damping_state = DampingDerivative::Exact;
    }
    let mut g = Vec::new();
    for d in model.dampers() {
        let value = crate::model::damper_value(d, params)?;
        g.clear();
        for (idx, c) in &d.map {
            g.push((*idx, c.eval(params), expr_derivative(c, p, params)));
        }
        rank_one_derivative(
            &mut t.damping,
            value,
            expr_derivative(&d.value, p, params),
            &g,
        );
    }
    if let Some(rows) = &spec.matrix {
        for (i, row) in rows.iter().enumerate() {
            for (j, e) in row.iter().enumerate() {
                let v = expr_derivative(e, p, params);
                if v != 0.0 {
                    t.damping.push((i, j, v));
                }
            }
        }
    }
    if let Some(r) = &spec.rayleigh {
        let ([alpha, beta], [da, db]) = rayleigh_coefficients(r, p, params);
        let (m, k) = model.assemble_with(params)?;
        let n = model.dof();
        for (a, d_coef, coef, part) in [
            (&m, da, alpha, t.mass.clone()),
            (&k, db, beta, t.stiffness.clone()),
        ] {
            if d_coef != 0.0 {
                for i in 0..n {
                    for j in 0..n {
                        let v = d_coef * a[(i, j)];
                        if v != 0.0 {
                            t.damping.push((i, j, v));
                        }
                    }
                }
            }
            t.damping
                .extend(part.into_iter().map(|(i, j, v)| (i, j, coef * v)));
        }
    }
    if spec.modal.is_some() {
        t.damping.clear();
        t.damping_state = DampingDerivative::Unavailable {
            reason: "modal damping C = MΦ diag(2ζᵢωᵢ) ΦᵀM depends on the eigenvectors; its ∂C/∂p is not formed".into(),
        };
    }
    Ok(())
}

/// [α, β] of Rayleigh damping and [∂α/∂p, ∂β/∂p] (1/s, s per SI unit of
/// p): the given coefficients' derivatives, or the closed form of
/// [`crate::damping::rayleigh::from_targets`] built on the graph and
/// differentiated there.
fn rayleigh_coefficients(r: &Rayleigh, p: usize, params: &[f64]) -> ([f64; 2], [f64; 2]) {
    let mut g = Graph::new();
    let (alpha, beta) = match r {
        Rayleigh::Coefficients { alpha, beta } => (alpha.lower(&mut g), beta.lower(&mut g)),
        Rayleigh::Targets { zeta, at_hz } => {
            let [za, zb] = [zeta[0].lower(&mut g), zeta[1].lower(&mut g)];
            let two_pi = g.constant(2.0 * std::f64::consts::PI);
            let fa = at_hz[0].lower(&mut g);
            let fb = at_hz[1].lower(&mut g);
            let (wa, wb) = (g.mul(two_pi, fa), g.mul(two_pi, fb));
            let (wa2, wb2) = (g.mul(wa, wa), g.mul(wb, wb));
            let d = g.sub(wb2, wa2);
            let two = g.constant(2.0);
            // β = 2(ζb·ωb − ζa·ωa)/(ωb² − ωa²)
            let (zbwb, zawa) = (g.mul(zb, wb), g.mul(za, wa));
            let num = g.sub(zbwb, zawa);
            let num = g.mul(two, num);
            let beta = g.div(num, d);
            // α = 2·ωa·ωb·(ζa·ωb − ζb·ωa)/(ωb² − ωa²)
            let (zawb, zbwa) = (g.mul(za, wb), g.mul(zb, wa));
            let diff = g.sub(zawb, zbwa);
            let wab = g.mul(wa, wb);
            let num = g.mul(wab, diff);
            let num = g.mul(two, num);
            let alpha = g.div(num, d);
            (alpha, beta)
        }
    };
    let (da, db) = (g.derivative(alpha, p), g.derivative(beta, p));
    (
        [g.eval(alpha, params), g.eval(beta, params)],
        [g.eval(da, params), g.eval(db, params)],
    )
}

/// Exact ∂M/∂p, ∂K/∂p and ∂C/∂p of `model` at its current parameter
/// values (module doc).
///
/// # Errors
/// [`ModelError::UnknownParameter`] (with the closest name) for a
/// `parameter` the model does not have; [`ModelError::OutOfRange`] past
/// [`MAX_DENSE_DOF`] coordinates (the sensitivities of a sparse model do
/// not form dense matrices: [`crate::facade::Study::sensitivities`]); the
/// walk's checks; the energies' (their equilibrium, and
/// [`crate::error::NumericError::NotDifferentiable`] when q* cannot follow p).
pub fn matrix_derivatives(model: &Model, parameter: &str) -> Result<MatrixDerivatives> {
    let p = model.parameter_index(parameter)?;
    let n = model.dof();
    if n > MAX_DENSE_DOF {
        return Err(ModelError::OutOfRange {
            field: "matrix_derivatives".into(),
            value: format!("{n} coordinates"),
            allowed: format!(
                "dense n × n derivatives for at most {MAX_DENSE_DOF} coordinates; a larger model's sensitivities are Study::sensitivities'"
            ),
        }
        .into());
    }
    let t = derivative_terms(model, p, &model.parameter_values())?;
    let damping = match t.damping_state {
        DampingDerivative::Unavailable { .. } => Vec::new(),
        _ => t.dense(MatrixRole::Damping),
    };
    Ok(MatrixDerivatives {
        parameter: parameter.to_string(),
        n,
        mass: t.dense(MatrixRole::Mass),
        stiffness: t.dense(MatrixRole::Stiffness),
        damping,
        damping_state: t.damping_state.clone(),
    })
}
