//! Moved from `crates/beatlab/src/facade/sweep/valleys.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::facade::sweep::valleys::*;
use beatlab::study::veering::valleys;

/// Gap curves with flats, plateaus and ties (small integers): the
/// streamed valleys are the batch ones.
#[test]
fn streamed_valleys_are_the_batch_valleys() {
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 33) % 5
    };
    for len in [0usize, 1, 2, 3, 4, 7, 20, 200] {
        for _ in 0..50 {
            // Eigenvalues 0, g₁, g₁ + g₂ (two pairs).
            let g1: Vec<f64> = (0..len).map(|_| next() as f64).collect();
            let g2: Vec<f64> = (0..len).map(|_| (next() % 3) as f64).collect();
            let mut f = ValleyFinder::new(3);
            for (a, b) in g1.iter().zip(&g2) {
                f.push(&[0.0, *a, a + b]);
            }
            let mut want = valleys(&g1, 0);
            want.extend(valleys(&g2, 1));
            assert_eq!(f.finish(), want, "{g1:?} {g2:?}");
        }
    }
}
