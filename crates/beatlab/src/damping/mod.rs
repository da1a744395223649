//! Damping: the matrix C of a model (dampers, damping matrix, dissipation
//! function, Rayleigh and modal damping), its class, and the damped modes.
//!
//! ```text
//! C = C_dampers + C_matrix + ∂²D/∂q̇∂q̇ + α·M + β·K + M Φ diag(2ζᵢωᵢ) Φᵀ M
//! classical  ⇔  C M⁻¹ K = K M⁻¹ C   (then the undamped modes diagonalise C)
//! ```
//!
//! Classical is decided on the modes the solver returned: P = ΦᵀCΦ (Φ
//! mass-normalised) must be diagonal to [`classical_damping_tolerance`]
//! relative to its largest diagonal entry. This is what the classical paths
//! use (cᵣ = Pᵣᵣ); it also catches repeated frequencies, where the
//! commutator ‖X − Xᵀ‖_F/‖X‖_F (X = C M⁻¹ K, reported as `commutator`)
//! vanishes for any C although the returned modes need not diagonalise it. C must be symmetric and positive
//! semidefinite (the rigid-body rule of K applied to C). A loss factor η
//! (hysteretic damping, K(1 + iη)) acts in the frequency domain only.
//! Units: C in N·s/m (or N·m·s/rad), η dimensionless.
//!
//! `modes` solves the damped eigenproblem (λ²M + λC + K)φ = 0.

pub mod backward;
mod modes;
mod quadratic;
pub mod rayleigh;

pub use modes::{DampedAnalysis, DampedChecks, DampedMode};

use crate::error::{ModelError, NumericError, Result};
use crate::linalg::{Cholesky, Matrix};
use crate::modal::ModalAnalysis;
use crate::model::{InputCoupling, ModalDamping, Model, Rayleigh, System};
use crate::rules::{classical_damping_tolerance, zero_eigenvalue_tolerance};

/// Whether and how a system is damped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum DampingClass {
    /// No damping at all.
    None,
    /// C diagonalised by the undamped modes (real modes), or hysteretic only.
    Classical,
    /// C couples the undamped modes: complex modes from the state space.
    NonClassical,
}

impl DampingClass {
    /// `none`, `classical` or `non-classical`.
    pub fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Classical => "classical",
            Self::NonClassical => "non-classical",
        }
    }
}

/// The damping of an assembled model.
#[derive(Debug, Clone, PartialEq)]
pub struct Damping {
    /// C, N·s/m; `None` when no viscous damping is given.
    pub matrix: Option<Matrix>,
    /// η of K(1 + iη); 0 without hysteretic damping.
    pub loss_factor: f64,
    /// The class of the damping.
    pub class: DampingClass,
    /// ‖CM⁻¹K − KM⁻¹C‖_F / ‖CM⁻¹K‖_F (0 without C).
    pub commutator: f64,
    /// M_u, C_u, K_u of the model's inputs, if any.
    pub coupling: Option<InputCoupling>,
}

impl Damping {
    /// The undamped case (C = 0, η = 0).
    pub fn none() -> Self {
        Self {
            matrix: None,
            loss_factor: 0.0,
            class: DampingClass::None,
            commutator: 0.0,
            coupling: None,
        }
    }

    /// The damping of `model` (assembled as `system`, with modes `modal`) at
    /// its current parameters.
    ///
    /// # Errors
    /// Bad values (negative dampers, non-finite entries, Rayleigh targets,
    /// ratios out of range), an asymmetric or indefinite C
    /// ([`NumericError::DampingIndefinite`]).
    pub fn new(model: &Model, system: &System, modal: &ModalAnalysis) -> Result<Self> {
        Self::at(model, &model.parameter_values(), system, modal)
    }

    /// [`Damping::new`] at the parameter values `params` (those `system`
    /// and `modal` were assembled and analysed with): the damping of one
    /// point of a sweep.
    ///
    /// # Errors
    /// As [`Damping::new`].
    pub fn at(
        model: &Model,
        params: &[f64],
        system: &System,
        modal: &ModalAnalysis,
    ) -> Result<Self> {
        let params = params.to_vec();
        let n = system.dof();
        let q_star = model.equilibrium_with(&params)?;
        // α, β solved from targets, to explain an indefinite C they cause.
        let mut rayleigh_coefficients = None;
        // α, β in use (given or solved): they also damp the inputs' coupling.
        let mut rayleigh_in_use = None;
        let mut c = model.assemble_viscous(&params, q_star.as_deref())?;
        let spec = model.damping_spec();
        let (m, k) = (&system.mass_matrix, &system.stiffness_matrix);
        if let Some(r) = &spec.rayleigh {
            let (alpha, beta) = match r {
                Rayleigh::Coefficients { alpha, beta } => {
                    let (a, b) = (alpha.eval(&params), beta.eval(&params));
                    if !(a >= 0.0 && b >= 0.0 && a.is_finite() && b.is_finite()) {
                        return Err(ModelError::OutOfRange {
                            field: "rayleigh".into(),
                            value: format!(
                                "alpha = {}, beta = {}",
                                crate::error::Shown(a),
                                crate::error::Shown(b)
                            ),
                            allowed: "finite alpha ≥ 0 (1/s) and beta ≥ 0 (s)".into(),
                        }
                        .into());
                    }
                    (a, b)
                }
                Rayleigh::Targets { zeta, at_hz } => {
                    let (a, b) = rayleigh::from_targets(
                        [zeta[0].eval(&params), zeta[1].eval(&params)],
                        [at_hz[0].eval(&params), at_hz[1].eval(&params)],
                    )?;
                    rayleigh_coefficients = Some((a, b));
                    (a, b)
                }
            };
            let target = c.get_or_insert_with(|| Matrix::zeros(n));
            for i in 0..n * n {
                target.as_mut_slice()[i] += alpha * m.as_slice()[i] + beta * k.as_slice()[i];
            }
            rayleigh_in_use = Some((alpha, beta));
        }
        if let Some(md) = &spec.modal {
            let zetas: Vec<f64> = match md {
                ModalDamping::Uniform(z) => vec![z.eval(&params); n],
                ModalDamping::PerMode(zs) => zs.iter().map(|z| z.eval(&params)).collect(),
            };
            if let Some((i, z)) = zetas
                .iter()
                .enumerate()
                .find(|(_, z)| !(z.is_finite() && **z >= 0.0))
            {
                return Err(ModelError::OutOfRange {
                    field: match md {
                        ModalDamping::Uniform(_) => "modal_damping".to_string(),
                        ModalDamping::PerMode(_) => format!("modal_damping[{}]", i + 1),
                    },
                    value: crate::error::fmt_value(*z),
                    allowed: "finite damping ratios ≥ 0".into(),
                }
                .into());
            }
            let target = c.get_or_insert_with(|| Matrix::zeros(n));
            // C += Σᵢ 2ζᵢωᵢ (Mφᵢ)(Mφᵢ)ᵀ with φᵢ mass-normalised.
            for (mode, z) in modal.modes.iter().zip(&zetas) {
                let mphi = m.mul_vec(&mode.shape_mass_normalized);
                let w = 2.0 * z * mode.omega_rad_s;
                let g: Vec<(usize, f64)> = mphi.into_iter().enumerate().collect();
                target.add_rank_one(w, &g);
            }
        }
        let loss_factor = match &spec.loss_factor {
            None => 0.0,
            Some(e) => {
                let eta = e.eval(&params);
                if !(eta.is_finite() && eta >= 0.0) {
                    return Err(ModelError::OutOfRange {
                        field: "loss_factor".into(),
                        value: crate::error::fmt_value(eta),
                        allowed: "a finite loss factor η ≥ 0".into(),
                    }
                    .into());
                }
                eta
            }
        };
        let c = match c {
            Some(c) => Some(check_damping(c).map_err(|e| match rayleigh_coefficients {
                // A negative α or β from the targets can make C indefinite.
                Some((a, b)) if a < 0.0 || b < 0.0 => ModelError::OutOfRange {
                    field: "rayleigh".into(),
                    value: format!(
                        "targets giving alpha = {} 1/s, beta = {} s",
                        crate::error::Shown(a),
                        crate::error::Shown(b)
                    ),
                    allowed: format!("targets for which C = αM + βK stays positive semidefinite, i.e. ζ(ω) = α/(2ω) + βω/2 ≥ 0 for every mode ({})", e),
                }
                .into(),
                _ => e,
            })?),
            None => None,
        };
        let commutator = match &c {
            Some(c) => commutator(m, c, k)?,
            None => 0.0,
        };
        let viscous = c.as_ref().is_some_and(|c| c.max_abs() > 0.0);
        let coupled = c.as_ref().is_some_and(|c| {
            modal_coupling(modal, c)
                > classical_damping_tolerance(n, modal.checks.mass_condition_number)
        });
        let class = if viscous && coupled {
            DampingClass::NonClassical
        } else if viscous || loss_factor > 0.0 {
            DampingClass::Classical
        } else {
            DampingClass::None
        };
        Ok(Self {
            matrix: c,
            loss_factor,
            class,
            commutator,
            coupling: model.input_coupling(&params)?.map(|mut u| {
                // Rayleigh damping of the whole (q, u) system: C_u += αM_u + βK_u
                // (a stiffness-proportional dashpot acts on the spring's
                // stretch, relative to the base). Modal damping adds nothing.
                if let Some((alpha, beta)) = rayleigh_in_use {
                    for ((cu, mu), ku) in u.damping.iter_mut().zip(&u.mass).zip(&u.stiffness) {
                        *cu += alpha * mu + beta * ku;
                    }
                }
                u
            }),
        })
    }
}

/// Symmetrises C (refusing a real asymmetry) and checks C ⪰ 0.
fn check_damping(c: Matrix) -> Result<Matrix> {
    let n = c.dim();
    let tol = 16.0 * f64::EPSILON * c.max_abs();
    if let Some((i, j)) = c.asymmetry(tol) {
        return Err(ModelError::NotSymmetric {
            matrix: "damping",
            row: i + 1,
            col: j + 1,
            a_ij: c[(i, j)],
            a_ji: c[(j, i)],
        }
        .into());
    }
    let mut c = c;
    for i in 0..n {
        for j in i + 1..n {
            let v = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = v;
            c[(j, i)] = v;
        }
    }
    let tolerance = zero_eigenvalue_tolerance(n, c.norm_fro(), 1.0);
    let ev = c
        .to_faer()
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|e| NumericError::Eigensolver {
            what: "the damping matrix",
            source: e.into(),
        })?;
    let min = ev.first().copied().unwrap_or(0.0);
    if min < -tolerance {
        return Err(NumericError::DampingIndefinite {
            min_eigenvalue: min,
            tolerance,
        }
        .into());
    }
    Ok(c)
}

/// max_{i≠j} |φᵢᵀCφⱼ| / max_i |φᵢᵀCφᵢ| over the mass-normalised modes (0
/// when C vanishes on them).
fn modal_coupling(modal: &ModalAnalysis, c: &Matrix) -> f64 {
    let phis: Vec<&[f64]> = modal
        .modes
        .iter()
        .map(|m| m.shape_mass_normalized.as_slice())
        .collect();
    let cphi: Vec<Vec<f64>> = phis.iter().map(|p| c.mul_vec(p)).collect();
    let (mut diag, mut off) = (0.0f64, 0.0f64);
    for (i, pi) in phis.iter().enumerate() {
        for (j, cj) in cphi.iter().enumerate() {
            let v = crate::linalg::dot(pi, cj).abs();
            if i == j {
                diag = diag.max(v);
            } else {
                off = off.max(v);
            }
        }
    }
    if diag == 0.0 {
        if off == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    } else {
        off / diag
    }
}

/// ‖X − Xᵀ‖_F / ‖X‖_F with X = C M⁻¹ K (0 when X = 0).
fn commutator(m: &Matrix, c: &Matrix, k: &Matrix) -> Result<f64> {
    let n = m.dim();
    let chol = Cholesky::new(m).ok_or(NumericError::MassNotPositiveDefinite {
        min_eigenvalue: f64::NAN,
    })?;
    let minv_k = chol.solve_matrix(k);
    let mut x = Matrix::zeros(n);
    for i in 0..n {
        for j in 0..n {
            x[(i, j)] = (0..n).map(|p| c[(i, p)] * minv_k[(p, j)]).sum();
        }
    }
    let norm = x.norm_fro();
    if norm == 0.0 {
        return Ok(0.0);
    }
    let mut d = 0.0;
    for i in 0..n {
        for j in 0..n {
            d += (x[(i, j)] - x[(j, i)]).powi(2);
        }
    }
    Ok(d.sqrt() / norm)
}
