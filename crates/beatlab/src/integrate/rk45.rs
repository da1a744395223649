//! Dormand–Prince 5(4), the pair behind scipy's `RK45`, on the first-order
//! form y = (x, v), y' = (v, M⁻¹(f − Cv − Kx)).
//!
//! One step of size h uses 7 stages kᵢ (the last is the first of the next
//! step, FSAL); the 5th-order solution advances, the embedded 4th-order one
//! estimates the error e = h·Σ Eᵢkᵢ. With
//!
//! ```text
//! ‖e‖ = rms( eᵢ / (atol + rtol·max(|y_old,i|, |y_new,i|)) )
//! ```
//!
//! a step is accepted when ‖e‖ ≤ 1 and the next h is
//! h·min(10, max(0.2, 0.9·‖e‖^(−1/5))) (never growing right after a
//! rejection); the first h follows Hairer, Nørsett & Wanner II.4. Samples
//! between step points come from Shampine's 4th-order continuous extension
//! y(t + θh) = y + h·Σᵢ kᵢ·(Pᵢ₁θ + Pᵢ₂θ² + Pᵢ₃θ³ + Pᵢ₄θ⁴), the same dense
//! output scipy uses. [`StepControl::Fixed`] takes equal steps instead (for
//! convergence studies: the global error is then O(h⁵)).

use super::budget::{too_many, Progress, DEFAULT_MAX_STEPS};
use super::tableau::{A, B, C, E, P};
use super::verlet::store;
use super::{LinearDynamics, RunStats, SecondOrder};
use crate::error::{ModelError, NumericError, Result};
use crate::response::{TimeGrid, Trajectory};

/// How RK45 chooses its steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepControl {
    /// Adaptive steps meeting `rtol` (relative) and `atol` (absolute, in the
    /// units of x and v).
    Adaptive {
        /// Relative tolerance, in (0, 1).
        rtol: f64,
        /// Absolute tolerance, ≥ 0.
        atol: f64,
    },
    /// `substeps` equal steps per sample interval Δt.
    Fixed {
        /// Steps per output interval, ≥ 1.
        substeps: usize,
    },
}

impl StepControl {
    /// Adaptive steps, validated (see [`StepControl::validate`]).
    ///
    /// # Errors
    /// As [`StepControl::validate`].
    pub fn adaptive(rtol: f64, atol: f64) -> Result<Self> {
        let control = Self::Adaptive { rtol, atol };
        control.validate()?;
        Ok(control)
    }

    /// Checks the tolerances: 0 < rtol < 1 and a finite atol ≥ 0 (adaptive),
    /// substeps ≥ 1 (fixed).
    ///
    /// # Errors
    /// [`ModelError::OutOfRange`] naming the field (`rtol`, `atol` or `substeps`).
    pub fn validate(&self) -> Result<()> {
        match *self {
            Self::Adaptive { rtol, atol } => {
                if !(rtol > 0.0 && rtol < 1.0) {
                    return Err(ModelError::OutOfRange {
                        field: "rtol".into(),
                        value: crate::error::fmt_value(rtol),
                        allowed: "0 < rtol < 1".into(),
                    }
                    .into());
                }
                if !(atol >= 0.0 && atol.is_finite()) {
                    return Err(ModelError::OutOfRange {
                        field: "atol".into(),
                        value: crate::error::fmt_value(atol),
                        allowed: "a finite atol ≥ 0".into(),
                    }
                    .into());
                }
            }
            Self::Fixed { substeps } => {
                if substeps == 0 {
                    return Err(ModelError::OutOfRange {
                        field: "substeps".into(),
                        value: "0".into(),
                        allowed: "≥ 1".into(),
                    }
                    .into());
                }
            }
        }
        Ok(())
    }
}

/// Options of the RK45 integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk45Options {
    /// Step control; default adaptive with rtol = 1e-10, atol = 1e-13.
    pub control: StepControl,
    /// The most steps (accepted and rejected) a run may attempt; default
    /// [`DEFAULT_MAX_STEPS`] ([`super::budget`]).
    pub max_steps: usize,
    /// Where to report the fraction of the duration done (none by default).
    pub progress: Option<Progress>,
}

impl Default for Rk45Options {
    fn default() -> Self {
        Self {
            control: StepControl::Adaptive {
                rtol: 1e-10,
                atol: 1e-13,
            },
            max_steps: DEFAULT_MAX_STEPS,
            progress: None,
        }
    }
}

/// Counters of an RK45 run (see [`super::RunStats`]).
pub type Rk45Stats = RunStats;

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// The first-order right-hand side y' = (v, a(t, x, v)), counting calls.
struct Rhs<'d, S: SecondOrder> {
    d: &'d mut S,
    evaluations: usize,
}

impl<S: SecondOrder> Rhs<'_, S> {
    fn eval(&mut self, t: f64, y: &[f64], out: &mut [f64]) -> Result<()> {
        let n = self.d.dof();
        out[..n].copy_from_slice(&y[n..]);
        let (x, v) = y.split_at(n);
        self.evaluations += 1;
        self.d.acceleration(t, x, v, &mut out[n..])
    }
}

pub(super) fn run(
    d: &LinearDynamics,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
    opts: Rk45Options,
) -> Result<(Trajectory, RunStats)> {
    run_system(&mut d.rhs(), x0, v0, grid, opts)
}

/// [`run`] for any second-order system.
pub(super) fn run_system<S: SecondOrder>(
    d: &mut S,
    x0: &[f64],
    v0: &[f64],
    grid: TimeGrid,
    opts: Rk45Options,
) -> Result<(Trajectory, RunStats)> {
    let n = d.dof();
    let m = 2 * n;
    opts.control.validate()?;
    let (rtol, atol, fixed) = match opts.control {
        StepControl::Adaptive { rtol, atol } => (rtol, atol, None),
        StepControl::Fixed { substeps } => (0.0, 0.0, Some(grid.dt_s / substeps as f64)),
    };
    let t_end = grid.time(grid.samples - 1);
    if let StepControl::Fixed { substeps } = opts.control {
        // Exactly (samples − 1)·substeps steps: known before the run.
        let steps = (grid.samples - 1) as f64 * substeps as f64;
        if steps > opts.max_steps as f64 {
            return Err(too_many(
                opts.max_steps,
                format!(
                    "{} intervals of {} fixed steps each are {steps:e} steps",
                    grid.samples - 1,
                    substeps
                ),
            ));
        }
    }
    let mut rhs = Rhs { d, evaluations: 0 };
    let mut tr = Trajectory::zeros(grid, n);
    let mut y: Vec<f64> = x0.iter().chain(v0).copied().collect();
    let mut k = vec![vec![0.0; m]; 7];
    rhs.eval(0.0, &y, &mut k[0])?;
    store(&mut tr, 0, &y[..n], &y[n..], &k[0][n..]);
    // Without ACCELERATION_AT_SAMPLES, the samples' accelerations stay 0
    // here and the caller evaluates them (in parallel).
    let mut h = match fixed {
        Some(h) => h,
        None => initial_step(&mut rhs, &y, &k[0], t_end, rtol, atol)?,
    };
    let (mut t, mut next_sample) = (0.0f64, 1usize);
    let (mut steps, mut rejected, mut prev_rejected) = (0usize, 0usize, false);
    let (mut y_new, mut ystage, mut err) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let mut sample = vec![0.0; m];
    let mut acc = vec![0.0; m];
    while next_sample < grid.samples {
        crate::interrupt::check()?;
        let attempts = steps + rejected;
        if attempts >= opts.max_steps {
            return Err(too_many(
                opts.max_steps,
                format!("after {steps} accepted and {rejected} rejected steps it had reached t = {t:.6e} s of {t_end:.6e} s"),
            ));
        }
        if let Some(p) = opts.progress.filter(|_| attempts % 256 == 0) {
            p.set(t / t_end);
        }
        if let Some(hf) = fixed {
            // Land exactly on the sample times.
            h = (grid.time(next_sample) - t).min(hf);
            if (grid.time(next_sample) - t - h).abs() < 1e-12 * hf {
                h = grid.time(next_sample) - t;
            }
        } else {
            h = h.min(t_end - t);
        }
        if !(h > 16.0 * f64::EPSILON * t.abs().max(1.0)) {
            return Err(NumericError::Integration {
                method: "rk45",
                reason: format!(
                    "step size underflow at t = {} s (h = {} s)",
                    crate::error::Shown(t),
                    crate::error::Shown(h)
                ),
            }
            .into());
        }
        let stages = (|| -> Result<()> {
            for s in 1..6 {
                for i in 0..m {
                    let mut acc_i = y[i];
                    for j in 0..s {
                        acc_i += h * A[s][j] * k[j][i];
                    }
                    ystage[i] = acc_i;
                }
                rhs.eval(t + C[s] * h, &ystage, &mut k[s])?;
            }
            for i in 0..m {
                y_new[i] = y[i] + h * (0..6).map(|j| B[j] * k[j][i]).sum::<f64>();
            }
            rhs.eval(t + h, &y_new, &mut k[6])
        })();
        let err_norm = match stages {
            Err(e) if fixed.is_some() => return Err(e),
            // A trial state outside the equations' domain (M(q) not positive
            // definite, a force not finite): the step is rejected and shrinks.
            Err(_) => f64::INFINITY,
            Ok(()) if fixed.is_some() => 0.0,
            Ok(()) => {
                for i in 0..m {
                    err[i] = h * (0..7).map(|j| E[j] * k[j][i]).sum::<f64>();
                }
                let sum: f64 = (0..m)
                    .map(|i| {
                        let scale = atol + rtol * y[i].abs().max(y_new[i].abs());
                        (err[i] / scale).powi(2)
                    })
                    .sum();
                (sum / m as f64).sqrt()
            }
        };
        if err_norm <= 1.0 {
            let t_new = t + h;
            while next_sample < grid.samples && grid.time(next_sample) <= t_new * (1.0 + 1e-15) {
                let theta = (grid.time(next_sample) - t) / h;
                let powers = [theta, theta * theta, theta.powi(3), theta.powi(4)];
                for i in 0..m {
                    let mut q = 0.0;
                    for j in 0..7 {
                        let pj = P[j][0] * powers[0]
                            + P[j][1] * powers[1]
                            + P[j][2] * powers[2]
                            + P[j][3] * powers[3];
                        q += k[j][i] * pj;
                    }
                    sample[i] = y[i] + h * q;
                }
                if S::ACCELERATION_AT_SAMPLES {
                    rhs.eval(grid.time(next_sample), &sample, &mut acc)?;
                    rhs.evaluations -= 1; // an output, not part of the integration
                }
                store(&mut tr, next_sample, &sample[..n], &sample[n..], &acc[n..]);
                next_sample += 1;
            }
            t = t_new;
            y.copy_from_slice(&y_new);
            k.swap(0, 6);
            steps += 1;
            if fixed.is_none() {
                let mut factor = if err_norm == 0.0 {
                    MAX_FACTOR
                } else {
                    (SAFETY * err_norm.powf(-0.2)).min(MAX_FACTOR)
                };
                if prev_rejected {
                    factor = factor.min(1.0);
                }
                h *= factor;
            }
            prev_rejected = false;
        } else {
            h *= (SAFETY * err_norm.powf(-0.2)).max(MIN_FACTOR);
            rejected += 1;
            prev_rejected = true;
        }
    }
    if let Some(p) = opts.progress {
        p.set(1.0);
    }
    Ok((
        tr,
        RunStats {
            steps,
            rejected_steps: rejected,
            evaluations: rhs.evaluations,
            linear_solves: 0,
        },
    ))
}

/// Hairer, Nørsett & Wanner's initial step for an order-4 error estimator.
fn initial_step<S: SecondOrder>(
    rhs: &mut Rhs<'_, S>,
    y0: &[f64],
    f0: &[f64],
    t_end: f64,
    rtol: f64,
    atol: f64,
) -> Result<f64> {
    let m = y0.len();
    let rms =
        |v: &dyn Fn(usize) -> f64| ((0..m).map(|i| v(i).powi(2)).sum::<f64>() / m as f64).sqrt();
    let scale: Vec<f64> = y0.iter().map(|y| atol + y.abs() * rtol).collect();
    let d0 = rms(&|i| y0[i] / scale[i]);
    let d1 = rms(&|i| f0[i] / scale[i]);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(t_end);
    let y1: Vec<f64> = (0..m).map(|i| y0[i] + h0 * f0[i]).collect();
    let mut f1 = vec![0.0; m];
    if rhs.eval(h0, &y1, &mut f1).is_err() {
        // The probe left the equations' domain: start with the first guess.
        return Ok(h0);
    }
    let d2 = rms(&|i| (f1[i] - f0[i]) / scale[i]) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(1.0 / 5.0)
    };
    Ok((100.0 * h0).min(h1).min(t_end))
}
