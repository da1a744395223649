//! Records synthesized from known modes, for the identification tests
//! (included by path by those files only, so the other test files do not
//! compile it): the closed-form free response of a damped modal sum, the
//! exactly sampled response of each mode to a white random force, seeded
//! Gaussian noise at a stated SNR.
#![allow(dead_code)]

use beatlab::facade::{Measurement, ModesOptions, Study, TimeRecord};
use std::f64::consts::TAU;

/// A seeded Gaussian source (splitmix64 + Box–Muller): no dependency, the
/// same numbers on every platform.
pub struct Gauss(pub u64);

impl Gauss {
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

/// A mode of the truth: frequency (Hz), damping ratio, real shape.
#[derive(Clone)]
pub struct Truth {
    pub f_hz: f64,
    pub zeta: f64,
    pub shape: Vec<f64>,
}

/// The free decay of the modal sum, amplitude 1 and phase 0.3·r per mode.
pub fn free_decay(modes: &[Truth], rate_hz: f64, samples: usize) -> Vec<f64> {
    let m = modes[0].shape.len();
    let mut data = vec![0.0; samples * m];
    for (r, mode) in modes.iter().enumerate() {
        let w = TAU * mode.f_hz;
        let wd = w * (1.0 - mode.zeta * mode.zeta).sqrt();
        for k in 0..samples {
            let t = k as f64 / rate_hz;
            let q = (-mode.zeta * w * t).exp() * (wd * t + 0.3 * r as f64).cos();
            for j in 0..m {
                data[k * m + j] += mode.shape[j] * q;
            }
        }
    }
    data
}

/// The response to a white force of unit variance per coordinate: each
/// modal coordinate an AR(2) process with the mode's exact discrete poles
/// e^{λ/f_s}, driven by φ_rᵀ F_k.
pub fn ambient(modes: &[Truth], rate_hz: f64, samples: usize, seed: u64) -> Vec<f64> {
    let m = modes[0].shape.len();
    let mut g = Gauss(seed);
    let mut q = vec![[0.0_f64; 2]; modes.len()];
    let coeff: Vec<(f64, f64)> = modes
        .iter()
        .map(|mode| {
            let w = TAU * mode.f_hz;
            let wd = w * (1.0 - mode.zeta * mode.zeta).sqrt();
            let decay = (-mode.zeta * w / rate_hz).exp();
            (2.0 * decay * (wd / rate_hz).cos(), -decay * decay)
        })
        .collect();
    let mut data = vec![0.0; samples * m];
    let mut force = vec![0.0; m];
    for k in 0..samples {
        force.iter_mut().for_each(|f| *f = g.normal());
        for (r, mode) in modes.iter().enumerate() {
            let e: f64 = mode.shape.iter().zip(&force).map(|(a, b)| a * b).sum();
            let next = coeff[r].0 * q[r][0] + coeff[r].1 * q[r][1] + e;
            q[r] = [next, q[r][0]];
            for j in 0..m {
                data[k * m + j] += mode.shape[j] * next;
            }
        }
    }
    data
}

/// Adds white noise of rms = rms(channel) · 10^(−snr/20) to each channel.
pub fn add_noise(data: &mut [f64], m: usize, snr_db: f64, seed: u64) {
    let mut g = Gauss(seed);
    let n = data.len() / m;
    for j in 0..m {
        let rms = (data.iter().skip(j).step_by(m).map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        let sigma = rms * 10f64.powf(-snr_db / 20.0);
        for k in 0..n {
            data[k * m + j] += sigma * g.normal();
        }
    }
}

pub fn record(data: Vec<f64>, m: usize, rate_hz: f64) -> Measurement {
    Measurement::Time(TimeRecord {
        rate_hz,
        channels: (1..=m).map(|j| format!("a{j}")).collect(),
        data,
    })
}

/// The model's undamped modes (frequency, unit shape) with the given ζ.
pub fn truth_of(study: &Study, zetas: &[f64]) -> Vec<Truth> {
    let modal = study.modes(&ModesOptions::default()).unwrap();
    modal
        .modes
        .iter()
        .zip(zetas)
        .map(|(mode, &zeta)| Truth {
            f_hz: mode.frequency_hz,
            zeta,
            shape: mode.shape_unit.clone(),
        })
        .collect()
}
