//! Arguments in and arrays out.
//!
//! In: any array-like of numbers (NumPy arrays of any real dtype, lists,
//! tuples) becomes `Vec<f64>` through `numpy.asarray(x, dtype=float64)`
//! (then `numpy.require(…, ["C", "A"])`: C order, aligned),
//! with its shape checked here; numbers or strings with units become SI
//! values through the library's `parse_quantity`.
//! Out: `Vec<f64>` moved into a NumPy array without a copy
//! ([`numpy::PyArray1::from_vec`], reshaped as a view); Serialize structs
//! become Python dicts through their JSON (`json.loads`), so `to_dict()` is
//! exactly what the CLI's `--json` prints.

use crate::bad;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt, PyString};

/// `x` as a flat f64 vector and its shape, through `numpy.asarray`.
pub fn array(x: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<f64>, Vec<usize>)> {
    let np = x.py().import("numpy")?;
    let a = np
        .call_method1("asarray", (x, np.getattr("float64")?))
        .map_err(|e| bad(format!("{what}: not an array of numbers ({e})")))?;
    // C order and aligned (arrays rebuilt from a byte buffer, as Dask and
    // pickle make them, may be neither): a copy only when needed.
    let a = np.call_method1("require", (a, np.getattr("float64")?, ("C", "A")))?;
    let shape: Vec<usize> = a.getattr("shape")?.extract()?;
    let flat = a.call_method1("reshape", (-1,))?;
    let arr = flat
        .cast_into::<PyArray1<f64>>()
        .map_err(|e| bad(format!("{what}: {e}")))?;
    let v = arr.readonly().as_slice()?.to_vec();
    Ok((v, shape))
}

/// A 1-D array of numbers.
pub fn vector(x: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let (v, shape) = array(x, what)?;
    if shape.len() != 1 {
        return Err(bad(format!(
            "{what}: expected a 1-D array, got shape {shape:?}"
        )));
    }
    Ok(v)
}

/// A square n × n array, row-major, and n.
pub fn square(x: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<f64>, usize)> {
    let (v, shape) = array(x, what)?;
    match shape.as_slice() {
        [r, c] if r == c && *r > 0 => Ok((v, *r)),
        _ => Err(bad(format!(
            "{what}: expected a square n × n array (n ≥ 1), got shape {shape:?}"
        ))),
    }
}

/// A number (SI) or a string with a unit of the given dimensions, as SI.
pub fn quantity(
    x: &Bound<'_, PyAny>,
    field: &str,
    allowed: Option<beatlab::units::Dimension>,
) -> PyResult<f64> {
    if x.is_instance_of::<PyString>() {
        let text: String = x.extract()?;
        let q = beatlab::units::parse_quantity(field, &text, allowed).map_err(crate::error)?;
        return Ok(q.si);
    }
    if x.is_instance_of::<PyFloat>() || x.is_instance_of::<PyInt>() || x.hasattr("__float__")? {
        let v: f64 = x
            .extract()
            .map_err(|_| bad(format!("{field}: not a number ({x})")))?;
        if !v.is_finite() {
            return Err(bad(format!("{field} = {v}: must be finite")));
        }
        return Ok(v);
    }
    Err(bad(format!(
        "{field} = {x}: expected a number (SI) or a string with a unit"
    )))
}

/// `v` as a 1-D NumPy array, moved.
pub fn out1<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyAny> {
    PyArray1::from_vec(py, v).into_any()
}

/// `v` (row-major, rows × cols) as a 2-D NumPy array, moved (a reshaped view).
pub fn out2<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    rows: usize,
    cols: usize,
) -> PyResult<Bound<'py, PyAny>> {
    debug_assert_eq!(v.len(), rows * cols);
    Ok(PyArray1::from_vec(py, v).reshape([rows, cols])?.into_any())
}

/// A Serialize value's JSON text (what the CLI prints for it).
pub fn json<T: serde::Serialize + ?Sized>(value: &T) -> PyResult<String> {
    serde_json::to_string(value).map_err(|e| bad(format!("serialising: {e}")))
}

/// JSON text as a new Python object (`json.loads`).
pub fn from_json<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}
