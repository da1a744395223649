//! The paper's study, reproduced and checked.
//!
//! - [`numbers`]: every number the paper prints, beside beatlab's value.
//! - [`study`]: the whole pipeline on the paper's system — modes, the free
//!   response with three integrators, spectra, sweeps of c3, m1, m2, m3 and R,
//!   and the beat-period map T_b(c1, c2).
//! - [`claims`]: every qualitative claim, quoted, with evidence computed from
//!   the study and a verdict (`holds`, `partly holds`, `does not hold`;
//!   the types are in [`verdict`]).
//!
//! Imports run one way: `verdict` ← `study` (the data) ← `claims` ←
//! `pipeline` (which runs the study and evaluates the claims).

pub mod claims;
pub mod numbers;
mod pipeline;
pub mod study;
pub mod verdict;

pub use claims::frequency_spread;
pub use numbers::{paper_numbers, PaperNumber};
pub use study::{PaperOptions, PaperResults, PaperStudy};
pub use verdict::{Claim, Verdict};
