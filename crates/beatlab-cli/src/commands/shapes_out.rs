//! `--shapes-out FILE.npy` of `modes` (dense and sparse paths).

use anyhow::Context;

/// `FILE.npy`: float64, shape (n, count), column j the mass-normalised
/// shape of mode j + 1; written atomically.
pub fn write_shapes(path: &std::path::Path, columns: &[&[f64]]) -> anyhow::Result<()> {
    let n = columns.first().map_or(0, |c| c.len());
    crate::output::write_atomic_with(path, |w| {
        let mut npy = beatlab::facade::NpyWriter::new(w, &[n, columns.len()])?;
        let mut row = vec![0.0; columns.len()];
        for i in 0..n {
            for (r, c) in row.iter_mut().zip(columns) {
                *r = c[i];
            }
            npy.write(&row)?;
        }
        npy.finish()?;
        Ok(())
    })
    .with_context(|| format!("--shapes-out {}", path.display()))
}
