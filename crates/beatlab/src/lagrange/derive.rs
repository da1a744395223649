//! From T(q, q̇) and U(q) to the tapes of the statics and of the motion.
//!
//! Variables are laid out as [parameters (p) | q (n) | q̇ (n)]. The kinetic
//! energy must be a quadratic form ½ q̇ᵀ M(q) q̇; this is proved on the
//! graph, exactly, by three facts:
//!
//! 1. T(q, 0) = 0 — no term without a velocity;
//! 2. ∂T/∂q̇ᵢ (q, 0) = 0 for every i — no term linear in a velocity
//!    (gyroscopic; a derivative that is 0/0 at rest, as of √(q̇²) = |q̇|, is
//!    refused as not differentiable there, not as gyroscopic);
//! 3. Mᵢⱼ = ∂²T/∂q̇ᵢ∂q̇ⱼ does not depend on any velocity — no term of
//!    order three or more.
//!
//! (Then T = ½ q̇ᵀ M(q) q̇ by Taylor's theorem in q̇.) Each is decided on the
//! simplified graph, so a term that only cancels after an identity the
//! simplifier does not know (sin² + cos² = 1) is refused rather than
//! accepted on faith; the message names the coordinate.
//!
//! Outputs (upper triangles row by row, i ≤ j):
//!
//! ```text
//! statics = [∂U/∂q (n) | ∂²U/∂q∂q (n(n+1)/2) | M(q) (n(n+1)/2) | U]
//! motion  = [M(q) (n(n+1)/2) | f (n)]
//! energy  = [T | U]
//! damping = [∂²D/∂q̇∂q̇ (n(n+1)/2)]
//! fᵢ      = −∂U/∂qᵢ + ∂T/∂qᵢ − Σₖ ∂²T/∂q̇ᵢ∂qₖ · q̇ₖ − ∂D/∂q̇ᵢ
//! ```
//!
//! where D(q, q̇) is Rayleigh's dissipation function (`dissipation`), which
//! must be a quadratic form in the velocities too.
//!
//! so that Lagrange's equations d/dt(∂T/∂q̇) − ∂T/∂q + ∂U/∂q = 0 read
//! M(q) q̈ = f(q, q̇). For a run, [`Derived::specialize`] folds the
//! parameters' values into the motion and energy tapes (products such as
//! m2·L1·L2 become constants), which leaves only the work that depends on
//! q and q̇.

use crate::error::{ModelError, Result};
use crate::expr::{abbreviate, Expr};
use crate::symbolic::{Graph, Id, Tape};

/// The compiled derivatives of one model's energies.
#[derive(Debug, Clone)]
pub(super) struct Derived {
    /// Degrees of freedom.
    pub n: usize,
    /// Number of parameters.
    pub p: usize,
    /// [∇U | ∇²U (upper) | M (upper) | U] at (params, q), velocities unused.
    pub statics: Tape,
    /// [M (upper) | f] at (params, q, q̇).
    pub motion: Tape,
    /// [T | U] at (params, q, q̇).
    pub energy: Tape,
    /// [C (upper)] = ∂²D/∂q̇∂q̇ at (params, q).
    pub damping: Tape,
    /// The graph behind the tapes, and the outputs of `motion` and `energy`,
    /// for [`Derived::specialize`].
    graph: Graph,
    motion_outputs: Vec<Id>,
    energy_outputs: Vec<Id>,
    /// The parameters T and U depend on, ascending.
    pub parameters: Vec<usize>,
    /// Whether M depends on q (then M is evaluated at the equilibrium).
    pub mass_depends_on_q: bool,
}

/// The number of entries of an upper triangle of an n × n matrix.
pub(super) fn upper_len(n: usize) -> usize {
    n * (n + 1) / 2
}

/// Position of (i, j), i ≤ j, in the row-by-row upper triangle.
pub(super) fn upper_index(n: usize, i: usize, j: usize) -> usize {
    let (i, j) = (i.min(j), i.max(j));
    i * n - i * (i + 1) / 2 + j
}

impl Derived {
    /// Derives and compiles; `coordinates` names the coordinates for messages.
    ///
    /// # Errors
    /// [`ModelError::NotQuadratic`] when T or D is not a quadratic form in q̇.
    pub fn new(
        kinetic: Option<&Expr>,
        potential: Option<&Expr>,
        dissipation: Option<&Expr>,
        p: usize,
        coordinates: &[String],
    ) -> Result<Self> {
        let n = coordinates.len();
        let q = |i: usize| p + i;
        let v = |i: usize| p + n + i;
        let mut g = Graph::new();
        let zero = g.constant(0.0);
        let t = kinetic.map_or(zero, |e| e.lower(&mut g));
        let u = potential.map_or(zero, |e| e.lower(&mut g));
        let d = dissipation.map_or(zero, |e| e.lower(&mut g));
        if let Some(e) = kinetic {
            check_quadratic(&mut g, t, "kinetic", e.text(), p, coordinates)?;
        }
        if let Some(e) = dissipation {
            check_quadratic(&mut g, d, "dissipation", e.text(), p, coordinates)?;
        }
        let rates: Vec<Id> = (0..n).map(|i| g.derivative(d, v(i))).collect();
        let mut damping = Vec::with_capacity(upper_len(n));
        for i in 0..n {
            for j in i..n {
                damping.push(g.derivative(rates[i], v(j)));
            }
        }
        let grad: Vec<Id> = (0..n).map(|i| g.derivative(u, q(i))).collect();
        let mut hessian = Vec::with_capacity(upper_len(n));
        let mut mass = Vec::with_capacity(upper_len(n));
        let momenta: Vec<Id> = (0..n).map(|i| g.derivative(t, v(i))).collect();
        for i in 0..n {
            for j in i..n {
                hessian.push(g.derivative(grad[i], q(j)));
                mass.push(g.derivative(momenta[i], v(j)));
            }
        }
        let mut force = Vec::with_capacity(n);
        for i in 0..n {
            let dt_dq = g.derivative(t, q(i));
            let mut fi = g.sub(dt_dq, grad[i]);
            for k in 0..n {
                let dp = g.derivative(momenta[i], q(k));
                let vk = g.var(v(k));
                let term = g.mul(dp, vk);
                fi = g.sub(fi, term);
            }
            fi = g.sub(fi, rates[i]);
            force.push(fi);
        }
        let mut statics_out = grad.clone();
        statics_out.extend(&hessian);
        statics_out.extend(&mass);
        statics_out.push(u);
        let mut motion_out = mass.clone();
        motion_out.extend(&force);
        let energy_out = vec![t, u];
        let mut used = g.variables(t);
        used.extend(g.variables(u));
        used.extend(g.variables(d));
        let parameters: Vec<usize> = {
            let mut ps: Vec<usize> = used.iter().copied().filter(|&x| x < p).collect();
            ps.sort_unstable();
            ps.dedup();
            ps
        };
        let mass_depends_on_q = mass.iter().any(|&m| g.depends_on_any(m, (0..n).map(q)));
        Ok(Self {
            n,
            p,
            statics: Tape::compile(&g, &statics_out),
            motion: Tape::compile(&g, &motion_out),
            energy: Tape::compile(&g, &energy_out),
            damping: Tape::compile(&g, &damping),
            graph: g,
            motion_outputs: motion_out,
            energy_outputs: energy_out,
            parameters,
            mass_depends_on_q,
        })
    }

    /// The motion and energy tapes with the parameters fixed at `params`
    /// (their variables replaced by constants and folded). They still read
    /// inputs laid out as [parameters | q | q̇]; the parameter slots are unused.
    pub fn specialize(&self, params: &[f64]) -> (Tape, Tape) {
        let mut g = self.graph.clone();
        let constants: Vec<Id> = params[..self.p].iter().map(|&v| g.constant(v)).collect();
        let by = |v: usize| constants.get(v).copied();
        let motion = g.substitute_all(&self.motion_outputs, &by);
        let energy = g.substitute_all(&self.energy_outputs, &by);
        (Tape::compile(&g, &motion), Tape::compile(&g, &energy))
    }
}

/// The three facts of the module documentation, or the error naming the
/// coordinate that breaks one.
fn check_quadratic(
    g: &mut Graph,
    t: Id,
    field: &'static str,
    text: &str,
    p: usize,
    coordinates: &[String],
) -> Result<()> {
    let n = coordinates.len();
    let refuse = |problem: String| -> crate::Error {
        ModelError::NotQuadratic {
            field,
            expression: abbreviate(text),
            problem,
        }
        .into()
    };
    let zero = g.constant(0.0);
    let at_rest = |g: &mut Graph, mut e: Id| {
        for i in 0..n {
            e = g.substitute(e, p + n + i, zero);
        }
        e
    };
    let t0 = at_rest(g, t);
    // As a constant, so that −0 (from −(+0)) counts as zero too.
    if g.as_const(t0) != Some(0.0) {
        return Err(refuse(if field == "kinetic" {
            "it has a term without any velocity (such a term belongs in the potential, with the opposite sign)".into()
        } else {
            "it has a term without any velocity".into()
        }));
    }
    for (i, name) in coordinates.iter().enumerate() {
        let pi = g.derivative(t, p + n + i);
        let p0 = at_rest(g, pi);
        match g.as_const(p0) {
            Some(0.0) => {}
            // 0/0 at rest, as for sqrt(x'^2) = |x'|: not a gyroscopic term,
            // but a function of the velocities with no derivative at rest.
            _ if g.has_undefined(p0) => {
                return Err(refuse(format!(
                    "its derivative in {name}' is 0/0 at rest ({name}' = 0), so it is not a polynomial of degree 2 in the velocities there (sqrt({name}'^2) = |{name}'| is not quadratic; write {name}'^2 for sqrt({name}'^4))"
                )))
            }
            _ => {
                return Err(refuse(format!(
                    "it has a term linear in {name}' (a gyroscopic term, which beatlab does not handle yet)"
                )))
            }
        }
        for (j, other) in coordinates.iter().enumerate().skip(i) {
            let mij = g.derivative(pi, p + n + j);
            if let Some(k) = g.variables(mij).into_iter().find(|&x| x >= p + n) {
                return Err(refuse(format!(
                    "its second derivative in {name}' and {other}' depends on {}', so it has a term of order higher than 2 in the velocities",
                    coordinates[k - p - n]
                )));
            }
        }
    }
    Ok(())
}
