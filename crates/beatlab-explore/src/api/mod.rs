//! The JSON API: each route reads its body into the facade's options, runs
//! one analysis of the model (fixed at start, with the body's `set`
//! overrides) and answers with the result type the CLI's `--json` prints.
//!
//! Every body is a JSON object whose fields are listed per route; an
//! unknown field, a value of the wrong type or out of its bound is 400
//! naming the field (`set.c1`, `x`), a value the library refuses is 422
//! with the library's message (it names the field, the value and what is
//! allowed).

use crate::limits::Limits;
use crate::reply::Reply;
use beatlab::facade::Choice;
use beatlab::Study;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer};
use std::collections::BTreeMap;

pub mod frf;
pub mod map;
pub mod model;
pub mod modes;
pub mod simulate;
pub mod sweep;
pub mod toml;
pub mod tune;
pub mod update;

/// A refused request: its status and message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ApiError {
    /// 400 (the request), 422 (a value the library refuses), 503 (busy).
    pub status: u16,
    /// What was wrong, naming the field and value.
    pub message: String,
}

impl ApiError {
    /// A 400 refusal.
    pub fn bad(message: impl Into<String>) -> Self {
        Self {
            status: 400,
            message: message.into(),
        }
    }

    /// The library's refusal of `field`'s value, 422: its message with
    /// every cause ([`beatlab::Error::report`]: `input: unknown coordinate
    /// …`).
    pub fn library(field: &str, e: &beatlab::Error) -> Self {
        let report = e.report();
        Self {
            status: 422,
            message: if field.is_empty() {
                report
            } else {
                format!("{field}: {report}")
            },
        }
    }

    /// The error reply (a 503 says when to retry: `Retry-After: 1`).
    pub fn reply(&self) -> Reply {
        let reply = Reply::error(self.status, &self.message);
        if self.status == 503 {
            reply.with_header("Retry-After", "1".into())
        } else {
            reply
        }
    }
}

impl From<beatlab::Error> for ApiError {
    fn from(e: beatlab::Error) -> Self {
        Self::library("", &e)
    }
}

/// The result of a route.
pub type ApiResult = Result<Reply, ApiError>;

/// `body` as the request type `T` (an empty body is `{}`); the error names
/// the field (`set.c1: invalid type: …`).
///
/// # Errors
/// 400: the body is not JSON, or not of `T`'s shape.
pub fn parse<T: DeserializeOwned>(body: &[u8]) -> Result<T, ApiError> {
    let body = if body.iter().all(u8::is_ascii_whitespace) {
        b"{}".as_slice()
    } else {
        body
    };
    if body.iter().find(|b| !b.is_ascii_whitespace()) != Some(&b'{') {
        return Err(ApiError::bad(
            "the request body must be a JSON object ({\"set\": {..}, ..})",
        ));
    }
    let mut de = serde_json::Deserializer::from_slice(body);
    let value = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if matches!(path.as_str(), "." | "?" | "") {
            ApiError::bad(format!("the request body: {inner}"))
        } else {
            ApiError::bad(format!("{path}: {inner}"))
        }
    })?;
    de.end()
        .map_err(|e| ApiError::bad(format!("the request body: {e}")))?;
    Ok(value)
}

/// A value of `set`: a quantity as text (`"2500 N/m"`) or a number (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct SetValue(pub String);

impl<'de> Deserialize<'de> for SetValue {
    /// A string as it is; a number as its JSON text (`1500.5`, `2e3`), so
    /// that the library parses the digits sent (serde_json's own float
    /// parser may round the last bit differently).
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::Error;
        let raw = Box::<serde_json::value::RawValue>::deserialize(d)?;
        let text = raw.get();
        match text.as_bytes().first() {
            Some(b'"') => serde_json::from_str::<String>(text)
                .map(SetValue)
                .map_err(D::Error::custom),
            Some(b'-' | b'0'..=b'9') => Ok(SetValue(text.to_string())),
            _ => Err(D::Error::custom(format!(
                "{text} is not a quantity: give text (\"2500 N/m\") or a number (SI)"
            ))),
        }
    }
}

/// The `set` of a request: parameter name → value, applied in name order
/// (names are distinct, so the order does not change the model).
pub type Overrides = BTreeMap<String, SetValue>;

/// The model of a request: `base` with `set` applied, as `--set NAME=VALUE`.
///
/// # Errors
/// 400 for more than [`Limits::max_parameters`] entries; 422 naming
/// `set.NAME` for an override the library refuses (an unknown name, with
/// the closest one; a malformed quantity; a unit of the wrong dimension).
pub fn study_with(base: &Study, set: &Overrides, limits: &Limits) -> Result<Study, ApiError> {
    if set.len() > limits.max_parameters {
        return Err(ApiError::bad(format!(
            "set has {} entries: at most {}",
            set.len(),
            limits.max_parameters
        )));
    }
    let mut study = base.clone();
    for (name, SetValue(value)) in set {
        study
            .set(&format!("{name}={value}"))
            .map_err(|e| ApiError::library(&format!("set.{name}"), &e))?;
    }
    Ok(study)
}

/// The body of a route that takes only `set` (`/api/modes`,
/// `/api/model.toml`).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetOnly {
    /// The overrides; default none.
    #[serde(default)]
    pub set: Overrides,
}

/// The choice named `text` of field `field`.
///
/// # Errors
/// 400 naming the field, the value and every name allowed.
pub fn choice<C: Choice>(field: &str, text: &str) -> Result<C, ApiError> {
    C::from_name(text).ok_or_else(|| {
        ApiError::bad(format!(
            "{field} = \"{text}\": one of {}",
            C::names().join(", ")
        ))
    })
}

/// Refuses `count` above `max` for `field`.
///
/// # Errors
/// 400 naming the field, the count and the bound.
pub fn at_most(field: &str, count: usize, max: usize, what: &str) -> Result<(), ApiError> {
    if count > max {
        return Err(ApiError::bad(format!(
            "{field}: {count} {what} is too many: at most {max}"
        )));
    }
    Ok(())
}
