//! Models written as energies: T(q, q̇) and U(q) → Lagrange's equations,
//! equilibria, linearisation and the nonlinear motion.
//!
//! A model may give `kinetic = "…"` and `potential = "…"`, expressions of the
//! parameters, the coordinates q and their velocities q̇ (`x1'`). With the
//! elements' M_el and K_el (which add), Lagrange's equations of the second
//! kind
//!
//! ```text
//! d/dt(∂T/∂q̇) − ∂T/∂q + ∂U/∂q = 0
//! ⇔ M(q) q̈ = −∂U/∂q + ∂T/∂q − (∂(M(q) q̇)/∂q) q̇          (full, nonlinear)
//! M = ∂²T/∂q̇∂q̇ (q*, 0),   K = ∂²U/∂q∂q (q*)               (linearised at q*)
//! ```
//!
//! with every derivative exact: the expressions are differentiated
//! symbolically ([`crate::symbolic`]) and compiled to tapes once, when the
//! model is read. T must be a quadratic form ½ q̇ᵀ M(q) q̇ ([`derive`]
//! proves it or names the coordinate of the offending term). The
//! equilibrium q* is q = 0, a given point, or solved (`equilibrium.rs`);
//! either way it is checked, so a linearisation is never made about a point
//! that is not an equilibrium.
//!
//! Units: U and T in J; ∂U/∂q in N (or N·m for an angle); M and K in the
//! units of the element form (kg, kg·m², N/m, N·m/rad).

mod derive;
mod equilibrium;
mod motion;

pub(crate) use equilibrium::point;
pub use equilibrium::MAX_ITERATIONS;
pub use motion::NonlinearDynamics;

use crate::error::Result;
use crate::expr::Expr;
use derive::Derived;

/// Where the model is linearised.
#[derive(Debug, Clone, PartialEq)]
pub enum Equilibrium {
    /// q* = 0 (the default), checked.
    Origin,
    /// q* given per coordinate (expressions over the parameters), checked.
    Given(Vec<Expr>),
    /// q* solved from ∇U = 0, starting from the guess (per coordinate).
    Solve(Vec<Expr>),
}

impl Equilibrium {
    /// The parameters the expressions mention (ascending).
    fn parameters(&self, count: usize) -> Vec<usize> {
        let exprs: &[Expr] = match self {
            Self::Origin => &[],
            Self::Given(e) | Self::Solve(e) => e,
        };
        (0..count)
            .filter(|&i| exprs.iter().any(|e| e.depends_on(i)))
            .collect()
    }
}

/// A model's energy expressions, derived and compiled.
#[derive(Debug, Clone)]
pub struct Energies {
    kinetic: Option<Expr>,
    potential: Option<Expr>,
    dissipation: Option<Expr>,
    equilibrium: Equilibrium,
    coordinates: Vec<String>,
    derived: Derived,
}

impl PartialEq for Energies {
    fn eq(&self, other: &Self) -> bool {
        self.kinetic == other.kinetic
            && self.potential == other.potential
            && self.dissipation == other.dissipation
            && self.equilibrium == other.equilibrium
            && self.coordinates == other.coordinates
    }
}

impl Energies {
    /// Derives the energies of a model with `coordinates` and `parameters`
    /// parameters. `kinetic` and `potential` are parsed with
    /// [`Expr::parse_energy`] over [parameters | coordinates | velocities].
    ///
    /// # Errors
    /// [`crate::error::ModelError::NotQuadratic`].
    pub fn new(
        coordinates: &[String],
        parameters: usize,
        [kinetic, potential, dissipation]: [Option<Expr>; 3],
        equilibrium: Equilibrium,
    ) -> Result<Self> {
        let derived = Derived::new(
            kinetic.as_ref(),
            potential.as_ref(),
            dissipation.as_ref(),
            parameters,
            coordinates,
        )?;
        Ok(Self {
            kinetic,
            potential,
            dissipation,
            equilibrium,
            coordinates: coordinates.to_vec(),
            derived,
        })
    }

    /// The kinetic energy expression, if any.
    pub fn kinetic(&self) -> Option<&Expr> {
        self.kinetic.as_ref()
    }

    /// The potential energy expression, if any.
    pub fn potential(&self) -> Option<&Expr> {
        self.potential.as_ref()
    }

    /// Rayleigh's dissipation function D(q, q̇), if any.
    pub fn dissipation(&self) -> Option<&Expr> {
        self.dissipation.as_ref()
    }

    /// Adds C(q*) = ∂²D/∂q̇∂q̇ to `c` (row-major n × n).
    pub fn add_linearised_damping(&self, params: &[f64], q: &[f64], c: &mut [f64]) {
        let (n, p) = (self.derived.n, self.derived.p);
        let mut inputs = vec![0.0; p + 2 * n];
        inputs[..p].copy_from_slice(&params[..p]);
        inputs[p..p + n].copy_from_slice(q);
        let mut upper = vec![0.0; self.derived.damping.outputs()];
        let mut work = self.derived.damping.work();
        self.derived.damping.eval(&inputs, &mut work, &mut upper);
        for i in 0..n {
            for j in 0..n {
                c[i * n + j] += upper[derive::upper_index(n, i, j)];
            }
        }
    }

    /// How the equilibrium is chosen.
    pub fn equilibrium_spec(&self) -> &Equilibrium {
        &self.equilibrium
    }

    /// The parameters the energies and the equilibrium depend on (ascending).
    pub fn parameters(&self) -> Vec<usize> {
        let mut ps = self.derived.parameters.clone();
        ps.extend(self.equilibrium.parameters(self.derived.p));
        ps.sort_unstable();
        ps.dedup();
        ps
    }

    /// Whether q* may move when the elements' stiffness changes (a given
    /// point is re-checked, a solved one re-solved).
    pub fn equilibrium_depends_on_elements(&self) -> bool {
        self.equilibrium != Equilibrium::Origin
    }

    /// Whether M(q*) depends on q (a double pendulum's does).
    pub fn mass_depends_on_coordinates(&self) -> bool {
        self.derived.mass_depends_on_q
    }

    /// The equilibrium at `params`, the elements' stiffness being `k_el`
    /// (row-major n × n): q = 0 or the given point, checked, or the solved one.
    ///
    /// # Errors
    /// [`crate::error::ModelError::NotAnEquilibrium`],
    /// [`crate::error::NumericError::EquilibriumNotFound`],
    /// [`crate::error::ModelError::NonFinite`].
    pub fn equilibrium(&self, params: &[f64], k_el: &[f64]) -> Result<Vec<f64>> {
        let n = self.coordinates.len();
        let d = &self.derived;
        match &self.equilibrium {
            Equilibrium::Origin => {
                let q = vec![0.0; n];
                equilibrium::check(d, &self.coordinates, params, &q, k_el)?;
                Ok(q)
            }
            Equilibrium::Given(e) => {
                let q: Vec<f64> = e.iter().map(|e| e.eval(params)).collect();
                equilibrium::check(d, &self.coordinates, params, &q, k_el)?;
                Ok(q)
            }
            Equilibrium::Solve(guess) => {
                let start: Vec<f64> = guess.iter().map(|e| e.eval(params)).collect();
                equilibrium::solve(d, &self.coordinates, params, &start, k_el)
            }
        }
    }

    /// Adds M(q*) = ∂²T/∂q̇∂q̇ and K(q*) = ∂²U/∂q∂q to `m` and `k`
    /// (row-major n × n).
    pub fn add_linearised(&self, params: &[f64], q: &[f64], m: &mut [f64], k: &mut [f64]) {
        let n = self.coordinates.len();
        let zero = vec![0.0; n * n];
        let s = equilibrium::statics(&self.derived, params, q, &zero);
        for i in 0..n * n {
            m[i] += s.mass[i];
            k[i] += s.hessian[i];
        }
    }

    /// The nonlinear equations at `params` about `q_star`, with the
    /// elements' constant M_el, K_el and C_el (dampers and damping matrix;
    /// row-major) added.
    pub fn dynamics(
        &self,
        params: &[f64],
        q_star: &[f64],
        [m_el, k_el, c_el]: [&[f64]; 3],
    ) -> NonlinearDynamics {
        NonlinearDynamics::new(&self.derived, params, q_star, m_el, k_el, c_el)
    }

    /// Instructions of the statics and motion tapes (for the documentation
    /// of costs and for tests).
    /// Instructions of the statics, motion and energy tapes, and of the
    /// motion and energy tapes specialised to `params` (the counts quoted
    /// in bench/README.md; tests/energies.rs asserts them).
    pub fn tape_lengths(&self, params: &[f64]) -> [usize; 5] {
        let (m, e) = self.derived.specialize(params);
        [
            self.derived.statics.len(),
            self.derived.motion.len(),
            self.derived.energy.len(),
            m.len(),
            e.len(),
        ]
    }
}

/// Coordinate values by name, serialised as a `{name: value}` map (an
/// equilibrium q*).
#[derive(Debug, Clone, PartialEq)]
pub struct NamedPoint(pub Vec<(String, f64)>);

impl NamedPoint {
    /// Pairs `names` with `values`.
    pub fn new(names: &[String], values: &[f64]) -> Self {
        Self(names.iter().cloned().zip(values.iter().copied()).collect())
    }

    /// The values, in coordinate order.
    pub fn values(&self) -> Vec<f64> {
        self.0.iter().map(|p| p.1).collect()
    }
}

impl serde::Serialize for NamedPoint {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_map(self.0.iter().map(|(k, v)| (k, v)))
    }
}

impl std::fmt::Display for NamedPoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<String> = self.0.iter().map(|p| p.0.clone()).collect();
        f.write_str(&point(&names, &self.values()))
    }
}
