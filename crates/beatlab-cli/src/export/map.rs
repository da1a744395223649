//! The CSV of a parameter map: `<x>,<y>,<quantity column>`, then one line
//! `x,y,value` per cell, row by row (y outer, x inner), numbers in the
//! shortest round-trip form of the parent module.
//!
//! ```text
//! c1,c3,beat_period_s            ← x parameter, y parameter, quantity column (map_column)
//! x_0,y_0,value(x_0, y_0)
//! x_1,y_0,value(x_1, y_0)
//! …
//! x_0,y_1,value(x_0, y_1)
//! ```
//!
//! A map is written chunk by chunk as it is computed ([`MapCsv::write_chunk`]),
//! so a large map never has to be held whole; the lines of a chunk are
//! formatted in parallel in blocks of about `MAP_BLOCK_CELLS` cells and
//! written in order (the bytes of a sequential writer).
//!
//! # Errors
//! The writer's [`std::io::Error`]s.

use beatlab::facade::{FrequencyUnit, MapChunk, MapSummary, Quantity};
use rayon::prelude::*;
use std::io::{self, Write};

/// The CSV column of a map quantity, with its unit: `beat_period_s`,
/// `omega1_rad_s`, `frequency1_hz`, `zeta1`, or the unit a map was asked
/// in (`omega1_rpm`, [`FrequencyUnit::suffix`]).
pub fn map_column(q: Quantity, unit: Option<FrequencyUnit>) -> String {
    let stem = q.column_stem();
    match (unit.or(q.frequency_unit()), q.unit()) {
        (Some(u), _) => format!("{stem}_{}", u.suffix()),
        (None, "s") => format!("{stem}_s"),
        (None, _) => stem.to_string(),
    }
}

/// A map's CSV, `<x>,<y>,<quantity column>` then one line `x,y,value` per
/// cell, row by row (y outer): written chunk by chunk as the map runs, so a
/// large map never has to be held whole.
#[derive(Debug, Clone)]
pub struct MapCsv {
    header: String,
    xs: Vec<String>,
    ys: Vec<String>,
}

/// Lines of a chunk formatted by one parallel task: about 8192.
const MAP_BLOCK_CELLS: usize = 8192;

impl MapCsv {
    /// The writer of a map of `quantity` over parameters `x` (columns, values
    /// `xs`) and `y` (rows, values `ys`).
    pub fn new(
        x: &str,
        y: &str,
        (quantity, unit): (Quantity, Option<FrequencyUnit>),
        xs: &[f64],
        ys: &[f64],
    ) -> Self {
        let numbers = |v: &[f64]| {
            let mut buf = zmij::Buffer::new();
            v.iter().map(|x| buf.format(*x).to_string()).collect()
        };
        Self {
            header: format!("{x},{y},{}", map_column(quantity, unit)),
            xs: numbers(xs),
            ys: numbers(ys),
        }
    }

    /// The writer of the map that `summary` describes (in its unit).
    pub fn for_summary(summary: &MapSummary) -> Self {
        let unit = FrequencyUnit::ALL
            .into_iter()
            .find(|u| u.symbol() == summary.unit);
        Self::new(
            summary.x.range.parameter(),
            summary.y.range.parameter(),
            (summary.quantity, unit),
            &summary.x.values,
            &summary.y.values,
        )
    }

    /// Writes the header line.
    pub fn write_header(&self, w: &mut dyn Write) -> io::Result<()> {
        writeln!(w, "{}", self.header)
    }

    /// Writes the lines of `chunk`'s cells, formatted in parallel in blocks
    /// of rows and written in order.
    ///
    /// # Panics
    /// If the chunk's rows or columns lie outside the axes given to [`MapCsv::new`].
    pub fn write_chunk(&self, w: &mut dyn Write, chunk: &MapChunk<'_>) -> io::Result<()> {
        let nx = chunk.nx;
        if nx == 0 {
            return Ok(());
        }
        let rows_per_block = (MAP_BLOCK_CELLS / nx).max(1);
        let blocks: Vec<Vec<u8>> = chunk
            .values
            .par_chunks(rows_per_block * nx)
            .enumerate()
            .map(|(b, block)| {
                let mut out = Vec::with_capacity(block.len() * 40);
                let mut buf = zmij::Buffer::new();
                for (k, row) in block.chunks(nx).enumerate() {
                    let y = self.ys[chunk.rows.start + b * rows_per_block + k].as_bytes();
                    for (xj, v) in self.xs.iter().zip(row) {
                        out.extend_from_slice(xj.as_bytes());
                        out.push(b',');
                        out.extend_from_slice(y);
                        out.push(b',');
                        out.extend_from_slice(buf.format(*v).as_bytes());
                        out.push(b'\n');
                    }
                }
                out
            })
            .collect();
        for block in &blocks {
            w.write_all(block)?;
        }
        Ok(())
    }
}

/// The whole CSV of a computed map: `values` row-major, ny × nx as in
/// `summary.shape`.
pub fn write_map_csv(w: &mut dyn Write, summary: &MapSummary, values: &[f64]) -> io::Result<()> {
    let csv = MapCsv::for_summary(summary);
    csv.write_header(w)?;
    let [ny, nx] = summary.shape;
    csv.write_chunk(
        w,
        &MapChunk {
            rows: 0..ny,
            nx,
            values,
        },
    )
}
