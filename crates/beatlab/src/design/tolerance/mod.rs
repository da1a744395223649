//! Tolerances propagated to the modes: how far the natural frequencies
//! f_i (Hz) and the beat period T_b (s) move when the parameters are only
//! known within tolerances — to first order, by Monte Carlo, and in the
//! worst case over the tolerance box — and whether the design is fragile.
//!
//! | module | what it is |
//! |---|---|
//! | `spec` | what `c1=5%` and `c1=±100 N/m` mean under `normal` (σ, truncated at ±3σ) and `uniform` (±bound); the box |
//! | `random` | the counter-based SplitMix64 and the normal inverse (AS 241): sample i a function of (seed, i) |
//! | `batch` | the Monte Carlo's fast path for n = 2 (M constant, K linear in the springs): a chunk at a time, the same bits |
//! | `points` | f_i and T_b at many parameter vectors by the map engine's kernels (the fast path) |
//! | `monte_carlo` | N samples in parallel, reproducible bit for bit for any thread count or split |
//! | `statistics` | mean, std, quantiles (definition 7), extremes, histogram (by sorting, and without: `summarize`) |
//! | `blocks` | the first pass over a block (Neumaier sum, extremes, finite range), the compensated sums |
//! | `histogram` | the histogram's counts from the selection's fine counts (no division per value), exactly |
//! | `order` | exact order statistics of a large sample by counting bins, then selecting inside one |
//! | `gradient` | ∂f_i/∂p, ∂T_b/∂p at a point from ∂λ_i/∂p = φ_iᵀ(∂K/∂p − λ_i ∂M/∂p)φ_i |
//! | `first_order` | σ_q² = Σ (∂q/∂p_j σ_j)², the linear worst case Σ \|∂q/∂p_j\| h_j |
//! | `worst_case` | min and max over the box: vertices, then bounded projected-gradient ascent; coalescence in the box |
//! | `limit` | `T_b=5%`: the central 95 % interval against the user's limit (fragility) |
//!
//! The facade's [`crate::facade::Study::tolerances`] composes them.

pub mod batch;
pub mod blocks;
pub mod first_order;
pub mod gradient;
mod histogram;
pub mod limit;
pub mod monte_carlo;
pub mod order;
pub mod points;
pub mod random;
pub mod spec;
pub mod statistics;
pub mod worst_case;

pub use first_order::FirstOrder;
pub use limit::{Limit, LimitAmount, LimitCheck};
pub use spec::{Amount, Distribution, ResolvedTolerance, Tolerance};
pub use statistics::{Histogram, QuantileValue, SampleStatistics};
pub use worst_case::{Extreme, WorstCase, WorstCaseResult};
