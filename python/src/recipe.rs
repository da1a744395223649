//! The recipe of a `beatlab.Model`: how it was made, and its pickle state.
//!
//! A model pickles as its recipe — the preset's name, or the TOML text with
//! its name and folder (matrix files it reads are found again by path, so
//! workers must see them), or the matrices of `from_matrices` — plus the
//! parameter overrides in order, each `NAME=VALUE` as `--set` takes it
//! (numbers in Rust's shortest round-trip form, so values come back
//! bit-for-bit). The state is a dict `{kind, …, overrides}`.

use crate::convert::{out2, square};
use crate::{bad, error};
use beatlab::facade::{MatrixData, MatrixRole, Model};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// How the model was made.
#[derive(Debug, Clone)]
pub(crate) enum Source {
    Preset(String),
    Toml {
        text: String,
        name: String,
        base: Option<String>,
    },
    Matrices {
        n: usize,
        m: Vec<f64>,
        k: Vec<f64>,
        c: Option<Vec<f64>>,
        coordinates: Vec<String>,
        name: String,
    },
}

impl Source {
    pub fn build(&self) -> PyResult<Model> {
        match self {
            Source::Preset(name) => beatlab::facade::preset(name).map_err(error),
            Source::Toml { text, name, base } => {
                Model::from_toml_in(text, name, base.as_deref().map(std::path::Path::new))
                    .map_err(error)
            }
            Source::Matrices {
                n,
                m,
                k,
                c,
                coordinates,
                name,
            } => {
                let names: Vec<&str> = coordinates.iter().map(String::as_str).collect();
                let mut model = Model::new(name, &names).map_err(error)?;
                let dense = |v: &Vec<f64>| MatrixData::Dense {
                    n: *n,
                    values: v.clone(),
                };
                model = model
                    .with_matrix_data(MatrixRole::Mass, "M", dense(m))
                    .map_err(error)?
                    .with_matrix_data(MatrixRole::Stiffness, "K", dense(k))
                    .map_err(error)?;
                if let Some(c) = c {
                    model = model
                        .with_matrix_data(MatrixRole::Damping, "C", dense(c))
                        .map_err(error)?;
                }
                Ok(model)
            }
        }
    }

    /// The pickle state: this recipe and the overrides.
    pub fn to_state<'py>(
        &self,
        py: Python<'py>,
        overrides: &[String],
    ) -> PyResult<Bound<'py, PyDict>> {
        let state = PyDict::new(py);
        match self {
            Source::Preset(name) => {
                state.set_item("kind", "preset")?;
                state.set_item("name", name)?;
            }
            Source::Toml { text, name, base } => {
                state.set_item("kind", "toml")?;
                state.set_item("text", text)?;
                state.set_item("name", name)?;
                state.set_item("base", base)?;
            }
            Source::Matrices {
                n,
                m,
                k,
                c,
                coordinates,
                name,
            } => {
                let arr = |v: &Vec<f64>| out2(py, v.clone(), *n, *n);
                state.set_item("kind", "matrices")?;
                state.set_item("M", arr(m)?)?;
                state.set_item("K", arr(k)?)?;
                state.set_item("C", c.as_ref().map(arr).transpose()?)?;
                state.set_item("coordinates", coordinates)?;
                state.set_item("name", name)?;
            }
        }
        state.set_item("overrides", overrides)?;
        Ok(state)
    }

    /// The recipe and overrides of a pickle state.
    pub fn from_state(state: &Bound<'_, PyDict>) -> PyResult<(Self, Vec<String>)> {
        let get = |key: &str| -> PyResult<Bound<'_, PyAny>> {
            state
                .get_item(key)?
                .ok_or_else(|| bad(format!("pickled model: no {key:?}")))
        };
        let kind: String = get("kind")?.extract()?;
        let source = match kind.as_str() {
            "preset" => Source::Preset(get("name")?.extract()?),
            "toml" => Source::Toml {
                text: get("text")?.extract()?,
                name: get("name")?.extract()?,
                base: get("base")?.extract()?,
            },
            "matrices" => {
                let (m, n) = square(&get("M")?, "M")?;
                let (k, _) = square(&get("K")?, "K")?;
                let c = get("C")?;
                let c = if c.is_none() {
                    None
                } else {
                    Some(square(&c, "C")?.0)
                };
                Source::Matrices {
                    n,
                    m,
                    k,
                    c,
                    coordinates: get("coordinates")?.extract()?,
                    name: get("name")?.extract()?,
                }
            }
            other => return Err(bad(format!("pickled model: unknown kind {other:?}"))),
        };
        Ok((source, get("overrides")?.extract()?))
    }
}
