//! The response targets of `beatlab tune` (`frf-peak[IN->OUT]<=P`,
//! `transfer[FROM->TO]=τ`) through the public API: each value against a
//! closed form or an independent computation (a fine `Study::frf` grid, a
//! long `Study::simulate` run, brute-force sampling), each gradient against
//! a central difference, solved designs re-checked by fresh runs, and the
//! refusals.

use beatlab::design::targets::{
    parse_target, parse_vary, transfer, Response, Target, TransferModes,
};
use beatlab::facade::{
    Frequencies, FrfOptions, ModelProblem, ModesOptions, SimulateOptions, Study, TuneOptions,
    TuneStatus,
};
use beatlab::model::{preset, Model};
use std::f64::consts::PI;

/// Two masses on ground springs, coupled by c.
fn two_dof(m1: f64, m2: f64, k1: f64, k2: f64, c: f64) -> Model {
    Model::from_toml(&format!(
        r#"
name = "two"
coordinates = ["x1", "x2"]
[parameters]
m1 = {m1}
m2 = {m2}
k1 = {k1}
k2 = {k2}
c = {c}
[[inertia]]
value = "m1"
velocity = {{ x1 = 1 }}
[[inertia]]
value = "m2"
velocity = {{ x2 = 1 }}
[[spring]]
value = "k1"
stretch = {{ x1 = 1 }}
[[spring]]
value = "k2"
stretch = {{ x2 = 1 }}
[[spring]]
value = "c"
stretch = {{ x1 = 1, x2 = -1 }}
"#
    ))
    .unwrap()
}

fn absorber() -> Model {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../beatlab-cli/tests/fixtures/absorber.toml"
    );
    Model::load(path).unwrap()
}

fn problem(model: &Model, vary: &[&str], targets: &[&str]) -> ModelProblem {
    let varied = vary.iter().map(|v| parse_vary(model, v).unwrap()).collect();
    let targets: Vec<Target> = targets.iter().map(|t| parse_target(t).unwrap()).collect();
    ModelProblem::new(model.clone(), varied, targets).unwrap()
}

/// The Response of the problem's only target at u.
fn response(p: &ModelProblem, u: &[f64]) -> Response {
    p.point(u).unwrap().1.remove(0).unwrap()
}

/// Every part's gradient against a central difference of its value in u.
fn gradient_matches_central_difference(p: &ModelProblem) {
    let u0 = p.origin();
    let r = response(p, &u0);
    let h = 1e-5;
    for j in 0..u0.len() {
        let shifted = |s: f64| {
            let mut u = u0.clone();
            u[j] += s;
            response(p, &u)
        };
        let (plus, minus) = (shifted(h), shifted(-h));
        for (k, (q, grad)) in r.parts.iter().enumerate() {
            if *q == 0.0 {
                continue; // a padding row
            }
            let fd = (plus.parts[k].0 - minus.parts[k].0) / (2.0 * h);
            let scale = grad[j].abs().max(1e-4 * q);
            assert!(
                (grad[j] - fd).abs() <= 1e-6 * scale,
                "part {k}, unknown {j}: exact {} vs central difference {fd} (q = {q})",
                grad[j]
            );
        }
    }
}

#[test]
fn symmetric_two_dof_transfers_all_the_energy_at_any_coupling() {
    for c in [1.0, 30.0, 1e3, 1e5] {
        let m = two_dof(2.0, 2.0, 1000.0, 1000.0, c);
        let p = problem(&m, &["c=0.1:1e7"], &["transfer=0.5"]);
        let tau = response(&p, &p.origin()).value();
        assert!((tau - 1.0).abs() < 1e-12, "c = {c}: τ = {tau}");
    }
}

#[test]
fn asymmetric_two_dof_transfer_is_the_closed_form_of_its_amplitude_ratios() {
    let (m1, m2, k1, k2, c): (f64, f64, f64, f64, f64) = (2.0, 3.0, 1500.0, 2600.0, 400.0);
    // det(K − λM) = 0 with K = [[k1 + c, −c], [−c, k2 + c]], M = diag(m1, m2);
    // the first row gives r = φ₂/φ₁ = (k1 + c − λ m1)/c.
    let (a, b, cc) = (
        m1 * m2,
        -(m1 * (k2 + c) + m2 * (k1 + c)),
        (k1 + c) * (k2 + c) - c * c,
    );
    let disc = (b * b - 4.0 * a * cc).sqrt();
    let lambda = [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)];
    let r: Vec<f64> = lambda.iter().map(|l| (k1 + c - l * m1) / c).collect();
    let closed = 4.0 * (r[0] * r[1]).abs() / (r[0].abs() + r[1].abs()).powi(2);
    let m = two_dof(m1, m2, k1, k2, c);
    for text in ["transfer=0.5", "transfer[x2->x1]=0.5"] {
        let p = problem(&m, &["c=1:1e6"], &[text]);
        let tau = response(&p, &p.origin()).value();
        assert!(
            (tau / closed - 1.0).abs() < 1e-12,
            "{text}: {tau} vs {closed}"
        );
    }
    assert!(
        closed < 0.99,
        "a case that is not a full transfer: {closed}"
    );
}

#[test]
fn paper_transfer_is_the_envelope_a_long_simulation_reaches() {
    // The paper's M = [[m1 + 3m3/2, 3m3/4], [3m3/4, m2 + 3m3/8]] = [[14, 6], [6, 6]] kg,
    // so D = M₁₁ (M⁻¹)₂₂ = 14 · 14/48: τ = (max |x₂| per unit x₁(0))² / D.
    let d = 14.0 * 14.0 / 48.0;
    let m = preset("paper").unwrap();
    let p = problem(&m, &["c3=100:20000"], &["transfer[x1->x2]=0.5"]);
    let tau = response(&p, &p.origin()).value();
    let envelope = (tau * d).sqrt();
    let study = Study::new(m);
    let f: Vec<f64> = study
        .modes(&ModesOptions::default())
        .unwrap()
        .modes
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    let beat = 1.0 / (f[1] - f[0]);
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: 400.0 * beat,
            dt_s: 2e-4,
            ..SimulateOptions::new(vec![1.0, 0.0])
        })
        .unwrap();
    let reached = sim
        .trajectory
        .x(1)
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    // x₂ = Re z never exceeds its envelope and comes within a phase
    // misalignment of it over 400 beats.
    assert!(reached <= envelope * (1.0 + 1e-9), "{reached} > {envelope}");
    assert!(reached >= envelope * (1.0 - 1e-3), "{reached} ≪ {envelope}");
}

#[test]
fn paper_transfer_is_asymmetric_as_its_coupled_mass_matrix_makes_it() {
    // Independently (numpy/scipy.linalg.eigh of the hand-derived
    // M = [[14, 6], [6, 6]] kg, K = [[c1 + c3, c3/2], [c3/2, c2 + c3/4]],
    // g sampled on 200001 points of [0, T_b], T_b/2 among them): METHODS'
    // τ(x1→x2) = 0.0390 and τ(x2→x1) = 0.997.
    let m = preset("paper").unwrap();
    for (text, expected) in [
        ("transfer[x1->x2]=0.5", 0.039_005_500_196_883_52),
        ("transfer[x2->x1]=0.5", 0.996_927_614_599_976_5),
    ] {
        let p = problem(&m, &["c3=100:20000"], &[text]);
        let tau = response(&p, &p.origin()).value();
        assert!(
            (tau / expected - 1.0).abs() < 1e-9,
            "{text}: {tau} vs {expected}"
        );
    }
}

#[test]
fn three_dof_transfer_is_the_maximum_of_a_dense_sampling() {
    let m = Model::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/three-mass.toml"
    ))
    .unwrap();
    let study = Study::new(m.clone());
    let modes = study.modes(&ModesOptions::default()).unwrap();
    let dense = modes.dense().unwrap();
    let n = m.dof();
    let mass: Vec<Vec<f64>> = (0..n)
        .map(|r| (0..n).map(|c| dense.mass_matrix[(r, c)]).collect())
        .collect();
    let omega: Vec<f64> = modes.modes.iter().map(|m| m.omega_rad_s).collect();
    let shapes: Vec<Vec<f64>> = modes
        .modes
        .iter()
        .map(|m| m.shape_mass_normalized.clone())
        .collect();
    let coords = m.coordinates().to_vec();
    for (s, t) in [(0, 1), (0, 2), (2, 0)] {
        let x = transfer(&TransferModes {
            omega: &omega,
            shapes: &shapes,
            mass: &mass,
            source: s,
            target: t,
        })
        .unwrap();
        // Brute force: |Σ c_i e^{iω_i t}|² on 2·10⁶ points of [0, T_b].
        let c: Vec<f64> = shapes
            .iter()
            .map(|phi| phi[t] * (0..n).map(|k| mass[s][k] * phi[k]).sum::<f64>())
            .collect();
        let y = {
            // (M⁻¹)_tt by Cramer on the 3 × 3 M.
            let det = |a: &Vec<Vec<f64>>| {
                a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                    - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                    + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])
            };
            let minor: Vec<usize> = (0..3).filter(|&i| i != t).collect();
            let (a, b) = (minor[0], minor[1]);
            (mass[a][a] * mass[b][b] - mass[a][b] * mass[b][a]) / det(&mass)
        };
        let d = mass[s][s] * y;
        let tb = 2.0 * PI / (omega[1] - omega[0]);
        let samples = 2_000_000;
        let best = (0..=samples)
            .map(|k| {
                let time = tb * k as f64 / samples as f64;
                let (re, im) = c.iter().zip(&omega).fold((0.0, 0.0), |(re, im), (ci, w)| {
                    (re + ci * (w * time).cos(), im + ci * (w * time).sin())
                });
                (re * re + im * im) / d
            })
            .fold(0.0_f64, f64::max);
        let label = format!("{} → {}", coords[s], coords[t]);
        assert!(
            best <= x.value * (1.0 + 1e-12),
            "{label}: sampled {best} > {}",
            x.value
        );
        assert!(
            best >= x.value * (1.0 - 1e-8),
            "{label}: sampled {best} ≪ {}",
            x.value
        );
        assert!(x.value <= 1.0, "{label}: τ = {}", x.value);
    }
}

#[test]
fn transfer_gradients_match_central_differences() {
    let paper = preset("paper").unwrap();
    gradient_matches_central_difference(&problem(
        &paper,
        &["c1=100:1e5", "c3=100:1e5", "m3=0.1:100", "R=0.01:10"],
        &["transfer[x2->x1]=0.5"],
    ));
    let three = Model::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/three-mass.toml"
    ))
    .unwrap();
    let names: Vec<String> = three.parameters().iter().map(|p| p.name.clone()).collect();
    let vary: Vec<String> = names.iter().map(|n| format!("{n}=1e-6:1e9")).collect();
    let vary: Vec<&str> = vary.iter().map(String::as_str).collect();
    gradient_matches_central_difference(&problem(&three, &vary, &["transfer=0.5"]));
}

#[test]
fn frf_peak_is_the_largest_value_of_a_fine_frf_grid() {
    let m = absorber();
    let p = problem(&m, &["ka=500:8000"], &["frf-peak[x1]<=1e-3 m/N"]);
    let peak = response(&p, &p.origin()).value();
    let study = Study::new(m);
    let frf = study
        .frf(&FrfOptions::new(
            "x1",
            &["x1".to_string()],
            Frequencies::Range {
                start_hz: 0.0,
                stop_hz: 40.0,
                count: 400_001,
                spacing: beatlab::facade::Spacing::Linear,
            },
        ))
        .unwrap();
    let grid_max = frf.values[0].iter().fold(0.0_f64, |m, z| m.max(z.norm()));
    assert!(peak >= grid_max, "{peak} < {grid_max}");
    assert!(peak <= grid_max * (1.0 + 1e-6), "{peak} ≫ {grid_max}");
}

#[test]
fn frf_peak_gradients_match_central_differences() {
    gradient_matches_central_difference(&problem(
        &absorber(),
        &["ka=500:8000", "ca=0.5:100", "m=1:100", "k=1e3:1e6"],
        &["frf-peak[x1]<=1e-3 m/N"],
    ));
    gradient_matches_central_difference(&problem(
        &absorber(),
        &["ka=500:8000", "ca=0.5:100"],
        &["frf-peak[x1->xa]<=1e-3 m/(N*s)"],
    ));
    let damped = Model::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/paper-damped.toml"
    ))
    .unwrap();
    gradient_matches_central_difference(&problem(
        &damped,
        &["c1=100:1e5", "c3=100:1e5", "m1=0.1:100"],
        &["frf-peak[x1->x2]<=1 m/N"],
    ));
}

fn tune(model: &Model, vary: &[&str], targets: &[&str]) -> beatlab::facade::TuneResult {
    Study::new(model.clone())
        .tune(&TuneOptions {
            vary: vary.iter().map(|s| s.to_string()).collect(),
            targets: targets.iter().map(|s| s.to_string()).collect(),
            ..Default::default()
        })
        .unwrap()
}

fn tuned(model: &Model, r: &beatlab::facade::TuneResult) -> Study {
    let mut s = Study::new(model.clone());
    for (name, value) in r.tuned_values() {
        s.set(&format!("{name}={value}")).unwrap();
    }
    s
}

#[test]
fn an_frf_peak_bound_above_the_h_infinity_optimum_is_met_and_one_below_is_not() {
    // The H∞ optimum of this absorber (Nishihara & Asami, `tune --absorber`)
    // has equal peaks of 1.6019802e-4 m/N: no (ka, ca) does better.
    let m = absorber();
    let bound = 1.65e-4;
    let r = tune(
        &m,
        &["ka=500:8000", "ca=0.5:100"],
        &["frf-peak[x1]<=1.65e-4 m/N"],
    );
    assert_eq!(r.status, TuneStatus::Met);
    let frf = tuned(&m, &r)
        .frf(&FrfOptions::new(
            "x1",
            &["x1".to_string()],
            Frequencies::Range {
                start_hz: 0.0,
                stop_hz: 40.0,
                count: 400_001,
                spacing: beatlab::facade::Spacing::Linear,
            },
        ))
        .unwrap();
    let largest = frf.values[0].iter().fold(0.0_f64, |m, z| m.max(z.norm()));
    assert!(largest <= bound * (1.0 + 1e-10), "{largest}");
    let unmet = tune(
        &m,
        &["ka=500:8000", "ca=0.5:100"],
        &["frf-peak[x1]<=1.55e-4 m/N"],
    );
    assert_eq!(unmet.status, TuneStatus::Unmet);
    let closest = unmet.answer.targets[0].achieved_si.unwrap();
    assert!(closest > 1.6019e-4, "below the H∞ optimum: {closest}");
}

#[test]
fn a_transfer_target_is_met_and_a_fresh_modes_run_agrees() {
    let m = preset("paper").unwrap();
    let r = tune(&m, &["c3=100:20000"], &["transfer=0.5"]);
    assert_eq!(r.status, TuneStatus::Met);
    // A fresh modes run: τ = 4c₁²/D, c₁ = φ₂₁(Mφ₁)₁, M = [[14, 6], [6, 6]] kg.
    let modes = tuned(&m, &r).modes(&ModesOptions::default()).unwrap();
    let phi = &modes.modes[0].shape_mass_normalized;
    let c1 = phi[1] * (14.0 * phi[0] + 6.0 * phi[1]);
    let tau = 4.0 * c1 * c1 / (14.0 * 14.0 / 48.0);
    assert!((tau / 0.5 - 1.0).abs() < 1e-10, "{tau}");
}

fn refused(model: &Model, vary: &str, target: &str, needles: &[&str]) {
    let e = Study::new(model.clone())
        .tune(&TuneOptions {
            vary: vec![vary.to_string()],
            targets: vec![target.to_string()],
            ..Default::default()
        })
        .unwrap_err();
    let mut text = e.to_string();
    let mut s = std::error::Error::source(&e);
    while let Some(c) = s {
        text.push_str(&format!(": {c}"));
        s = c.source();
    }
    for n in needles {
        assert!(text.contains(n), "{target}: {text:?} lacks {n:?}");
    }
}

#[test]
fn bad_response_targets_are_refused_naming_them() {
    let paper = preset("paper").unwrap();
    let a = absorber();
    refused(
        &paper,
        "c3=100:2e4",
        "frf-peak[x1->x2]<=1e-3 m/N",
        &["undamped", "damped model"],
    );
    refused(
        &a,
        "ka=500:8000",
        "frf-peak[x1->x9]<=1e-3 m/N",
        &["x9", "xa"],
    );
    refused(
        &a,
        "ka=500:8000",
        "frf-peak[x1]<=1e-3 N/m",
        &["frf-peak", "m/N"],
    );
    refused(
        &a,
        "ka=500:8000",
        "frf-peak[x1]<=1e-3 m/(N*s^2)",
        &["accelerance"],
    );
    refused(
        &a,
        "ka=500:8000",
        "frf-peak[x1]=1e-3 m/N",
        &["frf-peak[IN->OUT]<=P"],
    );
    refused(&a, "ka=500:8000", "frf-peak<=1e-3 m/N", &["[IN->OUT]"]);
    refused(
        &a,
        "ka=500:8000",
        "frf-peak[ground->x1]<=1e-3",
        &["ground", "coordinates"],
    );
    refused(&paper, "c3=100:2e4", "transfer=1.5", &["1.5", "0 < τ ≤ 1"]);
    refused(&paper, "c3=100:2e4", "transfer=0", &["0 < τ ≤ 1"]);
    refused(
        &paper,
        "c3=100:2e4",
        "transfer[x1->x1]=0.5",
        &["two different"],
    );
    refused(&paper, "c3=100:2e4", "transfer[x1->y]=0.5", &["y", "x2"]);
    refused(&paper, "c3=100:2e4", "transfer=0.5 m", &["dimensionless"]);
    refused(&paper, "c3=100:2e4", "tranfser=0.5", &["transfer"]);
}
