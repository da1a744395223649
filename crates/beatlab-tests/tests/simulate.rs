//! Time integration: convergence orders, energy conservation, spectra and
//! phase, all against the exact modal solution.

mod common;
use beatlab::integrate::{integrate, simulate, LinearDynamics, Method, Rk45Options, StepControl};
use beatlab::linalg::Matrix;
use beatlab::modal::ModalAnalysis;
use beatlab::model::{Model, System};
use beatlab::response::{EnergyHistory, FreeResponse, TimeGrid, Trajectory};
use beatlab::spectrum::{peaks::find_peaks, phase::phase_lead_deg, Window};

fn paper() -> (System, ModalAnalysis) {
    let s = Model::load("paper").unwrap().assemble().unwrap();
    let m = ModalAnalysis::new(&s).unwrap();
    (s, m)
}

const X0: [f64; 2] = [0.01, 0.0];
const V0: [f64; 2] = [0.0, 0.0];

fn error_at(method: Method, dt: f64, duration: f64) -> f64 {
    let (s, m) = paper();
    let grid = TimeGrid::new(duration, dt, 2).unwrap();
    let (exact, _) = simulate(&s, &m, Method::Exact, &X0, &V0, grid).unwrap();
    let (num, _) = simulate(&s, &m, method, &X0, &V0, grid).unwrap();
    num.max_relative_error(&exact)
}

fn observed_order(method: Method, dts: [f64; 3], duration: f64) -> (f64, f64, [f64; 3]) {
    let e = dts.map(|dt| error_at(method, dt, duration));
    let p1 = (e[0] / e[1]).log2() / (dts[0] / dts[1]).log2();
    let p2 = (e[1] / e[2]).log2() / (dts[1] / dts[2]).log2();
    (p1, p2, e)
}

#[test]
fn verlet_and_newmark_are_second_order() {
    for method in [Method::Verlet, Method::Newmark] {
        let (p1, p2, e) = observed_order(method, [4e-3, 2e-3, 1e-3], 2.0);
        assert!(
            (1.9..2.1).contains(&p1) && (1.9..2.1).contains(&p2),
            "{}: orders {p1:.3} {p2:.3}, errors {e:?}",
            method.name()
        );
    }
}

#[test]
fn dormand_prince_is_fifth_order() {
    let (s, m) = paper();
    let grid = TimeGrid::new(2.0, 0.02, 2).unwrap();
    let (exact, _) = simulate(&s, &m, Method::Exact, &X0, &V0, grid).unwrap();
    let e: Vec<f64> = [1usize, 2, 4]
        .iter()
        .map(|&substeps| {
            let opts = Rk45Options {
                control: StepControl::Fixed { substeps },
                ..Default::default()
            };
            let (tr, _) = simulate(&s, &m, Method::Rk45(opts), &X0, &V0, grid).unwrap();
            tr.max_relative_error(&exact)
        })
        .collect();
    let (p1, p2) = ((e[0] / e[1]).log2(), (e[1] / e[2]).log2());
    assert!(
        (4.7..5.4).contains(&p1) && (4.7..5.4).contains(&p2),
        "orders {p1:.3} {p2:.3}, errors {e:?}"
    );
}

#[test]
fn adaptive_rk45_meets_its_tolerance() {
    let (s, m) = paper();
    let grid = TimeGrid::new(10.0, 1e-3, 2).unwrap();
    let (exact, _) = simulate(&s, &m, Method::Exact, &X0, &V0, grid).unwrap();
    for (rtol, bound) in [(1e-6, 1e-4), (1e-10, 1e-8)] {
        let opts = Rk45Options {
            control: StepControl::Adaptive {
                rtol,
                atol: rtol * 1e-3,
            },
            ..Default::default()
        };
        let (tr, stats) = simulate(&s, &m, Method::Rk45(opts), &X0, &V0, grid).unwrap();
        let err = tr.max_relative_error(&exact);
        assert!(err < bound, "rtol {rtol}: error {err:e}");
        assert!(stats.steps > 10 && stats.steps < 20_000, "{stats:?}");
    }
}

#[test]
fn exact_sampling_matches_closed_form_and_conserves_energy() {
    let (s, m) = paper();
    let grid = TimeGrid::new(100.0, 1e-3, 2).unwrap();
    assert_eq!(grid.samples, 100_001);
    let r = FreeResponse::new(&s, &m, &X0, &[0.05, -0.1]).unwrap();
    let tr = r.sample(grid);
    // Both sides carry the phase rounding ε·ω·t of sin(ωt) at large t; the
    // recurrence adds at most 64 steps of ε each.
    let w2 = m.modes[1].omega_rad_s;
    let scale = tr.max_abs_x();
    // Block (256) and parallel-piece (4096) boundaries included.
    for k in [
        0usize, 1, 63, 64, 65, 255, 256, 4095, 4096, 4097, 12_345, 100_000,
    ] {
        let t = grid.time(k);
        let tol = 128.0 * f64::EPSILON * (1.0 + w2 * t) * scale;
        let (x, v, a) = r.state(t);
        for j in 0..2 {
            assert!(
                (tr.x(j)[k] - x[j]).abs() <= tol,
                "x at k={k}: {}",
                (tr.x(j)[k] - x[j]).abs()
            );
            assert!((tr.v(j)[k] - v[j]).abs() <= tol * w2, "v at k={k}");
            assert!((tr.a(j)[k] - a[j]).abs() <= tol * w2 * w2, "a at k={k}");
        }
    }
    let e = EnergyHistory::new(&tr, &s.mass_matrix, &s.stiffness_matrix);
    assert!(
        e.max_relative_drift <= 1e-12,
        "exact drift {:e}",
        e.max_relative_drift
    );
    assert!(e.initial_j > 0.0);
}

#[test]
fn energy_behaviour_of_the_integrators() {
    let (s, m) = paper();
    let grid = TimeGrid::new(10.0, 1e-3, 2).unwrap();
    let drift = |method| {
        let (tr, _) = simulate(&s, &m, method, &X0, &V0, grid).unwrap();
        EnergyHistory::new(&tr, &s.mass_matrix, &s.stiffness_matrix).max_relative_drift
    };
    // Newmark average acceleration conserves the energy of an undamped linear
    // system exactly; what remains is rounding, at most ~16ε per step.
    let bound = 16.0 * f64::EPSILON * grid.samples as f64;
    assert!(
        drift(Method::Newmark) < bound,
        "newmark {:e} > {bound:e}",
        drift(Method::Newmark)
    );
    // Verlet's energy error is bounded and O((ωh)²): (35.9e-3)²/8 ≈ 1.6e-4.
    let dv = drift(Method::Verlet);
    assert!(dv < 5e-4 && dv > 1e-6, "verlet {dv:e}");
}

#[test]
fn fft_peaks_are_within_1e4_of_the_analytic_frequencies() {
    let (s, m) = paper();
    let grid = TimeGrid::new(10.0, 1e-3, 2).unwrap();
    let (tr, _) = simulate(&s, &m, Method::Exact, &X0, &V0, grid).unwrap();
    let f: Vec<f64> = m.modes.iter().map(|m| m.frequency_hz).collect();
    for j in 0..2 {
        let peaks = find_peaks(tr.x(j), grid.dt_s, Window::Hann);
        assert_eq!(peaks.len(), 2, "coordinate {j}: {peaks:?}");
        for fi in &f {
            let p = peaks
                .iter()
                .min_by(|a, b| {
                    (a.frequency_hz - fi)
                        .abs()
                        .total_cmp(&(b.frequency_hz - fi).abs())
                })
                .unwrap();
            let rel = ((p.frequency_hz - fi) / fi).abs();
            assert!(
                rel <= 1e-4,
                "coordinate {j}, f = {fi}: found {} (rel {rel:e})",
                p.frequency_hz
            );
            // The plain FFT bin is off by up to half a bin (~1 % at 3 Hz).
            assert!(((p.bin_frequency_hz - fi) / fi).abs() < 0.02);
        }
    }
}

#[test]
fn acceleration_leads_velocity_by_90_degrees_in_a_pure_mode() {
    let (s, m) = paper();
    let grid = TimeGrid::new(10.0, 1e-3, 2).unwrap();
    for mode in &m.modes {
        let x0: Vec<f64> = mode.shape_unit.iter().map(|v| 0.01 * v).collect();
        let (tr, _) = simulate(&s, &m, Method::Exact, &x0, &V0, grid).unwrap();
        for j in 0..2 {
            let lead = phase_lead_deg(tr.v(j), tr.a(j), grid.dt_s, Window::Hann).unwrap();
            assert!(
                (lead - 90.0).abs() < 1.0,
                "mode {} coordinate {j}: {lead}",
                mode.index
            );
        }
    }
}

#[test]
fn damped_single_dof_matches_closed_form() {
    // m = 1 kg, k = 100 N/m, ζ = 0.05: x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
    let s = System::new(
        vec!["x".into()],
        Matrix::identity(1),
        Matrix::from_rows(&[vec![100.0]]),
    )
    .unwrap();
    let (w, zeta) = (10.0f64, 0.05f64);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let exact = |t: f64| (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
    let err = |method: Method, dt: f64| {
        let d = LinearDynamics::new(&s)
            .unwrap()
            .with_damping(Matrix::from_rows(&[vec![2.0 * zeta * w]]))
            .unwrap();
        let grid = TimeGrid::new(3.0, dt, 1).unwrap();
        let (tr, _): (Trajectory, _) = integrate(&d, method, &[1.0], &[0.0], grid).unwrap();
        (0..grid.samples)
            .map(|k| (tr.x(0)[k] - exact(grid.time(k))).abs())
            .fold(0.0, f64::max)
    };
    for method in [Method::Verlet, Method::Newmark] {
        let order = (err(method, 2e-3) / err(method, 1e-3)).log2();
        assert!(
            (1.9..2.1).contains(&order),
            "{}: order {order}",
            method.name()
        );
    }
    let e = err(Method::Rk45(Rk45Options::default()), 1e-3);
    assert!(e < 1e-9, "rk45 damped error {e:e}");
}

#[test]
fn bad_time_grids_are_rejected() {
    assert!(TimeGrid::new(10.0, 0.0, 2).is_err());
    assert!(TimeGrid::new(10.0, -1e-3, 2).is_err());
    assert!(TimeGrid::new(f64::NAN, 1e-3, 2).is_err());
    assert!(TimeGrid::new(1e9, 1e-3, 2)
        .unwrap_err()
        .to_string()
        .contains("samples"));
}

#[test]
fn pure_mode_start_is_an_eigenvector_scaled_to_the_largest_displacement() {
    use beatlab::simulation::pure_mode_start;
    let (s, m) = paper();
    let x0 = [0.004, -0.01];
    for (k, lambda) in (1..=2).zip(common::eq11(&s.mass_matrix, &s.stiffness_matrix).0) {
        let (x, v) = pure_mode_start(&m, k, &x0).unwrap();
        assert_eq!(v, vec![0.0; 2], "mode {k}: v0 must be 0");
        let top = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!((top - 0.01).abs() <= 1e-17, "mode {k}: max |x0| = {top}");
        // K x = k² M x with k² from the characteristic polynomial.
        let (kx, mx) = (s.stiffness_matrix.mul_vec(&x), s.mass_matrix.mul_vec(&x));
        for j in 0..2 {
            let r = (kx[j] - lambda * mx[j]).abs();
            assert!(
                r <= 1e-10 * s.stiffness_matrix.max_abs() * top,
                "mode {k}: residual {r:e} in row {j}"
            );
        }
        // The free response from it has no component in the other mode.
        let free = FreeResponse::new(&s, &m, &x, &v).unwrap();
        let other = free.terms()[2 - k].amplitude_m.abs();
        let own = free.terms()[k - 1].amplitude_m.abs();
        assert!(
            other <= 1e-12 * own,
            "mode {k}: other mode's amplitude {other:e}"
        );
    }
    for k in [0, 3] {
        let e = pure_mode_start(&m, k, &x0).unwrap_err().to_string();
        assert_eq!(
            e,
            format!("mode = {k} is out of range: the model has modes 1 to 2")
        );
    }
}

#[test]
fn step_tolerances_are_validated_in_one_place() {
    assert_eq!(
        StepControl::adaptive(1e-8, 1e-12).unwrap(),
        StepControl::Adaptive {
            rtol: 1e-8,
            atol: 1e-12
        }
    );
    assert!(StepControl::adaptive(0.5, 0.0).is_ok());
    let err = |rtol: f64, atol: f64| StepControl::adaptive(rtol, atol).unwrap_err().to_string();
    for (rtol, shown) in [(0.0, "0"), (1.0, "1"), (-1e-6, "-1e-6"), (f64::NAN, "NaN")] {
        assert_eq!(
            err(rtol, 1e-12),
            format!("rtol = {shown} is out of range: 0 < rtol < 1")
        );
    }
    for (atol, shown) in [
        (-1e-300, "-1e-300"),
        (f64::INFINITY, "inf"),
        (f64::NAN, "NaN"),
    ] {
        assert_eq!(
            err(1e-6, atol),
            format!("atol = {shown} is out of range: a finite atol ≥ 0")
        );
    }
    // The integrator applies the same rule to options built directly.
    let (s, _) = paper();
    let d = LinearDynamics::new(&s).unwrap();
    let grid = TimeGrid::new(0.1, 1e-3, 2).unwrap();
    let run = |control| {
        integrate(
            &d,
            Method::Rk45(Rk45Options {
                control,
                ..Default::default()
            }),
            &X0,
            &V0,
            grid,
        )
        .map(|_| ())
        .map_err(|e| e.to_string())
    };
    let bad = StepControl::Adaptive {
        rtol: 2.0,
        atol: 0.0,
    };
    assert_eq!(run(bad), Err(bad.validate().unwrap_err().to_string()));
    let fixed = StepControl::Fixed { substeps: 0 };
    assert_eq!(
        run(fixed),
        Err("substeps = 0 is out of range: ≥ 1".to_string())
    );
    assert!(run(StepControl::Fixed { substeps: 2 }).is_ok());
}

#[test]
fn beat_envelope_bounds_and_touches_a_two_mode_response() {
    use beatlab::simulation::beat_envelope;
    // Equal amplitudes: e(t) = 2a·|cos(((ω₂ − ω₁)t + β₂ − β₁)/2)|.
    let (w, beta) = ([3.0, 3.5], [0.2, -0.4]);
    let ts: Vec<f64> = (0..200).map(|k| 0.1 * k as f64).collect();
    for (t, e) in ts.iter().zip(beat_envelope([0.7, 0.7], w, beta, &ts)) {
        let want = 1.4 * (((w[1] - w[0]) * t + beta[1] - beta[0]) / 2.0).cos().abs();
        assert!((e - want).abs() <= 1e-12, "t = {t}: {e} vs {want}");
    }
    // The paper's exact response from x₀ = (0.01, 0): |x_j| ≤ e_j at every
    // sample, and |x_j| comes within 1e-3 of e_j in every carrier period.
    let (s, m) = paper();
    let grid = TimeGrid::new(10.0, 1e-3, 2).unwrap();
    let (tr, _) = simulate(&s, &m, Method::Exact, &X0, &V0, grid).unwrap();
    let free = FreeResponse::new(&s, &m, &X0, &V0).unwrap();
    let terms = free.terms();
    let ts: Vec<f64> = (0..grid.samples).map(|k| grid.time(k)).collect();
    let period = (2.0 * std::f64::consts::PI / m.modes[1].omega_rad_s / 1e-3) as usize;
    for j in 0..2 {
        let amp = [0, 1].map(|i| terms[i].amplitude_m * m.modes[i].shape_unit[j]);
        let w = [0, 1].map(|i| m.modes[i].omega_rad_s);
        let beta = [0, 1].map(|i| terms[i].phase_rad);
        let e = beat_envelope(amp, w, beta, &ts);
        for (k, (x, e)) in tr.x(j).iter().zip(&e).enumerate() {
            assert!(x.abs() <= e + 1e-15, "x{j} at sample {k}: |{x}| > {e}");
        }
        for start in (0..grid.samples - 2 * period).step_by(period) {
            let closest = (start..start + 2 * period)
                .map(|k| e[k] - tr.x(j)[k].abs())
                .fold(f64::INFINITY, f64::min);
            assert!(
                closest <= 1e-3 * 0.01,
                "x{j} near sample {start}: {closest:e}"
            );
        }
    }
}

// ---- issue 24 (item 8): the rk45 work bound ----

/// A paper run of `duration` s with `control` and at most `max_steps`
/// steps: the steps attempted, or the error.
fn paper_run(
    control: StepControl,
    max_steps: usize,
    duration: f64,
    x0: [f64; 2],
) -> Result<usize, beatlab::Error> {
    use beatlab::simulation::{Simulation, SimulationSpec};
    let (s, m) = paper();
    let spec = SimulationSpec {
        x0: x0.to_vec(),
        v0: V0.to_vec(),
        grid: TimeGrid::new(duration, 1e-2, 2).unwrap(),
        method: Method::Rk45(Rk45Options {
            control,
            max_steps,
            progress: None,
        }),
        window: Window::Hann,
    };
    Simulation::run("paper", &s, &m, &spec)
        .map(|r| r.summary.stats.steps + r.summary.stats.rejected_steps)
}

#[test]
fn the_step_estimate_never_refuses_a_run_that_fits() {
    // Run once without a limit, then with the limit set to exactly the
    // steps it took: the estimate made before the run must not exceed them
    // (it is a lower bound), and one step less is refused by the count.
    for rtol in [1e-6, 1e-8, 1e-10, 1e-12] {
        for x0 in [[0.01, 0.0], [0.0, 0.01], [1.0, -2.0], [1e-6, 0.0]] {
            let control = StepControl::adaptive(rtol, 1e-13).unwrap();
            let taken = paper_run(control, usize::MAX, 20.0, x0).unwrap();
            assert_eq!(paper_run(control, taken, 20.0, x0).unwrap(), taken);
            let e = paper_run(control, taken - 1, 20.0, x0)
                .unwrap_err()
                .to_string();
            assert!(e.contains("reached t ="), "rtol {rtol}, x0 {x0:?}: {e}");
        }
    }
}

#[test]
fn an_impossible_run_is_refused_before_it_starts() {
    // 10¹² s of the paper's 2.97 Hz mode is ~2·10¹³ radians: at least
    // 10¹⁴ steps at rtol 1e-10 (1001 samples pass the sample cap).
    use beatlab::simulation::{Simulation, SimulationSpec};
    let (s, m) = paper();
    let started = std::time::Instant::now();
    let spec = SimulationSpec {
        x0: X0.to_vec(),
        v0: V0.to_vec(),
        grid: TimeGrid::new(1e12, 1e9, 2).unwrap(),
        method: Method::Rk45(Rk45Options::default()),
        window: Window::Hann,
    };
    let e = Simulation::run("paper", &s, &m, &spec)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("max_steps = 10000000") && e.contains("needs at least"),
        "{e}"
    );
    assert!(started.elapsed().as_secs_f64() < 5.0);
    // Fixed steps are counted exactly before the run: 1000 intervals of 10⁵.
    let spec = SimulationSpec {
        method: Method::Rk45(Rk45Options {
            control: StepControl::Fixed { substeps: 100_000 },
            max_steps: 1000 * 100_000 - 1,
            progress: None,
        }),
        ..spec
    };
    let e = Simulation::run("paper", &s, &m, &spec)
        .unwrap_err()
        .to_string();
    assert!(e.contains("1e8 steps"), "{e}");
}

/// The default record length: ⌈4·T_b⌉ s of the two lowest modes, between
/// 10 s and min(200 s, 1000 s / n); 10 s without a beat. The coupled
/// pendulums' closed form: ω1² = g/L, ω2² = g/L + 2ka²/(mL²), T_b =
/// 2π/(ω2 − ω1) = 8.772 s → 36 s.
#[test]
fn the_default_duration_covers_four_beat_periods_within_its_bounds() {
    use beatlab::facade::{default_duration_s, MAX_DEFAULT_DURATION_S};
    use beatlab::Study;
    let (g, l, k, a, m) = (9.81_f64, 1.0_f64, 10.0, 0.5, 1.0);
    let (w1, w2) = (
        (g / l).sqrt(),
        (g / l + 2.0 * k * a * a / (m * l * l)).sqrt(),
    );
    let tb = std::f64::consts::TAU / (w2 - w1);
    assert!((tb - 8.772).abs() < 1e-3, "{tb}");
    let pendulums = Study::load("pendulums")
        .unwrap()
        .default_duration_s()
        .unwrap();
    assert_eq!(pendulums, (4.0 * tb).ceil());
    assert_eq!(pendulums, 36.0);
    // The paper (T_b = 0.95 s) and a rigid-body pair keep 10 s.
    assert_eq!(
        Study::load("paper").unwrap().default_duration_s().unwrap(),
        10.0
    );
    assert_eq!(
        Study::load("free-pair")
            .unwrap()
            .default_duration_s()
            .unwrap(),
        10.0
    );
    // The bounds.
    assert_eq!(default_duration_s(2, Some(1e3)), MAX_DEFAULT_DURATION_S);
    assert_eq!(default_duration_s(50, Some(1e3)), 20.0);
    assert_eq!(default_duration_s(100, Some(1e3)), 10.0);
    assert_eq!(default_duration_s(2, None), 10.0);
    assert_eq!(default_duration_s(2, Some(f64::INFINITY)), 10.0);
}

/// The energy at each coordinate, E_i = ½ v_i (Mv)_i + ½ x_i (Kx)_i,
/// against the closed form of a symmetric pair (m, k to ground each, k_c
/// between: the facade tests' `PAIR`; x0 = (A, 0)):
/// x_1,2 = (A/2)(cos ω₁t ± cos ω₂t), ω₁² = k/m, ω₂² = (k + 2k_c)/m. The energy leaves x1 and is all at x2 half a beat
/// later, E_2(T_b/2)/E = 1 − O(k_c/k); and at every sample Σ E_i = T + U.
#[test]
fn the_energy_moves_between_the_coordinates_as_the_closed_form() {
    use beatlab::facade::SimulateOptions;
    use beatlab::Study;
    // The facade tests' pair: m = 1 kg, k = 100 N/m, k_c = 10 N/m.
    let (m, k, kc, a) = (1.0_f64, 100.0_f64, 10.0_f64, 0.01_f64);
    let study = Study::new(Model::from_toml(crate::unit::facade_test_models::PAIR).unwrap());
    let (w1, w2) = ((k / m).sqrt(), ((k + 2.0 * kc) / m).sqrt());
    let tb = std::f64::consts::TAU / (w2 - w1);
    let dt = 1e-3;
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: tb,
            dt_s: dt,
            ..SimulateOptions::new(vec![a, 0.0])
        })
        .unwrap();
    let e = study.coordinate_energies(&sim).unwrap().unwrap();
    let total = 0.5 * (k + kc) * a * a;
    for (s, t) in (0..sim.trajectory.grid.samples).map(|s| (s, s as f64 * dt)) {
        let (c1, c2) = ((w1 * t).cos(), (w2 * t).cos());
        let (s1, s2) = (w1 * (w1 * t).sin(), w2 * (w2 * t).sin());
        let (x1, x2) = (0.5 * a * (c1 + c2), 0.5 * a * (c1 - c2));
        let (v1, v2) = (-0.5 * a * (s1 + s2), -0.5 * a * (s1 - s2));
        let e1 = 0.5 * m * v1 * v1 + 0.5 * x1 * ((k + kc) * x1 - kc * x2);
        let e2 = 0.5 * m * v2 * v2 + 0.5 * x2 * ((k + kc) * x2 - kc * x1);
        assert!(
            (e[0][s] - e1).abs() <= 1e-10 * total,
            "E_1({t}) = {} against {e1}",
            e[0][s]
        );
        assert!(
            (e[1][s] - e2).abs() <= 1e-10 * total,
            "E_2({t}) = {} against {e2}",
            e[1][s]
        );
        let sum = sim.energy.kinetic_j[s] + sim.energy.potential_j[s];
        assert!((e[0][s] + e[1][s] - sum).abs() <= 8.0 * f64::EPSILON * total);
    }
    let half = (0.5 * tb / dt).round() as usize;
    assert!(
        e[1][half] / total > 0.99 && e[0][half] / total < 0.01,
        "{} {}",
        e[0][half],
        e[1][half]
    );
}

/// Σ_i E_i = T + U on a damped 4-DOF chain with an absorber in SI units,
/// to 8ε·n of the largest term at every sample (the split shares each
/// coupling term between its two coordinates; nothing is lost).
#[test]
fn the_coordinate_energies_sum_to_the_total_on_a_damped_chain() {
    use beatlab::facade::SimulateOptions;
    use beatlab::Study;
    let study = Study::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../beatlab-cli/tests/fixtures/absorber-3dof.toml"
    ))
    .unwrap();
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: 5.0,
            dt_s: 1e-3,
            ..SimulateOptions::new(vec![0.01, -0.02, 0.015, 0.03])
        })
        .unwrap();
    let e = study.coordinate_energies(&sim).unwrap().unwrap();
    assert_eq!(e.len(), 4);
    let e0 = sim.energy.kinetic_j[0] + sim.energy.potential_j[0];
    let mut decayed = false;
    for s in 0..sim.trajectory.grid.samples {
        let sum: f64 = e.iter().map(|r| r[s]).sum();
        let total = sim.energy.kinetic_j[s] + sim.energy.potential_j[s];
        let scale = e.iter().map(|r| r[s].abs()).fold(total, f64::max);
        assert!(
            (sum - total).abs() <= 8.0 * 4.0 * f64::EPSILON * scale,
            "sample {s}: {sum} against {total}"
        );
        decayed |= total < 0.5 * e0;
    }
    assert!(decayed, "the dampers took energy out");
}

/// The energies at each coordinate of a 20-mass chain (rows in parallel,
/// from 16 coordinates on) are the quadratic forms of the run's own x and
/// v written out for the chain's tridiagonal K, each sample to 16ε of the
/// magnitude of its at most four terms (both sums round a few times, in
/// other orders); and histories of the wrong length are refused, naming
/// their lengths and the model's.
#[test]
fn the_energies_of_a_20_mass_chain_and_histories_of_the_wrong_length() {
    use beatlab::facade::SimulateOptions;
    use beatlab::Study;
    const N: usize = 20;
    let (mass, k) = (2.5_f64, 4000.0_f64);
    let mut toml = format!(
        "name = \"chain{N}\"\ncoordinates = [{}]\n\n[parameters]\nm = \"{mass} kg\"\nk = \"{k} N/m\"\n",
        (1..=N).map(|i| format!("\"x{i}\"")).collect::<Vec<_>>().join(", ")
    );
    for i in 1..=N {
        toml += &format!("\n[[inertia]]\nvalue = \"m\"\nvelocity = {{ x{i} = 1 }}\n");
    }
    toml += "\n[[spring]]\nvalue = \"k\"\nstretch = { x1 = 1 }\n";
    for i in 1..N {
        toml += &format!(
            "\n[[spring]]\nvalue = \"k\"\nstretch = {{ x{i} = -1, x{} = 1 }}\n",
            i + 1
        );
    }
    let study = Study::new(Model::from_toml(&toml).unwrap());
    let mut x0 = vec![0.0; N];
    x0[0] = 0.01;
    x0[N / 2] = -0.005;
    let sim = study
        .simulate(&SimulateOptions {
            duration_s: 2.0,
            dt_s: 1e-3,
            ..SimulateOptions::new(x0)
        })
        .unwrap();
    let e = study.coordinate_energies(&sim).unwrap().unwrap();
    let t = &sim.trajectory;
    for i in 0..N {
        for s in 0..t.grid.samples {
            // (Kx)_i of the chain fixed at x1's end, free at x20's, and the
            // magnitude of its terms.
            let x = |j: usize| t.x(j)[s];
            let left = if i == 0 { 0.0 } else { x(i - 1) };
            let (kx, kx_terms) = if i + 1 < N {
                let right = x(i + 1);
                (
                    k * (2.0 * x(i) - left - right),
                    k * (2.0 * x(i).abs() + left.abs() + right.abs()),
                )
            } else {
                (k * (x(i) - left), k * (x(i).abs() + left.abs()))
            };
            let kinetic = 0.5 * mass * t.v(i)[s].powi(2);
            let want = kinetic + 0.5 * x(i) * kx;
            let terms = kinetic + 0.5 * x(i).abs() * kx_terms;
            assert!(
                (e[i][s] - want).abs() <= 16.0 * f64::EPSILON * terms,
                "E_{}({s}) = {} against {want}",
                i + 1,
                e[i][s]
            );
        }
    }
    let (xs, vs, _) = t.histories();
    let refused = study
        .coordinate_energies_of(&xs[1..], vs, t.grid.samples)
        .unwrap_err();
    // The field, then its cause's message (the error's source chain).
    let mut err = refused.to_string();
    let mut cause = std::error::Error::source(&refused);
    while let Some(c) = cause {
        err += &format!(": {c}");
        cause = c.source();
    }
    assert!(
        err.contains(&format!("{} displacement", xs.len() - 1))
            && err.contains(&format!("{N} coordinates × {} samples", t.grid.samples)),
        "{err}"
    );
}
