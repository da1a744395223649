//! [`Study::compare`]: the model's modes beside the identified ones.
//!
//! **Channels → coordinates** ([`ChannelMap`]): by default a channel whose
//! name is a coordinate's name is that coordinate (others are left out of
//! the MAC); an explicit map gives (channel, coordinate) pairs. The MAC
//! uses the mapped components only, in the channel order.
//!
//! **MAC** of the model's real shape φ (the undamped mode of M, K; for
//! classical damping exactly the damped mode's shape) and the identified
//! complex shape ψ, over the mapped components:
//!
//! ```text
//! MAC(φ, ψ) = |φᵀψ|² / ((φᵀφ)(ψᴴψ))        ∈ [0, 1], scale-invariant in both
//! ```
//!
//! **Pairing** (greedy): c_ij = (1 − MAC_ij) + |ln(f̂_j/f_i)| for model
//! mode i (undamped f_i) and identified mode j (undamped f̂_j = |λ|/2π);
//! the pair of smallest c is taken, its two modes removed, until one side
//! runs out (ties: the lower model mode, then the lower identified one).
//!
//! Side by side: the model's damped frequency and damping ratio where the
//! model is damped (its damped analysis; the undamped f and ζ = 0
//! otherwise), T_b as [`crate::facade::ModalResult::beat_period_s`] (damped
//! frequencies for a damped model) against the poles' and the envelope's
//! ([`crate::identify::beats`]), and the energy exchange of every mapped
//! pair of channels: the measured one with the model's D, against the
//! `transfer` target's τ of the model ([`crate::design::targets::transfer`]).
//!
//! # Errors
//! [`IdentifyError::NoIdentifiedMode`]; [`IdentifyError::UnmappedChannels`]
//! when no channel maps; [`IdentifyError::ChannelMapName`] for an explicit
//! map naming a channel or coordinate that does not exist; the model's
//! errors ([`Study::modes`]).

use super::super::IdentifyResult;
use crate::design::targets::{transfer, transfer_denominator, TransferModes};
use crate::error::{IdentifyError, Result};
use crate::facade::{ModalResult, ModesOptions, Study};
use crate::linalg::Complex64;
use serde::Serialize;

/// How the measurement's channels map to the model's coordinates.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum ChannelMap {
    /// A channel named as a coordinate is that coordinate (the default).
    #[default]
    ByName,
    /// (channel, coordinate) pairs; channels not listed are left out.
    Explicit(Vec<(String, String)>),
}

/// A channel and the coordinate it measures.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct MappedChannel {
    /// The channel's name.
    pub channel: String,
    /// Its index among the measurement's channels (the shapes' component).
    pub channel_index: usize,
    /// The coordinate's name.
    pub coordinate: String,
    /// Its index among the model's coordinates.
    pub coordinate_index: usize,
}

impl ChannelMap {
    /// The mapped channels of `channels` onto `coordinates` (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub fn resolve(
        &self,
        channels: &[String],
        coordinates: &[String],
    ) -> Result<Vec<MappedChannel>> {
        let find = |names: &[String], name: &str, kind: &'static str| {
            names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| IdentifyError::ChannelMapName {
                    kind,
                    name: name.to_string(),
                    allowed: names.join(", "),
                })
        };
        let pairs: Vec<(String, String)> = match self {
            Self::ByName => channels
                .iter()
                .filter(|c| coordinates.contains(c))
                .map(|c| (c.clone(), c.clone()))
                .collect(),
            Self::Explicit(p) => p.clone(),
        };
        let mapped = pairs
            .into_iter()
            .map(|(ch, co)| {
                Ok(MappedChannel {
                    channel_index: find(channels, &ch, "channel")?,
                    coordinate_index: find(coordinates, &co, "coordinate")?,
                    channel: ch,
                    coordinate: co,
                })
            })
            .collect::<std::result::Result<Vec<_>, IdentifyError>>()?;
        if mapped.is_empty() {
            return Err(IdentifyError::UnmappedChannels {
                channels: channels.join(", "),
                coordinates: coordinates.join(", "),
            }
            .into());
        }
        Ok(mapped)
    }
}

/// A model mode and the identified mode paired with it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModePair {
    /// The model's mode, 1-based.
    pub model_mode: usize,
    /// The identified mode, 1-based.
    pub identified_mode: usize,
    /// The model's undamped natural frequency, Hz.
    pub model_frequency_hz: f64,
    /// The model's damped frequency, Hz (= the undamped one when undamped).
    pub model_damped_frequency_hz: f64,
    /// The model's damping ratio (0 when undamped).
    pub model_damping_ratio: f64,
    /// The identified undamped frequency |λ|/2π, Hz.
    pub identified_frequency_hz: f64,
    /// The identified damped frequency, Hz.
    pub identified_damped_frequency_hz: f64,
    /// The identified damping ratio.
    pub identified_damping_ratio: f64,
    /// σ of the identified frequency, Hz.
    pub identified_frequency_sigma_hz: f64,
    /// f̂/f − 1 of the undamped frequencies.
    pub frequency_error_relative: f64,
    /// MAC of the two shapes over the mapped channels.
    pub mac: f64,
}

/// The measured energy exchange of a mapped pair against the model's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExchangeComparison {
    /// The source channel (its coordinate: `source_coordinate`).
    pub source: String,
    /// The source's coordinate.
    pub source_coordinate: String,
    /// The target channel.
    pub target: String,
    /// The target's coordinate.
    pub target_coordinate: String,
    /// τ read from the envelopes with the model's D.
    pub measured_fraction: f64,
    /// τ of the model (the `transfer` target's value).
    pub model_fraction: Option<f64>,
}

/// The result of [`Study::compare`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The model's name.
    pub model: String,
    /// The mapped channels.
    pub channels: Vec<MappedChannel>,
    /// The pairs, ascending in the model's mode.
    pub pairs: Vec<ModePair>,
    /// Model modes left unpaired, 1-based.
    pub unpaired_model_modes: Vec<usize>,
    /// Identified modes left unpaired, 1-based.
    pub unpaired_identified_modes: Vec<usize>,
    /// MAC[i][j] of model mode i + 1 and identified mode j + 1.
    pub mac: Vec<Vec<f64>>,
    /// The model's T_b, s.
    pub model_beat_period_s: Option<f64>,
    /// The poles' T_b, s.
    pub poles_beat_period_s: Option<f64>,
    /// The envelope's T_b, s.
    pub envelope_beat_period_s: Option<f64>,
    /// The energy exchange of every mapped pair the record measured.
    pub exchange: Vec<ExchangeComparison>,
}

/// MAC of a real shape and a complex one (module doc); 0 for a zero shape.
pub fn mac(phi: &[f64], psi: &[Complex64]) -> f64 {
    let cross: Complex64 = phi.iter().zip(psi).map(|(a, b)| b * *a).sum();
    let pp: f64 = phi.iter().map(|a| a * a).sum();
    let qq: f64 = psi.iter().map(|b| b.norm_sqr()).sum();
    let d = pp * qq;
    if d > 0.0 {
        cross.norm_sqr() / d
    } else {
        0.0
    }
}

/// The greedy pairing of the module doc: (model index, identified index), 0-based.
pub fn pair_modes(f_model: &[f64], f_id: &[f64], mac: &[Vec<f64>]) -> Vec<(usize, usize)> {
    let mut cost: Vec<(f64, usize, usize)> = Vec::new();
    for (i, fi) in f_model.iter().enumerate() {
        for (j, fj) in f_id.iter().enumerate() {
            let c = (1.0 - mac[i][j]) + (fj / fi).ln().abs();
            cost.push((if c.is_finite() { c } else { f64::INFINITY }, i, j));
        }
    }
    cost.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    let (mut used_i, mut used_j) = (vec![false; f_model.len()], vec![false; f_id.len()]);
    let mut out = Vec::new();
    for (_, i, j) in cost {
        if !used_i[i] && !used_j[j] {
            used_i[i] = true;
            used_j[j] = true;
            out.push((i, j));
        }
    }
    out.sort();
    out
}

/// The mapped components of a model shape.
fn restrict(shape: &[f64], mapped: &[MappedChannel]) -> Vec<f64> {
    mapped.iter().map(|m| shape[m.coordinate_index]).collect()
}

/// The mapped components of an identified shape.
pub(super) fn restrict_measured(shape: &[Complex64], mapped: &[MappedChannel]) -> Vec<Complex64> {
    mapped.iter().map(|m| shape[m.channel_index]).collect()
}

/// M as rows.
fn mass_rows(modal: &ModalResult) -> Option<Vec<Vec<f64>>> {
    let d = modal.dense()?;
    let n = modal.coordinates.len();
    Some(
        (0..n)
            .map(|r| (0..n).map(|c| d.mass_matrix[(r, c)]).collect())
            .collect(),
    )
}

impl Study {
    /// The model beside `identified`, channels mapped by name (module doc).
    ///
    /// # Errors
    /// As the module doc.
    pub fn compare(&self, identified: &IdentifyResult) -> Result<Comparison> {
        self.compare_with(identified, &ChannelMap::ByName)
    }

    /// [`Study::compare`] with the channel map `map`.
    ///
    /// # Errors
    /// As the module doc.
    pub fn compare_with(
        &self,
        identified: &IdentifyResult,
        map: &ChannelMap,
    ) -> Result<Comparison> {
        if identified.modes.is_empty() {
            return Err(IdentifyError::NoIdentifiedMode.into());
        }
        let modal = self.modes(&ModesOptions::default())?;
        let mapped = map.resolve(&identified.channels, &modal.coordinates)?;
        let f_model: Vec<f64> = modal.modes.iter().map(|m| m.frequency_hz).collect();
        let f_id: Vec<f64> = identified
            .modes
            .iter()
            .map(|m| m.undamped_frequency_hz)
            .collect();
        let model_shapes: Vec<Vec<f64>> = modal
            .modes
            .iter()
            .map(|m| restrict(&m.shape_mass_normalized, &mapped))
            .collect();
        let macs: Vec<Vec<f64>> = model_shapes
            .iter()
            .map(|phi| {
                identified
                    .modes
                    .iter()
                    .map(|m| mac(phi, &restrict_measured(&m.shape, &mapped)))
                    .collect()
            })
            .collect();
        let pairing = pair_modes(&f_model, &f_id, &macs);
        let damped: Vec<(f64, f64)> = damped_values(&modal);
        let pairs: Vec<ModePair> = pairing
            .iter()
            .map(|&(i, j)| {
                let m = &identified.modes[j];
                ModePair {
                    model_mode: modal.modes[i].index,
                    identified_mode: j + 1,
                    model_frequency_hz: f_model[i],
                    model_damped_frequency_hz: damped[i].0,
                    model_damping_ratio: damped[i].1,
                    identified_frequency_hz: m.undamped_frequency_hz,
                    identified_damped_frequency_hz: m.damped_frequency_hz,
                    identified_damping_ratio: m.damping_ratio,
                    identified_frequency_sigma_hz: m.uncertainty.frequency_hz,
                    frequency_error_relative: m.undamped_frequency_hz / f_model[i] - 1.0,
                    mac: macs[i][j],
                }
            })
            .collect();
        let unpaired = |count: usize, taken: &dyn Fn(usize) -> bool| -> Vec<usize> {
            (0..count).filter(|&k| !taken(k)).map(|k| k + 1).collect()
        };
        let beats = identified.beats.as_ref();
        Ok(Comparison {
            model: modal.model.clone(),
            unpaired_model_modes: unpaired(f_model.len(), &|k| pairing.iter().any(|p| p.0 == k)),
            unpaired_identified_modes: unpaired(f_id.len(), &|k| pairing.iter().any(|p| p.1 == k)),
            pairs,
            mac: macs,
            model_beat_period_s: modal.beat_period_s,
            poles_beat_period_s: beats.and_then(|b| b.poles.beat_period_s),
            envelope_beat_period_s: beats.and_then(|b| b.envelope.beat_period_s),
            exchange: exchange_comparison(&modal, identified, &mapped),
            channels: mapped,
        })
    }
}

/// (f_d, ζ) of each undamped mode: the damped analysis's numbered mode of
/// the same rank where the model is damped, (f, 0) otherwise.
fn damped_values(modal: &ModalResult) -> Vec<(f64, f64)> {
    let damped = modal.dense().and_then(|d| d.damped.as_ref());
    modal
        .modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            damped
                .and_then(|a| a.numbered().nth(i))
                .map_or((m.frequency_hz, 0.0), |d| {
                    (d.damped_frequency_hz, d.damping_ratio.unwrap_or(0.0))
                })
        })
        .collect()
}

/// The exchange of every mapped pair the record measured (module doc).
fn exchange_comparison(
    modal: &ModalResult,
    identified: &IdentifyResult,
    mapped: &[MappedChannel],
) -> Vec<ExchangeComparison> {
    let (Some(beats), Some(mass)) = (identified.beats.as_ref(), mass_rows(modal)) else {
        return Vec::new();
    };
    let omega: Vec<f64> = modal.modes.iter().map(|m| m.omega_rad_s).collect();
    let shapes: Vec<Vec<f64>> = modal
        .modes
        .iter()
        .map(|m| m.shape_mass_normalized.clone())
        .collect();
    let coordinate = |channel: &str| mapped.iter().find(|m| m.channel == channel);
    beats
        .exchange
        .pairs
        .iter()
        .filter_map(|e| {
            let (s, t) = (coordinate(&e.source)?, coordinate(&e.target)?);
            let (si, ti) = (s.coordinate_index, t.coordinate_index);
            let d = transfer_denominator(&mass, si, ti)?;
            let model = transfer(&TransferModes {
                omega: &omega,
                shapes: &shapes,
                mass: &mass,
                source: si,
                target: ti,
            });
            Some(ExchangeComparison {
                source: e.source.clone(),
                source_coordinate: s.coordinate.clone(),
                target: e.target.clone(),
                target_coordinate: t.coordinate.clone(),
                measured_fraction: e.squared_envelope_ratio / d,
                model_fraction: model.map(|x| x.value),
            })
        })
        .collect()
}
