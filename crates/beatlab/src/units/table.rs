//! The unit symbols beatlab knows, and the SI prefix rule.
//!
//! Each symbol has an exact SI factor, a dimension in (kg, m, s) and what it
//! counts of an angle ([`Angle`]): radians (`rad`, `deg`) or turns (`rev`,
//! `cycle`, and the turns per time `Hz`, `rpm`, `cpm`, `rps`). A turn is
//! 2π rad ([`RADIANS_PER_TURN`]); the factor of a turn unit is that of its
//! turns (`rpm` = 1/60 turn/s), so that a number written in Hz keeps the
//! value it has always had, and the count is converted only where a field
//! says how it counts angles ([`super::AngleCount`]).
//!
//! The imperial and US customary units are the exact definitions of the
//! international yard and pound (1959) and of standard gravity:
//!
//! ```text
//! in = 0.0254 m          ft = 0.3048 m      yd = 0.9144 m      mi = 1609.344 m
//! lb = 0.45359237 kg     oz = lb/16         lbf = lb·g₀, g₀ = 9.80665 m/s²
//! kip = 1000 lbf         slug = lbf·s²/ft   psi = lbf/in²      ksi = 1000 psi
//! ```
//!
//! **Prefixes.** n µ u m k M G (10⁻⁹ … 10⁹; `u` is µ) attach to the SI
//! symbols g, m, s, N, J, Pa, Hz and rad, and c (10⁻²) to m only (`cm`). An
//! exact symbol is looked up before the prefix rule, which settles the
//! ambiguous spellings: `min` is the minute (not a milli-inch), `mm` the
//! millimetre, `ms` the millisecond (metre times second is `m*s`), `kg` the
//! kilogram (no prefix on it: `mkg` is unknown), `t` the tonne (no prefix),
//! `Pa` the pascal (`P` alone is unknown), `cd`, `cs` and `ft` are not
//! prefixed forms (`ft` is the foot). The factor of a prefixed decimal
//! symbol is the correctly rounded power of ten (`mg` = 1e-6 kg exactly as
//! written), not a product of two rounded factors.

use super::Dimension;
use std::f64::consts::PI;

/// 2π: the radians in one turn (one revolution, one cycle).
pub const RADIANS_PER_TURN: f64 = 2.0 * PI;

/// The seconds in a minute (`min`, and the "per minute" of `rpm` and `cpm`).
pub const SECONDS_PER_MINUTE: f64 = 60.0;

/// Standard gravity g₀, m/s² (exact by definition; `lbf` = lb·g₀).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The international pound, kg (exact).
pub const POUND: f64 = 0.45359237;

/// The international inch, m (exact).
pub const INCH: f64 = 0.0254;

/// The international foot, m (exact).
pub const FOOT: f64 = 0.3048;

/// What a symbol counts of an angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Angle {
    /// No angle (kg, m, s, N, …).
    None,
    /// Radians (`rad`; `deg` is π/180 of them).
    Radian,
    /// Turns (`rev`, `cycle`; `Hz` is a turn per second).
    Turn,
}

/// Which prefixes a symbol takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Prefixes {
    /// None (`kg`, `min`, `lb`, …).
    None,
    /// n µ u m k M G.
    Si,
    /// n µ u m c k M G (the metre).
    SiAndCenti,
}

/// One unit symbol.
#[derive(Debug, Clone, Copy)]
pub(super) struct Symbol {
    /// As written.
    pub name: &'static str,
    /// SI factor (of its turns, for a turn unit).
    pub factor: f64,
    /// Decimal exponent when the factor is a power of ten (for prefixes).
    decade: Option<i32>,
    /// Dimension in (kg, m, s).
    pub dim: Dimension,
    /// What it counts of an angle.
    pub angle: Angle,
    prefixes: Prefixes,
}

const fn sym(name: &'static str, factor: f64, dim: Dimension, angle: Angle) -> Symbol {
    Symbol {
        name,
        factor,
        decade: None,
        dim,
        angle,
        prefixes: Prefixes::None,
    }
}

/// A decimal SI symbol 10^decade that takes `prefixes`.
const fn decimal(
    name: &'static str,
    decade: i32,
    dim: Dimension,
    angle: Angle,
    prefixes: Prefixes,
) -> Symbol {
    Symbol {
        name,
        factor: POW10[(decade + 12) as usize],
        decade: Some(decade),
        dim,
        angle,
        prefixes,
    }
}

/// 10^e for e in −12..=12, each the correctly rounded literal.
const POW10: [f64; 25] = [
    1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3,
    1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12,
];

/// The prefixes (symbol, decimal exponent); µ and u are both micro.
const PREFIXES: [(&str, i32); 8] = [
    ("n", -9),
    ("µ", -6),
    ("u", -6),
    ("m", -3),
    ("c", -2),
    ("k", 3),
    ("M", 6),
    ("G", 9),
];

const D: fn(i8, i8, i8) -> Dimension = Dimension::new;

/// Every symbol, SI first, then the other metric ones, imperial, angles.
fn symbols() -> &'static [Symbol] {
    use Angle::{None as Plain, Radian, Turn};
    use Prefixes::{Si, SiAndCenti};
    static TABLE: std::sync::OnceLock<Vec<Symbol>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let lbf = POUND * STANDARD_GRAVITY;
        vec![
            sym("kg", 1.0, D(1, 0, 0), Plain),
            decimal("g", -3, D(1, 0, 0), Plain, Si),
            decimal("m", 0, D(0, 1, 0), Plain, SiAndCenti),
            decimal("s", 0, D(0, 0, 1), Plain, Si),
            decimal("N", 0, D(1, 1, -2), Plain, Si),
            decimal("J", 0, D(1, 2, -2), Plain, Si),
            decimal("Pa", 0, D(1, -1, -2), Plain, Si),
            decimal("Hz", 0, D(0, 0, -1), Turn, Si),
            decimal("rad", 0, D(0, 0, 0), Radian, Si),
            sym("t", 1e3, D(1, 0, 0), Plain),
            sym("min", SECONDS_PER_MINUTE, D(0, 0, 1), Plain),
            sym("h", 60.0 * SECONDS_PER_MINUTE, D(0, 0, 1), Plain),
            sym("in", INCH, D(0, 1, 0), Plain),
            sym("ft", FOOT, D(0, 1, 0), Plain),
            sym("yd", 0.9144, D(0, 1, 0), Plain),
            sym("mi", 1609.344, D(0, 1, 0), Plain),
            sym("lb", POUND, D(1, 0, 0), Plain),
            sym("oz", POUND / 16.0, D(1, 0, 0), Plain),
            sym("slug", lbf / FOOT, D(1, 0, 0), Plain),
            sym("lbf", lbf, D(1, 1, -2), Plain),
            sym("kip", 1e3 * lbf, D(1, 1, -2), Plain),
            sym("psi", lbf / (INCH * INCH), D(1, -1, -2), Plain),
            sym("ksi", 1e3 * lbf / (INCH * INCH), D(1, -1, -2), Plain),
            sym("deg", PI / 180.0, D(0, 0, 0), Radian),
            sym("°", PI / 180.0, D(0, 0, 0), Radian),
            sym("rev", 1.0, D(0, 0, 0), Turn),
            sym("cycle", 1.0, D(0, 0, 0), Turn),
            sym("rps", 1.0, D(0, 0, -1), Turn),
            sym("rpm", 1.0 / SECONDS_PER_MINUTE, D(0, 0, -1), Turn),
            sym("cpm", 1.0 / SECONDS_PER_MINUTE, D(0, 0, -1), Turn),
        ]
    })
}

/// The symbol `name` stands for: an exact symbol first, else a prefix on a
/// symbol that takes it (module docs).
pub(super) fn lookup(name: &str) -> Option<Symbol> {
    if let Some(s) = symbols().iter().find(|s| s.name == name) {
        return Some(*s);
    }
    PREFIXES.iter().find_map(|&(p, e)| {
        let rest = name.strip_prefix(p)?;
        let base = symbols().iter().find(|s| s.name == rest)?;
        let allowed = match base.prefixes {
            Prefixes::None => false,
            Prefixes::Si => p != "c",
            Prefixes::SiAndCenti => true,
        };
        let decade = base.decade? + e;
        allowed.then(|| Symbol {
            name: base.name,
            factor: POW10[(decade + 12) as usize],
            decade: Some(decade),
            prefixes: Prefixes::None,
            ..*base
        })
    })
}

/// Symbols to suggest for a misspelt unit: the prefixed forms in common use,
/// then every symbol (a tie goes to the first: `cn` is `cm`, not `in`).
pub(super) fn suggestions() -> impl Iterator<Item = &'static str> {
    const COMMON: [&str; 17] = [
        "mg", "km", "cm", "mm", "um", "µm", "ms", "us", "kN", "MN", "kJ", "kPa", "MPa", "GPa",
        "kHz", "mrad", "mN",
    ];
    COMMON.into_iter().chain(symbols().iter().map(|s| s.name))
}

/// Every known unit symbol, comma separated, and the prefix rule (for messages).
pub fn known_units() -> String {
    let names: Vec<&str> = symbols().iter().map(|s| s.name).collect();
    format!(
        "{} (g, m, s, N, J, Pa, Hz and rad take the prefixes n, µ or u, m, k, M, G; m also c)",
        names.join(", ")
    )
}
