//! The tuned model as a model file (`beatlab tune --write-model`, for every
//! tune mode): the model's own TOML text with the values of the changed
//! parameters replaced in its `[parameters]` table, every other line (the
//! comments, the elements, the order) kept byte for byte.
//!
//! ```text
//! c3 = "30 N/cm"    → c3 = "41.73125069795216 N/cm"   a quantity keeps its unit: x = p / (1 unit)
//! k = 100           → k = 129.0736254212433             a bare number is SI, written as Rust's
//!                                                     shortest round-trip form of the f64
//! ```
//!
//! so the written value reads back as the same f64, or within one rounding
//! of the unit's factor (relative 2.2e-16); [`rewrite_parameters`] parses
//! the text it wrote and checks every value to [`WRITE_TOLERANCE`].
//! A preset's text is its shipped file ([`crate::model::preset_source`]).
//!
//! # Errors
//! [`ModelError::OutOfRange`] (field `write-model`) for a parameter that is
//! not written as `NAME = VALUE` on one line of the `[parameters]` table,
//! or a written value that does not read back; the errors of reading the
//! new text as a model.

use crate::error::{ModelError, Result};
use crate::model::Model;
use crate::units::parse_quantity;

/// The largest relative difference between a value and its written form.
pub const WRITE_TOLERANCE: f64 = 1e-14;

/// `source` (a model's text, its matrix files read from `base`) with the
/// value of every parameter in which `model` differs from it written in:
/// the model file of `model` (`tune --write-model`, the explorer's TOML
/// export), through [`rewrite_parameters`].
///
/// # Errors
/// The errors of reading `source`, and as the module doc.
pub fn model_text(source: &str, base: Option<&std::path::Path>, model: &Model) -> Result<String> {
    let original = Model::from_toml_in(source, model.name(), base)?;
    let values: Vec<(String, f64)> = model
        .parameters()
        .iter()
        .zip(original.parameters())
        .filter(|(p, o)| p.value_si != o.value_si)
        .map(|(p, _)| (p.name.clone(), p.value_si))
        .collect();
    rewrite_parameters(source, &original, &values, base)
}

/// `source` (the text `original` was read from) with each `(name, SI
/// value)` of `values` written into its `[parameters]` table; `base` is the
/// folder its matrix files are read from.
///
/// # Errors
/// As the module doc.
pub fn rewrite_parameters(
    source: &str,
    original: &Model,
    values: &[(String, f64)],
    base: Option<&std::path::Path>,
) -> Result<String> {
    let mut lines: Vec<String> = source.lines().map(str::to_string).collect();
    for (name, value) in values {
        let i = original.parameter_index(name)?;
        let p = &original.parameters()[i];
        let row = find_line(&lines, name).ok_or_else(|| {
            refused(
                name,
                "is not written as NAME = VALUE on one line of the [parameters] table",
            )
        })?;
        let line = &lines[row];
        let eq = line.find('=').expect("a NAME = VALUE line");
        let rest = line[eq + 1..].trim_start();
        let (old, tail) = split_value(rest);
        let new = match old.strip_prefix('"').and_then(|v| v.strip_suffix('"')) {
            Some(quoted) => {
                let unit = quoted
                    .trim()
                    .trim_start_matches(|c: char| c.is_ascii_digit() || ".eE+-".contains(c))
                    .trim();
                if unit.is_empty() {
                    format!("\"{value:?}\"")
                } else {
                    let q = parse_quantity(
                        &format!("parameters.{name}"),
                        &format!("1 {unit}"),
                        p.dimension,
                    )?;
                    let factor = match p.angles {
                        Some(count) => q.counted_in(count),
                        None => q.si,
                    };
                    format!("\"{} {unit}\"", value / factor)
                }
            }
            None => format!("{value:?}"),
        };
        lines[row] = format!("{} {new}{tail}", &line[..=eq]);
    }
    let mut text = lines.join("\n");
    if source.ends_with('\n') {
        text.push('\n');
    }
    let written = Model::from_toml_in(&text, original.name(), base)?;
    for (name, value) in values {
        let back = written.parameter_values()[written.parameter_index(name)?];
        if (back - value).abs() > WRITE_TOLERANCE * value.abs() {
            return Err(refused(name, &format!("reads back as {back}, not {value}")));
        }
    }
    Ok(text)
}

fn refused(name: &str, why: &str) -> crate::Error {
    ModelError::OutOfRange {
        field: "write-model".to_string(),
        value: name.to_string(),
        allowed: format!("parameter {name} {why}"),
    }
    .into()
}

/// The line `NAME = …` inside the `[parameters]` table.
fn find_line(lines: &[String], name: &str) -> Option<usize> {
    let mut inside = false;
    for (i, line) in lines.iter().enumerate() {
        let t = line.trim();
        if t.starts_with('[') {
            inside = t == "[parameters]";
            continue;
        }
        if inside {
            if let Some((key, _)) = t.split_once('=') {
                let key = key.trim().trim_matches('"');
                if key == name {
                    return Some(i);
                }
            }
        }
    }
    None
}

/// The value at the start of `rest` (a quoted string or a bare token) and
/// what follows it (spaces and a comment).
fn split_value(rest: &str) -> (&str, &str) {
    let end = if let Some(body) = rest.strip_prefix('"') {
        body.find('"').map_or(rest.len(), |k| k + 2)
    } else {
        rest.find(|c: char| c.is_whitespace() || c == '#')
            .unwrap_or(rest.len())
    };
    rest.split_at(end)
}
