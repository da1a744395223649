//! Measurement-like records of a simulation: sensor channels (which
//! coordinates, and displacement, velocity or acceleration) with white
//! Gaussian noise at a given signal-to-noise ratio, reproducible from a seed.
//!
//! Channel j of sensor kind D/V/A on coordinate q is x_q, v_q or a_q of the
//! trajectory (m, m/s, m/s², or rad…), named by [`channel_name`]. With a
//! noise level SNR (dB), the channel's noise-free samples s_k (k < N) get
//!
//! ```text
//! y_k = s_k + σ_j·z_kj,   σ_j = RMS(s)·10^(−SNR/20),   RMS(s) = √(Σ s_k² / N)
//! z_kj = Φ⁻¹(u(seed, k·p + j))                      (p channels)
//! ```
//!
//! so that the SNR is defined on the channel's RMS over the whole record
//! (including its mean): SNR = 20·log₁₀(RMS(s)/σ). The deviates are standard
//! normal (Φ⁻¹ by AS 241 of a uniform u ∈ (0, 1) that is never 0 or 1) from
//! the counter-based SplitMix64 of [`crate::design::tolerance::random`]:
//! sample (k, j) is a function of (seed, k, j) alone, the same at any thread
//! count, and the crate's one generator. A channel whose noise-free signal
//! is zero stays zero. The realised SNR of N samples,
//! 20·log₁₀(RMS(s)/RMS(σz)), differs from the requested by
//! −10·log₁₀(Σz²/N), of standard deviation (10/ln 10)·√(2/N) dB (0.019 dB at
//! N = 10⁵); it is reported per channel ([`ChannelNoise`]).
//!
//! # Errors
//! [`IdentifyError::Sensor`]: a sensor that is not a coordinate, a sensor
//! given twice, a noise level that is not finite.

use crate::design::tolerance::random::{normal_quantile, uniform};
use crate::error::{IdentifyError, Result};
use crate::identify::record::TimeRecord;
use crate::response::Trajectory;
use rayon::prelude::*;

/// What a sensor measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SensorKind {
    /// Displacement x, m (or rad). The default.
    #[default]
    Displacement,
    /// Velocity v, m/s (or rad/s).
    Velocity,
    /// Acceleration a, m/s² (or rad/s²).
    Acceleration,
}

impl SensorKind {
    /// The name as written on the command line (`displacement`, …).
    pub fn name(self) -> &'static str {
        crate::choice::Choice::name(self)
    }
}

impl crate::choice::Choice for SensorKind {
    const ALL: &'static [Self] = &[Self::Displacement, Self::Velocity, Self::Acceleration];
    fn name(self) -> &'static str {
        match self {
            Self::Displacement => "displacement",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
        }
    }
    fn describe(self) -> &'static str {
        match self {
            Self::Displacement => "displacement, m (or rad): channels x1, x2, …",
            Self::Velocity => "velocity, m/s (or rad/s): channels v1, v2, …",
            Self::Acceleration => "acceleration, m/s² (or rad/s²): channels a1, a2, …",
        }
    }
}

/// The sensors and the noise of a measurement-like record. Every field has
/// a default ([`Default`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SensorOptions {
    /// The coordinates measured, in this order; default empty: every
    /// coordinate, in the model's order.
    pub sensors: Vec<String>,
    /// What they measure; default [`SensorKind::Displacement`].
    pub kind: SensorKind,
    /// The signal-to-noise ratio of every channel, dB (module docs); default
    /// `None`: no noise.
    pub noise_snr_db: Option<f64>,
    /// The noise's seed; default 0.
    pub seed: u64,
}

/// One channel's levels: the noise-free RMS, the noise's RMS and the SNR
/// they realise.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ChannelNoise {
    /// RMS of the noise-free samples (SI).
    pub signal_rms: f64,
    /// RMS of the added noise (0 without noise).
    pub noise_rms: f64,
    /// 20·log₁₀(signal_rms/noise_rms), dB; `None` without noise or for a
    /// zero channel.
    pub realised_snr_db: Option<f64>,
}

/// A measurement-like record and its channels' noise levels.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorRecord {
    /// The record (rate 1/Δt, the channels named by [`channel_name`]).
    pub record: TimeRecord,
    /// One entry per channel.
    pub noise: Vec<ChannelNoise>,
}

/// Velocity and acceleration names of coordinate `q`: `x1 → v1, a1` (the
/// leading `x` replaced), else `v_q`, `a_q`. The rule of every column of
/// velocities and accelerations.
pub fn derivative_names(q: &str) -> (String, String) {
    match q.strip_prefix('x') {
        Some(rest) if !rest.is_empty() => (format!("v{rest}"), format!("a{rest}")),
        _ => (format!("v_{q}"), format!("a_{q}")),
    }
}

/// The channel's name of a sensor of `kind` on coordinate `q`.
pub fn channel_name(kind: SensorKind, q: &str) -> String {
    match kind {
        SensorKind::Displacement => q.to_string(),
        SensorKind::Velocity => derivative_names(q).0,
        SensorKind::Acceleration => derivative_names(q).1,
    }
}

impl SensorOptions {
    /// The coordinates' indices of the sensors, checked, and the noise level.
    ///
    /// # Errors
    /// See the module documentation.
    pub fn check(&self, coordinates: &[String]) -> Result<Vec<usize>> {
        if let Some(snr) = self.noise_snr_db.filter(|s| !s.is_finite()) {
            return Err(IdentifyError::Sensor {
                option: "noise_snr_db",
                what: format!("noise_snr_db = {snr}"),
                problem: "the signal-to-noise ratio must be a finite number of dB",
                expected: "any finite dB, e.g. 40 (noise RMS 1 % of the signal's)".into(),
            }
            .into());
        }
        if self.sensors.is_empty() {
            return Ok((0..coordinates.len()).collect());
        }
        let mut at = Vec::with_capacity(self.sensors.len());
        for s in &self.sensors {
            let bad = |problem| IdentifyError::Sensor {
                option: "sensors",
                what: format!("sensor {s:?}"),
                problem,
                expected: coordinates.join(", "),
            };
            let j = coordinates
                .iter()
                .position(|q| q == s.trim())
                .ok_or_else(|| bad("not a coordinate of the model"))?;
            if at.contains(&j) {
                return Err(bad("given twice (each coordinate is one channel)").into());
            }
            at.push(j);
        }
        Ok(at)
    }

    /// The record of `trajectory` (coordinates `coordinates`) these sensors
    /// make (module docs).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn measure(&self, trajectory: &Trajectory, coordinates: &[String]) -> Result<SensorRecord> {
        let at = self.check(coordinates)?;
        let n = trajectory.grid.samples;
        let p = at.len();
        let column = |j: usize| -> &[f64] {
            match self.kind {
                SensorKind::Displacement => trajectory.x(j),
                SensorKind::Velocity => trajectory.v(j),
                SensorKind::Acceleration => trajectory.a(j),
            }
        };
        let clean: Vec<&[f64]> = at.iter().map(|&j| &column(j)[..n]).collect();
        let rms = |s: &[f64]| (s.iter().map(|v| v * v).sum::<f64>() / s.len().max(1) as f64).sqrt();
        let signal: Vec<f64> = clean.iter().map(|s| rms(s)).collect();
        let sigma: Vec<f64> = signal
            .iter()
            .map(|r| {
                self.noise_snr_db
                    .map_or(0.0, |db| r * 10f64.powf(-db / 20.0))
            })
            .collect();
        let mut data = vec![0.0; n * p];
        let seed = self.seed;
        data.par_chunks_mut(p.max(1))
            .enumerate()
            .for_each(|(k, row)| {
                for (j, y) in row.iter_mut().enumerate() {
                    let noise = if sigma[j] > 0.0 {
                        sigma[j] * normal_quantile(uniform(seed, (k * p + j) as u64))
                    } else {
                        0.0
                    };
                    *y = clean[j][k] + noise;
                }
            });
        let noise = (0..p)
            .map(|j| {
                let e: Vec<f64> = (0..n).map(|k| data[k * p + j] - clean[j][k]).collect();
                let noise_rms = rms(&e);
                ChannelNoise {
                    signal_rms: signal[j],
                    noise_rms,
                    realised_snr_db: (noise_rms > 0.0)
                        .then(|| 20.0 * (signal[j] / noise_rms).log10()),
                }
            })
            .collect();
        let record = TimeRecord {
            rate_hz: 1.0 / trajectory.grid.dt_s,
            channels: at
                .iter()
                .map(|&j| channel_name(self.kind, &coordinates[j]))
                .collect(),
            data,
        };
        Ok(SensorRecord { record, noise })
    }
}
