//! The damped modes of `beatlab modes` for a damped model: λ, ζ, f_d, δ, Q
//! and the complex shapes (those in a summary only for the listed modes,
//! without shapes), the damped beat period and the damped residual; f_d in
//! Hz, or in the rpm or cpm of `--units`.

use super::extent::{each_listed, Extent, Items};
use crate::format::{g, opt};
use beatlab::facade::{AngleCount, DampedAnalysis, FrequencyUnit};
use std::fmt::Write;

/// The damped modes of a damped model.
pub fn render(s: &mut dyn Write, d: &DampedAnalysis, (extent, f_unit): (Extent, FrequencyUnit)) {
    let _ = writeln!(
        s,
        "\ndamping: {} (commutator ‖CM⁻¹K − KM⁻¹C‖/‖CM⁻¹K‖ = {})",
        d.class.name(),
        g(d.checks.commutator, 3)
    );
    let _ = writeln!(s, "damped modes (λ²M + λC + K)φ = 0, λ = −ζωₙ ± iω_d");
    let _ = writeln!(
        s,
        "  {:>4}  {:>28}  {:>10}  {:>12}  {:>10}  {:>10}",
        "mode",
        "λ (1/s)",
        "ζ",
        format!("f_d ({f_unit})"),
        "δ",
        "Q"
    );
    each_listed(s, extent, Items::Modes, d.modes.len(), |s, i| {
        let m = &d.modes[i];
        let [re, im] = m.eigenvalue_complex;
        let lambda = match m.real_poles {
            Some([a, b]) => format!("{}, {} (real)", g(a, 8), g(b, 8)),
            None if im == 0.0 => format!("{} (real)", g(re, 10)),
            None => format!("{} ± {}i", g(re, 8), g(im, 9)),
        };
        let _ = writeln!(
            s,
            "  {:>4}  {:>28}  {:>10}  {:>12}  {:>10}  {:>10}",
            m.index,
            lambda,
            opt(m.damping_ratio, 6, "—"),
            g(f_unit.convert(m.damped_frequency_hz, AngleCount::Turns), 9),
            opt(m.log_decrement, 6, "—"),
            opt(m.quality_factor, 6, "∞")
        );
        if let (Some(shape), Extent::Every) = (&m.shape_complex, extent) {
            let parts: Vec<String> = shape
                .iter()
                .map(|[a, b]| {
                    format!(
                        "{} {} {}i",
                        g(*a, 6),
                        if *b < 0.0 { "−" } else { "+" },
                        g(b.abs(), 6)
                    )
                })
                .collect();
            let _ = writeln!(s, "        complex shape [{}]", parts.join(", "));
        }
    });
    let _ = writeln!(
        s,
        "  damped beat period T_b = 2π/|ω_d2 − ω_d1| = {}",
        d.beat_period_s
            .map_or("— (fewer than two oscillating modes)".into(), |t| format!(
                "{} s",
                g(t, 9)
            ))
    );
    // More than two oscillating modes: every adjacent pair's damped beat,
    // as the undamped part lists every pair's.
    let oscillating: Vec<_> = d
        .modes
        .iter()
        .filter(|m| m.real_poles.is_none() && m.damped_frequency_hz > 0.0)
        .collect();
    if oscillating.len() > 2 {
        for w in oscillating.windows(2) {
            let df = (w[1].damped_frequency_hz - w[0].damped_frequency_hz).abs();
            let tb = if df > 0.0 {
                format!("{} s", g(1.0 / df, 9))
            } else {
                "∞ (equal damped frequencies)".to_string()
            };
            let _ = writeln!(
                s,
                "    damped modes {}–{}: T_b = {tb}",
                w[0].index, w[1].index
            );
        }
    }
    let _ = writeln!(
        s,
        "  damped residual max ‖(λ²M + λC + K)φ‖/((|λ|²‖M‖ + |λ|‖C‖ + ‖K‖)‖φ‖) = {} (tolerance {})",
        g(d.checks.residual_max, 3),
        g(d.checks.tolerance, 3)
    );
}
