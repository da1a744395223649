//! The stabilisation rules ([`beatlab::identify::stabilise`]) on hand-made
//! diagrams and shapes: MAC and MPC against their closed forms, the status of
//! each pole against the order below, and the selection of a pole repeated
//! across orders as one mode (its median and spread) while wandering poles
//! give none.

use beatlab::error::IdentifyError;
use beatlab::identify::stabilise::{mac, mpc, stabilise, ModeSelection};
use beatlab::identify::{OrderPoles, Pole, PoleStatus, StabilisationDiagram};
use beatlab::linalg::Complex64;
use std::f64::consts::TAU;

#[test]
fn mac_and_mpc_closed_forms() {
    let c = |re: f64, im: f64| Complex64::new(re, im);
    let a = vec![c(1.0, 0.0), c(-0.5, 0.0)];
    let rotated: Vec<Complex64> = a.iter().map(|z| z * c(0.0, 3.0)).collect();
    assert!((mac(&a, &rotated) - 1.0).abs() < 1e-15);
    assert!(mac(&a, &[c(0.5, 0.0), c(1.0, 0.0)]).abs() < 1e-15);
    assert!((mpc(&rotated) - 1.0).abs() < 1e-15);
    // 90° apart: no collinearity.
    assert!(mpc(&[c(1.0, 0.0), c(0.0, 1.0)]).abs() < 1e-15);
    // [1, e^{iθ}]: S_xx = 1 + cos²θ, S_yy = sin²θ, S_xy = sinθcosθ → MPC = cos²θ.
    let th: f64 = 0.4;
    let v = [c(1.0, 0.0), c(th.cos(), th.sin())];
    assert!((mpc(&v) - th.cos().powi(2)).abs() < 1e-14);
}

fn pole(f_hz: f64, zeta: f64, shape: &[f64]) -> Pole {
    let w = TAU * f_hz;
    Pole {
        lambda_rad_s: Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt()),
        shape: shape.iter().map(|&v| Complex64::new(v, 0.0)).collect(),
    }
}

#[test]
fn a_pole_repeated_across_orders_is_one_mode_and_wandering_poles_none() {
    // Orders 2…20: a mode at 5 Hz (ζ 2 %, a tiny drift), and a pole that
    // moves by 3 % per order.
    let mut d = StabilisationDiagram {
        orders: (1..=10)
            .map(|k| {
                let drift = 1.0 + 1e-4 * k as f64;
                let poles = [
                    pole(5.0 * drift, 0.02 * drift, &[1.0, 0.5]),
                    pole(20.0 * 1.03f64.powi(k), 0.01, &[1.0, -1.0]),
                ];
                OrderPoles::from_poles(2 * k as usize, &poles)
            })
            .collect(),
    };
    let modes = stabilise(&mut d, &ModeSelection::default()).unwrap();
    assert_eq!(modes.len(), 1);
    let m = &modes[0];
    // Orders 2…10 are stable against the one below: 9 poles, median the 5th.
    assert_eq!(m.stable_orders, 9);
    assert!((m.undamped_frequency_hz - 5.0 * (1.0 + 6e-4)).abs() < 1e-12);
    assert!(m.uncertainty.frequency_hz > 0.0);
    assert_eq!(d.orders[0].poles[0].status, PoleStatus::New);
    assert_eq!(d.orders[1].poles[0].status, PoleStatus::Stable);
    assert_eq!(d.orders[1].poles[1].status, PoleStatus::New);
    // Without the 5 Hz pole: no physical mode.
    for o in &mut d.orders {
        o.poles.retain(|p| p.frequency_hz > 10.0);
    }
    assert!(matches!(
        stabilise(&mut d, &ModeSelection::default()),
        Err(IdentifyError::NoPhysicalMode { orders: 10 })
    ));
}

/// `beatlab simulate models/paper-damped.toml --duration D --dt 0.005
/// --sensors x1,x2 --noise-snr-db SNR --seed S` (x1(0) = 1 cm), identified
/// by ERA with the default options.
fn paper_damped_era(duration_s: f64, snr_db: f64, seed: u64) -> Vec<f64> {
    use beatlab::facade::{
        identify, IdentifyOptions, Measurement, SensorOptions, SimulateOptions, Study,
    };
    use beatlab::model::Model;
    let study =
        Study::new(Model::from_toml(include_str!("../../../models/paper-damped.toml")).unwrap());
    let sim = study
        .simulate(&SimulateOptions {
            duration_s,
            dt_s: 0.005,
            sensors: Some(SensorOptions {
                sensors: vec!["x1".into(), "x2".into()],
                noise_snr_db: Some(snr_db),
                seed,
                ..SensorOptions::default()
            }),
            ..SimulateOptions::new(vec![0.01, 0.0])
        })
        .unwrap();
    let record = Measurement::Time(sim.measurement.unwrap().record);
    let found = identify(&record, &IdentifyOptions::default()).unwrap();
    found
        .modes
        .iter()
        .map(|m| m.undamped_frequency_hz)
        .collect()
}

#[test]
fn noise_poles_of_short_paper_records_are_not_modes() {
    // Before the contribution rule each of these gave a third (and fourth)
    // "physical" mode at 52–92 Hz (5–7 stable orders, MPC ≥ 0.98, ζ 0.3–2 %):
    // the largest periodogram lines of the noise, the same at every SNR (the
    // seed fixes the noise's shape). The modes are f = 2.96852, 5.71082 Hz.
    for (duration, seed) in [(2.0, 4), (1.0, 8), (1.0, 7), (8.0, 7), (3.0, 1)] {
        for snr in [20.0, 40.0, 60.0] {
            let f = paper_damped_era(duration, snr, seed);
            assert_eq!(f.len(), 2, "{duration} s, {snr} dB, seed {seed}: {f:?}");
            for (found, truth) in f.iter().zip([2.96852322, 5.71081938]) {
                assert!((found / truth - 1.0).abs() < 1e-2, "{found} vs {truth}");
            }
        }
    }
}

#[test]
fn a_real_mode_30_db_below_the_strongest_is_kept_at_60_db() {
    use beatlab::facade::{identify, IdentifyOptions, Measurement, TimeRecord};
    use beatlab::identify::stabilise::contributions;
    // Two modes (4 Hz ζ 1 %, 9 Hz ζ 2 %), the second 30 dB weaker
    // (amplitude 10^(−30/20)), on two channels at 100 Hz for 4 s, noise at
    // 60 dB of each channel's RMS (a deterministic splitmix64 Gaussian).
    let rate = 100.0;
    let n = 400;
    let modes = [
        (4.0, 0.01, 1.0, [1.0, 0.6]),
        (9.0, 0.02, 10f64.powf(-1.5), [0.5, -1.0]),
    ];
    let mut data = vec![0.0; 2 * n];
    for (f, z, a, shape) in modes {
        let w = TAU * f;
        for k in 0..n {
            let t = k as f64 / rate;
            let q = a * (-z * w * t).exp() * (w * (1.0 - z * z).sqrt() * t).cos();
            data[2 * k] += shape[0] * q;
            data[2 * k + 1] += shape[1] * q;
        }
    }
    let mut state = 11u64;
    let mut uniform = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut x = state;
        x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((x ^ (x >> 31)) >> 11) as f64 / (1u64 << 53) as f64 + 0.5 / (1u64 << 53) as f64
    };
    for j in 0..2 {
        let rms = (data.iter().skip(j).step_by(2).map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        for k in 0..n {
            let g = (-2.0 * uniform().ln()).sqrt() * (TAU * uniform()).cos();
            data[2 * k + j] += rms * 1e-3 * g;
        }
    }
    let record = TimeRecord {
        rate_hz: rate,
        channels: vec!["a1".into(), "a2".into()],
        data,
    };
    let found = identify(
        &Measurement::Time(record.clone()),
        &IdentifyOptions::default(),
    )
    .unwrap();
    let f: Vec<f64> = found
        .modes
        .iter()
        .map(|m| m.undamped_frequency_hz)
        .collect();
    assert_eq!(f.len(), 2, "{f:?}");
    assert!(
        (f[0] / 4.0 - 1.0).abs() < 1e-3 && (f[1] / 9.0 - 1.0).abs() < 1e-3,
        "{f:?}"
    );
    // Its contribution, W/(2m), far above the 20 dB rule.
    let w = contributions(&record, &found.modes).unwrap();
    assert!(10.0 * (w[1] / 4.0).log10() > 40.0, "{w:?}");
}

#[test]
fn contribution_of_a_mode_absent_from_white_noise_is_chi_square() {
    use beatlab::identify::record::TimeRecord;
    use beatlab::identify::stabilise::contributions;
    use beatlab::identify::{IdentifiedMode, Uncertainty, UncertaintySource};
    // W_q of a fixed pole in white noise is χ² with 2m degrees of freedom:
    // over 200 records of N = 2000 samples, m = 2, the mean of W/(2m) is 1
    // within 5 standard errors (σ(χ²_4/4) = √(2/4), /√200).
    let mode = |f: f64, z: f64| IdentifiedMode {
        undamped_frequency_hz: f,
        damped_frequency_hz: f * (1.0 - z * z).sqrt(),
        damping_ratio: z,
        shape: vec![],
        mpc: 1.0,
        uncertainty: Uncertainty {
            frequency_hz: 0.0,
            damping_ratio: 0.0,
            source: UncertaintySource::AcrossOrders,
        },
        stable_orders: 5,
    };
    let modes = [mode(7.0, 0.01), mode(23.0, 0.002)];
    let mut state = 3u64;
    let mut normal = || {
        let mut u = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut x = state;
            x = (x ^ (x >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            x = (x ^ (x >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (((x ^ (x >> 31)) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let (a, b) = (u(), u());
        (-2.0 * a.ln()).sqrt() * (TAU * b).cos()
    };
    let runs = 200;
    let mut mean = [0.0; 2];
    for _ in 0..runs {
        let record = TimeRecord {
            rate_hz: 100.0,
            channels: vec!["a".into(), "b".into()],
            data: (0..4000).map(|_| normal()).collect(),
        };
        let w = contributions(&record, &modes).unwrap();
        for q in 0..2 {
            mean[q] += w[q] / 4.0 / runs as f64;
        }
    }
    let se = (2.0f64 / 4.0).sqrt() / (runs as f64).sqrt();
    for m in mean {
        assert!((m - 1.0).abs() < 5.0 * se, "{mean:?}");
    }
}
