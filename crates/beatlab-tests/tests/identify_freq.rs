//! LSCF + LSFD (`beatlab::identify::freq`, issue 30 item 3) on FRFs the
//! library computes exactly (`Study::frf`) for damped models, with seeded
//! complex Gaussian noise at 40 dB SNR: every damped mode of the model
//! (its exact eigenvalue λ of (λ²M + λC + K)φ = 0, from `Study::modes`)
//! found with the frequency within 0.1 % and the damping ratio within 10 %,
//! the shape with MAC > 0.99 against the exact one (the undamped shape for
//! classical damping, the complex damped shape otherwise), and the
//! synthesized FRFs within a small relative error of the exact,
//! noise-free ones. Plus: close modes, the three kinds, the band, the scale
//! invariance, the errors.

use beatlab::facade::{
    identify, Frequencies, FrfKind, FrfOptions, FrfRecord, IdentifyOptions, Measurement, Method,
    ModesOptions, Spacing, Study,
};
use beatlab::identify::stabilise::mac;
use beatlab::linalg::Complex64;
use beatlab::model::Model;

/// A seeded complex Gaussian sequence (xorshift64*, Box–Muller).
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// E|z|² = 1.
    fn complex(&mut self) -> Complex64 {
        let (u, v) = (self.uniform(), self.uniform());
        let r = (-u.ln()).sqrt();
        Complex64::from_polar(r, std::f64::consts::TAU * v)
    }
}

/// One mode of the truth: λ (rad/s) and its shape at the outputs.
pub(crate) struct Truth {
    pub(crate) lambda: Complex64,
    pub(crate) shape: Vec<Complex64>,
}

/// The exact FRF of `study` from `input` to `outputs` on `count` lines from
/// `f0` to `f1` Hz, and the exact damped modes with their shapes there.
pub(crate) fn exact(
    study: &Study,
    input: &str,
    outputs: &[&str],
    kind: FrfKind,
    (f0, f1, count): (f64, f64, usize),
) -> (FrfRecord, Vec<Truth>) {
    let names: Vec<String> = outputs.iter().map(|s| s.to_string()).collect();
    let mut o = FrfOptions::new(
        input,
        &names,
        Frequencies::Range {
            start_hz: f0,
            stop_hz: f1,
            count,
            spacing: Spacing::Linear,
        },
    );
    o.kind = kind;
    let frf = study.frf(&o).unwrap();
    let n = names.len();
    let mut values = vec![Complex64::new(0.0, 0.0); count * n];
    for (j, row) in frf.values.iter().enumerate() {
        for (k, z) in row.iter().enumerate() {
            values[k * n + j] = Complex64::new(z.re, z.im);
        }
    }
    let modes = study.modes(&ModesOptions::default()).unwrap();
    let coords = &modes.coordinates;
    let at: Vec<usize> = outputs
        .iter()
        .map(|s| coords.iter().position(|c| c == s).unwrap())
        .collect();
    let damped = modes.dense().unwrap().damped.clone().unwrap();
    let truth = damped
        .numbered()
        .map(|d| {
            let lambda = Complex64::new(d.eigenvalue_complex[0], d.eigenvalue_complex[1]);
            let shape = match (&d.shape_complex, d.undamped_mode) {
                (Some(c), _) => at
                    .iter()
                    .map(|&i| Complex64::new(c[i][0], c[i][1]))
                    .collect(),
                (None, Some(u)) => at
                    .iter()
                    .map(|&i| Complex64::new(modes.modes[u - 1].shape_unit[i], 0.0))
                    .collect(),
                (None, None) => panic!("a numbered damped mode without a shape"),
            };
            Truth { lambda, shape }
        })
        .collect();
    let record = FrfRecord {
        frequencies_hz: frf.frequencies_hz.clone(),
        outputs: names,
        kind,
        values,
    };
    (record, truth)
}

/// `record` with complex Gaussian noise of `snr_db` per output (noise rms
/// = the output's rms · 10^(−snr/20)), seeded.
pub(crate) fn noisy(record: &FrfRecord, snr_db: f64, seed: u64) -> FrfRecord {
    let n = record.outputs.len();
    let lines = record.frequencies_hz.len();
    let mut noise = Noise(seed);
    let mut out = record.clone();
    for o in 0..n {
        let rms = ((0..lines)
            .map(|k| record.values[k * n + o].norm_sqr())
            .sum::<f64>()
            / lines as f64)
            .sqrt();
        let sigma = rms * 10f64.powf(-snr_db / 20.0);
        for k in 0..lines {
            out.values[k * n + o] += noise.complex() * sigma;
        }
    }
    out
}

/// Identifies `measured` and checks every true mode against its match:
/// frequency 0.1 %, damping 10 %, MAC 0.99; the synthesized FRF against
/// `clean` within `fit_tol` (relative 2-norm over all lines and outputs).
fn check(measured: &FrfRecord, clean: &FrfRecord, truth: &[Truth], fit_tol: f64, what: &str) {
    check_with(
        measured,
        clean,
        truth,
        fit_tol,
        what,
        &IdentifyOptions::default(),
    );
}

fn check_with(
    measured: &FrfRecord,
    clean: &FrfRecord,
    truth: &[Truth],
    fit_tol: f64,
    what: &str,
    options: &IdentifyOptions,
) {
    let r = identify(&Measurement::Frf(measured.clone()), options).unwrap();
    assert_eq!(r.method, Method::Lscf);
    assert_eq!(r.modes.len(), truth.len(), "{what}: modes {:?}", r.modes);
    for (t, m) in truth.iter().zip(&r.modes) {
        let f = t.lambda.norm() / std::f64::consts::TAU;
        let zeta = -t.lambda.re / t.lambda.norm();
        let df = (m.undamped_frequency_hz - f).abs() / f;
        let dz = (m.damping_ratio - zeta).abs() / zeta;
        let mc = mac(&m.shape, &t.shape);
        assert!(
            df < 1e-3,
            "{what}: f {} vs {f} ({df:.2e})",
            m.undamped_frequency_hz
        );
        assert!(
            dz < 0.1,
            "{what}: ζ {} vs {zeta} ({dz:.2e})",
            m.damping_ratio
        );
        assert!(mc > 0.99, "{what}: MAC {mc} at {f} Hz");
        let big = m.shape.iter().map(|z| z.norm()).fold(0.0, f64::max);
        assert!((big - 1.0).abs() < 1e-12, "{what}: shape not normalised");
    }
    let s = r.synthesized.as_ref().unwrap();
    assert_eq!(s.frequencies_hz, clean.frequencies_hz);
    let err: f64 = s
        .values
        .iter()
        .zip(&clean.values)
        .map(|(a, b)| (a - b).norm_sqr())
        .sum();
    let tot: f64 = clean.values.iter().map(|b| b.norm_sqr()).sum();
    let rel = (err / tot).sqrt();
    assert!(rel < fit_tol, "{what}: synthesized FRF error {rel:.2e}");
}

/// A chain of `n` masses (kg) on springs (N/m): `k[0]` to the wall, `k[i]`
/// between x_i and x_{i+1}, the last of `k` (if `k.len() > n`) to the far wall.
fn chain(masses: &[f64], k: &[f64], extra: &str) -> Study {
    let n = masses.len();
    let mut t = String::from("coordinates = [");
    t += &(1..=n)
        .map(|i| format!("\"x{i}\""))
        .collect::<Vec<_>>()
        .join(", ");
    t += "]\n";
    t += extra;
    for (i, m) in masses.iter().enumerate() {
        t += &format!(
            "[[inertia]]\nvalue = \"{m} kg\"\nvelocity = {{ x{} = 1 }}\n",
            i + 1
        );
    }
    for (i, kv) in k.iter().enumerate() {
        let stretch = match i {
            0 => "x1 = 1".to_string(),
            _ if i < n => format!("x{} = 1, x{} = -1", i, i + 1),
            _ => format!("x{n} = 1"),
        };
        t += &format!("[[spring]]\nvalue = \"{kv} N/m\"\nstretch = {{ {stretch} }}\n");
    }
    Study::new(Model::from_toml(&t).unwrap())
}

/// The receptances x1→x1 and x1→x2 of models/paper-damped.toml on `count`
/// lines over 0.05–10 Hz, with its exact damped modes.
pub(crate) fn paper_receptance(count: usize) -> (FrfRecord, Vec<Truth>) {
    let study =
        Study::new(Model::from_toml(include_str!("../../../models/paper-damped.toml")).unwrap());
    exact(
        &study,
        "x1",
        &["x1", "x2"],
        FrfKind::Receptance,
        (0.05, 10.0, count),
    )
}

#[test]
fn paper_with_rayleigh_damping_at_40_db() {
    let (clean, truth) = paper_receptance(2000);
    assert_eq!(truth.len(), 2);
    check(&noisy(&clean, 40.0, 1), &clean, &truth, 5e-3, "paper");
}

#[test]
fn five_mass_chain_accelerance_at_40_db() {
    let study = chain(
        &[1.0; 5],
        &[100.0; 6],
        "rayleigh = { zeta = [0.01, 0.03], at_hz = [0.5, 3] }\n",
    );
    let (clean, truth) = exact(
        &study,
        "x1",
        &["x1", "x2", "x3", "x4", "x5"],
        FrfKind::Accelerance,
        (0.05, 4.0, 2000),
    );
    assert_eq!(truth.len(), 5);
    check(
        &noisy(&clean, 40.0, 2),
        &clean,
        &truth,
        5e-3,
        "chain accelerance",
    );
}

/// bench/models/close-pairs.toml: two identical 3-mass chains coupled so
/// that each mode splits into a pair about 1 % apart, with half-power
/// bands (ζ ≈ 1 %: 2 % wide) that overlap; a damper on x1 alone makes the
/// damping non-classical (complex shapes).
#[test]
fn close_modes_non_classical_six_dof_at_40_db() {
    let study = Study::new(
        Model::from_toml(include_str!("../../../bench/models/close-pairs.toml")).unwrap(),
    );
    let (clean, truth) = exact(
        &study,
        "x1",
        &["x1", "x2", "x3", "x4", "x5", "x6"],
        FrfKind::Receptance,
        (0.1, 15.0, 3000),
    );
    assert_eq!(truth.len(), 6);
    let gaps: Vec<f64> = truth
        .windows(2)
        .map(|w| (w[1].lambda.norm() - w[0].lambda.norm()) / w[1].lambda.norm())
        .collect();
    assert!(
        gaps.iter().step_by(2).all(|&g| g > 0.005 && g < 0.015),
        "pairs not 1 % apart: {gaps:?}"
    );
    check(&noisy(&clean, 40.0, 3), &clean, &truth, 5e-3, "close modes");
}

#[test]
fn ten_mass_chain_mobility_at_40_db() {
    let m = [1.0, 1.2, 0.8, 1.0, 1.5, 1.0, 0.9, 1.1, 1.0, 1.3];
    let study = chain(
        &m,
        &[500.0; 11],
        "rayleigh = { zeta = [0.02, 0.02], at_hz = [1, 6] }\n",
    );
    let outs = ["x1", "x3", "x5", "x7", "x8", "x10"];
    let (clean, truth) = exact(&study, "x1", &outs, FrfKind::Mobility, (0.05, 8.0, 3000));
    assert_eq!(truth.len(), 10);
    // Ten modes in the band: orders to 60 (each mode stable over enough of them).
    let options = IdentifyOptions {
        orders: beatlab::facade::Orders {
            min: 2,
            max: 60,
            step: 2,
        },
        ..IdentifyOptions::default()
    };
    check_with(
        &noisy(&clean, 40.0, 4),
        &clean,
        &truth,
        5e-3,
        "ten masses",
        &options,
    );
}

/// The paper's FRFs in m/N and the same FRFs in µm/N (× 1e6): the same
/// poles, damping and shapes to rounding (every weight and tolerance is
/// relative), and synthesized FRFs scaled by exactly the same factor.
#[test]
fn scale_invariance_si_and_micrometres() {
    let (clean, _) = paper_receptance(2000);
    let si = noisy(&clean, 40.0, 5);
    let mut micro = si.clone();
    for v in &mut micro.values {
        *v *= 1e6;
    }
    assert!(si.values[0].norm() < 1e-3, "receptance is ~1e-4 m/N here");
    let o = IdentifyOptions::default();
    let a = identify(&Measurement::Frf(si), &o).unwrap();
    let b = identify(&Measurement::Frf(micro), &o).unwrap();
    assert_eq!(a.modes.len(), b.modes.len());
    for (x, y) in a.modes.iter().zip(&b.modes) {
        let rel = |p: f64, q: f64| (p - q).abs() / p.abs();
        assert!(rel(x.undamped_frequency_hz, y.undamped_frequency_hz) < 1e-9);
        assert!(rel(x.damping_ratio, y.damping_ratio) < 1e-7);
        assert!(1.0 - mac(&x.shape, &y.shape) < 1e-12);
    }
    let (sa, sb) = (a.synthesized.unwrap(), b.synthesized.unwrap());
    let err: f64 = sa
        .values
        .iter()
        .zip(&sb.values)
        .map(|(p, q)| (p * 1e6 - q).norm_sqr())
        .sum();
    let tot: f64 = sb.values.iter().map(|q| q.norm_sqr()).sum();
    assert!((err / tot).sqrt() < 1e-9, "synthesized FRFs scale by 1e6");
    assert_eq!(a.diagram.orders.len(), b.diagram.orders.len());
}

/// A band around the paper's first mode only (2–4 Hz): one mode found, the
/// synthesized FRF on exactly the band's lines.
#[test]
fn band_keeps_its_lines_and_poles() {
    let (clean, truth) = paper_receptance(2000);
    let options = IdentifyOptions {
        band_hz: Some((2.0, 4.0)),
        orders: beatlab::facade::Orders {
            min: 2,
            max: 20,
            step: 2,
        },
        ..IdentifyOptions::default()
    };
    let r = identify(&Measurement::Frf(noisy(&clean, 40.0, 6)), &options).unwrap();
    assert_eq!(r.modes.len(), 1, "{:?}", r.modes);
    let f = truth[0].lambda.norm() / std::f64::consts::TAU;
    assert!((r.modes[0].undamped_frequency_hz - f).abs() < 1e-3 * f);
    let s = r.synthesized.unwrap();
    let inside: Vec<f64> = clean
        .frequencies_hz
        .iter()
        .copied()
        .filter(|f| (2.0..=4.0).contains(f))
        .collect();
    assert_eq!(s.frequencies_hz, inside);
    for o in &r.diagram.orders {
        assert!(o
            .poles
            .iter()
            .all(|p| (2.0..=4.0).contains(&p.frequency_hz)));
    }
}

/// The JSON of the result names its units: `synthesized.values_si` with
/// `unit` = "m/N" for receptance, one `[re, im]` per output per line.
#[test]
fn synthesized_json_has_units() {
    let (clean, _) = paper_receptance(400);
    let r = identify(
        &Measurement::Frf(clean.clone()),
        &IdentifyOptions::default(),
    )
    .unwrap();
    let j = serde_json::to_value(&r).unwrap();
    let s = &j["synthesized"];
    assert_eq!(s["unit"], "m/N");
    assert_eq!(s["kind"], "receptance");
    assert_eq!(s["frequencies_hz"].as_array().unwrap().len(), 400);
    assert_eq!(s["values_si"][0].as_array().unwrap().len(), 2);
    assert_eq!(s["values_si"][0][0].as_array().unwrap().len(), 2);
}

#[test]
fn refusals_name_the_option() {
    let (clean, _) = paper_receptance(400);
    let m = Measurement::Frf(clean);
    let bad_band = IdentifyOptions {
        band_hz: Some((4.0, 2.0)),
        ..IdentifyOptions::default()
    };
    let e = identify(&m, &bad_band).unwrap_err().to_string();
    assert!(e.contains("band") && e.contains("4:2"), "{e}");
    let narrow = IdentifyOptions {
        band_hz: Some((3.0, 3.1)),
        ..IdentifyOptions::default()
    };
    let e = identify(&m, &narrow).unwrap_err().to_string();
    assert!(e.contains("band_hz") && e.contains("lines"), "{e}");
    let orders = IdentifyOptions {
        orders: beatlab::facade::Orders {
            min: 0,
            max: 10,
            step: 2,
        },
        ..IdentifyOptions::default()
    };
    let e = identify(&m, &orders).unwrap_err().to_string();
    assert!(e.contains("orders") && e.contains("0:10:2"), "{e}");
    let time = Measurement::Time(beatlab::facade::TimeRecord {
        rate_hz: 100.0,
        channels: vec!["a".into()],
        data: vec![0.0; 100],
    });
    let lscf_on_time = IdentifyOptions {
        method: Some(Method::Lscf),
        ..IdentifyOptions::default()
    };
    let e = identify(&time, &lscf_on_time).unwrap_err().to_string();
    assert!(e.contains("lscf") && e.contains("time records"), "{e}");
}
