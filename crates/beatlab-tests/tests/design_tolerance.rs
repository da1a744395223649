//! Tolerances (`beatlab::design::tolerance`, `Study::tolerances`): the
//! Monte Carlo against closed-form moments and the delta method, the first
//! order against the Monte Carlo, reproducibility across thread counts and
//! splits, the worst case against a dense grid and a fresh `modes` run,
//! coalescence in the box, bad input.

use beatlab::design::tolerance::random::{normal_quantile, truncated_normal, uniform};
use beatlab::design::tolerance::statistics::{quantile_sorted, statistics};
use beatlab::facade::{
    Choice, Distribution, Model, ModesOptions, SampleStatistics, Study, ToleranceOptions,
    ToleranceResult,
};
use std::f64::consts::PI;

/// One mass on one spring: f = √(k/m)/2π.
const SDOF: &str = r#"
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

fn sdof() -> Study {
    Study::new(Model::from_toml(SDOF).unwrap())
}

fn options(tolerances: &[&str], distribution: Distribution, samples: u64) -> ToleranceOptions {
    ToleranceOptions {
        tolerances: tolerances.iter().map(|s| s.to_string()).collect(),
        distribution,
        samples,
        seed: 7,
        ..ToleranceOptions::default()
    }
}

fn mean(s: &SampleStatistics) -> f64 {
    s.mean.unwrap()
}

/// The standard error of a sample standard deviation s of N samples is
/// s·√((κ − 1)/(4N)); κ ≤ 3 here (uniform or near-normal), so ≤ s/√(2N).
fn std_error(s: f64, n: u64) -> f64 {
    s / (2.0 * n as f64).sqrt()
}

/// Uniform k on k₀(1 ± a): E[√k] = ((k₀(1+a))^{3/2} − (k₀(1−a))^{3/2})/(3ak₀)
/// and E[k] = k₀, so E[f] and Var f = k₀/(4π²m) − E[f]² are exact; the
/// Monte Carlo is within 5 standard errors (fixed seed).
#[test]
fn uniform_stiffness_has_the_closed_form_moments() {
    let (m, k0, a) = (2.0f64, 800.0f64, 0.2f64);
    let n = 200_000;
    let r = sdof()
        .tolerances(&options(&["k=20%"], Distribution::Uniform, n))
        .unwrap();
    let f = &r.frequencies_hz[0];
    let e_sqrt = ((k0 * (1.0 + a)).powf(1.5) - (k0 * (1.0 - a)).powf(1.5)) / (3.0 * a * k0);
    let want_mean = e_sqrt / (2.0 * PI * m.sqrt());
    let want_std = (k0 / (4.0 * PI * PI * m) - want_mean * want_mean).sqrt();
    let mc = &f.monte_carlo;
    let se = mc.mean_standard_error.unwrap();
    assert!(
        (mean(mc) - want_mean).abs() <= 5.0 * se,
        "{} vs {want_mean} (se {se})",
        mean(mc)
    );
    let s = mc.std.unwrap();
    assert!(
        (s - want_std).abs() <= 5.0 * std_error(want_std, n),
        "{s} vs {want_std}"
    );
    // The extremes lie inside the closed-form image of the box.
    let f_of = |k: f64| (k / m).sqrt() / (2.0 * PI);
    assert!(mc.min >= f_of(k0 * (1.0 - a)) && mc.max.unwrap() <= f_of(k0 * (1.0 + a)));
    // The worst case is the image of the box's ends (f is monotone in k).
    let w = &f.worst_case;
    assert!((w.min.value.unwrap() - f_of(k0 * (1.0 - a))).abs() <= 1e-14 * f_of(k0));
    assert!((w.max.value.unwrap() - f_of(k0 * (1.0 + a))).abs() <= 1e-14 * f_of(k0));
}

/// A small normal tolerance: f ≈ f₀(1 + δ/2), so σ_f = f₀σ_k/(2k₀) to
/// O(σ²) (the delta method), σ_k = 0.98658·s for the ±3σ truncation; the
/// first order is that formula to rounding, and the Monte Carlo std agrees
/// within 5 standard errors plus the O(r²) term.
#[test]
fn small_normal_tolerance_follows_the_delta_method() {
    let (m, k0, r) = (2.0f64, 800.0f64, 0.005f64);
    let n = 100_000;
    let res = sdof()
        .tolerances(&options(&["k=0.5%"], Distribution::Normal, n))
        .unwrap();
    let f0 = (k0 / m).sqrt() / (2.0 * PI);
    let sigma_k = res.parameters[0].std_si;
    // σ of the ±3-truncated N(0, 1): √(1 − 6φ(3)/(2Φ(3) − 1)).
    let trunc = (1.0 - 6.0 * (-4.5f64).exp() / (2.0 * PI).sqrt() / 0.997_300_203_936_739_8).sqrt();
    assert!((sigma_k - trunc * r * k0).abs() <= 1e-12 * sigma_k);
    let f = &res.frequencies_hz[0];
    let delta = f0 * sigma_k / (2.0 * k0);
    let fo = f.first_order.as_ref().unwrap();
    assert!(
        (fo.std - delta).abs() <= 1e-9 * delta,
        "{} vs {delta}",
        fo.std
    );
    let s = f.monte_carlo.std.unwrap();
    assert!(
        (s - delta).abs() <= 5.0 * std_error(delta, n) + r * r * delta,
        "{s} vs {delta}"
    );
    // The mean: f₀(1 − r²/8) to O(r⁴), within 5 standard errors.
    let want = f0 * (1.0 - (sigma_k / k0).powi(2) / 8.0);
    let se = f.monte_carlo.mean_standard_error.unwrap();
    assert!((mean(&f.monte_carlo) - want).abs() <= 5.0 * se + f0 * r.powi(4));
}

/// The paper's system with 0.1 % on every spring and mass: the first-order
/// σ of f₁, f₂ and T_b is the Monte Carlo's within 5 standard errors (the
/// linearisation's error is O(r) relative on the curvature term, r = 1e-3).
#[test]
fn first_order_matches_the_monte_carlo_for_a_small_tolerance() {
    let all = [
        "c1=0.1%", "c2=0.1%", "c3=0.1%", "m1=0.1%", "m2=0.1%", "m3=0.1%",
    ];
    let n = 100_000;
    for d in [Distribution::Normal, Distribution::Uniform] {
        let r = Study::load("paper")
            .unwrap()
            .tolerances(&options(&all, d, n))
            .unwrap();
        for q in r.frequencies_hz.iter().chain(&r.beat_period_s) {
            let fo = q.first_order.as_ref().unwrap().std;
            let s = q.monte_carlo.std.unwrap();
            assert!(
                (s - fo).abs() <= 5.0 * std_error(fo, n) + 1e-3 * fo,
                "{:?} {}: MC {s} vs first order {fo}",
                d,
                q.name
            );
            let shares: f64 = q.first_order.as_ref().unwrap().variance_shares.iter().sum();
            assert!((shares - 1.0).abs() <= 1e-12);
        }
    }
}

/// The first-order gradient of f₁ against a central difference of fresh
/// `modes` runs (an independent solver path).
#[test]
fn gradients_match_central_differences_of_modes() {
    let study = Study::load("paper").unwrap();
    let r = study
        .tolerances(&options(
            &["c1=1%", "m3=1%", "R=1%"],
            Distribution::Normal,
            10,
        ))
        .unwrap();
    let base = study.model().parameter_values();
    for (j, p) in r.parameters.iter().enumerate() {
        let v = base[study.model().parameter_index(&p.parameter).unwrap()];
        let h = 1e-4 * v;
        let f = |x: f64| {
            let s = study.with(&format!("{}={x}", p.parameter)).unwrap();
            let m = s.modes(&ModesOptions::default()).unwrap();
            let modes = m.modes();
            [
                modes[0].frequency_hz,
                modes[1].frequency_hz,
                2.0 * PI / (modes[1].omega_rad_s - modes[0].omega_rad_s),
            ]
        };
        let (up, down) = (f(v + h), f(v - h));
        for (i, q) in r.frequencies_hz.iter().chain(&r.beat_period_s).enumerate() {
            let cd = (up[i] - down[i]) / (2.0 * h);
            let g = q.first_order.as_ref().unwrap().gradient[j];
            assert!(
                (g - cd).abs() <= 1e-6 * cd.abs().max(1e-12),
                "{} / {}: {g} vs {cd}",
                q.name,
                p.parameter
            );
        }
    }
}

/// The same seed gives the same bits on 1 and 2 threads, and a run split
/// into ranges (as `beatlab.distributed` splits it) joins into the same table
/// and the same result; another seed gives other samples.
#[test]
fn seeds_are_reproducible_across_threads_and_splits() {
    let study = Study::load("paper").unwrap();
    let o = options(&["c1=5%", "c2=3%", "m1=2%"], Distribution::Normal, 20_000);
    let on = |threads: usize| -> ToleranceResult {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| study.tolerances(&o).unwrap())
    };
    let (one, two) = (on(1), on(2));
    assert_eq!(
        serde_json::to_string(&one).unwrap(),
        serde_json::to_string(&two).unwrap()
    );
    let whole = study.tolerance_samples(&o, 0..20_000).unwrap();
    let mut joined = study.tolerance_samples(&o, 0..7_001).unwrap();
    joined.extend(study.tolerance_samples(&o, 7_001..20_000).unwrap());
    assert!(whole
        .iter()
        .zip(&joined)
        .all(|(a, b)| a.to_bits() == b.to_bits()));
    let from = study.tolerances_from_samples(&o, joined).unwrap();
    assert_eq!(
        serde_json::to_string(&from).unwrap(),
        serde_json::to_string(&one).unwrap()
    );
    let other = study
        .tolerances(&ToleranceOptions {
            seed: 8,
            ..o.clone()
        })
        .unwrap();
    assert_ne!(
        other.frequencies_hz[0].monte_carlo.mean,
        one.frequencies_hz[0].monte_carlo.mean
    );
}

/// The extremes of f₁, f₂ and T_b over a 2-parameter box against a dense
/// 161 × 161 grid of fresh `modes` runs: the search is at least as extreme
/// as every grid point, and its value at its point is the value `modes`
/// computes there. The box (c1 ∈ 600 ± 5 %, c2 ∈ 750 ± 5 %) is beside the
/// coalescence at (500, 750), where T_b is not monotone in c2.
#[test]
fn worst_case_is_at_least_as_extreme_as_a_dense_grid() {
    let study = Study::load("paper")
        .unwrap()
        .with("c1=600")
        .unwrap()
        .with("c2=750")
        .unwrap();
    let r = study
        .tolerances(&options(&["c1=5%", "c2=5%"], Distribution::Uniform, 2_000))
        .unwrap();
    assert!(r.coalescence_in_box_si.is_none());
    let n = 161;
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    let eval = |c1: f64, c2: f64| {
        let s = study
            .with(&format!("c1={c1}"))
            .unwrap()
            .with(&format!("c2={c2}"))
            .unwrap();
        let m = s.modes(&ModesOptions::default()).unwrap();
        let modes = m.modes();
        [
            modes[0].frequency_hz,
            modes[1].frequency_hz,
            2.0 * PI / (modes[1].omega_rad_s - modes[0].omega_rad_s),
        ]
    };
    for i in 0..n {
        for j in 0..n {
            let c1 = 570.0 + 60.0 * i as f64 / (n - 1) as f64;
            let c2 = 712.5 + 75.0 * j as f64 / (n - 1) as f64;
            for (q, v) in eval(c1, c2).iter().enumerate() {
                lo[q] = lo[q].min(*v);
                hi[q] = hi[q].max(*v);
            }
        }
    }
    let mut interior = false;
    for (q, w) in r
        .frequencies_hz
        .iter()
        .chain(&r.beat_period_s)
        .map(|q| &q.worst_case)
        .enumerate()
    {
        let (wmin, wmax) = (w.min.value.unwrap(), w.max.value.unwrap());
        assert!(
            wmin <= lo[q] * (1.0 + 1e-12),
            "quantity {q}: min {wmin} vs grid {}",
            lo[q]
        );
        assert!(
            wmax >= hi[q] * (1.0 - 1e-12),
            "quantity {q}: max {wmax} vs grid {}",
            hi[q]
        );
        for e in [&w.min, &w.max] {
            let at = eval(e.at_si[0], e.at_si[1])[q];
            assert!(
                (at - e.value.unwrap()).abs() <= 1e-10 * at,
                "quantity {q}: {at} vs {:?}",
                e.value
            );
            interior |= !e.on_vertex;
        }
    }
    // T_b's largest value is on the face nearest the coalescence, not at a vertex.
    assert!(interior, "expected an extreme off the vertices");
}

/// A box around the coalescence of the paper's system at (c1, c2) = (500,
/// 750) N/m (K = λM there, c3 = 3000): reported, T_b unbounded above.
#[test]
fn coalescence_inside_the_box_is_reported() {
    let study = Study::load("paper")
        .unwrap()
        .with("c1=520")
        .unwrap()
        .with("c2=770")
        .unwrap();
    let r = study
        .tolerances(&options(
            &["c1=10%", "c2=10%"],
            Distribution::Uniform,
            5_000,
        ))
        .unwrap();
    let at = r
        .coalescence_in_box_si
        .as_ref()
        .expect("a coalescence in the box");
    assert!(
        (at[0] - 500.0).abs() <= 1e-3 && (at[1] - 750.0).abs() <= 1e-3,
        "{at:?}"
    );
    let tb = r.beat_period_s.as_ref().unwrap();
    assert_eq!(tb.worst_case.max.value, None);
    assert!(tb.worst_case.min.value.is_some());
}

/// The fragility rule: T_b's 95 % interval against the limit.
#[test]
fn limits_call_a_wide_spread_fragile() {
    let study = Study::load("paper").unwrap();
    let mut o = options(&["c1=5%", "c2=5%", "c3=5%"], Distribution::Normal, 20_000);
    o.limits = vec!["T_b=50%".into(), "f1=0.1%".into()];
    let r = study.tolerances(&o).unwrap();
    let tb = r.beat_period_s.as_ref().unwrap();
    let q = |p: f64| {
        tb.monte_carlo
            .quantiles
            .iter()
            .find(|v| v.probability == p)
            .unwrap()
            .value
            .unwrap()
    };
    let t0 = tb.nominal.unwrap();
    let spread = (q(0.975) - t0).max(t0 - q(0.025));
    assert!((r.limits[0].spread.unwrap() - spread).abs() <= 1e-15 * t0);
    assert!(!r.limits[0].fragile && r.limits[1].fragile && r.fragile);
}

/// Bad input: a clear error naming the value and what is allowed.
#[test]
fn bad_input_is_refused_with_a_clear_message() {
    let study = Study::load("paper").unwrap();
    let err = |t: &[&str], d: Distribution, n: u64| {
        study.tolerances(&options(t, d, n)).unwrap_err().report()
    };
    let e = err(&["c4=5%"], Distribution::Normal, 10);
    assert!(
        e.contains("unknown parameter `c4`") && e.contains("did you mean"),
        "{e}"
    );
    let e = err(&["c1=-5%"], Distribution::Uniform, 10);
    assert!(e.contains("must be > 0"), "{e}");
    let e = err(&["c1=100%"], Distribution::Uniform, 10);
    assert!(e.contains("must stay > 0") && e.contains("uniform"), "{e}");
    let e = err(&["c1=40%"], Distribution::Normal, 10);
    assert!(e.contains("must stay > 0") && e.contains("33.33"), "{e}");
    let e = err(&["c1=5%"], Distribution::Normal, 0);
    assert!(e.contains("samples = 0"), "{e}");
    let e = err(&["c1=5%", "c1=2%"], Distribution::Normal, 10);
    assert!(e.contains("given twice"), "{e}");
    let e = err(&["c1=±5 kg"], Distribution::Normal, 10);
    assert!(e.contains("kg") && e.contains("stiffness"), "{e}");
    let e = err(&["c1"], Distribution::Normal, 10);
    assert!(e.contains("NAME=P%"), "{e}");
    let mut o = options(&["c1=5%"], Distribution::Normal, 10);
    o.limits = vec!["Tb=5%".into()];
    let e = study.tolerances(&o).unwrap_err().report();
    assert!(
        e.contains("unknown quantity `Tb`") && e.contains("T_b"),
        "{e}"
    );
    assert_eq!(Distribution::Normal.name(), "normal");
    assert_eq!(Distribution::from_name("cauchy"), None);
}

/// An absolute tolerance with a unit is the same as the relative one it equals.
#[test]
fn absolute_tolerances_take_units() {
    let study = Study::load("paper").unwrap();
    let a = study
        .tolerances(&options(&["c1=±1 N/cm"], Distribution::Uniform, 1000))
        .unwrap();
    let b = study
        .tolerances(&options(&["c1=5%"], Distribution::Uniform, 1000))
        .unwrap();
    assert_eq!(a.parameters[0].half_width_si, 100.0);
    assert_eq!(a.frequencies_hz, b.frequencies_hz);
}

/// Φ⁻¹ at known points (AS 241; values from the normal's tables to 15
/// digits), the truncation's ends, the uniforms in (0, 1).
#[test]
fn the_normal_inverse_and_the_generator() {
    for (p, z) in [
        (0.5, 0.0),
        (0.975, 1.959_963_984_540_054),
        (0.025, -1.959_963_984_540_054),
        (0.841_344_746_068_542_9, 1.0),
        (0.001, -3.090_232_306_167_813_5),
        (1e-10, -6.361_340_902_404_056),
        (1e-20, -9.262_340_089_798_408),
    ] {
        assert!(
            (normal_quantile(p) - z).abs() <= 1e-14 * z.abs().max(1.0),
            "Φ⁻¹({p})"
        );
    }
    assert!((truncated_normal(f64::MIN_POSITIVE) + 3.0).abs() <= 1e-12);
    assert!((truncated_normal(1.0 - f64::EPSILON) - 3.0).abs() <= 1e-12);
    let u: Vec<f64> = (0..100_000).map(|i| uniform(3, i)).collect();
    assert!(u.iter().all(|u| *u > 0.0 && *u < 1.0));
    let m = u.iter().sum::<f64>() / u.len() as f64;
    assert!((m - 0.5).abs() <= 5.0 * (1.0f64 / 12.0 / 1e5).sqrt());
}

/// Definition 7 of the quantile, the moments and the histogram on small
/// hand-counted samples; +∞ samples have no mean.
#[test]
fn statistics_by_hand() {
    let mut x = vec![4.0, 1.0, 3.0, 2.0];
    let s = statistics(&mut x, &[0.0, 0.25, 0.5, 1.0], 3);
    assert_eq!(s.mean, Some(2.5));
    assert!((s.std.unwrap() - (5.0f64 / 3.0).sqrt()).abs() <= 1e-15);
    let q: Vec<f64> = s.quantiles.iter().map(|v| v.value.unwrap()).collect();
    assert_eq!(q, vec![1.0, 1.75, 2.5, 4.0]);
    assert_eq!(s.histogram.counts, vec![1, 1, 2]);
    assert_eq!(s.histogram.edges, vec![1.0, 2.0, 3.0, 4.0]);
    let mut y = vec![1.0, f64::INFINITY, 2.0];
    let s = statistics(&mut y, &[0.5, 1.0], 2);
    assert_eq!((s.mean, s.max, s.infinite_samples), (None, None, 1));
    assert_eq!(s.quantiles[0].value, Some(2.0));
    assert_eq!(s.quantiles[1].value, None);
    assert_eq!(quantile_sorted(&[1.0, 2.0], 0.5), 1.5);
}
