//! The measurement-like record of `beatlab simulate --sensors/--noise-snr-db`:
//! `measurement.csv` (`t,<channel>,…`, one row per sample, the times of
//! `response.csv`) and `measurement.npy` (float64, samples × channels, no
//! times: read it with the rate). Both are what `beatlab identify` (the
//! library's `Measurement::load`) reads back, to the same numbers: the CSV's
//! numbers are shortest round-trip, the `.npy` holds the bits.

use super::{push_f64, write_rows};
use beatlab::facade::{NpyWriter, TimeRecord};
use std::io::{self, Write};

/// `t,<channel>,…` with `time(k)` the time of sample k, s.
pub fn write_measurement_csv(
    w: &mut dyn Write,
    record: &TimeRecord,
    time: impl Fn(usize) -> f64 + Sync,
) -> io::Result<()> {
    writeln!(w, "t,{}", record.channels.join(","))?;
    let p = record.channels.len();
    write_rows(w, record.samples(), |k, out, buf| {
        push_f64(out, time(k), buf);
        for v in &record.data[k * p..(k + 1) * p] {
            out.push(b',');
            push_f64(out, *v, buf);
        }
    })
}

/// The samples as a float64 array of shape (samples, channels), C order.
pub fn write_measurement_npy(w: &mut dyn Write, record: &TimeRecord) -> io::Result<()> {
    let mut npy = NpyWriter::new(w, &[record.samples(), record.channels.len()])?;
    npy.write(&record.data)?;
    npy.finish()?;
    Ok(())
}
