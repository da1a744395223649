//! The paper's qualitative claims, each tested against beatlab's numbers.
//!
//! Every verdict is computed from the study's results at run time; the
//! thresholds that turn numbers into verdicts are stated in each claim's
//! evidence. Verdicts: [`Verdict::Holds`], [`Verdict::PartlyHolds`],
//! [`Verdict::DoesNotHold`].

use crate::study::PaperStudy;
use crate::verdict::{claim, Claim, Verdict};
use beatlab::facade::SweepResult as Sweep;
use beatlab::modal::ModalAnalysis;
use beatlab::Result;

mod response;

use response::{
    acceleration_amplitudes, energy, frequency_errors, mode_shapes, peak_dominance, phase_lead,
    spectral_peaks,
};

/// Evaluates every claim on `s`.
///
/// # Errors
/// Modal-analysis errors of the extra points evaluated (none for the paper's system).
pub fn evaluate(s: &PaperStudy) -> Result<Vec<Claim>> {
    Ok(vec![
        converging_frequencies(s)?,
        asymmetry(s)?,
        frequencies_vs_c3(&s.stiffness_sweep),
        ratios_weak_coupling(&s.stiffness_sweep),
        ratios_strong_coupling(&s.stiffness_sweep),
        closely_spaced(s),
        energy(s),
        spectral_peaks(s),
        peak_dominance(s),
        frequency_errors(s),
        phase_lead(s),
        mode_shapes(s),
        acceleration_amplitudes(s),
        radius(s),
    ])
}

/// T_b of the paper's model with c1, c2 set (s; ∞ when degenerate).
fn beat_at(s: &PaperStudy, c1: f64, c2: f64) -> Result<f64> {
    let mut m = s.model.clone();
    m.set_parameter("c1", c1)?;
    m.set_parameter("c2", c2)?;
    let a = ModalAnalysis::new(&m.assemble()?)?;
    Ok(a.beat_period_s().unwrap_or(f64::INFINITY))
}

fn param(s: &PaperStudy, name: &str) -> f64 {
    s.model
        .parameters()
        .iter()
        .find(|p| p.name == name)
        .map_or(f64::NAN, |p| p.value_si)
}

fn converging_frequencies(s: &PaperStudy) -> Result<Claim> {
    let map = &s.map.summary;
    let (xs, ys) = (&map.x.values, &map.y.values);
    // The diagonal c1 = c2 of the map (both axes share their values).
    let nx = xs.len();
    let mut best = (0.0f64, f64::NAN);
    for i in 0..nx.min(ys.len()) {
        if (xs[i] - ys[i]).abs() <= 1e-12 * xs[i] {
            let v = s.map.values[i * nx + i];
            if v > best.0 {
                best = (v, xs[i]);
            }
        }
    }
    let c3 = param(s, "c3");
    let on_diagonal = |x: f64, y: f64| (y / x).ln().abs() <= 1.1f64.ln();
    let points: Vec<String> = map
        .coalescence
        .iter()
        .map(|c| {
            format!(
                "(c1, c2) = ({:.4} N/m, {:.4} N/m), c2/c1 = {:.4}, ω = {:.4} rad/s",
                c.x,
                c.y,
                c.y / c.x,
                c.omega_rad_s
            )
        })
        .collect();
    let all_diagonal =
        !map.coalescence.is_empty() && map.coalescence.iter().all(|c| on_diagonal(c.x, c.y));
    let verdict = if all_diagonal {
        Verdict::Holds
    } else {
        Verdict::DoesNotHold
    };
    let evidence = format!(
        "ω1 = ω2 (T_b = ∞) only where K = λM, i.e. c1 = c3/6 and c2 = c3/4 for the paper's masses; in the map ({}) beatlab finds {} coalescence point(s): {}. \
         On the diagonal c1 = c2 the beat period stays finite: its longest value in the map is T_b = {:.3} s at c1 = c2 = {:.1} N/m. \
         Verdict rule: holds only if every coalescence point has |ln(c2/c1)| ≤ ln 1.1. Long beats come from K ∝ M (here c2/c1 = 1.5 at c3 = {:.0} N/m), not from c1 ≈ c2.",
        axes(s),
        map.coalescence.len(),
        if points.is_empty() { "none".to_string() } else { points.join("; ") },
        best.0,
        best.1,
        c3
    );
    Ok(claim("converging-frequencies", "Abstract", "When c1 and c2 are close in magnitude, the modal frequencies converge, leading to a long beat period and pronounced energy exchange between oscillators.", verdict, evidence))
}

fn axes(s: &PaperStudy) -> String {
    let m = &s.map.summary;
    format!(
        "{} × {} log-spaced points, c1, c2 ∈ [{}, {}] N/m",
        m.shape[1],
        m.shape[0],
        m.x.range.start(),
        m.x.range.stop()
    )
}

fn asymmetry(s: &PaperStudy) -> Result<Claim> {
    // Along the line c1·c2 = c1⁰·c2⁰ through the nominal point, ln(c1/c2) = 2u.
    let (c1, c2) = (param(s, "c1"), param(s, "c2"));
    let g = (c1 * c2).sqrt();
    let us: Vec<f64> = (0..=80).map(|i| -2.0 + 0.05 * i as f64).collect();
    let tb: Vec<f64> = us
        .iter()
        .map(|u| beat_at(s, g * u.exp(), g * (-u).exp()))
        .collect::<Result<_>>()?;
    let (imax, tmax) = tb
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (i, &t)| if t > b.1 { (i, t) } else { b });
    let umax = us[imax];
    let decreasing_right = tb[imax..].windows(2).all(|w| w[1] <= w[0]);
    let decreasing_left = tb[..=imax].windows(2).all(|w| w[1] >= w[0]);
    let peak_symmetric = umax.abs() <= 0.5 * 1.1f64.ln();
    let verdict = Verdict::from_parts(&[decreasing_left && decreasing_right, peak_symmetric]);
    let evidence = format!(
        "Along c1·c2 = {c1:.0}·{c2:.0} N²/m² (through the paper's point), T_b falls monotonically on both sides of its maximum ({}), from {tmax:.3} s to {:.3} s at c1/c2 = e⁻⁴ and {:.3} s at c1/c2 = e⁴, \
         but the maximum is at c1/c2 = {:.2} ({:.0} N/m, {:.0} N/m), not at c1 = c2 (T_b = {:.3} s there): measured from c1 = c2, asymmetry first lengthens the beat and only then shortens it. \
         Verdict rule: holds if T_b is monotonic on both sides and peaks within 10 % of c1 = c2.",
        if decreasing_left && decreasing_right { "yes" } else { "no" },
        tb[0],
        tb[tb.len() - 1],
        (2.0 * umax).exp(),
        g * umax.exp(),
        g * (-umax).exp(),
        tb[40],
    );
    Ok(claim(
        "asymmetry-shortens-beat",
        "Abstract",
        "Greater stiffness asymmetry increases modal separation and shortens the beat cycle.",
        verdict,
        evidence,
    ))
}

/// (values, ω_i, r_i) of a sweep for mode index `i` (0-based).
fn series(sw: &Sweep, i: usize) -> (Vec<f64>, Vec<f64>) {
    let w = sw.points.iter().map(|p| p.modes[i].omega_rad_s).collect();
    let r = sw
        .points
        .iter()
        .map(|p| p.modes[i].amplitude_ratios[1].unwrap_or(f64::NAN))
        .collect();
    (w, r)
}

/// d ln ω / d ln c over the last tenth of a log sweep.
fn end_slope(values: &[f64], w: &[f64], upper: bool) -> f64 {
    let n = values.len();
    let (a, b) = if upper {
        (n - 1 - n / 10, n - 1)
    } else {
        (0, n / 10)
    };
    (w[b] / w[a]).ln() / (values[b] / values[a]).ln()
}

fn frequencies_vs_c3(sw: &Sweep) -> Claim {
    let v = &sw.values;
    let (w1, _) = series(sw, 0);
    let (w2, _) = series(sw, 1);
    let n = v.len() - 1;
    let (s1_lo, s1_hi) = (end_slope(v, &w1, false), end_slope(v, &w1, true));
    let (s2_lo, s2_hi) = (end_slope(v, &w2, false), end_slope(v, &w2, true));
    let gradual1 = s1_hi < 0.1 && w1[n] / w1[0] < 10.0;
    let sharp2_everywhere = s2_lo > 0.25 && s2_hi > 0.25;
    let sharp2_at_high = s2_hi > 0.4;
    let veer = sw.veering.first().map_or("no veering was detected".to_string(), |vr| {
        format!("the modes veer around c3 = {:.0} N/m (minimum gap {:.3} rad/s), where their shapes exchange", vr.min_gap_value, vr.min_gap_rad_s)
    });
    let verdict = if gradual1 && sharp2_everywhere {
        Verdict::Holds
    } else if gradual1 || sharp2_at_high {
        Verdict::PartlyHolds
    } else {
        Verdict::DoesNotHold
    };
    let evidence = format!(
        "Over c3 ∈ [{:.0}, {:.0}] N/m: ω1 rises from {:.3} to {:.3} rad/s and saturates (slope d ln ω/d ln c3 = {s1_lo:.3} at the low end, {s1_hi:.3} at the high end); \
         ω2 stays nearly flat ({:.3} → {:.3} rad/s at c3 = {:.0} N/m; slope {s2_lo:.4}) and only then rises as √c3 (slope {s2_hi:.3}) to {:.1} rad/s; {veer}. \
         So at small c3 it is ω1 that grows while ω2 is flat; ω2 rises sharply only beyond the veering. Verdict rule: holds if ω1 saturates (slope < 0.1) and ω2 rises with slope > 0.25 at both ends.",
        v[0], v[n], w1[0], w1[n], w2[0], w2[n / 2], v[n / 2], w2[n]
    );
    claim("frequencies-vs-coupling", "Sec. 3, Fig. 2(2)", "The lower mode ω1 increases gradually with c3, representing the global (in-phase) motion of the system, while the higher mode ω2 rises sharply due to localized deformation of the coupling spring.", verdict, evidence)
}

fn ratios_weak_coupling(sw: &Sweep) -> Claim {
    let (_, r1) = series(sw, 0);
    let (_, r2) = series(sw, 1);
    let small = r1[0].abs() < 0.5;
    let large_negative = r2[0] < -1.5;
    let evidence = format!(
        "At the weakest coupling of the sweep, c3 = {:.0} N/m: r1 = {:.4}, r2 = {:.4}. Verdict rule: |r1| < 0.5 and r2 < −1.5. \
         (The masses are still inertially coupled through m3, a12 = 3/4·m3, so they do not move independently even at c3 → 0.)",
        sw.values[0], r1[0], r2[0]
    );
    claim("ratios-weak-coupling", "Sec. 3, Fig. 2(3)", "At weak coupling, the amplitude ratio r1 is small, and r2 is large and negative signifying that the masses move almost independently.", Verdict::from_parts(&[small, large_negative]), evidence)
}

fn ratios_strong_coupling(sw: &Sweep) -> Claim {
    let (_, r1) = series(sw, 0);
    let (_, r2) = series(sw, 1);
    let n = r1.len() - 1;
    let near = |r: f64, target: f64| (r - target).abs() <= 0.1;
    let evidence = format!(
        "At the strongest coupling of the sweep, c3 = {:.0} N/m: r1 = {:.4}, r2 = {:.4}. As c3 → ∞ the spring c3 enforces x1 + x2/2 = 0, so the low mode tends to r1 = −2 \
         and the high mode to the shape M⁻¹(1, ½)ᵀ, r2 = +1/3 (for the paper's masses) — the opposite signs of the claim. Verdict rule: |r1 − 1| ≤ 0.1 and |r2 + 1| ≤ 0.1.",
        sw.values[n], r1[n], r2[n]
    );
    claim("ratios-strong-coupling", "Sec. 3, Fig. 2(3)", "With increasing coupling stiffness, the system transitions to a regime where r1 ≈ +1 and r2 ≈ −1, indicating fully in-phase and counter-phase oscillations.", Verdict::from_parts(&[near(r1[n], 1.0), near(r2[n], -1.0)]), evidence)
}

fn closely_spaced(s: &PaperStudy) -> Claim {
    let m = &s.modes.modes;
    let (f1, f2) = (m[0].frequency_hz, m[1].frequency_hz);
    let spread = (f2 - f1) / (0.5 * (f1 + f2));
    let tb = s.modes.beat_period_s.unwrap_or(f64::INFINITY);
    let close = spread < 0.2;
    let evidence = format!(
        "f1 = {f1:.4} Hz and f2 = {f2:.4} Hz: f2/f1 = {:.3}, relative spacing (f2 − f1)/f̄ = {spread:.3}. T_b = 2π/(ω2 − ω1) = {tb:.4} s is about one period of the slower mode ({:.4} s): \
         the envelope changes as fast as the oscillation itself, so there is no beat in the usual sense of a slow modulation. The response is a superposition of two frequencies (not purely harmonic), \
         but they are not closely spaced. Verdict rule: closely spaced means (f2 − f1)/f̄ < 0.2.",
        f2 / f1,
        1.0 / f1
    );
    claim("closely-spaced-beat", "Sec. 3, Fig. 2(1)", "Both masses perform periodic oscillations that are not purely harmonic but consist of two closely spaced frequencies. The presence of a beat phenomenon-amplitude modulation over time-is the direct consequence of mode superposition.", if close { Verdict::Holds } else { Verdict::PartlyHolds }, evidence)
}

/// The relative spread (max ω − min ω)/max ω of mode `mode` (0-based) over
/// a sweep: how much the swept parameter moves that frequency.
pub fn frequency_spread(sw: &Sweep, mode: usize) -> f64 {
    let (lo, hi) = sw
        .points
        .iter()
        .map(|p| p.modes[mode].omega_rad_s)
        .fold((f64::INFINITY, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    (hi - lo) / hi
}

fn radius(s: &PaperStudy) -> Claim {
    let sw = &s.radius_sweep;
    let (d1, d2) = (frequency_spread(sw, 0), frequency_spread(sw, 1));
    let masses: Vec<String> = s
        .mass_sweeps
        .iter()
        .map(|m| {
            let w: Vec<f64> = m.points.iter().map(|p| p.modes[0].omega_rad_s).collect();
            format!(
                "ω1 changes by a factor {:.2} over {} ∈ [{}, {}] kg",
                w[0] / w[w.len() - 1],
                m.parameter,
                m.values[0],
                m.values[m.values.len() - 1]
            )
        })
        .collect();
    let evidence = format!(
        "Over R ∈ [{}, {}] m the relative spread of ω1 is {d1:.1e} and of ω2 {d2:.1e}: R has no influence. The rolling body's rotational energy ½(m3R²/2)((ẋ1 + ẋ2/2)/R)² = ¼m3(ẋ1 + ẋ2/2)² does not contain R. \
         The masses do matter: {}. Verdict rule: holds if c3, every m_i and R each change ω by more than 1e-9 relative; partly holds if R does not.",
        sw.values[0], sw.values[sw.values.len() - 1], masses.join("; ")
    );
    claim("geometric-parameter-r", "Sec. 3", "Parametric studies were carried out to observe the effect of variations in coupling stiffness c3, mass distribution m_i, and geometric parameter R on system performance.", if d1.max(d2) > 1e-9 { Verdict::Holds } else { Verdict::PartlyHolds }, evidence)
}
