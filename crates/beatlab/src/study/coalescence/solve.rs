//! Locating one coalescence point from a seed: Levenberg–Marquardt on the
//! residual Φᵀ(K − λM)Φ = 0 in the scaled unknowns (x/Δx, y/Δy, λ/λ₀), with
//! the 3 × 3 normal equations solved by `linalg::small::solve3` (see the
//! module doc of [`super`] for the equations and the acceptance rule).

use super::{span, Coalescence, ACCEPT_RELATIVE_GAP};
use crate::error::Result;
use crate::linalg::small::solve3;
use crate::linalg::Matrix;
use crate::modal::{relative_gap, ModalAnalysis};
use crate::study::engine::{Engine, Workspace};

/// The residual Φᵀ(K − λM)Φ (upper triangle) at z = (x, y, λ), divided by `scale`.
struct Residual<'a, 'm> {
    map: &'a Engine<'m>,
    ws: Workspace,
    basis: Option<[Vec<f64>; 2]>,
}

impl Residual<'_, '_> {
    /// Projected (K, M) at (x, y): upper triangles [11, 12, 22].
    fn projected(&mut self, x: f64, y: f64) -> Result<([f64; 3], [f64; 3])> {
        let ws = &mut self.ws;
        self.map
            .sys
            .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
        let n = self.map.sys.dof();
        Ok(match &self.basis {
            None => ([ws.k[0], ws.k[1], ws.k[3]], [ws.m[0], ws.m[1], ws.m[3]]),
            Some([a, b]) => {
                let form = |s: &[f64], u: &[f64], v: &[f64]| -> f64 {
                    (0..n)
                        .map(|i| u[i] * (0..n).map(|j| s[i * n + j] * v[j]).sum::<f64>())
                        .sum()
                };
                (
                    [form(&ws.k, a, a), form(&ws.k, a, b), form(&ws.k, b, b)],
                    [form(&ws.m, a, a), form(&ws.m, a, b), form(&ws.m, b, b)],
                )
            }
        })
    }

    /// Renews Φ at (x, y) (n ≥ 3 only).
    fn renew_basis(&mut self, x: f64, y: f64) -> Result<()> {
        let n = self.map.sys.dof();
        if n == 2 {
            return Ok(());
        }
        let ws = &mut self.ws;
        self.map
            .sys
            .assemble(&[x, y], &mut ws.scratch, &mut ws.m, &mut ws.k)?;
        let rows =
            |a: &[f64]| Matrix::from_rows(&a.chunks(n).map(<[f64]>::to_vec).collect::<Vec<_>>());
        let modal = ModalAnalysis::from_matrices(&rows(&ws.m), &rows(&ws.k))?;
        self.basis = Some([
            modal.modes[0].shape_mass_normalized.clone(),
            modal.modes[1].shape_mass_normalized.clone(),
        ]);
        Ok(())
    }

    fn eval(&mut self, z: [f64; 3], scale: f64) -> Result<[f64; 3]> {
        let (kp, mp) = self.projected(z[0], z[1])?;
        Ok([0, 1, 2].map(|e| (kp[e] - z[2] * mp[e]) / scale))
    }
}

/// Levenberg–Marquardt from the seed (x0, y0); `None` when no coalescence is there.
pub(super) fn solve(map: &Engine<'_>, x0: f64, y0: f64) -> Result<Option<Coalescence>> {
    let mut ws = map.workspace();
    let ev = map.eigenvalues_at(x0, y0, &mut ws)?;
    let (xr, yr) = (&map.x, &map.y);
    let (xb, yb) = (xr.bounds(), yr.bounds());
    let lambda0 = 0.5 * (ev[0] + ev[1]);
    let scales = [span(xb), span(yb), lambda0.abs().max(f64::MIN_POSITIVE)];
    let mut res = Residual {
        map,
        ws,
        basis: None,
    };
    res.renew_basis(x0, y0)?;
    let (kp, _) = res.projected(x0, y0)?;
    let scale = kp
        .iter()
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt()
        .max(f64::MIN_POSITIVE);
    let mut z = [x0, y0, lambda0];
    let mut r = res.eval(z, scale)?;
    let mut nu = 1e-3;
    for _ in 0..200 {
        let norm = norm3(&r);
        if norm <= 1e-15 {
            break;
        }
        // Jacobian in the scaled unknowns u = z / scales.
        let mut jac = [[0.0; 3]; 3];
        for (c, col) in derivative_columns(&mut res, z, scale, &scales)?
            .into_iter()
            .enumerate()
        {
            for e in 0..3 {
                jac[e][c] = col[e];
            }
        }
        let mut a = [[0.0; 3]; 3];
        let mut g = [0.0; 3];
        for p in 0..3 {
            for q in 0..3 {
                a[p][q] = (0..3).map(|e| jac[e][p] * jac[e][q]).sum();
            }
            g[p] = (0..3).map(|e| jac[e][p] * r[e]).sum();
        }
        let mut accepted = false;
        while nu < 1e12 {
            let mut damped = a;
            for p in 0..3 {
                damped[p][p] += nu * a[p][p].max(1e-30);
            }
            let Some(step) = solve3(damped, g.map(|v| -v)) else {
                nu *= 10.0;
                continue;
            };
            let trial = [0, 1, 2].map(|p| z[p] + step[p] * scales[p]);
            if let Ok(rt) = res.eval(trial, scale) {
                if norm3(&rt) < norm {
                    let tiny = norm3(&step) <= 1e-15;
                    z = trial;
                    r = rt;
                    nu = (nu * 0.1).max(1e-15);
                    accepted = !tiny;
                    break;
                }
            }
            nu *= 10.0;
        }
        if !accepted {
            break;
        }
        if res.basis.is_some() {
            if res.renew_basis(z[0], z[1]).is_err() {
                break;
            }
            r = res.eval(z, scale)?;
        }
    }
    let [x, y, _] = z;
    let inside =
        |v: f64, (lo, hi): (f64, f64)| v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo);
    if !inside(x, xb) || !inside(y, yb) {
        return Ok(None);
    }
    let mut ws = map.workspace();
    let Ok(ev) = map.eigenvalues_at(x, y, &mut ws) else {
        return Ok(None);
    };
    let gap = relative_gap(ev[0], ev[1]);
    Ok((gap <= ACCEPT_RELATIVE_GAP).then(|| Coalescence {
        x,
        y,
        omega_rad_s: (0.5 * (ev[0] + ev[1])).sqrt(),
        gap_relative: gap.max(0.0),
    }))
}

/// ∂r/∂u for u = (x/Δx, y/Δy, λ/λ₀): central differences in x and y
/// (one-sided where the model is undefined on one side), exact in λ.
fn derivative_columns(
    res: &mut Residual<'_, '_>,
    z: [f64; 3],
    scale: f64,
    scales: &[f64; 3],
) -> Result<[[f64; 3]; 3]> {
    let mut cols = [[0.0; 3]; 3];
    for c in 0..2 {
        let h = 1e-6 * scales[c];
        let mut at = |d: f64| {
            let mut t = z;
            t[c] += d;
            res.eval(t, scale)
        };
        let r0 = at(0.0)?;
        let (plus, minus) = (at(h), at(-h));
        let d = match (plus, minus) {
            (Ok(p), Ok(m)) => [0, 1, 2].map(|e| (p[e] - m[e]) / (2.0 * h)),
            (Ok(p), Err(_)) => [0, 1, 2].map(|e| (p[e] - r0[e]) / h),
            (Err(_), Ok(m)) => [0, 1, 2].map(|e| (r0[e] - m[e]) / h),
            (Err(e), Err(_)) => return Err(e),
        };
        cols[c] = d.map(|v| v * scales[c]);
    }
    let (_, mp) = res.projected(z[0], z[1])?;
    cols[2] = mp.map(|v| -v * scales[2] / scale);
    Ok(cols)
}

fn norm3(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}
