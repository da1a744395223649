//! Frequency-domain identification: LSCF poles and LSFD residues.
//!
//! OWNER: helper `freq` (issue 30 item 3).
