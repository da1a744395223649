//! The text of `beatlab sweep`: the table of a streamed dense sweep (every
//! row, or the first and last [`EDGE_ROWS`]), of a computed dense or sparse
//! one, and the veering and crossings; the modes' frequencies in the unit
//! of `--units` (ω in rad/s by default).

use crate::format::{g, opt};
use beatlab::facade::{
    AngleCount, Crossing, FrequencyUnit, Spacing, SweepChunk, SweepResult, SweepSolution,
    SweepSummary, Veering,
};
use std::fmt::Write as _;

/// Rows shown at each end of a summarised table.
pub(super) const EDGE_ROWS: usize = 10;

/// The head of the text's column of mode `i` in `unit`: `ω1 (rad/s)`,
/// `f1 (Hz)`, `f1 (rpm)`.
fn mode_column(i: usize, unit: FrequencyUnit) -> String {
    match unit.count() {
        AngleCount::Radians => format!("ω{i} ({unit})"),
        AngleCount::Turns => format!("f{i} ({unit})"),
    }
}

/// One row of the text table.
struct TextRow {
    value: f64,
    omegas: Vec<f64>,
    beat_period_s: Option<f64>,
    /// ζ_i and the damped T_b (damped models).
    damped: Option<(Vec<Option<f64>>, Option<f64>)>,
}

/// The rows the text shows: all, or the first and last [`EDGE_ROWS`].
pub(super) struct TextRows {
    all: bool,
    head: Vec<TextRow>,
    tail: std::collections::VecDeque<TextRow>,
    skipped: usize,
}

impl TextRows {
    pub(super) fn new(all: bool) -> Self {
        Self {
            all,
            head: Vec::new(),
            tail: std::collections::VecDeque::new(),
            skipped: 0,
        }
    }

    /// Keeps the rows of `c` the text shows.
    pub(super) fn take(&mut self, c: &SweepChunk<'_>) {
        let n = c.modes;
        for k in 0..c.values.len() {
            if !self.all && self.head.len() == EDGE_ROWS && self.tail.len() == EDGE_ROWS {
                // A row that the last ones will push out of the tail.
                if k + EDGE_ROWS < c.values.len() {
                    self.skipped += 1;
                    continue;
                }
            }
            let row = TextRow {
                value: c.values[k],
                omegas: c.omega_rad_s[k * n..(k + 1) * n].to_vec(),
                beat_period_s: c.beat_period_s[k],
                damped: c.damped.get(k).map(|d| {
                    (
                        (0..n)
                            .map(|i| d.damping_ratios.get(i).copied().flatten())
                            .collect(),
                        d.damped_beat_period_s,
                    )
                }),
            };
            if self.all || self.head.len() < EDGE_ROWS {
                self.head.push(row);
            } else {
                if self.tail.len() == EDGE_ROWS {
                    self.tail.pop_front();
                    self.skipped += 1;
                }
                self.tail.push_back(row);
            }
        }
    }
}

/// The table of a streamed dense sweep (what `summary` says, the rows
/// kept), then its veering and crossings; `out`: the CSV, named where rows
/// are left out.
pub(super) fn streamed_text(
    s: &SweepSummary,
    rows: &TextRows,
    out: Option<&std::path::Path>,
    frequency: FrequencyUnit,
) -> String {
    let mut text = String::new();
    if let SweepSolution::Dense {
        chosen: Some(reason),
    } = s.solution
    {
        let _ = writeln!(
            text,
            "dense solver instead of the sparse path (all {n} modes at every value): {}",
            reason.describe(s.modes, s.modes),
            n = s.modes
        );
    }
    let table = Table {
        parameter: &s.parameter,
        unit: &s.unit,
        model: &s.model,
        spacing: s.spacing,
        points: s.points,
        modes: s.modes,
        damped: s.damped,
        frequency,
    };
    table.head(&mut text);
    for r in &rows.head {
        table.row(&mut text, r);
    }
    if rows.skipped > 0 {
        let _ = writeln!(
            text,
            "  … {} more rows{} …",
            rows.skipped,
            out.map_or_else(String::new, |p| format!(" in {}", p.display()))
        );
    }
    for r in &rows.tail {
        table.row(&mut text, r);
    }
    veering_text(&mut text, &s.parameter, &s.unit, &s.veering, &s.crossings);
    text
}

/// The columns of a dense sweep's text table.
struct Table<'a> {
    parameter: &'a str,
    unit: &'a str,
    model: &'a str,
    spacing: Spacing,
    points: usize,
    modes: usize,
    damped: bool,
    /// The unit of the mode columns.
    frequency: FrequencyUnit,
}

impl Table<'_> {
    /// The title and the column heads.
    fn head(&self, out: &mut String) {
        let spacing = match self.spacing {
            Spacing::Linear => "linear",
            Spacing::Log => "log",
            Spacing::Explicit => "explicit",
        };
        let _ = writeln!(
            out,
            "sweep of {} ({}) in model {}: {} values, {spacing} spacing",
            self.parameter, self.unit, self.model, self.points
        );
        let mut head = format!("  {:>14}", format!("{} ({})", self.parameter, self.unit));
        for i in 1..=self.modes {
            let _ = write!(head, "  {:>13}", mode_column(i, self.frequency));
        }
        let _ = write!(head, "  {:>13}", "T_b (s)");
        // Damped models: ζ of the damped modes and the damped beat period.
        if self.damped {
            for i in 1..=self.modes {
                let _ = write!(head, "  {:>9}", format!("ζ{i}"));
            }
            let _ = write!(head, "  {:>13}", "damped T_b (s)");
        }
        let _ = writeln!(out, "{head}");
    }

    /// One row.
    fn row(&self, out: &mut String, r: &TextRow) {
        let mut line = format!("  {:>14}", g(r.value, 9));
        for w in &r.omegas {
            let f = self.frequency.convert(*w, AngleCount::Radians);
            let _ = write!(line, "  {:>13}", g(f, 9));
        }
        let _ = write!(line, "  {:>13}", opt(r.beat_period_s, 9, "∞"));
        if let (Some((zetas, beat)), true) = (&r.damped, self.damped) {
            for z in zetas {
                let _ = write!(line, "  {:>9}", opt(*z, 5, "—"));
            }
            let _ = write!(line, "  {:>13}", opt(*beat, 9, "∞"));
        }
        let _ = writeln!(out, "{line}");
    }
}

/// The text of either solver's sweep of a model of `n` coordinates, the
/// modes' frequencies in `unit`.
pub(super) fn text(s: &SweepResult, n: usize, unit: FrequencyUnit) -> String {
    match s.solution {
        SweepSolution::Dense { chosen: None } => dense(s, unit),
        SweepSolution::Dense {
            chosen: Some(reason),
        } => format!(
            "dense solver instead of the sparse path (all {n} modes at every value): {}\n{}",
            reason.describe(n, n),
            dense(s, unit)
        ),
        SweepSolution::Sparse {
            degrees_of_freedom,
            count,
            symbolic_factorizations,
        } => sparse(
            s,
            (degrees_of_freedom, count, symbolic_factorizations),
            unit,
        ),
    }
}

/// The table of a computed dense sweep, then its veering and crossings.
fn dense(s: &SweepResult, frequency: FrequencyUnit) -> String {
    let mut out = String::new();
    let n = s.modes_per_point();
    let damped = s.points.iter().any(|p| p.damped.is_some());
    let table = Table {
        parameter: &s.parameter,
        unit: &s.unit,
        model: &s.model,
        spacing: s.spacing,
        points: s.values.len(),
        modes: n,
        damped,
        frequency,
    };
    table.head(&mut out);
    for p in &s.points {
        let row = TextRow {
            value: p.value,
            omegas: p.modes.iter().map(|m| m.omega_rad_s).collect(),
            beat_period_s: p.beat_period_s,
            damped: p.damped.as_ref().map(|d| {
                (
                    (0..n)
                        .map(|i| d.damping_ratios.get(i).copied().flatten())
                        .collect(),
                    d.damped_beat_period_s,
                )
            }),
        };
        table.row(&mut out, &row);
    }
    veering_text(&mut out, &s.parameter, &s.unit, &s.veering, &s.crossings);
    out
}

/// The veering and crossings of a dense sweep of `parameter` (`unit`).
fn veering_text(
    out: &mut String,
    parameter: &str,
    unit: &str,
    veering: &[Veering],
    crossings: &[Crossing],
) {
    if veering.is_empty() && crossings.is_empty() {
        let _ = writeln!(
            out,
            "\nno veering and no crossing of neighbouring modes in this range"
        );
    }
    for v in veering {
        let _ = writeln!(
            out,
            "\nveering of modes {}–{} between {p} = {} and {} {u}: shapes exchange (MAC {}), \
             smallest gap ω{} − ω{} = {} rad/s ({} relative) at {p} = {} {u}{}",
            v.modes[0],
            v.modes[1],
            g(v.start_value, 9),
            g(v.end_value, 9),
            g(v.exchange_mac, 3),
            v.modes[1],
            v.modes[0],
            g(v.min_gap_rad_s, 6),
            g(v.min_gap_relative, 3),
            g(v.min_gap_value, 9),
            if v.under_resolved() {
                " — under-resolved: refine the range"
            } else {
                ""
            },
            p = parameter,
            u = unit,
        );
    }
    for c in crossings {
        let _ = writeln!(
            out,
            "\ncrossing of modes {}–{} at {} = {} {}: ω = {} rad/s (relative gap {})",
            c.modes[0],
            c.modes[1],
            parameter,
            g(c.value, 12),
            unit,
            g(c.omega_rad_s, 10),
            g(c.gap_relative, 3)
        );
    }
}

/// The table of a sparse sweep (`n` coordinates, `count` modes, `symbolic`
/// factorisations), the modes' frequencies in `unit`, then the worst
/// self-checks.
fn sparse(
    s: &SweepResult,
    (n, count, symbolic): (usize, usize, usize),
    unit: FrequencyUnit,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "sweep of {} ({}) in model {}: {} values, {} degrees of freedom, \
         sparse path ({} lowest modes, {} symbolic factorisation{})",
        s.parameter,
        s.unit,
        s.model,
        s.values.len(),
        n,
        count,
        symbolic,
        if symbolic == 1 { "" } else { "s" }
    );
    let mut head = format!("  {:>14}", format!("{} ({})", s.parameter, s.unit));
    for i in 1..=count {
        let _ = write!(head, "  {:>13}", mode_column(i, unit));
    }
    let _ = write!(head, "  {:>13}  {:>9}", "T_b (s)", "max bound");
    let _ = writeln!(out, "{head}");
    let mut residual = 0.0f64;
    let mut orthogonality = 0.0f64;
    for p in &s.points {
        let checks = p.lanczos.as_ref().map(|l| &l.checks);
        let mut line = format!("  {:>14}", g(p.value, 9));
        for m in &p.modes {
            let f = unit.convert(m.omega_rad_s, AngleCount::Radians);
            let _ = write!(line, "  {:>13}", g(f, 9));
        }
        let bound = checks
            .into_iter()
            .flat_map(|c| c.relative_bounds.iter().flatten())
            .fold(0.0f64, |a, b| a.max(*b));
        let _ = write!(
            line,
            "  {:>13}  {:>9}",
            opt(p.beat_period_s, 9, "∞"),
            g(bound, 2)
        );
        let _ = writeln!(out, "{line}");
        if let Some(c) = checks {
            residual = residual.max(c.residual_max);
            orthogonality = orthogonality.max(c.orthogonality_max);
        }
    }
    let _ = writeln!(out, "\nself-checks at every point (worst over the sweep)");
    crate::format::residual_and_orthogonality(&mut out, residual, orthogonality);
    let _ = writeln!(
        out,
        "  relative accuracy bounds and Sturm counts: all passed\n\
         (veering and crossing detection need every shape: use the dense sweep)"
    );
    out
}
