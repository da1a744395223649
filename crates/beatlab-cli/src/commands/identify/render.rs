//! The text of `beatlab identify`: what was read and fitted, the physical
//! modes (f, f_d, ζ, MPC, σ, stable orders), their shapes, and the parts
//! the run computed beyond them (beats, comparison, update) — all from the
//! facade's result structs, nothing recomputed here.

use crate::format::g;
use beatlab::facade::{Choice, IdentifiedMode, IdentifyResult};
use std::fmt::Write;

/// What the run read: the record's file, its channel names, how many
/// samples (or lines) at what rate (or over what band).
pub struct Source<'a> {
    pub file: &'a str,
    pub channels: &'a [String],
    /// e.g. "10000 samples at 1000 Hz" or "400 lines 0.5–40 Hz, receptance".
    pub extent: String,
}

/// The header and the modes.
pub fn modes(s: &mut dyn Write, src: &Source<'_>, r: &IdentifyResult) {
    let orders = &r.diagram.orders;
    let (lo, hi) = (
        orders.first().map_or(0, |o| o.order),
        orders.last().map_or(0, |o| o.order),
    );
    let _ = writeln!(
        s,
        "identify {}: {} channel{} ({}), {}",
        src.file,
        src.channels.len(),
        if src.channels.len() == 1 { "" } else { "s" },
        src.channels.join(", "),
        src.extent
    );
    let _ = writeln!(
        s,
        "  method {} ({}), {} orders {lo}–{hi}",
        r.method.name(),
        r.method.describe(),
        orders.len()
    );
    let _ = writeln!(
        s,
        "\nphysical modes (stable in frequency, damping and shape; σ: one standard deviation)"
    );
    let _ = writeln!(
        s,
        "  mode        f (Hz)      f_d (Hz)           ζ      MPC    σ_f (Hz)         σ_ζ  stable orders"
    );
    for (i, m) in r.modes.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {:>4}  {:>12}  {:>12}  {:>10}  {:>7}  {:>10}  {:>10}  {:>5} of {}",
            i + 1,
            g(m.undamped_frequency_hz, 9),
            g(m.damped_frequency_hz, 9),
            g(m.damping_ratio, 4),
            g(m.mpc, 4),
            g(m.uncertainty.frequency_hz, 3),
            g(m.uncertainty.damping_ratio, 3),
            m.stable_orders,
            orders.len()
        );
    }
    let _ = writeln!(
        s,
        "  σ from {}",
        match r.modes.first().map(|m| m.uncertainty.source) {
            Some(beatlab::facade::UncertaintySource::Variance) =>
                "a first-order variance estimate of the fit",
            _ => "the spread across the stable orders",
        }
    );
    shapes(s, src.channels, &r.modes);
}

/// Each mode's complex shape as |φ|∠phase per channel (largest 1∠0°).
fn shapes(s: &mut dyn Write, channels: &[String], modes: &[IdentifiedMode]) {
    if modes.iter().all(|m| m.shape.is_empty()) {
        return;
    }
    let _ = writeln!(s, "\nshapes |φ|∠phase (largest component 1∠0°)");
    for (i, m) in modes.iter().enumerate() {
        let parts: Vec<String> = channels
            .iter()
            .zip(&m.shape)
            .map(|(c, z)| {
                format!(
                    "{c} {}∠{}°",
                    g(z.norm(), 4),
                    g(z.im.atan2(z.re).to_degrees(), 4)
                )
            })
            .collect();
        let _ = writeln!(s, "  φ{} = {}", i + 1, parts.join(", "));
    }
}
