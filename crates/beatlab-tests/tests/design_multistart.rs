//! The multistart of target solving (`design/targets/multistart.rs`): the
//! basins do not lose a distinct solution (against projecting every end in
//! full), one solution per connected feasible region with one-sided targets
//! only (the SDOF f = √(k/m)/2π, every region by hand), and the split run
//! (`Study::tune_ends` on blocks of starts, `Study::tune_merge`) equal to
//! `Study::tune`.

use beatlab::design::targets::{
    design, distance, nearest, parse_target, rows, solve_all, starts, Bounds, ModalPoint, Problem,
    Rows, Search, Stop, Target, Tolerances, MERGE_DISTANCE,
};
use beatlab::facade::{Study, TuneEnds, TuneOptions};
use std::f64::consts::PI;

/// An SDOF of stiffness k (and mass m when varied): u = (ln k[, ln m]).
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
        let f = (k / m).sqrt() / (2.0 * PI);
        let mut gradient = vec![f / 2.0];
        if self.mass.is_none() {
            gradient.push(-f / 2.0);
        }
        Ok(rows(
            &self.targets,
            &ModalPoint {
                frequencies_hz: vec![f],
                gradients: vec![gradient],
            },
        ))
    }
}

fn sdof(texts: &[&str], mass: Option<f64>) -> Sdof {
    Sdof {
        targets: texts.iter().map(|t| parse_target(t).unwrap()).collect(),
        mass,
    }
}

fn frequency(k: f64, m: f64) -> f64 {
    (k / m).sqrt() / (2.0 * PI)
}

#[test]
fn one_sided_targets_give_one_solution_per_feasible_region() {
    // f ≥ 4 Hz over (ln k, ln m): the half-plane ln k − ln m ≥ 2 ln(8π), one
    // convex region. Before the rule every feasible start was a solution.
    let p = sdof(&["frequency1>=4Hz"], None);
    let b = Bounds {
        lower: vec![10f64.ln(), 0.1f64.ln()],
        upper: vec![1e5f64.ln(), 10f64.ln()],
    };
    let origin = [100f64.ln(), 1f64.ln()];
    let d = design(&p, &b, &origin, &Search::default()).unwrap();
    let ends = solve_all(&p, &b, &starts(&b, &origin, 16, 28), &Tolerances::default());
    let met: Vec<_> = ends.iter().filter(|s| s.stop == Stop::Met).collect();
    assert!(met.len() > 1, "several feasible ends: {}", met.len());
    assert_eq!(d.solutions.len(), 1, "{:?}", d.solutions);
    // The region's least-change end is kept, and no feasible point is nearer
    // u⁰ than the line's distance |2 ln(8π) − (ln k⁰ − ln m⁰)|/√2.
    let best = met
        .iter()
        .map(|s| distance(&s.u, &origin))
        .fold(f64::INFINITY, f64::min);
    let got = distance(&d.solutions[0].u, &origin);
    assert_eq!(got, best);
    let line = (2.0 * (8.0 * PI).ln() - 100f64.ln()).abs() / 2f64.sqrt();
    assert!(got >= line * (1.0 - 1e-12), "{got} < {line}");
    let u = &d.solutions[0].u;
    assert!(frequency(u[0].exp(), u[1].exp()) >= 4.0 * (1.0 - 1e-12));

    // No f in (2, 3) Hz with k alone (m = 1): two intervals of k, (k_lo, (4π)²]
    // and [(6π)², k_hi), so two solutions, one each side of the band.
    let p = sdof(&["avoid=2:3Hz"], Some(1.0));
    let b = Bounds {
        lower: vec![10f64.ln()],
        upper: vec![1e3f64.ln()],
    };
    let origin = [(2.0 * PI * 2.4_f64).powi(2).ln()];
    let d = design(&p, &b, &origin, &Search::default()).unwrap();
    let f: Vec<f64> = d
        .solutions
        .iter()
        .map(|s| frequency(s.u[0].exp(), 1.0))
        .collect();
    assert_eq!(f.len(), 2, "{f:?}");
    // 2.4 Hz is nearer the band's lower edge: the answer is at it.
    assert!(
        f[0] <= 2.0 * (1.0 + 1e-12) && f[1] >= 3.0 * (1.0 - 1e-12),
        "{f:?}"
    );
}

/// A fixed–fixed chain of 20 unit masses on springs k_i = 1000(1 + i/20) N/m
/// (bench/tune.sh's chain).
fn chain20() -> Study {
    use beatlab::model::ElementKind::{Inertia, Spring};
    let names: Vec<String> = (1..=20).map(|i| format!("q{i}")).collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut m = beatlab::model::Model::new("chain20", &refs)
        .unwrap()
        .with_parameter("m", "1")
        .unwrap();
    for i in 1..=21 {
        let k = format!("{}", 1000.0 * (1.0 + i as f64 / 20.0));
        m = m.with_parameter(&format!("k{i}"), &k).unwrap();
    }
    for q in &refs {
        m = m.with_element(Inertia, q, "m", &[(q, "1")]).unwrap();
    }
    m = m.with_element(Spring, "k1", "k1", &[("q1", "1")]).unwrap();
    for i in 2..=20 {
        let (a, b, k) = (format!("q{i}"), format!("q{}", i - 1), format!("k{i}"));
        m = m
            .with_element(Spring, &k, &k, &[(&a, "1"), (&b, "-1")])
            .unwrap();
    }
    Study::new(
        m.with_element(Spring, "k21", "k21", &[("q20", "1")])
            .unwrap(),
    )
}

fn chain_options(starts: usize) -> TuneOptions {
    let f0: Vec<f64> = chain20()
        .modes(&Default::default())
        .unwrap()
        .modes
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    TuneOptions {
        vary: (1..=10).map(|i| format!("k{i}=100:1e5")).collect(),
        targets: (0..5)
            .map(|j| format!("frequency{}={}Hz", j + 1, 1.05 * f0[j]))
            .collect(),
        search: Search {
            starts,
            ..Search::default()
        },
    }
}

#[test]
fn basins_lose_no_solution_of_projecting_every_end_in_full() {
    let study = chain20();
    let options = chain_options(8);
    let r = study.tune(&options).unwrap();
    // Independently: every met end projected in full, no basin, then the
    // 1e-6 rule.
    let model = study.model().clone();
    let varied: Vec<_> = options
        .vary
        .iter()
        .map(|v| beatlab::design::targets::parse_vary(&model, v).unwrap())
        .collect();
    let targets: Vec<_> = options
        .targets
        .iter()
        .map(|t| parse_target(t).unwrap())
        .collect();
    let p = beatlab::facade::ModelProblem::new(model, varied, targets).unwrap();
    let (b, o, tol) = (p.bounds(), p.origin(), Tolerances::default());
    let mut full: Vec<Vec<f64>> = Vec::new();
    for end in solve_all(&p, &b, &starts(&b, &o, 8, 28), &tol) {
        assert_eq!(end.stop, Stop::Met);
        let s = nearest(&p, &b, &o, end, &tol);
        let same = |f: &Vec<f64>| {
            f.iter()
                .zip(&s.u)
                .all(|(a, b)| (a - b).abs() <= MERGE_DISTANCE)
        };
        if !full.iter().any(same) {
            full.push(s.u);
        }
    }
    assert_eq!(r.solutions.len(), full.len());
    for (name, &v) in &r.answer.parameters_si {
        let j: usize = name[1..].parse::<usize>().unwrap() - 1;
        assert!((v.ln() - full[0][j]).abs() <= MERGE_DISTANCE, "{name}");
    }
}

#[test]
fn tune_merged_from_blocks_of_starts_equals_tune() {
    let study = Study::load("paper").unwrap();
    let options = TuneOptions {
        vary: vec!["c1=500:8000".into(), "c3=500:8000".into()],
        targets: vec!["beat-period=0.4s".into()],
        search: Search {
            starts: 9,
            ..Search::default()
        },
    };
    let whole = study.tune(&options).unwrap();
    let mut ends = TuneEnds::default();
    for r in [5..9, 0..2, 2..5] {
        ends.extend(study.tune_ends(&options, r).unwrap());
    }
    assert_eq!(study.tune_merge(&options, &ends).unwrap(), whole);
    // Every start once.
    let mut short = study.tune_ends(&options, 0..8).unwrap();
    let err = study.tune_merge(&options, &short).unwrap_err();
    assert!(format!("{err:?}").contains("start 8 missing"), "{err:?}");
    short.extend(study.tune_ends(&options, 7..9).unwrap());
    let err = study.tune_merge(&options, &short).unwrap_err();
    assert!(format!("{err:?}").contains("start 7"), "{err:?}");
    assert!(study.tune_ends(&options, 3..10).is_err());
}
