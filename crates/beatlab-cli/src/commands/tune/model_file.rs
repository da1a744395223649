//! `--write-model FILE.toml`, for every tune mode: the model's own text
//! (its file, or a preset's shipped file) with the tuned and `--set`
//! values written into its `[parameters]` table
//! (`beatlab::facade::model_text`), as an [`AtomicFile`] the mode
//! commits with its other files, so that a refused run writes nothing.

use crate::cli::TuneArgs;
use crate::output::AtomicFile;
use anyhow::Context;
use beatlab::facade::{model_source_text, model_text, Study};
use std::io::Write;
use std::path::PathBuf;

/// The text of the model `source` (its file, or a preset's shipped file)
/// and the folder its matrix files are read from (`None` for a preset).
///
/// # Errors
/// The model file cannot be read.
pub fn model_source(source: &str) -> anyhow::Result<(String, Option<PathBuf>)> {
    model_source_text(source).with_context(|| format!("--write-model: cannot read {source}"))
}

/// The tuned model file of `args.write_model` (None without the option):
/// `study`'s model (with its `--set` overrides) with `tuned` (name, SI)
/// replacing the varied values; every parameter whose value differs from
/// the file's is written.
///
/// # Errors
/// The model file cannot be read; a parameter cannot be written (not on one
/// line of `[parameters]`); the output cannot be created.
pub fn tuned_model_file(
    args: &TuneArgs,
    study: &Study,
    tuned: &[(String, f64)],
) -> anyhow::Result<Option<AtomicFile>> {
    let Some(out) = &args.write_model else {
        return Ok(None);
    };
    let (text, base) = model_source(&args.model.model)?;
    let mut model = study.model().clone();
    for (name, value) in tuned {
        model.set_parameter(name, *value)?;
    }
    let written = model_text(&text, base.as_deref(), &model).context("--write-model")?;
    let mut file = AtomicFile::create(out)?;
    file.writer().write_all(written.as_bytes())?;
    Ok(Some(file))
}
