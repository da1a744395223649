//! Moved from `crates/beatlab/src/simulation/balance.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::simulation::balance::*;

#[test]
fn the_nodes_integrate_degree_seven_exactly_and_hermite_is_cubic() {
    for p in 0..=7 {
        let q: f64 = GL4.iter().map(|(x, w)| w * x.powi(p)).sum();
        assert!((q - 1.0 / (p as f64 + 1.0)).abs() < 1e-15, "degree {p}");
    }
    // v(θ) = θ³ on [0, 1]: v(0) = 0, v'(0) = 0, v(1) = 1, v'(1) = 3.
    for t in [0.1, 0.5, 0.9] {
        let (_, _, h01, h11) = hermite(t);
        assert!((h01 + 3.0 * h11 - t * t * t).abs() < 1e-15);
    }
}
