//! `beatlab identify RECORD`: args → the record ([`Measurement::load`]) and
//! [`IdentifyOptions`] → [`identify`] (and, with `--model`, the comparison
//! and the update) → text or `--json`, `--out DIR` (figures, CSVs,
//! summary.json) and `--write-model`, every file committed together and
//! none on an error.

use crate::cli::IdentifyArgs;
use crate::output::{commit_all, AtomicFile};
use anyhow::Result;
use beatlab::facade::{
    identify, ClipCheck, Comparison, IdentifyResult, Measurement, ReadOptions, UpdateResult,
};
use serde::Serialize;
use std::io::Write;

mod files;
mod model;
mod render;
mod spec;

/// What `--json` prints and summary.json holds: the identification's
/// fields, then `comparison` and `update` when `--model` and `--vary` asked
/// for them.
#[derive(Serialize)]
struct Report<'a> {
    #[serde(flatten)]
    identified: &'a IdentifyResult,
    #[serde(skip_serializing_if = "Option::is_none")]
    comparison: Option<&'a Comparison>,
    #[serde(skip_serializing_if = "Option::is_none")]
    update: Option<&'a UpdateResult>,
}

/// The record of `args` (the reader names the file, line and column of
/// what it cannot read).
fn load(args: &IdentifyArgs) -> Result<Measurement> {
    let options = ReadOptions {
        rate_hz: spec::rate(args)?,
        kind: args.kind,
        units: args.units.clone(),
        clipping: if args.allow_clipped {
            ClipCheck::Allow
        } else {
            ClipCheck::Refuse
        },
    };
    Measurement::load(&args.record, &options).map_err(spec::named)
}

pub fn run(args: &IdentifyArgs) -> Result<()> {
    let options = spec::options(args)?;
    let measurement = load(args)?;
    let result = identify(&measurement, &options).map_err(spec::named)?;
    let against = model::against_model(args, &result)?;
    let report = Report {
        identified: &result,
        comparison: against.as_ref().map(|a| &a.comparison),
        update: against.as_ref().and_then(|a| a.update.as_ref()),
    };
    let json = serde_json::to_string_pretty(&report)?;
    let mut out: Vec<AtomicFile> = Vec::new();
    if let Some(dir) = &args.out {
        let band = options
            .band_hz
            .unwrap_or_else(|| spec::whole_band(&measurement));
        // The file's name, not its path: a figure does not depend on where
        // the record lives (and a title's font is fitted to its length).
        let record = args
            .record
            .file_name()
            .unwrap_or(args.record.as_os_str())
            .to_string_lossy()
            .into_owned();
        let parts = files::Parts {
            record: &record,
            measurement: &measurement,
            result: &result,
            comparison: report.comparison,
            band,
            json: &json,
        };
        out.extend(files::write_dir(dir, &parts)?);
    }
    let model_file = model::updated_model_file(args, against.as_ref())?;
    let written = model_file.as_ref().map(|f| f.path().display().to_string());
    out.extend(model_file);
    let count = out.len();
    commit_all(out)?;
    if args.json {
        println!("{json}");
    } else {
        let mut text = String::new();
        render::modes(&mut text, &spec::source(args, &measurement), &result);
        if let Some(b) = &result.beats {
            render::beats(&mut text, b);
        }
        if let Some(a) = &against {
            render::comparison(&mut text, &a.comparison);
            if let Some(u) = &a.update {
                render::update(&mut text, u, written.as_deref());
            }
        }
        print!("{text}");
        if let Some(dir) = &args.out {
            let own = count - usize::from(written.is_some());
            println!("\nwrote {own} files to {}", dir.display());
        }
    }
    std::io::stdout().flush()?;
    Ok(())
}
