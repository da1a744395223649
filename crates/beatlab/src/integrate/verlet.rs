//! Velocity Verlet (Störmer–Verlet), symplectic and second order.
//!
//! ```text
//! v_{k+½} = v_k + (h/2)·a_k
//! x_{k+1} = x_k + h·v_{k+½}
//! (M + (h/2)C)·v_{k+1} = M·v_{k+½} + (h/2)·(f_{k+1} − K x_{k+1})
//! a_{k+1} = M⁻¹(f_{k+1} − C v_{k+1} − K x_{k+1})
//! ```
//!
//! With C = 0 this is the textbook scheme; with damping the velocity update
//! is solved implicitly (a linear solve with the factor of M + (h/2)C), which
//! keeps second order. Stable for h·ω_max < 2; the energy error of an
//! undamped system stays bounded, O(h²), with no drift.

use super::{LinearDynamics, RunStats};
use crate::linalg::{Cholesky, Matrix};
use crate::response::{TimeGrid, Trajectory};

pub(super) fn run(
    d: &LinearDynamics,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
) -> crate::Result<(Trajectory, RunStats)> {
    let n = d.dof();
    let h = grid.dt_s;
    let mut tr = Trajectory::zeros(grid, n);
    let (mut x, mut v) = (x0.to_vec(), v0.to_vec());
    let mut a = vec![0.0; n];
    let mut scratch = vec![0.0; n];
    d.acceleration(0.0, &x, &v, &mut a, &mut scratch);
    // Factor of M + (h/2)C for the implicit velocity update (damped case).
    let implicit = d.damping.as_ref().map(|c| {
        let mut lhs = Matrix::zeros(n);
        for i in 0..n {
            for j in 0..n {
                lhs[(i, j)] = d.mass[(i, j)] + 0.5 * h * c[(i, j)];
            }
        }
        Cholesky::new(&lhs).expect("M + (h/2)C is positive definite for symmetric PSD C")
    });
    let mut f = vec![0.0; n];
    let mut evaluations = 1;
    store(&mut tr, 0, &x, &v, &a);
    for k in 1..grid.samples {
        crate::interrupt::check()?;
        let t = grid.time(k);
        for i in 0..n {
            v[i] += 0.5 * h * a[i];
            x[i] += h * v[i];
        }
        if let (Some(fac), Some(_)) = (&implicit, &d.damping) {
            d.force(t, &mut f);
            let kx = d.stiffness.mul_vec(&x);
            let mv = d.mass.mul_vec(&v);
            for i in 0..n {
                v[i] = mv[i] + 0.5 * h * (f[i] - kx[i]);
            }
            fac.solve_in_place(&mut v);
            d.acceleration(t, &x, &v, &mut a, &mut scratch);
        } else {
            d.acceleration(t, &x, &v, &mut a, &mut scratch);
            for i in 0..n {
                v[i] += 0.5 * h * a[i];
            }
        }
        evaluations += 1;
        store(&mut tr, k, &x, &v, &a);
    }
    Ok((
        tr,
        RunStats {
            steps: grid.samples - 1,
            rejected_steps: 0,
            evaluations,
            linear_solves: 0,
        },
    ))
}

/// Writes one sample into the trajectory.
pub(super) fn store(tr: &mut Trajectory, k: usize, x: &[f64], v: &[f64], a: &[f64]) {
    tr.set(k, x, v, a);
}
