//! The Monte Carlo's fast path: a chunk of samples at a time for two-degree
//! of freedom models whose M is constant and whose K is linear in the
//! element values, K(p) = K_static + Σ_e v_e(p)·h_e h_eᵀ (every spring's
//! map fixed, no direct matrix entry or energy term toleranced: the paper's
//! system with any of its springs toleranced).
//!
//! Why it exists: the per-sample path ([`PointEngine::evaluate`]) assembles
//! M and K by walking the model (expression trees, the element checks, a
//! copy of the static part) and spends most of a sample's time there. Here
//! the walk's result is reused: per chunk the parameters are drawn into
//! arrays (one per toleranced parameter, [`super::monte_carlo::sample_point`]'s
//! numbers), the values v_e are the parameter itself when the spring's
//! value is a bare parameter name (else its expression, evaluated), and the
//! four entries of K are `K_static` plus the same products
//! `(v_e·h_i)·h_j` added in the same order as
//! [`crate::linalg::small::add_rank_one`] adds them. The eigenvalues are
//! then those of `pencil::closed_form` (the [`CharacteristicPolynomial`],
//! the zero-eigenvalue rule) with M's checks done once, and the quantities
//! [`super::points::quantities_of`] — the per-sample path's operations, in
//! a loop without branches that vectorises. So every quantity equals the
//! per-sample path's bit for bit (the tests compare every sample).
//!
//! A chunk in which any sample fails a check (a negative or non-finite
//! spring value, a negative eigenvalue) is reported as failed; the caller
//! recomputes it by the per-sample path, which names the first failing
//! sample exactly.

use super::points::{quantities_of, PointEngine};
use super::random::{state, state_step, truncated_normal, uniform_of};
use super::spec::{Distribution, ResolvedTolerance};
use crate::modal::CharacteristicPolynomial;
use crate::model::{element_value, Element};
use crate::rules::zero_eigenvalue_tolerance;

/// Where a spring's value comes from.
#[derive(Debug, Clone)]
enum Value<'m> {
    /// The toleranced parameter of this position (a bare name).
    Parameter(usize),
    /// An expression of the parameters: evaluated per sample.
    Expression(&'m Element),
}

/// One addition `k[target] += (v_term·h_i)·h_j` of the assembly.
#[derive(Debug, Clone, Copy)]
struct Addition {
    target: usize,
    term: usize,
    hi: f64,
    hj: f64,
}

/// The prepared chunk kernel (n = 2, M constant, K linear in the values).
#[derive(Debug, Clone)]
pub struct Batch<'m> {
    mass: [f64; 4],
    mass_min: f64,
    k_static: [f64; 4],
    values: Vec<Value<'m>>,
    /// Index in the model's parameters of each toleranced parameter.
    indices: Vec<usize>,
    base: Vec<f64>,
    additions: Vec<Addition>,
}

/// Per-thread buffers of [`Batch::run`].
#[derive(Debug, Clone)]
pub struct BatchBuffers {
    params: Vec<Vec<f64>>,
    values: Vec<Vec<f64>>,
    k: [Vec<f64>; 4],
    scratch: Vec<f64>,
}

impl<'m> Batch<'m> {
    /// The kernel for `engine`'s model, `None` when it does not apply (then
    /// the per-sample path runs).
    pub fn new(engine: &PointEngine<'m>, tolerances: &[ResolvedTolerance]) -> Option<Self> {
        let sys = engine.parametric();
        let mass_min = engine.mass_min_2x2()?;
        let terms = sys.stiffness_terms()?;
        let (m_static, k_static, base) = sys.static_parts();
        let indices: Vec<usize> = tolerances.iter().map(|t| t.index).collect();
        let mut values = Vec::with_capacity(terms.len());
        let mut additions = Vec::new();
        for (term, (el, h)) in terms.iter().enumerate() {
            let bare = el.value.bare_parameter();
            values.push(
                match bare.and_then(|p| indices.iter().position(|&i| i == p)) {
                    Some(j) => Value::Parameter(j),
                    None => Value::Expression(el),
                },
            );
            // The loops of `add_rank_one`, upper triangle mirrored.
            for &(i, hi) in h.iter() {
                for &(j, hj) in h.iter() {
                    if i <= j {
                        additions.push(Addition {
                            target: i * 2 + j,
                            term,
                            hi,
                            hj,
                        });
                        if i != j {
                            additions.push(Addition {
                                target: j * 2 + i,
                                term,
                                hi,
                                hj,
                            });
                        }
                    }
                }
            }
        }
        Some(Self {
            mass: m_static.try_into().ok()?,
            mass_min,
            k_static: k_static.try_into().ok()?,
            values,
            indices,
            base: base.to_vec(),
            additions,
        })
    }

    /// Buffers for chunks of up to `len` samples.
    pub fn buffers(&self, len: usize) -> BatchBuffers {
        BatchBuffers {
            params: vec![vec![0.0; len]; self.indices.len()],
            values: vec![vec![0.0; len]; self.values.len()],
            k: std::array::from_fn(|_| vec![0.0; len]),
            scratch: self.base.clone(),
        }
    }

    /// The quantities (f₁, f₂ in Hz, T_b in s) of samples `first ..
    /// first + out[0].len()` into the three columns `out`; `false` when a
    /// sample failed a check (then `out` is incomplete: recompute the chunk
    /// by the per-sample path, which reports the error).
    pub fn run(
        &self,
        tolerances: &[ResolvedTolerance],
        distribution: Distribution,
        seed: u64,
        first: u64,
        b: &mut BatchBuffers,
        out: &mut [&mut [f64]],
    ) -> bool {
        crate::simd::run!(self.run_chunk(tolerances, distribution, seed, first, b, out))
    }

    /// [`Batch::run`]'s body, compiled for each SIMD level by `simd::run!`.
    #[inline(always)]
    fn run_chunk(
        &self,
        tolerances: &[ResolvedTolerance],
        distribution: Distribution,
        seed: u64,
        first: u64,
        b: &mut BatchBuffers,
        out: &mut [&mut [f64]],
    ) -> bool {
        let len = out[0].len();
        let d = tolerances.len() as u64;
        // The parameters, as `sample_point` draws them.
        for (j, (t, p)) in tolerances.iter().zip(&mut b.params).enumerate() {
            let p = &mut p[..len];
            // Positions i·d + j, i = first, first + 1, …: states d·γ apart.
            let x0 = state(seed, first.wrapping_mul(d).wrapping_add(j as u64));
            let step = state_step(d);
            match distribution {
                Distribution::Uniform => {
                    let mut x = x0;
                    for p in p.iter_mut() {
                        *p = t.nominal_si + t.scale_si * (2.0 * uniform_of(x) - 1.0);
                        x = x.wrapping_add(step);
                    }
                }
                Distribution::Normal => {
                    let mut x = x0;
                    for p in p.iter_mut() {
                        *p = t.nominal_si + t.scale_si * truncated_normal(uniform_of(x));
                        x = x.wrapping_add(step);
                    }
                }
            }
        }
        // The springs' values, checked as `element_value` checks them.
        let mut ok = true;
        for (v, values) in self.values.iter().zip(&mut b.values) {
            let values = &mut values[..len];
            match *v {
                Value::Parameter(j) => {
                    // Read from the parameter's own array below (no copy).
                    ok &= b.params[j][..len]
                        .iter()
                        .fold(true, |ok, x| ok & x.is_finite() & (*x >= 0.0));
                }
                Value::Expression(el) => {
                    for (r, v) in values.iter_mut().enumerate() {
                        for (j, &i) in self.indices.iter().enumerate() {
                            b.scratch[i] = b.params[j][r];
                        }
                        match element_value(el, &b.scratch) {
                            Ok(x) => *v = x,
                            Err(_) => return false,
                        }
                    }
                }
            }
        }
        if !ok {
            return false;
        }
        // K: the static part, then each term's products in the walk's order.
        for (k, &s) in b.k.iter_mut().zip(&self.k_static) {
            k[..len].fill(s);
        }
        for a in &self.additions {
            let v = match self.values[a.term] {
                Value::Parameter(j) => &b.params[j][..len],
                Value::Expression(_) => &b.values[a.term][..len],
            };
            let k = &mut b.k[a.target][..len];
            for (k, v) in k.iter_mut().zip(v) {
                *k += *v * a.hi * a.hj;
            }
        }
        let [k0, k1, k2, k3] = &b.k;
        let k = [&k0[..len], &k1[..len], &k2[..len], &k3[..len]];
        let [f1, f2, tb] = out else {
            unreachable!("n = 2 has three quantities")
        };
        !lanes(&self.mass, self.mass_min, k, [f1, f2, tb])
    }
}

/// [`closed_form`] and [`quantities_of`] over a chunk, without branches so
/// that the loop vectorises (compiled for AVX2/AVX-512 too and picked at run
/// time): the same operations, so the same bits. The eigenvalues' rule of
/// `pencil::clean_eigenvalues` is restated branch-free — below −τ₀ or NaN
/// fails the chunk, |λ| ≤ τ₀ is a rigid-body 0 — with τ₀ from the same
/// [`zero_eigenvalue_tolerance`]. True if a sample failed.
#[inline(always)]
fn lanes(mass: &[f64; 4], mass_min: f64, k: [&[f64]; 4], out: [&mut [f64]; 3]) -> bool {
    let len = out[0].len();
    let [f1, f2, tb] = out;
    let (f1, f2, tb) = (&mut f1[..len], &mut f2[..len], &mut tb[..len]);
    let (k0, k1, k2, k3) = (&k[0][..len], &k[1][..len], &k[2][..len], &k[3][..len]);
    let m = [[mass[0], mass[1]], [mass[2], mass[3]]];
    let mut bad = false;
    for r in 0..len {
        let kr = [k0[r], k1[r], k2[r], k3[r]];
        let mut ev = CharacteristicPolynomial::new(m, [[kr[0], kr[1]], [kr[2], kr[3]]]).roots;
        let norm = kr.iter().map(|v| v * v).sum::<f64>().sqrt();
        let tol = zero_eigenvalue_tolerance(2, norm, mass_min);
        for v in &mut ev {
            bad |= (*v < -tol) | v.is_nan();
            *v = if v.abs() <= tol { 0.0 } else { *v };
        }
        let mut q = [0.0; 3];
        quantities_of(&ev, &mut q);
        (f1[r], f2[r], tb[r]) = (q[0], q[1], q[2]);
    }
    bad
}
