//! The text of `beatlab identify`: what was read and fitted, the physical
//! modes (f, f_d, ζ, MPC, σ, stable orders), their shapes, and the parts
//! the run computed beyond them (beats, comparison, update) — all from the
//! facade's result structs, nothing recomputed here.

use crate::format::g;
use beatlab::facade::{
    Agreement, BeatReport, Choice, Comparison, ExchangeState, IdentifiedMode, IdentifyResult,
    UpdateResult,
};
use std::fmt::Write;

/// What the run read: the record's file, its channel names, how many
/// samples (or lines) at what rate (or over what band).
pub struct Source<'a> {
    pub file: String,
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
    sigma_sources(s, &r.modes);
    shapes(s, src.channels, &r.modes);
}

/// Where the σ columns come from: one line when every mode shares its
/// source, else one line per source naming its modes.
fn sigma_sources(s: &mut dyn Write, modes: &[IdentifiedMode]) {
    use beatlab::facade::UncertaintySource as U;
    let describe = |u: U| {
        match u {
        U::Variance => "a first-order variance estimate of the fit",
        U::Blocks => {
            "the record's delete-a-block jackknife and the spread across the stable orders"
        }
        U::AcrossOrders => {
            "the spread across the stable orders (a record too short for the block variance: optimistic)"
        }
    }
    };
    let mut sources: Vec<U> = modes.iter().map(|m| m.uncertainty.source).collect();
    sources.dedup();
    if sources.len() <= 1 {
        if let Some(u) = sources.first() {
            let _ = writeln!(s, "  σ from {}", describe(*u));
        }
        return;
    }
    for u in [U::Variance, U::Blocks, U::AcrossOrders] {
        let of: Vec<String> = (1..=modes.len())
            .filter(|&i| modes[i - 1].uncertainty.source == u)
            .map(|i| i.to_string())
            .collect();
        if !of.is_empty() {
            let _ = writeln!(s, "  σ of mode {} from {}", of.join(", "), describe(u));
        }
    }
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
                    g(z.im.atan2(z.re).to_degrees() + 0.0, 4)
                )
            })
            .collect();
        let _ = writeln!(s, "  φ{} = {}", i + 1, parts.join(", "));
    }
}

/// A time in s with 6 digits, `—` when absent.
fn seconds(v: Option<f64>) -> String {
    v.map_or_else(|| "—".to_string(), |t| format!("{} s", g(t, 6)))
}

/// The beat period from the poles and from the envelope, and the exchange.
pub fn beats(s: &mut dyn Write, b: &BeatReport) {
    let p = &b.poles;
    let _ = writeln!(s, "\nbeat period T_b = 1/|f_d,2 − f_d,1|");
    let _ = writeln!(
        s,
        "  from the poles (modes {}–{}): |Δf_d| = {} Hz, T_b = {}{}",
        p.modes[0],
        p.modes[1],
        g(p.frequency_difference_hz, 6),
        seconds(p.beat_period_s),
        p.beat_period_sigma_s
            .map_or_else(String::new, |s| format!(" ± {} s (1σ)", g(s, 2)))
    );
    let e = &b.envelope;
    let channel = e.channel.and_then(|j| e.channels.get(j));
    match (channel, e.beat_period_s) {
        (Some(c), Some(t)) => {
            let _ = writeln!(
                s,
                "  from the Hilbert envelope of {}: T_b = {} s, resolution {} ({})",
                c.channel,
                g(t, 6),
                seconds(e.beat_period_resolution_s),
                match b.agreement {
                    Agreement::Within => "agrees with the poles",
                    Agreement::Outside =>
                        "does NOT agree with the poles: the modulation is not only the two lowest modes'",
                    Agreement::NotCompared => "not compared",
                }
            );
        }
        _ => {
            let _ = writeln!(
                s,
                "  from the Hilbert envelope: none (the record holds fewer than two beats, Δf = {} Hz)",
                g(e.frequency_resolution_hz, 4)
            );
        }
    }
    let x = &b.exchange;
    match (x.state, &x.largest) {
        (ExchangeState::Measured, Some(l)) => {
            let _ = writeln!(
                s,
                "  exchange without a model (amplitudes, not energy fractions): largest {1} → {0}: (a_{0}/a_{1})² = {2} at {3} s after t₀ = {4} s; {1} loses {5} of its a² within the beat",
                l.target,
                l.source,
                g(l.squared_envelope_ratio, 4),
                g(l.time_s, 4),
                g(l.start_s, 4),
                g(l.source_drop, 4)
            );
        }
        (ExchangeState::TooShort, _) => {
            let _ = writeln!(
                s,
                "  energy exchange: not read (the record holds fewer than three beat periods)"
            );
        }
        _ => {}
    }
}

/// The identified modes against the model's.
pub fn comparison(s: &mut dyn Write, c: &Comparison) {
    let map: Vec<String> = c
        .channels
        .iter()
        .map(|m| format!("{} → {}", m.channel, m.coordinate))
        .collect();
    let _ = writeln!(
        s,
        "\ncomparison with model {} (channels {})",
        c.model,
        map.join(", ")
    );
    let _ = writeln!(
        s,
        "  model mode  identified  f model (Hz)  f identified (Hz)  error (%)  ζ identified    MAC"
    );
    for p in &c.pairs {
        let _ = writeln!(
            s,
            "  {:>10}  {:>10}  {:>12}  {:>17}  {:>9}  {:>12}  {:>5}",
            p.model_mode,
            p.identified_mode,
            g(p.model_frequency_hz, 7),
            g(p.identified_frequency_hz, 7),
            g(100.0 * p.frequency_error_relative, 3),
            g(p.identified_damping_ratio, 3),
            g(p.mac, 4)
        );
    }
    let list = |v: &[usize]| {
        v.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    };
    if !c.unpaired_model_modes.is_empty() {
        let _ = writeln!(
            s,
            "  model modes not identified: {}",
            list(&c.unpaired_model_modes)
        );
    }
    if !c.unpaired_identified_modes.is_empty() {
        let _ = writeln!(
            s,
            "  identified modes not in the model: {}",
            list(&c.unpaired_identified_modes)
        );
    }
    let _ = writeln!(
        s,
        "  T_b: model {}, poles {}, envelope {}",
        seconds(c.model_beat_period_s),
        seconds(c.poles_beat_period_s),
        seconds(c.envelope_beat_period_s)
    );
    for x in &c.exchange {
        let _ = writeln!(
            s,
            "  energy exchange {} → {} ({} → {}): τ measured {}, model {}",
            x.source,
            x.target,
            x.source_coordinate,
            x.target_coordinate,
            g(x.measured_fraction, 4),
            x.model_fraction
                .map_or_else(|| "—".to_string(), |t| g(t, 4))
        );
    }
}

/// The updated parameters with their 95 % intervals, the residuals.
pub fn update(s: &mut dyn Write, u: &UpdateResult, written: Option<&str>) {
    let _ = writeln!(
        s,
        "\nupdated model {} (95 % confidence intervals from the identified σ)",
        u.model
    );
    for p in &u.parameters {
        let interval = match (p.interval_95_si, p.at_bound) {
            (_, Some(bound)) => format!("at its {bound} bound, no interval"),
            (Some([lo, hi]), None) => format!(
                "95 %: [{}, {}], σ = {}",
                g(lo, 6),
                g(hi, 6),
                p.sigma_si.map_or_else(|| "—".to_string(), |v| g(v, 3))
            ),
            (None, None) => "no interval (the modes do not determine it)".to_string(),
        };
        let _ = writeln!(
            s,
            "  {} = {} (was {}), {interval}",
            p.parameter,
            g(p.updated_si, 9),
            g(p.start_si, 9)
        );
    }
    let _ = writeln!(
        s,
        "  χ² {} before, {} after ({} degrees of freedom); {} start{}, {} evaluations, stopped: {}",
        g(u.before.chi_square, 4),
        g(u.after.chi_square, 4),
        u.degrees_of_freedom,
        u.starts,
        if u.starts == 1 { "" } else { "s" },
        u.evaluations,
        serde_json::to_value(u.stop)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    );
    for m in &u.after.modes {
        let _ = writeln!(
            s,
            "  mode {}: f = {} Hz (identified {} Hz), (f − f̂)/σ = {}, MAC {}",
            m.model_mode,
            g(m.model_frequency_hz, 7),
            g(m.identified_frequency_hz, 7),
            g(m.normalized_residual, 3),
            g(m.mac, 4)
        );
    }
    if let Some(path) = written {
        let _ = writeln!(s, "  wrote the updated model to {path}");
    }
}
