//! The TOML model format.
//!
//! ```toml
//! name = "paper"                       # optional: the file stem, else "model"
//! description = "..."                  # optional
//! coordinates = ["x1", "x2"]           # required, generalised coordinates
//! # angles = ["th1"]                   # optional: the coordinates in rad (others m)
//! [parameters]                         # numbers are SI; strings may carry units
//! m3 = "8 kg"
//! R = 0.4
//! [[inertia]]                          # T += ½·value·(velocity·q̇)²
//! name = "m3 rolling"                  # optional label
//! value = "m3*R^2/2"                   # expression over parameters
//! velocity = { x1 = "1/R", x2 = "1/(2*R)" }
//! [[spring]]                           # U += ½·value·(stretch·q)²
//! value = "c3"
//! stretch = { x1 = 1, x2 = 0.5 }
//! # mass_matrix = [[...], ...] and stiffness_matrix = [[...], ...] may be
//! # given directly (numbers or expressions); they add to the element sums.
//! # Or read from files (Matrix Market, .npy), with generated names:
//! # coordinates = { count = 1000, prefix = "q" }
//! # stiffness_matrix = { file = "K.mtx" }
//! # Energies, as the paper writes them (x1' is the velocity of x1); they add too:
//! kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2"
//! potential = "1/2*c1*x1^2 + 1/2*c2*(x2 - x1)^2"
//! equilibrium = { x1 = 0 }             # default q = 0; or "solve" (Newton on ∇U = 0)
//! # equilibrium_guess = { x1 = 0.1 }   # the start of "solve"
//! ```
//!
//! Every key is checked: an unknown one is an error that names it, lists the
//! allowed keys and suggests the closest. A syntax error says the line and
//! column once. Text nested deeper than [`MAX_TOML_DEPTH`] brackets is refused
//! before the TOML parser sees it, so no input can overflow its stack.

use super::toml_values::{
    array_of, check_keys, expr_matrix, expr_text, missing, str_of, table_of, wrong,
};
use super::{kind_section, map_key, matrix_key, ElementKind, EquilibriumText, MatrixRole, Model};
use crate::error::{Error, ModelError, Result};
use toml::{Table, Value};

const TOP_KEYS: &[&str] = &[
    "name",
    "description",
    "coordinates",
    "angles",
    "parameters",
    "inertia",
    "spring",
    "mass_matrix",
    "stiffness_matrix",
    "kinetic",
    "potential",
    "equilibrium",
    "equilibrium_guess",
    "inputs",
    "damper",
    "damping_matrix",
    "rayleigh",
    "modal_damping",
    "loss_factor",
    "dissipation",
];

/// The deepest nesting of `[` and `{` a model text may have (a model needs
/// three: a matrix row inside the matrix, or an inline table in an element).
pub const MAX_TOML_DEPTH: usize = 64;

/// Parses a model from TOML text; `default_name` is its name when the text
/// has no `name` key.
pub(super) fn parse(
    text: &str,
    default_name: &str,
    base: Option<&std::path::Path>,
) -> Result<Model> {
    check_nesting(text)?;
    let table: Table = text
        .parse()
        .map_err(|e: toml::de::Error| syntax_error(text, &e))?;
    check_keys("the model", &table, TOP_KEYS)?;
    let name = match table.get("name") {
        Some(v) => str_of("name", v)?.to_string(),
        None => default_name.to_string(),
    };
    let coords_v = table
        .get("coordinates")
        .ok_or_else(|| missing("the model", "coordinates"))?;
    let mut model = match generated_coordinates(coords_v)? {
        Some((prefix, count)) => Model::with_generated_coordinates(&name, prefix, count)?,
        None => {
            let coords: Vec<&str> = array_of("coordinates", coords_v)?
                .iter()
                .enumerate()
                .map(|(i, v)| str_of(&format!("coordinates[{}]", i + 1), v))
                .collect::<Result<_>>()?;
            Model::new(&name, &coords)?
        }
    };
    if let Some(v) = table.get("angles") {
        let names: Vec<&str> = array_of("angles", v)?
            .iter()
            .enumerate()
            .map(|(i, v)| str_of(&format!("angles[{}]", i + 1), v))
            .collect::<Result<_>>()?;
        model = model.with_angles(&names)?;
    }
    if let Some(d) = table.get("description") {
        model = model.with_description(str_of("description", d)?);
    }
    if let Some(v) = table.get("inputs") {
        let names: Vec<&str> = array_of("inputs", v)?
            .iter()
            .enumerate()
            .map(|(i, v)| str_of(&format!("inputs[{}]", i + 1), v))
            .collect::<Result<_>>()?;
        model = model.with_inputs(&names)?;
    }

    if let Some(p) = table.get("parameters") {
        let p = table_of("parameters", p)?;
        for (key, v) in p {
            let field = format!("parameters.{key}");
            let text = match v {
                Value::String(s) => s.clone(),
                Value::Integer(i) => i.to_string(),
                Value::Float(f) => f.to_string(),
                other => return Err(wrong(&field, "a number or a string with a unit", other)),
            };
            model = model.with_parameter(key, &text)?;
        }
    }

    for kind in [ElementKind::Inertia, ElementKind::Spring] {
        let key = if kind == ElementKind::Inertia {
            "inertia"
        } else {
            "spring"
        };
        let Some(list) = table.get(key) else { continue };
        let list = array_of(key, list)?;
        for (i, item) in list.iter().enumerate() {
            let section = format!("{} #{}", kind_section(kind), i + 1);
            let t = table_of(&section, item)?;
            check_keys(&section, t, &["name", "value", map_key(kind)])?;
            let label = match t.get("name") {
                Some(v) => format!("\"{}\"", str_of(&format!("{section}: name"), v)?),
                None => format!("#{}", i + 1),
            };
            let value = t.get("value").ok_or_else(|| missing(&section, "value"))?;
            let value = expr_text(&format!("{section}: value"), value)?;
            let map_v = t
                .get(map_key(kind))
                .ok_or_else(|| missing(&section, map_key(kind)))?;
            let map_t = table_of(&format!("{section}: {}", map_key(kind)), map_v)?;
            let mut map = Vec::new();
            for (coord, coef) in map_t {
                map.push((
                    coord.as_str(),
                    expr_text(&format!("{section}: {}.{coord}", map_key(kind)), coef)?,
                ));
            }
            let map_ref: Vec<(&str, &str)> = map.iter().map(|(c, e)| (*c, e.as_str())).collect();
            model = model.with_element(kind, &label, &value, &map_ref)?;
        }
    }

    for kind in [ElementKind::Inertia, ElementKind::Spring] {
        let key = matrix_key(kind);
        let Some(v) = table.get(key) else { continue };
        if let Some(path) = matrix_file(key, v)? {
            let role = match kind {
                ElementKind::Inertia => MatrixRole::Mass,
                ElementKind::Spring => MatrixRole::Stiffness,
            };
            model = model.with_matrix_file(role, path, base)?;
            continue;
        }
        model.check_dense(key)?;
        let out = expr_matrix(&model, key, v)?;
        model.set_matrix(kind, out);
    }
    if let Some(path) = table
        .get("damping_matrix")
        .map(|v| matrix_file("damping_matrix", v))
    {
        if let Some(path) = path? {
            model = model.with_matrix_file(MatrixRole::Damping, path, base)?;
        }
    }

    model = super::damping_file::damping(model, &table)?;
    if ["kinetic", "potential", "dissipation"]
        .iter()
        .any(|k| table.contains_key(*k))
    {
        model.check_dense("energy expressions")?;
    }
    model = energies(model, &table)?;
    if !model.has_inertia() {
        return Err(ModelError::EmptyModel {
            what: "the model has no inertia: give [[inertia]] elements, mass_matrix or kinetic"
                .into(),
        }
        .into());
    }
    Ok(model)
}

/// `coordinates = { count = N, prefix = "q" }`: (prefix, N) of the names
/// q1 … qN (`None` for a list of names).
fn generated_coordinates(v: &Value) -> Result<Option<(&str, usize)>> {
    let Value::Table(t) = v else {
        return Ok(None);
    };
    check_keys("coordinates", t, &["count", "prefix"])?;
    let count = match t.get("count") {
        Some(Value::Integer(c)) if *c >= 1 && (*c as u64) <= super::MAX_COORDINATES as u64 => {
            *c as usize
        }
        Some(Value::Integer(c)) => {
            return Err(ModelError::OutOfRange {
                field: "coordinates.count".into(),
                value: c.to_string(),
                allowed: format!("an integer from 1 to {}", super::MAX_COORDINATES),
            }
            .into())
        }
        Some(other) => return Err(wrong("coordinates.count", "an integer", other)),
        None => return Err(missing("coordinates", "count")),
    };
    let prefix = match t.get("prefix") {
        Some(p) => str_of("coordinates.prefix", p)?,
        None => "q",
    };
    Ok(Some((prefix, count)))
}

/// `{ file = "M.mtx" }` as the value of a matrix key: the path (`None` for
/// a matrix written out as rows).
fn matrix_file<'v>(key: &str, v: &'v Value) -> Result<Option<&'v str>> {
    let Value::Table(t) = v else {
        return Ok(None);
    };
    check_keys(key, t, &["file"])?;
    let file = t.get("file").ok_or_else(|| missing(key, "file"))?;
    Ok(Some(str_of(&format!("{key}.file"), file)?))
}

/// `kinetic`, `potential`, `equilibrium` and `equilibrium_guess`.
fn energies(model: Model, table: &Table) -> Result<Model> {
    let text = |key: &str| table.get(key).map(|v| expr_text(key, v)).transpose();
    let (kinetic, potential) = (text("kinetic")?, text("potential")?);
    let pairs = |key: &str| -> Result<Vec<(String, String)>> {
        let Some(v) = table.get(key) else {
            return Ok(Vec::new());
        };
        table_of(key, v)?
            .iter()
            .map(|(c, x)| Ok((c.clone(), expr_text(&format!("{key}.{c}"), x)?)))
            .collect()
    };
    let solve = match table.get("equilibrium") {
        None => None,
        Some(Value::String(s)) if s == "solve" => Some(true),
        Some(Value::String(s)) => {
            return Err(ModelError::OutOfRange {
                field: "equilibrium".into(),
                value: format!("\"{s}\""),
                allowed: "\"solve\" or a table of coordinate values, e.g. { theta = 0 }".into(),
            }
            .into())
        }
        Some(Value::Table(_)) => Some(false),
        Some(other) => {
            return Err(wrong(
                "equilibrium",
                "\"solve\" or a table of coordinate values",
                other,
            ))
        }
    };
    if table.contains_key("equilibrium_guess") && solve != Some(true) {
        return Err(ModelError::OutOfRange {
            field: "equilibrium_guess".into(),
            value: "given".into(),
            allowed: "only with equilibrium = \"solve\" (the start of the search)".into(),
        }
        .into());
    }
    let has = kinetic.is_some() || potential.is_some();
    if !has {
        if solve.is_some() {
            return Err(ModelError::OutOfRange {
                field: "equilibrium".into(),
                value: "given".into(),
                allowed: "only with kinetic or potential energy expressions (a model of elements alone is linear about q = 0)".into(),
            }
            .into());
        }
        return Ok(model);
    }
    let given = if solve == Some(false) {
        pairs("equilibrium")?
    } else {
        Vec::new()
    };
    let guess = pairs("equilibrium_guess")?;
    let (given, guess) = (pair_refs(&given), pair_refs(&guess));
    let spec = match solve {
        None => EquilibriumText::Origin,
        Some(false) => EquilibriumText::Given(&given),
        Some(true) => EquilibriumText::Solve(&guess),
    };
    let model = model.with_energies(kinetic.as_deref(), potential.as_deref(), spec)?;
    // Find (or check) the equilibrium now, so that its errors name the file.
    model.equilibrium()?;
    Ok(model)
}

fn pair_refs(v: &[(String, String)]) -> Vec<(&str, &str)> {
    v.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect()
}

/// The toml crate's error as line, column and what, each once.
fn syntax_error(text: &str, e: &toml::de::Error) -> Error {
    let position = e.span().map(|span| line_column(text, span.start));
    ModelError::Syntax {
        position,
        message: e.message().trim().replace('\n', " "),
    }
    .into()
}

/// 1-based line and column (in characters) of byte `offset` of `text`.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text.as_bytes()[..offset.min(text.len())];
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let column = String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count()
        + 1;
    (line, column)
}

/// Refuses text whose `[`/`{` nesting (outside strings and comments) is
/// deeper than [`MAX_TOML_DEPTH`], naming the line and column.
fn check_nesting(text: &str) -> Result<()> {
    let bytes = text.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            quote @ (b'"' | b'\'') => {
                let triple = bytes[i..].starts_with(&[quote; 3]);
                i += if triple { 3 } else { 1 };
                while i < bytes.len() {
                    if quote == b'"' && bytes[i] == b'\\' {
                        i += 2;
                        continue;
                    }
                    if triple {
                        if bytes[i..].starts_with(&[quote; 3]) {
                            i += 2;
                            break;
                        }
                    } else if bytes[i] == quote || bytes[i] == b'\n' {
                        break;
                    }
                    i += 1;
                }
            }
            b'[' | b'{' => {
                depth += 1;
                if depth > MAX_TOML_DEPTH {
                    let (line, column) = line_column(text, i);
                    return Err(ModelError::Syntax {
                        position: Some((line, column)),
                        message: format!(
                            "arrays and tables are nested more than {MAX_TOML_DEPTH} levels deep"
                        ),
                    }
                    .into());
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    Ok(())
}
