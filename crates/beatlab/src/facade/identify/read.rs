//! [`Measurement::load`]: a record file → a [`Measurement`], checked; and
//! [`Measurement::from_samples`] for samples already in memory.
//!
//! The kind of file is recognised by its extension and header: `.npy` is a
//! time record (a rate is needed); a CSV whose header has a frequency
//! column (`f_hz`, `f_rad_s`, `f_rpm`, `f_cpm`) holds FRFs, any other CSV a
//! time record. The formats, the units convention and the checks are those
//! of [`crate::identify::record`].
//!
//! # Errors
//! [`crate::Error::Io`] for a file that cannot be read; the
//! [`crate::error::IdentifyError`] `Record*` variants, each naming the file,
//! the line (or sample) and column and what is allowed; a reading option
//! that does not fit the file ([`crate::error::IdentifyError::RecordOption`]:
//! `kind` for a time record, `rate_hz` or `units` for FRFs).

use super::Measurement;
use crate::error::{IdentifyError, Result};
use crate::frf::FrfKind;
use crate::identify::record::{frf, table, time, TimeRecord};
use std::path::Path;

pub use crate::identify::record::{ClipCheck, CLIP_RUN, SAMPLING_TOLERANCE};

/// How [`Measurement::load`] reads a file. Every field has a default
/// ([`Default`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReadOptions {
    /// The sampling rate, Hz: required for a `.npy` and a CSV without a `t`
    /// column; with a `t` column, the times must agree with it (within the
    /// sampling tolerance). Refused for FRFs. Default `None`.
    pub rate_hz: Option<f64>,
    /// What measured FRFs are. Refused for a time record. Default `None`:
    /// [`FrfKind::Receptance`].
    pub kind: Option<FrfKind>,
    /// The unit of every channel whose header gives none (all of a `.npy`'s),
    /// e.g. `"mm"`, `"m/s^2"`.
    /// Refused for FRFs. Default `None`: SI (m, m/s, m/s², or rad…).
    pub units: Option<String>,
    /// Whether clipped channels are refused. Default [`ClipCheck::Refuse`].
    pub clipping: ClipCheck,
}

/// A reading option that does not apply to `file`.
fn refused(file: &Path, option: &'static str, value: String, problem: &str) -> crate::Error {
    IdentifyError::RecordOption {
        file: file.to_path_buf(),
        option,
        value,
        problem: problem.to_string(),
    }
    .into()
}

impl Measurement {
    /// Reads and checks the record `path` (module docs).
    ///
    /// # Errors
    /// See the module documentation.
    pub fn load(path: impl AsRef<Path>, options: &ReadOptions) -> Result<Measurement> {
        let file = path.as_ref();
        let io = |source| crate::Error::Io {
            path: file.display().to_string(),
            source,
        };
        let reading = time::TimeReading {
            rate_hz: options.rate_hz,
            units: options.units.as_deref(),
            clipping: options.clipping,
        };
        let not_frf = |m: &Measurement| match (m, options.kind) {
            (Measurement::Time(_), Some(k)) => Err(refused(
                file,
                "kind",
                k.name().to_string(),
                "a kind (receptance, mobility, accelerance) is for FRFs, and this is a time record",
            )),
            _ => Ok(()),
        };
        let npy = file
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("npy"));
        if npy {
            let bytes = std::fs::read(file).map_err(io)?;
            let m = Measurement::Time(time::from_npy(file, &bytes, reading)?);
            not_frf(&m)?;
            return Ok(m);
        }
        let text = std::fs::read_to_string(file).map_err(io)?;
        let table = table::read(file, &text)?;
        if frf::is_frf_header(&table.header) {
            if let Some(r) = options.rate_hz {
                let why = "a sampling rate is for time records, and this file holds FRFs (it has a frequency column)";
                return Err(refused(file, "rate_hz", r.to_string(), why));
            }
            if let Some(u) = &options.units {
                let why = "a channel unit is for time records; FRF values are SI (m/N, m/(N·s), m/(N·s²) by the kind)";
                return Err(refused(file, "units", u.clone(), why));
            }
            let kind = options.kind.unwrap_or(FrfKind::Receptance);
            return Ok(Measurement::Frf(frf::from_csv(file, &table, kind)?));
        }
        let m = Measurement::Time(time::from_csv(file, &table, reading)?);
        not_frf(&m)?;
        Ok(m)
    }

    /// A time record of samples in memory, row-major (`data[k·p + j]`,
    /// p = `channels.len()`), SI, checked as a file's (finite, not clipped
    /// unless `clipping` allows it); `source` names it in messages.
    ///
    /// # Errors
    /// The `Record*` variants of [`crate::error::IdentifyError`] (empty, not
    /// whole rows, a rate not > 0, non-finite, clipped).
    pub fn from_samples(
        source: &str,
        data: Vec<f64>,
        channels: Vec<String>,
        rate_hz: f64,
        clipping: ClipCheck,
    ) -> Result<Measurement> {
        let record: TimeRecord =
            time::from_samples(Path::new(source), data, channels, rate_hz, clipping)?;
        Ok(Measurement::Time(record))
    }
}
