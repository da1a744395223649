//! Beats, comparison and model updating of identified modes (issue 30
//! items 4 and 5): against the model's own exact modes, a perturbed model's
//! exact modes, closed-form two-mode records and the `transfer` target.

use beatlab::facade::{
    preset_source, IdentifiedMode, IdentifyResult, Method, ModelSource, ModesOptions, ShapeRows,
    SimulateOptions, Study, TimeRecord, Uncertainty, UncertaintySource, UpdateOptions,
};
use beatlab::identify::beats::{
    analytic_envelope, beat_report, envelope_beat, pole_beat, EnvelopeState, ExchangeState,
};
use beatlab::linalg::Complex64;
use beatlab::model::Model;
use std::f64::consts::TAU;

/// The exact undamped modes of `study` as identified modes, each with
/// frequency σ = `sigma_relative`·f.
fn own_modes(study: &Study, sigma_relative: f64) -> IdentifyResult {
    let modal = study.modes(&ModesOptions::default()).unwrap();
    let modes = modal
        .modes
        .iter()
        .map(|m| {
            let top = m
                .shape_unit
                .iter()
                .copied()
                .max_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap();
            IdentifiedMode {
                undamped_frequency_hz: m.frequency_hz,
                damped_frequency_hz: m.frequency_hz,
                damping_ratio: 0.0,
                shape: m
                    .shape_unit
                    .iter()
                    .map(|x| Complex64::new(x / top, 0.0))
                    .collect(),
                mpc: 1.0,
                uncertainty: Uncertainty {
                    frequency_hz: sigma_relative * m.frequency_hz,
                    damping_ratio: 0.0,
                    source: UncertaintySource::Variance,
                },
                stable_orders: 1,
            }
        })
        .collect();
    IdentifyResult::from_modes(Method::Era, modes, modal.coordinates.clone())
}

#[test]
fn comparison_with_the_models_own_modes_is_the_identity() {
    for source in ["paper", "chain"] {
        let study = Study::load(source).unwrap();
        let id = own_modes(&study, 1e-3);
        let c = study.compare(&id).unwrap();
        let n = id.modes.len();
        assert_eq!(c.pairs.len(), n);
        for (k, p) in c.pairs.iter().enumerate() {
            assert_eq!((p.model_mode, p.identified_mode), (k + 1, k + 1));
            assert!(
                (c.mac[k][k] - 1.0).abs() <= 4.0 * n as f64 * f64::EPSILON,
                "{source}: MAC[{k}][{k}] = {}",
                c.mac[k][k]
            );
            assert_eq!(p.frequency_error_relative, 0.0);
        }
        // T_b from the poles (1/|f₂ − f₁|) against the model's (2π/(ω₂ − ω₁)
        // from its eigenvalues).
        let tb = pole_beat(&id.modes).unwrap().beat_period_s.unwrap();
        let model = c.model_beat_period_s.unwrap();
        assert!(
            (tb / model - 1.0).abs() < 1e-12,
            "{source}: {tb} vs {model}"
        );
    }
}

#[test]
fn the_papers_model_beat_period_is_its_printed_value() {
    let study = Study::load("paper").unwrap();
    let id = own_modes(&study, 1e-3);
    let tb = pole_beat(&id.modes).unwrap().beat_period_s.unwrap();
    // docs/PAPER.md: T_b = 0.364657914 s.
    assert!((tb - 0.364_657_914).abs() < 1e-9, "{tb}");
}

#[test]
fn channels_that_name_no_coordinate_are_refused_by_name() {
    let study = Study::load("paper").unwrap();
    let mut id = own_modes(&study, 1e-3);
    id.channels = vec!["a".into(), "b".into()];
    let e = study.compare(&id).unwrap_err().to_string();
    assert!(e.contains("a, b") && e.contains("x1, x2"), "{e}");
}

/// The paper model with c1 and c2 scaled.
fn perturbed(scale_c1: f64, scale_c2: f64) -> Study {
    let mut m = Model::load("paper").unwrap();
    let v = m.parameter_values();
    let (i1, i2) = (
        m.parameter_index("c1").unwrap(),
        m.parameter_index("c2").unwrap(),
    );
    m.set_parameter("c1", v[i1] * scale_c1).unwrap();
    m.set_parameter("c2", v[i2] * scale_c2).unwrap();
    Study::new(m)
}

fn options(sigma_shape: f64) -> UpdateOptions {
    UpdateOptions {
        vary: vec!["c1=100:5000".into(), "c2=100:5000".into()],
        shapes: ShapeRows::Included { sigma: sigma_shape },
        source: Some(ModelSource {
            text: preset_source("paper").unwrap().to_string(),
            base: None,
        }),
        ..UpdateOptions::default()
    }
}

#[test]
fn updating_recovers_perturbed_stiffnesses_and_intervals_scale_with_sigma() {
    let truth = perturbed(1.07, 0.94);
    let model = Study::load("paper").unwrap();
    let values = truth.model().parameter_values();
    let want = |name: &str| values[truth.model().parameter_index(name).unwrap()];
    let mut widths = Vec::new();
    for k in [1.0, 10.0] {
        let id = own_modes(&truth, 1e-4 * k);
        let r = model.update(&id, &options(1e-3 * k)).unwrap();
        for p in &r.parameters {
            let rel = p.updated_si / want(&p.parameter) - 1.0;
            assert!(
                rel.abs() < 1e-8,
                "{}: {} ({rel})",
                p.parameter,
                p.updated_si
            );
            let [lo, hi] = p.interval_95_si.unwrap();
            assert!(lo < p.updated_si && p.updated_si < hi);
        }
        // After: the frequencies to rounding; 1 − MAC at its rounding
        // floor (a few ε), whatever σ_shape divides it by.
        for m in &r.after.modes {
            assert!(m.normalized_residual.abs() < 1e-6, "{m:?}");
            assert!((1.0 - m.mac).abs() <= 8.0 * f64::EPSILON, "{m:?}");
        }
        assert!(r.before.chi_square > 1.0, "{}", r.before.chi_square);
        widths.push(
            r.parameters
                .iter()
                .map(|p| p.sigma_si.unwrap())
                .collect::<Vec<_>>(),
        );
        // The written model reads back with the updated values.
        let text = r.model_text.unwrap();
        let back = Model::from_toml_in(&text, "paper", None).unwrap();
        for p in &r.parameters {
            let v = back.parameter_values()[back.parameter_index(&p.parameter).unwrap()];
            assert!((v / p.updated_si - 1.0).abs() < 1e-14);
        }
    }
    // C_u = (JᵀW²J)⁻¹ with W ∝ 1/σ: σ(p) ∝ σ at the same solution.
    for (a, b) in widths[0].iter().zip(&widths[1]) {
        assert!((b / a / 10.0 - 1.0).abs() < 1e-6, "{a} → {b}");
    }
}

#[test]
fn updating_on_frequencies_alone_recovers_the_same_values() {
    let truth = perturbed(0.9, 1.12);
    let model = Study::load("paper").unwrap();
    let id = own_modes(&truth, 1e-4);
    let r = model
        .update(
            &id,
            &UpdateOptions {
                shapes: ShapeRows::Excluded,
                ..options(1e-3)
            },
        )
        .unwrap();
    let values = truth.model().parameter_values();
    for p in &r.parameters {
        let want = values[truth.model().parameter_index(&p.parameter).unwrap()];
        assert!((p.updated_si / want - 1.0).abs() < 1e-8, "{p:?}");
    }
}

/// x(t) = cos ω₁t + cos ω₂t (and a second channel cos ω₁t − 0.5 cos ω₂t).
fn two_tones(f1: f64, f2: f64, rate: f64, samples: usize) -> TimeRecord {
    let mut data = Vec::with_capacity(2 * samples);
    for k in 0..samples {
        let t = k as f64 / rate;
        let (a, b) = ((TAU * f1 * t).cos(), (TAU * f2 * t).cos());
        data.push(a + b);
        data.push(a - 0.5 * b);
    }
    TimeRecord {
        rate_hz: rate,
        channels: vec!["x1".into(), "x2".into()],
        data,
    }
}

#[test]
fn hilbert_envelope_of_a_periodic_two_tone_record_is_its_closed_form() {
    // 10 and 11 Hz over 10 s: whole periods of both, so the FFT's Hilbert
    // transform is exact: a(t) = 2|cos(π(f₂ − f₁)t)|.
    let (rate, n) = (1000.0, 10_000);
    let rec = two_tones(10.0, 11.0, rate, n);
    let x: Vec<f64> = (0..n).map(|k| rec.data[2 * k]).collect();
    let a = analytic_envelope(&x);
    for (k, v) in a.iter().enumerate() {
        let closed = 2.0 * (std::f64::consts::PI * k as f64 / rate).cos().abs();
        assert!((v - closed).abs() < 1e-10, "sample {k}: {v} vs {closed}");
    }
}

#[test]
fn envelope_beat_period_is_within_its_stated_resolution() {
    // Not whole periods: 10.3 and 11.17 Hz over 7.3 s (6.35 beats).
    let (f1, f2, rate) = (10.3, 11.17, 800.0);
    let n = (7.3 * rate) as usize;
    let rec = two_tones(f1, f2, rate, n);
    let env: Vec<Vec<f64>> = (0..2)
        .map(|j| analytic_envelope(&(0..n).map(|k| rec.data[2 * k + j]).collect::<Vec<_>>()))
        .collect();
    let beat = envelope_beat(&rec.channels, &env, rate);
    let tb = 1.0 / (f2 - f1);
    let got = beat.beat_period_s.unwrap();
    let resolution = beat.beat_period_resolution_s.unwrap();
    assert!((beat.frequency_resolution_hz - rate / n as f64).abs() < 1e-12);
    assert!(
        (got - tb).abs() <= resolution,
        "{got} vs {tb} ± {resolution}"
    );
    // Equal amplitudes beat fully: channel x1 is the one read.
    assert_eq!(beat.channel, Some(0));
}

#[test]
fn a_record_shorter_than_two_beats_has_no_envelope_period() {
    let (rate, n) = (800.0, 1200); // 1.5 s, 1.3 beats of 0.87 Hz
    let rec = two_tones(10.3, 11.17, rate, n);
    let env: Vec<Vec<f64>> = (0..2)
        .map(|j| analytic_envelope(&(0..n).map(|k| rec.data[2 * k + j]).collect::<Vec<_>>()))
        .collect();
    let beat = envelope_beat(&rec.channels, &env, rate);
    assert_eq!(beat.beat_period_s, None);
    assert!(beat
        .channels
        .iter()
        .all(|c| c.state == EnvelopeState::ShorterThanTwoBeats));
}

#[test]
fn measured_exchange_of_the_papers_release_is_its_transfer_target() {
    // The transfer target's values (tests/design_responses.rs, METHODS):
    // τ(x1→x2) = 0.0390055…, τ(x2→x1) = 0.9969276….
    let study = Study::load("paper").unwrap();
    let id = own_modes(&study, 1e-4);
    let tb = pole_beat(&id.modes).unwrap().beat_period_s.unwrap();
    for (x0, source, target, expected) in [
        ([1.0, 0.0], "x1", "x2", 0.039_005_500_196_883_52),
        ([0.0, 1.0], "x2", "x1", 0.996_927_614_599_976_5),
    ] {
        let sim = study
            .simulate(&SimulateOptions {
                duration_s: 12.0 * tb,
                dt_s: 5e-4,
                ..SimulateOptions::new(x0.to_vec())
            })
            .unwrap();
        let (x1, x2) = (sim.trajectory.x(0), sim.trajectory.x(1));
        let record = TimeRecord {
            rate_hz: 2000.0,
            channels: vec!["x1".into(), "x2".into()],
            data: x1.iter().zip(x2).flat_map(|(a, b)| [*a, *b]).collect(),
        };
        let mut with_beats = id.clone();
        with_beats.beats = beat_report(&record, &id.modes);
        let report = with_beats.beats.as_ref().unwrap();
        assert_eq!(report.exchange.state, ExchangeState::Measured);
        let c = study.compare(&with_beats).unwrap();
        let e = c
            .exchange
            .iter()
            .find(|e| e.source == source && e.target == target)
            .unwrap();
        let model = e.model_fraction.unwrap();
        assert!((model / expected - 1.0).abs() < 1e-9, "{model}");
        assert!(
            // scipy.signal.hilbert on the closed-form release, the same
            // window: 7.5e-6 relative.
            (e.measured_fraction / expected - 1.0).abs() < 1e-4,
            "{source}→{target}: {} vs {expected}",
            e.measured_fraction
        );
    }
}

/// The free decay of `study` (modal damping ratios `zeta`) from x(0) = e_s,
/// in closed form: x(t) = Σ_i φ_i (φ_iᵀ M e_s) e^{−ζ_i ω_i t} cos(ω_di t).
fn damped_release(study: &Study, zeta: &[f64], s: usize, rate: f64, n: usize) -> TimeRecord {
    let modal = study.modes(&ModesOptions::default()).unwrap();
    let dense = modal.dense().unwrap();
    let dof = modal.coordinates.len();
    let mut data = vec![0.0; n * dof];
    for (m, z) in modal.modes.iter().zip(zeta) {
        let phi = &m.shape_mass_normalized;
        let q: f64 = (0..dof).map(|j| dense.mass_matrix[(s, j)] * phi[j]).sum();
        let (w, wd) = (m.omega_rad_s, m.omega_rad_s * (1.0 - z * z).sqrt());
        for k in 0..n {
            let t = k as f64 / rate;
            let a = q * (-z * w * t).exp() * (wd * t).cos();
            for j in 0..dof {
                data[k * dof + j] += phi[j] * a;
            }
        }
    }
    TimeRecord {
        rate_hz: rate,
        channels: modal.coordinates.clone(),
        data,
    }
}

/// Seeded Gaussian noise at `snr_db` of the record's RMS (xorshift64*,
/// Box–Muller).
fn add_noise(data: &mut [f64], snr_db: f64) {
    let rms = (data.iter().map(|x| x * x).sum::<f64>() / data.len() as f64).sqrt();
    let sigma = rms * 10f64.powf(-snr_db / 20.0);
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut uniform = || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        ((state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    for x in data.iter_mut() {
        let (u, v) = (uniform(), uniform());
        *x += sigma * (-2.0 * u.ln()).sqrt() * (TAU * v).cos();
    }
}

#[test]
fn identify_fills_the_beats_and_the_update_recovers_the_stiffnesses_of_a_60_db_record() {
    use beatlab::facade::{identify, IdentifyOptions, Measurement};
    let truth = perturbed(1.05, 0.97);
    let zeta = [0.01, 0.02];
    let f2 = truth.modes(&ModesOptions::default()).unwrap().modes[1].frequency_hz;
    let mut record = damped_release(&truth, &zeta, 0, 40.0 * f2, 8000);
    add_noise(&mut record.data, 60.0);
    let id = identify(&Measurement::Time(record), &IdentifyOptions::default()).unwrap();
    let beats = id.beats.as_ref().expect("two channels, two modes");
    // The damped beat 1/|f_d2 − f_d1| of the truth.
    let f: Vec<f64> = truth
        .modes(&ModesOptions::default())
        .unwrap()
        .modes
        .iter()
        .zip(&zeta)
        .map(|(m, z)| m.frequency_hz * (1.0 - z * z).sqrt())
        .collect();
    let tb = 1.0 / (f[1] - f[0]);
    let poles = beats.poles.beat_period_s.unwrap();
    assert!((poles / tb - 1.0).abs() < 1e-3, "poles {poles} vs {tb}");
    assert_eq!(beats.agreement, beatlab::identify::beats::Agreement::Within);
    let envelope = beats.envelope.beat_period_s.unwrap();
    let resolution = beats.envelope.beat_period_resolution_s.unwrap();
    assert!(
        (envelope - tb).abs() <= resolution,
        "envelope {envelope} vs {tb} ± {resolution}"
    );
    let r = Study::load("paper")
        .unwrap()
        .update(&id, &options(0.01))
        .unwrap();
    let values = truth.model().parameter_values();
    for p in &r.parameters {
        let want = values[truth.model().parameter_index(&p.parameter).unwrap()];
        assert!(
            (p.updated_si / want - 1.0).abs() < 1e-3,
            "{}: {} vs {want}, σ {:?}",
            p.parameter,
            p.updated_si,
            p.sigma_si
        );
    }
}

#[test]
fn without_a_model_the_exchange_is_a_named_ratio_and_the_drop_a_fraction() {
    // The paper's undamped release of x2: x_j(t) = Σ_i φ_ij (φ_iᵀ M e_2)
    // cos ω_i t (φ_i mass-normalised), so x2's envelope swings between
    // |c₁ − c₂| and c₁ + c₂, c_i = φ_i2 (φ_iᵀ M e_2): over a beat its
    // squared envelope drops by 1 − ((c₁ − c₂)/(c₁ + c₂))² = 4c₁c₂/(c₁ + c₂)².
    let study = Study::load("paper").unwrap();
    let id = own_modes(&study, 1e-4);
    let tb = pole_beat(&id.modes).unwrap().beat_period_s.unwrap();
    let modal = study.modes(&ModesOptions::default()).unwrap();
    let mass = modal.dense().unwrap().mass_matrix.to_rows();
    let c: Vec<f64> = modal
        .modes
        .iter()
        .map(|m| {
            let phi = &m.shape_mass_normalized;
            phi[1] * (phi[0] * mass[0][1] + phi[1] * mass[1][1])
        })
        .collect();
    let drop = 4.0 * c[0] * c[1] / (c[0] + c[1]).powi(2);
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: 12.0 * tb,
            dt_s: 5e-4,
            ..SimulateOptions::new(vec![0.0, 1.0])
        })
        .unwrap();
    let (x1, x2) = (sim.trajectory.x(0), sim.trajectory.x(1));
    let record = TimeRecord {
        rate_hz: 2000.0,
        channels: vec!["x1".into(), "x2".into()],
        data: x1.iter().zip(x2).flat_map(|(a, b)| [*a, *b]).collect(),
    };
    // The pair whose source is x2, from a record's beat report.
    let from_x2 = |r: &TimeRecord| {
        let report = beat_report(r, &id.modes).unwrap();
        report
            .exchange
            .pairs
            .into_iter()
            .find(|e| e.source == "x2")
            .unwrap()
    };
    let e = from_x2(&record);
    assert!(
        (e.source_drop - drop).abs() < 1e-4,
        "{} vs {drop}",
        e.source_drop
    );
    // The ratio of squared envelopes is not bounded: scaled channels scale it
    // (x1 in mm: ×10⁶), the drop does not move.
    let mut mm = record.clone();
    mm.data.iter_mut().step_by(2).for_each(|v| *v *= 1e3);
    let f = from_x2(&mm);
    assert!((f.squared_envelope_ratio / (1e6 * e.squared_envelope_ratio) - 1.0).abs() < 1e-9);
    assert!(f.squared_envelope_ratio > 1.0);
    assert_eq!(f.source_drop, e.source_drop);
}

#[test]
fn the_source_drop_is_in_zero_one_on_noisy_records() {
    use beatlab::facade::{identify, IdentifyOptions, Measurement, SensorOptions};
    let study =
        Study::new(Model::from_toml(include_str!("../../../models/paper-damped.toml")).unwrap());
    for (seed, snr, x0) in [
        (1, 20.0, [0.01, 0.0]),
        (2, 40.0, [0.0, 0.01]),
        (3, 10.0, [0.01, -0.005]),
    ] {
        let sim = study
            .simulate(&SimulateOptions {
                duration_s: 4.0,
                dt_s: 0.005,
                sensors: Some(SensorOptions {
                    noise_snr_db: Some(snr),
                    seed,
                    ..SensorOptions::default()
                }),
                ..SimulateOptions::new(x0.to_vec())
            })
            .unwrap();
        let record = Measurement::Time(sim.measurement.unwrap().record);
        let found = identify(&record, &IdentifyOptions::default()).unwrap();
        let exchange = &found.beats.as_ref().unwrap().exchange;
        assert_eq!(exchange.state, ExchangeState::Measured);
        for e in &exchange.pairs {
            assert!((0.0..=1.0).contains(&e.source_drop), "seed {seed}: {e:?}");
        }
    }
}
