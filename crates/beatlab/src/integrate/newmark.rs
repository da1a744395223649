//! Newmark's method with average acceleration (β = ¼, γ = ½): the
//! trapezoidal rule, implicit, unconditionally stable and second order; for
//! undamped linear systems it conserves the energy ½vᵀMv + ½xᵀKx exactly
//! (up to rounding), at the price of a period elongation of O((ωh)²).
//!
//! ```text
//! K̂ = K + γ/(βh)·C + 1/(βh²)·M                       (factored once)
//! p̂ = f_{k+1} + M·(x_k/(βh²) + v_k/(βh) + (1/(2β) − 1)·a_k)
//!            + C·(γ/(βh)·x_k + (γ/β − 1)·v_k + h(γ/(2β) − 1)·a_k)
//! x_{k+1} = K̂⁻¹ p̂
//! v_{k+1} = γ/(βh)·(x_{k+1} − x_k) + (1 − γ/β)·v_k + h(1 − γ/(2β))·a_k
//! a_{k+1} = (x_{k+1} − x_k)/(βh²) − v_k/(βh) − (1/(2β) − 1)·a_k
//! ```

use super::verlet::store;
use super::{LinearDynamics, RunStats};
use crate::error::{NumericError, Result};
use crate::linalg::{dot, Cholesky, Matrix};
use crate::response::{TimeGrid, Trajectory};

const BETA: f64 = 0.25;
const GAMMA: f64 = 0.5;

pub(super) fn run(
    d: &LinearDynamics,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
) -> Result<(Trajectory, RunStats)> {
    let n = d.dof();
    let h = grid.dt_s;
    let (c0, c1, c2) = (
        1.0 / (BETA * h * h),
        1.0 / (BETA * h),
        1.0 / (2.0 * BETA) - 1.0,
    );
    let (d0, d1, d2) = (
        GAMMA / (BETA * h),
        GAMMA / BETA - 1.0,
        h * (GAMMA / (2.0 * BETA) - 1.0),
    );
    let mut keff = Matrix::zeros(n);
    for i in 0..n {
        for j in 0..n {
            let c = d.damping.as_ref().map_or(0.0, |c| c[(i, j)]);
            keff[(i, j)] = d.stiffness[(i, j)] + d0 * c + c0 * d.mass[(i, j)];
        }
    }
    let fac = Cholesky::new(&keff).ok_or(NumericError::Integration {
        method: "newmark",
        reason: "the effective stiffness is not positive definite".into(),
    })?;
    let mut tr = Trajectory::zeros(grid, n);
    let (mut x, mut v) = (x0.to_vec(), v0.to_vec());
    let (mut a, mut scratch) = (vec![0.0; n], vec![0.0; n]);
    d.acceleration(0.0, &x, &v, &mut a, &mut scratch);
    store(&mut tr, 0, &x, &v, &a);
    let (mut p, mut mterm, mut cterm, mut f) =
        (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let x_prev = &mut vec![0.0; n];
    for k in 1..grid.samples {
        crate::interrupt::check()?;
        d.force(grid.time(k), &mut f);
        for i in 0..n {
            mterm[i] = c0 * x[i] + c1 * v[i] + c2 * a[i];
            cterm[i] = d0 * x[i] + d1 * v[i] + d2 * a[i];
        }
        for i in 0..n {
            let mut pi = f[i] + dot(d.mass.row(i), &mterm);
            if let Some(c) = &d.damping {
                pi += dot(c.row(i), &cterm);
            }
            p[i] = pi;
        }
        fac.solve_in_place(&mut p);
        x_prev.copy_from_slice(&x);
        x.copy_from_slice(&p);
        for i in 0..n {
            let dx = x[i] - x_prev[i];
            let a_new = c0 * dx - c1 * v[i] - c2 * a[i];
            v[i] = d0 * dx + (1.0 - GAMMA / BETA) * v[i] + h * (1.0 - GAMMA / (2.0 * BETA)) * a[i];
            a[i] = a_new;
        }
        store(&mut tr, k, &x, &v, &a);
    }
    Ok((
        tr,
        RunStats {
            steps: grid.samples - 1,
            rejected_steps: 0,
            evaluations: 1,
            linear_solves: grid.samples - 1,
        },
    ))
}
