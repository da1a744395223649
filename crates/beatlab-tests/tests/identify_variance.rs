//! The identified modes' uncertainties are honest: over many noise
//! realisations of records synthesized from known modes, the errors
//! (f̂ − f)/σ_f and (ζ̂ − ζ)/σ_ζ have an RMS near 1 and ±1.96σ holds the
//! truth about 95 % of the time (ERA on free decays, SSI-cov on ambient
//! records).

#[path = "common/records.rs"]
mod records;

use beatlab::facade::{identify, IdentifyOptions, Method, Study};
use beatlab::identify::{IdentifiedMode, UncertaintySource};
use records::{add_noise, ambient, free_decay, record, truth_of, Truth};

/// The normalised errors of each true mode over `runs` seeds.
fn normalised_errors(
    truth: &[Truth],
    runs: u64,
    method: Method,
    make: impl Fn(u64) -> Vec<f64>,
    rate: f64,
) -> (Vec<f64>, Vec<f64>) {
    let (mut ef, mut ez) = (Vec::new(), Vec::new());
    for seed in 0..runs {
        let data = make(seed);
        let options = IdentifyOptions {
            method: Some(method),
            ..Default::default()
        };
        let found: Vec<IdentifiedMode> =
            identify(&record(data, truth[0].shape.len(), rate), &options)
                .unwrap()
                .modes;
        // Each true mode's nearest identified one (an extra noise mode is
        // the selection's concern, tests/identify_stabilise.rs).
        for t in truth {
            let m = found
                .iter()
                .min_by(|a, b| {
                    (a.undamped_frequency_hz - t.f_hz)
                        .abs()
                        .total_cmp(&(b.undamped_frequency_hz - t.f_hz).abs())
                })
                .unwrap();
            assert!(
                (m.undamped_frequency_hz - t.f_hz).abs() < 1e-2 * t.f_hz,
                "seed {seed}"
            );
            assert_ne!(m.uncertainty.source, UncertaintySource::AcrossOrders);
            ef.push((m.undamped_frequency_hz - t.f_hz) / m.uncertainty.frequency_hz);
            ez.push((m.damping_ratio - t.zeta) / m.uncertainty.damping_ratio);
        }
    }
    (ef, ez)
}

/// RMS in [0.6, 1.6] and ≥ 85 % inside ±1.96.
fn assert_calibrated(e: &[f64], what: &str) {
    let rms = (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt();
    let inside = e.iter().filter(|x| x.abs() <= 1.96).count() as f64 / e.len() as f64;
    let mean = e.iter().sum::<f64>() / e.len() as f64;
    eprintln!("{what}: rms {rms:.3}, mean {mean:.3}, inside ±1.96σ {inside:.3}");
    assert!(
        (0.6..=1.6).contains(&rms),
        "{what}: RMS of (x̂ − x)/σ = {rms}"
    );
    assert!(inside >= 0.85, "{what}: {inside} inside ±1.96σ");
}

#[test]
fn era_free_decay_sigma_is_calibrated_at_40_db() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    let (ef, ez) = normalised_errors(
        &truth,
        24,
        Method::Era,
        |seed| {
            let mut data = free_decay(&truth, rate, 8000);
            add_noise(&mut data, 2, 40.0, 100 + seed);
            data
        },
        rate,
    );
    assert_calibrated(&ef, "ERA f");
    assert_calibrated(&ez, "ERA ζ");
}

#[test]
fn ssi_cov_ambient_sigma_is_calibrated_at_40_db() {
    let truth = truth_of(&Study::load("paper").unwrap(), &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    let (ef, ez) = normalised_errors(
        &truth,
        24,
        Method::SsiCov,
        |seed| {
            let mut data = ambient(&truth, rate, 100_000, 7 + seed);
            add_noise(&mut data, 2, 40.0, 1000 + seed);
            data
        },
        rate,
    );
    assert_calibrated(&ef, "SSI-cov f");
    assert_calibrated(&ez, "SSI-cov ζ");
}

/// The updated stiffnesses' 95 % intervals hold the truth: the paper's
/// model with c1 × 1.07 and c2 × 0.94 released from x1 = 1 (free decay at
/// 40 dB, 16 seeds), identified by ERA, the paper's model updated on the
/// two frequencies (shapes excluded: their σ is a user's guess, not a
/// measurement).
#[test]
fn updated_intervals_hold_the_truth_at_40_db() {
    use beatlab::facade::{ShapeRows, UpdateOptions};
    use beatlab::model::Model;
    let mut m = Model::load("paper").unwrap();
    let v = m.parameter_values();
    for (name, scale) in [("c1", 1.07), ("c2", 0.94)] {
        let i = m.parameter_index(name).unwrap();
        m.set_parameter(name, v[i] * scale).unwrap();
    }
    let want = m.parameter_values();
    let index = |name: &str| m.parameter_index(name).unwrap();
    let truth_study = Study::new(m.clone());
    let truth = truth_of(&truth_study, &[0.01, 0.02]);
    let rate = 40.0 * truth[1].f_hz;
    let model = Study::load("paper").unwrap();
    let options = UpdateOptions {
        vary: vec!["c1=100:5000".into(), "c2=100:5000".into()],
        shapes: ShapeRows::Excluded,
        ..UpdateOptions::default()
    };
    let mut z = Vec::new();
    for seed in 0..16 {
        let mut data = free_decay(&truth, rate, 8000);
        add_noise(&mut data, 2, 40.0, 500 + seed);
        let mut rec = record(data, 2, rate);
        if let beatlab::facade::Measurement::Time(t) = &mut rec {
            t.channels = vec!["x1".into(), "x2".into()];
        }
        let id = identify(&rec, &IdentifyOptions::default()).unwrap();
        let r = model.update(&id, &options).unwrap();
        for p in &r.parameters {
            let truth = want[index(&p.parameter)];
            z.push((p.updated_si - truth) / p.sigma_si.unwrap());
        }
    }
    // Measured: RMS 0.50, all 32 inside: wider than the frequencies' own
    // calibration (RMS 0.92 here) would give, never narrower. The check is
    // that they are not too narrow (the across-orders σ of the last
    // session made them ~100× so).
    let rms = (z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64).sqrt();
    let inside = z.iter().filter(|x| x.abs() <= 1.96).count() as f64 / z.len() as f64;
    assert!(
        rms <= 1.6 && inside >= 0.85,
        "RMS {rms}, inside {inside}: {z:?}"
    );
}
