//! `beatlab identify`'s arguments read into the library's options: the
//! record's [`ReadOptions`], the [`IdentifyOptions`] (method, orders,
//! band). Each error names the option and what it allows; the checks of the
//! values themselves (even orders, a band inside the record) are the
//! library's.

use crate::cli::IdentifyArgs;
use crate::commands::frf::parse_hz;
use anyhow::{bail, Result};
use beatlab::facade::{grid, IdentifyOptions, Orders};

/// `--orders MIN:MAX:STEP` as [`Orders`] (whole numbers; the library
/// checks that they are even and ordered).
pub fn orders(text: &str) -> Result<Orders> {
    let Ok([a, b, c]) = grid::split(text) else {
        bail!("--orders = \"{text}\": expected MIN:MAX:STEP, e.g. 2:40:2 (model orders)");
    };
    let count = |what: &str, t: &str| {
        grid::parse_count(t).map_err(|_| {
            anyhow::anyhow!(
                "--orders {what} = \"{}\" is not a whole number (expected MIN:MAX:STEP, e.g. 2:40:2)",
                t.trim()
            )
        })
    };
    Ok(Orders {
        min: count("MIN", a)?,
        max: count("MAX", b)?,
        step: count("STEP", c)?,
    })
}

/// `--band LO:HI` in Hz (units allowed on each end).
pub fn band(text: &str) -> Result<(f64, f64)> {
    let Some((lo, hi)) = text.split_once(':') else {
        bail!("--band = \"{text}\": expected LO:HI, e.g. 1:20 (Hz) or \"60 rpm:10 Hz\"");
    };
    let lo = parse_hz("--band LO", lo)?;
    let hi = parse_hz("--band HI", hi)?;
    if !(lo >= 0.0 && hi > lo) {
        bail!("--band = \"{text}\": expected 0 ≤ LO < HI");
    }
    Ok((lo, hi))
}

/// The options of `args` (the library's defaults where an option is not given).
pub fn options(args: &IdentifyArgs) -> Result<(IdentifyOptions, Option<(f64, f64)>)> {
    let orders = match &args.orders {
        Some(t) => orders(t)?,
        None => Orders::default(),
    };
    let band = args.band.as_deref().map(band).transpose()?;
    let options = IdentifyOptions {
        method: args.method,
        orders,
    };
    Ok((options, band))
}

/// `--rate` in Hz, if given.
pub fn rate(args: &IdentifyArgs) -> Result<Option<f64>> {
    args.rate
        .as_deref()
        .map(|t| parse_hz("--rate", t))
        .transpose()
}
