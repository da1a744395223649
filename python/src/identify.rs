//! `beatlab.identify(data, rate=None, *, frequencies_hz=None, channels=None,
//! kind=None, method=None, orders=None, band_hz=None, allow_clipped=False)`:
//! the facade's [`identify`] (`beatlab identify`) on arrays in memory, with
//! the GIL released.
//!
//! In: a time record `data` (samples × channels, real, SI: m, m/s or m/s²;
//! a 1-D array is one channel) at `rate` Hz, checked as a record file is
//! ([`Measurement::from_samples`]: finite, not clipped unless
//! `allow_clipped`); or, with `frequencies_hz` (lines, Hz), measured FRFs
//! `data` (lines × outputs, complex, SI of `kind`, default receptance m/N).
//! Channel names default to `ch1 … chN`.
//!
//! Out: the `--json` dict (`json.loads` of the same serialisation: `method`,
//! `modes`, `diagram`, `channels`, `beats`) with NumPy arrays beside it —
//! per mode `frequency_hz` (undamped), `damped_frequency_hz`,
//! `damping_ratio`, `mpc`, `sigma_frequency_hz`, `sigma_damping_ratio`,
//! `stable_orders` (int64), `shapes` (complex128, modes × channels, largest
//! component 1 + 0j), and the diagram flat, one entry per pole:
//! `diagram_order` (int64), `diagram_frequency_hz`, `diagram_damping_ratio`,
//! `diagram_status` (a list of str).
//!
//! # Errors
//! `BeatlabError`: an array that is not real and finite (FRFs: not
//! complex-able), shapes that do not agree, and the library's refusals of
//! the record and the options (orders, band, method), with its message.

use crate::bad;
use crate::convert::{array, natural, number, out1, vector};
use beatlab::facade::Choice;
use beatlab::facade::{
    identify as run_identify, ClipCheck, FrfKind, FrfRecord, IdentifyOptions, IdentifyResult,
    Measurement, Method, Orders,
};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The Python function (module doc).
#[pyfunction]
#[pyo3(signature = (data, rate=None, *, frequencies_hz=None, channels=None, kind=None,
                    method=None, orders=None, band_hz=None, allow_clipped=false))]
#[allow(clippy::too_many_arguments)]
pub fn identify<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyAny>,
    rate: Option<&Bound<'py, PyAny>>,
    frequencies_hz: Option<&Bound<'py, PyAny>>,
    channels: Option<&Bound<'py, PyAny>>,
    kind: Option<&str>,
    method: Option<&str>,
    orders: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    band_hz: Option<(Bound<'py, PyAny>, Bound<'py, PyAny>)>,
    allow_clipped: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let method = method.map(|m| choice::<Method>(m, "method")).transpose()?;
    let orders = match orders {
        Some((a, b, c)) => {
            let n = |x: &Bound<'_, PyAny>, w: &str| natural(x, w).map(|v| v.unwrap_or(0));
            Orders::new(
                n(&a, "orders[0]")?,
                n(&b, "orders[1]")?,
                n(&c, "orders[2]")?,
            )
            .map_err(|e| crate::error(e.into()))?
        }
        None => Orders::default(),
    };
    let band_hz = band_hz
        .map(|(lo, hi)| Ok::<_, PyErr>((number(&lo, "band_hz[0]")?, number(&hi, "band_hz[1]")?)))
        .transpose()?;
    let options = IdentifyOptions {
        method,
        orders,
        band_hz,
        ..IdentifyOptions::default()
    };
    let measurement = match frequencies_hz {
        Some(f) => {
            if rate.is_some() {
                return Err(bad(
                    "rate: a sampling rate is for time records; with frequencies_hz the data are FRFs",
                ));
            }
            let kind = kind
                .map(|k| choice::<FrfKind>(k, "kind"))
                .transpose()?
                .unwrap_or(FrfKind::Receptance);
            frf(data, &vector(f, "frequencies_hz")?, channels, kind)?
        }
        None => {
            if kind.is_some() {
                return Err(bad(
                    "kind: a kind is for FRFs (give frequencies_hz); this is a time record",
                ));
            }
            let Some(rate) = rate else {
                return Err(bad("rate: a time record needs its sampling rate, Hz (or give frequencies_hz for FRFs)"));
            };
            let rate_hz = number(rate, "rate")?;
            let (v, shape) = array(data, "data")?;
            let p = match shape.as_slice() {
                [_] => 1,
                [_, p] => *p,
                _ => {
                    return Err(bad(format!(
                        "data: expected samples × channels (2-D) or one channel (1-D), got shape {shape:?}"
                    )))
                }
            };
            let clipping = if allow_clipped {
                ClipCheck::Allow
            } else {
                ClipCheck::Refuse
            };
            Measurement::from_samples("data", v, names(channels, p)?, rate_hz, clipping)
                .map_err(crate::error)?
        }
    };
    let result = crate::interrupt::run(py, move || run_identify(&measurement, &options))?
        .map_err(crate::error)?;
    to_python(py, &result)
}

/// `name` as one of `T`'s names, or the error listing them.
fn choice<T: Choice>(name: &str, what: &str) -> PyResult<T> {
    T::from_name(name).ok_or_else(|| {
        bad(format!(
            "{what} = {name:?}: allowed: {}",
            T::names().join(", ")
        ))
    })
}

/// `p` channel names: the given ones, or `ch1 … chP`.
fn names(channels: Option<&Bound<'_, PyAny>>, p: usize) -> PyResult<Vec<String>> {
    let names = match channels {
        Some(c) => crate::convert::names(c, "channels")?,
        None => (1..=p).map(|j| format!("ch{j}")).collect(),
    };
    if names.len() != p {
        return Err(bad(format!(
            "channels: {} names for {p} columns of data",
            names.len()
        )));
    }
    Ok(names)
}

/// Measured FRFs: `data` (lines × outputs, complex) at `f` (Hz, strictly
/// increasing, ≥ 0).
fn frf(
    data: &Bound<'_, PyAny>,
    f: &[f64],
    channels: Option<&Bound<'_, PyAny>>,
    kind: FrfKind,
) -> PyResult<Measurement> {
    let np = data.py().import("numpy")?;
    let asarray = np.call_method1("asarray", (data,))?;
    let (re, shape) = array(&np.call_method1("real", (&asarray,))?, "data (real part)")?;
    let (im, _) = array(
        &np.call_method1("imag", (&asarray,))?,
        "data (imaginary part)",
    )?;
    let p = match shape.as_slice() {
        [n] if *n == f.len() => 1,
        [n, p] if *n == f.len() => *p,
        _ => {
            return Err(bad(format!(
            "data: expected lines × outputs with {} lines (one per frequency), got shape {shape:?}",
            f.len()
        )))
        }
    };
    if let Some(k) = (1..f.len()).find(|&k| f[k] <= f[k - 1]) {
        return Err(bad(format!(
            "frequencies_hz[{k}] = {} after {}: the frequencies must be ≥ 0 and strictly increasing",
            f[k],
            f[k - 1]
        )));
    }
    if f.first().is_some_and(|f0| *f0 < 0.0) {
        return Err(bad("frequencies_hz[0] < 0: the frequencies must be ≥ 0"));
    }
    Ok(Measurement::Frf(FrfRecord {
        frequencies_hz: f.to_vec(),
        outputs: names(channels, p)?,
        kind,
        values: re
            .iter()
            .zip(&im)
            // numpy's Complex64 is num-complex's, the library's type.
            .map(|(r, i)| numpy::Complex64::new(*r, *i))
            .collect(),
    }))
}

/// The `--json` dict with the arrays of the module doc.
fn to_python<'py>(py: Python<'py>, r: &IdentifyResult) -> PyResult<Bound<'py, PyAny>> {
    let dict = crate::convert::from_json(py, &crate::convert::json(r)?)?;
    let per_mode = |f: &dyn Fn(&beatlab::facade::IdentifiedMode) -> f64| -> Bound<'py, PyAny> {
        out1(py, r.modes.iter().map(f).collect())
    };
    dict.set_item("frequency_hz", per_mode(&|m| m.undamped_frequency_hz))?;
    dict.set_item("damped_frequency_hz", per_mode(&|m| m.damped_frequency_hz))?;
    dict.set_item("damping_ratio", per_mode(&|m| m.damping_ratio))?;
    dict.set_item("mpc", per_mode(&|m| m.mpc))?;
    dict.set_item(
        "sigma_frequency_hz",
        per_mode(&|m| m.uncertainty.frequency_hz),
    )?;
    dict.set_item(
        "sigma_damping_ratio",
        per_mode(&|m| m.uncertainty.damping_ratio),
    )?;
    let stable: Vec<i64> = r.modes.iter().map(|m| m.stable_orders as i64).collect();
    dict.set_item("stable_orders", PyArray1::from_vec(py, stable))?;
    let p = r.channels.len();
    let shapes: Vec<numpy::Complex64> = r
        .modes
        .iter()
        .flat_map(|m| {
            (0..p).map(|j| {
                let z = m.shape.get(j).copied().unwrap_or_default();
                numpy::Complex64::new(z.re, z.im)
            })
        })
        .collect();
    let shapes = PyArray1::from_vec(py, shapes).reshape([r.modes.len(), p])?;
    dict.set_item("shapes", shapes)?;
    let poles = r
        .diagram
        .orders
        .iter()
        .flat_map(|o| o.poles.iter().map(move |q| (o.order, q)));
    let (mut order, mut freq, mut zeta, mut status) = (vec![], vec![], vec![], vec![]);
    for (n, q) in poles {
        order.push(n as i64);
        freq.push(q.frequency_hz);
        zeta.push(q.damping_ratio);
        status.push(q.status.name());
    }
    let d = PyDict::new(py);
    d.set_item("diagram_order", PyArray1::from_vec(py, order))?;
    d.set_item("diagram_frequency_hz", out1(py, freq))?;
    d.set_item("diagram_damping_ratio", out1(py, zeta))?;
    d.set_item("diagram_status", status)?;
    dict.call_method1("update", (d,))?;
    Ok(dict)
}
