//! Modal analysis of M q̈ + K q = 0.
//!
//! Harmonic motion q = φ sin(kt + β) turns the equations into the generalised
//! eigenproblem (K − k² M) φ = 0 (Eq. 9). For each mode, ascending:
//!
//! - eigenvalue k² (rad²/s²), ω = √k² (rad/s), f = ω/2π (Hz), period 2π/ω (s);
//! - `shape_unit`: φ/‖φ‖₂, signed so that its first non-zero component is positive
//!   (a component counts as zero when |φ_j| ≤ √ε·‖φ‖∞);
//! - `shape_mass_normalized`: the same direction scaled so that φᵀ M φ = 1;
//! - `amplitude_ratios`: φ_j/φ_1 for every j (the paper's r_i is the last entry
//!   when n = 2), `None` when φ_1 is zero.
//!
//! Zero eigenvalues (|k²| ≤ τ₀ = 64·n·ε·‖K‖_F/λ_min(M) and not certified
//! nonzero, [`crate::rules::is_rigid_body`]) are rigid-body modes:
//! ω = 0, `rigid_body = true`, period `None`. A k² < −τ₀ is an error.
//!
//! Every result carries [`SelfChecks`]; a result that fails them is returned
//! as [`NumericError::SelfCheckFailed`], never as numbers. For n = 2 the
//! characteristic polynomial (Eqs. 10–11) is solved independently and its
//! roots must agree with the solver's. Above
//! [`crate::rules::EXACT_CHECK_MAX_DIM`] the checks cost O(nnz·n) or
//! O(p·n²) instead of O(n³) (`large.rs`: exact sparse products, or
//! Gaussian probes with a stated failure probability); [`SelfChecks`] says
//! how each was made ([`CheckMethod`]).
//!
//! # Graded pencils and relative accuracy
//!
//! Those checks are normwise and cannot see a small eigenvalue that has lost
//! its relative accuracy. Pencils whose diag(M) or diag(K) spans more than
//! [`crate::rules::GRADING_RATIO`] are reduced after an exact diagonal
//! scaling, with Jacobi on the scaled reduced matrix (`graded.rs`: relative
//! error O(n·ε·κ(A)) for C̃ = DAD). Then every non-rigid mode i gets a
//! certified bound (`accuracy.rs`)
//!
//! ```text
//! r = Kφ − k̂²Mφ (compensated, N/m·m),   ‖x‖_M = √(xᵀMx)
//! b_K = ‖K⁻¹r‖_M/‖φ‖_M,   b_M = β/(1 − β),   β = ‖M⁻¹r‖_M/(k̂²‖φ‖_M)
//! |k̂²_i − k²_i| / k²_i ≤ b_i = min(b_K, b_M)                (dimensionless)
//! ```
//!
//! kept in [`ModalAnalysis::relative_accuracy`]; b_i >
//! [`crate::rules::RELATIVE_ACCURACY_LIMIT`] (1e-8) is refused as
//! [`NumericError::RelativeAccuracy`], naming the mode, k̂² and b_i.

pub(crate) mod accuracy;
pub(crate) mod beat;
pub(crate) mod charpoly;
pub(crate) mod checks;
pub(crate) mod compensated;
pub(crate) mod eigen;
pub(crate) mod factor;
pub(crate) mod graded;
pub(crate) mod large;
pub(crate) mod probes;
pub(crate) mod products;

pub use crate::rules::MASS_CONDITION_LIMIT;
use crate::rules::{
    check_mass_condition, is_rigid_body, zero_eigenvalue_tolerance, EXACT_CHECK_MAX_DIM,
    RELATIVE_ACCURACY_LIMIT,
};
pub use accuracy::CertificateWork;
pub use beat::{
    is_degenerate, is_degenerate_eigen_gap, is_degenerate_squared, omega_difference, relative_gap,
    BeatPeriod, DEGENERATE_RELATIVE_GAP,
};
pub use charpoly::CharacteristicPolynomial;
pub use checks::{CheckMethod, SelfChecks};

use crate::error::{NumericError, Result};
use crate::linalg::{norm2, Matrix};
use crate::model::System;
use serde::Serialize;
use std::f64::consts::PI;

/// Eigenvalues (ascending, rad²/s²) and mass-normalised eigenvectors (the
/// columns of `vectors`, n × n), with the extreme eigenvalues of M: the result of
/// either reduction (`eigen`, or `graded` for graded pencils).
#[derive(Debug, Clone)]
#[doc(hidden)]
pub struct GeneralizedEigen {
    pub values: Vec<f64>,
    pub vectors: faer::Mat<f64>,
    pub mass_min_eigenvalue: f64,
    pub mass_max_eigenvalue: f64,
    /// κ(M̃) of the scaled mass matrix when the graded reduction was used.
    pub scaled_mass_condition: Option<f64>,
    /// L of M = L Lᵀ (faer's blocked Cholesky, strict upper triangle zero)
    /// when the dense reduction factored M itself, unscaled and in its own
    /// order: the certificate's M-factor, so that it is not formed again.
    pub mass_factor: Option<faer::Mat<f64>>,
}

/// One natural mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// 1-based index in ascending order of frequency.
    pub index: usize,
    /// k² = ω², rad²/s².
    pub eigenvalue: f64,
    /// ω, rad/s.
    pub omega_rad_s: f64,
    /// f = ω/2π, Hz.
    pub frequency_hz: f64,
    /// 2π/ω, s; `None` for a rigid-body mode.
    pub period_s: Option<f64>,
    /// Unit-length shape, first non-zero component positive (empty, and
    /// not serialised, when shapes are left out: `ModesReport::select`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shape_unit: Vec<f64>,
    /// Shape with φᵀMφ = 1 (units 1/√kg for translational coordinates).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub shape_mass_normalized: Vec<f64>,
    /// φ_j/φ_1 for every j; `None` where φ_1 = 0.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub amplitude_ratios: Vec<Option<f64>>,
    /// Whether ω = 0 (a rigid-body mode).
    pub rigid_body: bool,
}

/// The modes of a system with their beat periods and self-checks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// Modes in ascending order.
    pub modes: Vec<Mode>,
    /// Beat periods of each adjacent pair of modes (lowest pair first).
    pub beats: Vec<BeatPeriod>,
    /// For n = 2, the characteristic polynomial of Eq. (11).
    pub characteristic_polynomial: Option<CharacteristicPolynomial>,
    /// The self-checks this result passed.
    pub checks: SelfChecks,
    /// Per mode, the certified bound b_i on |k̂² − k²|/k² (≤
    /// [`RELATIVE_ACCURACY_LIMIT`]); `None` for rigid-body modes. Not
    /// serialised (the JSON of `modes` is unchanged).
    #[serde(skip)]
    pub relative_accuracy: Vec<Option<f64>>,
    /// How many modes took each step of the relative-accuracy check (not
    /// serialised).
    #[serde(skip)]
    pub certificate_work: CertificateWork,
}

impl ModalAnalysis {
    /// Solves the eigenproblem of `system` and checks the result.
    ///
    /// # Errors
    /// [`NumericError::IllConditioned`] if κ(M) > [`MASS_CONDITION_LIMIT`],
    /// [`NumericError::NegativeEigenvalue`], [`NumericError::SelfCheckFailed`],
    /// [`NumericError::ModeSelfCheckFailed`], [`NumericError::RelativeAccuracy`],
    /// [`NumericError::Eigensolver`].
    pub fn new(system: &System) -> Result<Self> {
        Self::from_matrices(&system.mass_matrix, &system.stiffness_matrix)
    }

    /// As [`ModalAnalysis::new`] for bare matrices (symmetric, M positive definite).
    ///
    /// # Errors
    /// As [`ModalAnalysis::new`], and [`NumericError::MassNotPositiveDefinite`].
    pub fn from_matrices(mass: &Matrix, stiffness: &Matrix) -> Result<Self> {
        let eig = eigen::solve(mass, stiffness)?;
        Self::check(mass, stiffness, eig)
    }

    /// The checks of [`ModalAnalysis::from_matrices`] on a solved pencil
    /// `eig` (its own entry point so that tests can corrupt a solution
    /// before it is checked).
    ///
    /// # Errors
    /// As [`ModalAnalysis::from_matrices`], except the solver's own.
    #[doc(hidden)]
    pub fn check(mass: &Matrix, stiffness: &Matrix, mut eig: GeneralizedEigen) -> Result<Self> {
        let n = mass.dim();
        let mass_factor = eig.mass_factor.take();
        let condition = check_mass_condition(eig.mass_min_eigenvalue, eig.mass_max_eigenvalue)?;
        // The graded reduction's accuracy depends on κ(M̃) of the scaled M,
        // which must meet the same limit.
        if let Some(scaled) = eig.scaled_mass_condition {
            check_mass_condition(1.0, scaled)?;
        }
        let zero_tol = zero_eigenvalue_tolerance(n, stiffness.norm_fro(), eig.mass_min_eigenvalue);
        for (i, &lambda) in eig.values.iter().enumerate() {
            if lambda < -zero_tol {
                return Err(NumericError::NegativeEigenvalue {
                    index: i + 1,
                    eigenvalue: lambda,
                    tolerance: zero_tol,
                }
                .into());
            }
        }
        let refinement = match eig.scaled_mass_condition {
            Some(_) => accuracy::Refinement::InverseIteration,
            None => accuracy::Refinement::None,
        };
        let (certifier, measured, normwise, phi_m_norm) = if n <= EXACT_CHECK_MAX_DIM {
            let products = products::ModeProducts::new(mass, stiffness, &eig.vectors);
            let mut certifier = accuracy::Certifier::new(mass, stiffness, refinement, mass_factor);
            let normwise = match certifier.as_mut() {
                Some(c) => c.normwise(&eig.values, &products),
                None => vec![f64::INFINITY; n],
            };
            let measured = checks::Measured::exact(&products, &eig.values);
            (certifier, measured, normwise, products.phi_m_norm)
        } else {
            let mut certifier = accuracy::Certifier::deferred(mass, stiffness, refinement)
                .with_mass_factor(mass_factor);
            let large = large::measure(mass, stiffness, &eig, &mut certifier);
            (
                Some(certifier),
                large.measured,
                large.normwise,
                large.phi_m_norm,
            )
        };
        // Rigid-body modes as the cheap bound sees them; the self-checks
        // run on these before any costly step of the certificate.
        let rigid: Vec<bool> = (0..n)
            .map(|i| is_rigid_body(eig.values[i], zero_tol, Some(normwise[i])))
            .collect();
        let characteristic_polynomial = (n == 2).then(|| {
            CharacteristicPolynomial::new(
                [[mass[(0, 0)], mass[(0, 1)]], [mass[(1, 0)], mass[(1, 1)]]],
                [
                    [stiffness[(0, 0)], stiffness[(0, 1)]],
                    [stiffness[(1, 0)], stiffness[(1, 1)]],
                ],
            )
        });
        let check = |rigid: &[bool]| -> Result<(Vec<Mode>, SelfChecks)> {
            let modes = make_modes(&eig, rigid);
            let checks = SelfChecks::compute(
                mass,
                stiffness,
                &modes,
                &measured,
                condition,
                characteristic_polynomial.as_ref(),
            )?;
            Ok((modes, checks))
        };
        let (mut modes, mut checks) = check(&rigid)?;
        let (final_rigid, relative_accuracy, certificate_work) = match certifier {
            Some(mut c) => {
                let (r, b) = certify(&mut c, &eig, &phi_m_norm, &normwise, zero_tol)?;
                (r, b, c.work)
            }
            None => (
                rigid.clone(),
                refuse_uncertified(&eig.values, &rigid)?,
                Default::default(),
            ),
        };
        if final_rigid != rigid {
            (modes, checks) = check(&final_rigid)?;
        }
        let beats = beat::adjacent(&modes);
        Ok(Self {
            modes,
            beats,
            characteristic_polynomial,
            checks,
            relative_accuracy,
            certificate_work,
        })
    }

    /// T_b of the two lowest modes, s; `None` if degenerate or n = 1.
    pub fn beat_period_s(&self) -> Option<f64> {
        self.beats.first().and_then(|b| b.beat_period_s)
    }

    /// Whether the two lowest frequencies coincide (T_b = ∞).
    pub fn degenerate(&self) -> bool {
        self.beats.first().is_some_and(|b| b.degenerate)
    }

    /// Angular frequencies ω_i, rad/s, ascending.
    pub fn omegas(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.omega_rad_s).collect()
    }
}

/// The relative-accuracy check of [`accuracy`] after its normwise step:
/// the compensated bound (and on graded pencils inverse iteration) for the
/// modes b_M leaves uncertified. Eigenvalues below τ₀ are bounded first with
/// σ = 0, which decides whether they are rigid-body zeros; the others with
/// σ = 0 when no mode is rigid and K has a Cholesky factor, else σ = the
/// smallest non-rigid eigenvalue. Returns the rigid-body flags and b_i of
/// every non-rigid mode, refused above [`RELATIVE_ACCURACY_LIMIT`].
fn certify(
    c: &mut accuracy::Certifier<'_>,
    eig: &GeneralizedEigen,
    phi_m_norm: &[f64],
    normwise: &[f64],
    zero_tol: f64,
) -> Result<(Vec<bool>, Vec<Option<f64>>)> {
    let (values, phi) = (&eig.values[..], &eig.vectors);
    let n = values.len();
    let pending: Vec<usize> = (0..n)
        .filter(|&j| !(normwise[j] <= RELATIVE_ACCURACY_LIMIT))
        .collect();
    let (small, rest): (Vec<usize>, Vec<usize>) =
        pending.iter().partition(|&&j| values[j].abs() <= zero_tol);
    let mut bounds = normwise.to_vec();
    let unshifted = c.refine(values, phi, phi_m_norm, normwise, &small, 0.0);
    let k_has_factor = unshifted.is_some();
    for (j, b) in unshifted.into_iter().flatten() {
        bounds[j] = b;
    }
    let rigid: Vec<bool> = (0..n)
        .map(|i| is_rigid_body(values[i], zero_tol, Some(bounds[i])))
        .collect();
    let smallest = (0..n)
        .filter(|&i| !rigid[i])
        .map(|i| values[i])
        .fold(f64::INFINITY, f64::min);
    let mut refined = None;
    if k_has_factor && !rigid.contains(&true) {
        refined = c.refine(values, phi, phi_m_norm, normwise, &rest, 0.0);
    }
    if refined.is_none() && smallest.is_finite() {
        refined = c.refine(values, phi, phi_m_norm, normwise, &rest, smallest);
    }
    match refined {
        Some(r) => r.into_iter().for_each(|(j, b)| bounds[j] = b),
        None => rest.iter().for_each(|&j| bounds[j] = f64::INFINITY),
    }
    let mut out = Vec::with_capacity(n);
    for (i, (&lambda, &r)) in values.iter().zip(&rigid).enumerate() {
        if r {
            out.push(None);
            continue;
        }
        let b = bounds[i];
        if !(b <= RELATIVE_ACCURACY_LIMIT) {
            return Err(NumericError::RelativeAccuracy {
                index: i + 1,
                eigenvalue: lambda,
                bound: b,
                limit: RELATIVE_ACCURACY_LIMIT,
            }
            .into());
        }
        out.push(Some(b));
    }
    Ok((rigid, out))
}

/// Without a Cholesky factor of M nothing is certified: the first
/// non-rigid mode is refused.
fn refuse_uncertified(values: &[f64], rigid: &[bool]) -> Result<Vec<Option<f64>>> {
    if let Some(i) = rigid.iter().position(|&r| !r) {
        return Err(NumericError::RelativeAccuracy {
            index: i + 1,
            eigenvalue: values[i],
            bound: f64::INFINITY,
            limit: RELATIVE_ACCURACY_LIMIT,
        }
        .into());
    }
    Ok(vec![None; values.len()])
}

/// The modes of `eig`, with k² := 0 for the rigid-body ones.
pub(crate) fn make_modes(eig: &GeneralizedEigen, rigid: &[bool]) -> Vec<Mode> {
    eig.values
        .iter()
        .zip(rigid)
        .enumerate()
        .map(|(i, (&lambda, &rigid))| {
            let lambda = if rigid { 0.0 } else { lambda };
            let phi = eig.vectors.col(i).iter().copied().collect();
            make_mode(i + 1, lambda, phi, rigid)
        })
        .collect()
}

/// Builds a mode from its eigenvalue and mass-normalised vector.
fn make_mode(index: usize, eigenvalue: f64, mut phi: Vec<f64>, rigid_body: bool) -> Mode {
    let inf_norm = phi.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let zero = f64::EPSILON.sqrt() * inf_norm;
    let first = phi.iter().position(|v| v.abs() > zero).unwrap_or(0);
    if phi[first] < 0.0 {
        phi.iter_mut().for_each(|v| *v = -*v);
    }
    let len = norm2(&phi);
    let unit: Vec<f64> = phi.iter().map(|v| v / len).collect();
    let ratios = phi
        .iter()
        .map(|v| {
            if phi[0].abs() > zero {
                Some(v / phi[0])
            } else {
                None
            }
        })
        .collect();
    let omega = eigenvalue.sqrt();
    Mode {
        index,
        eigenvalue,
        omega_rad_s: omega,
        frequency_hz: omega / (2.0 * PI),
        period_s: (!rigid_body).then(|| 2.0 * PI / omega),
        shape_unit: unit,
        shape_mass_normalized: phi,
        amplitude_ratios: ratios,
        rigid_body,
    }
}
