//! The two targets read from the model's responses rather than from its
//! natural frequencies alone: the largest FRF peak and the energy
//! transfer, parsed here ([`super::parse_target`] hands them over), with
//! the [`Response`] a problem computes for them at a point.
//!
//! ```text
//! frf-peak[IN->OUT]<=P     max over f ≥ 0 of |H_OUT,IN(f)| ≤ P; frf-peak[OUT] is IN = OUT (the driving point)
//!                          P's unit chooses the FRF: a receptance m/N (kg⁻¹·s²), a mobility m/(N·s)
//!                          (kg⁻¹·s), also written m/N/s; rad and N·m for angles (any power of m); a bare
//!                          number is m/N
//! transfer[FROM->TO]=τ     the largest share of the energy given to FROM that reaches TO within a
//!                          beat, 0 < τ ≤ 1 (=, <= or >=); transfer alone is FROM, TO = the first
//!                          two coordinates
//! ```
//!
//! Both are the maximum of a smooth function over a variable that moves with
//! the parameters (the frequency of the peak, the time of the transfer), so
//! their derivative is the partial derivative at the maximiser (the envelope
//! theorem; `facade/tune/responses.rs` and `transfer.rs`).
//!
//! frf-peak is one-sided (`<=` only), like `separation`: a peak is bounded,
//! not set. Its rows are one per candidate maximum (0 Hz for a receptance,
//! then each resonance peak in ascending frequency), padded with met rows to
//! a fixed count, so that equal peaks (an H∞ design) are each held at the
//! bound rather than alternating as "the" maximum.
//!
//! # Errors
//! [`ModelError::OutOfRange`] (option `targets`, via `parse_target`) for
//! a malformed `[IN->OUT]`, a relation the kind does not take, a transfer
//! outside (0, 1], an accelerance; [`ModelError::WrongDimension`] for a
//! unit that is not an FRF's. [`resolve`]: [`ModelError::UnknownName`] for
//! a coordinate the model does not have (with the closest), OutOfRange for
//! FROM = TO or a model with fewer than two coordinates.

use super::kind::{Relation, Target, TargetKind};
use crate::error::{ModelError, OptionError, Result, Suggestion};
use crate::frf::FrfKind;
use crate::model::Model;
use crate::units::{parse_quantity, Dimension};

/// A response target's quantity at a point: one part per row, each its
/// value q (SI: m/N, m/(N·s), or a fraction) and ∂q/∂u_j; the target's
/// quantity is the largest q. frf-peak: the candidate maxima, padded with
/// `(0, 0…)`; transfer: one part.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Response {
    /// (q, ∂q/∂u) per row.
    pub parts: Vec<(f64, Vec<f64>)>,
}

impl Response {
    /// The target's quantity: the largest part (0 for none).
    pub fn value(&self) -> f64 {
        self.parts.iter().fold(0.0, |m, (q, _)| m.max(*q))
    }
}

/// Whether `kind` is read from a [`Response`] (frf-peak, transfer).
pub fn is_response(kind: &TargetKind) -> bool {
    matches!(
        kind,
        TargetKind::FrfPeak { .. } | TargetKind::Transfer { .. }
    )
}

fn out_of_range(field: &str, value: &str, allowed: &str) -> crate::Error {
    ModelError::OutOfRange {
        field: field.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
    .into()
}

/// `[A->B]` or `[A]` (→ (A, A)); `None` for no brackets.
fn path(field: &str, text: &str, example: &str) -> Result<Option<(String, String)>> {
    if text.is_empty() {
        return Ok(None);
    }
    let inner = text
        .strip_prefix('[')
        .and_then(|t| t.strip_suffix(']'))
        .ok_or_else(|| out_of_range(field, text, &format!("[IN->OUT], e.g. {example}")))?;
    let (a, b) = match inner.split_once("->") {
        Some((a, b)) => (a.trim(), b.trim()),
        None => (inner.trim(), inner.trim()),
    };
    if a.is_empty() || b.is_empty() {
        return Err(out_of_range(
            field,
            text,
            &format!("two coordinate names [IN->OUT], e.g. {example}"),
        ));
    }
    Ok(Some((a.to_string(), b.to_string())))
}

/// `frf-peak[IN->OUT]` `<=` `VALUE`: `name` is what follows `frf-peak`.
pub(super) fn parse_frf_peak(
    field: &str,
    name: &str,
    relation: Relation,
    value_text: &str,
) -> Result<(TargetKind, f64)> {
    let example = "frf-peak[x1->x2]<=2e-4 m/N";
    let (input, output) = path(field, name, example)?.ok_or_else(|| {
        out_of_range(
            field,
            "frf-peak",
            &format!("frf-peak[IN->OUT] or frf-peak[OUT] (the driving point), e.g. {example}"),
        )
    })?;
    if relation != Relation::AtMost {
        return Err(out_of_range(
            field,
            relation.symbol(),
            &format!("frf-peak is a bound: frf-peak[IN->OUT]<=P, e.g. {example}"),
        ));
    }
    // The FRF's own unit text, m/(N·s), reads as m/N·s: `/` divides
    // everything after it (crate::units), so the parentheses only group.
    let q = parse_quantity(field, &value_text.replace(['(', ')'], ""), None)?;
    let frf = match q.dimension {
        None => FrfKind::Receptance,
        Some(d) if d.kg == -1 && d.s == 2 => FrfKind::Receptance,
        Some(d) if d.kg == -1 && d.s == 1 => FrfKind::Mobility,
        Some(d) if d.kg == -1 && d.s == 0 => {
            return Err(out_of_range(
                field,
                value_text.trim(),
                "a receptance (m/N) or a mobility (m/(N·s)): an accelerance's largest value can be its high-frequency limit M⁻¹, which is no peak",
            ))
        }
        Some(d) => {
            return Err(ModelError::WrongDimension {
                field: field.to_string(),
                text: value_text.to_string(),
                expected: "an FRF: a receptance m/N or a mobility m/(N·s) (rad and N·m for angles)"
                    .into(),
                found: d.describe(),
            }
            .into())
        }
    };
    Ok((TargetKind::FrfPeak { input, output, frf }, q.si))
}

/// `transfer[FROM->TO]` REL `τ`: `name` is what follows `transfer`.
pub(super) fn parse_transfer(
    field: &str,
    name: &str,
    value_text: &str,
) -> Result<(TargetKind, f64)> {
    let coordinates = path(field, name, "transfer[x1->x2]=0.95")?;
    let tau = parse_quantity(field, value_text, Some(Dimension::NONE))?.si;
    if !(tau > 0.0 && tau <= 1.0) {
        return Err(out_of_range(
            field,
            value_text.trim(),
            "a fraction 0 < τ ≤ 1 of the energy given (e.g. transfer=0.95)",
        ));
    }
    let (from, to) = coordinates.unzip();
    Ok((TargetKind::Transfer { from, to }, tau))
}

fn resolve_inner(targets: &mut [Target], model: &Model) -> Result<()> {
    let coordinates = model.coordinates();
    for t in targets.iter_mut() {
        let field = format!("target {}", t.text);
        let check = |name: &str| -> Result<()> {
            if coordinates.iter().any(|c| c == name) {
                return Ok(());
            }
            Err(ModelError::UnknownName {
                name: name.to_string(),
                field: field.clone(),
                suggestion: Suggestion::closest(name, coordinates.iter().map(String::as_str)),
                allowed: format!("the model's coordinates: {}", coordinates.join(", ")),
            }
            .into())
        };
        match &mut t.kind {
            TargetKind::FrfPeak { input, output, .. } => {
                check(input)?;
                check(output)?;
            }
            TargetKind::Transfer { from, to } => {
                if coordinates.len() < 2 {
                    return Err(out_of_range(
                        &field,
                        &format!("{} coordinate", coordinates.len()),
                        "a model with at least two coordinates (energy goes from one to another)",
                    ));
                }
                let a = from.get_or_insert_with(|| coordinates[0].clone()).clone();
                let b = to.get_or_insert_with(|| coordinates[1].clone()).clone();
                check(&a)?;
                check(&b)?;
                if a == b {
                    return Err(out_of_range(
                        &field,
                        &format!("[{a}->{b}]"),
                        "two different coordinates [FROM->TO]",
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Fills the default coordinates of `transfer` (the first two) and checks
/// every coordinate a response target names against `model`.
///
/// # Errors
/// As the module doc, under option `targets`.
pub fn resolve(targets: &mut [Target], model: &Model) -> Result<()> {
    resolve_inner(targets, model).map_err(OptionError::invalid("targets"))
}
