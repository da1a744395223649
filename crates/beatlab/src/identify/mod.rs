//! Identification: measured signals → poles, damping, shapes, beat period
//! (`beatlab identify`, issue 30).
//!
//! A measurement is a free-decay or ambient time record
//! ([`record::TimeRecord`], samples × channels at a uniform rate) or a set of
//! measured FRFs ([`record::FrfRecord`], one input, any number of outputs).
//! A method fits a linear model of increasing order to it:
//!
//! - [`time`]: the Eigensystem Realization Algorithm (free decay: the block
//!   Hankel matrix of the record's samples) and covariance-driven stochastic
//!   subspace identification (ambient: the Hankel matrix of output
//!   correlations); the system matrix's eigenvalues μ give the continuous
//!   poles λ = ln(μ)·f_s;
//! - [`freq`]: the least-squares complex frequency method (LSCF, PolyMAX-style
//!   right matrix-fraction denominator in the z-domain) for the poles, then
//!   least-squares frequency-domain residues (LSFD) for the shapes.
//!
//! Each order's poles form the stabilisation diagram ([`StabilisationDiagram`]);
//! [`stabilise`] selects the physical poles: stable in frequency, damping and
//! shape across orders, positive damping, not noise. [`beats`] reads the beat
//! period and the energy exchange from the poles and, independently, from the
//! Hilbert envelope of the record.
//!
//! Units: a pole λ in rad/s (λ = −ζω ± iω√(1−ζ²) for a mode of undamped
//! angular frequency ω and damping ratio ζ); frequencies in Hz; shapes
//! complex, one component per channel, scaled so that the largest component
//! is 1 + 0i.

pub mod beats;
pub mod freq;
pub mod record;
pub mod stabilise;
pub mod time;

use crate::choice::Choice;
use crate::linalg::Complex64;
use serde::Serialize;

/// One pole of a fitted model: λ (rad/s) and its shape (one entry per channel
/// or output; may be empty for a method that yields none at this stage).
#[derive(Debug, Clone, PartialEq)]
pub struct Pole {
    /// The continuous-time pole λ, rad/s (upper half plane: Im λ > 0).
    pub lambda_rad_s: Complex64,
    /// The mode shape, one component per channel.
    pub shape: Vec<Complex64>,
}

impl Pole {
    /// The undamped natural frequency |λ|/2π, Hz.
    pub fn undamped_frequency_hz(&self) -> f64 {
        self.lambda_rad_s.norm() / std::f64::consts::TAU
    }

    /// The damped natural frequency Im λ / 2π, Hz.
    pub fn damped_frequency_hz(&self) -> f64 {
        self.lambda_rad_s.im / std::f64::consts::TAU
    }

    /// The damping ratio ζ = −Re λ / |λ| (negative for a growing pole).
    pub fn damping_ratio(&self) -> f64 {
        -self.lambda_rad_s.re / self.lambda_rad_s.norm()
    }
}

/// How a pole of the diagram compares with the poles one order below.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PoleStatus {
    /// No pole of the order below within the frequency tolerance.
    New,
    /// Stable in frequency only.
    Frequency,
    /// Stable in frequency and damping.
    FrequencyDamping,
    /// Stable in frequency and shape (MAC), not damping.
    FrequencyShape,
    /// Stable in frequency, damping and shape.
    Stable,
}

impl Choice for PoleStatus {
    const ALL: &'static [Self] = &[
        Self::New,
        Self::Frequency,
        Self::FrequencyDamping,
        Self::FrequencyShape,
        Self::Stable,
    ];
    fn name(self) -> &'static str {
        match self {
            Self::New => "new",
            Self::Frequency => "frequency",
            Self::FrequencyDamping => "frequency-damping",
            Self::FrequencyShape => "frequency-shape",
            Self::Stable => "stable",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Self::New => "no pole of the order below within the frequency tolerance",
            Self::Frequency => "stable in frequency only",
            Self::FrequencyDamping => "stable in frequency and damping",
            Self::FrequencyShape => "stable in frequency and shape (MAC)",
            Self::Stable => "stable in frequency, damping and shape",
        }
    }
}

/// The identification methods.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// Eigensystem Realization Algorithm (time record, free decay).
    Era,
    /// Covariance-driven stochastic subspace identification (time record, ambient).
    SsiCov,
    /// Least-squares complex frequency + LSFD residues (measured FRFs).
    Lscf,
}

impl Choice for Method {
    const ALL: &'static [Self] = &[Self::Era, Self::SsiCov, Self::Lscf];
    fn name(self) -> &'static str {
        match self {
            Self::Era => "era",
            Self::SsiCov => "ssi-cov",
            Self::Lscf => "lscf",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Self::Era => "Eigensystem Realization Algorithm: free-decay time records",
            Self::SsiCov => {
                "covariance-driven stochastic subspace identification: ambient time records"
            }
            Self::Lscf => {
                "least-squares complex frequency (PolyMAX-style) with LSFD residues: measured FRFs"
            }
        }
    }
}

/// One pole as drawn in the stabilisation diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiagramPole {
    /// Undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio (negative: growing, never physical).
    pub damping_ratio: f64,
    /// Against the order below.
    pub status: PoleStatus,
    /// Its shape (not serialised: the modes carry the selected ones).
    #[serde(skip)]
    pub shape: Vec<Complex64>,
}

impl DiagramPole {
    /// The pole as drawn: its undamped frequency, damping ratio and shape,
    /// status [`PoleStatus::New`] until [`stabilise::classify`] sets it.
    pub fn from_pole(pole: &Pole) -> Self {
        Self {
            frequency_hz: pole.undamped_frequency_hz(),
            damping_ratio: pole.damping_ratio(),
            status: PoleStatus::New,
            shape: pole.shape.clone(),
        }
    }
}

/// The poles of one model order.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrderPoles {
    /// The model order (the state dimension for ERA/SSI, the polynomial order for LSCF).
    pub order: usize,
    /// The poles with Im λ > 0, ascending in frequency.
    pub poles: Vec<DiagramPole>,
}

impl OrderPoles {
    /// The order's poles with Im λ > 0 (and a finite λ), ascending in
    /// frequency, each of status [`PoleStatus::New`].
    pub fn from_poles(order: usize, poles: &[Pole]) -> Self {
        let mut poles: Vec<DiagramPole> = poles
            .iter()
            .filter(|p| p.lambda_rad_s.im > 0.0 && p.lambda_rad_s.is_finite())
            .map(DiagramPole::from_pole)
            .collect();
        poles.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        Self { order, poles }
    }
}

/// The stabilisation diagram: each order's poles, in ascending order.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct StabilisationDiagram {
    /// One entry per model order fitted.
    pub orders: Vec<OrderPoles>,
}

/// Where an identified mode's uncertainty comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum UncertaintySource {
    /// The standard deviation across the stable orders of the diagram.
    AcrossOrders,
    /// A first-order variance estimate from the fit's residual.
    Variance,
    /// The first-order variance of the pole over independent blocks of the
    /// record (an infinitesimal jackknife, [`time::blocks`]) added in
    /// quadrature to the spread across orders.
    Blocks,
}

/// One standard deviation of an identified mode's frequency and damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Uncertainty {
    /// σ of the undamped natural frequency, Hz.
    pub frequency_hz: f64,
    /// σ of the damping ratio.
    pub damping_ratio: f64,
    /// How σ was estimated.
    pub source: UncertaintySource,
}

/// A physical mode selected from the diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IdentifiedMode {
    /// Undamped natural frequency |λ|/2π, Hz.
    pub undamped_frequency_hz: f64,
    /// Damped natural frequency Im λ/2π, Hz.
    pub damped_frequency_hz: f64,
    /// Damping ratio ζ = −Re λ/|λ|.
    pub damping_ratio: f64,
    /// Complex shape, one component per channel, largest component 1 + 0i;
    /// serialised as `[[re, im], …]`.
    #[serde(serialize_with = "complex_pairs")]
    pub shape: Vec<Complex64>,
    /// Modal phase collinearity in [0, 1] (1: a real, normal-mode shape).
    pub mpc: f64,
    /// One standard deviation of frequency and damping.
    pub uncertainty: Uncertainty,
    /// The number of orders in which the pole is stable.
    pub stable_orders: usize,
}

/// Serialises complex numbers as `[[re, im], …]`.
pub fn complex_pairs<S: serde::Serializer>(v: &[Complex64], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(v.len()))?;
    for z in v {
        seq.serialize_element(&[z.re, z.im])?;
    }
    seq.end()
}
