//! Models written as energies: derived M and K against the element form
//! and closed forms, equilibria (given, solved, refused), and the nonlinear
//! motion against the complete elliptic integral and energy conservation.

mod common;

use beatlab::error::{ModelError, NumericError};
use beatlab::integrate::{Method, Rk45Options, StepControl};
use beatlab::modal::ModalAnalysis;
use beatlab::model::Model;
use beatlab::response::TimeGrid;
use beatlab::simulation::{Simulation, SimulationSpec};
use beatlab::spectrum::Window;
use beatlab::study::{BeatMap, ParamRange, Quantity, Spacing};
use beatlab::Error;
use common::{assert_rel, model_path};

/// The sweep of `range` over `model` by the facade (the dense solver).
fn sweep_of(
    model: &beatlab::model::Model,
    range: &beatlab::facade::ParamRange,
) -> beatlab::Result<beatlab::facade::SweepResult> {
    beatlab::Study::new(model.clone()).sweep(range, &Default::default())
}

fn shipped(name: &str) -> Model {
    Model::from_path(&model_path(&format!("{name}.toml"))).unwrap()
}

fn omegas(model: &Model) -> Vec<f64> {
    let modal = ModalAnalysis::new(&model.assemble().unwrap()).unwrap();
    modal.modes.iter().map(|m| m.omega_rad_s).collect()
}

/// ω² = (B ∓ √(B² − 4AC))/(2A), as (ω1, ω2).
fn quadratic_roots(a: f64, b: f64, c: f64) -> (f64, f64) {
    let d = (b * b - 4.0 * a * c).sqrt();
    // The smaller root from Vieta's formula, free of cancellation.
    let big = (b + d) / (2.0 * a);
    ((c / (a * big)).sqrt(), big.sqrt())
}

fn param(model: &Model, name: &str) -> f64 {
    model.parameter_values()[model.parameter_index(name).unwrap()]
}

#[test]
fn the_papers_energies_give_the_presets_matrices() {
    let preset = Model::load("paper").unwrap().assemble().unwrap();
    let energies = shipped("paper-energies").assemble().unwrap();
    for (a, b) in [
        (&energies.mass_matrix, &preset.mass_matrix),
        (&energies.stiffness_matrix, &preset.stiffness_matrix),
    ] {
        let scale = b.max_abs();
        for (x, y) in a.as_slice().iter().zip(b.as_slice()) {
            assert!((x - y).abs() <= 1e-14 * scale, "{x} vs {y}");
        }
    }
    // And at other parameter values (R cancels exactly from the rolling term).
    let mut e = shipped("paper-energies");
    let mut p = Model::load("paper").unwrap();
    for (name, v) in [("m3", 13.0), ("R", 2.5), ("c3", 123.0)] {
        e.set_parameter(name, v).unwrap();
        p.set_parameter(name, v).unwrap();
    }
    let (a, b) = (e.assemble().unwrap(), p.assemble().unwrap());
    for (x, y) in [
        (&a.mass_matrix, &b.mass_matrix),
        (&a.stiffness_matrix, &b.stiffness_matrix),
    ] {
        for (u, w) in x.as_slice().iter().zip(y.as_slice()) {
            assert!((u - w).abs() <= 1e-14 * y.max_abs(), "{u} vs {w}");
        }
    }
}

#[test]
fn energies_and_elements_add() {
    // The paper's T as an expression, its springs as elements.
    let text = r#"
coordinates = ["x1", "x2"]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*(x1' + x2'/2)^2 + 1/2*(m3*R^2/2)*((x1' + x2'/2)/R)^2"
potential = "1/2*c3*(x1 + x2/2)^2"
[parameters]
m1 = 2
m2 = 3
m3 = 8
R = 0.4
c1 = 2000
c2 = 4000
c3 = 3000
[[spring]]
value = "c1"
stretch = { x1 = 1 }
[[spring]]
value = "c2"
stretch = { x2 = 1 }
"#;
    let mixed = Model::from_toml(text).unwrap().assemble().unwrap();
    let preset = Model::load("paper").unwrap().assemble().unwrap();
    for (x, y) in [
        (&mixed.mass_matrix, &preset.mass_matrix),
        (&mixed.stiffness_matrix, &preset.stiffness_matrix),
    ] {
        for (u, w) in x.as_slice().iter().zip(y.as_slice()) {
            assert!((u - w).abs() <= 1e-14 * y.max_abs(), "{u} vs {w}");
        }
    }
}

#[test]
fn coupled_pendulums_with_gravity_match_their_closed_form() {
    let model = shipped("pendulums-energies");
    let [m, l, g, k, a] = ["m", "L", "g", "k", "a"].map(|n| param(&model, n));
    let w = omegas(&model);
    assert_rel(w[0], (g / l).sqrt(), 1e-12, "in phase");
    assert_rel(
        w[1],
        (g / l + 2.0 * k * a * a / (m * l * l)).sqrt(),
        1e-12,
        "antiphase",
    );
    // The same as the element preset.
    let preset = omegas(&Model::load("pendulums").unwrap());
    assert_rel(w[1], preset[1], 1e-13, "against the preset");
}

#[test]
fn double_pendulum_linearised_frequencies() {
    let mut model = shipped("double-pendulum");
    let w = omegas(&model);
    let g = 9.81;
    assert_rel(w[0], ((2.0 - 2f64.sqrt()) * g).sqrt(), 1e-12, "ω1, equal");
    assert_rel(w[1], ((2.0 + 2f64.sqrt()) * g).sqrt(), 1e-12, "ω2, equal");
    // Unequal masses and lengths: the general characteristic equation.
    for (name, v) in [("m1", 3.0), ("m2", 0.7), ("L1", 0.6), ("L2", 1.3)] {
        model.set_parameter(name, v).unwrap();
    }
    let (m1, m2, l1, l2) = (3.0, 0.7, 0.6, 1.3);
    let (w1, w2) = quadratic_roots(
        m1 * m2 * l1 * l1 * l2 * l2,
        (m1 + m2) * m2 * g * l1 * l2 * (l1 + l2),
        (m1 + m2) * m2 * g * g * l1 * l2,
    );
    let w = omegas(&model);
    assert_rel(w[0], w1, 1e-12, "ω1");
    assert_rel(w[1], w2, 1e-12, "ω2");
}

#[test]
fn pendulum_on_a_cart_whose_kinetic_energy_depends_on_the_angle() {
    let model = shipped("pendulum-cart");
    let [mc, m, l, k, g] = ["mc", "m", "L", "k", "g"].map(|n| param(&model, n));
    let (w1, w2) = quadratic_roots(mc * l, k * l + (mc + m) * g, k * g);
    let w = omegas(&model);
    assert_rel(w[0], w1, 1e-12, "ω1");
    assert_rel(w[1], w2, 1e-12, "ω2");
    let s = model.assemble().unwrap();
    assert_rel(s.mass_matrix[(0, 1)], m * l, 1e-15, "a12 = m·L·cos 0");
}

#[test]
fn a_solved_equilibrium_matches_its_closed_form() {
    let model = shipped("pendulum-pushed");
    let [m, l, g, f] = ["m", "L", "g", "F"].map(|n| param(&model, n));
    let q = model.equilibrium().unwrap().unwrap();
    assert_rel(q[0], (f / (m * g)).atan(), 1e-13, "θ* = atan(F/(m·g))");
    let w = omegas(&model);
    assert_rel(
        w[0],
        ((g * g + (f / m).powi(2)).sqrt() / l).sqrt(),
        1e-12,
        "ω",
    );
    // Light bobs hang far out (θ* → π/2): from θ = 0 the first Newton step
    // F/(m·g) overshoots past the next maximum of U; a step that raises U is
    // refused, so the iteration still walks down to θ* (it had climbed,
    // accepted for lowering |∂U/∂θ| alone, and ended at θ = −2e15).
    for mass in [0.05, 0.1, 0.2, 0.5, 5.0] {
        let mut light = model.clone();
        light.apply_override(&format!("m={mass}")).unwrap();
        let q = light.equilibrium().unwrap().unwrap();
        assert_rel(
            q[0],
            (f / (mass * g)).atan(),
            1e-13,
            &format!("θ* at m = {mass} kg"),
        );
    }
    // A spring hanging under gravity: x* = m·g/k from any guess.
    for guess in ["0", "-3", "7"] {
        let text = format!(
            "coordinates = [\"x\"]\nkinetic = \"1/2*m*x'^2\"\npotential = \"1/2*k*x^2 - m*g*x\"\nequilibrium = \"solve\"\nequilibrium_guess = {{ x = {guess} }}\n[parameters]\nm = 2\nk = 300\ng = 9.81\n"
        );
        let model = Model::from_toml(&text).unwrap();
        let x = model.equilibrium().unwrap().unwrap()[0];
        assert_rel(x, 2.0 * 9.81 / 300.0, 1e-14, "x* = m·g/k");
    }
}

fn hanging_spring(equilibrium: &str) -> String {
    format!(
        "coordinates = [\"x\", \"y\"]\nkinetic = \"1/2*m*(x'^2 + y'^2)\"\npotential = \"1/2*k*x^2 + 1/2*k*y^2 - m*g*y\"\nequilibrium = {equilibrium}\n[parameters]\nm = 2\nk = 300\ng = 9.81\n"
    )
}

#[test]
fn a_given_equilibrium_is_checked() {
    let right = Model::from_toml(&hanging_spring("{ y = \"m*g/k\" }")).unwrap();
    assert_eq!(
        right.equilibrium().unwrap().unwrap(),
        vec![0.0, 2.0 * 9.81 / 300.0]
    );
    right.assemble().unwrap();
    // Checked when the model is read, so a file's error names the file.
    let e = Model::from_toml(&hanging_spring("{ y = 0.05 }")).unwrap_err();
    match e.root() {
        Error::Model(ModelError::NotAnEquilibrium {
            coordinate,
            derivative,
            ..
        }) => {
            assert_eq!(coordinate, "y");
            assert_rel(*derivative, 300.0 * 0.05 - 2.0 * 9.81, 1e-14, "∂U/∂y");
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("equilibrium = \"solve\""), "{e}");
    // The default, q = 0, is checked too: gravity pulls y away from it.
    let e = Model::from_toml(&hanging_spring("{ x = 0 }").replace("equilibrium = { x = 0 }\n", ""))
        .unwrap_err();
    assert!(e.to_string().contains("∂U/∂y = -19.62 at"), "{e}");
}

#[test]
fn an_unstable_equilibrium_is_refused_with_its_negative_eigenvalue() {
    let text = "coordinates = [\"th\"]\nkinetic = \"1/2*m*L^2*th'^2\"\npotential = \"-m*g*L*cos(th)\"\nequilibrium = { th = \"pi\" }\n[parameters]\nm = 1\nL = 2\ng = 9.81\n";
    let e = Model::from_toml(text).unwrap().assemble().unwrap_err();
    match e.root() {
        Error::Model(ModelError::UnstableEquilibrium { min_eigenvalue, .. }) => {
            assert_rel(*min_eigenvalue, -9.81 * 2.0, 1e-12, "K = m·g·L·cos π");
        }
        other => panic!("{other}"),
    }
    assert!(e.to_string().contains("unstable"), "{e}");
}

#[test]
fn no_equilibrium_is_an_error_that_says_so() {
    // U = e⁻ˣ falls for ever: there is no equilibrium to find.
    let text = "coordinates = [\"x\"]\nkinetic = \"1/2*x'^2\"\npotential = \"exp(-x)\"\nequilibrium = \"solve\"\n";
    let e = Model::from_toml(text).unwrap_err();
    assert!(
        matches!(
            e.root(),
            Error::Numeric(NumericError::EquilibriumNotFound { .. })
        ),
        "{e}"
    );
}

#[test]
fn sweeps_and_maps_re_solve_the_equilibrium() {
    let model = shipped("pendulum-pushed");
    let r = ParamRange::parse("F=0:20:9", Spacing::Linear, &model).unwrap();
    let sweep = sweep_of(&model, &r).unwrap();
    for (f, p) in sweep.values.iter().zip(&sweep.points) {
        let want = ((9.81f64.powi(2) + f * f).sqrt()).sqrt();
        assert_rel(
            p.modes[0].omega_rad_s,
            want,
            1e-12,
            &format!("ω at F = {f}"),
        );
    }
    // A map over the energies' own parameters equals the element preset's.
    let energies = shipped("pendulums-energies");
    let preset = Model::load("pendulums").unwrap();
    let ranges = |m: &Model| {
        (
            ParamRange::parse("k=1:50:7", Spacing::Linear, m).unwrap(),
            ParamRange::parse("L=0.5:2:5", Spacing::Linear, m).unwrap(),
        )
    };
    let (ex, ey) = ranges(&energies);
    let (px, py) = ranges(&preset);
    let a = BeatMap::new(&energies, ex, ey, Quantity::BeatPeriod).unwrap();
    let b = BeatMap::new(&preset, px, py, Quantity::BeatPeriod).unwrap();
    let [ny, nx] = a.shape();
    let (mut va, mut vb) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
    let (mut ga, mut gb) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
    a.compute_rows(0..ny, &mut va, &mut ga).unwrap();
    b.compute_rows(0..ny, &mut vb, &mut gb).unwrap();
    for (x, y) in va.iter().zip(&vb) {
        assert_rel(*x, *y, 1e-11, "T_b");
    }
}

/// K(k) = π / (2·AGM(1, √(1 − k²))), the complete elliptic integral of the first kind.
fn elliptic_k(k: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k * k).sqrt());
    for _ in 0..40 {
        let (an, bn) = ((a + b) / 2.0, (a * b).sqrt());
        a = an;
        b = bn;
    }
    std::f64::consts::PI / (2.0 * a)
}

fn pendulum() -> Model {
    Model::from_toml(
        "coordinates = [\"th\"]\nkinetic = \"1/2*m*L^2*th'^2\"\npotential = \"-m*g*L*cos(th)\"\n[parameters]\nm = 1.5\nL = 0.75\ng = 9.81\n",
    )
    .unwrap()
}

fn nonlinear(model: &Model, x0: &[f64], duration: f64, dt: f64, rtol: f64) -> Simulation {
    let system = model.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let spec = SimulationSpec {
        x0: x0.to_vec(),
        v0: vec![0.0; x0.len()],
        grid: TimeGrid::new(duration, dt, x0.len()).unwrap(),
        method: Method::Rk45(Rk45Options {
            control: StepControl::adaptive(rtol, 1e-14).unwrap(),
            ..Default::default()
        }),
        window: Window::Hann,
    };
    Simulation::run_nonlinear(model, &system, &modal, &spec).unwrap()
}

/// Times where x crosses zero upwards or downwards, each located on the
/// cubic Hermite interpolant through (x, v) at the two samples around it.
fn zero_crossings(t: &[f64], x: &[f64], v: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 0..x.len() - 1 {
        if x[k] == 0.0 || x[k].signum() == x[k + 1].signum() {
            continue;
        }
        let h = t[k + 1] - t[k];
        let p = |s: f64| {
            let (h00, h10) = (
                2.0 * s.powi(3) - 3.0 * s * s + 1.0,
                s.powi(3) - 2.0 * s * s + s,
            );
            let (h01, h11) = (-2.0 * s.powi(3) + 3.0 * s * s, s.powi(3) - s * s);
            h00 * x[k] + h10 * h * v[k] + h01 * x[k + 1] + h11 * h * v[k + 1]
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if p(mid).signum() == p(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        out.push(t[k] + 0.5 * (lo + hi) * h);
    }
    out
}

#[test]
fn large_amplitude_pendulum_period_is_the_elliptic_integral() {
    let model = pendulum();
    let (l, g) = (0.75f64, 9.81f64);
    for theta0 in [0.5, 2.0, 3.0] {
        let exact = 4.0 * (l / g).sqrt() * elliptic_k((theta0 / 2.0f64).sin());
        let sim = nonlinear(&model, &[theta0], 3.2 * exact, 1e-3, 1e-12);
        let tr = &sim.trajectory;
        let times: Vec<f64> = (0..tr.grid.samples).map(|k| tr.grid.time(k)).collect();
        let z = zero_crossings(&times, tr.x(0), tr.v(0));
        assert!(z.len() >= 6, "{} crossings", z.len());
        let period = (z[z.len() - 1] - z[0]) / ((z.len() - 1) as f64 / 2.0);
        assert_rel(period, exact, 1e-8, &format!("period at θ0 = {theta0}"));
        assert!(
            sim.energy.max_relative_drift < 1e-9,
            "{}",
            sim.energy.max_relative_drift
        );
    }
}

#[test]
fn chaotic_double_pendulum_conserves_energy() {
    let model = shipped("double-pendulum");
    let sim = nonlinear(&model, &[2.0, 2.5], 20.0, 0.01, 1e-11);
    // E₀ = −(m1 + m2)·g·L1·cos 2 − m2·g·L2·cos 2.5 − U(0), U(0) = −3·g.
    let g = 9.81;
    let e0 = -2.0 * g * 2f64.cos() - g * 2.5f64.cos() + 3.0 * g;
    assert_rel(sim.energy.initial_j, e0, 1e-14, "E₀");
    assert!(
        sim.energy.max_relative_drift < 1e-9,
        "drift {:e}",
        sim.energy.max_relative_drift
    );
    // Chaos: far from the linearised motion.
    let nl = sim.summary.nonlinear.as_ref().unwrap();
    assert!(nl.max_deviation_from_linear > 0.5);
    assert!(sim.summary.max_error_vs_exact.is_none());
}

#[test]
fn small_nonlinear_motion_is_the_linear_motion() {
    // θ₀ = 10⁻⁴: the nonlinear terms are of relative size θ²/16 ≈ 6e-10.
    let sim = nonlinear(
        &shipped("pendulums-energies"),
        &[1e-4, 0.0],
        5.0,
        1e-3,
        1e-12,
    );
    let d = sim
        .summary
        .nonlinear
        .as_ref()
        .unwrap()
        .max_deviation_from_linear;
    assert!(d < 1e-6, "deviation {d:e}");
}

#[test]
fn nonlinear_runs_need_energies_and_rk45() {
    let paper = Model::load("paper").unwrap();
    let system = paper.assemble().unwrap();
    let modal = ModalAnalysis::new(&system).unwrap();
    let mut spec = SimulationSpec {
        x0: vec![0.01, 0.0],
        v0: vec![0.0, 0.0],
        grid: TimeGrid::new(1.0, 0.01, 2).unwrap(),
        method: Method::Rk45(Rk45Options::default()),
        window: Window::Hann,
    };
    let e = Simulation::run_nonlinear(&paper, &system, &modal, &spec).unwrap_err();
    assert!(e.to_string().contains("energy expressions"), "{e}");
    let energies = shipped("paper-energies");
    spec.method = Method::Exact;
    let e = Simulation::run_nonlinear(&energies, &system, &modal, &spec).unwrap_err();
    assert!(e.to_string().contains("rk45"), "{e}");
}

#[test]
fn folding_the_parameters_shortens_the_double_pendulums_tapes() {
    // The counts bench/README.md quotes: statics, motion, energy; then the
    // motion and energy tapes with m1, m2, L1, L2, g folded in.
    let model = shipped("double-pendulum");
    let e = model.energies().unwrap();
    assert_eq!(
        e.tape_lengths(&model.parameter_values()),
        [39, 55, 41, 34, 23]
    );
}

// ---- issue 24 (item 17): a globalised equilibrium solve; sqrt(x'^4) ----

#[test]
fn a_flat_potential_is_solved_from_far_away() {
    // U = k·ln(cosh x): ∂U = k·tanh x, ∂²U = k/cosh²x, which is exactly 0
    // in doubles at x = 30 (1 − tanh²30 rounds to 0). The minimum is x* = 0
    // with ω² = k/m. It used to give up "after 1 iterations".
    for guess in ["30", "-30", "200", "3"] {
        let text = format!(
            "coordinates = [\"x\"]\nkinetic = \"1/2*m*x'^2\"\npotential = \"k*ln(cosh(x))\"\nequilibrium = \"solve\"\nequilibrium_guess = {{ x = {guess} }}\n[parameters]\nm = 2\nk = 300\n"
        );
        let model = Model::from_toml(&text).unwrap_or_else(|e| panic!("guess {guess}: {e}"));
        let x = model.equilibrium().unwrap().unwrap()[0];
        assert!(x.abs() < 1e-12, "guess {guess}: x* = {x:e}");
        assert_rel(
            omegas(&model)[0],
            (300.0f64 / 2.0).sqrt(),
            1e-12,
            "ω = √(k/m)",
        );
    }
}

#[test]
fn sqrt_of_a_fourth_power_of_a_velocity_is_quadratic() {
    // sqrt(x'^4) = x'^2 for real x': T = m·sqrt(x'^4)/2 is ½·m·x'², so
    // ω = √(k/m). It used to be refused as "a gyroscopic term".
    for kinetic in ["1/2*m*sqrt(x'^4)", "1/2*m*(x'^4)^0.5"] {
        let text = format!(
            "coordinates = [\"x\"]\nkinetic = \"{kinetic}\"\npotential = \"1/2*k*x^2\"\n[parameters]\nm = 2\nk = 300\n"
        );
        let model = Model::from_toml(&text).unwrap_or_else(|e| panic!("{kinetic}: {e}"));
        assert_rel(omegas(&model)[0], (300.0f64 / 2.0).sqrt(), 1e-14, kinetic);
    }
    // sqrt(x'^2) = |x'| is not quadratic: refused, and not as gyroscopic.
    let text = "coordinates = [\"x\"]\nkinetic = \"1/2*m*sqrt(x'^2)\"\npotential = \"1/2*k*x^2\"\n[parameters]\nm = 2\nk = 300\n";
    let e = Model::from_toml(text).unwrap_err().to_string();
    assert!(!e.contains("gyroscopic"), "{e}");
    assert!(e.contains("kinetic"), "{e}");
    // A real linear term is still named gyroscopic.
    let text = "coordinates = [\"x\"]\nkinetic = \"1/2*m*x'^2 + m*x*x'\"\npotential = \"1/2*k*x^2\"\n[parameters]\nm = 2\nk = 300\n";
    let e = Model::from_toml(text).unwrap_err().to_string();
    assert!(e.contains("gyroscopic"), "{e}");
}
