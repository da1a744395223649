//! [`Study::tune`] in two parts, for a multistart spread over processes or
//! machines (`beatlab.distributed.tune`):
//!
//! ```text
//! Study::tune_ends(options, a..b)   the Levenberg–Marquardt ends of starts a … b−1
//!                                   of the multistart Study::tune runs (same seed, same count)
//! Study::tune_merge(options, ends)  the design from the ends of all the starts, by the
//!                                   library's own rules (design::targets::finish: the
//!                                   projections, basins, distinct solutions, minimum change)
//! ```
//!
//! Each end is a function of its start alone (`multistart.rs`), and the merge
//! evaluates the rows at each end again (the same evaluation as the solve's
//! last), so `tune_merge` of the ends of every block equals `Study::tune`, bit
//! for bit, however the starts were split.
//!
//! # Errors
//! Those of [`Study::tune`]; [`ModelError::OutOfRange`] (field `ends`) for
//! a range past the number of starts, ends that are not every start once, or
//! an end with the wrong number of parameters.

use super::{Study, TuneOptions, TuneResult};
use crate::design::targets::{finish, solve_all, starts, LeastChange, Problem, Solve, Stop};
use crate::error::{ModelError, OptionError, Result};
use std::ops::Range;

/// The Levenberg–Marquardt ends of a range of starts, as columns (one entry
/// per end, in start order).
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct TuneEnds {
    /// The index of each end's start (0: the model's own values).
    pub start: Vec<usize>,
    /// ln p of the varied parameters at each end, in the order varied.
    pub log_parameters: Vec<Vec<f64>>,
    /// Why each solve stopped.
    pub stop: Vec<Stop>,
    /// Each solve's steps.
    pub iterations: Vec<usize>,
    /// Each solve's residual evaluations.
    pub evaluations: Vec<usize>,
    /// Starts where the model could not be analysed (no end).
    pub failed: Vec<usize>,
}

impl TuneEnds {
    /// The ends of `other` after these.
    pub fn extend(&mut self, other: TuneEnds) {
        self.start.extend(other.start);
        self.log_parameters.extend(other.log_parameters);
        self.stop.extend(other.stop);
        self.iterations.extend(other.iterations);
        self.evaluations.extend(other.evaluations);
        self.failed.extend(other.failed);
    }
}

impl Study {
    /// The ends of starts `range` of the multistart [`Study::tune`] runs
    /// with `options` (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub fn tune_ends(&self, options: &TuneOptions, range: Range<usize>) -> Result<TuneEnds> {
        let problem = self.tune_problem(options)?;
        let (bounds, origin) = (problem.bounds(), problem.origin());
        // The model's own point must be analysable: its error is the user's.
        problem.rows(&bounds.clamp(&origin))?;
        let count = options.search.starts.max(1);
        if range.start > range.end || range.end > count {
            return Err(out_of_range(
                format!("starts {}..{}", range.start, range.end),
                format!("a range within 0..{count} (the number of starts)"),
            ));
        }
        let points = starts(&bounds, &origin, count, options.search.seed);
        let mut out = TuneEnds::default();
        for (k, point) in range.clone().zip(&points[range]) {
            let end = solve_all(
                &problem,
                &bounds,
                std::slice::from_ref(point),
                &options.search.tolerances,
            );
            match end.into_iter().next() {
                Some(s) => {
                    out.start.push(k);
                    out.log_parameters.push(s.u);
                    out.stop.push(s.stop);
                    out.iterations.push(s.iterations);
                    out.evaluations.push(s.evaluations);
                }
                None => out.failed.push(k),
            }
        }
        Ok(out)
    }

    /// The design from the ends of every start (module doc): the result of
    /// [`Study::tune`] with the same options.
    ///
    /// # Errors
    /// As the module doc.
    pub fn tune_merge(&self, options: &TuneOptions, ends: &TuneEnds) -> Result<TuneResult> {
        let problem = self.tune_problem(options)?;
        let (bounds, origin) = (problem.bounds(), problem.origin());
        problem.rows(&bounds.clamp(&origin))?;
        let count = options.search.starts.max(1);
        let n = ends.start.len();
        let columns = [
            ends.log_parameters.len(),
            ends.stop.len(),
            ends.iterations.len(),
            ends.evaluations.len(),
        ];
        if columns.iter().any(|&c| c != n) {
            return Err(out_of_range(
                format!("columns of lengths {n}, {columns:?}"),
                "one entry per end in every column".to_string(),
            ));
        }
        let mut seen = vec![false; count];
        for &k in ends.start.iter().chain(&ends.failed) {
            match seen.get_mut(k) {
                Some(s) if !*s => *s = true,
                _ => {
                    return Err(out_of_range(
                        format!("start {k}"),
                        format!("each of the starts 0..{count} once"),
                    ))
                }
            }
        }
        if let Some(k) = seen.iter().position(|s| !s) {
            return Err(out_of_range(
                format!("start {k} missing"),
                format!("each of the starts 0..{count} once"),
            ));
        }
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by_key(|&i| ends.start[i]);
        let mut solves = Vec::with_capacity(n);
        for i in order {
            let u = &ends.log_parameters[i];
            if u.len() != problem.unknowns() {
                return Err(out_of_range(
                    format!("{} log-parameters at start {}", u.len(), ends.start[i]),
                    format!("{} (the varied parameters)", problem.unknowns()),
                ));
            }
            solves.push(Solve {
                u: u.clone(),
                rows: problem.rows(u)?,
                iterations: ends.iterations[i],
                evaluations: ends.evaluations[i],
                stop: ends.stop[i],
                least_change: LeastChange::NotSought,
            });
        }
        let found = finish(&problem, &bounds, &origin, solves, count, &options.search);
        self.tune_report(&problem, found)
    }
}

fn out_of_range(value: String, allowed: String) -> crate::Error {
    OptionError::invalid("ends")(
        ModelError::OutOfRange {
            field: "ends".to_string(),
            value,
            allowed,
        }
        .into(),
    )
}
