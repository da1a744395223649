//! Target solving (`beatlab::design::targets`) on closed-form problems: the
//! SDOF f = √(k/m)/2π (every answer by hand in log-parameters) and the
//! paper's 2-DOF, whose frequencies are the roots of its characteristic
//! polynomial a λ² − b λ + c = 0 with exact implicit derivatives
//! ∂λ = (λ ∂b − ∂c)/(2aλ − b); then the model's own problem, each answer
//! checked by an independent `Study::modes` run on the tuned model.

use beatlab::design::targets::{
    design, parse_target, parse_vary, rows, solve, Bounds, BranchEnd, ModalPoint, Problem, Rows,
    Search, Stop, Target, Tolerances,
};
use beatlab::facade::{ModesOptions, Study};
use beatlab::model::preset;
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

fn targets(texts: &[&str]) -> Vec<Target> {
    texts.iter().map(|t| parse_target(t).unwrap()).collect()
}

/// An SDOF k, m: u = (ln k, ln m), or u = (ln k) with m fixed.
struct Sdof {
    targets: Vec<Target>,
    mass: Option<f64>,
}

impl Problem for Sdof {
    fn unknowns(&self) -> usize {
        if self.mass.is_some() {
            1
        } else {
            2
        }
    }
    fn rows(&self, u: &[f64]) -> beatlab::Result<Rows> {
        let (k, m) = (u[0].exp(), self.mass.unwrap_or_else(|| u[1].exp()));
        let f = (k / m).sqrt() / TWO_PI;
        // ∂f/∂ln k = f/2, ∂f/∂ln m = −f/2.
        let gradient = if self.mass.is_some() {
            vec![f / 2.0]
        } else {
            vec![f / 2.0, -f / 2.0]
        };
        Ok(rows(
            &self.targets,
            &ModalPoint {
                frequencies_hz: vec![f],
                gradients: vec![gradient],
            },
        ))
    }
}

fn sdof_bounds(k: (f64, f64), m: Option<(f64, f64)>) -> Bounds {
    let mut b = Bounds {
        lower: vec![k.0.ln()],
        upper: vec![k.1.ln()],
    };
    if let Some(m) = m {
        b.lower.push(m.0.ln());
        b.upper.push(m.1.ln());
    }
    b
}

#[test]
fn sdof_stiffness_for_a_frequency_is_m_times_omega_squared() {
    let p = Sdof {
        targets: targets(&["frequency1=3Hz"]),
        mass: Some(2.0),
    };
    let b = sdof_bounds((1.0, 1e5), None);
    let s = solve(&p, &b, &[100f64.ln()], &Tolerances::default()).unwrap();
    assert_eq!(s.stop, Stop::Met);
    let k = 2.0 * (TWO_PI * 3.0).powi(2);
    assert!(
        (s.u[0].exp() / k - 1.0).abs() < 1e-12,
        "{} vs {k}",
        s.u[0].exp()
    );
}

#[test]
fn sdof_rad_s_and_rpm_targets_are_the_same_frequency() {
    let hz = parse_target("frequency1=3Hz").unwrap().value;
    let rad = parse_target(&format!("frequency1={} rad/s", TWO_PI * 3.0))
        .unwrap()
        .value;
    let rpm = parse_target("frequency1=180 rpm").unwrap().value;
    assert!((rad - hz).abs() < 1e-14 && (rpm - hz).abs() < 1e-14);
}

#[test]
fn sdof_minimum_change_splits_the_log_change_equally() {
    // ln k − ln m = 2 ln(2π f*): the nearest point to (ln k0, ln m0) moves
    // both by half the gap, in opposite directions.
    let (k0, m0, f) = (100.0_f64, 1.0_f64, 3.0_f64);
    let p = Sdof {
        targets: targets(&["frequency1=3Hz"]),
        mass: None,
    };
    let b = sdof_bounds((1.0, 1e5), Some((0.01, 100.0)));
    let origin = [k0.ln(), m0.ln()];
    let d = design(&p, &b, &origin, &Search::default()).unwrap();
    let gap = 2.0 * (TWO_PI * f).ln() - (k0.ln() - m0.ln());
    let best = &d.solutions[0];
    assert!(
        (best.u[0] - (k0.ln() + gap / 2.0)).abs() < 1e-12,
        "{:?}",
        best.u
    );
    assert!(
        (best.u[1] - (m0.ln() - gap / 2.0)).abs() < 1e-12,
        "{:?}",
        best.u
    );
    assert_eq!(
        d.solutions.len(),
        1,
        "every start lands on the same nearest point"
    );
    assert_eq!(d.dimension, 1);
    // The curve: every point on ln k − ln m = 2 ln(2πf), from bound to bound.
    let curve = d.curve.expect("a curve");
    assert!(curve.points.len() > 10);
    for u in &curve.points {
        let fu = (u[0].exp() / u[1].exp()).sqrt() / TWO_PI;
        assert!((fu / f - 1.0).abs() < 1e-12, "{u:?}");
    }
    for end in &curve.ends {
        assert!(matches!(end, BranchEnd::Bound { .. }), "{end:?}");
    }
    // Arclength increases along the curve, and is 0 at the answer.
    assert!(curve.arclength.windows(2).all(|w| w[1] > w[0]));
    assert!(curve.arclength.contains(&0.0));
}

#[test]
fn sdof_unreachable_frequency_ends_at_the_bound_with_its_residual() {
    // k ≤ 1000, m = 1: f ≤ √1000/2π = 5.03 Hz < 8 Hz.
    let p = Sdof {
        targets: targets(&["frequency1=8Hz"]),
        mass: Some(1.0),
    };
    let b = sdof_bounds((10.0, 1000.0), None);
    let d = design(&p, &b, &[100f64.ln()], &Search::default()).unwrap();
    assert!(d.solutions.is_empty());
    let c = d.closest.expect("the closest point");
    assert_eq!(c.u[0], 1000f64.ln(), "at the upper bound");
    let f_max = 1000f64.sqrt() / TWO_PI;
    assert!((c.rows.values[0] - (f_max / 8.0 - 1.0)).abs() < 1e-14);
}

#[test]
fn inequality_targets_are_met_at_or_inside_their_boundary() {
    let p = Sdof {
        targets: targets(&["frequency1>=4Hz"]),
        mass: Some(1.0),
    };
    let b = sdof_bounds((10.0, 1e4), None);
    let s = solve(&p, &b, &[100f64.ln()], &Tolerances::default()).unwrap();
    assert_eq!(s.stop, Stop::Met);
    let f = s.u[0].exp().sqrt() / TWO_PI;
    assert!(f >= 4.0 * (1.0 - 1e-12), "{f}");
    // Already met at the start: no step.
    let s = solve(&p, &b, &[5000f64.ln()], &Tolerances::default()).unwrap();
    assert_eq!((s.stop, s.iterations), (Stop::Met, 0));
}

/// The paper's 2-DOF with c1, c3 (or c3 alone) varied: M and K of Eqs. 1 and 3.
struct Paper {
    targets: Vec<Target>,
    vary_c1: bool,
}

const M1: f64 = 2.0;
const M2: f64 = 3.0;
const M3: f64 = 8.0;
const C1: f64 = 2000.0;
const C2: f64 = 4000.0;
const C3: f64 = 3000.0;

impl Paper {
    /// f1, f2 and ∂f_i/∂(c1, c3) from a λ² − b λ + c = 0.
    fn point(c1: f64, c3: f64) -> (Vec<f64>, [[f64; 2]; 2]) {
        let (m11, m12, m22) = (M1 + 1.5 * M3, 0.75 * M3, M2 + 0.375 * M3);
        let (k11, k12, k22) = (c1 + c3, c3 / 2.0, C2 + c3 / 4.0);
        let a = m11 * m22 - m12 * m12;
        let b = m11 * k22 + m22 * k11 - 2.0 * m12 * k12;
        let c = k11 * k22 - k12 * k12;
        // ∂/∂c1: k11 += 1. ∂/∂c3: k11 += 1, k12 += 1/2, k22 += 1/4.
        let db = [m22, m11 / 4.0 + m22 - m12];
        let dc = [k22, k11 / 4.0 + k22 - k12];
        let disc = (b * b - 4.0 * a * c).sqrt();
        let lambdas = [(b - disc) / (2.0 * a), (b + disc) / (2.0 * a)];
        let mut f = Vec::new();
        let mut g = [[0.0; 2]; 2];
        for (i, &l) in lambdas.iter().enumerate() {
            let fi = l.sqrt() / TWO_PI;
            f.push(fi);
            for j in 0..2 {
                let dl = (l * db[j] - dc[j]) / (2.0 * a * l - b);
                // f = √λ/2π: ∂f/∂p = ∂λ/(8π² f).
                g[i][j] = dl / (2.0 * TWO_PI * TWO_PI * fi);
            }
        }
        (f, g)
    }
}

impl Problem for Paper {
    fn unknowns(&self) -> usize {
        1 + usize::from(self.vary_c1)
    }
    fn rows(&self, u: &[f64]) -> beatlab::Result<Rows> {
        let (c1, c3) = if self.vary_c1 {
            (u[0].exp(), u[1].exp())
        } else {
            (C1, u[0].exp())
        };
        let (f, g) = Paper::point(c1, c3);
        // In log-parameters: ∂f/∂ln p = p ∂f/∂p.
        let gradients = g
            .iter()
            .map(|gi| {
                if self.vary_c1 {
                    vec![c1 * gi[0], c3 * gi[1]]
                } else {
                    vec![c3 * gi[1]]
                }
            })
            .collect();
        Ok(rows(
            &self.targets,
            &ModalPoint {
                frequencies_hz: f,
                gradients,
            },
        ))
    }
}

#[test]
fn paper_closed_form_gradient_agrees_with_a_central_difference() {
    for j in 0..2 {
        let h = 1e-4 * [C1, C3][j];
        let plus = Paper::point(
            C1 + if j == 0 { h } else { 0.0 },
            C3 + if j == 1 { h } else { 0.0 },
        )
        .0;
        let minus = Paper::point(
            C1 - if j == 0 { h } else { 0.0 },
            C3 - if j == 1 { h } else { 0.0 },
        )
        .0;
        let g = Paper::point(C1, C3).1;
        for i in 0..2 {
            let fd = (plus[i] - minus[i]) / (2.0 * h);
            assert!(
                (fd - g[i][j]).abs() < 1e-7 * g[i][j].abs(),
                "{i} {j}: {fd} vs {}",
                g[i][j]
            );
        }
    }
    // The paper's printed frequencies.
    let f = Paper::point(C1, C3).0;
    assert!(
        (f[0] - 2.97).abs() < 0.005 && (f[1] - 5.71).abs() < 0.005,
        "{f:?}"
    );
}

#[test]
fn paper_beat_period_solved_for_c3_meets_it_and_other_starts_agree() {
    let p = Paper {
        targets: targets(&["beat-period=0.4s"]),
        vary_c1: false,
    };
    let b = Bounds {
        lower: vec![100f64.ln()],
        upper: vec![20000f64.ln()],
    };
    let d = design(&p, &b, &[C3.ln()], &Search::default()).unwrap();
    let best = &d.solutions[0];
    let (f, _) = Paper::point(C1, best.u[0].exp());
    assert!(((1.0 / (f[1] - f[0])) / 0.4 - 1.0).abs() < 1e-12);
    assert_eq!(d.dimension, 0);
    // Every reported solution meets it, the first is the nearest.
    for s in &d.solutions {
        let (f, _) = Paper::point(C1, s.u[0].exp());
        assert!(((1.0 / (f[1] - f[0])) / 0.4 - 1.0).abs() < 1e-12);
        assert!((s.u[0] - C3.ln()).abs() >= (best.u[0] - C3.ln()).abs());
    }
}

#[test]
fn paper_two_unknowns_one_target_traces_a_curve_of_solutions() {
    let p = Paper {
        targets: targets(&["beat-period=0.4s"]),
        vary_c1: true,
    };
    let b = Bounds {
        lower: vec![500f64.ln(), 500f64.ln()],
        upper: vec![8000f64.ln(), 8000f64.ln()],
    };
    let origin = [C1.ln(), C3.ln()];
    let d = design(&p, &b, &origin, &Search::default()).unwrap();
    let best = &d.solutions[0];
    // The minimum-change point: on the set, and its change is orthogonal
    // to the set's tangent (the gradient of T_b is parallel to u − u⁰).
    let r = p.rows(&best.u).unwrap();
    let grad = &r.jacobian[0];
    let du = [best.u[0] - origin[0], best.u[1] - origin[1]];
    let cross = du[0] * grad[1] - du[1] * grad[0];
    assert!(
        cross.abs() < 1e-10 * (du[0].hypot(du[1]) * grad[0].hypot(grad[1])),
        "{cross}"
    );
    let curve = d.curve.expect("a curve");
    for u in &curve.points {
        let (f, _) = Paper::point(u[0].exp(), u[1].exp());
        assert!(((1.0 / (f[1] - f[0])) / 0.4 - 1.0).abs() < 1e-12, "{u:?}");
        assert!((0..2).all(|j| u[j] >= b.lower[j] && u[j] <= b.upper[j]));
    }
}

#[test]
fn weights_decide_the_compromise_between_conflicting_targets() {
    // f = 3 Hz and f = 4 Hz at once: the weighted least-squares point of
    // ½(w1 (f/3 − 1))² + ½(w2 (f/4 − 1))² is f = (w1²/3 + w2²/4)/(w1²/9 + w2²/16).
    let p = Sdof {
        targets: targets(&["frequency1=3Hz@w=2", "frequency1=4Hz"]),
        mass: Some(1.0),
    };
    let b = sdof_bounds((1.0, 1e5), None);
    let s = solve(&p, &b, &[100f64.ln()], &Tolerances::default()).unwrap();
    assert_eq!(s.stop, Stop::Gradient);
    let f = s.u[0].exp().sqrt() / TWO_PI;
    let expected = (4.0 / 3.0 + 1.0 / 4.0) / (4.0 / 9.0 + 1.0 / 16.0);
    assert!((f / expected - 1.0).abs() < 1e-9, "{f} vs {expected}");
}

#[test]
fn separation_and_avoid_rows_are_zero_when_met_and_push_otherwise() {
    let t = targets(&["separation>=0.5Hz", "avoid=5.5:6.0Hz"]);
    let point = |f: Vec<f64>| ModalPoint {
        gradients: vec![vec![1.0]; f.len()],
        frequencies_hz: f,
    };
    let met = rows(&t, &point(vec![3.0, 5.0, 6.5]));
    assert_eq!(met.max_abs(), 0.0);
    let r = rows(&t, &point(vec![3.0, 3.2, 5.6]));
    // Pair (3.0, 3.2): 1 − 0.2/0.5 = 0.6; f = 5.6 in (5.5, 6.0): 0.1/0.5 = 0.2 from the lower edge.
    assert!((r.values[0] - 0.6).abs() < 1e-12, "{:?}", r.values);
    assert!((r.values[4] - 0.2).abs() < 1e-12, "{:?}", r.values);
    assert!(r.jacobian[4][0] > 0.0, "pushed to the lower edge");
}

#[test]
fn vary_errors_name_the_option_and_value() {
    let m = preset("paper").unwrap();
    let e = |t: &str| format!("{:#}", ErrorChain(parse_vary(&m, t).unwrap_err()));
    assert!(
        e("c4=1:2").contains("c4") && e("c4=1:2").contains("`c1`"),
        "{}",
        e("c4=1:2")
    );
    assert!(e("c3=500:100").contains("LO < HI"), "{}", e("c3=500:100"));
    assert!(e("c3=-5:100").contains("LO > 0"), "{}", e("c3=-5:100"));
    assert!(e("c3=1 kg:2 kg").contains("kg"), "{}", e("c3=1 kg:2 kg"));
    assert!(e("c3").contains("NAME=LO:HI"));
    let v = parse_vary(&m, "c3=1 N/cm:200 N/cm").unwrap();
    assert_eq!((v.lower_si, v.upper_si), (100.0, 20000.0));
}

#[test]
fn target_errors_name_the_target() {
    let e = |t: &str| format!("{:#}", ErrorChain(parse_target(t).unwrap_err()));
    assert!(
        e("beat-period=4kg").contains("beat-period=4kg"),
        "{}",
        e("beat-period=4kg")
    );
    assert!(
        e("frequency1=3s").contains("frequency"),
        "{}",
        e("frequency1=3s")
    );
    assert!(
        e("beat-perod=4s").contains("`beat-period`"),
        "{}",
        e("beat-perod=4s")
    );
    assert!(e("separation=1Hz").contains("separation>=D"));
    assert!(e("frequency0=1Hz").contains("N ≥ 1"));
    assert!(e("beat-period=4s@w=0").contains("W > 0"));
    let t = parse_target("avoid=5.5:6.0Hz").unwrap();
    assert_eq!(t.value, 6.0 - 5.5);
}

/// An error with its sources, as the CLI prints it.
struct ErrorChain(beatlab::Error);

impl std::fmt::Display for ErrorChain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.0)?;
        let mut s = std::error::Error::source(&self.0);
        while let Some(c) = s {
            write!(f, ": {c}")?;
            s = c.source();
        }
        Ok(())
    }
}

fn modes_of(study: &Study) -> Vec<f64> {
    study
        .modes(&ModesOptions::default())
        .unwrap()
        .modes
        .iter()
        .map(|m| m.frequency_hz)
        .collect()
}

// The model's own problem: Study::tune, each answer checked by a fresh
// Study::modes run of the model with the tuned values.

fn tune(model: &str, vary: &[&str], targets: &[&str]) -> beatlab::facade::TuneResult {
    let options = beatlab::facade::TuneOptions {
        vary: vary.iter().map(|s| s.to_string()).collect(),
        targets: targets.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    Study::load(model).unwrap().tune(&options).unwrap()
}

fn tuned_study(model: &str, r: &beatlab::facade::TuneResult) -> Study {
    let mut s = Study::load(model).unwrap();
    for (name, value) in r.tuned_values() {
        s.set(&format!("{name}={value}")).unwrap();
    }
    s
}

#[test]
fn paper_c3_for_a_beat_period_agrees_with_the_closed_form_and_a_fresh_modes_run() {
    let r = tune("paper", &["c3=100:20000"], &["beat-period=0.4s"]);
    assert_eq!(r.status, beatlab::facade::TuneStatus::Met);
    // One unknown, one target: no other point to choose from.
    assert_eq!(
        r.answer.least_change,
        beatlab::facade::LeastChange::Isolated
    );
    let f = modes_of(&tuned_study("paper", &r));
    assert!(((1.0 / (f[1] - f[0])) / 0.4 - 1.0).abs() < 1e-10, "{f:?}");
    // The same c3 as the characteristic polynomial's solve.
    let p = Paper {
        targets: targets(&["beat-period=0.4s"]),
        vary_c1: false,
    };
    let b = Bounds {
        lower: vec![100f64.ln()],
        upper: vec![20000f64.ln()],
    };
    let closed = design(&p, &b, &[C3.ln()], &Search::default()).unwrap();
    let c3 = r.answer.parameters_si["c3"];
    assert!(
        (c3 / closed.solutions[0].u[0].exp() - 1.0).abs() < 1e-10,
        "{c3}"
    );
}

#[test]
fn written_preset_model_meets_the_target_when_loaded_again() {
    let r = tune("paper", &["c3=100:20000"], &["beat-period=0.4s"]);
    let source = beatlab::facade::preset_source("paper").unwrap();
    let original = preset("paper").unwrap();
    let text =
        beatlab::facade::rewrite_parameters(source, &original, &r.tuned_values(), None).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tuned.toml");
    std::fs::write(&path, &text).unwrap();
    let f = modes_of(&Study::load(path.to_str().unwrap()).unwrap());
    assert!(((1.0 / (f[1] - f[0])) / 0.4 - 1.0).abs() < 1e-10, "{f:?}");
    // Only c3's line changed, in its own unit.
    let changed: Vec<_> = source
        .lines()
        .zip(text.lines())
        .filter(|(a, b)| a != b)
        .collect();
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert!(changed[0].1.starts_with("c3 = \"") && changed[0].1.ends_with(" N/cm\""));
}

#[test]
fn chain_minimum_change_in_k_and_m_is_the_hand_derived_one() {
    // f1 = 2√(k/m) sin(π/12)/2π depends on k/m only: the nearest point to
    // (100, 1) changes ln k and ln m by ±half the gap.
    let r = tune("chain", &["k=1:10000", "m=0.01:100"], &["frequency1=3Hz"]);
    let s = 2.0 * PI * 3.0 / (2.0 * (PI / 12.0).sin()) / 10.0;
    assert!((r.answer.parameters_si["k"] / (100.0 * s) - 1.0).abs() < 1e-10);
    assert!((r.answer.parameters_si["m"] / (1.0 / s) - 1.0).abs() < 1e-10);
    assert_eq!(r.solution_set_dimension, 1);
    assert_eq!(r.answer.least_change, beatlab::facade::LeastChange::Reached);
    let curve = r.curve.expect("a curve");
    for p in &curve.points {
        let f = modes_of(
            &Study::load("chain")
                .unwrap()
                .with(&format!("k={}", p.parameters_si["k"]))
                .unwrap()
                .with(&format!("m={}", p.parameters_si["m"]))
                .unwrap(),
        );
        assert!((f[0] / 3.0 - 1.0).abs() < 1e-10, "{p:?}");
    }
}

#[test]
fn a_band_c3_cannot_leave_is_unmet_at_a_bound() {
    // f2 of the paper barely moves with c3 (5.71 Hz at c3 = 100 and 3000 N/m):
    // no c3 in the bounds takes it out of (5.5, 6.0).
    let r = tune("paper", &["c3=100:20000"], &["avoid=5.5:6.0Hz"]);
    assert_eq!(r.status, beatlab::facade::TuneStatus::Unmet);
    assert_eq!(r.answer.active_bounds.len(), 1);
}

#[test]
fn unreachable_target_is_the_closest_point_at_its_bound() {
    let r = tune("paper", &["c3=100:200"], &["frequency1=10Hz"]);
    assert_eq!(r.status, beatlab::facade::TuneStatus::Unmet);
    assert!(r.solutions.is_empty());
    let b = &r.answer.active_bounds[0];
    assert_eq!(
        (b.parameter.as_str(), b.bound, b.value_si),
        ("c3", "upper", 200.0)
    );
    // The residual is the fresh run's f1 at c3 = 200 against 10 Hz.
    let f = modes_of(&Study::load("paper").unwrap().with("c3=200").unwrap());
    assert!((r.answer.targets[0].relative_error - (1.0 - f[0] / 10.0)).abs() < 1e-12);
}

#[test]
fn avoid_and_separation_move_the_paper_out_of_a_band() {
    // f2 = 5.71 Hz is inside (5.5, 6.0): c2 moves it out (c3 cannot, see
    // below), with f2 − f1 ≥ 2 Hz.
    let r = tune(
        "paper",
        &["c2=100:20000"],
        &["avoid=5.5:6.0Hz", "separation>=2Hz"],
    );
    assert_eq!(r.status, beatlab::facade::TuneStatus::Met);
    let f = modes_of(&tuned_study("paper", &r));
    assert!(
        f.iter()
            .all(|&x| x <= 5.5 * (1.0 + 1e-10) || x >= 6.0 * (1.0 - 1e-10)),
        "{f:?}"
    );
    assert!(f[1] - f[0] >= 2.0 * (1.0 - 1e-10), "{f:?}");
}

/// A fixed–fixed chain of 20 unit masses on springs k1 … k21 = 1000(1 + i/20) N/m.
fn chain20() -> beatlab::model::Model {
    use beatlab::model::ElementKind::{Inertia, Spring};
    let names: Vec<String> = (1..=20).map(|i| format!("q{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut m = beatlab::model::Model::new("chain20", &refs)
        .unwrap()
        .with_parameter("m", "1")
        .unwrap();
    for i in 1..=21 {
        m = m
            .with_parameter(
                &format!("k{i}"),
                &format!("{}", 1000.0 * (1.0 + i as f64 / 20.0)),
            )
            .unwrap();
    }
    for q in &refs {
        m = m.with_element(Inertia, q, "m", &[(q, "1")]).unwrap();
    }
    m = m.with_element(Spring, "k1", "k1", &[("q1", "1")]).unwrap();
    for i in 2..=20 {
        let (a, b) = (format!("q{i}"), format!("q{}", i - 1));
        let k = format!("k{i}");
        m = m
            .with_element(Spring, &k, &k, &[(&a, "1"), (&b, "-1")])
            .unwrap();
    }
    m.with_element(Spring, "k21", "k21", &[("q20", "1")])
        .unwrap()
}

#[test]
fn chain20_five_frequencies_over_ten_springs_are_met_in_a_fresh_run() {
    let study = Study::new(chain20());
    let f0 = modes_of(&study);
    let texts: Vec<String> = (0..5)
        .map(|j| format!("frequency{}={}Hz", j + 1, 1.05 * f0[j]))
        .collect();
    let options = beatlab::facade::TuneOptions {
        vary: (1..=10).map(|i| format!("k{i}=100:1e5")).collect(),
        targets: texts,
        ..Default::default()
    };
    let r = study.tune(&options).unwrap();
    assert_eq!(r.status, beatlab::facade::TuneStatus::Met);
    assert_eq!(r.solution_set_dimension, 5);
    let mut tuned = study.clone();
    for (name, value) in r.tuned_values() {
        tuned.set(&format!("{name}={value}")).unwrap();
    }
    let f = modes_of(&tuned);
    for j in 0..5 {
        assert!((f[j] / (1.05 * f0[j]) - 1.0).abs() < 1e-10, "{j}: {f:?}");
    }
}
