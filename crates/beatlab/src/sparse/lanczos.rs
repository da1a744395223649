//! Generalised shift-invert Lanczos with full reorthogonalisation and thick
//! restart (Wu & Simon 2000), for the eigenvalues of (K, M) nearest above σ.
//!
//! ```text
//! OP = (K − σM)⁻¹M,  ⟨x, y⟩_M = xᵀMy      (OP is M-self-adjoint)
//! K φ = λ M φ  ⇔  OP φ = θ φ,  θ = 1/(λ − σ),  λ = σ + 1/θ   (rad²/s²)
//! OP V_m = V_m T_m + β_m v_{m+1} e_mᵀ,  V_mᵀ M V_m = I,  T_m = V_mᵀ M OP V_m
//! Ritz pair (θ_i, V_m y_i): residual ‖OP x − θ x‖_M = ρ_i = |β_m y_{m,i}|
//! ```
//!
//! The wanted eigenvalues are the `want` largest θ (algebraically): the
//! eigenvalues just above σ. Eigenvalues below σ (θ < 0, only for a shift
//! inside the spectrum) are never wanted.
//!
//! - **Basis**: m = min(n, 2·want + 20) M-orthonormal vectors plus the
//!   residual vector, n·(m + 1) numbers, column-major.
//! - **Step j**: w = OP v_j; α_j = ⟨w, v_j⟩_M; the local recurrence
//!   w −= α_j v_j + Σ_{i<j} T_ij v_i (β_j v_{j−1}, or the restart couplings s_i);
//!   then *full* reorthogonalisation against v_0 … v_j by classical
//!   Gram–Schmidt, with Kahan–Parlett's "twice is enough" (Parlett, *The
//!   Symmetric Eigenvalue Problem*, §6.9): a pass that shrinks ‖w‖_M below
//!   ‖w‖_M/√2 is repeated once; if the second shrinks it again, w lies in the
//!   span (an invariant subspace): β_{j+1} = 0 and v_{j+1} is a fresh
//!   pseudo-random vector orthogonalised against the basis. That random
//!   restart (and the Sturm check of the entry point, which runs again from
//!   a random vector with the modes found locked) is what finds every copy
//!   of a repeated eigenvalue, which a single Krylov sequence does not contain.
//! - **Thick restart** after m steps: T_m = Y Θ Yᵀ; keep the k = want +
//!   (m − want)/2 largest Ritz pairs, V_k ← V_m Y_k, v_{k+1} ← v_{m+1},
//!   T ← [diag(θ) s; sᵀ …] with s_i = β_m y_{m,i}. Converged kept pairs are
//!   **locked**: s_i := 0, so they no longer change.
//! - **Convergence**: ρ_i ≤ [`lanczos_tolerance`] (10⁻¹⁴·|θ_i|
//!   plus 4ε·max|θ|, the accuracy floor of the eigenvectors of T_m) for
//!   each of the `want` largest θ.
//! - **Start**: OP²r for a fixed pseudo-random r (SplitMix64, fixed seed;
//!   the two applications damp the unwanted small θ by (θ/θ_max)², worth
//!   about two steps of the basis), so a run is reproducible; products and
//!   dot products are summed in fixed row blocks, so the result does not
//!   depend on the number of threads.
//! - **Cost**: per step one solve with the factor of K − σM and two reads
//!   of the basis (`kernels.rs`: the local recurrence, M-products and norms
//!   are fused into them for a diagonal M), i.e. ≈ 2·Σ_j j·n·8 bytes of
//!   memory traffic for a run of j steps — the bound on large problems. The
//!   convergence test runs every 1 + m/80 steps, so a run stops soon after
//!   the last wanted pair converges rather than at the end of a cycle.
//!
//! # Errors
//! [`NumericError::LanczosNotConverged`] after [`max_steps`] operator
//! applications; [`NumericError::Eigensolver`] if faer fails on T_m.

use super::factor::Factor;
use super::kernels::{
    dots, eigen_desc, map2, project, subtract, transform, update, weighted_dot, Mass,
};
use crate::error::NumericError;

/// Relative residual ρ/|θ| at which a Ritz pair (θ, x) of OP counts as
/// converged ("well below 10⁻¹²").
pub const LANCZOS_RELATIVE_TOLERANCE: f64 = 1e-14;

/// The largest Ritz residual ρ = ‖OP x − θx‖_M of a converged Ritz pair:
/// [`LANCZOS_RELATIVE_TOLERANCE`]·|θ| + 4·ε·`theta_max` (max|θ| of T: its
/// eigenvectors, and so ρ, carry an absolute error of a few ε·‖T‖₂ whatever
/// the iteration does). The c·ε form of [`crate::rules`].
pub fn lanczos_tolerance(theta: f64, theta_max: f64) -> f64 {
    LANCZOS_RELATIVE_TOLERANCE * theta.abs() + 4.0 * f64::EPSILON * theta_max.abs()
}

/// A pass of Gram–Schmidt that leaves less than this fraction of ‖w‖_M is repeated.
const TWICE: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// Operator applications to the random start vector before the first step.
const PREFILTER: usize = 2;

/// The budget of operator applications for `want` modes with basis size m.
pub fn max_steps(want: usize, m: usize) -> usize {
    40 * m + 20 * want
}

/// The Ritz pairs found: θ descending, vectors n × want column-major.
pub(super) struct Ritz {
    pub theta: Vec<f64>,
    pub vectors: Vec<f64>,
    pub iterations: usize,
    pub restarts: usize,
}

/// SplitMix64: the deterministic pseudo-random start and restart vectors.
pub(super) struct Rng(u64);

impl Rng {
    pub fn new() -> Self {
        Rng(0x5eed_bea7_1ab0_2024)
    }

    fn vector(&mut self, x: &mut [f64]) {
        for xi in x {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            *xi = (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0;
        }
    }
}

/// Ritz values (descending), vectors (size × size column-major), residual
/// estimates, and whether the `want` largest have converged.
type RitzSet = (Vec<f64>, Vec<f64>, Vec<f64>, bool);

/// The Lanczos process on OP = (K − σM)⁻¹M.
pub(super) struct Lanczos<'a> {
    factor: &'a Factor,
    mass: &'a Mass<'a>,
    n: usize,
    m: usize,
    /// The basis, n × (m + 1): v_0 … v_{m−1} and the residual vector.
    v: Vec<f64>,
    /// T, m × m row-major.
    t: Vec<f64>,
    beta_m: f64,
    iterations: usize,
    restarts: usize,
    /// Workspace: w, z (= Mw for a general M) and M v_j.
    w: Vec<f64>,
    z: Vec<f64>,
    mv: Vec<f64>,
}

impl<'a> Lanczos<'a> {
    /// A process with basis size m ≤ n.
    pub fn new(factor: &'a Factor, mass: &'a Mass<'a>, n: usize, m: usize) -> Self {
        Self {
            factor,
            mass,
            n,
            m,
            v: vec![0.0; n * (m + 1)],
            t: vec![0.0; m * m],
            beta_m: 0.0,
            iterations: 0,
            restarts: 0,
            w: vec![0.0; n],
            z: vec![0.0; n],
            mv: vec![0.0; n],
        }
    }

    /// w ← w − Σ coefs·v_c, then h = V[:, ..h.len()]ᵀ M w; returns ‖w‖_M.
    fn project(&mut self, coefs: &[(usize, f64)], h: &mut [f64]) -> f64 {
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
    fn update(&mut self, h: &[f64]) -> f64 {
        let coefs: Vec<(usize, f64)> = h.iter().copied().enumerate().collect();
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
    fn orthogonalise(&mut self, coefs: &[(usize, f64)], cols: usize) -> f64 {
        let mut h = vec![0.0; cols];
        let before = self.project(coefs, &mut h);
        let once = self.update(&h);
        if once >= TWICE * before {
            return once;
        }
        self.project(&[], &mut h);
        let twice = self.update(&h);
        if twice >= TWICE * once {
            twice
        } else {
            0.0
        }
    }

    /// Writes w/β into column `dest` (and M v_dest into mv for a general M).
    fn store(&mut self, dest: usize, beta: f64) {
        let n = self.n;
        let col = &mut self.v[dest * n..(dest + 1) * n];
        map2(col, &self.w, &self.w, |a, _| a / beta);
        if let Mass::General(_) = self.mass {
            map2(&mut self.mv, &self.z, &self.z, |a, _| a / beta);
        }
    }

    /// Column `dest` ← a pseudo-random vector M-orthonormal to columns 0..cols.
    fn random_column(&mut self, rng: &mut Rng, cols: usize, dest: usize) {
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
    fn refresh_mv(&mut self, j: usize) {
        if let Mass::General(m) = self.mass {
            m.mul_vec(&self.v[j * self.n..(j + 1) * self.n], &mut self.mv);
        }
    }

    /// Lanczos step j: T's column j and v_{j+1} (column j + 1, or m).
    /// w = OP v_j; returns α = ⟨w, v_j⟩_M (mv = M v_j for a general M).
    fn apply(&mut self, j: usize) -> f64 {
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

    /// Lanczos step j: T's column j and v_{j+1} (column j + 1, or m).
    fn step(&mut self, j: usize, rng: &mut Rng) {
        let (n, m) = (self.n, self.m);
        let alpha = self.apply(j);
        self.t[j * m + j] = alpha;
        let mut coefs: Vec<(usize, f64)> = (0..j)
            .map(|i| (i, self.t[i * m + j]))
            .filter(|c| c.1 != 0.0)
            .collect();
        coefs.push((j, alpha));
        let beta = if j + 1 == n {
            0.0
        } else {
            self.orthogonalise(&coefs, j + 1)
        };
        let dest = if j + 1 < m { j + 1 } else { m };
        if beta > 0.0 {
            self.store(dest, beta);
        } else if j + 1 < n {
            self.random_column(rng, j + 1, dest);
        }
        if j + 1 < m {
            self.t[j * m + j + 1] = beta;
            self.t[(j + 1) * m + j] = beta;
        } else {
            self.beta_m = beta;
        }
    }

    /// The Ritz set of the leading `size` × `size` block of T.
    fn ritz(&self, size: usize, want: usize) -> Result<RitzSet, NumericError> {
        let m = self.m;
        let beta = if size == m {
            self.beta_m
        } else {
            self.t[(size - 1) * m + size]
        };
        let block: Vec<f64> = (0..size * size)
            .map(|p| self.t[(p / size) * m + p % size])
            .collect();
        let (theta, y) = eigen_desc(&block, size)?;
        let top = theta.iter().fold(0.0f64, |a, t| a.max(t.abs()));
        let rho: Vec<f64> = (0..size)
            .map(|i| (beta * y[i * size + size - 1]).abs())
            .collect();
        let done = (0..want).all(|i| rho[i] <= lanczos_tolerance(theta[i], top));
        Ok((theta, y, rho, done))
    }

    /// The `want` largest Ritz pairs, converged; `locked` (θ, n × F
    /// M-orthonormal eigenvectors) start the basis as converged pairs.
    pub fn run(
        mut self,
        want: usize,
        locked: Option<(&[f64], &[f64])>,
        rng: &mut Rng,
    ) -> Result<Ritz, NumericError> {
        let (n, m) = (self.n, self.m);
        let mut k = 0;
        if let Some((theta, vectors)) = locked {
            k = theta.len();
            self.v[..n * k].copy_from_slice(vectors);
            for (i, &th) in theta.iter().enumerate() {
                self.t[i * m + i] = th;
            }
        }
        self.random_column(rng, k, k);
        self.refresh_mv(k);
        // The start vector OP²r (M-orthonormal to the locked columns): its
        // components along the wanted modes gain (θ_i/θ_j)² on the rest,
        // which saves about two steps of a growing basis for two solves.
        for _ in 0..PREFILTER {
            self.apply(k);
            let beta = self.orthogonalise(&[], k);
            if beta > 0.0 {
                self.store(k, beta);
                self.refresh_mv(k);
            }
        }
        let budget = max_steps(want, m);
        let cadence = 1 + m / 80;
        loop {
            let mut size = m;
            for j in k..m {
                self.step(j, rng);
                let s = j + 1;
                if s < m && s >= want && (s - k) % cadence == 0 && self.ritz(s, want)?.3 {
                    size = s;
                    break;
                }
            }
            let (theta, y, rho, done) = self.ritz(size, want)?;
            let top = theta.iter().fold(0.0f64, |a, t| a.max(t.abs()));
            let converged = |i: usize| rho[i] <= lanczos_tolerance(theta[i], top);
            if done || self.iterations >= budget {
                if !done {
                    let worst = (0..want)
                        .map(|i| rho[i] / theta[i].abs())
                        .fold(0.0, f64::max);
                    return Err(NumericError::LanczosNotConverged {
                        converged: (0..want).filter(|&i| converged(i)).count(),
                        wanted: want,
                        iterations: self.iterations,
                        restarts: self.restarts,
                        residual: worst,
                        tolerance: lanczos_tolerance(1.0, top / theta[want - 1].abs()),
                    });
                }
                transform(&mut self.v, n, size, &y, want);
                self.v.truncate(n * want);
                self.v.shrink_to_fit();
                return Ok(Ritz {
                    theta: theta[..want].to_vec(),
                    vectors: self.v,
                    iterations: self.iterations,
                    restarts: self.restarts,
                });
            }
            // Thick restart: keep the k largest Ritz pairs, lock the converged.
            k = (want + (m - want) / 2).min(m - 1);
            transform(&mut self.v, n, m, &y, k);
            self.v.copy_within(m * n..(m + 1) * n, k * n);
            self.t.fill(0.0);
            for i in 0..k {
                let s = if converged(i) {
                    0.0
                } else {
                    self.beta_m * y[i * m + m - 1]
                };
                self.t[i * m + i] = theta[i];
                self.t[i * m + k] = s;
                self.t[k * m + i] = s;
            }
            self.refresh_mv(k);
            self.restarts += 1;
        }
    }
}
