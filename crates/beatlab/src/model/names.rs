//! The names of a model: the section and key words of the file format for
//! each element kind, and the rule for coordinate and parameter names.

use super::ElementKind;
use crate::error::{ModelError, Result};
use crate::expr::RESERVED;

pub(crate) fn kind_section(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "[[inertia]]",
        ElementKind::Spring => "[[spring]]",
    }
}

pub(crate) fn map_key(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "velocity",
        ElementKind::Spring => "stretch",
    }
}

pub(crate) fn matrix_key(kind: ElementKind) -> &'static str {
    match kind {
        ElementKind::Inertia => "mass_matrix",
        ElementKind::Spring => "stiffness_matrix",
    }
}

/// Names are identifiers (letter or `_` first, then letters, digits, `_`),
/// and not one of the expression language's reserved words.
pub(super) fn check_name(kind: &'static str, name: &str) -> Result<()> {
    let mut chars = name.chars();
    let ok_first = chars.next().is_some_and(|c| c.is_alphabetic() || c == '_');
    if !ok_first || !chars.all(|c| c.is_alphanumeric() || c == '_') {
        return Err(ModelError::InvalidName {
            kind,
            name: name.to_string(),
            reason: "names start with a letter or '_' and contain only letters, digits and '_'"
                .into(),
        }
        .into());
    }
    if RESERVED.contains(&name) {
        return Err(ModelError::InvalidName {
            kind,
            name: name.to_string(),
            reason: format!("it is reserved ({})", RESERVED.join(", ")),
        }
        .into());
    }
    Ok(())
}
