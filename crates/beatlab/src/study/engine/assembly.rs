//! M and K of a model as a function of the swept parameters, assembled at
//! every grid point without allocating: the engine's sink of the assembly
//! walk ([`crate::model`]'s `walk`).
//!
//! ```text
//! M(p) = M_static + Σ_kept M-entries(p) + Σ_kept inertia value_e(p)·g_e g_eᵀ   (kg, kg·m²)
//! K(p) = K_static + Σ_kept K-entries(p) + Σ_kept spring  value_s(p)·h_s h_sᵀ   (N/m, N·m/rad)
//! ```
//!
//! The walk writes every contribution that no swept parameter enters into a
//! dense sink once (the static part, in the walk's order); the entries and
//! elements a swept parameter enters are kept as terms ([`Kept`]: the
//! element, and its map g at the base values when no swept parameter
//! enters g, which makes the term linear in value_e and lets
//! [`super::rows`] tabulate it). At each point the kept terms are
//! evaluated by the walk's own steps (`emit_entry`, `Model::emit_element`,
//! same checks, same rank-one update, upper triangle mirrored, so M and K
//! stay exactly symmetric) and added to a copy of the static part, in the
//! walk's order. Energy expressions ([`crate::lagrange`]) are linearised
//! once into the static part when no swept parameter moves them, else at
//! every point (their equilibrium re-checked or re-solved there).
//!
//! Summation order: each entry is the static part first, then the kept
//! terms. That equals the dense assembly ([`Model::assemble_with`]) bit for
//! bit whenever no static contribution follows a kept one on an entry of
//! three or more contributions (the paper model, the chain, the
//! quarter-car in the tests); otherwise it is the dense sum reassociated (a
//! few ulp; `rows_tests.rs` shows one). Hoisting the static part is the
//! point of the engine, and the maps' outputs are pinned in this order, so
//! it is kept.
//!
//! # Errors
//! The walk's checks (every value finite, inertia > 0, springs ≥ 0; their
//! messages only formatted when a check fails) and the equilibrium's.

use crate::error::Result;
use crate::expr::Expr;
use crate::lagrange::Energies;
use crate::model::{emit_entry, AssemblySink, Dense, Element, ElementKind, MatrixRole, Model};

/// An element a swept parameter enters, kept as a term of M or K.
#[derive(Debug, Clone)]
pub(crate) struct Kept<'m> {
    /// The element.
    pub(super) el: &'m Element,
    /// g at the base values (coefficients unchecked) when no swept
    /// parameter enters the map; `None` when one does.
    pub(super) map: Option<Vec<(usize, f64)>>,
}

/// The assembly of one model with some parameters free.
#[derive(Debug, Clone)]
pub struct Parametric<'m> {
    model: &'m Model,
    pub(super) n: usize,
    pub(super) swept: Vec<usize>,
    pub(super) base: Vec<f64>,
    pub(super) m_static: Vec<f64>,
    pub(super) k_static: Vec<f64>,
    pub(super) terms: Vec<Kept<'m>>,
    pub(super) entries: Vec<(MatrixRole, usize, usize, &'m Expr)>,
    mass_constant: bool,
    /// Whether the energies' linearisation is redone at every point
    /// ([`Model::energies_depend_on`]); otherwise it is in the static part.
    pub energies_vary: bool,
}

/// The engine's sink: the static part into a dense sink, the contributions
/// of the swept parameters kept (module doc).
struct EngineSink<'a, 'm> {
    dense: Dense<'a>,
    swept: &'a [usize],
    base: &'a [f64],
    energies_vary: bool,
    terms: Vec<Kept<'m>>,
    entries: Vec<(MatrixRole, usize, usize, &'m Expr)>,
}

impl<'m> AssemblySink<'m> for EngineSink<'_, 'm> {
    fn entry(&mut self, role: MatrixRole, i: usize, j: usize, v: f64) {
        self.dense.entry(role, i, j, v);
    }

    fn rank_one(&mut self, role: MatrixRole, value: f64, g: &[(usize, f64)]) {
        self.dense.rank_one(role, value, g);
    }

    /// No swept parameter moves q* or the energies' M and K: their
    /// linearisation at the base values is part of the static sum.
    fn energies(&mut self, energies: &'m Energies, params: &[f64]) -> Result<()> {
        if self.energies_vary {
            return Ok(());
        }
        AssemblySink::energies(&mut self.dense, energies, params)
    }

    fn keeps(&self, e: &Expr) -> bool {
        self.swept.iter().any(|&i| e.depends_on(i))
    }

    fn keep_entry(&mut self, role: MatrixRole, i: usize, j: usize, e: &'m Expr) {
        self.entries.push((role, i, j, e));
    }

    fn keep_element(&mut self, el: &'m Element) {
        let map = (!el.map.iter().any(|(_, c)| self.keeps(c))).then(|| {
            el.map
                .iter()
                .map(|(i, c)| (*i, c.eval(self.base)))
                .collect()
        });
        self.terms.push(Kept { el, map });
    }
}

impl<'m> Parametric<'m> {
    /// Prepares the assembly of `model` with the parameters `swept` free.
    ///
    /// # Errors
    /// The errors of [`Model::assemble_with`] for the static part.
    pub fn new(model: &'m Model, swept: &[usize]) -> Result<Self> {
        model.check_dense("a map")?;
        let n = model.dof();
        let base = model.parameter_values();
        let (mut m_static, mut k_static) = (vec![0.0; n * n], vec![0.0; n * n]);
        let energies_vary = model.energies_depend_on(swept);
        let mut sink = EngineSink {
            dense: Dense::new(n, &mut m_static, &mut k_static, true),
            swept,
            base: &base,
            energies_vary,
            terms: Vec::new(),
            entries: Vec::new(),
        };
        model.walk(&base, &mut sink)?;
        let EngineSink { terms, entries, .. } = sink;
        let kinetic_varies =
            energies_vary && model.energies().is_some_and(|e| e.kinetic().is_some());
        let mass_constant = !terms.iter().any(|t| t.el.kind == ElementKind::Inertia)
            && !entries.iter().any(|e| e.0 == MatrixRole::Mass)
            && !kinetic_varies;
        Ok(Self {
            model,
            n,
            swept: swept.to_vec(),
            base,
            m_static,
            k_static,
            terms,
            entries,
            mass_constant,
            energies_vary,
        })
    }

    /// Degrees of freedom.
    pub fn dof(&self) -> usize {
        self.n
    }

    /// The model.
    pub(crate) fn model(&self) -> &'m Model {
        self.model
    }

    /// Whether M is the same at every point (no swept parameter enters it).
    pub fn mass_constant(&self) -> bool {
        self.mass_constant
    }

    /// The kept terms of a model whose M is constant and whose K is
    /// `K_static + Σ value_e·h_e h_eᵀ` with every h_e fixed (no kept matrix
    /// entry, no varying energy, every map coefficient known and finite): per
    /// term, in the walk's order, the element and h_e. `None` otherwise. With
    /// [`Parametric::static_parts`], what a batched caller needs to repeat
    /// [`Parametric::assemble`]'s additions (`add_rank_one` of each term in
    /// this order) bit for bit.
    pub(crate) fn stiffness_terms(&self) -> Option<Vec<StiffnessTerm<'m, '_>>> {
        if !self.mass_constant || !self.entries.is_empty() || self.energies_vary {
            return None;
        }
        self.terms
            .iter()
            .map(|t| {
                let map = t.map.as_deref()?;
                map.iter()
                    .all(|(_, c)| c.is_finite())
                    .then_some((t.el, map))
            })
            .collect()
    }

    /// M_static and K_static (row-major n × n), and the base parameter values.
    pub(crate) fn static_parts(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.m_static, &self.k_static, &self.base)
    }

    /// A scratch buffer for [`Parametric::assemble`].
    pub fn scratch(&self) -> Scratch {
        Scratch {
            params: self.base.clone(),
            g: Vec::with_capacity(self.n),
        }
    }

    /// Writes M and K (row-major, n × n) at the swept parameter values `at`.
    ///
    /// # Errors
    /// Non-finite values, non-positive inertia, negative springs, naming the element.
    pub fn assemble(
        &self,
        at: &[f64],
        s: &mut Scratch,
        m: &mut [f64],
        k: &mut [f64],
    ) -> Result<()> {
        for (&i, &v) in self.swept.iter().zip(at) {
            s.params[i] = v;
        }
        m.copy_from_slice(&self.m_static);
        k.copy_from_slice(&self.k_static);
        let mut sink = Dense::new(self.n, m, k, true);
        for &(role, i, j, e) in &self.entries {
            emit_entry(role, i, j, e, &s.params, &mut sink)?;
        }
        for t in &self.terms {
            self.model
                .emit_element(t.el, &s.params, &mut s.g, &mut sink)?;
        }
        if let (Some(e), true) = (self.model.energies(), self.energies_vary) {
            sink.energies(e, &s.params)?;
        }
        Ok(())
    }
}

/// A spring kept as a term, and its fixed map h (coordinate, coefficient).
pub(crate) type StiffnessTerm<'m, 'a> = (&'m Element, &'a [(usize, f64)]);

/// Per-thread buffers of [`Parametric::assemble`].
#[derive(Debug, Clone)]
pub struct Scratch {
    params: Vec<f64>,
    g: Vec<(usize, f64)>,
}
