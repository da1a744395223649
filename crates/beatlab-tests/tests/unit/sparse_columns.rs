//! Moved from `crates/beatlab/src/sparse/columns.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::sparse::columns::*;
use beatlab::__internals::sparse::kernels::dot_lanes;

/// Deterministic values of all magnitudes and both signs.
fn values(len: usize, seed: u64) -> Vec<f64> {
    let mut s = seed | 1;
    (0..len)
        .map(|_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s % 20_001) as f64 - 10_000.0) * 2f64.powi((s >> 40) as i32 % 30 - 15)
        })
        .collect()
}

#[test]
fn column_dots_are_dot_lanes_bit_for_bit() {
    let n = 103;
    let v = values(11 * n, 7);
    for (s, len) in [(0, 103), (5, 64), (17, 3), (40, 61), (0, 0)] {
        let z = values(len, 11 + s as u64);
        for cols in 0..=11 {
            let mut out = vec![f64::NAN; cols];
            column_dots(&v, n, s, &z, &mut out);
            for (c, &o) in out.iter().enumerate() {
                let want = dot_lanes(&v[c * n + s..c * n + s + len], &z);
                assert_eq!(
                    o.to_bits(),
                    want.to_bits(),
                    "cols {cols}, column {c}, block {s}+{len}"
                );
            }
        }
    }
}

#[test]
fn axpys_are_the_one_column_updates_bit_for_bit() {
    let n = 97;
    let v = values(9 * n, 3);
    for (s, len) in [(0, 97), (13, 50), (90, 7)] {
        for count in 0..=9 {
            // Columns out of order and repeated, as a caller may give them.
            let coefs: Vec<(usize, f64)> = (0..count)
                .map(|q| ((q * 5 + 2) % 9, values(1, q as u64 + 100)[0]))
                .collect();
            let mut w = values(len, 42);
            let mut want = w.clone();
            axpys(&v, n, &coefs, s, &mut w);
            for &(c, h) in &coefs {
                for (i, wi) in want.iter_mut().enumerate() {
                    *wi -= h * v[c * n + s + i];
                }
            }
            let bits = |x: &[f64]| x.iter().map(|a| a.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&w), bits(&want), "{count} columns, block {s}+{len}");
        }
    }
}
