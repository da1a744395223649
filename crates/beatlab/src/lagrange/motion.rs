//! The full nonlinear equations of motion M(q) q̈ = f(q, q̇) − K_el q − C_el q̇.
//!
//! q = q* + x: the integrator's x is the displacement from the equilibrium
//! q* about which the model is linearised, as in linear runs, so small
//! motions of both agree. One evaluation runs the motion tape of
//! [`super::derive`] once (M(q), f, T and U together), adds the elements'
//! constant M_el and −K_el q, factors M by Cholesky and solves: O(tape +
//! n³) with no allocation. Energies are T + ½ q̇ᵀM_el q̇ and
//! U + ½ qᵀK_el q − U(q*), so U is zero at the equilibrium.

use super::derive::{upper_index, upper_len, Derived};
use crate::error::{NumericError, Result};
use crate::linalg::small::{cholesky, cholesky_solve};
use crate::symbolic::{Tape, Work};

/// The right-hand side of the nonlinear equations, with its buffers.
#[derive(Debug, Clone)]
pub struct NonlinearDynamics {
    n: usize,
    p: usize,
    /// [M (upper) | f] with the parameters folded in.
    motion: Tape,
    /// [T | U] with the parameters folded in.
    energy: Tape,
    motion_work: Work,
    energy_work: Work,
    /// [params | q | q̇].
    inputs: Vec<f64>,
    outputs: Vec<f64>,
    /// Index into `outputs` of M's upper-triangle entry (i, j), row-major n × n.
    mass_index: Vec<usize>,
    has_elements: bool,
    q_star: Vec<f64>,
    m_el: Vec<f64>,
    k_el: Vec<f64>,
    c_el: Vec<f64>,
    u_star: f64,
    mass: Vec<f64>,
    factor: Vec<f64>,
}

impl NonlinearDynamics {
    pub(super) fn new(
        derived: &Derived,
        params: &[f64],
        q_star: &[f64],
        m_el: &[f64],
        k_el: &[f64],
        c_el: &[f64],
    ) -> Self {
        let (n, p) = (derived.n, derived.p);
        let mut inputs = vec![0.0; p + 2 * n];
        inputs[..p].copy_from_slice(&params[..p]);
        let (motion, energy) = derived.specialize(params);
        let mass_index = (0..n * n).map(|k| upper_index(n, k / n, k % n)).collect();
        let mut d = Self {
            n,
            p,
            motion_work: motion.work(),
            energy_work: energy.work(),
            outputs: vec![0.0; motion.outputs()],
            motion,
            energy,
            inputs,
            mass_index,
            has_elements: m_el.iter().chain(k_el).chain(c_el).any(|&v| v != 0.0),
            q_star: q_star.to_vec(),
            m_el: m_el.to_vec(),
            k_el: k_el.to_vec(),
            c_el: c_el.to_vec(),
            u_star: 0.0,
            mass: vec![0.0; n * n],
            factor: vec![0.0; n * n],
        };
        let zero = vec![0.0; n];
        d.u_star = d.energies(&zero, &zero).1;
        d
    }

    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The equilibrium q* the displacements are measured from.
    pub fn equilibrium(&self) -> &[f64] {
        &self.q_star
    }

    fn load(&mut self, x: &[f64], v: &[f64]) {
        let (n, p) = (self.n, self.p);
        for i in 0..n {
            self.inputs[p + i] = self.q_star[i] + x[i];
            self.inputs[p + n + i] = v[i];
        }
    }

    /// q̈ at displacement `x` (from q*) and velocity `v` into `out`.
    ///
    /// # Errors
    /// [`NumericError::Integration`] if M(q) is not positive definite there
    /// or a value is not finite.
    pub fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], out: &mut [f64]) -> Result<()> {
        let (n, p) = (self.n, self.p);
        self.load(x, v);
        self.motion
            .eval(&self.inputs, &mut self.motion_work, &mut self.outputs);
        for (m, &k) in self.mass.iter_mut().zip(&self.mass_index) {
            *m = self.outputs[k];
        }
        out.copy_from_slice(&self.outputs[upper_len(n)..]);
        if self.has_elements {
            for i in 0..n {
                for j in 0..n {
                    self.mass[i * n + j] += self.m_el[i * n + j];
                    out[i] -= self.k_el[i * n + j] * self.inputs[p + j]
                        + self.c_el[i * n + j] * self.inputs[p + n + j];
                }
            }
        }
        if !cholesky(&self.mass, n, &mut self.factor) || !out.iter().all(|f| f.is_finite()) {
            let q: Vec<f64> = self.inputs[p..p + n].to_vec();
            return Err(NumericError::Integration {
                method: "the nonlinear equations of motion",
                reason: format!(
                    "at t = {} s (q = [{}]) M(q) is not positive definite or a force is not finite",
                    crate::error::Shown(t),
                    q.iter()
                        .map(|v| crate::error::fmt_value(*v))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
            .into());
        }
        cholesky_solve(&self.factor, n, out);
        Ok(())
    }

    /// (T, U − U(q*)) at displacement `x` and velocity `v`, J.
    pub fn energies(&mut self, x: &[f64], v: &[f64]) -> (f64, f64) {
        let (n, p) = (self.n, self.p);
        self.load(x, v);
        let mut tu = [0.0; 2];
        self.energy
            .eval(&self.inputs, &mut self.energy_work, &mut tu);
        let (mut t, mut pot) = (tu[0], tu[1]);
        for i in 0..n {
            for j in 0..n {
                t += 0.5 * v[i] * self.m_el[i * n + j] * v[j];
                pot += 0.5 * self.inputs[p + i] * self.k_el[i * n + j] * self.inputs[p + j];
            }
        }
        (t, pot - self.u_star)
    }
}
