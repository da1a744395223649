//! Sparse assembly of M and K for the large-model path of `modes`.
//!
//! ```text
//! M = Σ_e value_e·g_e g_eᵀ + M_file + M_rows,   K likewise      (kg, N/m, …)
//! ```
//!
//! as coordinate triplets summed into a [`SparseSym`] (both triangles, no
//! n × n array; a sparse file matrix that is all of M or K is taken as it
//! is read, sorted, by [`SparseSym::from_sorted_rows_par`]: no triplet copy,
//! no sort, its checks in parallel): element maps are short, so an element
//! adds |g|² entries; a file matrix adds its stored entries (a dense file its
//! non-zeros);
//! expression matrices (`mass_matrix = [[…]]`, at most [`super::MAX_DENSE_DOF`]
//! coordinates by construction) their non-zeros. The values are checked as
//! the dense assembly checks them (finite, inertia > 0, springs ≥ 0).
//! Energy expressions are linearised densely and are refused here.
//!
//! # Errors
//! [`ModelError::OutOfRange`] for a model with energy expressions; the
//! element checks of [`Model::assemble_with`]; those of
//! [`SparseSym::from_triplets`].

use super::matrix_file::MatrixData;
use super::{kind_section, map_key, matrix_key, ElementKind, MatrixRole, Model};
use crate::error::{ModelError, Result};
use crate::sparse::SparseSym;

impl Model {
    /// M and K as sparse symmetric matrices at the current parameter values.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn assemble_sparse(&self) -> Result<(SparseSym, SparseSym)> {
        if self.energies.is_some() {
            return Err(ModelError::OutOfRange {
                field: "kinetic/potential".into(),
                value: "energy expressions".into(),
                allowed: "the sparse path takes elements and matrices (files or rows); \
                          a model written as energies is linearised densely (drop --sparse)"
                    .into(),
            }
            .into());
        }
        let params = self.parameter_values();
        let n = self.dof();
        let mut m = Vec::new();
        let mut k = Vec::new();
        let direct = self.direct_matrices();
        // A sparse file matrix that is all of M (or K) is taken as it is.
        let alone = |role, kind| match self.file_matrices.get(role).map(|f| &f.data) {
            Some(data @ MatrixData::Sparse { .. })
                if direct.iter().all(|(d, rows)| *d != kind || rows.is_none())
                    && self.elements.iter().all(|el| el.kind != kind) =>
            {
                Some(data)
            }
            _ => None,
        };
        let alone = [
            alone(MatrixRole::Mass, ElementKind::Inertia),
            alone(MatrixRole::Stiffness, ElementKind::Spring),
        ];
        for (role, target) in [(MatrixRole::Mass, &mut m), (MatrixRole::Stiffness, &mut k)] {
            match self.file_matrices.get(role) {
                Some(f) if alone[usize::from(role == MatrixRole::Stiffness)].is_none() => {
                    push_data(&f.data, target)
                }
                _ => {}
            }
        }
        for (kind, rows) in self.direct_matrices() {
            let Some(rows) = rows else { continue };
            let target = if kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            for (i, row) in rows.iter().enumerate() {
                for (j, e) in row.iter().enumerate() {
                    let field = format!("{}[{}][{}]", matrix_key(kind), i + 1, j + 1);
                    let v = super::assembly::finite(&field, e.eval(&params))?;
                    if v != 0.0 {
                        target.push((i, j, v));
                    }
                }
            }
        }
        let mut g = Vec::new();
        for el in &self.elements {
            let section = format!("{} {}", kind_section(el.kind), el.label);
            let value = super::assembly::element_value(el, &section, &params)?;
            g.clear();
            for (idx, coef) in &el.map {
                let field = format!("{section}: {}.{}", map_key(el.kind), self.coordinates[*idx]);
                g.push((*idx, super::assembly::finite(&field, coef.eval(&params))?));
            }
            let target = if el.kind == ElementKind::Inertia {
                &mut m
            } else {
                &mut k
            };
            for &(p, a) in &g {
                for &(q, b) in &g {
                    target.push((p, q, value * a * b));
                }
            }
        }
        let build = |data: Option<&MatrixData>, triplets: &[(usize, usize, f64)]| match data {
            Some(MatrixData::Sparse {
                rows, cols, values, ..
            }) => SparseSym::from_sorted_rows_par(n, rows, cols, values),
            _ => SparseSym::from_triplets(n, triplets),
        };
        Ok((build(alone[0], &m)?, build(alone[1], &k)?))
    }
}

/// The entries of a file matrix as triplets (a dense one's non-zeros).
fn push_data(data: &MatrixData, out: &mut Vec<(usize, usize, f64)>) {
    match data {
        MatrixData::Sparse {
            rows, cols, values, ..
        } => {
            out.reserve(values.len());
            out.extend(
                rows.iter()
                    .zip(cols)
                    .zip(values)
                    .map(|((&i, &j), &v)| (i, j, v)),
            );
        }
        MatrixData::Dense { n, values } => {
            for (p, &v) in values.iter().enumerate() {
                if v != 0.0 {
                    out.push((p / n, p % n, v));
                }
            }
        }
    }
}
