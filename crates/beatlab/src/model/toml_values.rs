//! Typed access to the values of a model's TOML table, each failure an
//! error that names the field, what was expected and what was found.

use super::Model;
use crate::error::{Error, ModelError, Result, Suggestion};
use crate::expr::Expr;
use toml::{Table, Value};

/// An n × n matrix of numbers or expressions over `model`'s parameters
/// (`mass_matrix`, `stiffness_matrix`, `damping_matrix`).
pub(super) fn expr_matrix(model: &Model, key: &str, v: &Value) -> Result<Vec<Vec<Expr>>> {
    let rows = array_of(key, v)?;
    let n = model.dof();
    if rows.len() != n {
        return Err(ModelError::WrongLength {
            field: key.into(),
            what: "rows",
            found: rows.len(),
            expected: n,
        }
        .into());
    }
    let mut out: Vec<Vec<Expr>> = Vec::with_capacity(n);
    for (i, row) in rows.iter().enumerate() {
        let field = format!("{key}[{}]", i + 1);
        let row = array_of(&field, row)?;
        if row.len() != n {
            return Err(ModelError::WrongLength {
                field,
                what: "entries",
                found: row.len(),
                expected: n,
            }
            .into());
        }
        let mut r = Vec::with_capacity(n);
        for (j, e) in row.iter().enumerate() {
            let f = format!("{key}[{}][{}]", i + 1, j + 1);
            r.push(model.expr(&f, &expr_text(&f, e)?)?);
        }
        out.push(r);
    }
    Ok(out)
}

pub(super) fn check_keys(section: &str, t: &Table, allowed: &[&str]) -> Result<()> {
    for key in t.keys() {
        if !allowed.contains(&key.as_str()) {
            return Err(ModelError::UnknownKey {
                section: section.to_string(),
                key: key.clone(),
                suggestion: Suggestion::closest(key, allowed.iter().copied()),
                allowed: allowed.join(", "),
            }
            .into());
        }
    }
    Ok(())
}

pub(super) fn missing(section: &str, key: &str) -> Error {
    ModelError::MissingKey {
        section: section.to_string(),
        key: key.to_string(),
    }
    .into()
}

pub(super) fn wrong(field: &str, expected: &str, found: &Value) -> Error {
    ModelError::WrongType {
        field: field.to_string(),
        expected: expected.to_string(),
        found: format!("{} {}", found.type_str(), found),
    }
    .into()
}

pub(super) fn str_of<'a>(field: &str, v: &'a Value) -> Result<&'a str> {
    v.as_str().ok_or_else(|| wrong(field, "a string", v))
}

pub(super) fn array_of<'a>(field: &str, v: &'a Value) -> Result<&'a Vec<Value>> {
    v.as_array().ok_or_else(|| wrong(field, "an array", v))
}

pub(super) fn table_of<'a>(field: &str, v: &'a Value) -> Result<&'a Table> {
    v.as_table().ok_or_else(|| wrong(field, "a table", v))
}

/// A number or an expression string, as expression text.
pub(super) fn expr_text(field: &str, v: &Value) -> Result<String> {
    match v {
        Value::String(s) => Ok(s.clone()),
        Value::Integer(i) => Ok(i.to_string()),
        Value::Float(f) if f.is_finite() => Ok(format!("{f:e}")),
        Value::Float(f) => Err(ModelError::NonFinite {
            field: field.to_string(),
            value: *f,
        }
        .into()),
        other => Err(wrong(field, "a number or an expression string", other)),
    }
}
