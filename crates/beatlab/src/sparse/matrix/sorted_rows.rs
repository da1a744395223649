//! [`SparseSym::from_sorted_rows_par`]: [`SparseSym::from_sorted_rows`]
//! with its checks and copies run on rayon's threads.
//!
//! ```text
//! rows non-decreasing, < n                    one pass (parallel windows)
//! col_ptr[i] = first p with rows[p] ≥ i        one counting pass
//! per column j (= row j), in parallel:        columns strictly increasing, < n,
//!                                             values finite, a_ij stored and = a_ji
//! col_idx, values copied                      both at once (rayon::join)
//! ```
//!
//! The same contract and the same result, bit for bit, as
//! [`SparseSym::from_sorted_rows`] for every input (anything that is not
//! sorted, in range, finite and exactly symmetric goes through it, and so
//! through [`SparseSym::from_triplets`] with its errors). Why: on a
//! 10⁶-coordinate model these passes over 5·10⁶ entries were most of the
//! sparse assembly, and each column is checked on its own.

use super::{SparseSym, CHUNK, PARALLEL_MIN_DIM};
use crate::error::NumericError;
use rayon::prelude::*;

impl SparseSym {
    /// [`SparseSym::from_sorted_rows`], in parallel (module doc).
    ///
    /// # Errors
    /// As [`SparseSym::from_triplets`].
    pub fn from_sorted_rows_par(
        n: usize,
        rows: &[usize],
        cols: &[usize],
        values: &[f64],
    ) -> Result<Self, NumericError> {
        let len = values.len();
        let sequential = || Self::from_sorted_rows(n, rows, cols, values);
        if rows.len() != len || cols.len() != len || len < PARALLEL_MIN_DIM {
            return sequential();
        }
        let rows_sorted = rows.par_windows(2).all(|w| w[0] <= w[1]) && rows[len - 1] < n;
        if !rows_sorted {
            return sequential();
        }
        let mut col_ptr = vec![0usize; n + 1];
        rows.iter().for_each(|&i| col_ptr[i + 1] += 1);
        (0..n).for_each(|j| col_ptr[j + 1] += col_ptr[j]);
        let (row_idx, vals) = rayon::join(|| cols.to_vec(), || values.to_vec());
        let a = Self {
            n,
            col_ptr,
            row_idx,
            values: vals,
        };
        // Column j: rows strictly increasing and < n, values finite, and
        // every a_ij stored as a_ji with the same value.
        let plain_and_exact = (0..n).into_par_iter().with_min_len(CHUNK).all(|j| {
            let (r, v) = a.col(j);
            r.windows(2).all(|w| w[0] < w[1])
                && r.last().is_none_or(|&i| i < n)
                && r.iter()
                    .zip(v)
                    .all(|(&i, &x)| x.is_finite() && a.find(j, i).is_some_and(|q| a.values[q] == x))
        });
        if plain_and_exact {
            Ok(a)
        } else {
            sequential()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random sparse n × n matrix as sorted (row, column, value) triplets:
    /// symmetric or not, with zeros, ties and (if `bad`) a NaN or an index n.
    fn random(seed: u64, n: usize, symmetric: bool, bad: u64) -> Vec<(usize, usize, f64)> {
        let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let mut t = std::collections::BTreeMap::new();
        for i in 0..n {
            t.insert((i, i), (next() % 7) as f64 - 1.0);
            for _ in 0..(next() % 4) {
                let j = i.saturating_sub((next() % 40) as usize);
                let v = ((next() % 2001) as f64 - 1000.0) / 64.0;
                t.insert((i, j), v);
                let w = if symmetric {
                    v
                } else {
                    v + (next() % 2) as f64
                };
                t.insert((j, i), w);
            }
        }
        let mut t: Vec<_> = t.into_iter().map(|((i, j), v)| (i, j, v)).collect();
        match bad {
            1 => t[n / 2].2 = f64::NAN,
            2 => t.last_mut().unwrap().1 = n,
            3 => t.swap(n / 3, n / 3 + 1),
            _ => {}
        }
        t
    }

    #[test]
    fn the_parallel_constructor_is_the_sequential_one_bit_for_bit() {
        for seed in 0..12 {
            for n in [10, PARALLEL_MIN_DIM / 3, PARALLEL_MIN_DIM + 7] {
                let t = random(seed, n, seed % 3 != 0, seed % 4);
                let rows: Vec<usize> = t.iter().map(|e| e.0).collect();
                let cols: Vec<usize> = t.iter().map(|e| e.1).collect();
                let values: Vec<f64> = t.iter().map(|e| e.2).collect();
                let want = SparseSym::from_sorted_rows(n, &rows, &cols, &values);
                let got = SparseSym::from_sorted_rows_par(n, &rows, &cols, &values);
                match (want, got) {
                    (Ok(a), Ok(b)) => {
                        assert!(a.same_pattern(&b), "seed {seed} n {n}");
                        let bits = |m: &SparseSym| -> Vec<u64> {
                            m.values.iter().map(|v| v.to_bits()).collect()
                        };
                        assert_eq!(bits(&a), bits(&b), "seed {seed} n {n}");
                    }
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string()),
                    (a, b) => panic!("seed {seed} n {n}: {a:?} vs {b:?}"),
                }
            }
        }
    }
}
