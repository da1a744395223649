//! Multistart over the box: deterministic starting points, solved in
//! parallel, and the distinct solutions among the ends.
//!
//! ```text
//! starts     u⁰ (the model's own values, clamped), then k = 1 … count−1:
//!            u_j = ln LO_j + frac(h_{b_j}(k) + σ_j) · (ln HI_j − ln LO_j)
//!            h_b the radical inverse in the j-th prime base b_j (Halton), σ_j ∈ [0, 1)
//!            a shift drawn from the seed by SplitMix64 (Cranley–Patterson rotation)
//! solve      Levenberg–Marquardt from every start, in parallel (lm.rs); each
//!            end is a function of its start alone
//! project    the met ends, in start order, in waves of WAVE = 2 run in parallel,
//!            each moved to the nearest point of its solution set (nearest.rs);
//!            a projection whose iterate enters the basin of a solution of an
//!            earlier wave stops there, as that solution
//! basin      the ball max_j |u_j − u*_j| ≤ ρ around a reached solution u*, ρ the
//!            distance from u* of the earliest iterate of its own projection after
//!            which every iterate was nearer u* than the one before (the
//!            converged tail, where the iteration was seen to contract), at most
//!            BASIN_CAP = 0.05; ρ = 1e-6 (MERGE_DISTANCE) for any other end
//! distinct   two met solutions are one when max_j |Δu_j| ≤ 1e-6
//!            (the parameters agree to a relative 1e-6); with only one-sided
//!            targets (no equation: the feasible set has interior), two feasible
//!            ends are one when the segment between them in ln p is feasible at
//!            SEGMENT_POINTS interior points (one connected feasible region);
//!            the one nearer u⁰ is kept, the region's least-change point found
//! order      by ‖u − u⁰‖₂, the change in log-parameters (nearest first)
//! ```
//!
//! The same seed gives the same starts on any machine and thread count, and
//! the same solutions: the waves are fixed (not the thread count), and the
//! starts' Levenberg–Marquardt ends may be computed anywhere (a Dask worker,
//! `beatlab.distributed.tune`) before [`merge`] projects and compares them.
//! On a solution set of dimension > 0 every start ends somewhere on the set
//! and most project to the same point; stopping them at its basin saves
//! most of their projections (the 20-DOF chain of bench/tune.sh: the 14
//! starts after the first wave stop after ≈ 3.6 updates, against 13–19).

use super::dense::norm;
use super::lm::{cost, solve, Bounds, LeastChange, Problem, Solve, Stop, Tolerances};
use super::nearest::{max_distance, nearest_or_known, Basin, Projected};
use super::residual::RowKind;
use crate::error::Result;
use rayon::prelude::*;

/// Two met solutions closer than this in max_j |Δ ln p_j| are one.
pub const MERGE_DISTANCE: f64 = 1e-6;

/// Met ends projected together before they are compared with the
/// solutions found (fixed, so that the result does not depend on the
/// number of threads).
pub const WAVE: usize = 2;

/// The largest basin radius, max_j |Δ ln p_j| (a 5 % change).
pub const BASIN_CAP: f64 = 0.05;

/// Interior points of the segment tested for feasibility between two
/// feasible ends of a problem with one-sided targets only.
pub const SEGMENT_POINTS: usize = 8;

/// The default number of starts (the model's own point among them).
pub const DEFAULT_STARTS: usize = 16;

/// The default seed of the shift.
pub const DEFAULT_SEED: u64 = 28;

const PRIMES: [u64; 40] = [
    2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97,
    101, 103, 107, 109, 113, 127, 131, 137, 139, 149, 151, 157, 163, 167, 173,
];

fn radical_inverse(mut k: u64, base: u64) -> f64 {
    let (mut x, mut f) = (0.0, 1.0 / base as f64);
    while k > 0 {
        x += (k % base) as f64 * f;
        k /= base;
        f /= base as f64;
    }
    x
}

fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) as f64 / 2f64.powi(64)
}

/// The starting points: `origin` clamped, then `count − 1` shifted Halton
/// points of the box (dimensions past the 40th prime take SplitMix64 draws).
pub fn starts(bounds: &Bounds, origin: &[f64], count: usize, seed: u64) -> Vec<Vec<f64>> {
    let n = origin.len();
    let mut state = seed;
    let shift: Vec<f64> = (0..n).map(|_| splitmix(&mut state)).collect();
    let mut out = vec![bounds.clamp(origin)];
    for k in 1..count.max(1) as u64 {
        out.push(
            (0..n)
                .map(|j| {
                    let h = match PRIMES.get(j) {
                        Some(&b) => radical_inverse(k, b),
                        None => splitmix(&mut state),
                    };
                    let t = (h + shift[j]).fract();
                    bounds.lower[j] + t * (bounds.upper[j] - bounds.lower[j])
                })
                .collect(),
        );
    }
    out
}

/// Solves from every start in parallel; a start where the model cannot be
/// analysed is dropped. Each end depends on its start alone.
pub fn solve_all(
    problem: &dyn Problem,
    bounds: &Bounds,
    starts: &[Vec<f64>],
    tol: &Tolerances,
) -> Vec<Solve> {
    starts
        .par_iter()
        .map(|s| solve(problem, bounds, s, tol))
        .collect::<Vec<Result<Solve>>>()
        .into_iter()
        .filter_map(Result::ok)
        .collect()
}

/// What [`merge`] makes of the starts' ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The distinct met solutions, nearest the origin first (each the
    /// nearest point of its solution set, or its feasible region's).
    pub solutions: Vec<Solve>,
    /// The unmet end of lowest cost, when no end met the targets.
    pub closest: Option<Solve>,
    /// Residual evaluations: the ends' and the projections'.
    pub evaluations: usize,
    /// Met ends found to be a solution already found (in a basin, or
    /// merged by the distinct rule).
    pub duplicates: usize,
}

/// The distinct solutions among `ends` (in start order): the module doc's
/// project, basin and distinct rules.
pub fn merge(
    problem: &dyn Problem,
    bounds: &Bounds,
    origin: &[f64],
    ends: Vec<Solve>,
    tol: &Tolerances,
) -> Merged {
    let mut evaluations: usize = ends.iter().map(|s| s.evaluations).sum();
    let closest = ends
        .iter()
        .filter(|s| s.stop != Stop::Met)
        .min_by(|a, b| cost(&a.rows).total_cmp(&cost(&b.rows)))
        .cloned();
    let met: Vec<Solve> = ends.into_iter().filter(|s| s.stop == Stop::Met).collect();
    let mut kept: Vec<Solve> = Vec::new();
    let mut basins: Vec<Basin> = Vec::new();
    let mut duplicates = 0;
    for wave in met.chunks(WAVE) {
        let projected: Vec<Projected> = wave
            .par_iter()
            .map(|s| nearest_or_known(problem, bounds, origin, s.clone(), tol, &basins))
            .collect();
        for (p, end) in projected.into_iter().zip(wave) {
            let (s, path) = match p {
                Projected::Known(_, used) => {
                    evaluations += used - end.evaluations;
                    duplicates += 1;
                    continue;
                }
                Projected::Solution(s, path) => (s, path),
            };
            evaluations += s.evaluations - end.evaluations;
            match kept.iter().position(|k| same(problem, k, &s)) {
                Some(i) => {
                    duplicates += 1;
                    if distance(&s.u, origin) < distance(&kept[i].u, origin) {
                        basins[i] = basin(&s, &path);
                        kept[i] = s;
                    }
                }
                None => {
                    basins.push(basin(&s, &path));
                    kept.push(s);
                }
            }
        }
    }
    kept.sort_by(|a, b| distance(&a.u, origin).total_cmp(&distance(&b.u, origin)));
    Merged {
        closest: if kept.is_empty() { closest } else { None },
        solutions: kept,
        evaluations,
        duplicates,
    }
}

/// The basin of a solution from its projection's path (module doc).
fn basin(s: &Solve, path: &[f64]) -> Basin {
    let mut radius = MERGE_DISTANCE;
    if s.least_change == LeastChange::Reached {
        // The converged tail: from the end back while each earlier iterate
        // is farther than the one after it.
        let mut k = path.len() - 1;
        while k > 0 && path[k - 1] > path[k] {
            k -= 1;
        }
        radius = path[k].clamp(MERGE_DISTANCE, BASIN_CAP);
    }
    Basin {
        u: s.u.clone(),
        radius,
    }
}

/// Whether two met solutions are one (module doc): within MERGE_DISTANCE,
/// or, with one-sided targets only, joined by a feasible segment.
fn same(problem: &dyn Problem, a: &Solve, b: &Solve) -> bool {
    if max_distance(&a.u, &b.u) <= MERGE_DISTANCE {
        return true;
    }
    let one_sided = a.rows.kinds.iter().all(|k| *k == RowKind::Constraint);
    one_sided
        && (1..=SEGMENT_POINTS).all(|i| {
            let t = i as f64 / (SEGMENT_POINTS + 1) as f64;
            let u: Vec<f64> = a.u.iter().zip(&b.u).map(|(x, y)| x + t * (y - x)).collect();
            problem.rows(&u).is_ok_and(|r| r.max_abs() <= 0.0)
        })
}

/// ‖u − origin‖₂.
pub fn distance(u: &[f64], origin: &[f64]) -> f64 {
    norm(&u.iter().zip(origin).map(|(a, b)| a - b).collect::<Vec<_>>())
}
