//! `--model MODEL [--set …] [--vary NAME=LO:HI … [--write-model FILE]]`:
//! the identified modes against the model ([`Study::compare`]) and the
//! model updated to them ([`Study::update`]), its text written by
//! `--write-model` as an [`AtomicFile`] committed with the run's others.

use crate::cli::{IdentifyArgs, ModelArgs};
use crate::commands::load_study;
use crate::commands::tune::model_file::model_source;
use crate::output::AtomicFile;
use anyhow::{Context, Result};
use beatlab::facade::{
    ChannelMap, Comparison, IdentifyResult, ModelSource, UpdateOptions, UpdateResult,
};
use std::io::Write;

/// What `--model` computed.
pub struct AgainstModel {
    pub comparison: Comparison,
    pub update: Option<UpdateResult>,
}

/// The comparison, and the update when `--vary` is given; `None` without
/// `--model`.
pub fn against_model(args: &IdentifyArgs, r: &IdentifyResult) -> Result<Option<AgainstModel>> {
    let Some(model) = &args.model else {
        return Ok(None);
    };
    let study = load_study(&ModelArgs {
        model: model.clone(),
        set: args.set.clone(),
    })?;
    let channels = channel_map(&args.channel_map)?;
    let comparison = study
        .compare_with(r, &channels)
        .map_err(|e| anyhow::Error::new(e).context(flag(args)))?;
    let update = if args.vary.is_empty() {
        None
    } else {
        let source = match &args.write_model {
            Some(_) => {
                let (text, base) = model_source(model)?;
                Some(ModelSource { text, base })
            }
            None => None,
        };
        let options = UpdateOptions {
            vary: args.vary.clone(),
            channels,
            source,
            ..UpdateOptions::default()
        };
        Some(study.update(r, &options).map_err(named)?)
    };
    Ok(Some(AgainstModel { comparison, update }))
}

/// `--channel-map CH=COORD,...` (empty: by name).
fn channel_map(pairs: &[String]) -> Result<ChannelMap> {
    if pairs.is_empty() {
        return Ok(ChannelMap::ByName);
    }
    let pairs = pairs
        .iter()
        .map(|p| match p.split_once('=') {
            Some((c, q)) if !c.trim().is_empty() && !q.trim().is_empty() => {
                Ok((c.trim().to_string(), q.trim().to_string()))
            }
            _ => anyhow::bail!("--channel-map = \"{p}\": expected CHANNEL=COORD, e.g. acc1=x1"),
        })
        .collect::<Result<_>>()?;
    Ok(ChannelMap::Explicit(pairs))
}

/// The option a comparison's error is about.
fn flag(args: &IdentifyArgs) -> &'static str {
    if args.channel_map.is_empty() {
        "--model"
    } else {
        "--channel-map"
    }
}

/// `--write-model`'s file (None without the option).
pub fn updated_model_file(
    args: &IdentifyArgs,
    m: Option<&AgainstModel>,
) -> Result<Option<AtomicFile>> {
    let (Some(path), Some(text)) = (
        &args.write_model,
        m.and_then(|m| m.update.as_ref())
            .and_then(|u| u.model_text.as_ref()),
    ) else {
        return Ok(None);
    };
    let mut f = AtomicFile::create(path).context("--write-model")?;
    f.writer().write_all(text.as_bytes())?;
    Ok(Some(f))
}

/// The library's option names as the CLI's flags (`vary` → `--vary`).
fn named(e: beatlab::Error) -> anyhow::Error {
    match e {
        beatlab::Error::Options(beatlab::error::OptionError::Invalid {
            option: "vary",
            cause,
        }) => anyhow::Error::new(*cause).context("--vary"),
        e => anyhow::Error::new(e),
    }
}
