//! The damping keys of the TOML model format (see [`super::damping`]):
//!
//! ```toml
//! inputs = ["road"]                     # prescribed motions, usable in maps
//! [[damper]]                            # D += ½·value·(rate·q̇)²
//! value = "1.5 kN*s/m"
//! rate = { body = 1, wheel = -1 }
//! damping_matrix = [[…], …]             # adds to C
//! rayleigh = { alpha = 0.1, beta = 1e-4 }          # or
//! rayleigh = { zeta = [0.02, 0.05], at_hz = [2, 10] }
//! modal_damping = 0.02                  # or [ζ1, …, ζn]
//! loss_factor = 0.01                    # K(1 + iη), frequency domain only
//! dissipation = "1/2*c*x1'^2"           # Rayleigh's dissipation function
//! ```

use super::toml_values::{array_of, check_keys, expr_matrix, expr_text, missing, table_of, wrong};
use super::{DampingSpec, ModalDamping, Model, Rayleigh};
use crate::error::Result;
use toml::{Table, Value};

/// Reads `[[damper]]`, `damping_matrix`, `rayleigh`, `modal_damping`,
/// `loss_factor` and `dissipation` into `model`.
pub(super) fn damping(mut model: Model, table: &Table) -> Result<Model> {
    if let Some(list) = table.get("damper") {
        for (i, item) in array_of("damper", list)?.iter().enumerate() {
            let section = format!("[[damper]] #{}", i + 1);
            let t = table_of(&section, item)?;
            check_keys(&section, t, &["name", "value", "rate"])?;
            let label = match t.get("name") {
                Some(Value::String(s)) => format!("\"{s}\""),
                Some(other) => return Err(wrong(&format!("{section}: name"), "a string", other)),
                None => format!("#{}", i + 1),
            };
            let value = t.get("value").ok_or_else(|| missing(&section, "value"))?;
            let value = expr_text(&format!("{section}: value"), value)?;
            let rate = t.get("rate").ok_or_else(|| missing(&section, "rate"))?;
            let mut map = Vec::new();
            for (name, coef) in table_of(&format!("{section}: rate"), rate)? {
                map.push((
                    name.as_str(),
                    expr_text(&format!("{section}: rate.{name}"), coef)?,
                ));
            }
            let map: Vec<(&str, &str)> = map.iter().map(|(a, b)| (*a, b.as_str())).collect();
            model = model.with_damper(&label, &value, &map)?;
        }
    }
    let mut spec = DampingSpec::default();
    if let Some(v) = table.get("damping_matrix").filter(|v| !v.is_table()) {
        model.check_dense("damping_matrix")?;
        spec.matrix = Some(expr_matrix(&model, "damping_matrix", v)?);
    }
    let expr = |model: &Model, field: &str, v: &Value| model.expr(field, &expr_text(field, v)?);
    if let Some(v) = table.get("rayleigh") {
        let t = table_of("rayleigh", v)?;
        check_keys("rayleigh", t, &["alpha", "beta", "zeta", "at_hz"])?;
        let pair = |key: &str| -> Result<[crate::expr::Expr; 2]> {
            let field = format!("rayleigh.{key}");
            let a = array_of(&field, t.get(key).ok_or_else(|| missing("rayleigh", key))?)?;
            if a.len() != 2 {
                return Err(crate::error::ModelError::WrongLength {
                    field,
                    what: "values",
                    found: a.len(),
                    expected: 2,
                }
                .into());
            }
            Ok([
                expr(&model, &format!("{field}[1]"), &a[0])?,
                expr(&model, &format!("{field}[2]"), &a[1])?,
            ])
        };
        spec.rayleigh = Some(if t.contains_key("zeta") || t.contains_key("at_hz") {
            if t.contains_key("alpha") || t.contains_key("beta") {
                return Err(crate::error::ModelError::OutOfRange {
                    field: "rayleigh".into(),
                    value: "alpha/beta and zeta/at_hz".into(),
                    allowed: "either { alpha, beta } or { zeta = [ζa, ζb], at_hz = [fa, fb] }"
                        .into(),
                }
                .into());
            }
            Rayleigh::Targets {
                zeta: pair("zeta")?,
                at_hz: pair("at_hz")?,
            }
        } else {
            let get = |key: &str| -> Result<crate::expr::Expr> {
                let v = t.get(key).ok_or_else(|| missing("rayleigh", key))?;
                expr(&model, &format!("rayleigh.{key}"), v)
            };
            Rayleigh::Coefficients {
                alpha: get("alpha")?,
                beta: get("beta")?,
            }
        });
    }
    if let Some(v) = table.get("modal_damping") {
        spec.modal = Some(match v {
            Value::Array(a) => {
                if a.len() != model.dof() {
                    return Err(crate::error::ModelError::WrongLength {
                        field: "modal_damping".into(),
                        what: "ratios",
                        found: a.len(),
                        expected: model.dof(),
                    }
                    .into());
                }
                let mut zs = Vec::with_capacity(a.len());
                for (i, z) in a.iter().enumerate() {
                    zs.push(expr(&model, &format!("modal_damping[{}]", i + 1), z)?);
                }
                ModalDamping::PerMode(zs)
            }
            other => ModalDamping::Uniform(expr(&model, "modal_damping", other)?),
        });
    }
    if let Some(v) = table.get("loss_factor") {
        spec.loss_factor = Some(expr(&model, "loss_factor", v)?);
    }
    model = model.with_damping_spec(spec);
    if let Some(v) = table.get("dissipation") {
        model = model.with_dissipation(&expr_text("dissipation", v)?)?;
    }
    Ok(model)
}
