//! Quantities with units: `"20 N/cm"`, `"800 g"`, `"5 ms"`, `"25 lbf/in"`, `"600 rpm"`.
//!
//! A quantity is a number followed by an optional unit expression. The unit
//! expression is a product of unit symbols, each with an optional integer
//! power: `N/cm`, `kg*m^2`, `kg·m²`, `N m/rad`, `m/s^2`, `lbf·s/in`. `*`, `·`
//! and a space multiply; `/` divides everything after it (so `N/m/s` is
//! N/(m·s)). The symbols, the SI prefix rule and the exact imperial factors
//! are in [`table`].
//!
//! The value in SI is `number × Π factorᵢ^powᵢ`; its dimension is the sum of
//! the symbols' dimensions (mass kg, length m, time s; angles are
//! dimensionless, so `rad/s` and `Hz` are frequencies and `N·m/rad` a torque
//! stiffness). A bare number is already SI.
//!
//! **Turns and radians.** A quantity also records the powers of the angles
//! it was written with ([`Angles`]): radians (`rad`, `deg`) and turns (`rev`,
//! `cycle`, `Hz` = cycle/s, `rpm` = rev/min, `cpm` = cycle/min), with
//! 1 turn = 2π rad. [`Quantity::si`] counts each angle in its own unit, as
//! written (`"3 Hz"` and `"3 rad/s"` are both 3, `"60 rpm"` is 1): the
//! meaning every field had before angles were tracked. A field that knows
//! how it counts angles asks for its own count ([`Quantity::counted_in`],
//! [`parse_frequency`]): a field in Hz ([`AngleCount::Turns`]) reads
//! `"6.2832 rad/s"` as 1 Hz and `"60 rpm"` as 1 Hz, a field in rad/s
//! ([`AngleCount::Radians`]) reads `"1 Hz"` and `"60 rpm"` as 2π rad/s.
//! A unit without an angle (`1/s`) is taken in the field's own count.

use crate::error::{ModelError, Result, Suggestion};
use std::fmt;

mod output;
pub mod table;

pub use output::FrequencyUnit;
pub use table::{known_units, RADIANS_PER_TURN, SECONDS_PER_MINUTE};
use table::{lookup, Angle};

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
            (Self::new(1, -1, -2), "a pressure or stress (Pa; psi, bar)"),
        ];
        for (d, name) in named {
            if d == self {
                return name.to_string();
            }
        }
        format!("of dimension {self}")
    }

    /// The SI unit symbol: `N/m` for a stiffness, `kg·m²` for an inertia,
    /// `1` for a pure number; `kg^a m^b s^c` (the [`fmt::Display`] form)
    /// for a dimension without a name. The one table of the headers of
    /// ranges, reports and sensitivities.
    pub fn si_unit(self) -> String {
        let named = [
            (Self::NONE, "1"),
            (Self::MASS, "kg"),
            (Self::LENGTH, "m"),
            (Self::TIME, "s"),
            (Self::VELOCITY, "m/s"),
            (Self::FREQUENCY, "1/s"),
            (Self::STIFFNESS, "N/m"),
            (Self::new(1, 2, 0), "kg·m²"),
            (Self::new(1, 1, -2), "N"),
            (Self::new(0, 1, -2), "m/s²"),
            (Self::new(1, 2, -2), "N·m"),
            (Self::new(1, 0, -1), "N·s/m"),
            (Self::new(1, 2, -1), "N·m·s"),
            (Self::new(1, -1, -2), "Pa"),
        ];
        named
            .iter()
            .find(|(n, _)| *n == self)
            .map_or_else(|| self.to_string(), |(_, s)| s.to_string())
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
    /// The powers of the angles it was written with (zero for a bare number).
    pub angles: Angles,
}

/// The powers of radians and of turns in a unit expression: `rad/s` has
/// radians 1, `rpm` turns 1, `rev/rad` turns 1 and radians −1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Angles {
    /// Power of the radian (`rad`, `deg`).
    pub radians: i8,
    /// Power of the turn (`rev`, `cycle`, `Hz`, `rpm`, `cpm`, `rps`).
    pub turns: i8,
}

/// How a field counts angles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleCount {
    /// In radians: angles in rad, angular speeds and frequencies in rad/s.
    Radians,
    /// In turns: frequencies in Hz (cycles per second).
    Turns,
}

impl Quantity {
    /// The SI value with every angle counted in `count`: turns are
    /// converted to radians (× 2π per power) or radians to turns (÷ 2π).
    pub fn counted_in(self, count: AngleCount) -> f64 {
        let power = match count {
            AngleCount::Radians => i32::from(self.angles.turns),
            AngleCount::Turns => -i32::from(self.angles.radians),
        };
        self.si * RADIANS_PER_TURN.powi(power)
    }

    /// How it counts angles: `Some` when written with radians only or
    /// turns only, `None` without an angle or with both.
    pub fn angle_count(self) -> Option<AngleCount> {
        match (self.angles.radians, self.angles.turns) {
            (0, 0) => None,
            (_, 0) => Some(AngleCount::Radians),
            (0, _) => Some(AngleCount::Turns),
            _ => None,
        }
    }
}

/// Parses a frequency for a field that counts angles in `count` (Hz for
/// [`AngleCount::Turns`], rad/s for [`AngleCount::Radians`]): a bare number
/// is already in that count, `1/s` too; Hz, kHz, rpm, cpm, rps, rad/s and
/// deg/s are converted into it.
///
/// # Errors
/// Those of [`parse_quantity`]; [`ModelError::WrongDimension`] for a unit
/// that is not a frequency.
pub fn parse_frequency(field: &str, text: &str, count: AngleCount) -> Result<f64> {
    let q = parse_quantity(field, text, None)?;
    if let Some(d) = q.dimension {
        if d != Dimension::FREQUENCY {
            return Err(ModelError::WrongDimension {
                field: field.to_string(),
                text: text.to_string(),
                expected: format!("a frequency ({})", FrequencyUnit::symbols()),
                found: d.describe(),
            }
            .into());
        }
    }
    Ok(q.counted_in(count))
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
            angles: Angles::default(),
        });
    }
    let (factor, dim, angles) = parse_unit(field, text, unit)?;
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
        angles,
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

/// The largest exponent of kg, m, s or an angle a unit expression may reach.
const MAX_UNIT_POWER: i32 = 24;

/// Parses a unit expression into (SI factor, dimension, angles).
fn parse_unit(field: &str, text: &str, unit: &str) -> Result<(f64, Dimension, Angles)> {
    let normal = unit.replace('²', "^2").replace('³', "^3").replace('·', "*");
    let mut acc = Product {
        factor: 1.0,
        exps: [0; 5],
    };
    let mut sign: i32 = 1;
    let mut token = String::new();
    let mut flush = |token: &mut String, sign: i32| -> Result<()> {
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
        let Some(symbol) = lookup(&sym) else {
            return Err(ModelError::UnknownUnit {
                field: field.to_string(),
                text: text.to_string(),
                unit: sym.clone(),
                suggestion: Suggestion::closest(&sym, table::suggestions()),
                allowed: known_units(),
            }
            .into());
        };
        // In i32, then checked: `^-128` after `/`, or `kg^100 kg^100`,
        // must be an error, not an overflow.
        if !acc.times(&symbol, i32::from(pow) * sign) {
            return Err(ModelError::InvalidNumber {
                field: field.to_string(),
                text: text.to_string(),
                hint: format!(
                    "; unit powers must stay within ±{MAX_UNIT_POWER} (`{token}` goes beyond)"
                ),
            }
            .into());
        }
        token.clear();
        Ok(())
    };
    for ch in normal.chars() {
        match ch {
            '*' | ' ' => flush(&mut token, sign)?,
            '/' => {
                flush(&mut token, sign)?;
                sign = -1;
            }
            _ => token.push(ch),
        }
    }
    flush(&mut token, sign)?;
    let [kg, m, s, radians, turns] = acc.exps.map(|e| e as i8);
    Ok((
        acc.factor,
        Dimension::new(kg, m, s),
        Angles { radians, turns },
    ))
}

/// A running product of symbols: factor and exponents of kg, m, s, rad, turn.
struct Product {
    factor: f64,
    exps: [i32; 5],
}

impl Product {
    /// Multiplies by `symbol^p`; false (and unchanged) if an exponent would
    /// leave ±[`MAX_UNIT_POWER`].
    fn times(&mut self, symbol: &table::Symbol, p: i32) -> bool {
        let d = symbol.dim;
        let (rad, turn) = match symbol.angle {
            Angle::None => (0, 0),
            Angle::Radian => (1, 0),
            Angle::Turn => (0, 1),
        };
        let each = [d.kg.into(), d.m.into(), d.s.into(), rad, turn];
        let mut new = self.exps;
        for (e, x) in new.iter_mut().zip(each) {
            *e += x * p;
        }
        if !new
            .iter()
            .all(|e| (-MAX_UNIT_POWER..=MAX_UNIT_POWER).contains(e))
        {
            return false;
        }
        self.factor *= symbol.factor.powi(p);
        self.exps = new;
        true
    }
}
