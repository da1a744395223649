//! The self-check of the damped (non-classical) modes is the backward error
//! η(λ, x) = ‖(λ²M + λC + K)x‖/((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖x‖) of the
//! quadratic eigenproblem, with tolerance 64·2n·ε (src/damping/backward.rs).
//! Issue 24 item 18: the unscaled state-space solve refused 10 of 40 points
//! of an ordinary 3-mass chain (η = 5.3e-12 > 1.02e-12). Here: that chain
//! over 40 values of k2, 10⁴ random damped models (none refused), and
//! corrupted eigenpairs (refused).

mod common;

use beatlab::damping::{DampedAnalysis, Damping, DampingClass};
use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;
use beatlab::model::{Model, System};
use beatlab::rules::damped_backward_error_tolerance;
use common::damped::run;

const CHAIN: &str = include_str!("fixtures/issue24-chain.toml");

/// A tiny LCG (Knuth's MMIX constants), uniform in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Log-uniform in [lo, hi].
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + self.next() * (hi.ln() - lo.ln())).exp()
    }
    fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }
}

#[test]
fn the_issue_chain_is_accepted_at_every_k2_with_backward_errors_of_order_epsilon() {
    let mut worst = 0.0f64;
    for spacing in ["log", "linear"] {
        for i in 0..40 {
            let t = i as f64 / 39.0;
            let k2 = match spacing {
                "log" => 1e3 * 100f64.powf(t),
                _ => 1e3 + t * 99e3,
            };
            let mut model = Model::from_toml(CHAIN).unwrap();
            model.set_parameter("k2", k2).unwrap();
            let r = run(model);
            assert_eq!(r.damping.class, DampingClass::NonClassical);
            let d = DampedAnalysis::new(&r.system, &r.modal, &r.damping)
                .unwrap_or_else(|e| panic!("k2 = {k2} N/m refused: {e}"));
            assert_eq!(d.modes.len(), 3, "three oscillatory modes at k2 = {k2}");
            assert!(d.checks.tolerance == damped_backward_error_tolerance(3));
            worst = worst.max(d.checks.residual_max);
        }
    }
    println!(
        "issue chain: max η = {worst:e} = {:.2}·ε",
        worst / f64::EPSILON
    );
    // Was up to 5.3e-12 = 2.4e4·ε (unscaled state space).
    // Measured 5.4·ε; the tolerance is 64·6·ε = 384·ε.
    assert!(worst <= 16.0 * f64::EPSILON, "max η = {worst:e}");
}

/// A random damped model: n masses (0.1–100 kg) on a chain grounded at
/// the first, with random extra springs (10²–10⁷ N/m) and 1–3 dampers
/// between random pairs or to ground, each sized for a damping ratio
/// ζ = c/(2√(k m)) in 10⁻⁴–10 (light to heavily overdamped); one model in
/// ten has a loss factor η ≤ 0.1 as well (complex QZ).
fn random_model(rng: &mut Lcg) -> (System, ModalAnalysis, Damping) {
    let n = 2 + rng.below(9);
    let masses: Vec<f64> = (0..n).map(|_| rng.log(0.1, 100.0)).collect();
    let mut m = Matrix::zeros(n);
    for (i, mi) in masses.iter().enumerate() {
        m[(i, i)] = *mi;
    }
    let mut k = Matrix::zeros(n);
    let mut c = Matrix::zeros(n);
    // An element between i and j (j = n: ground) adds v·hhᵀ.
    let add = |a: &mut Matrix, i: usize, j: usize, v: f64| {
        a[(i, i)] += v;
        if j < n {
            a[(j, j)] += v;
            a[(i, j)] -= v;
            a[(j, i)] -= v;
        }
    };
    let mut springs = Vec::new();
    springs.push((0, n, rng.log(1e2, 1e7)));
    for i in 1..n {
        springs.push((i - 1, i, rng.log(1e2, 1e7)));
    }
    for _ in 0..rng.below(n) {
        let (i, j) = (rng.below(n), rng.below(n + 1));
        if i != j {
            springs.push((i, j, rng.log(1e2, 1e7)));
        }
    }
    for &(i, j, v) in &springs {
        add(&mut k, i, j, v);
    }
    for _ in 0..1 + rng.below(3) {
        let (i, j) = (rng.below(n), rng.below(n + 1));
        if i == j {
            continue;
        }
        let (_, _, ks) = springs[rng.below(springs.len())];
        let zeta = rng.log(1e-4, 10.0);
        add(&mut c, i, j, zeta * 2.0 * (ks * masses[i]).sqrt());
    }
    let eta = if rng.below(10) == 0 {
        rng.next() * 0.1
    } else {
        0.0
    };
    let names = (1..=n).map(|i| format!("x{i}")).collect();
    let system = System::new(names, m, k).unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let damping = Damping {
        matrix: Some(c),
        loss_factor: eta,
        class: DampingClass::NonClassical,
        commutator: 0.0,
        coupling: None,
    };
    (system, modal, damping)
}

#[test]
fn ten_thousand_random_damped_models_pass_and_corrupted_eigenpairs_are_refused() {
    let mut rng = Lcg(0x5eed_2024);
    let (mut worst, mut worst_over_n) = (0.0f64, 0.0f64);
    let start = std::time::Instant::now();
    let (mut corrupted_values, mut corrupted_vectors, mut refused_vectors) = (0, 0, 0);
    for trial in 0..10_000 {
        let (system, modal, damping) = random_model(&mut rng);
        let n = system.dof();
        let d = DampedAnalysis::new(&system, &modal, &damping)
            .unwrap_or_else(|e| panic!("model {trial} (n = {n}) refused: {e}"));
        worst = worst.max(d.checks.residual_max);
        worst_over_n = worst_over_n.max(d.checks.residual_max / (2 * n) as f64);
        if trial % 10 != 0 {
            continue;
        }
        // The eigenvalue of largest |λ|, off by a relative 1e-8 (η rises to
        // ≥ 18× the tolerance, measured). A small eigenvalue of a graded
        // model can move by 1e-8 within the normwise backward error (its
        // condition number is large), so it is not the probe.
        let top = (0..d.modes.len())
            .max_by(|&a, &b| {
                d.modes[a]
                    .natural_omega_rad_s
                    .total_cmp(&d.modes[b].natural_omega_rad_s)
            })
            .unwrap();
        let mut bad = d.clone();
        for v in bad.modes[top].eigenvalue_complex.iter_mut() {
            *v *= 1.0 + 1e-8;
        }
        assert!(
            bad.verify(&system, &modal, &damping).is_err(),
            "model {trial}: a 1e-8 error in λ{} passed",
            top + 1
        );
        corrupted_values += 1;
        // Each shape component of that mode in turn, off by 1e-8 (relative
        // to the largest, 1). A component whose column of Q(λ) nearly
        // vanishes (a mode localised on a light mass, λ²mⱼ ≈ −kⱼⱼ) moves η
        // less than the tolerance: the corrupted pair is then still an
        // exact eigenpair of a problem within 64·2n·ε of the model's, and
        // refusing it would refuse a backward-stable result. So: every
        // model refuses some component's corruption, and nearly all
        // components' (measured 99.7 %).
        let mut refused_here = 0;
        for j in 0..n {
            let mut bad = d.clone();
            bad.modes[top].shape_complex.as_mut().unwrap()[j][0] += 1e-8;
            if bad.verify(&system, &modal, &damping).is_err() {
                refused_here += 1;
            }
            corrupted_vectors += 1;
        }
        assert!(
            refused_here > 0,
            "model {trial}: no 1e-8 error in a component of mode {} was refused",
            top + 1
        );
        refused_vectors += refused_here;
    }
    assert_eq!(corrupted_values, 1000);
    let share = refused_vectors as f64 / corrupted_vectors as f64;
    assert!(
        share >= 0.99,
        "{refused_vectors} of {corrupted_vectors} refused"
    );
    println!(
        "max η = {worst:e} = {:.2}·ε; max η/(2n) = {:.3}·ε; components refused {refused_vectors}/{corrupted_vectors}",
        worst / f64::EPSILON,
        worst_over_n / f64::EPSILON
    );
    println!("{:.2} s", start.elapsed().as_secs_f64());
    // The tolerance is 64·2n·ε; the measured worst sits far below it.
    // Measured max η/(2n) = 1.5·ε (max η = 8.1·ε).
    assert!(
        worst_over_n <= 8.0 * f64::EPSILON,
        "max η/(2n) = {worst_over_n:e}"
    );
}
