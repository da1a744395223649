//! The variance of LSCF modes (`identify::freq`, `UncertaintySource::
//! Variance`): over 30 seeds of complex Gaussian noise at 40 dB SNR on
//! exact FRFs (`Study::frf`) the normalised errors (f̂ − f)/σ_f and
//! (ζ̂ − ζ)/σ_ζ against the exact damped eigenvalues must look like a
//! standard normal — an RMS in [0.6, 1.6] and ≥ 85 % inside ±1.96 — which
//! a σ too small or too large fails: the diagram's across-orders spread
//! (`LscfFit::across_orders`, the uncertainty before) fails it on the same
//! fits. Plus the refined poles pinned (`refine`'s buffers, bench/README).

use crate::identify_freq::{exact, noisy, paper_receptance, Truth};
use beatlab::facade::{FrfKind, FrfRecord, Orders, Study, UncertaintySource};
use beatlab::identify::freq::{lscf, LscfOptions};
use beatlab::identify::Uncertainty;
use beatlab::model::Model;

/// The normalised errors of f and ζ (variance σ, then across-orders σ) of
/// every mode over `seeds`, each seed's modes matched one to one to
/// `truth` (same count, both ascending in frequency).
struct Errors {
    variance: (Vec<f64>, Vec<f64>),
    across_orders: (Vec<f64>, Vec<f64>),
}

fn normalised_errors(
    clean: &FrfRecord,
    truth: &[Truth],
    options: &LscfOptions,
    seeds: std::ops::Range<u64>,
    what: &str,
) -> Errors {
    let mut e = Errors {
        variance: (Vec::new(), Vec::new()),
        across_orders: (Vec::new(), Vec::new()),
    };
    for seed in seeds {
        let fit = lscf(&noisy(clean, 40.0, seed), options).unwrap();
        assert_eq!(fit.modes.len(), truth.len(), "{what} seed {seed}");
        assert_eq!(fit.across_orders.len(), truth.len());
        for ((t, m), spread) in truth.iter().zip(&fit.modes).zip(&fit.across_orders) {
            let f = t.lambda.norm() / std::f64::consts::TAU;
            let zeta = -t.lambda.re / t.lambda.norm();
            assert_eq!(m.uncertainty.source, UncertaintySource::Variance);
            assert_eq!(spread.source, UncertaintySource::AcrossOrders);
            let push = |to: &mut (Vec<f64>, Vec<f64>), u: &Uncertainty| {
                to.0.push((m.undamped_frequency_hz - f) / u.frequency_hz);
                to.1.push((m.damping_ratio - zeta) / u.damping_ratio);
            };
            push(&mut e.variance, &m.uncertainty);
            push(&mut e.across_orders, spread);
        }
    }
    e
}

/// (RMS, fraction inside ±1.96) of `e`.
fn moments(e: &[f64]) -> (f64, f64) {
    let rms = (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt();
    let inside = e.iter().filter(|x| x.abs() <= 1.96).count() as f64 / e.len() as f64;
    (rms, inside)
}

fn standard_normal_like(e: &[f64]) -> bool {
    let (rms, inside) = moments(e);
    (0.6..=1.6).contains(&rms) && inside >= 0.85
}

/// The variance σ passes, the across-orders σ fails (on f or ζ).
fn check(e: &Errors, what: &str) {
    for (errors, q) in [(&e.variance.0, "f"), (&e.variance.1, "ζ")] {
        let (rms, inside) = moments(errors);
        assert!(
            standard_normal_like(errors),
            "{what} {q}: rms {rms:.3}, {:.1} % inside ±1.96 of {}",
            100.0 * inside,
            errors.len()
        );
    }
    let (f, z) = (&e.across_orders.0, &e.across_orders.1);
    eprintln!(
        "{what}: (rms, inside) variance f {:?} ζ {:?}; across orders f {:?} ζ {:?}",
        moments(&e.variance.0),
        moments(&e.variance.1),
        moments(f),
        moments(z)
    );
    assert!(
        !(standard_normal_like(f) && standard_normal_like(z)),
        "{what}: the across-orders spread passes too (f {:?}, ζ {:?}): the test cannot tell",
        moments(f),
        moments(z)
    );
}

/// The paper's receptances x1→x1, x1→x2 (2 % Rayleigh), 600 lines over
/// 0.05–10 Hz, 30 seeds (measured: RMS 0.95 for f, 1.00 for ζ).
#[test]
fn paper_variance_matches_the_scatter_at_40_db() {
    let (clean, truth) = paper_receptance(600);
    let e = normalised_errors(&clean, &truth, &LscfOptions::default(), 100..130, "paper");
    check(&e, "paper");
}

/// bench/models/close-pairs.toml (pairs 1 % apart, ζ ≈ 1 %, non-classical
/// damping), x1 → x1, x4, x2 on 1500 lines over 0.1–12 Hz, 30 seeds
/// (measured: RMS 1.04 for f, 0.98 for ζ).
#[test]
fn close_pairs_variance_matches_the_scatter_at_40_db() {
    let study = Study::new(
        Model::from_toml(include_str!("../../../bench/models/close-pairs.toml")).unwrap(),
    );
    let (clean, truth) = exact(
        &study,
        "x1",
        &["x1", "x4", "x2"],
        FrfKind::Receptance,
        (0.1, 12.0, 1500),
    );
    assert_eq!(truth.len(), 6);
    let options = LscfOptions {
        orders: Orders {
            min: 2,
            max: 40,
            step: 2,
        },
        ..LscfOptions::default()
    };
    let e = normalised_errors(&clean, &truth, &options, 200..230, "close pairs");
    check(&e, "close pairs");
}

/// The refined poles and their σ on the two cases of
/// tests/identify_freq.rs (paper seed 1 on 2000 lines; close pairs seed 3
/// on 3000 lines × 6 outputs), as computed at 092076b (f, ζ: the refinement
/// before its buffers were reused; σ: the first version of variance.rs,
/// which formed J explicitly): the same to 1e-12 relative. f and ζ agree
/// with the exact modes only to ~1e-5 (the noise): this pins the arithmetic
/// of `refine`, not its accuracy (tests/identify_freq.rs does that).
#[test]
fn refined_poles_are_pinned() {
    // (f Hz, ζ, σ_f Hz, σ_ζ) per mode.
    const PAPER: [[f64; 4]; 2] = [
        [
            2.968523057642654,
            0.020010748340720842,
            1.9999966576460417e-5,
            6.6414637843665296e-6,
        ],
        [
            5.710792308768135,
            0.020007325331173994,
            3.573906208974223e-5,
            6.116884774416519e-6,
        ],
    ];
    const CLOSE: [[f64; 4]; 6] = [
        [
            2.239937382227899,
            0.012600110968267898,
            1.1874689625401716e-5,
            5.289977021440303e-6,
        ],
        [
            2.2620732119710696,
            0.012511768207172981,
            1.1994517341967218e-5,
            5.334836164661583e-6,
        ],
        [
            6.2765831988577405,
            0.00953718721896438,
            3.071156532546633e-5,
            4.903925779500186e-6,
        ],
        [
            6.337746320693636,
            0.009534529384515066,
            3.1394946600928445e-5,
            4.984406212502064e-6,
        ],
        [
            9.06921860393002,
            0.009969775636428627,
            0.00010610833972998925,
            1.1749252494728517e-5,
        ],
        [
            9.15915610985468,
            0.010030124679826266,
            0.00010960011389339619,
            1.2050832342264446e-5,
        ],
    ];
    let same = |fit: &beatlab::identify::freq::LscfFit, pinned: &[[f64; 4]], what: &str| {
        assert_eq!(fit.modes.len(), pinned.len(), "{what}");
        for (m, p) in fit.modes.iter().zip(pinned) {
            let got = [
                m.undamped_frequency_hz,
                m.damping_ratio,
                m.uncertainty.frequency_hz,
                m.uncertainty.damping_ratio,
            ];
            for (g, q) in got.iter().zip(p) {
                assert!((g - q).abs() <= 1e-12 * q.abs(), "{what}: {got:?} vs {p:?}");
            }
        }
    };
    let (clean, _) = paper_receptance(2000);
    let fit = lscf(&noisy(&clean, 40.0, 1), &LscfOptions::default()).unwrap();
    same(&fit, &PAPER, "paper");
    let study = Study::new(
        Model::from_toml(include_str!("../../../bench/models/close-pairs.toml")).unwrap(),
    );
    let (clean, _) = exact(
        &study,
        "x1",
        &["x1", "x2", "x3", "x4", "x5", "x6"],
        FrfKind::Receptance,
        (0.1, 15.0, 3000),
    );
    let fit = lscf(&noisy(&clean, 40.0, 3), &LscfOptions::default()).unwrap();
    same(&fit, &CLOSE, "close pairs");
}
