//! # beatlab-paper
//!
//! The paper's study, reproduced and checked: an application of the
//! `beatlab` numerics library (which knows nothing of the paper). The CLI's
//! `beatlab paper` runs [`PaperStudy::run`], draws the figures and writes the
//! files; everything that is computed or said about the paper is here.
//!
//! - [`numbers`]: every number the paper prints, beside beatlab's value.
//! - [`study`]: the whole pipeline on the paper's system — modes, the free
//!   response with three integrators, spectra, sweeps of c3, m1, m2, m3 and R,
//!   and the beat-period map T_b(c1, c2).
//! - [`claims`]: every qualitative claim, quoted, with evidence computed from
//!   the study and a verdict (`holds`, `partly holds`, `does not hold`;
//!   the types are in [`verdict`]).
//! - [`report`]: what the report says, as blocks rendered to Markdown and to
//!   one self-contained HTML file. Plain text and markup only: the figures
//!   are drawn by the caller (the CLI, with `beatlab-plot`), which passes
//!   the panels' file names and captions and, for HTML, the PNG bytes.
//!
//! All quantities are SI, as in `beatlab`.
//!
//! # Errors
//! [`beatlab::Error`]s of the underlying computations (none for the defaults).
//!
//! Imports run one way: `verdict` ← `study` (the data) ← `claims` ←
//! `pipeline` (which runs the study and evaluates the claims) ← `report`.
//!
//! ```no_run
//! use beatlab_paper::{PaperOptions, PaperStudy};
//! let study = PaperStudy::run(&PaperOptions::default())?;
//! assert!(study.paper_numbers.iter().all(|n| n.matches));
//! # Ok::<(), beatlab::Error>(())
//! ```

pub mod claims;
pub mod numbers;
mod pipeline;
pub mod report;
pub mod study;
pub mod verdict;

pub use claims::frequency_spread;
pub use numbers::{entry, paper_numbers, PaperNumber};
pub use study::{PaperOptions, PaperResults, PaperStudy};
pub use verdict::{Claim, Verdict};
