//! Built-in models.
//!
//! `paper` is built here in code, independently of `models/paper.toml`, so
//! that a test comparing the two checks both the file format and the
//! assembly. The other presets are the shipped files, embedded at compile
//! time; each has a closed-form answer (see the file headers).

use super::{ElementKind::Inertia, ElementKind::Spring, Model};

use crate::error::{ModelError, Result, Suggestion};

/// Preset names.
pub const PRESETS: &[&str] = &["paper", "chain", "pendulums", "free-pair"];

/// Whether the model argument `spec` names a file rather than a preset:
/// it ends in `.toml`, or it is an existing file, or it exists and is not
/// a preset's name. So a folder that happens to be called `paper` (or
/// `chain`, …) in the working directory does not shadow the preset, while
/// a model *file* of that name is read as the user asked.
pub fn names_a_file(spec: &str) -> bool {
    let path = std::path::Path::new(spec);
    spec.ends_with(".toml") || path.is_file() || (path.exists() && !PRESETS.contains(&spec))
}

/// The TOML text of the model argument `spec` and the folder its relative
/// paths start from (`None` for a preset): the preset's shipped file, or
/// the file's text, as [`names_a_file`] decides.
///
/// # Errors
/// The file cannot be read, or is not a regular file (a FIFO or a device:
/// refused before it is opened, as [`super::Model::from_path`] does).
pub fn model_source_text(spec: &str) -> std::io::Result<(String, Option<std::path::PathBuf>)> {
    match preset_source(spec) {
        Some(text) if !names_a_file(spec) => Ok((text.to_string(), None)),
        _ => {
            let path = std::path::Path::new(spec);
            let text = super::input_file::read_regular_to_string(path)?;
            Ok((text, path.parent().map(std::path::Path::to_path_buf)))
        }
    }
}

/// A built-in model by name.
///
/// # Errors
/// [`ModelError::UnknownPreset`] with the closest preset name.
pub fn preset(name: &str) -> Result<Model> {
    match name {
        "paper" => paper(),
        "chain" => super::file::parse(include_str!("../../../../models/chain.toml"), name, None),
        "pendulums" => super::file::parse(
            include_str!("../../../../models/pendulums.toml"),
            name,
            None,
        ),
        "free-pair" => super::file::parse(
            include_str!("../../../../models/free-pair.toml"),
            name,
            None,
        ),
        _ => Err(ModelError::UnknownPreset {
            name: name.to_string(),
            suggestion: Suggestion::closest(name, PRESETS.iter().copied()),
            allowed: PRESETS.join(", "),
        }
        .into()),
    }
}

/// The TOML text of a preset as a complete model file (for `paper` the
/// shipped `models/paper.toml`, which a test compares with the preset built
/// in code); `None` for a name that is not a preset.
pub fn preset_source(name: &str) -> Option<&'static str> {
    match name {
        "paper" => Some(include_str!("../../../../models/paper.toml")),
        "chain" => Some(include_str!("../../../../models/chain.toml")),
        "pendulums" => Some(include_str!("../../../../models/pendulums.toml")),
        "free-pair" => Some(include_str!("../../../../models/free-pair.toml")),
        _ => None,
    }
}

/// The paper's system: m1 = 2 kg, m2 = 3 kg, m3 = 8 kg, R = 0.4 m,
/// c1 = 2000 N/m, c2 = 4000 N/m, c3 = 3000 N/m; m3 translates with
/// ẋ1 + ẋ2/2 and rolls with (ẋ1 + ẋ2/2)/R, inertia m3R²/2; c3 stretches by
/// x1 + x2/2 (Eqs. 1 and 3).
fn paper() -> Result<Model> {
    Model::new("paper", &["x1", "x2"])?
        .with_description(
            "masses m1, m2 and a rolling rigid body m3 (radius R) coupled by springs c1, c2, c3",
        )
        .with_parameter("m1", "2 kg")?
        .with_parameter("m2", "3 kg")?
        .with_parameter("m3", "8 kg")?
        .with_parameter("R", "0.4 m")?
        .with_parameter("c1", "20 N/cm")?
        .with_parameter("c2", "40 N/cm")?
        .with_parameter("c3", "30 N/cm")?
        .with_element(Inertia, "\"m1\"", "m1", &[("x1", "1")])?
        .with_element(Inertia, "\"m2\"", "m2", &[("x2", "1")])?
        .with_element(
            Inertia,
            "\"m3 translation\"",
            "m3",
            &[("x1", "1"), ("x2", "1/2")],
        )?
        .with_element(
            Inertia,
            "\"m3 rotation\"",
            "m3*R^2/2",
            &[("x1", "1/R"), ("x2", "1/(2*R)")],
        )?
        .with_element(Spring, "\"c1\"", "c1", &[("x1", "1")])?
        .with_element(Spring, "\"c2\"", "c2", &[("x2", "1")])?
        .with_element(Spring, "\"c3\"", "c3", &[("x1", "1"), ("x2", "1/2")])
}
