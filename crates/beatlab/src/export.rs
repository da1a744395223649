//! CSV writers for bulk data (time histories, spectra).
//!
//! Numbers are written in the shortest form that reads back to the same f64
//! (`ryu`), so files round-trip exactly; non-finite values are written as
//! `inf`, `-inf` or `nan`. Column names use the model's coordinate names:
//! a coordinate `q` has columns `q` (displacement), and for velocity and
//! acceleration `v…`/`a…` with the leading `x` replaced when `q` starts with
//! `x` (`x1 → v1, a1`, as in the paper), else `v_q`, `a_q`.

use crate::response::{EnergyHistory, Trajectory};
use crate::spectrum::AmplitudeSpectrum;
use std::io::{self, Write};

/// Velocity and acceleration column names of coordinate `q`.
pub fn derivative_names(q: &str) -> (String, String) {
    match q.strip_prefix('x') {
        Some(rest) if !rest.is_empty() => (format!("v{rest}"), format!("a{rest}")),
        _ => (format!("v_{q}"), format!("a_{q}")),
    }
}

/// Writes one number.
pub fn write_f64(w: &mut dyn Write, v: f64, buf: &mut ryu::Buffer) -> io::Result<()> {
    if v.is_finite() {
        w.write_all(buf.format_finite(v).as_bytes())
    } else if v.is_nan() {
        w.write_all(b"nan")
    } else if v > 0.0 {
        w.write_all(b"inf")
    } else {
        w.write_all(b"-inf")
    }
}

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
    let mut buf = ryu::Buffer::new();
    for k in 0..tr.grid.samples {
        write_f64(w, tr.grid.time(k), &mut buf)?;
        for col in [Trajectory::x, Trajectory::v, Trajectory::a] {
            for j in 0..n {
                w.write_all(b",")?;
                write_f64(w, col(tr, j)[k], &mut buf)?;
            }
        }
        let (t, u) = (e.kinetic_j[k], e.potential_j[k]);
        for v in [t, u, t + u] {
            w.write_all(b",")?;
            write_f64(w, v, &mut buf)?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}

/// `f,<q1>,<q2>,…` — amplitude per coordinate at each bin frequency (Hz).
pub fn write_spectrum_csv(
    w: &mut dyn Write,
    coordinates: &[String],
    spectra: &[AmplitudeSpectrum],
) -> io::Result<()> {
    writeln!(w, "f,{}", coordinates.join(","))?;
    let mut buf = ryu::Buffer::new();
    let Some(first) = spectra.first() else {
        return Ok(());
    };
    for (k, f) in first.frequency_hz.iter().enumerate() {
        write_f64(w, *f, &mut buf)?;
        for s in spectra {
            w.write_all(b",")?;
            write_f64(w, s.amplitude[k], &mut buf)?;
        }
        w.write_all(b"\n")?;
    }
    Ok(())
}
