//! Moved from `crates/beatlab/src/facade/response.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! [`Study::simulate`] against closed forms and identities: the free
//! response of two equal masses equals the modal sum
//! x(t) = Σᵢ φᵢ(φᵢᵀMx₀)cos(ωᵢt), the energy of a forced, damped run balances
//! E(T) − E(0) = W_in − W_d (E recomputed from the trajectory), and the
//! facade's rules refuse what they must.

use crate::unit::facade_test_models::{study, PAIR, SDOF};
use beatlab::__internals::facade::response::*;
use beatlab::error::{Error, OptionError};

/// x₀ = (a, 0), v₀ = 0: x1 = a/2 (cos ω₁t + cos ω₂t), x2 = a/2 (cos ω₁t − cos ω₂t).
fn beat(t: f64) -> [f64; 2] {
    let a = 0.01;
    let (w1, w2) = (100f64.sqrt(), 120f64.sqrt());
    let (c1, c2) = ((w1 * t).cos(), (w2 * t).cos());
    [a / 2.0 * (c1 + c2), a / 2.0 * (c1 - c2)]
}

fn max_error(sim: &SimulationResult) -> f64 {
    let g = sim.trajectory.grid;
    (0..g.samples)
        .map(|k| {
            let want = beat(g.time(k));
            (0..2)
                .map(|j| (sim.trajectory.x(j)[k] - want[j]).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max)
}

#[test]
fn free_response_is_the_modal_closed_form() {
    let s = study(PAIR);
    let options = SimulateOptions {
        duration_s: 2.0,
        dt_s: 1e-3,
        ..SimulateOptions::new(vec![0.01, 0.0])
    };
    assert_eq!(options.chosen_method(), Integrator::Exact);
    let exact = s.simulate(&options).unwrap();
    assert_eq!(exact.summary.method, "exact");
    assert_eq!(exact.trajectory.grid.samples, 2001);
    assert!(max_error(&exact) < 1e-15, "{}", max_error(&exact));
    // rk45 at its default tolerances (rtol 1e-10) follows it.
    let rk45 = s
        .simulate(&SimulateOptions {
            method: Some(Integrator::Rk45),
            ..options
        })
        .unwrap();
    assert!(max_error(&rk45) < 1e-9, "{}", max_error(&rk45));
    // Undamped and free: the energy ½kx₀² (J) is kept.
    let e0 = 0.5 * 110.0 * 0.01f64.powi(2);
    assert!((exact.summary.energy.initial_j - e0).abs() < 1e-15 * e0);
    assert!(exact.summary.energy.max_relative_drift < 1e-12);
}

#[test]
fn a_pure_mode_start_stays_in_its_mode() {
    let s = study(PAIR);
    let sim = s
        .simulate(&SimulateOptions {
            mode: Some(2),
            duration_s: 1.0,
            ..SimulateOptions::new(vec![0.01, 0.0])
        })
        .unwrap();
    // Mode 2 is (1, −1)/√2, scaled to max |x₀ᵢ|: x = 0.01·(1, −1)·cos ω₂t.
    let w2 = 120f64.sqrt();
    let g = sim.trajectory.grid;
    for k in (0..g.samples).step_by(97) {
        let want = 0.01 * (w2 * g.time(k)).cos();
        assert!((sim.trajectory.x(0)[k] - want).abs() < 1e-15);
        assert!((sim.trajectory.x(1)[k] + want).abs() < 1e-15);
    }
}

#[test]
fn a_forced_damped_run_balances_its_energy() {
    let s = study(SDOF);
    let options = SimulateOptions {
        forces: vec!["x=5*sin(20*t)".into()],
        duration_s: 1.0,
        ..SimulateOptions::new(vec![0.0])
    };
    assert_eq!(options.chosen_method(), Integrator::Rk45);
    let sim = s.simulate(&options).unwrap();
    let w = sim.summary.work.expect("a forced run reports its work");
    let h = sim.work_history.as_ref().unwrap();
    let last = sim.trajectory.grid.samples - 1;
    // E recomputed from the trajectory: ½mv² + ½kx².
    let (x, v) = (sim.trajectory.x(0)[last], sim.trajectory.v(0)[last]);
    let e_end = 0.5 * 2.0 * v * v + 0.5 * 800.0 * x * x;
    assert!((sim.summary.energy.final_j - e_end).abs() < 1e-12 * e_end);
    // E(T) − E(0) = W_in − W_d, the works integrated independently.
    let (w_in, w_d) = (h.input_j[last], h.dissipated_j[last]);
    assert!(w_in > 0.0 && w_d > 0.0 && w_d < w_in);
    let imbalance = (e_end - 0.0 - (w_in - w_d)).abs();
    assert!(imbalance < 1e-7 * w_in, "{imbalance} J of {w_in} J");
    assert!(w.power_balance_relative_error < 1e-7);
    assert_eq!(w.input_energy_j, w_in);
}

#[test]
fn the_rules_refuse_loads_on_the_nonlinear_equations_and_exact_with_loads() {
    let s = study(SDOF);
    let forced = || SimulateOptions {
        forces: vec!["x=sin(t)".into()],
        duration_s: 0.1,
        ..SimulateOptions::new(vec![0.0])
    };
    let err = |o: SimulateOptions| match s.simulate(&o) {
        Err(Error::Options(e)) => e,
        other => panic!("{other:?}"),
    };
    assert!(matches!(
        err(SimulateOptions {
            nonlinear: true,
            ..forced()
        }),
        OptionError::LoadsOnNonlinear
    ));
    assert!(matches!(
        err(SimulateOptions {
            method: Some(Integrator::Exact),
            ..forced()
        }),
        OptionError::ExactWithLoads
    ));
    assert!(matches!(
        err(SimulateOptions {
            method: Some(Integrator::Verlet),
            rtol: Some(1e-6),
            ..forced()
        }),
        OptionError::TolerancesNeedRk45 { method: "verlet" }
    ));
    assert!(matches!(
        err(SimulateOptions {
            max_steps: Some(0),
            ..forced()
        }),
        OptionError::ZeroMaxSteps
    ));
    for (o, tag) in [
        (
            SimulateOptions {
                dt_s: -1.0,
                ..forced()
            },
            "grid",
        ),
        (
            SimulateOptions {
                mode: Some(3),
                ..forced()
            },
            "mode",
        ),
        (
            SimulateOptions {
                forces: vec!["y=1".into()],
                ..forced()
            },
            "loads",
        ),
        (
            SimulateOptions {
                rtol: Some(2.0),
                ..forced()
            },
            "tolerances",
        ),
    ] {
        match err(o) {
            OptionError::Invalid { option, .. } => assert_eq!(option, tag),
            other => panic!("{tag}: {other:?}"),
        }
    }
}

#[test]
fn the_default_start_fits_every_model_size() {
    assert_eq!(default_x0(0), Vec::<f64>::new());
    assert_eq!(default_x0(1), vec![DEFAULT_X0_AMPLITUDE]);
    assert_eq!(default_x0(3), vec![0.01, 0.0, 0.0]);
    // The default of the paper's size is the start of the closed form above.
    let s = study(PAIR);
    let options = SimulateOptions {
        duration_s: 2.0,
        ..SimulateOptions::new(default_x0(2))
    };
    assert!(max_error(&s.simulate(&options).unwrap()) < 1e-15);
}
