//! `simulate`'s measurement-like record (issue 30): sensor channels are the
//! trajectory's columns, the noise is white Gaussian at the requested SNR
//! on each channel's RMS, reproducible from its seed.
//!
//! Statistics at N = 10⁵ samples of z ~ N(0, 1): Σz²/N has standard
//! deviation √(2/N), so the realised SNR −10·log₁₀(Σz²/N) dB off the
//! requested has σ = (10/ln 10)·√(2/N) = 0.0194 dB; the mean of z has
//! σ = 1/√N, the correlation of two independent channels 1/√N, the fraction
//! of |z| > 2 (0.0455) the binomial √(0.0455·0.9545/N). Each is asserted
//! within 5σ (a false failure once in 1.7 million runs).

use beatlab::facade::{SensorKind, SensorOptions, SimulateOptions, SimulationResult, Study};
use beatlab::model::Model;

// Two unit masses, 100 N/m to the ground each, 10 N/m between, undamped
// (the facade tests' model): the beat keeps both channels' RMS steady over
// the record.
use crate::unit::facade_test_models::PAIR;

fn run(sensors: SensorOptions, duration_s: f64) -> SimulationResult {
    let study = Study::new(Model::from_toml(PAIR).unwrap());
    study
        .simulate(&SimulateOptions {
            duration_s,
            dt_s: 1e-3,
            sensors: Some(sensors),
            ..SimulateOptions::new(vec![0.01, 0.0])
        })
        .unwrap()
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (mut s, mut n) = (0.0, 0usize);
    for x in v {
        s += x * x;
        n += 1;
    }
    (s / n as f64).sqrt()
}

#[test]
fn sensors_without_noise_are_the_trajectory_columns() {
    let sim = run(
        SensorOptions {
            sensors: vec!["x2".into(), "x1".into()],
            kind: SensorKind::Acceleration,
            ..SensorOptions::default()
        },
        1.0,
    );
    let m = sim.measurement.expect("asked for");
    let r = &m.record;
    assert_eq!(r.channels, ["a2", "a1"]);
    assert_eq!(r.rate_hz, 1e3);
    assert_eq!(r.samples(), 1001);
    assert_eq!(r.channel(0), sim.trajectory.a(1));
    assert_eq!(r.channel(1), sim.trajectory.a(0));
    assert!(m
        .noise
        .iter()
        .all(|n| n.noise_rms == 0.0 && n.realised_snr_db.is_none()));
    // Every coordinate by default, displacement by default.
    let all = run(SensorOptions::default(), 1.0).measurement.unwrap();
    assert_eq!(all.record.channels, ["x1", "x2"]);
    assert_eq!(all.record.channel(1), sim.trajectory.x(1));
}

#[test]
fn the_realised_snr_is_the_requested_one_at_1e5_samples() {
    let snr = 40.0;
    let sim = run(
        SensorOptions {
            kind: SensorKind::Velocity,
            noise_snr_db: Some(snr),
            seed: 7,
            ..SensorOptions::default()
        },
        100.0,
    );
    let m = sim.measurement.as_ref().unwrap();
    let n = m.record.samples();
    assert_eq!(n, 100_001);
    let sigma_db = 10.0 / std::f64::consts::LN_10 * (2.0 / n as f64).sqrt();
    let mut z = Vec::new();
    for j in 0..2 {
        let clean = sim.trajectory.v(j);
        let noise: Vec<f64> = m
            .record
            .channel(j)
            .iter()
            .zip(clean)
            .map(|(y, s)| y - s)
            .collect();
        let realised = 20.0 * (rms(clean.iter().copied()) / rms(noise.iter().copied())).log10();
        assert!(
            (realised - snr).abs() < 5.0 * sigma_db,
            "channel {j}: {realised} dB"
        );
        // The reported level is the one measured here.
        let reported = m.noise[j].realised_snr_db.unwrap();
        assert!(
            (reported - realised).abs() < 1e-9,
            "{reported} vs {realised}"
        );
        // σ = RMS(s)·10^(−SNR/20): the standardised noise z = n/σ.
        let sigma = rms(clean.iter().copied()) * 10f64.powf(-snr / 20.0);
        z.push(noise.iter().map(|e| e / sigma).collect::<Vec<f64>>());
    }
    let nf = n as f64;
    for zj in &z {
        let mean = zj.iter().sum::<f64>() / nf;
        assert!(mean.abs() < 5.0 / nf.sqrt(), "mean {mean}");
        let p = 0.045_500_263_896_358_4; // P(|z| > 2)
        let tail = zj.iter().filter(|v| v.abs() > 2.0).count() as f64 / nf;
        assert!(
            (tail - p).abs() < 5.0 * (p * (1.0 - p) / nf).sqrt(),
            "tail {tail}"
        );
    }
    let corr = z[0].iter().zip(&z[1]).map(|(a, b)| a * b).sum::<f64>() / nf;
    assert!(corr.abs() < 5.0 / nf.sqrt(), "correlation {corr}");
    // White: the lag-1 autocorrelation is within 5/√N of 0 too.
    let lag = z[0].windows(2).map(|w| w[0] * w[1]).sum::<f64>() / nf;
    assert!(lag.abs() < 5.0 / nf.sqrt(), "lag-1 {lag}");
}

#[test]
fn the_same_seed_gives_the_same_noise_and_another_seed_another() {
    let with = |seed| {
        run(
            SensorOptions {
                noise_snr_db: Some(20.0),
                seed,
                ..SensorOptions::default()
            },
            0.5,
        )
        .measurement
        .unwrap()
        .record
    };
    let (a, b, c) = (with(1), with(1), with(2));
    assert_eq!(a.data, b.data);
    assert!(a.data.iter().zip(&c.data).all(|(x, y)| x != y));
}

#[test]
fn bad_sensors_are_refused_before_the_run() {
    let study = Study::new(Model::from_toml(PAIR).unwrap());
    let err = |sensors: SensorOptions| {
        let e = study
            .simulate(&SimulateOptions {
                sensors: Some(sensors),
                ..SimulateOptions::new(vec![0.01, 0.0])
            })
            .unwrap_err();
        // The cause under OptionError::Invalid { option: "sensors" }.
        let beatlab::Error::Options(beatlab::error::OptionError::Invalid { option, cause }) = e
        else {
            panic!("{e}")
        };
        assert_eq!(option, "sensors");
        cause.to_string()
    };
    assert_eq!(
        err(SensorOptions {
            sensors: vec!["x3".into()],
            ..SensorOptions::default()
        }),
        "sensor \"x3\": not a coordinate of the model; allowed: x1, x2"
    );
    assert_eq!(
        err(SensorOptions {
            sensors: vec!["x1".into(), "x1".into()],
            ..SensorOptions::default()
        }),
        "sensor \"x1\": given twice (each coordinate is one channel); allowed: x1, x2"
    );
    assert!(err(SensorOptions {
        noise_snr_db: Some(f64::NAN),
        ..SensorOptions::default()
    })
    .starts_with("noise_snr_db = NaN: the signal-to-noise ratio must be a finite number of dB"));
}
