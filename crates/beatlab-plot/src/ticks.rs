//! Axis ranges, tick positions and tick labels.
//!
//! Everything works in *axis space*: the data value on a linear axis, its
//! `log10` on a logarithmic one. Tick generators return candidate tick sets
//! from dense to sparse; the caller (which knows pixel sizes and can measure
//! text) picks the densest one whose labels fit.
//!
//! Linear axes use steps 1, 2, 2.5, 5 × 10ᵏ; when the largest tick is
//! ≥ 10⁴ or < 10⁻² the labels are divided by a power 10³ᵐ that is shown
//! once as a multiplier ("×10³"). Logarithmic axes spanning at least two
//! decades get ticks at (every n-th) decade labelled 10ᵏ with light minor
//! grid lines at 2…9 × 10ᵏ; narrower log axes get ticks at 1, 2, 5 × 10ᵏ
//! or, failing that, linear ticks.

use crate::series::Scale;

/// One labelled tick, at `pos` in axis space.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    pub pos: f64,
    pub label: String,
}

/// A tick set: labelled major ticks, unlabelled minor grid positions and an
/// optional common multiplier of the labels (e.g. `"×10⁻³"`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Ticks {
    pub major: Vec<Tick>,
    pub minor: Vec<f64>,
    pub multiplier: Option<String>,
}

/// Widens a degenerate axis-space range `lo == hi` (constant data) and pads a
/// proper one by 5 % of its span on each side.
pub fn padded_range(scale: Scale, lo: f64, hi: f64) -> (f64, f64) {
    let span = hi - lo;
    let tiny = 1e-12 * lo.abs().max(hi.abs()).max(1e-300);
    if span <= tiny {
        let d = match scale {
            Scale::Log10 => 0.5,
            Scale::Linear | Scale::Index if lo == 0.0 => 1.0,
            Scale::Linear | Scale::Index => 0.1 * lo.abs(),
        };
        (lo - d, hi + d)
    } else {
        (lo - 0.05 * span, hi + 0.05 * span)
    }
}

/// Widens a degenerate range without padding a proper one (for maps, whose
/// extent is exactly the grid, and for colour ranges).
pub fn nondegenerate(scale: Scale, lo: f64, hi: f64) -> (f64, f64) {
    if hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        padded_range(scale, lo, hi)
    } else {
        (lo, hi)
    }
}

/// Candidate tick sets for the axis-space range `[lo, hi]`, dense to sparse.
pub fn candidates(scale: Scale, lo: f64, hi: f64) -> Vec<Ticks> {
    match scale {
        Scale::Linear => linear_candidates(lo, hi),
        Scale::Index => {
            let whole: Vec<Ticks> = linear_steps(lo, hi)
                .into_iter()
                .filter(|s| *s >= 1.0 && s.fract() == 0.0)
                .map(|step| {
                    let first = (lo / step - 1e-9).ceil() as i64;
                    let last = (hi / step + 1e-9).floor() as i64;
                    let values: Vec<f64> = (first..=last).map(|i| i as f64 * step).collect();
                    linear_labels(&values, step)
                })
                .collect();
            if whole.is_empty() {
                // Less than one unit wide: a tick at each whole number inside.
                let values: Vec<f64> = ((lo.ceil() as i64)..=(hi.floor() as i64))
                    .map(|i| i as f64)
                    .collect();
                vec![linear_labels(&values, 1.0)]
            } else {
                whole
            }
        }
        Scale::Log10 => log_candidates(lo, hi),
    }
}

/// The densest candidate accepted by `fits`, else the sparsest one.
pub fn choose(scale: Scale, lo: f64, hi: f64, fits: impl Fn(&Ticks) -> bool) -> Ticks {
    let mut all = candidates(scale, lo, hi);
    match all.iter().position(&fits) {
        Some(i) => all.swap_remove(i),
        None => all.pop().unwrap_or_default(),
    }
}

/// Most ticks a rounded axis end is aligned to (see [`round_end`]).
const ROUND_END_TICKS: i64 = 7;

/// The end of a linear axis from `lo` that covers `hi` and falls on a tick:
/// `hi` rounded up to a multiple of the finest 1-2-2.5-5 step that puts at
/// most seven ticks on `[lo, hi]` (`round_end(0, 11.3) = 12`, step 2). A
/// range that is not finite and increasing is returned unchanged (`hi`).
pub fn round_end(lo: f64, hi: f64) -> f64 {
    let fits = |step: f64| {
        let ticks = ((hi / step).floor() - (lo / step).ceil()) as i64 + 1;
        ticks <= ROUND_END_TICKS
    };
    match linear_steps(lo, hi).into_iter().find(|&s| fits(s)) {
        Some(step) => (hi / step - 1e-9).ceil() * step,
        None => hi,
    }
}

fn linear_steps(lo: f64, hi: f64) -> Vec<f64> {
    let span = hi - lo;
    if span.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) || !span.is_finite() {
        return Vec::new();
    }
    let mut steps = Vec::new();
    let mut k = (span / 12.0).log10().floor() as i32 - 1;
    loop {
        for m in [1.0, 2.0, 2.5, 5.0] {
            let step = m * 10f64.powi(k);
            let count = ((hi / step).floor() - (lo / step).ceil()) as i64 + 1;
            if count <= 12 {
                steps.push(step);
            }
            if count <= 2 || steps.len() >= 8 {
                return steps;
            }
        }
        k += 1;
    }
}

fn linear_candidates(lo: f64, hi: f64) -> Vec<Ticks> {
    linear_steps(lo, hi)
        .into_iter()
        .map(|step| {
            let first = (lo / step - 1e-9).ceil() as i64;
            let last = (hi / step + 1e-9).floor() as i64;
            let values: Vec<f64> = (first..=last).map(|i| i as f64 * step).collect();
            linear_labels(&values, step)
        })
        .collect()
}

/// Labels for equally spaced linear ticks, with a common multiplier for very
/// large or very small values.
fn linear_labels(values: &[f64], step: f64) -> Ticks {
    let mag = values.iter().fold(0f64, |m, v| m.max(v.abs()));
    let exp = if mag >= 1e4 || (mag > 0.0 && mag < 1e-2) {
        3 * (mag.log10().floor() as i32).div_euclid(3)
    } else {
        0
    };
    let unit = 10f64.powi(exp);
    let scaled = step / unit;
    let decimals = (0..=12)
        .find(|&d| {
            let f = scaled * 10f64.powi(d);
            // f ≥ ½: a step far below the label unit needs its digits.
            f.round() >= 1.0 && (f - f.round()).abs() < 1e-6 * f.max(1.0)
        })
        .unwrap_or(12) as usize;
    let major = values
        .iter()
        .map(|&v| {
            let v = if v.abs() < 1e-9 * step { 0.0 } else { v };
            Tick {
                pos: v,
                label: minus(&format!("{:.*}", decimals, v / unit)),
            }
        })
        .collect();
    Ticks {
        major,
        minor: Vec::new(),
        multiplier: (exp != 0).then(|| format!("×10{}", superscript(exp))),
    }
}

fn log_candidates(lo: f64, hi: f64) -> Vec<Ticks> {
    let k0 = (lo - 1e-9).ceil() as i64;
    let k1 = (hi + 1e-9).floor() as i64;
    let in_range = |p: f64| p >= lo - 1e-9 && p <= hi + 1e-9;
    let mut out = Vec::new();
    // Up to about two decades (or fewer than three decade ticks): mantissa
    // ticks 1, 2, 5 × 10ᵏ first.
    if hi - lo <= 2.3 || k1 - k0 < 2 {
        let mantissa_sets: [&[u32]; 4] = [&[1, 2, 3, 4, 5, 6, 7, 8, 9], &[1, 2, 5], &[1, 3], &[1]];
        for set in mantissa_sets {
            let (mut values, mut minor) = (Vec::new(), Vec::new());
            for k in (k0 - 1)..=k1 {
                for m in 1..=9u32 {
                    let p = k as f64 + f64::from(m).log10();
                    if in_range(p) {
                        if set.contains(&m) {
                            values.push(f64::from(m) * 10f64.powi(k as i32));
                        } else {
                            minor.push(p);
                        }
                    }
                }
            }
            if values.len() >= 2 && (set.len() > 1 || k1 > k0) {
                out.push(Ticks {
                    major: value_labels(&values),
                    minor,
                    multiplier: None,
                });
            }
        }
    }
    if k1 - k0 >= 1 {
        for every in [1i64, 2, 3, 4, 5, 10, 20, 25, 50, 100] {
            let decades: Vec<i64> = (k0..=k1).filter(|k| k.rem_euclid(every) == 0).collect();
            if decades.len() < 2 && every > 1 {
                break;
            }
            let minor = if every == 1 && hi - lo <= 10.0 {
                (k0 - 1..=k1)
                    .flat_map(|k| (2..=9).map(move |m| k as f64 + (m as f64).log10()))
                    .filter(|&p| in_range(p))
                    .collect()
            } else {
                (k0..=k1)
                    .filter(|k| k.rem_euclid(every) != 0)
                    .map(|k| k as f64)
                    .collect()
            };
            let major = decades
                .iter()
                .map(|&k| Tick {
                    pos: k as f64,
                    label: format!("10{}", superscript(k as i32)),
                })
                .collect();
            out.push(Ticks {
                major,
                minor,
                multiplier: None,
            });
        }
    }
    if out.is_empty() {
        // Less than a decade without two mantissa ticks: linear ticks in
        // data space.
        for lin in linear_candidates(10f64.powf(lo), 10f64.powf(hi)) {
            let values: Vec<f64> = lin
                .major
                .iter()
                .map(|t| t.pos)
                .filter(|&v| v > 0.0)
                .collect();
            out.push(Ticks {
                major: value_labels(&values),
                minor: Vec::new(),
                multiplier: None,
            });
        }
    }
    out
}

/// Log-axis ticks at `values` with consistent labels: plain numbers when
/// all lie in [0.01, 10⁴), else `m×10ᵏ` for all.
fn value_labels(values: &[f64]) -> Vec<Tick> {
    let plain = values.iter().all(|&v| (0.01..1e4).contains(&v.abs()));
    values
        .iter()
        .map(|&v| Tick {
            pos: v.log10(),
            label: if plain {
                format_value(v)
            } else {
                format_sci(v)
            },
        })
        .collect()
}

/// Compact label of a single value: up to four significant digits for
/// 10⁻³ ≤ |v| < 10⁵, else `m×10ᵏ` (or `10ᵏ` when `m = 1`) (as tick labels
/// are written; for numbers in labels).
pub fn format_value(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 {
            "0".into()
        } else {
            minus(&format!("{v}"))
        };
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        return minus(&trim_zeros(format!("{:.*}", decimals, v)));
    }
    format_sci(v)
}

/// `m×10ᵏ` (or `10ᵏ` when `m = 1`) with up to three significant digits
/// (as tick labels are written; for numbers in labels).
pub fn format_sci(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format_value(v);
    }
    let mut exp = v.abs().log10().floor() as i32;
    let mut m = v / 10f64.powi(exp);
    if (m.abs() * 100.0).round() >= 1000.0 {
        exp += 1;
        m /= 10.0;
    }
    let m = trim_zeros(format!("{:.2}", m));
    let tail = format!("10{}", superscript(exp));
    match m.as_str() {
        "1" => tail,
        "-1" => format!("−{tail}"),
        _ => format!("{}×{tail}", minus(&m)),
    }
}

fn trim_zeros(s: String) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Typographic minus sign; also turns `-0` into `0`.
fn minus(s: &str) -> String {
    let t = s.trim_start_matches('-');
    if t.chars().all(|c| c == '0' || c == '.') {
        return t.to_string();
    }
    s.replace('-', "−")
}

/// An integer in Unicode superscript digits (DejaVu Sans has them all).
pub fn superscript(n: i32) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect()
}
