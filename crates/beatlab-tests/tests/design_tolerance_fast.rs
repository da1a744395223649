//! The Monte Carlo's fast paths (issue 28, item 6): the batched n = 2
//! kernel against the per-sample path bit for bit, the sort-free
//! statistics against the sorting reference, the quantiles of a closed
//! form, the mean and variance against the first order to O(σ²), the
//! result independent of the thread count on the batched path.

use beatlab::design::tolerance::batch::Batch;
use beatlab::design::tolerance::monte_carlo::{run_columns, sample_point, CHUNK_SAMPLES};
use beatlab::design::tolerance::order::order_statistics;
use beatlab::design::tolerance::points::PointEngine;
use beatlab::design::tolerance::random::uniform;
use beatlab::design::tolerance::spec::resolve;
use beatlab::design::tolerance::statistics::{statistics, summarize, BLOCK};
use beatlab::design::tolerance::{Distribution, Tolerance};
use beatlab::facade::{Model, Study, ToleranceOptions, ToleranceResult};
use std::f64::consts::PI;

/// Two masses, springs 2·ka (an expression) and kb (a bare name), coupled by kc.
const TWO: &str = r#"
name = "two"
coordinates = ["x1", "x2"]
[parameters]
m1 = "1 kg"
m2 = "1.5 kg"
ka = "400 N/m"
kb = "900 N/m"
kc = "150 N/m"
[[inertia]]
value = "m1"
velocity = { x1 = 1 }
[[inertia]]
value = "m2"
velocity = { x2 = 1 }
[[spring]]
value = "2*ka"
stretch = { x1 = 1 }
[[spring]]
value = "kb"
stretch = { x2 = 1 }
[[spring]]
value = "kc"
stretch = { x1 = 1, x2 = -0.5 }
"#;

fn options(tolerances: &[&str], distribution: Distribution, samples: u64) -> ToleranceOptions {
    ToleranceOptions {
        tolerances: tolerances.iter().map(|s| s.to_string()).collect(),
        distribution,
        samples,
        seed: 11,
        ..ToleranceOptions::default()
    }
}

/// Every sample of the batched kernel (several chunks and a partial one)
/// equals the per-sample path's `PointEngine::evaluate` at `sample_point`,
/// bit for bit, on the paper's system (bare names) and on a model whose
/// spring is an expression, for both distributions.
#[test]
fn batched_samples_equal_the_per_sample_path_bit_for_bit() {
    let two = Model::from_toml(TWO).unwrap();
    let paper = Study::load("paper").unwrap();
    let cases: [(&Model, &[&str]); 2] = [
        (paper.model(), &["c1=5%", "c2=5%", "c3=5%"]),
        (&two, &["ka=10%", "kc=20%"]),
    ];
    let n = 2 * CHUNK_SAMPLES as u64 + 1234;
    for (model, texts) in cases {
        let parsed: Vec<Tolerance> = texts.iter().map(|t| Tolerance::parse(t).unwrap()).collect();
        for d in [Distribution::Uniform, Distribution::Normal] {
            let tol = resolve(model, &parsed, d).unwrap();
            let engine = PointEngine::new(model, &tol).unwrap();
            assert!(
                Batch::new(&engine, &tol).is_some(),
                "{texts:?}: the batch applies"
            );
            let columns = run_columns(&engine, &tol, d, 5, 0..n).unwrap();
            let mut ws = engine.workspace();
            let (mut at, mut q) = (vec![0.0; tol.len()], vec![0.0; 3]);
            for i in 0..n {
                sample_point(&tol, d, 5, i, &mut at);
                engine.evaluate(&at, &mut ws, &mut q).unwrap();
                for c in 0..3 {
                    assert_eq!(
                        columns[c][i as usize].to_bits(),
                        q[c].to_bits(),
                        "{texts:?} {d:?} sample {i} quantity {c}"
                    );
                }
            }
        }
    }
}

/// A spring driven negative in some samples (2·ka − 700 < 0 for ka < 350,
/// ka = 400 ± 50 %): the error names the first such sample, found here
/// from the generator, as the per-sample path did.
#[test]
fn a_failing_sample_is_reported_by_index() {
    let model = Model::from_toml(&TWO.replace("\"2*ka\"", "\"2*ka - 700\"")).unwrap();
    let study = Study::new(model);
    let o = ToleranceOptions {
        seed: 1,
        ..options(&["ka=50%"], Distribution::Uniform, 50_000)
    };
    let first = (0..50_000u64)
        .find(|&i| 400.0 + 200.0 * (2.0 * uniform(o.seed, i) - 1.0) < 350.0)
        .unwrap();
    assert!(
        first > 0,
        "the first sample fails: the test would not see the index"
    );
    let e = format!("{:#}", study.tolerances(&o).unwrap_err());
    assert!(e.contains(&format!("sample {first} ")), "{e}");
}

/// Pseudo-random values with ties, a concentrated bulk, a long tail and
/// +∞: every order statistic equals a sort's, and `summarize` equals the
/// sorting `statistics` (quantiles and histogram exactly, the moments to
/// rounding, exactly up to one block), with the first extremes' indices.
#[test]
fn sort_free_statistics_equal_the_sorting_reference() {
    let make = |n: usize, inf: bool| -> Vec<f64> {
        (0..n as u64)
            .map(|i| {
                let u = uniform(9, i);
                match i % 7 {
                    0 => (u * 20.0).floor(), // ties
                    1 if inf && i % 5 == 0 => f64::INFINITY,
                    2 => 1.0 / (u * u),  // long tail
                    _ => 3.0 + 1e-9 * u, // concentrated
                }
            })
            .collect()
    };
    let p = [0.0, 0.001, 0.025, 0.3, 0.5, 0.975, 0.999, 1.0];
    for (n, inf) in [
        (1, false),
        (2, false),
        (BLOCK, false),
        (3 * BLOCK + 7, false),
        (200_001, false),
        (100_003, true),
    ] {
        let x = make(n, inf);
        let mut sorted = x.clone();
        let reference = statistics(&mut sorted, &p, 40);
        let s = summarize(&x, &p, 40);
        assert_eq!(s.statistics.quantiles, reference.quantiles, "n = {n}");
        assert_eq!(s.statistics.histogram, reference.histogram, "n = {n}");
        assert_eq!(
            (s.statistics.min, s.statistics.max),
            (reference.min, reference.max)
        );
        assert_eq!(s.statistics.infinite_samples, reference.infinite_samples);
        let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) if n <= BLOCK => a.to_bits() == b.to_bits(),
            (Some(a), Some(b)) => (a - b).abs() <= 4.0 * f64::EPSILON * b.abs(),
            (a, b) => a == b,
        };
        assert!(close(s.statistics.mean, reference.mean), "n = {n}");
        assert!(close(s.statistics.std, reference.std), "n = {n}");
        let first = |better: fn(f64, f64) -> bool| {
            (0..n).fold(0, |b, r| if better(x[r], x[b]) { r } else { b })
        };
        assert_eq!(s.argmin, first(|a, b| a < b));
        assert_eq!(s.argmax, first(|a, b| a > b));
        let finite: Vec<f64> = x.iter().copied().filter(|v| v.is_finite()).collect();
        let (lo, hi) = finite
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
                (l.min(*v), h.max(*v))
            });
        let ranks: Vec<usize> = (0..50).map(|k| k * (n - 1) / 49).collect();
        let got = order_statistics(&x, lo, hi, n - finite.len(), &ranks);
        for (k, g) in ranks.iter().zip(got) {
            assert_eq!(g.to_bits(), sorted[*k].to_bits(), "n = {n}, rank {k}");
        }
    }
}

/// One mass on a spring k uniform on k₀(1 ± a): f = √(k/m)/2π is monotone
/// in k, so its quantile is Q(p) = √(k₀(1 − a + 2ap)/m)/2π exactly; the
/// Monte Carlo's is within 5 of its standard errors √(p(1−p)/N)/pdf(Q).
#[test]
fn quantiles_of_a_uniform_stiffness_have_the_closed_form() {
    let sdof = r#"
name = "sdof"
coordinates = ["x"]
[parameters]
m = "2 kg"
k = "800 N/m"
[[inertia]]
value = "m"
velocity = { x = 1 }
[[spring]]
value = "k"
stretch = { x = 1 }
"#;
    let (m, k0, a, n) = (2.0f64, 800.0f64, 0.2f64, 400_000u64);
    let study = Study::new(Model::from_toml(sdof).unwrap());
    let p = [0.001, 0.025, 0.25, 0.5, 0.75, 0.975, 0.999];
    let r = study
        .tolerances(&ToleranceOptions {
            quantiles: p.to_vec(),
            ..options(&["k=20%"], Distribution::Uniform, n)
        })
        .unwrap();
    for q in &r.frequencies_hz[0].monte_carlo.quantiles {
        let k = k0 * (1.0 - a + 2.0 * a * q.probability);
        let want = (k / m).sqrt() / (2.0 * PI);
        // pdf_f(f) = pdf_k(k)·dk/df = 2m(2π)²f / (2ak₀).
        let pdf = 2.0 * m * (2.0 * PI).powi(2) * want / (2.0 * a * k0);
        let se = (q.probability * (1.0 - q.probability) / n as f64).sqrt() / pdf;
        let got = q.value.unwrap();
        assert!(
            (got - want).abs() <= 5.0 * se,
            "Q({}) = {got} vs {want} (se {se})",
            q.probability
        );
    }
}

/// The paper's system, 0.1 % uniform on its springs (the batched path):
/// the Monte Carlo's mean is the nominal value and its std the first
/// order's, each within 5 standard errors plus an O(σ²) term (relative
/// r² = 1e-6 with a factor 10).
#[test]
fn monte_carlo_moments_match_the_first_order_to_second_order() {
    let n = 200_000;
    let r = Study::load("paper")
        .unwrap()
        .tolerances(&options(
            &["c1=0.1%", "c2=0.1%", "c3=0.1%"],
            Distribution::Uniform,
            n,
        ))
        .unwrap();
    let r2 = 1e-6 * 10.0;
    for q in r.frequencies_hz.iter().chain(&r.beat_period_s) {
        let mc = &q.monte_carlo;
        let q0 = q.nominal.unwrap();
        let (mean, se) = (mc.mean.unwrap(), mc.mean_standard_error.unwrap());
        assert!(
            (mean - q0).abs() <= 5.0 * se + r2 * q0,
            "{}: mean {mean} vs {q0}",
            q.name
        );
        let fo = q.first_order.as_ref().unwrap().std;
        let s = mc.std.unwrap();
        // The std's standard error ≤ s/√(2N) (kurtosis ≤ 3).
        assert!(
            (s - fo).abs() <= 5.0 * fo / (2.0 * n as f64).sqrt() + r2 * q0,
            "{}: std {s} vs {fo}",
            q.name
        );
    }
}

/// On the batched path, 1, 2 and 3 threads give the same result, bit for
/// bit (the JSON), and so does the run split into two ranges.
#[test]
fn the_batched_run_does_not_depend_on_the_thread_count() {
    let study = Study::load("paper").unwrap();
    let o = options(&["c1=5%", "c2=5%", "c3=5%"], Distribution::Normal, 30_001);
    let on = |threads: usize| -> String {
        let r: ToleranceResult = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| study.tolerances(&o).unwrap());
        serde_json::to_string(&r).unwrap()
    };
    let one = on(1);
    assert_eq!(one, on(2));
    assert_eq!(one, on(3));
    let mut joined = study.tolerance_samples(&o, 0..12_345).unwrap();
    joined.extend(study.tolerance_samples(&o, 12_345..30_001).unwrap());
    let from = study.tolerances_from_samples(&o, joined).unwrap();
    assert_eq!(serde_json::to_string(&from).unwrap(), one);
}

/// Values on and beside the histogram's bin edges lo + b·w (the float
/// before, at and after each), where a fine bin of the selection straddles
/// every edge, for several bin counts and sizes; with the extremes first,
/// last and repeated, and −0 beside +0: `summarize`'s histogram (read off
/// the fine counts) equals the direct one, and its extremes and their
/// first indices the strict scan's.
#[test]
fn histogram_from_fine_counts_equals_the_direct_one_at_its_edges() {
    for (bins, n, lo, hi) in [
        (40, 50_000, 2.0, 3.0),
        (7, 3 * BLOCK + 1, -1.0, 5.0),
        (1000, 20_000, 0.0, 1e-3),
        (40, 300, -0.0, 1.0),
    ] {
        let w = (hi - lo) / bins as f64;
        let step = |x: f64, up: bool| {
            let b = x.to_bits() as i64;
            let s = if (x > 0.0) == up { 1 } else { -1 };
            if x == 0.0 {
                return if up {
                    f64::from_bits(1)
                } else {
                    -f64::from_bits(1)
                };
            }
            f64::from_bits((b + s) as u64)
        };
        let mut x: Vec<f64> = (0..n as u64)
            .map(|i| {
                let b = (i as usize * 13) % (bins + 1);
                let edge = if b == bins { hi } else { lo + b as f64 * w };
                match i % 4 {
                    0 => edge,
                    1 => step(edge, true),
                    2 => step(edge, false),
                    _ => lo + (hi - lo) * uniform(3, i),
                }
                .clamp(lo, hi)
            })
            .collect();
        // The extremes: first and last, repeated; −0 beside +0 when lo is 0.
        x[0] = lo;
        x[n - 1] = hi;
        x[n / 2] = hi;
        if lo == 0.0 {
            x[1] = 0.0;
        }
        let mut sorted = x.clone();
        let reference = statistics(&mut sorted, &[0.5], bins);
        let s = summarize(&x, &[0.5], bins);
        assert_eq!(
            s.statistics.histogram, reference.histogram,
            "{bins} bins, n = {n}"
        );
        assert_eq!(s.statistics.histogram.counts.iter().sum::<u64>(), n as u64);
        let first = |better: fn(f64, f64) -> bool| {
            (0..n).fold(0, |b, r| if better(x[r], x[b]) { r } else { b })
        };
        assert_eq!(
            (s.argmin, s.argmax),
            (first(|a, b| a < b), first(|a, b| a > b))
        );
        assert_eq!(s.statistics.min.to_bits(), x[s.argmin].to_bits());
    }
}
