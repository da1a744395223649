//! Arguments in and arrays out.
//!
//! In, one rule for every array argument (matrices, initial conditions,
//! parameter grids, frequencies): `numpy.asarray(x)` must have a real
//! numeric dtype (integer or floating point; not complex, bool, object,
//! string or datetime) and finite entries; it becomes `Vec<f64>` (as
//! float64, C order, aligned: a copy only when needed) with its shape
//! checked here. Scalars follow the same rule as 0-d arrays ([`number`]);
//! numbers or strings with units become SI values through the library's
//! `parse_quantity` ([`quantity`]). Integers (counts, mode numbers, rows)
//! are Python integers or anything with `__index__`, not bools or floats
//! ([`natural`]); out of range, the library's `OutOfRange` error. A list of
//! names may be a single `str` ([`names`]). Every refusal is a
//! `BeatlabError` naming the argument and the value — never NumPy's
//! `ComplexWarning` with the imaginary part dropped, an `OverflowError` or
//! PyO3's `TypeError`.
//! Out: `Vec<f64>` moved into a NumPy array without a copy
//! ([`numpy::PyArray1::from_vec`], reshaped as a view); Serialize structs
//! become Python dicts through their JSON (`json.loads`), so `to_dict()` is
//! exactly what the CLI's `--json` prints.

use crate::{bad, error};
use beatlab::error::ModelError;
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyString};

/// `x` as a flat f64 vector and its shape (the rule of the module doc).
pub fn array(x: &Bound<'_, PyAny>, what: &str) -> PyResult<(Vec<f64>, Vec<usize>)> {
    let np = x.py().import("numpy")?;
    if x.is_instance_of::<PyString>() {
        return Err(bad(format!(
            "{what} = {}: expected numbers, got a string",
            x.repr()?
        )));
    }
    let a = np
        .call_method1("asarray", (x,))
        .map_err(|e| bad(format!("{what}: not an array of numbers ({e})")))?;
    let dtype = a.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    let refused = match kind.as_str() {
        "i" | "u" | "f" => None,
        "c" => Some("complex numbers: beatlab takes real values (pass .real if the imaginary parts are meant to be dropped)"),
        "b" => Some("booleans, not numbers"),
        "O" => Some("Python objects, not numbers of one numeric dtype"),
        _ => Some("not numbers"),
    };
    if let Some(why) = refused {
        let ndim: usize = a.getattr("ndim")?.extract()?;
        let noun = if ndim == 0 { "a number" } else { "an array" };
        return Err(bad(format!("{what}: {noun} of dtype {dtype}: {why}")));
    }
    // C order and aligned (arrays rebuilt from a byte buffer, as Dask and
    // pickle make them, may be neither): a copy only when needed.
    let a = np.call_method1("require", (a, np.getattr("float64")?, ("C", "A")))?;
    let shape: Vec<usize> = a.getattr("shape")?.extract()?;
    let flat = a.call_method1("reshape", (-1,))?;
    let arr = flat
        .cast_into::<PyArray1<f64>>()
        .map_err(|e| bad(format!("{what}: {e}")))?;
    let v = arr.readonly().as_slice()?.to_vec();
    if let Some(i) = v.iter().position(|x| !x.is_finite()) {
        let rule = if shape.is_empty() {
            "must be finite"
        } else {
            "every entry must be finite"
        };
        return Err(bad(format!(
            "{what}{} = {}: {rule}",
            index_text(i, &shape),
            v[i]
        )));
    }
    Ok((v, shape))
}

/// `[i, j, …]` of the flat position `flat` in an array of `shape` ("" for 0-d).
fn index_text(mut flat: usize, shape: &[usize]) -> String {
    if shape.is_empty() {
        return String::new();
    }
    let mut idx = vec![0; shape.len()];
    for (k, &d) in shape.iter().enumerate().rev() {
        idx[k] = flat % d.max(1);
        flat /= d.max(1);
    }
    let parts: Vec<String> = idx.iter().map(usize::to_string).collect();
    format!("[{}]", parts.join(", "))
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

/// A real, finite number: the array rule for a 0-d array (so a complex,
/// bool or NaN scalar is refused, not converted).
pub fn number(x: &Bound<'_, PyAny>, what: &str) -> PyResult<f64> {
    let (v, shape) = array(x, what)?;
    if !shape.is_empty() {
        return Err(bad(format!(
            "{what}: expected a number, got an array of shape {shape:?}"
        )));
    }
    Ok(v[0])
}

/// A number (SI) or a string with a unit of the given dimensions, as SI.
pub fn quantity(
    x: &Bound<'_, PyAny>,
    field: &str,
    allowed: Option<beatlab::facade::Dimension>,
) -> PyResult<f64> {
    if x.is_instance_of::<PyString>() {
        let text: String = x.extract()?;
        let q = beatlab::facade::parse_quantity(field, &text, allowed).map_err(error)?;
        return Ok(q.si);
    }
    number(x, field).map_err(|_| {
        let shown = x.repr().map_or_else(|_| "?".into(), |r| r.to_string());
        bad(format!(
            "{field} = {shown}: expected a real, finite number (SI) or a string with a unit"
        ))
    })
}

/// A whole number ≥ 0: `Some` of it, `None` for an integer out of `usize`
/// (negative, or too large); a `BeatlabError` for anything but an integer
/// (a Python `int`, NumPy integer or other object with `__index__`; not
/// a bool, a float or a string).
pub fn natural(x: &Bound<'_, PyAny>, what: &str) -> PyResult<Option<usize>> {
    let not_integer = || -> PyErr {
        let shown = x.repr().map_or_else(|_| "?".into(), |r| r.to_string());
        let kind = x
            .get_type()
            .name()
            .map_or_else(|_| "?".into(), |n| n.to_string());
        bad(format!("{what} = {shown}: expected an integer, got {kind}"))
    };
    // NumPy's bool is named `bool` (`bool_` before NumPy 2).
    let boolean =
        x.is_instance_of::<PyBool>() || x.get_type().name()?.to_string().starts_with("bool");
    if boolean || !x.hasattr("__index__")? {
        return Err(not_integer());
    }
    let i = x.call_method0("__index__").map_err(|_| not_integer())?;
    Ok(i.extract::<usize>().ok())
}

/// The library's out-of-range error for argument `what` = `x`.
pub fn out_of_range(what: &str, x: &Bound<'_, PyAny>, allowed: String) -> PyErr {
    let value = x.str().map_or_else(|_| "?".into(), |s| s.to_string());
    error(
        ModelError::OutOfRange {
            field: what.to_string(),
            value,
            allowed,
        }
        .into(),
    )
}

/// A count or mode number in `1..=n` (the model's modes): the library's
/// message when out of range.
pub fn mode_number(x: &Bound<'_, PyAny>, what: &str, n: usize) -> PyResult<usize> {
    natural(x, what)?
        .filter(|c| (1..=n).contains(c))
        .ok_or_else(|| {
            out_of_range(
                what,
                x,
                format!("the model has {n} modes (ask for 1 to {n})"),
            )
        })
}

/// Names: a list (any iterable) of `str`, or one `str` as a list of one.
pub fn names(x: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<String>> {
    if x.is_instance_of::<PyString>() {
        return Ok(vec![x.extract()?]);
    }
    let Ok(items) = x.try_iter() else {
        return Err(bad(format!(
            "{what} = {}: expected a name or a list of names",
            x.repr()?
        )));
    };
    let mut out = Vec::new();
    for (i, item) in items.enumerate() {
        let item = item?;
        if !item.is_instance_of::<PyString>() {
            return Err(bad(format!(
                "{what}[{i}] = {}: expected a name (a str)",
                item.repr()?
            )));
        }
        out.push(item.extract()?);
    }
    Ok(out)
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
