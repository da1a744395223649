//! Cholesky factor, inverse factor and congruences of small symmetric
//! matrices (row-major, n × n, no allocation).
//!
//! ```text
//! A = L Lᵀ                       L lower triangular, l_jj > 0
//! C = L⁻¹ A L⁻ᵀ                  X = L⁻¹A, C = L⁻¹Xᵀ, then (C + Cᵀ)/2
//! C = T A Tᵀ                     (T A) then (T A) Tᵀ, both as dot products
//! ```

/// Lower Cholesky factor of the symmetric n × n `a` into `l` (upper part
/// zeroed); false if `a` is not positive definite (a pivot ≤ 0 or NaN).
pub fn cholesky(a: &[f64], n: usize, l: &mut [f64]) -> bool {
    l[..n * n].fill(0.0);
    for j in 0..n {
        let mut d = a[j * n + j];
        for p in 0..j {
            d -= l[j * n + p] * l[j * n + p];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        l[j * n + j] = d;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for p in 0..j {
                s -= l[i * n + p] * l[j * n + p];
            }
            l[i * n + j] = s / d;
        }
    }
    true
}

/// Overwrites `b` with A⁻¹b, given the lower Cholesky factor `l` of A
/// (from [`cholesky`]): forward then backward substitution.
pub fn cholesky_solve(l: &[f64], n: usize, b: &mut [f64]) {
    for i in 0..n {
        let mut s = b[i];
        for p in 0..i {
            s -= l[i * n + p] * b[p];
        }
        b[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for p in i + 1..n {
            s -= l[p * n + i] * b[p];
        }
        b[i] = s / l[i * n + i];
    }
}

/// L⁻¹ of the lower-triangular `l` into `inv` (lower triangular), column by
/// column by forward substitution.
pub fn inverse_lower(l: &[f64], n: usize, inv: &mut [f64]) {
    inv[..n * n].fill(0.0);
    for c in 0..n {
        for i in c..n {
            let mut s = if i == c { 1.0 } else { 0.0 };
            for p in c..i {
                s -= l[i * n + p] * inv[p * n + c];
            }
            inv[i * n + c] = s / l[i * n + i];
        }
    }
}

/// C = L⁻¹ A L⁻ᵀ for the symmetric `a` and the Cholesky factor `l`, by two
/// forward substitutions (X = L⁻¹A into `x`, then C = L⁻¹Xᵀ into `c`), and
/// symmetrised (c_ij = c_ji = (c_ij + c_ji)/2).
pub fn reduce_congruence(l: &[f64], a: &[f64], n: usize, x: &mut [f64], c: &mut [f64]) {
    for j in 0..n {
        for i in 0..n {
            let mut s = a[i * n + j];
            for p in 0..i {
                s -= l[i * n + p] * x[p * n + j];
            }
            x[i * n + j] = s / l[i * n + i];
        }
    }
    for j in 0..n {
        for i in 0..n {
            let mut s = x[j * n + i];
            for p in 0..i {
                s -= l[i * n + p] * c[p * n + j];
            }
            c[i * n + j] = s / l[i * n + i];
        }
    }
    for i in 0..n {
        for j in i + 1..n {
            let v = 0.5 * (c[i * n + j] + c[j * n + i]);
            c[i * n + j] = v;
            c[j * n + i] = v;
        }
    }
}

/// C = T A Tᵀ for an explicit `t` (e.g. T = L⁻¹ from [`inverse_lower`]):
/// `ta` receives T A, `c` the full (symmetric up to rounding) result.
pub fn congruence(t: &[f64], a: &[f64], n: usize, ta: &mut [f64], c: &mut [f64]) {
    for p in 0..n {
        for q in 0..n {
            ta[p * n + q] = (0..n).map(|r| t[p * n + r] * a[r * n + q]).sum();
        }
    }
    for p in 0..n {
        for q in 0..n {
            c[p * n + q] = (0..n).map(|r| ta[p * n + r] * t[q * n + r]).sum();
        }
    }
}
