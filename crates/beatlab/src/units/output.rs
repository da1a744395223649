//! Output units of frequencies: `--units hz|rad/s|rpm|cpm`.
//!
//! Every frequency beatlab computes is either an angular frequency ω in
//! rad/s or a frequency f = ω/2π in Hz. [`FrequencyUnit::convert`] is the
//! one place that turns either into the unit a user asked for:
//!
//! ```text
//! Hz     f            = ω/2π
//! rad/s  ω            = 2π·f
//! rpm    60·f  rev/min  (shaft speeds)
//! cpm    60·f  cycle/min (vibration frequencies; the same number as rpm)
//! ```
//!
//! and [`FrequencyUnit::suffix`] the unit in a column or field name
//! (`frequency1_hz`, `omega1_rad_s`, `frequency1_rpm`).

use super::{AngleCount, RADIANS_PER_TURN, SECONDS_PER_MINUTE};
use serde::Serialize;

/// A unit for printed frequencies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum FrequencyUnit {
    /// Hertz, cycles per second.
    #[serde(rename = "Hz")]
    Hz,
    /// Radians per second.
    #[serde(rename = "rad/s")]
    RadPerS,
    /// Revolutions per minute.
    #[serde(rename = "rpm")]
    Rpm,
    /// Cycles per minute.
    #[serde(rename = "cpm")]
    Cpm,
}

impl FrequencyUnit {
    /// Every unit, in the order `--help` lists them.
    pub const ALL: [Self; 4] = [Self::Hz, Self::RadPerS, Self::Rpm, Self::Cpm];

    /// Its symbol, as printed after a number and parsed by
    /// [`super::parse_quantity`] (`Hz`, `rad/s`, `rpm`, `cpm`).
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Hz => "Hz",
            Self::RadPerS => "rad/s",
            Self::Rpm => "rpm",
            Self::Cpm => "cpm",
        }
    }

    /// Its name on the command line (`hz`, `rad/s`, `rpm`, `cpm`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Hz => "hz",
            Self::RadPerS => "rad/s",
            Self::Rpm => "rpm",
            Self::Cpm => "cpm",
        }
    }

    /// The unit in a column or field name: `hz`, `rad_s`, `rpm`, `cpm`.
    pub fn suffix(self) -> &'static str {
        match self {
            Self::Hz => "hz",
            Self::RadPerS => "rad_s",
            Self::Rpm => "rpm",
            Self::Cpm => "cpm",
        }
    }

    /// How a value in this unit counts angles.
    pub fn count(self) -> AngleCount {
        match self {
            Self::RadPerS => AngleCount::Radians,
            Self::Hz | Self::Rpm | Self::Cpm => AngleCount::Turns,
        }
    }

    /// `value`, a frequency counted in `from` (rad/s for
    /// [`AngleCount::Radians`], Hz for [`AngleCount::Turns`]), in this unit.
    /// Exact (returns `value` itself) when no conversion is needed.
    pub fn convert(self, value: f64, from: AngleCount) -> f64 {
        let per_second = match (from, self.count()) {
            (AngleCount::Radians, AngleCount::Turns) => value / RADIANS_PER_TURN,
            (AngleCount::Turns, AngleCount::Radians) => value * RADIANS_PER_TURN,
            _ => value,
        };
        match self {
            Self::Rpm | Self::Cpm => per_second * SECONDS_PER_MINUTE,
            Self::Hz | Self::RadPerS => per_second,
        }
    }

    /// The unit of the frequency that an output which always gives f in Hz
    /// and ω in rad/s shows for `--units` `chosen`: rpm or cpm when chosen
    /// (a column or field added, or its Hz column replaced), else Hz (Hz and
    /// rad/s are there already).
    pub fn beside_hz_and_rad_s(chosen: Option<Self>) -> Self {
        match chosen {
            Some(u @ (Self::Rpm | Self::Cpm)) => u,
            Some(Self::Hz | Self::RadPerS) | None => Self::Hz,
        }
    }

    /// The symbols, comma separated (for messages).
    pub fn symbols() -> String {
        let all: Vec<&str> = Self::ALL.iter().map(|u| u.symbol()).collect();
        all.join(", ")
    }
}

impl crate::choice::Choice for FrequencyUnit {
    const ALL: &'static [Self] = &FrequencyUnit::ALL;

    fn name(self) -> &'static str {
        FrequencyUnit::name(self)
    }

    fn describe(self) -> &'static str {
        match self {
            Self::Hz => "hertz, cycles per second (f)",
            Self::RadPerS => "radians per second (ω = 2πf)",
            Self::Rpm => "revolutions per minute (60·f)",
            Self::Cpm => "cycles per minute (60·f)",
        }
    }
}

impl std::fmt::Display for FrequencyUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.symbol())
    }
}
