//! M and K of a model as a function of the swept parameters, assembled at
//! every grid point without allocating.
//!
//! The assembly is the model's own (see [`crate::model`]):
//!
//! ```text
//! M = M_direct + Σ_inertia value_e · g_e g_eᵀ   (kg, kg·m²)
//! K = K_direct + Σ_spring  value_s · h_s h_sᵀ   (N/m, N·m/rad)
//! ```
//!
//! Loop-invariant work is hoisted: the elements and direct-matrix entries
//! whose expressions do not depend on a swept parameter are summed once into
//! a static part; at each point only the dependent ones are evaluated and
//! added (same rank-one update, upper triangle mirrored, so M and K stay
//! exactly symmetric). Energy expressions ([`crate::lagrange`]) are
//! linearised once into the static part when no swept parameter moves them,
//! else at every point (their equilibrium re-checked or re-solved there).
//! The checks of [`Model::assemble_with`] are kept: every
//! value finite, inertia > 0, springs ≥ 0; their messages are only formatted
//! when a check fails.

use crate::error::Result;
use crate::expr::Expr;
use crate::linalg::small::add_rank_one;
use crate::model::{element_value, entry_field, finite_or, Element, ElementKind, Model};

/// The assembly of one model with some parameters free.
#[derive(Debug, Clone)]
pub(crate) struct Parametric<'m> {
    model: &'m Model,
    pub(super) n: usize,
    pub(super) swept: Vec<usize>,
    pub(super) base: Vec<f64>,
    pub(super) m_static: Vec<f64>,
    pub(super) k_static: Vec<f64>,
    pub(super) elements: Vec<&'m Element>,
    pub(super) entries: Vec<(ElementKind, usize, usize, &'m Expr)>,
    mass_constant: bool,
    /// Whether the energies' linearisation is redone at every point
    /// ([`Model::energies_depend_on`]); otherwise it is in the static part.
    pub(super) energies_vary: bool,
}

impl<'m> Parametric<'m> {
    /// Prepares the assembly of `model` with the parameters `swept` free.
    ///
    /// # Errors
    /// The errors of [`Model::assemble_with`] for the static part.
    pub(crate) fn new(model: &'m Model, swept: &[usize]) -> Result<Self> {
        model.check_dense("a map")?;
        let n = model.dof();
        let base = model.parameter_values();
        let depends = |e: &Expr| swept.iter().any(|&i| e.depends_on(i));
        let mut m_static = crate::linalg::Matrix::zeros(n);
        let mut k_static = crate::linalg::Matrix::zeros(n);
        model.add_file_matrix(crate::model::MatrixRole::Mass, &mut m_static);
        model.add_file_matrix(crate::model::MatrixRole::Stiffness, &mut k_static);
        let mut m_static = m_static.as_slice().to_vec();
        let mut k_static = k_static.as_slice().to_vec();
        let mut entries = Vec::new();
        for (kind, rows) in model.direct_matrices() {
            let Some(rows) = rows else { continue };
            for (i, row) in rows.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    if depends(e) {
                        entries.push((kind, i, j, e));
                    } else {
                        let target = match kind {
                            ElementKind::Inertia => &mut m_static,
                            ElementKind::Spring => &mut k_static,
                        };
                        target[i * n + j] += finite_or(e.eval(&base), || entry_field(kind, i, j))?;
                    }
                }
            }
        }
        let mut elements = Vec::new();
        let mut g = Vec::with_capacity(n);
        for el in model.elements() {
            if depends(&el.value) || el.map.iter().any(|(_, c)| depends(c)) {
                elements.push(el);
                continue;
            }
            let value = element_value(el, &base)?;
            element_map(el, model, &base, &mut g)?;
            let target = match el.kind {
                ElementKind::Inertia => &mut m_static,
                ElementKind::Spring => &mut k_static,
            };
            add_rank_one(target, n, value, &g);
        }
        let energies_vary = model.energies_depend_on(swept);
        if let (Some(e), false) = (model.energies(), energies_vary) {
            // No swept parameter moves q* or the energies' M and K: their
            // linearisation at the base values is part of the static sum.
            let q = e.equilibrium(&base, &k_static)?;
            e.add_linearised(&base, &q, &mut m_static, &mut k_static);
        }
        let kinetic_varies =
            energies_vary && model.energies().is_some_and(|e| e.kinetic().is_some());
        let mass_constant = !elements.iter().any(|e| e.kind == ElementKind::Inertia)
            && !entries.iter().any(|e| e.0 == ElementKind::Inertia)
            && !kinetic_varies;
        Ok(Self {
            model,
            n,
            swept: swept.to_vec(),
            base,
            m_static,
            k_static,
            elements,
            entries,
            mass_constant,
            energies_vary,
        })
    }

    /// Degrees of freedom.
    pub(crate) fn dof(&self) -> usize {
        self.n
    }

    /// The model.
    pub(crate) fn model(&self) -> &'m Model {
        self.model
    }

    /// Whether M is the same at every point (no swept parameter enters it).
    pub(crate) fn mass_constant(&self) -> bool {
        self.mass_constant
    }

    /// A scratch buffer for [`Parametric::assemble`].
    pub(crate) fn scratch(&self) -> Scratch {
        Scratch {
            params: self.base.clone(),
            g: Vec::with_capacity(self.n),
        }
    }

    /// Writes M and K (row-major, n × n) at the swept parameter values `at`.
    ///
    /// # Errors
    /// Non-finite values, non-positive inertia, negative springs, naming the element.
    pub(crate) fn assemble(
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
        let n = self.n;
        for &(kind, i, j, e) in &self.entries {
            let v = finite_or(e.eval(&s.params), || entry_field(kind, i, j))?;
            match kind {
                ElementKind::Inertia => m[i * n + j] += v,
                ElementKind::Spring => k[i * n + j] += v,
            }
        }
        for el in &self.elements {
            let value = element_value(el, &s.params)?;
            element_map(el, self.model, &s.params, &mut s.g)?;
            let target = match el.kind {
                ElementKind::Inertia => &mut *m,
                ElementKind::Spring => &mut *k,
            };
            add_rank_one(target, n, value, &s.g);
        }
        if let (Some(e), true) = (self.model.energies(), self.energies_vary) {
            let q = e.equilibrium(&s.params, k)?;
            e.add_linearised(&s.params, &q, m, k);
        }
        Ok(())
    }
}

/// Per-thread buffers of [`Parametric::assemble`].
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    params: Vec<f64>,
    g: Vec<(usize, f64)>,
}

/// g of `el` at `params` into `g` (each coefficient checked finite).
fn element_map(
    el: &Element,
    model: &Model,
    params: &[f64],
    g: &mut Vec<(usize, f64)>,
) -> Result<()> {
    g.clear();
    for (idx, coef) in &el.map {
        g.push((*idx, model.coefficient(el, *idx, coef.eval(params))?));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's T and c3 as energies, c1 and c2 as springs: sweeping c1,
    /// c2 leaves the energies' part static.
    const MIXED: &str = r#"
coordinates = ["x1", "x2"]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*(x1' + x2'/2)^2 + 1/2*(m3*R^2/2)*((x1' + x2'/2)/R)^2"
potential = "1/2*c3*(x1 + x2/2)^2"
[parameters]
m1 = 2
m2 = 3
m3 = 8
R = 0.4
c1 = 2000
c2 = 4000
c3 = 3000
[[spring]]
value = "c1"
stretch = { x1 = 1 }
[[spring]]
value = "c2"
stretch = { x2 = 1 }
"#;

    #[test]
    fn matches_the_model_assembly() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
        for (name, swept) in [
            ("paper", ["c1", "c2"]),
            ("paper", ["m3", "R"]),
            ("chain", ["k", "m"]),
            // Energies that vary with the swept parameters (re-linearised per point)…
            ("double-pendulum.toml", ["m2", "L2"]),
            ("pendulum-pushed.toml", ["F", "L"]),
            // …and energies that do not (their linearisation is static).
            ("mixed", ["c1", "c2"]),
        ] {
            let model = match name {
                "mixed" => Model::from_toml(MIXED).unwrap(),
                n if n.ends_with(".toml") => Model::load(&format!("{dir}{n}")).unwrap(),
                n => Model::load(n).unwrap(),
            };
            let idx: Vec<usize> = swept
                .iter()
                .map(|s| model.parameter_index(s).unwrap())
                .collect();
            let p = Parametric::new(&model, &idx).unwrap();
            assert_eq!(p.energies_vary, name.ends_with(".toml"), "{name}");
            let n = p.dof();
            let (mut m, mut k) = (vec![0.0; n * n], vec![0.0; n * n]);
            let mut s = p.scratch();
            for at in [[1.5, 2.5], [700.0, 0.3], [3.0, 9000.0]] {
                p.assemble(&at, &mut s, &mut m, &mut k).unwrap();
                let mut params = model.parameter_values();
                params[idx[0]] = at[0];
                params[idx[1]] = at[1];
                let (m0, k0) = model.assemble_with(&params).unwrap();
                for (a, b) in m
                    .iter()
                    .chain(&k)
                    .zip(m0.as_slice().iter().chain(k0.as_slice()))
                {
                    assert!(
                        (a - b).abs() <= 1e-14 * b.abs().max(1.0),
                        "{name}: {a} vs {b}"
                    );
                }
            }
        }
    }

    #[test]
    fn checks_values_at_each_point() {
        let model = Model::load("paper").unwrap();
        let p = Parametric::new(&model, &[model.parameter_index("m1").unwrap()]).unwrap();
        assert!(!p.mass_constant());
        let (mut m, mut k) = (vec![0.0; 4], vec![0.0; 4]);
        let e = p
            .assemble(&[-1.0], &mut p.scratch(), &mut m, &mut k)
            .unwrap_err();
        assert!(
            matches!(e, crate::Error::Model(crate::error::ModelError::NonPositiveInertia { value, .. }) if value == -1.0),
            "{e}"
        );
    }
}
