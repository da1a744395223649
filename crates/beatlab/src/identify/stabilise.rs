//! The stabilisation diagram's pole statuses and the selection of the
//! physical modes.
//!
//! OWNER: helper `time` (issue 30 item 2); used by `freq` too.
