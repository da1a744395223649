//! Moved from `crates/beatlab/src/study/kernels/trig.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::kernels::trig::*;

/// Distance in units in the last place of `want`.
fn ulps(got: f64, want: f64) -> f64 {
    let ulp = if want == 0.0 {
        f64::from_bits(1)
    } else {
        let e = want.abs().log2().floor();
        2f64.powf(e - 52.0)
    };
    (got - want).abs() / ulp
}

#[test]
fn arctangent_is_within_two_ulp_of_libm_on_the_unit_interval() {
    let mut worst = 0.0f64;
    for i in 0..=200_000 {
        let t = i as f64 / 200_000.0;
        worst = worst.max(ulps(atan_ratio(t, 1.0), t.atan()));
        // As a ratio y/w with w in [1, 2], as the closed form uses it.
        let w = 1.0 + t;
        worst = worst.max(ulps(atan_ratio(t * w, w), (t * w / w).atan()));
    }
    // Near the switch point and the ends.
    for t in [0.0, 1e-300, 1e-8, TAN_PI_8, TAN_PI_8.next_up(), 1.0] {
        worst = worst.max(ulps(atan_ratio(t, 1.0), t.atan()));
    }
    eprintln!("atan worst {worst} ulp");
    assert!(worst <= 2.0, "atan: {worst} ulp");
}

#[test]
fn sine_and_cosine_are_within_two_ulp_of_libm_up_to_a_third_of_pi() {
    let third = std::f64::consts::FRAC_PI_3;
    let (mut ws, mut wc) = (0.0f64, 0.0f64);
    for i in 0..=200_000 {
        let x = third * i as f64 / 200_000.0;
        let (s, c) = sin_cos_third(x);
        let (s0, c0) = x.sin_cos();
        ws = ws.max(ulps(s, s0));
        wc = wc.max(ulps(c, c0));
    }
    eprintln!("sin {ws} cos {wc} ulp");
    assert!(ws <= 2.0 && wc <= 2.0, "sin {ws} ulp, cos {wc} ulp");
    assert_eq!(sin_cos_third(0.0), (0.0, 1.0));
}
