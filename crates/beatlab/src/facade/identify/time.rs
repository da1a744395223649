//! The time-domain arm of [`super::identify`]: ERA or SSI-cov's diagram
//! ([`crate::identify::time`]), then the physical modes
//! ([`crate::identify::stabilise`]).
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
    let mut diagram = match method {
        Method::SsiCov => ssi_cov(record, &time)?,
        _ => era(record, &time)?,
    };
    let modes = stabilise(&mut diagram, &options.selection)?;
    let modes = match method {
        Method::SsiCov => modes,
        _ => free_decay_modes(modes, record, &options.selection, diagram.orders.len())?,
    };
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
