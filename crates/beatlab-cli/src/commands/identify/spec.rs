//! `beatlab identify`'s arguments read into the library's options (the
//! record's rate, the [`IdentifyOptions`]: method, orders, band), the
//! library's errors named by the flags that gave the values, and what the
//! header says about the record. The checks of the values themselves (the
//! orders' range, a band with 0 ≤ LO < HI, a method for the measurement)
//! are the library's.

use crate::cli::IdentifyArgs;
use crate::commands::frf::parse_hz;
use crate::format::g;
use anyhow::{bail, Result};
use beatlab::error::IdentifyError;
use beatlab::facade::{grid, IdentifyOptions, Measurement, Orders};

use super::render::Source;

/// `--orders MIN:MAX:STEP` as [`Orders`] ([`Orders::new`] checks them).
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
    let (min, max, step) = (count("MIN", a)?, count("MAX", b)?, count("STEP", c)?);
    Orders::new(min, max, step).map_err(|e| match e {
        IdentifyError::InvalidOrders {
            field,
            value,
            allowed,
        } => anyhow::anyhow!(
            "--orders {} = {value} is not allowed: {allowed}",
            field.to_uppercase()
        ),
        e => e.into(),
    })
}

/// `--band LO:HI` in Hz (units allowed on each end).
pub fn band(text: &str) -> Result<(f64, f64)> {
    let Some((lo, hi)) = text.split_once(':') else {
        bail!("--band = \"{text}\": expected LO:HI, e.g. 1:20 (Hz) or \"60 rpm:10 Hz\"");
    };
    Ok((parse_hz("--band LO", lo)?, parse_hz("--band HI", hi)?))
}

/// The options of `args` (the library's defaults where an option is not given).
pub fn options(args: &IdentifyArgs) -> Result<IdentifyOptions> {
    Ok(IdentifyOptions {
        method: args.method,
        orders: match &args.orders {
            Some(t) => orders(t)?,
            None => Orders::default(),
        },
        band_hz: args.band.as_deref().map(band).transpose()?,
        ..IdentifyOptions::default()
    })
}

/// `--rate` in Hz, if given.
pub fn rate(args: &IdentifyArgs) -> Result<Option<f64>> {
    args.rate
        .as_deref()
        .map(|t| parse_hz("--rate", t))
        .transpose()
}

/// The library's errors about a value an option gave, with the option's
/// name in front (`--band: band 5:1 Hz is not allowed: …`); others as they are.
pub fn named(e: beatlab::Error) -> anyhow::Error {
    let flag = match &e {
        beatlab::Error::Identify(i) => match i {
            IdentifyError::InvalidBand { .. } => Some("--band"),
            IdentifyError::MethodNotForMeasurement { .. } => Some("--method"),
            IdentifyError::RecordOption { option, .. } => match *option {
                "rate_hz" => Some("--rate"),
                "kind" => Some("--kind"),
                "units" => Some("--units"),
                _ => None,
            },
            _ => None,
        },
        _ => None,
    };
    match flag {
        Some(flag) => anyhow::Error::new(e).context(flag),
        None => anyhow::Error::new(e),
    }
}

/// The frequencies a record covers: 0 to the Nyquist frequency, or the
/// FRF's first to last line.
pub fn whole_band(m: &Measurement) -> (f64, f64) {
    match m {
        Measurement::Time(r) => (0.0, r.rate_hz / 2.0),
        Measurement::Frf(r) => (
            r.frequencies_hz.first().copied().unwrap_or(0.0),
            r.frequencies_hz.last().copied().unwrap_or(0.0),
        ),
    }
}

/// The channel (or output) names of `m`.
pub fn channels(m: &Measurement) -> &[String] {
    match m {
        Measurement::Time(r) => &r.channels,
        Measurement::Frf(r) => &r.outputs,
    }
}

/// What the header says about the record.
pub fn source<'a>(args: &'a IdentifyArgs, m: &'a Measurement) -> Source<'a> {
    let extent = match m {
        Measurement::Time(r) => format!(
            "{} samples at {} Hz ({} s)",
            r.samples(),
            g(r.rate_hz, 9),
            g(r.samples() as f64 / r.rate_hz, 6)
        ),
        Measurement::Frf(r) => format!(
            "{} {} lines {}–{} Hz",
            r.frequencies_hz.len(),
            r.kind.name(),
            g(r.frequencies_hz.first().copied().unwrap_or(0.0), 6),
            g(r.frequencies_hz.last().copied().unwrap_or(0.0), 6),
        ),
    };
    Source {
        file: args.record.display().to_string(),
        channels: channels(m),
        extent,
    }
}
