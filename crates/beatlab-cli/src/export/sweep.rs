//! The CSV of a sweep: one row per swept value, numbers in the shortest
//! round-trip form of the parent module (`inf` where T_b is infinite or
//! undefined, `NaN` — zmij's spelling, kept from the first sweep writer —
//! where a damped column has no value).
//!
//! ```text
//! <parameter>,omega1_rad_s…omegaN_rad_s,frequency1_hz…frequencyN_hz,beat_period_s,degenerate
//!   damped models add: ,zeta1…zetaN,damped_frequency1_hz…,damped_beat_period_s,real_poles
//! ```
//!
//! N is every mode of a dense sweep or the `count` lowest of a sparse one.
//! Units: the value SI, ω rad/s, f Hz (or the rpm or cpm of `--units`,
//! `frequency1_rpm`, [`FrequencyUnit::beside_hz_and_rad_s`]), T_b s, ζ
//! dimensionless; `real_poles`
//! counts the lone real poles of non-classical damping. A streamed sweep is
//! written chunk by chunk as it is computed ([`SweepCsv::format_chunk`] into
//! reused [`RowBlocks`], rows formatted in parallel blocks, written in
//! order); a computed
//! [`SweepResult`] whole ([`write_sweep_csv`]); both format a row by the
//! same function, so equal numbers give equal bytes.
//!
//! # Errors
//! The writer's [`std::io::Error`]s.

use super::{push_f64, write_rows, RowBlocks};
use beatlab::facade::{AngleCount, DampedPoint, FrequencyUnit, SweepChunk, SweepResult};
use std::fmt::Write as _;
use std::io::{self, Write};

/// The header and column layout of one sweep's CSV.
#[derive(Debug, Clone)]
pub struct SweepCsv {
    header: String,
    modes: usize,
    damped: bool,
    /// The unit of the f columns (Hz unless rpm or cpm were asked for).
    frequency: FrequencyUnit,
}

/// One row's numbers, borrowed from a chunk or a [`SweepResult`] point.
struct Row<'a, W, F> {
    value: f64,
    omegas: W,
    frequencies: F,
    beat_period_s: Option<f64>,
    degenerate: bool,
    damped: Option<&'a DampedPoint>,
}

impl SweepCsv {
    /// The CSV of a sweep of `parameter` with `modes` modes per point;
    /// `damped`: with the damped columns (a damped model's dense sweep);
    /// `units`: `--units`.
    pub fn new(parameter: &str, modes: usize, damped: bool, units: Option<FrequencyUnit>) -> Self {
        let damped = damped && modes > 0;
        let frequency = FrequencyUnit::beside_hz_and_rad_s(units);
        let f = frequency.suffix();
        let mut header = parameter.to_string();
        for i in 1..=modes {
            let _ = write!(header, ",omega{i}_rad_s");
        }
        for i in 1..=modes {
            let _ = write!(header, ",frequency{i}_{f}");
        }
        header.push_str(",beat_period_s,degenerate");
        if damped {
            for i in 1..=modes {
                let _ = write!(header, ",zeta{i}");
            }
            for i in 1..=modes {
                let _ = write!(header, ",damped_frequency{i}_{f}");
            }
            header.push_str(",damped_beat_period_s,real_poles");
        }
        Self {
            header,
            modes,
            damped,
            frequency,
        }
    }

    /// Writes the header line.
    pub fn write_header(&self, w: &mut dyn Write) -> io::Result<()> {
        writeln!(w, "{}", self.header)
    }

    /// The rows of `chunk` into `blocks`, formatted in parallel blocks, in
    /// order ([`RowBlocks::write_to`] writes them).
    pub fn format_chunk(&self, c: &SweepChunk<'_>, blocks: &mut RowBlocks) {
        blocks.format(
            0..c.values.len(),
            &|k, out: &mut Vec<u8>, buf: &mut zmij::Buffer| self.chunk_row(c, k, out, buf),
        );
    }

    /// Appends row `k` of `c` (without its newline).
    fn chunk_row(&self, c: &SweepChunk<'_>, k: usize, out: &mut Vec<u8>, buf: &mut zmij::Buffer) {
        let n = c.modes;
        let unit = self.frequency;
        self.row(
            out,
            buf,
            Row {
                value: c.values[k],
                omegas: c.omega_rad_s[k * n..(k + 1) * n].iter().copied(),
                frequencies: c.frequency_hz[k * n..(k + 1) * n]
                    .iter()
                    .map(|&f| unit.convert(f, AngleCount::Turns)),
                beat_period_s: c.beat_period_s[k],
                degenerate: c.degenerate[k],
                damped: c.damped.get(k),
            },
        );
    }

    /// Appends one row (without its newline).
    fn row<W, F>(&self, out: &mut Vec<u8>, buf: &mut zmij::Buffer, r: Row<'_, W, F>)
    where
        W: Iterator<Item = f64>,
        F: Iterator<Item = f64>,
    {
        push_number(out, r.value, buf);
        for v in r.omegas.chain(r.frequencies) {
            out.push(b',');
            push_number(out, v, buf);
        }
        out.push(b',');
        push_number(out, r.beat_period_s.unwrap_or(f64::INFINITY), buf);
        out.extend_from_slice(if r.degenerate { b",true" } else { b",false" });
        if let (Some(d), true) = (r.damped, self.damped) {
            for i in 0..self.modes {
                let z = d.damping_ratios.get(i).copied().flatten();
                out.push(b',');
                push_number(out, z.unwrap_or(f64::NAN), buf);
            }
            for i in 0..self.modes {
                let f = d.damped_frequencies_hz.get(i).copied();
                let f = f.map(|f| self.frequency.convert(f, AngleCount::Turns));
                out.push(b',');
                push_number(out, f.unwrap_or(f64::NAN), buf);
            }
            out.push(b',');
            push_number(out, d.damped_beat_period_s.unwrap_or(f64::INFINITY), buf);
            out.push(b',');
            out.extend_from_slice(d.real_poles_per_s.len().to_string().as_bytes());
        }
    }
}

/// Appends `v`: finite numbers as [`push_f64`], others as zmij spells them
/// (`inf`, `-inf`, `NaN`).
#[inline]
fn push_number(out: &mut Vec<u8>, v: f64, buf: &mut zmij::Buffer) {
    if v.is_finite() {
        push_f64(out, v, buf);
    } else {
        out.extend_from_slice(buf.format(v).as_bytes());
    }
}

/// The whole CSV of a computed sweep (dense or sparse): every mode of a
/// dense sweep or the `count` lowest of a sparse one
/// ([`SweepResult::modes_per_point`]), the damped columns when every point
/// has them.
/// `units`: `--units`.
pub fn write_sweep_csv(
    w: &mut dyn Write,
    s: &SweepResult,
    units: Option<FrequencyUnit>,
) -> io::Result<()> {
    let damped = s.points.iter().all(|p| p.damped.is_some());
    let csv = SweepCsv::new(&s.parameter, s.modes_per_point(), damped, units);
    let f = csv.frequency;
    csv.write_header(w)?;
    write_rows(w, s.points.len(), |k, out, buf| {
        let p = &s.points[k];
        csv.row(
            out,
            buf,
            Row {
                value: p.value,
                omegas: p.modes.iter().map(|m| m.omega_rad_s),
                frequencies: p
                    .modes
                    .iter()
                    .map(|m| f.convert(m.frequency_hz, AngleCount::Turns)),
                beat_period_s: p.beat_period_s,
                degenerate: p.degenerate,
                damped: p.damped.as_ref(),
            },
        );
    })
}
