//! Quantities with units: `"20 N/cm"`, `"800 g"`, `"5 ms"`, `"3 kN/m"`.
//!
//! A quantity is a number followed by an optional unit expression. The unit
//! expression is a product of unit symbols, each with an optional integer
//! power: `N/cm`, `kg*m^2`, `kg·m²`, `N m/rad`, `m/s^2`. `*`, `·` and a space
//! multiply; `/` divides everything after it (so `N/m/s` is N/(m·s)).
//!
//! The value in SI is `number × Π factorᵢ^powᵢ`; its dimension is the sum of
//! the symbols' dimensions (mass kg, length m, time s; radians are
//! dimensionless, so `rad/s` is a frequency and `N·m/rad` a torque stiffness).
//! A bare number is already SI.

use crate::error::{ModelError, Result, Suggestion};
use std::fmt;

/// Physical dimension as exponents of (kg, m, s).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Dimension {
    /// Exponent of mass.
    pub kg: i8,
    /// Exponent of length.
    pub m: i8,
    /// Exponent of time.
    pub s: i8,
}

impl Dimension {
    /// Dimensionless.
    pub const NONE: Self = Self::new(0, 0, 0);
    /// Mass, kg.
    pub const MASS: Self = Self::new(1, 0, 0);
    /// Length, m.
    pub const LENGTH: Self = Self::new(0, 1, 0);
    /// Time, s.
    pub const TIME: Self = Self::new(0, 0, 1);
    /// Velocity, m/s.
    pub const VELOCITY: Self = Self::new(0, 1, -1);
    /// Frequency, 1/s (Hz, rad/s).
    pub const FREQUENCY: Self = Self::new(0, 0, -1);
    /// Translational stiffness, N/m = kg/s².
    pub const STIFFNESS: Self = Self::new(1, 0, -2);

    /// A dimension from exponents of (kg, m, s).
    pub const fn new(kg: i8, m: i8, s: i8) -> Self {
        Self { kg, m, s }
    }

    /// A human name, e.g. `a length (m)`.
    pub fn describe(self) -> String {
        let named = [
            (Self::NONE, "dimensionless"),
            (Self::MASS, "a mass (kg)"),
            (Self::LENGTH, "a length (m)"),
            (Self::TIME, "a time (s)"),
            (Self::VELOCITY, "a velocity (m/s)"),
            (Self::FREQUENCY, "a frequency (1/s)"),
            (Self::STIFFNESS, "a stiffness (N/m)"),
            (Self::new(1, 2, 0), "an inertia (kg·m²)"),
            (Self::new(1, 1, -2), "a force (N)"),
            (Self::new(0, 1, -2), "an acceleration (m/s²)"),
            (Self::new(1, 2, -2), "an energy or torque (J, N·m)"),
            (Self::new(1, 0, -1), "a damping coefficient (N·s/m)"),
        ];
        for (d, name) in named {
            if d == self {
                return name.to_string();
            }
        }
        format!("of dimension {self}")
    }
}

impl fmt::Display for Dimension {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "kg^{} m^{} s^{}", self.kg, self.m, self.s)
    }
}

/// A value in SI units with its dimension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    /// The value in SI units.
    pub si: f64,
    /// Its dimension; `None` for a bare number (taken as SI, dimension unknown).
    pub dimension: Option<Dimension>,
}

const D: fn(i8, i8, i8) -> Dimension = Dimension::new;

/// The unit symbols beatlab knows: (symbol, SI factor, dimension).
fn units() -> &'static [(&'static str, f64, Dimension)] {
    use std::f64::consts::PI;
    static TABLE: std::sync::OnceLock<Vec<(&'static str, f64, Dimension)>> =
        std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        vec![
            ("kg", 1.0, D(1, 0, 0)),
            ("g", 1e-3, D(1, 0, 0)),
            ("mg", 1e-6, D(1, 0, 0)),
            ("t", 1e3, D(1, 0, 0)),
            ("m", 1.0, D(0, 1, 0)),
            ("km", 1e3, D(0, 1, 0)),
            ("cm", 1e-2, D(0, 1, 0)),
            ("mm", 1e-3, D(0, 1, 0)),
            ("um", 1e-6, D(0, 1, 0)),
            ("µm", 1e-6, D(0, 1, 0)),
            ("s", 1.0, D(0, 0, 1)),
            ("ms", 1e-3, D(0, 0, 1)),
            ("us", 1e-6, D(0, 0, 1)),
            ("µs", 1e-6, D(0, 0, 1)),
            ("min", 60.0, D(0, 0, 1)),
            ("h", 3600.0, D(0, 0, 1)),
            ("Hz", 1.0, D(0, 0, -1)),
            ("kHz", 1e3, D(0, 0, -1)),
            ("rpm", 1.0 / 60.0, D(0, 0, -1)),
            ("N", 1.0, D(1, 1, -2)),
            ("mN", 1e-3, D(1, 1, -2)),
            ("kN", 1e3, D(1, 1, -2)),
            ("MN", 1e6, D(1, 1, -2)),
            ("J", 1.0, D(1, 2, -2)),
            ("kJ", 1e3, D(1, 2, -2)),
            ("mJ", 1e-3, D(1, 2, -2)),
            ("Pa", 1.0, D(1, -1, -2)),
            ("kPa", 1e3, D(1, -1, -2)),
            ("MPa", 1e6, D(1, -1, -2)),
            ("GPa", 1e9, D(1, -1, -2)),
            ("rad", 1.0, D(0, 0, 0)),
            ("deg", PI / 180.0, D(0, 0, 0)),
            ("°", PI / 180.0, D(0, 0, 0)),
        ]
    })
}

/// Every known unit symbol, comma separated (for messages).
pub fn known_units() -> String {
    units().iter().map(|u| u.0).collect::<Vec<_>>().join(", ")
}

/// Parses `text` (a number with an optional unit) into SI.
///
/// `field` names the input in error messages. When `expected` is given, the
/// unit's dimension must match it; a bare number is accepted as SI.
///
/// # Errors
/// [`ModelError::InvalidNumber`] if the number is missing or malformed,
/// [`ModelError::UnknownUnit`] for an unknown symbol, [`ModelError::WrongDimension`] if
/// the dimension differs from `expected`, [`ModelError::NonFinite`] for inf/NaN.
pub fn parse_quantity(field: &str, text: &str, expected: Option<Dimension>) -> Result<Quantity> {
    let t = text.trim();
    let split = number_prefix_len(t);
    let (num, unit) = t.split_at(split);
    let value: f64 = num.parse().map_err(|_| ModelError::InvalidNumber {
        field: field.to_string(),
        text: text.to_string(),
        hint: "; write a number with an optional unit, e.g. \"20 N/cm\", \"0.4 m\", \"5 ms\""
            .to_string(),
    })?;
    if !value.is_finite() {
        return Err(ModelError::NonFinite {
            field: field.to_string(),
            value,
        }
        .into());
    }
    let unit = unit.trim();
    if unit.is_empty() {
        return Ok(Quantity {
            si: value,
            dimension: None,
        });
    }
    let (factor, dim) = parse_unit(field, text, unit)?;
    if let Some(exp) = expected {
        if exp != dim {
            return Err(ModelError::WrongDimension {
                field: field.to_string(),
                text: text.to_string(),
                expected: exp.describe(),
                found: dim.describe(),
            }
            .into());
        }
    }
    let si = value * factor;
    if !si.is_finite() {
        // e.g. "1e308 km": finite as written, beyond f64 in SI.
        return Err(ModelError::NonFinite {
            field: field.to_string(),
            value: si,
        }
        .into());
    }
    Ok(Quantity {
        si,
        dimension: Some(dim),
    })
}

/// Length of the leading decimal number (sign, digits, point, exponent).
fn number_prefix_len(t: &str) -> usize {
    let b = t.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if j < b.len() && b[j].is_ascii_digit() {
            while j < b.len() && b[j].is_ascii_digit() {
                j += 1;
            }
            i = j;
        }
    }
    // "inf"/"nan" are caught as non-finite by the parser below if spelled out.
    if i == 0 || (i == 1 && (b[0] == b'+' || b[0] == b'-')) {
        let rest = &t[i..];
        for word in ["inf", "infinity", "nan", "NaN", "Inf"] {
            if rest.starts_with(word) {
                return i + word.len();
            }
        }
    }
    i
}

/// The largest exponent of kg, m or s a unit expression may reach.
const MAX_UNIT_POWER: i32 = 24;

/// Parses a unit expression into (SI factor, dimension).
fn parse_unit(field: &str, text: &str, unit: &str) -> Result<(f64, Dimension)> {
    let normal = unit.replace('²', "^2").replace('³', "^3").replace('·', "*");
    let mut factor = 1.0;
    let mut dim = Dimension::NONE;
    let mut sign: i8 = 1;
    let mut token = String::new();
    let flush =
        |token: &mut String, sign: i8, factor: &mut f64, dim: &mut Dimension| -> Result<()> {
            if token.is_empty() {
                return Ok(());
            }
            let (sym, pow) = match token.split_once('^') {
                Some((s, p)) => {
                    let p: i8 = p.parse().map_err(|_| ModelError::InvalidNumber {
                        field: field.to_string(),
                        text: text.to_string(),
                        hint: format!("; unit power `{p}` must be an integer"),
                    })?;
                    (s.to_string(), p)
                }
                None => (token.clone(), 1),
            };
            let Some(&(_, f, d)) = units().iter().find(|u| u.0 == sym) else {
                return Err(ModelError::UnknownUnit {
                    field: field.to_string(),
                    text: text.to_string(),
                    unit: sym.clone(),
                    suggestion: Suggestion::closest(&sym, units().iter().map(|u| u.0)),
                    allowed: known_units(),
                }
                .into());
            };
            // In i32, then checked: `^-128` after `/`, or `kg^100 kg^100`,
            // must be an error, not an overflow.
            let p = i32::from(pow) * i32::from(sign);
            let fits = |e: i32| (-MAX_UNIT_POWER..=MAX_UNIT_POWER).contains(&e);
            let new = [
                i32::from(dim.kg) + i32::from(d.kg) * p,
                i32::from(dim.m) + i32::from(d.m) * p,
                i32::from(dim.s) + i32::from(d.s) * p,
            ];
            if !new.iter().all(|&e| fits(e)) {
                return Err(ModelError::InvalidNumber {
                    field: field.to_string(),
                    text: text.to_string(),
                    hint: format!(
                        "; unit powers must stay within ±{MAX_UNIT_POWER} (`{token}` goes beyond)"
                    ),
                }
                .into());
            }
            *factor *= f.powi(p);
            *dim = Dimension::new(new[0] as i8, new[1] as i8, new[2] as i8);
            token.clear();
            Ok(())
        };
    for ch in normal.chars() {
        match ch {
            '*' | ' ' => flush(&mut token, sign, &mut factor, &mut dim)?,
            '/' => {
                flush(&mut token, sign, &mut factor, &mut dim)?;
                sign = -1;
            }
            _ => token.push(ch),
        }
    }
    flush(&mut token, sign, &mut factor, &mut dim)?;
    Ok((factor, dim))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn si(t: &str) -> f64 {
        parse_quantity("x", t, None).unwrap().si
    }

    #[test]
    fn paper_units() {
        assert_eq!(si("20 N/cm"), 2000.0);
        assert_eq!(si("40 cm"), 0.4);
        assert_eq!(si("8 kg"), 8.0);
        assert_eq!(si("800 g"), 0.8);
        assert_eq!(si("3 kN/m"), 3000.0);
        assert_eq!(si("5 ms"), 0.005);
        assert_eq!(si("2.5e3"), 2500.0);
        assert_eq!(si("1 kg*m^2"), 1.0);
        assert_eq!(si("1 kg·m²"), 1.0);
        assert!((si("180 deg") - std::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn dimensions_are_checked() {
        let q = parse_quantity("c1", "20 N/cm", Some(Dimension::STIFFNESS)).unwrap();
        assert_eq!(q.dimension, Some(Dimension::STIFFNESS));
        let e = parse_quantity("duration", "20 N/cm", Some(Dimension::TIME)).unwrap_err();
        assert!(e.to_string().contains("a time (s)"), "{e}");
        assert!(e.to_string().contains("a stiffness (N/m)"), "{e}");
        // rad is dimensionless: rad/s is a frequency.
        let q = parse_quantity("w", "3 rad/s", Some(Dimension::FREQUENCY)).unwrap();
        assert_eq!(q.si, 3.0);
    }

    #[test]
    fn bad_quantities() {
        let e = parse_quantity("c1", "20 N/cn", None).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("`cn`") && msg.contains("did you mean `cm`"),
            "{msg}"
        );
        assert!(parse_quantity("c1", "abc", None).is_err());
        assert!(matches!(
            parse_quantity("c1", "inf", None),
            Err(crate::Error::Model(
                crate::error::ModelError::NonFinite { .. }
            ))
        ));
        assert!(parse_quantity("c1", "1 m^x", None).is_err());
    }
}
