//! The measured beat period and energy exchange: from the identified poles
//! and, independently, from the Hilbert envelope of the record.
//!
//! OWNER: helper `update` (issue 30 item 4).
