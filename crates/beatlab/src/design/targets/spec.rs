//! The target language of `beatlab tune`: what is varied (`--vary
//! NAME=LO:HI`) and what the design must meet (`--target KIND REL VALUE
//! [@w=W]`), parsed into [`Vary`] and [`Target`].
//!
//! ```text
//! vary    NAME=LO:HI            c3=100:20000, "c3=1 N/cm:200 N/cm"   (0 < LO < HI, the parameter's dimension)
//! target  beat-period[JI]=T     T_b = 1/|f_J − f_I| (default J,I = 2,1), a time: 4s, 250 ms
//!         frequencyN=F          f_N (mode N, from 1), a frequency: 3Hz, 18.85 rad/s, 180 rpm
//!         ratioJI=R             f_J/f_I (one digit each, or ratioJ/I for mode numbers above 9)
//!         separation>=D         f_{i+1} − f_i ≥ D for every neighbouring pair, a frequency
//!         avoid=A:B             no f_i in the open band (A, B), a frequency band (repeatable)
//!         frf-peak[IN->OUT]<=P  the largest |H| from IN to OUT over frequency ≤ P, m/N or m/(N·s) (damped models)
//!         transfer[FROM->TO]=τ  the largest share of FROM's energy reaching TO within a beat, 0 < τ ≤ 1
//!                               (responses.rs; transfer alone: the first two coordinates)
//! REL     =  <=  >=             an equality, or a one-sided constraint (beat-period, frequency, ratio, transfer)
//! weight  @w=W                  W > 0 multiplies the target's residual (default 1), e.g. beat-period=4s@w=2
//! ```
//!
//! The weight is written after `@` because no quantity uses that
//! character, so `@w=` cannot be mistaken for a unit; `w=` names it so that
//! a later option (a tolerance) can be added beside it. A weight matters only
//! when the targets cannot all be met: a met target has residual 0 whatever
//! its weight.
//!
//! # Errors
//! [`OptionError::Invalid`] with option `vary` or `targets`, whose cause names
//! the text: [`ModelError::UnknownParameter`] (with the closest name),
//! [`ModelError::UnknownName`] for an unknown target kind (with the closest),
//! [`ModelError::OutOfRange`] for LO ≥ HI, LO ≤ 0, a weight ≤ 0, mode 0 or a
//! relation the kind does not take, and the errors of
//! [`parse_quantity`]/[`parse_frequency`] for a malformed value or a unit of
//! the wrong dimension.

pub use super::kind::{Relation, Target, TargetKind, TARGET_KINDS};
use crate::error::{ModelError, OptionError, Result, Suggestion};
use crate::model::Model;
use crate::units::{parse_frequency, parse_quantity, AngleCount, Dimension};

/// A parameter the design may change, with its bounds in SI units.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Vary {
    /// The parameter's name.
    pub name: String,
    /// Its index in [`Model::parameters`].
    #[serde(skip)]
    pub index: usize,
    /// Lower bound, SI (> 0).
    pub lower_si: f64,
    /// Upper bound, SI (> lower).
    pub upper_si: f64,
}

/// Parses `--vary NAME=LO:HI` against `model`.
///
/// # Errors
/// As the module doc: option `vary`.
pub fn parse_vary(model: &Model, text: &str) -> Result<Vary> {
    parse_vary_inner(model, text).map_err(OptionError::invalid("vary"))
}

fn parse_vary_inner(model: &Model, text: &str) -> Result<Vary> {
    let bad = |reason: &str| -> crate::Error {
        ModelError::BadOverride {
            text: text.to_string(),
            reason: reason.to_string(),
        }
        .into()
    };
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=LO:HI, e.g. c3=100:20000 or \"c3=1 N/cm:200 N/cm\""))?;
    let name = name.trim();
    let index = model.parameter_index(name)?;
    let (lo, hi) = range
        .split_once(':')
        .ok_or_else(|| bad("expected NAME=LO:HI, e.g. c3=100:20000 or \"c3=1 N/cm:200 N/cm\""))?;
    let p = &model.parameters()[index];
    let field = format!("vary {name}");
    let value = |t: &str| -> Result<f64> {
        let q = parse_quantity(&field, t, p.dimension)?;
        Ok(match p.angles {
            Some(count) => q.counted_in(count),
            None => q.si,
        })
    };
    let (lower_si, upper_si) = (value(lo)?, value(hi)?);
    if lower_si <= 0.0 {
        return Err(out_of_range(
            &field,
            lo.trim(),
            "LO > 0: the solver works in log-parameters, so a varied parameter stays positive",
        ));
    }
    if lower_si >= upper_si {
        return Err(out_of_range(&field, range.trim(), "LO < HI"));
    }
    Ok(Vary {
        name: name.to_string(),
        index,
        lower_si,
        upper_si,
    })
}

fn out_of_range(field: &str, value: &str, allowed: &str) -> crate::Error {
    ModelError::OutOfRange {
        field: field.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
    .into()
}

/// Parses one `--target` text.
///
/// # Errors
/// As the module doc: option `targets`.
pub fn parse_target(text: &str) -> Result<Target> {
    parse_target_inner(text).map_err(OptionError::invalid("targets"))
}

fn parse_target_inner(text: &str) -> Result<Target> {
    let field = format!("target {}", text.trim());
    let (body, weight) = match text.split_once('@') {
        Some((body, w)) => {
            let w = w.trim();
            let value = w.strip_prefix("w=").ok_or_else(|| {
                out_of_range(&field, w, "a weight written @w=W, e.g. beat-period=4s@w=2")
            })?;
            let weight = parse_quantity(&field, value, Some(Dimension::NONE))?.si;
            if weight <= 0.0 {
                return Err(out_of_range(&field, value, "a weight W > 0"));
            }
            (body, weight)
        }
        None => (text, 1.0),
    };
    // A relation after the `[IN->OUT]` of a response target (its `->`).
    let from = body.find(']').map_or(0, |i| i + 1);
    let at = body[from..]
        .find(['=', '<', '>'])
        .map(|i| i + from)
        .ok_or_else(|| {
            out_of_range(
                &field,
                body.trim(),
                "KIND=VALUE, KIND<=VALUE or KIND>=VALUE",
            )
        })?;
    let (name, rest) = body.split_at(at);
    let (relation, value_text) = if let Some(v) = rest.strip_prefix("<=") {
        (Relation::AtMost, v)
    } else if let Some(v) = rest.strip_prefix(">=") {
        (Relation::AtLeast, v)
    } else if let Some(v) = rest.strip_prefix('=') {
        (Relation::Equal, v)
    } else {
        return Err(out_of_range(&field, rest, "a relation =, <= or >="));
    };
    let name = name.trim();
    let frequency = |t: &str| parse_frequency(&field, t, AngleCount::Turns);
    let (kind, value) = if let Some(pair) = name.strip_prefix("beat-period") {
        let (upper, lower) = if pair.is_empty() {
            (2, 1)
        } else {
            mode_pair(&field, pair)?
        };
        let t = parse_quantity(&field, value_text, Some(Dimension::TIME))?.si;
        (TargetKind::BeatPeriod { upper, lower }, t)
    } else if let Some(n) = name.strip_prefix("frequency") {
        let mode = mode_number(&field, n)?;
        (TargetKind::Frequency { mode }, frequency(value_text)?)
    } else if let Some(pair) = name.strip_prefix("ratio") {
        let (upper, lower) = mode_pair(&field, pair)?;
        let r = parse_quantity(&field, value_text, Some(Dimension::NONE))?.si;
        (TargetKind::Ratio { upper, lower }, r)
    } else if let Some(rest) = name.strip_prefix("frf-peak") {
        super::responses::parse_frf_peak(&field, rest, relation, value_text)?
    } else if let Some(rest) = name.strip_prefix("transfer") {
        super::responses::parse_transfer(&field, rest, value_text)?
    } else if name == "separation" {
        if relation != Relation::AtLeast {
            return Err(out_of_range(
                &field,
                relation.symbol(),
                "separation is a margin: separation>=D, e.g. separation>=0.5Hz",
            ));
        }
        (TargetKind::Separation, frequency(value_text)?)
    } else if name == "avoid" {
        if relation != Relation::Equal {
            return Err(out_of_range(
                &field,
                relation.symbol(),
                "avoid=A:B, a band, e.g. avoid=5.5:6.0Hz",
            ));
        }
        let (a, b) = value_text
            .split_once(':')
            .ok_or_else(|| out_of_range(&field, value_text, "avoid=A:B, e.g. avoid=5.5:6.0Hz"))?;
        // A unit written once, after B, applies to both (5.5:6.0Hz).
        let unit = b
            .trim()
            .trim_start_matches(|c: char| c.is_ascii_digit() || ".eE+-".contains(c));
        let a_text = if a.trim().chars().any(|c| c.is_alphabetic()) {
            a.to_string()
        } else {
            format!("{a}{unit}")
        };
        let (lower_hz, upper_hz) = (frequency(&a_text)?, frequency(b)?);
        if !(0.0 <= lower_hz && lower_hz < upper_hz) {
            return Err(out_of_range(&field, value_text, "a band 0 ≤ A < B"));
        }
        (
            TargetKind::Avoid { lower_hz, upper_hz },
            upper_hz - lower_hz,
        )
    } else {
        return Err(ModelError::UnknownName {
            name: name.to_string(),
            field: format!("target {}", text.trim()),
            suggestion: Suggestion::closest(
                name.split('[')
                    .next()
                    .unwrap_or(name)
                    .trim_end_matches(|c: char| c.is_ascii_digit() || c == '/'),
                TARGET_KINDS
                    .iter()
                    .map(|k| k.trim_end_matches(['N', 'J', 'I'])),
            ),
            allowed: TARGET_KINDS.join(", "),
        }
        .into());
    };
    if !matches!(kind, TargetKind::Avoid { .. }) && value <= 0.0 {
        return Err(out_of_range(&field, value_text.trim(), "a value > 0"));
    }
    Ok(Target {
        text: text.trim().to_string(),
        kind,
        relation,
        value,
        weight,
    })
}

fn mode_number(field: &str, text: &str) -> Result<usize> {
    match text.parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(out_of_range(
            field,
            text,
            "a mode number N ≥ 1 (frequency1, frequency2, …)",
        )),
    }
}

fn mode_pair(field: &str, text: &str) -> Result<(usize, usize)> {
    let (j, i) = match text.split_once('/') {
        Some(pair) => pair,
        None if text.len() == 2 && text.is_ascii() => text.split_at(1),
        None => ("", ""),
    };
    let allowed = "two mode numbers JI or J/I, J ≠ I, each ≥ 1 (ratio21, beat-period21, ratio12/3)";
    match (j.parse::<usize>(), i.parse::<usize>()) {
        (Ok(j), Ok(i)) if j >= 1 && i >= 1 && j != i => Ok((j, i)),
        _ => Err(out_of_range(field, text, allowed)),
    }
}
