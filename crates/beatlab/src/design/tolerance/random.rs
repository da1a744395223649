//! The samples' random numbers: a counter-based SplitMix64, so that sample
//! i is a function of (seed, i) alone — the same bits whatever the number
//! of threads, the chunking, or the machine of a Dask worker.
//!
//! ```text
//! x = seed + (i·d + j + 1)·γ  (mod 2⁶⁴),  γ = 0x9E3779B97F4A7C15
//! u_ij = (mix(x) >> 11 + ½)·2⁻⁵³ ∈ (0, 1)        (parameter j of sample i, d parameters)
//! mix: z ← (z ⊕ z>>30)·0xBF58476D1CE4E5B9; z ← (z ⊕ z>>27)·0x94D049BB133111EB; z ⊕ z>>31
//! ```
//!
//! That is exactly the SplitMix64 sequence of Steele, Lea & Flood (2014),
//! "Fast splittable pseudorandom number generators" (the generator Java's
//! `SplittableRandom` uses and that seeds xoshiro), read at position
//! i·d + j: it passes BigCrush, and reading it at any position costs one
//! multiply-add and the mix (≈ 1 ns). It is the generator the library
//! already uses for its Lanczos starts and probes, so no dependency is
//! added; a stream-based generator (ChaCha, xoshiro) would need jumps per
//! chunk to be thread-count independent, which the counter makes free.
//! Period 2⁶⁴: ample for the ≤ 2³² samples × d allowed.
//!
//! Normal deviates by inversion, z = Φ⁻¹(u'), with u' = Φ(−3) + u·(Φ(3) −
//! Φ(−3)) so that z is exactly the normal truncated to |z| ≤ 3 (one
//! uniform per deviate, no rejection: the counter stays one per parameter).
//! Φ⁻¹ is Wichura's AS 241 (PPND16, Applied Statistics 37, 1988), relative
//! error about 1e-16 over the range used here.

/// The SplitMix64 increment γ (2⁶⁴/φ, odd).
const GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// Φ(−3) of N(0, 1): the lower end of the truncated normal's u.
pub(crate) const NORMAL_CDF_MINUS_3: f64 = 0.001_349_898_031_630_094_6;

/// SplitMix64's output function.
#[inline(always)]
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// u ∈ (0, 1) (never 0 or 1) at counter position `position` of `seed`.
#[inline(always)]
pub fn uniform(seed: u64, position: u64) -> f64 {
    uniform_of(state(seed, position))
}

/// x = seed + (position + 1)·γ (mod 2⁶⁴), the state u is mixed from.
#[inline(always)]
pub fn state(seed: u64, position: u64) -> u64 {
    seed.wrapping_add(position.wrapping_add(1).wrapping_mul(GAMMA))
}

/// The state's step between positions `stride` apart: the state of
/// position p + stride is that of p plus stride·γ (mod 2⁶⁴), so a run of
/// positions costs an addition each instead of a multiplication.
#[inline(always)]
pub fn state_step(stride: u64) -> u64 {
    stride.wrapping_mul(GAMMA)
}

/// u ∈ (0, 1) of state `x` ([`state`]).
#[inline(always)]
pub fn uniform_of(x: u64) -> f64 {
    ((mix(x) >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal deviate truncated to |z| ≤ 3, from u ∈ (0, 1).
#[inline]
pub fn truncated_normal(u: f64) -> f64 {
    let mass = crate::design::tolerance::spec::NORMAL_MASS_WITHIN_3;
    normal_quantile(NORMAL_CDF_MINUS_3 + u * mass)
}

/// Φ⁻¹(p) for p ∈ (0, 1): AS 241 (PPND16).
pub fn normal_quantile(p: f64) -> f64 {
    let q = p - 0.5;
    if q.abs() <= 0.425 {
        let r = 0.180625 - q * q;
        let num = (((((((2509.0809287301227 * r + 33430.57558358813) * r + 67265.7709270087)
            * r
            + 45921.95393154987)
            * r
            + 13731.69376550946)
            * r
            + 1971.5909503065513)
            * r
            + 133.14166789178438)
            * r
            + 3.3871328727963665)
            * q;
        let den = ((((((5226.495278852854 * r + 28729.085735721943) * r + 39307.89580009271)
            * r
            + 21213.794301586597)
            * r
            + 5394.196021424751)
            * r
            + 687.1870074920579)
            * r
            + 42.31333070160091)
            * r
            + 1.0;
        return num / den;
    }
    let tail = if q < 0.0 { p } else { 1.0 - p };
    let mut r = (-tail.ln()).sqrt();
    let value = if r <= 5.0 {
        r -= 1.6;
        let num = ((((((0.0007745450142783414 * r + 0.022723844989269184) * r
            + 0.2417807251774506)
            * r
            + 1.2704582524523684)
            * r
            + 3.6478483247632045)
            * r
            + 5.769497221460691)
            * r
            + 4.630337846156545)
            * r
            + 1.4234371107496835;
        let den = ((((((1.0507500716444169e-09 * r + 0.0005475938084995345) * r
            + 0.015198666563616457)
            * r
            + 0.14810397642748008)
            * r
            + 0.6897673349851)
            * r
            + 1.6763848301838038)
            * r
            + 2.053191626637759)
            * r
            + 1.0;
        num / den
    } else {
        r -= 5.0;
        let num = ((((((2.010334399292288e-07 * r + 2.7115555687434876e-05) * r
            + 0.0012426609473880784)
            * r
            + 0.026532189526576124)
            * r
            + 0.29656057182850487)
            * r
            + 1.7848265399172913)
            * r
            + 5.463784911164114)
            * r
            + 6.657904643501103;
        let den = ((((((2.0442631033899397e-15 * r + 1.421511758316446e-07) * r
            + 1.8463183175100548e-05)
            * r
            + 0.0007868691311456133)
            * r
            + 0.014875361290850615)
            * r
            + 0.1369298809227358)
            * r
            + 0.599832206555888)
            * r
            + 1.0;
        num / den
    };
    if q < 0.0 {
        -value
    } else {
        value
    }
}
