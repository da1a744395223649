//! `POST /api/model.toml` `{"set": {..}}` → the model as TOML (a download,
//! `Content-Disposition: attachment`): the model's own text (its file, read
//! once at start, or a preset's shipped file) with every parameter whose
//! value differs from the text's written into its `[parameters]` table
//! (`beatlab::facade::model_text`, as `tune --write-model` does);
//! comments, elements and order kept byte for byte.

use super::{parse, study_with, ApiError, ApiResult, SetOnly};
use crate::limits::Limits;
use crate::reply::{content_type, Reply};
use beatlab::facade::{model_source_text, model_text};
use beatlab::Study;
use std::path::PathBuf;

/// The model's text and the folder its relative paths start from.
#[derive(Debug, Clone)]
pub struct SourceText {
    /// The TOML text.
    pub text: String,
    /// The model file's folder (`None` for a preset).
    pub base: Option<PathBuf>,
}

/// The text of `source` (a preset's shipped file unless a file of that
/// name exists, else the file's), `None` when it cannot be read (the
/// route then says so).
pub fn source_text(source: &str) -> Option<SourceText> {
    let (text, base) = model_source_text(source).ok()?;
    Some(SourceText { text, base })
}

/// The answer of `POST /api/model.toml`.
///
/// # Errors
/// The body's (400), the overrides' and the writer's (422); 404 for a
/// model whose text could not be read at start.
pub fn answer(
    base: &Study,
    source: Option<&SourceText>,
    body: &[u8],
    limits: &Limits,
) -> ApiResult {
    let request: SetOnly = parse(body)?;
    let study = study_with(base, &request.set, limits)?;
    let Some(source) = source else {
        return Err(ApiError {
            status: 404,
            message: "the model's text could not be read at start: no TOML to export".into(),
        });
    };
    let name = study.model().name();
    let text = model_text(&source.text, source.base.as_deref(), study.model())
        .map_err(|e| ApiError::library("model.toml", &e))?;
    let file: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    Ok(
        Reply::ok(content_type::TOML, text.into_bytes()).with_header(
            "Content-Disposition",
            format!("attachment; filename=\"{file}.toml\""),
        ),
    )
}
