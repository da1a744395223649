//! Moved from `crates/beatlab/src/study/kernels/scan.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::kernels::scan::RowStats;

/// The plain sequential definition the lane version must equal.
fn reference(values: &[f64], gaps: &[f64]) -> RowStats {
    let first = |x: f64| values.iter().position(|&v| v == x).map(|j| (j, x));
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let fin: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let nx = gaps.len();
    RowStats {
        max: if values.is_empty() { None } else { first(max) },
        min: fin.iter().copied().reduce(f64::min).and_then(first),
        max_finite: fin.iter().copied().reduce(f64::max).and_then(first),
        degenerate: gaps.iter().filter(|g| **g == 0.0).count(),
        candidates: (0..nx)
            .filter(|&j| {
                let g = gaps[j];
                (j == 0 || g <= gaps[j - 1]) && (j + 1 == nx || g <= gaps[j + 1])
            })
            .collect(),
    }
}

#[test]
fn lane_statistics_equal_a_sequential_scan() {
    let mut seed = 3u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 33) as f64 / (1u64 << 31) as f64
    };
    for nx in [0usize, 1, 2, 3, 7, 8, 9, 10, 16, 17, 31, 64, 100, 257] {
        for _ in 0..50 {
            // Few distinct values (ties), some infinities, some zero gaps.
            let values: Vec<f64> = (0..nx)
                .map(|_| match (next() * 10.0) as u32 {
                    0 => f64::INFINITY,
                    k => f64::from(k % 4),
                })
                .collect();
            let gaps: Vec<f64> = (0..nx).map(|_| f64::from((next() * 3.0) as u32)).collect();
            let want = reference(&values, &gaps);
            // The dispatched version (AVX2 here) and the portable one.
            let (mut fast, mut plain) = (RowStats::default(), RowStats::default());
            fast.record(&values, &gaps);
            plain.record_kernel::<false>(&values, &gaps);
            for got in [fast, plain] {
                assert_eq!(got.max, want.max, "{values:?}");
                assert_eq!(got.min, want.min, "{values:?}");
                assert_eq!(got.max_finite, want.max_finite, "{values:?}");
                assert_eq!(got.degenerate, want.degenerate);
                assert_eq!(got.candidates, want.candidates, "{gaps:?}");
            }
        }
    }
}
