//! The diagram's statuses and the physical poles of an LSCF diagram.
//!
//! Each pole of order nᵢ is matched one to one with the nearest unmatched
//! pole of order nᵢ₋₁ (greedy on the frequency distance, ascending); a match
//! is stable in frequency when |f − f′| ≤ [`FREQUENCY_TOLERANCE`]·f, in
//! damping when |ζ − ζ′| ≤ [`DAMPING_TOLERANCE`]·|ζ|, in shape when
//! MAC(ψ, ψ′) ≥ [`MAC_MIN`]. Matches link into chains; a chain that reaches
//! the highest order, ends with ζ > 0 and has at least
//! max(3, ⌈orders/4⌉) fully stable links is a physical mode: its pole at
//! the highest order, its uncertainty the standard deviation of f and ζ over
//! its stable members. The tolerances are relative, so the selection does
//! not depend on the unit of the data or the frequency.

use crate::identify::{PoleStatus, StabilisationDiagram};
use crate::linalg::Complex64;

/// Relative frequency tolerance of a stable pole.
pub const FREQUENCY_TOLERANCE: f64 = 0.01;
/// Relative damping tolerance of a stable pole.
pub const DAMPING_TOLERANCE: f64 = 0.05;
/// Smallest MAC of a shape-stable pole.
pub const MAC_MIN: f64 = 0.98;

/// A pole of the diagram with the order it belongs to.
#[derive(Debug, Clone)]
pub(crate) struct Candidate {
    /// λ, rad/s.
    pub lambda_rad_s: Complex64,
    /// Its unnormalised shape.
    pub shape: Vec<Complex64>,
}

/// A selected chain: the top pole and the statistics of its stable members.
#[derive(Debug, Clone)]
pub(crate) struct Chain {
    /// λ at the highest order.
    pub lambda_rad_s: Complex64,
    /// Stable links.
    pub stable: usize,
    /// σ of the undamped frequency (Hz) and damping over the stable members.
    pub sigma: (f64, f64),
}

/// MAC(a, b) = |aᴴb|²/((aᴴa)(bᴴb)) of complex shapes (0 for a zero shape).
pub fn mac(a: &[Complex64], b: &[Complex64]) -> f64 {
    let ab: Complex64 = a.iter().zip(b).map(|(x, y)| x.conj() * y).sum();
    let d =
        a.iter().map(|x| x.norm_sqr()).sum::<f64>() * b.iter().map(|x| x.norm_sqr()).sum::<f64>();
    if d > 0.0 {
        ab.norm_sqr() / d
    } else {
        0.0
    }
}

fn f_hz(l: Complex64) -> f64 {
    l.norm() / std::f64::consts::TAU
}

fn zeta(l: Complex64) -> f64 {
    -l.re / l.norm()
}

/// The statuses of `diagram`'s poles (`orders[i]` holds the candidates of
/// `diagram.orders[i]`, in the same order) and the physical chains.
pub(crate) fn select(diagram: &mut StabilisationDiagram, orders: &[Vec<Candidate>]) -> Vec<Chain> {
    // link[i][j]: the index in order i − 1 of the pole matched to pole j of order i.
    let mut link: Vec<Vec<Option<usize>>> = vec![Vec::new(); orders.len()];
    for i in 0..orders.len() {
        link[i] = vec![None; orders[i].len()];
        if i == 0 {
            for p in &mut diagram.orders[i].poles {
                p.status = PoleStatus::New;
            }
            continue;
        }
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (j, c) in orders[i].iter().enumerate() {
            for (k, b) in orders[i - 1].iter().enumerate() {
                let df = (f_hz(c.lambda_rad_s) - f_hz(b.lambda_rad_s)).abs() / f_hz(c.lambda_rad_s);
                if df <= FREQUENCY_TOLERANCE {
                    pairs.push((df, j, k));
                }
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut used = vec![false; orders[i - 1].len()];
        for (_, j, k) in pairs {
            if link[i][j].is_none() && !used[k] {
                link[i][j] = Some(k);
                used[k] = true;
            }
        }
        for (j, c) in orders[i].iter().enumerate() {
            diagram.orders[i].poles[j].status = match link[i][j] {
                None => PoleStatus::New,
                Some(k) => status(c, &orders[i - 1][k]),
            };
        }
    }
    let Some(top) = orders.len().checked_sub(1) else {
        return Vec::new();
    };
    let need = 3.max(orders.len().div_ceil(4));
    let mut chains = Vec::new();
    for (j, c) in orders[top].iter().enumerate() {
        if zeta(c.lambda_rad_s) <= 0.0 {
            continue;
        }
        let (mut i, mut jj) = (top, j);
        let mut members = Vec::new();
        while let Some(k) = link[i][jj] {
            if diagram.orders[i].poles[jj].status == PoleStatus::Stable {
                members.push(orders[i][jj].lambda_rad_s);
            }
            i -= 1;
            jj = k;
        }
        if members.len() >= need {
            chains.push(Chain {
                lambda_rad_s: c.lambda_rad_s,
                stable: members.len(),
                sigma: (sigma(&members, f_hz), sigma(&members, zeta)),
            });
        }
    }
    chains
}

fn status(a: &Candidate, b: &Candidate) -> PoleStatus {
    let (za, zb) = (zeta(a.lambda_rad_s), zeta(b.lambda_rad_s));
    let damping = (za - zb).abs() <= DAMPING_TOLERANCE * za.abs();
    let shape = mac(&a.shape, &b.shape) >= MAC_MIN;
    match (damping, shape) {
        (true, true) => PoleStatus::Stable,
        (true, false) => PoleStatus::FrequencyDamping,
        (false, true) => PoleStatus::FrequencyShape,
        (false, false) => PoleStatus::Frequency,
    }
}

/// The sample standard deviation of `g` over `v` (0 for one member).
fn sigma(v: &[Complex64], g: fn(Complex64) -> f64) -> f64 {
    let n = v.len() as f64;
    if v.len() < 2 {
        return 0.0;
    }
    let mean = v.iter().map(|&l| g(l)).sum::<f64>() / n;
    (v.iter().map(|&l| (g(l) - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
}
