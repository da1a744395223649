//! Moved from `crates/beatlab/src/frf/scaled.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::frf::scaled::*;
use beatlab::__internals::linalg::pow2::ldexp;
use std::f64::consts::PI;

#[test]
fn the_split_is_exact() {
    for f in [0.0, 0.3, 1.0, 1.5, 7.3e3, 1e77, 1e154, 2.5e307] {
        let o = Omega::new(f);
        assert!((1.0..2.0).contains(&(o.ws / (2.0 * PI))) || f < 1.0, "{f}");
        assert_eq!(ldexp(o.ws, o.b), o.w, "{f}");
        assert_eq!(o.pow(2, 2), o.ws * o.ws);
        assert_eq!(o.pow(0, 0), 1.0);
    }
}
