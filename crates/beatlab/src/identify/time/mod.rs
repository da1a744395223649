//! Time-domain identification: ERA (free decay) and covariance-driven SSI
//! (ambient).
//!
//! OWNER: helper `time` (issue 30 item 2).

use super::record::TimeRecord;
use super::StabilisationDiagram;
use crate::error::Result;

/// The orders fitted: the state dimension from `min` to `max` in `step`s.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Orders {
    /// Smallest order (even, ≥ 2). Default 2.
    pub min: usize,
    /// Largest order (even). Default 40.
    pub max: usize,
    /// Step (even, ≥ 2). Default 2.
    pub step: usize,
}

impl Default for Orders {
    fn default() -> Self {
        Self {
            min: 2,
            max: 40,
            step: 2,
        }
    }
}

/// ERA on a free-decay record: the diagram over `orders`.
///
/// # Errors
/// Placeholder until helper `time` merges.
pub fn era(record: &TimeRecord, orders: Orders) -> Result<StabilisationDiagram> {
    let _ = (record, orders);
    unimplemented!("helper time: ERA")
}
