//! Time-domain identification (ERA, SSI-cov) and the stabilisation rules, on
//! records synthesized here from known models: the closed-form free response
//! of a damped modal sum y(t) = Σ_r a_r φ_r e^{−ζ_r ω_r t} cos(ω_dr t + θ_r)
//! (the paper's 2-DOF system, a 6-DOF chain with close modes), and the
//! exactly sampled response of each mode to a white random force (ambient).
//! The truth is the model's modes (the facade's `Study::modes`) and the
//! damping ratios put in; noise is seeded Gaussian at a stated SNR.

#[path = "common/records.rs"]
mod records;

use beatlab::error::{Error, IdentifyError};
use beatlab::facade::{identify, IdentifyOptions, Method, Orders, Study};
use beatlab::identify::stabilise::mac;
use beatlab::identify::IdentifiedMode;
use beatlab::linalg::Complex64;
use records::{add_noise, ambient, free_decay, record, truth_of, Gauss, Truth};
use std::f64::consts::TAU;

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
