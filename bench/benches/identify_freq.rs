//! LSCF + LSFD through the facade (`beatlab::facade::identify`) on FRFs the
//! library computes exactly, with seeded complex Gaussian noise at 40 dB
//! SNR — the Rust side of bench/identify_freq.sh (bench/README.md,
//! "Identification (frequency domain)").
//!
//! ```text
//! cargo bench -p beatlab-bench --bench identify_freq -- DIR
//! ```
//!
//! For each case it writes `DIR/<case>.csv` (`f_hz`, then `NAME_re,NAME_im`
//! per output: the noisy data sdypy-EMA reads, bench/python/lscf_sdypy.py)
//! and `DIR/<case>.truth.json` (the exact damped poles and shapes), then
//! times `identify` end to end (data in memory → modes and synthesized
//! FRFs), best and median of repeats, and prints one JSON line per case with
//! the timings and the errors against the truth.

use beatlab::facade::{
    identify, Frequencies, FrfKind, FrfOptions, FrfRecord, IdentifyOptions, Measurement,
    ModesOptions, Spacing, Study,
};
use beatlab::identify::stabilise::mac;
use beatlab::linalg::Complex64;
use beatlab::model::Model;
use std::fmt::Write as _;
use std::time::Instant;

/// xorshift64* + Box–Muller (the generator of tests/identify_freq.rs).
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        ((x >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn complex(&mut self) -> Complex64 {
        let (u, v) = (self.uniform(), self.uniform());
        Complex64::from_polar((-u.ln()).sqrt(), std::f64::consts::TAU * v)
    }
}

struct Case {
    name: &'static str,
    model: &'static str,
    input: &'static str,
    outputs: &'static [&'static str],
    band: (f64, f64, usize),
}

const CASES: &[Case] = &[
    Case {
        name: "paper",
        model: include_str!("../../models/paper-damped.toml"),
        input: "x1",
        outputs: &["x1", "x2"],
        band: (0.05, 10.0, 2000),
    },
    Case {
        name: "close-pairs",
        model: include_str!("../models/close-pairs.toml"),
        input: "x1",
        outputs: &["x1", "x2", "x3", "x4", "x5", "x6"],
        band: (0.1, 15.0, 3000),
    },
];

fn main() {
    let dir = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_else(|| "target/identify_freq".into());
    std::fs::create_dir_all(&dir).unwrap();
    for case in CASES {
        let study = Study::new(Model::from_toml(case.model).unwrap());
        let names: Vec<String> = case.outputs.iter().map(|s| s.to_string()).collect();
        let (f0, f1, count) = case.band;
        let frf = study
            .frf(&FrfOptions::new(
                case.input,
                &names,
                Frequencies::Range {
                    start_hz: f0,
                    stop_hz: f1,
                    count,
                    spacing: Spacing::Linear,
                },
            ))
            .unwrap();
        let n = names.len();
        let mut noise = Noise(7);
        let mut values = vec![Complex64::new(0.0, 0.0); count * n];
        for (o, row) in frf.values.iter().enumerate() {
            let rms =
                (row.iter().map(|z| z.re * z.re + z.im * z.im).sum::<f64>() / count as f64).sqrt();
            for (k, z) in row.iter().enumerate() {
                values[k * n + o] = Complex64::new(z.re, z.im) + noise.complex() * (rms * 0.01);
            }
        }
        let record = FrfRecord {
            frequencies_hz: frf.frequencies_hz.clone(),
            outputs: names.clone(),
            kind: FrfKind::Receptance,
            values,
        };
        // The data file sdypy reads.
        let mut csv = String::from("f_hz");
        for s in &names {
            write!(csv, ",{s}_re,{s}_im").unwrap();
        }
        csv.push('\n');
        for (k, f) in record.frequencies_hz.iter().enumerate() {
            write!(csv, "{f:.17e}").unwrap();
            for z in &record.values[k * n..(k + 1) * n] {
                write!(csv, ",{:.17e},{:.17e}", z.re, z.im).unwrap();
            }
            csv.push('\n');
        }
        std::fs::write(format!("{dir}/{}.csv", case.name), csv).unwrap();
        // The truth: exact damped poles and shapes at the outputs.
        let modes = study.modes(&ModesOptions::default()).unwrap();
        let at: Vec<usize> = names
            .iter()
            .map(|s| modes.coordinates.iter().position(|c| c == s).unwrap())
            .collect();
        let damped = modes.dense().unwrap().damped.clone().unwrap();
        let truth: Vec<(Complex64, Vec<Complex64>)> = damped
            .numbered()
            .map(|d| {
                let l = Complex64::new(d.eigenvalue_complex[0], d.eigenvalue_complex[1]);
                let shape = match (&d.shape_complex, d.undamped_mode) {
                    (Some(c), _) => at
                        .iter()
                        .map(|&i| Complex64::new(c[i][0], c[i][1]))
                        .collect(),
                    (None, Some(u)) => at
                        .iter()
                        .map(|&i| Complex64::new(modes.modes[u - 1].shape_unit[i], 0.0))
                        .collect(),
                    (None, None) => Vec::new(),
                };
                (l, shape)
            })
            .collect();
        let json_modes: Vec<String> = truth
            .iter()
            .map(|(l, s)| {
                let sh: Vec<String> = s
                    .iter()
                    .map(|z| format!("[{:e},{:e}]", z.re, z.im))
                    .collect();
                format!(
                    "{{\"frequency_hz\":{:e},\"damping_ratio\":{:e},\"shape\":[{}]}}",
                    l.norm() / std::f64::consts::TAU,
                    -l.re / l.norm(),
                    sh.join(",")
                )
            })
            .collect();
        std::fs::write(
            format!("{dir}/{}.truth.json", case.name),
            format!("{{\"modes\":[{}]}}", json_modes.join(",")),
        )
        .unwrap();
        // Timing: identify end to end on the in-memory record.
        let m = Measurement::Frf(record);
        let options = IdentifyOptions::default();
        let mut times = Vec::new();
        let mut result = None;
        for _ in 0..7 {
            let t = Instant::now();
            let r = identify(&m, &options).unwrap();
            times.push(t.elapsed().as_secs_f64());
            result = Some(r);
        }
        times.sort_by(f64::total_cmp);
        let r = result.unwrap();
        let (mut df, mut dz, mut mc) = (0.0f64, 0.0f64, 1.0f64);
        for (l, s) in &truth {
            let f = l.norm() / std::f64::consts::TAU;
            let z = -l.re / l.norm();
            let best = r
                .modes
                .iter()
                .min_by(|a, b| {
                    (a.undamped_frequency_hz - f)
                        .abs()
                        .total_cmp(&(b.undamped_frequency_hz - f).abs())
                })
                .unwrap();
            df = df.max((best.undamped_frequency_hz - f).abs() / f);
            dz = dz.max((best.damping_ratio - z).abs() / z);
            mc = mc.min(mac(&best.shape, s));
        }
        println!(
            "{{\"case\":\"{}\",\"tool\":\"beatlab\",\"modes_found\":{},\"modes_true\":{},\"best_s\":{:e},\"median_s\":{:e},\"max_rel_frequency_error\":{:e},\"max_rel_damping_error\":{:e},\"min_mac\":{}}}",
            case.name,
            r.modes.len(),
            truth.len(),
            times[0],
            times[times.len() / 2],
            df,
            dz,
            mc
        );
    }
}
