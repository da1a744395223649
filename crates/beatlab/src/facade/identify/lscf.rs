//! The LSCF arm of [`super::identify`]: measured FRFs → LSCF poles over the
//! orders, the physical modes with LSFD shapes, the synthesized FRFs
//! ([`crate::identify::freq`]).
//!
//! OWNER: helper `freq` (issue 30 item 3).

use super::{FrfRecord, IdentifyOptions, IdentifyResult, Method};
use crate::error::Result;
use crate::identify::freq::{lscf, LscfOptions};

/// [`super::identify`] of a [`FrfRecord`] by LSCF + LSFD.
///
/// # Errors
/// Those of [`crate::identify::freq::lscf`].
pub(super) fn identify_frf(
    record: &FrfRecord,
    options: &IdentifyOptions,
) -> Result<IdentifyResult> {
    let fit = lscf(
        record,
        &LscfOptions {
            band_hz: options.band_hz,
            orders: options.orders,
            selection: options.selection,
        },
    )?;
    Ok(IdentifyResult {
        method: Method::Lscf,
        modes: fit.modes,
        diagram: fit.diagram,
        channels: record.outputs.clone(),
        beats: None,
        synthesized: Some(fit.synthesized),
    })
}
