//! The basis operations of one Lanczos step (`lanczos.rs`): w = OP v_j,
//! the local three-term recurrence, classical Gram–Schmidt against the
//! basis with Kahan–Parlett's "twice is enough" (Parlett, *The Symmetric
//! Eigenvalue Problem*, §6.9), the partial reorthogonalisation that the
//! estimates of `omega.rs` drive, and the storing of v_{j+1}.
//!
//! ```text
//! w = OP v_j = (K − σM)⁻¹ M v_j,   α_j = ⟨w, v_j⟩_M
//! w −= α_j v_j + β_j v_{j−1}       (plus the restart couplings)
//! h = VᵀMw,  w −= V h              (once; again if ‖w‖_M shrank below ‖w‖_M/√2;
//!                                   a third shrink: w in the span, β = 0)
//! v_{j+1} = w/β,  β = ‖w‖_M
//! ```
//!
//! With a diagonal M every pass is one read of the vectors it names
//! (`kernels.rs`); a general M adds z = Mw.

use super::kernels::{dots, map2, project, subtract, update, weighted_dot, Mass};
use super::lanczos::{Lanczos, Rng};
use super::omega::semi_orthogonality;

/// A pass of Gram–Schmidt that leaves less than this fraction of ‖w‖_M is repeated.
const TWICE: f64 = std::f64::consts::FRAC_1_SQRT_2;

impl Lanczos<'_> {
    /// w ← w − Σ coefs·v_c, then h = V[:, ..h.len()]ᵀ M w; returns ‖w‖_M.
    pub(super) fn project(&mut self, coefs: &[(usize, f64)], h: &mut [f64]) -> f64 {
        let n = self.n;
        match self.mass {
            Mass::Diagonal(d) => project(&self.v, n, d, coefs, &mut self.w, h)
                .max(0.0)
                .sqrt(),
            Mass::General(m) => {
                subtract(&self.v, n, coefs, &mut self.w);
                m.mul_vec(&self.w, &mut self.z);
                dots(&self.v, n, &self.z, h);
                weighted_dot(&self.w, &self.z, None).max(0.0).sqrt()
            }
        }
    }

    /// w ← w − V h; returns ‖w‖_M (z = Mw for a general M).
    pub(super) fn update(&mut self, h: &[f64]) -> f64 {
        // Zero coefficients are skipped: their columns are not read.
        let coefs: Vec<(usize, f64)> = h
            .iter()
            .copied()
            .enumerate()
            .filter(|c| c.1 != 0.0)
            .collect();
        match self.mass {
            Mass::Diagonal(d) => update(&self.v, self.n, d, &coefs, &mut self.w)
                .max(0.0)
                .sqrt(),
            Mass::General(m) => {
                subtract(&self.v, self.n, &coefs, &mut self.w);
                m.mul_vec(&self.w, &mut self.z);
                weighted_dot(&self.w, &self.z, None).max(0.0).sqrt()
            }
        }
    }

    /// The local recurrence `coefs` and the full reorthogonalisation of w
    /// against columns 0..cols, twice if needed (Kahan–Parlett); returns
    /// ‖w‖_M, or 0 when w lies in their span.
    pub(super) fn orthogonalise(&mut self, coefs: &[(usize, f64)], cols: usize) -> f64 {
        let mut h = vec![0.0; cols];
        let before = self.project(coefs, &mut h);
        self.reorthogonalise(&mut h, before)
    }

    /// [`Lanczos::orthogonalise`] once h = VᵀMw and ‖w‖_M = `before` are known.
    pub(super) fn reorthogonalise(&mut self, h: &mut [f64], before: f64) -> f64 {
        let once = self.update(h);
        if once >= TWICE * before {
            return once;
        }
        self.project(&[], h);
        let twice = self.update(h);
        if twice >= TWICE * once {
            twice
        } else {
            0.0
        }
    }

    /// Writes w/β into column `dest` (and M v_dest into mv for a general M).
    pub(super) fn store(&mut self, dest: usize, beta: f64) {
        let n = self.n;
        let col = &mut self.v[dest * n..(dest + 1) * n];
        map2(col, &self.w, &self.w, |a, _| a / beta);
        if let Mass::General(_) = self.mass {
            map2(&mut self.mv, &self.z, &self.z, |a, _| a / beta);
        }
    }

    /// Column `dest` ← a pseudo-random vector M-orthonormal to columns 0..cols.
    pub(super) fn random_column(&mut self, rng: &mut Rng, cols: usize, dest: usize) {
        for _ in 0..8 {
            rng.vector(&mut self.w);
            let mut beta = self.orthogonalise(&[], cols);
            if beta > 0.0 && cols > 0 {
                beta = self.orthogonalise(&[], cols);
            }
            if beta > 0.0 {
                self.store(dest, beta);
                return;
            }
        }
        self.w.fill(0.0);
        self.store(dest, 1.0);
    }

    /// M v_j into mv (general M; a diagonal M is applied on the fly).
    pub(super) fn refresh_mv(&mut self, j: usize) {
        if let Mass::General(m) = self.mass {
            m.mul_vec(&self.v[j * self.n..(j + 1) * self.n], &mut self.mv);
        }
    }

    /// Lanczos step j: T's column j and v_{j+1} (column j + 1, or m).
    /// w = OP v_j; returns α = ⟨w, v_j⟩_M (mv = M v_j for a general M).
    pub(super) fn apply(&mut self, j: usize) -> f64 {
        let n = self.n;
        let vj = &self.v[j * n..(j + 1) * n];
        self.iterations += 1;
        match self.mass {
            Mass::Diagonal(d) => {
                map2(&mut self.w, vj, d, |a, b| a * b);
                self.factor.solve_in_place(&mut self.w);
                weighted_dot(&self.w, vj, Some(d))
            }
            Mass::General(_) => {
                self.w.copy_from_slice(&self.mv);
                self.factor.solve_in_place(&mut self.w);
                weighted_dot(&self.w, &self.mv, None)
            }
        }
    }

    /// w after the local recurrence `coefs` of step j and, when the
    /// estimates of `omega.rs` ask for it, a measurement of its
    /// orthogonality and, if it is lost, the full reorthogonalisation (at
    /// every step without estimates); returns ‖w‖_M (0: w in the span).
    pub(super) fn next_vector(&mut self, coefs: &[(usize, f64)], j: usize, alpha: f64) -> f64 {
        if self.omega.is_none() {
            self.full_steps += 1;
            return self.orthogonalise(coefs, j + 1);
        }
        let local = self.project(coefs, &mut []);
        let omega = self.omega.as_mut().expect("estimates");
        if omega.estimate(alpha, local) <= semi_orthogonality() {
            omega.accept(local);
            return local;
        }
        let mut h = vec![0.0; j + 1];
        let norm = self.project(&[], &mut h);
        let lost = h.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let omega = self.omega.as_mut().expect("estimates");
        if norm > 0.0 && lost <= semi_orthogonality() * norm {
            omega.measured(&h, norm);
            return norm;
        }
        self.full_steps += 1;
        let beta = self.reorthogonalise(&mut h, norm);
        if let Some(omega) = self.omega.as_mut() {
            omega.reset(beta);
        }
        beta
    }
}
