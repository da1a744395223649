//! Moved from `crates/beatlab/src/simd.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::simd::*;

#[test]
fn the_level_follows_the_detected_features() {
    let c = cpu();
    assert_eq!(c, cpu(), "detected once, the same every time");
    let want = match (c.avx512f, c.avx2 && c.fma) {
        (true, _) => Level::Avx512,
        (false, true) => Level::Avx2Fma,
        (false, false) => Level::Baseline,
    };
    assert_eq!(level(), want);
    #[cfg(target_arch = "x86_64")]
    assert_eq!(c.avx2, std::arch::is_x86_feature_detected!("avx2"));
    // Whichever set is chosen, the kernel runs once and its value is returned.
    let mut calls = 0;
    assert_eq!(
        run_kernel(|| {
            calls += 1;
            0.1f64.mul_add(3.0, 0.2)
        }),
        0.1f64.mul_add(3.0, 0.2)
    );
    assert_eq!(calls, 1);
}
