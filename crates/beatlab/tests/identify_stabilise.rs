//! The stabilisation rules ([`beatlab::identify::stabilise`]) on hand-made
//! diagrams and shapes: MAC and MPC against their closed forms, the status of
//! each pole against the order below, and the selection of a pole repeated
//! across orders as one mode (its median and spread) while wandering poles
//! give none.

use beatlab::error::IdentifyError;
use beatlab::identify::stabilise::{mac, mpc, stabilise, ModeSelection};
use beatlab::identify::{OrderPoles, Pole, PoleStatus, StabilisationDiagram};
use beatlab::linalg::Complex64;
use std::f64::consts::TAU;

#[test]
fn mac_and_mpc_closed_forms() {
    let c = |re: f64, im: f64| Complex64::new(re, im);
    let a = vec![c(1.0, 0.0), c(-0.5, 0.0)];
    let rotated: Vec<Complex64> = a.iter().map(|z| z * c(0.0, 3.0)).collect();
    assert!((mac(&a, &rotated) - 1.0).abs() < 1e-15);
    assert!(mac(&a, &[c(0.5, 0.0), c(1.0, 0.0)]).abs() < 1e-15);
    assert!((mpc(&rotated) - 1.0).abs() < 1e-15);
    // 90° apart: no collinearity.
    assert!(mpc(&[c(1.0, 0.0), c(0.0, 1.0)]).abs() < 1e-15);
    // [1, e^{iθ}]: S_xx = 1 + cos²θ, S_yy = sin²θ, S_xy = sinθcosθ → MPC = cos²θ.
    let th: f64 = 0.4;
    let v = [c(1.0, 0.0), c(th.cos(), th.sin())];
    assert!((mpc(&v) - th.cos().powi(2)).abs() < 1e-14);
}

fn pole(f_hz: f64, zeta: f64, shape: &[f64]) -> Pole {
    let w = TAU * f_hz;
    Pole {
        lambda_rad_s: Complex64::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt()),
        shape: shape.iter().map(|&v| Complex64::new(v, 0.0)).collect(),
    }
}

#[test]
fn a_pole_repeated_across_orders_is_one_mode_and_wandering_poles_none() {
    // Orders 2…20: a mode at 5 Hz (ζ 2 %, a tiny drift), and a pole that
    // moves by 3 % per order.
    let mut d = StabilisationDiagram {
        orders: (1..=10)
            .map(|k| {
                let drift = 1.0 + 1e-4 * k as f64;
                let poles = [
                    pole(5.0 * drift, 0.02 * drift, &[1.0, 0.5]),
                    pole(20.0 * 1.03f64.powi(k), 0.01, &[1.0, -1.0]),
                ];
                OrderPoles::from_poles(2 * k as usize, &poles)
            })
            .collect(),
    };
    let modes = stabilise(&mut d, &ModeSelection::default()).unwrap();
    assert_eq!(modes.len(), 1);
    let m = &modes[0];
    // Orders 2…10 are stable against the one below: 9 poles, median the 5th.
    assert_eq!(m.stable_orders, 9);
    assert!((m.undamped_frequency_hz - 5.0 * (1.0 + 6e-4)).abs() < 1e-12);
    assert!(m.uncertainty.frequency_hz > 0.0);
    assert_eq!(d.orders[0].poles[0].status, PoleStatus::New);
    assert_eq!(d.orders[1].poles[0].status, PoleStatus::Stable);
    assert_eq!(d.orders[1].poles[1].status, PoleStatus::New);
    // Without the 5 Hz pole: no physical mode.
    for o in &mut d.orders {
        o.poles.retain(|p| p.frequency_hz > 10.0);
    }
    assert!(matches!(
        stabilise(&mut d, &ModeSelection::default()),
        Err(IdentifyError::NoPhysicalMode { orders: 10 })
    ));
}
