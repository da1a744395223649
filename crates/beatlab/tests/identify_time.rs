//! Time-domain identification (ERA, SSI-cov) and the stabilisation rules, on
//! records synthesized here from known models: the closed-form free response
//! of a damped modal sum y(t) = Σ_r a_r φ_r e^{−ζ_r ω_r t} cos(ω_dr t + θ_r)
//! (the paper's 2-DOF system, a 6-DOF chain with close modes), and the
//! exactly sampled response of each mode to a white random force (ambient).
//! The truth is the model's modes (the facade's `Study::modes`) and the
//! damping ratios put in; noise is seeded Gaussian at a stated SNR.

use beatlab::error::{Error, IdentifyError};
use beatlab::facade::{
    identify, IdentifyOptions, Measurement, Method, ModesOptions, Orders, Study, TimeRecord,
};
use beatlab::identify::stabilise::mac;
use beatlab::identify::IdentifiedMode;
use beatlab::linalg::Complex64;
use std::f64::consts::TAU;

/// A seeded Gaussian source (splitmix64 + Box–Muller): no dependency, the
/// same numbers on every platform.
struct Gauss(u64);

impl Gauss {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

/// A mode of the truth: frequency (Hz), damping ratio, real shape.
#[derive(Clone)]
struct Truth {
    f_hz: f64,
    zeta: f64,
    shape: Vec<f64>,
}

/// The free decay of the modal sum, amplitude 1 and phase 0.3·r per mode.
fn free_decay(modes: &[Truth], rate_hz: f64, samples: usize) -> Vec<f64> {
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
fn ambient(modes: &[Truth], rate_hz: f64, samples: usize, seed: u64) -> Vec<f64> {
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
fn add_noise(data: &mut [f64], m: usize, snr_db: f64, seed: u64) {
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

fn record(data: Vec<f64>, m: usize, rate_hz: f64) -> Measurement {
    Measurement::Time(TimeRecord {
        rate_hz,
        channels: (1..=m).map(|j| format!("a{j}")).collect(),
        data,
    })
}

/// The model's undamped modes (frequency, unit shape) with the given ζ.
fn truth_of(study: &Study, zetas: &[f64]) -> Vec<Truth> {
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

/// Each true mode has an identified one within `df` (relative) in
/// frequency and `dz` in damping, with shape MAC ≥ 0.99; no extra mode.
fn assert_found(found: &[IdentifiedMode], truth: &[Truth], df: f64, dz: f64) {
    assert_eq!(
        found.len(),
        truth.len(),
        "found {:?}",
        found
            .iter()
            .map(|m| m.undamped_frequency_hz)
            .collect::<Vec<_>>()
    );
    for (t, f) in truth.iter().zip(found) {
        let ef = (f.undamped_frequency_hz - t.f_hz).abs() / t.f_hz;
        let ez = (f.damping_ratio - t.zeta).abs() / t.zeta;
        let shape: Vec<Complex64> = t.shape.iter().map(|&v| Complex64::new(v, 0.0)).collect();
        let m = mac(&shape, &f.shape);
        assert!(
            ef <= df,
            "f {} vs {}: {ef:e}",
            f.undamped_frequency_hz,
            t.f_hz
        );
        assert!(
            ez <= dz,
            "ζ {} vs {} at {} Hz: {ez:e}",
            f.damping_ratio,
            t.zeta,
            t.f_hz
        );
        assert!(m >= 0.99, "MAC {m} at {} Hz", t.f_hz);
        assert!(f.mpc >= 0.99, "MPC {} of a real shape", f.mpc);
        assert!(f.stable_orders >= 5);
    }
}

fn era_on(data: Vec<f64>, m: usize, rate_hz: f64) -> Vec<IdentifiedMode> {
    identify(&record(data, m, rate_hz), &IdentifyOptions::default())
        .unwrap()
        .modes
}

#[test]
fn era_paper_free_decay_at_40_db_within_a_tenth_percent_and_ten_percent_damping() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    let mut data = free_decay(&truth, rate, 8000);
    add_noise(&mut data, 2, 40.0, 1);
    assert_found(&era_on(data, 2, rate), &truth, 1e-3, 0.1);
}

#[test]
fn era_paper_at_60_and_20_db() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    for (snr, df, dz, seed) in [(60.0, 1e-4, 0.02, 2), (20.0, 1e-2, 0.5, 3)] {
        let mut data = free_decay(&truth, rate, 8000);
        add_noise(&mut data, 2, snr, seed);
        assert_found(&era_on(data, 2, rate), &truth, df, dz);
    }
}

/// Six masses 1 kg in a fixed–fixed line, springs 1000 N/m, the middle one
/// 20 N/m: two nearly uncoupled halves, three pairs of close modes.
const CHAIN6: &str = r#"
name = "chain6"
coordinates = ["x1", "x2", "x3", "x4", "x5", "x6"]
[parameters]
m = "1 kg"
k = "1000 N/m"
kc = "8 N/m"
[[inertia]]
value = "m"
velocity = { x1 = 1 }
[[inertia]]
value = "m"
velocity = { x2 = 1 }
[[inertia]]
value = "m"
velocity = { x3 = 1 }
[[inertia]]
value = "m"
velocity = { x4 = 1 }
[[inertia]]
value = "m"
velocity = { x5 = 1 }
[[inertia]]
value = "m"
velocity = { x6 = 1 }
[[spring]]
value = "k"
stretch = { x1 = 1 }
[[spring]]
value = "k"
stretch = { x1 = -1, x2 = 1 }
[[spring]]
value = "k"
stretch = { x2 = -1, x3 = 1 }
[[spring]]
value = "kc"
stretch = { x3 = -1, x4 = 1 }
[[spring]]
value = "k"
stretch = { x4 = -1, x5 = 1 }
[[spring]]
value = "k"
stretch = { x5 = -1, x6 = 1 }
[[spring]]
value = "k"
stretch = { x6 = -1 }
"#;

fn chain6() -> Study {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("chain6.toml");
    std::fs::write(&path, CHAIN6).unwrap();
    Study::load(path.to_str().unwrap()).unwrap()
}

#[test]
fn era_six_dof_chain_with_close_modes_and_damping_from_a_tenth_to_five_percent() {
    let truth = truth_of(&chain6(), &[0.001, 0.002, 0.005, 0.01, 0.02, 0.05]);
    // The pairs are close: within 3 % of each other.
    for p in truth.chunks(2) {
        assert!(
            (p[1].f_hz - p[0].f_hz) / p[0].f_hz < 0.03,
            "{} {}",
            p[0].f_hz,
            p[1].f_hz
        );
    }
    let rate = 20.0 * truth[5].f_hz;
    let mut data = free_decay(&truth, rate, 40_000);
    add_noise(&mut data, 6, 40.0, 4);
    assert_found(&era_on(data, 6, rate), &truth, 1e-3, 0.1);
}

#[test]
fn two_modes_in_less_than_one_beat_period_are_resolved_where_the_fft_cannot() {
    let truth = vec![
        Truth {
            f_hz: 10.0,
            zeta: 0.01,
            shape: vec![1.0, 1.0],
        },
        Truth {
            f_hz: 10.4,
            zeta: 0.01,
            shape: vec![1.0, -1.0],
        },
    ];
    let rate = 200.0;
    let samples = 400; // T = 2 s: |f2 − f1|·T = 0.8 < 1
    let t = samples as f64 / rate;
    assert!((truth[1].f_hz - truth[0].f_hz) * t < 1.0);
    let mut data = free_decay(&truth, rate, samples);
    add_noise(&mut data, 2, 40.0, 5);
    // The plain FFT of either channel (rectangular window, zero-padded to a
    // 0.00625 Hz grid from 9 to 11.5 Hz): its resolution 1/T = 0.5 Hz is
    // coarser than 0.4 Hz, so it shows one peak, or two peaks at least
    // 0.5 % off the modes (the sidelobes of each pull the other's peak).
    for j in 0..2 {
        let grid: Vec<f64> = (0..=400).map(|i| 9.0 + 2.5 * i as f64 / 400.0).collect();
        let spectrum: Vec<f64> = grid
            .iter()
            .map(|f| {
                let z: Complex64 = (0..samples)
                    .map(|k| Complex64::from_polar(data[k * 2 + j], -TAU * f * k as f64 / rate))
                    .sum();
                z.norm()
            })
            .collect();
        let top = spectrum.iter().cloned().fold(0.0, f64::max);
        let peaks: Vec<f64> = (1..spectrum.len() - 1)
            .filter(|&i| {
                spectrum[i] > spectrum[i - 1]
                    && spectrum[i] >= spectrum[i + 1]
                    && spectrum[i] > 0.1 * top
            })
            .map(|i| grid[i])
            .collect();
        let resolved = peaks.len() == 2
            && truth
                .iter()
                .zip(&peaks)
                .all(|(t, p)| (p - t.f_hz).abs() < 5e-3 * t.f_hz);
        assert!(!resolved, "channel {j}: the FFT resolved {peaks:?}");
    }
    let options = IdentifyOptions {
        orders: Orders::new(2, 20, 2).unwrap(),
        ..IdentifyOptions::default()
    };
    let found = identify(&record(data, 2, rate), &options).unwrap().modes;
    assert_found(&found, &truth, 1e-3, 0.1);
}

#[test]
fn ssi_cov_paper_ambient_under_random_force() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 20.0 * truth[1].f_hz;
    let mut data = ambient(&truth, rate, 200_000, 6);
    add_noise(&mut data, 2, 40.0, 7);
    let options = IdentifyOptions {
        method: Some(Method::SsiCov),
        ..IdentifyOptions::default()
    };
    let found = identify(&record(data, 2, rate), &options).unwrap().modes;
    assert_found(&found, &truth, 1e-3, 0.1);
}

#[test]
fn a_noise_only_record_has_no_physical_mode() {
    for (method, seed) in [(Method::Era, 8), (Method::SsiCov, 9)] {
        let mut g = Gauss(seed);
        let data: Vec<f64> = (0..2 * 20_000).map(|_| g.normal()).collect();
        let options = IdentifyOptions {
            method: Some(method),
            ..IdentifyOptions::default()
        };
        match identify(&record(data, 2, 100.0), &options) {
            Err(Error::Identify(IdentifyError::NoPhysicalMode { orders })) => assert!(orders > 0),
            other => panic!("{method:?}: {other:?}"),
        }
    }
}

#[test]
fn the_same_record_in_mm_and_in_m_gives_the_same_modes() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    let mut data = free_decay(&truth, rate, 8000);
    add_noise(&mut data, 2, 40.0, 10);
    let mm: Vec<f64> = data.iter().map(|v| v * 1000.0).collect();
    for method in [Method::Era, Method::SsiCov] {
        let options = IdentifyOptions {
            method: Some(method),
            ..IdentifyOptions::default()
        };
        let a = identify(&record(data.clone(), 2, rate), &options).unwrap();
        let b = identify(&record(mm.clone(), 2, rate), &options).unwrap();
        assert_eq!(a.modes.len(), b.modes.len());
        for (x, y) in a.modes.iter().zip(&b.modes) {
            let df = (x.undamped_frequency_hz - y.undamped_frequency_hz).abs();
            assert!(df <= 1e-9 * x.undamped_frequency_hz, "{method:?}: {df:e}");
            assert!((x.damping_ratio - y.damping_ratio).abs() <= 1e-7 * x.damping_ratio);
            assert!(mac(&x.shape, &y.shape) >= 1.0 - 1e-9);
            assert_eq!(x.stable_orders, y.stable_orders);
        }
    }
}

#[test]
fn options_that_do_not_fit_are_refused_with_their_value() {
    let e = Orders::new(4, 2, 2).unwrap_err();
    assert!(e.to_string().contains("max = 2"), "{e}");
    let data = vec![0.0; 2 * 50];
    let short = identify(&record(data, 2, 100.0), &IdentifyOptions::default()).unwrap_err();
    assert!(
        matches!(
            short,
            Error::Identify(IdentifyError::HankelTooShort { samples: 50, .. })
        ),
        "{short}"
    );
    let band = IdentifyOptions {
        band_hz: Some((5.0, 1.0)),
        ..IdentifyOptions::default()
    };
    let e = identify(&record(vec![0.0; 2000], 2, 100.0), &band).unwrap_err();
    assert!(e.to_string().contains("5:1 Hz"), "{e}");
    let lscf = IdentifyOptions {
        method: Some(Method::Lscf),
        ..IdentifyOptions::default()
    };
    let e = identify(&record(vec![0.0; 2000], 2, 100.0), &lscf).unwrap_err();
    assert!(e.to_string().contains("era, ssi-cov"), "{e}");
}
