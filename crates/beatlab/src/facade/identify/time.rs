//! The time-domain arm of [`super::identify`]: ERA or SSI-cov's diagram
//! ([`crate::identify::time`]), then the physical modes
//! ([`crate::identify::stabilise`]) with their uncertainty
//! ([`crate::identify::time::TimeFit::uncertainties`]).
//!
//! OWNER: helper `time` (issue 30).

use super::{IdentifyOptions, IdentifyResult};
use crate::error::Result;
use crate::identify::record::TimeRecord;
use crate::identify::stabilise::{free_decay_modes, stabilise};
use crate::identify::time::{era, ssi_cov, TimeOptions};
use crate::identify::Method;

/// `method` (era or ssi-cov) on `record`.
///
/// # Errors
/// The method's ([`crate::identify::time::era`]) and
/// [`crate::error::IdentifyError::NoPhysicalMode`].
pub(super) fn identify(
    record: &TimeRecord,
    method: Method,
    options: &IdentifyOptions,
) -> Result<IdentifyResult> {
    let time = TimeOptions {
        orders: options.orders,
        block_rows: options.block_rows,
        band_hz: options.band_hz,
    };
    let mut fit = match method {
        Method::SsiCov => ssi_cov(record, &time)?,
        _ => era(record, &time)?,
    };
    let modes = stabilise(&mut fit.diagram, &options.selection)?;
    let mut modes = match method {
        Method::SsiCov => modes,
        _ => free_decay_modes(modes, record, &options.selection, fit.diagram.orders.len())?,
    };
    let sigma = fit.uncertainties(&modes, options.selection.tolerances.mac);
    for (mode, u) in modes.iter_mut().zip(sigma) {
        mode.uncertainty = u;
    }
    let diagram = fit.diagram;
    let beats = crate::identify::beats::beat_report(record, &modes);
    Ok(IdentifyResult {
        method,
        modes,
        diagram,
        channels: record.channels.clone(),
        beats,
        synthesized: None,
    })
}
