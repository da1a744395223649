//! CSV writers for bulk data: time histories and spectra
//! ([`write_response_csv`], [`write_spectrum_csv`]), sweeps
//! ([`write_sweep_csv`], dense or sparse), maps ([`MapCsv`], [`write_map_csv`]) and
//! frequency responses ([`write_frf_csv`]).
//!
//! Numbers are written in the shortest form that reads back to the same f64
//! (`zmij`, a Schubfach-based shortest round-trip formatter), so files round-trip exactly; non-finite values are written as
//! `inf`, `-inf` or `nan`. Column names use the model's coordinate names:
//! a coordinate `q` has columns `q` (displacement), and for velocity and
//! acceleration `v…`/`a…` with the leading `x` replaced when `q` starts with
//! `x` (`x1 → v1, a1`, as in the paper), else `v_q`, `a_q`.
//!
//! Rows are formatted in parallel (rayon) in blocks of [`BLOCK_ROWS`] rows
//! (a streamed sweep: chunk by chunk, [`SweepCsv`]),
//! a bounded batch of blocks at a time, and written in order: the bytes are
//! identical to a sequential writer's, and memory stays bounded.
//!
//! # Errors
//! The writer's [`std::io::Error`]s.

use beatlab::facade::{AmplitudeSpectrum, AngleCount, FrequencyUnit};
use beatlab::facade::{EnergyHistory, Trajectory};
use rayon::prelude::*;
use std::io::{self, Write};

mod map;
mod measurement;
mod sweep;

pub use map::{write_map_csv, MapCsv};
pub use measurement::{write_measurement_csv, write_measurement_npy};
pub use sweep::{write_sweep_csv, SweepCsv};

/// Rows formatted by one parallel task.
pub const BLOCK_ROWS: usize = 2048;

/// Blocks formatted per batch before they are written.
const BATCH_BLOCKS: usize = 32;

/// Writes `rows` rows, each formatted by `row(k, out, buf)` (which appends
/// the row without its newline), in parallel blocks and in order.
pub(crate) fn write_rows(
    w: &mut dyn Write,
    rows: usize,
    row: impl Fn(usize, &mut Vec<u8>, &mut zmij::Buffer) + Sync,
) -> io::Result<()> {
    // The block buffers are reused from batch to batch (no fresh pages).
    let mut blocks = RowBlocks::default();
    let batch = BATCH_BLOCKS * BLOCK_ROWS;
    for start in (0..rows).step_by(batch) {
        blocks.format(start..(start + batch).min(rows), &row);
        blocks.write_to(w)?;
    }
    Ok(())
}

/// Rows formatted in parallel blocks of [`BLOCK_ROWS`], each ended by a
/// newline, into buffers kept from one use to the next (so a long output
/// formatted piece by piece touches no fresh memory after the first piece).
#[derive(Debug, Default)]
pub struct RowBlocks {
    blocks: Vec<Vec<u8>>,
    used: usize,
}

impl RowBlocks {
    /// Formats `rows` (row indices), each by `row(k, out, buf)`, replacing
    /// what was formatted before.
    pub(crate) fn format(
        &mut self,
        rows: std::ops::Range<usize>,
        row: &(impl Fn(usize, &mut Vec<u8>, &mut zmij::Buffer) + Sync),
    ) {
        let blocks = rows.len().div_ceil(BLOCK_ROWS);
        if self.blocks.len() < blocks {
            self.blocks.resize_with(blocks, Vec::new);
        }
        self.used = blocks;
        self.blocks[..blocks]
            .par_iter_mut()
            .enumerate()
            .for_each(|(b, out)| {
                out.clear();
                let mut buf = zmij::Buffer::new();
                let first = rows.start + b * BLOCK_ROWS;
                for k in first..(first + BLOCK_ROWS).min(rows.end) {
                    row(k, out, &mut buf);
                    out.push(b'\n');
                }
            });
    }

    /// Writes the rows formatted last, in order.
    ///
    /// # Errors
    /// The writer's.
    pub fn write_to(&self, w: &mut dyn Write) -> io::Result<()> {
        self.blocks[..self.used]
            .iter()
            .try_for_each(|b| w.write_all(b))
    }
}

/// Appends a short byte string with two overlapping fixed-size copies
/// instead of a variable-length `memcpy` call (numbers are ≤ 24 bytes; the
/// call was 12 % of `beatlab simulate`'s time). Safe code: the room is made
/// by a fixed-size fill of [`SHORT_MAX`] bytes, the copies are `bytemuck`'s
/// unaligned reads and writes of one integer each, and the length is then cut
/// to n.
#[inline(always)]
fn push_short(out: &mut Vec<u8>, s: &[u8]) {
    let n = s.len();
    if !(4..=SHORT_MAX).contains(&n) {
        out.extend_from_slice(s);
        return;
    }
    let len = out.len();
    out.extend_from_slice(&[0u8; SHORT_MAX]);
    let dst = &mut out[len..len + n];
    macro_rules! two {
        ($t:ty) => {{
            const W: usize = std::mem::size_of::<$t>();
            let head: $t = bytemuck::pod_read_unaligned(&s[..W]);
            let tail: $t = bytemuck::pod_read_unaligned(&s[n - W..]);
            dst[..W].copy_from_slice(bytemuck::bytes_of(&head));
            dst[n - W..].copy_from_slice(bytemuck::bytes_of(&tail));
        }};
    }
    match n {
        16.. => two!(u128),
        8.. => two!(u64),
        _ => two!(u32),
    }
    out.truncate(len + n);
}

/// The longest byte string [`push_short`] copies in two pieces.
const SHORT_MAX: usize = 32;

/// Appends one number to `out`: the shortest round-trip form, or `nan`,
/// `inf`, `-inf`.
pub(crate) fn push_f64(out: &mut Vec<u8>, v: f64, buf: &mut zmij::Buffer) {
    if v.is_finite() {
        push_short(out, buf.format_finite(v).as_bytes());
    } else if v.is_nan() {
        out.extend_from_slice(b"nan");
    } else if v > 0.0 {
        out.extend_from_slice(b"inf");
    } else {
        out.extend_from_slice(b"-inf");
    }
}

/// Velocity and acceleration column names of coordinate `q`: the
/// library's rule ([`beatlab::facade::derivative_names`]), which the
/// measurement's channels follow too.
pub use beatlab::facade::derivative_names;

/// `t,x…,v…,a…,T,U,E` — one row per sample.
pub fn write_response_csv(
    w: &mut dyn Write,
    coordinates: &[String],
    tr: &Trajectory,
    e: &EnergyHistory,
) -> io::Result<()> {
    let n = tr.dof();
    let mut header = vec!["t".to_string()];
    header.extend(coordinates.iter().cloned());
    header.extend(coordinates.iter().map(|q| derivative_names(q).0));
    header.extend(coordinates.iter().map(|q| derivative_names(q).1));
    header.extend(["T", "U", "E"].map(String::from));
    writeln!(w, "{}", header.join(","))?;
    // The columns as slices of one length, taken once (not per row).
    let samples = tr.grid.samples;
    let columns: Vec<&[f64]> = [Trajectory::x, Trajectory::v, Trajectory::a]
        .iter()
        .flat_map(|col| (0..n).map(move |j| &col(tr, j)[..samples]))
        .collect();
    let (kin, pot) = (&e.kinetic_j[..samples], &e.potential_j[..samples]);
    write_rows(w, samples, |k, out, buf| {
        push_f64(out, tr.grid.time(k), buf);
        for c in &columns {
            out.push(b',');
            push_f64(out, c[k], buf);
        }
        let (t, u) = (kin[k], pot[k]);
        for v in [t, u, t + u] {
            out.push(b',');
            push_f64(out, v, buf);
        }
    })
}

/// `f_hz,<out>_re,<out>_im,<out>_abs,<out>_phase_deg,…`: H of each output
/// at each frequency (Hz); the phase is atan2(Im, Re) in degrees. The
/// frequencies in `unit` (`f_rpm`, [`FrequencyUnit::suffix`]).
pub fn write_frf_csv(
    w: &mut dyn Write,
    outputs: &[String],
    (freqs_hz, unit): (&[f64], FrequencyUnit),
    values: &[Vec<beatlab::facade::Complex>],
) -> io::Result<()> {
    let mut header = vec![format!("f_{}", unit.suffix())];
    for o in outputs {
        header.extend(["re", "im", "abs", "phase_deg"].map(|s| format!("{o}_{s}")));
    }
    writeln!(w, "{}", header.join(","))?;
    write_rows(w, freqs_hz.len(), |k, out, buf| {
        push_f64(out, unit.convert(freqs_hz[k], AngleCount::Turns), buf);
        for h in values {
            let z = h[k];
            for v in [z.re, z.im, z.norm(), z.im.atan2(z.re).to_degrees()] {
                out.push(b',');
                push_f64(out, v, buf);
            }
        }
    })
}

/// `f,<q1>,<q2>,…` — amplitude per coordinate at each bin frequency (Hz);
/// with `units` the frequencies in that unit and the column `f_rpm`
/// ([`FrequencyUnit::suffix`]).
pub fn write_spectrum_csv(
    w: &mut dyn Write,
    coordinates: &[String],
    spectra: &[AmplitudeSpectrum],
    units: Option<FrequencyUnit>,
) -> io::Result<()> {
    let column = units.map_or_else(|| "f".to_string(), |u| format!("f_{}", u.suffix()));
    writeln!(w, "{column},{}", coordinates.join(","))?;
    let Some(first) = spectra.first() else {
        return Ok(());
    };
    let unit = units.unwrap_or(FrequencyUnit::Hz);
    write_rows(w, first.frequency_hz.len(), |k, out, buf| {
        let f = unit.convert(first.frequency_hz[k], AngleCount::Turns);
        push_f64(out, f, buf);
        for s in spectra {
            out.push(b',');
            push_f64(out, s.amplitude[k], buf);
        }
    })
}

#[cfg(test)]
mod csv_tests;

#[cfg(test)]
mod tests {
    use super::push_short;

    #[test]
    fn short_pushes_append_exactly_the_bytes() {
        let text: Vec<u8> = (0..40u8).map(|i| b'a' + i % 26).collect();
        for n in 0..=40 {
            let mut out = b"x,".to_vec();
            push_short(&mut out, &text[..n]);
            assert_eq!(&out[..2], b"x,");
            assert_eq!(&out[2..], &text[..n], "length {n}");
        }
    }
}
