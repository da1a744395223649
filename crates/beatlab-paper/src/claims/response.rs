//! The paper's claims about the free response of Sec. 3 and Fig. 2(6)–(10):
//! energy, spectra, phases, mode shapes and accelerations, each judged on
//! the study's simulated record (`PaperStudy::simulation`) and modes.
//! The verdict rule of each is stated in its evidence; the sweep-based
//! claims are in the parent module.

use crate::study::PaperStudy;
use crate::verdict::{claim, Claim, Verdict};

pub(super) fn energy(s: &PaperStudy) -> Claim {
    let exact = s.simulation.summary.energy.max_relative_drift;
    let runs: Vec<String> = s
        .integrators
        .iter()
        .map(|r| format!("{} {:.2e}", r.method, r.energy.max_relative_drift))
        .collect();
    let ok = exact <= 1e-12
        && s.integrators
            .iter()
            .all(|r| r.energy.max_relative_drift <= 1e-3);
    let evidence = format!(
        "max |E − E0|/E0 over {} samples: exact {exact:.2e}; {}. T and U oscillate in antiphase and E is constant to rounding for the exact solution. \
         Verdict rule: exact drift ≤ 1e-12 and every integrator ≤ 1e-3 (Verlet's bounded O((ωΔt)²) error; Newmark conserves E; RK45's drift is its tolerance).",
        s.simulation.summary.samples,
        runs.join(", ")
    );
    claim("energy-conservation", "Sec. 3, Fig. 2(6)", "The kinetic energy T(t) and potential energy U(t) oscillate in antiphase, and their sum E(t) remains constant over time.", if ok { Verdict::Holds } else { Verdict::DoesNotHold }, evidence)
}

pub(super) fn spectral_peaks(s: &PaperStudy) -> Claim {
    let sm = &s.simulation.summary;
    let mut parts = Vec::new();
    let mut ok = true;
    for q in &sm.coordinates {
        let mut found = Vec::new();
        for m in &s.modes.modes {
            let p = sm
                .spectrum_peaks
                .iter()
                .find(|p| &p.coordinate == q && p.mode == Some(m.index));
            match p {
                Some(p) if p.relative_error < 0.01 => found.push(format!(
                    "{:.6} Hz (f{} = {:.6} Hz, error {:.1e})",
                    p.frequency_hz, m.index, m.frequency_hz, p.relative_error
                )),
                _ => {
                    ok = false;
                    found.push(format!("no peak near f{}", m.index));
                }
            }
        }
        parts.push(format!("{q}: {}", found.join(", ")));
    }
    let evidence = format!("Hann-windowed FFT of the {} s record, peaks refined below the bin width ({:.4} Hz): {}. Verdict rule: every coordinate has a peak within 1 % of each f_i.", sm.duration_s, sm.spectrum_resolution_hz, parts.join("; "));
    claim("fft-peaks", "Sec. 3, Fig. 2(7)", "The frequency-domain spectra validate the analytical results by revealing two distinct peaks corresponding to the theoretical natural frequencies f1 = 2.97 Hz and f2 = 5.71 Hz.", if ok { Verdict::Holds } else { Verdict::DoesNotHold }, evidence)
}

fn peak_amplitude(s: &PaperStudy, coordinate: usize, mode: usize) -> f64 {
    let sm = &s.simulation.summary;
    sm.spectrum_peaks
        .iter()
        .find(|p| p.coordinate == sm.coordinates[coordinate] && p.mode == Some(mode))
        .map_or(0.0, |p| p.amplitude)
}

pub(super) fn peak_dominance(s: &PaperStudy) -> Claim {
    let (a11, a12) = (peak_amplitude(s, 0, 1), peak_amplitude(s, 0, 2));
    let (a21, a22) = (peak_amplitude(s, 1, 1), peak_amplitude(s, 1, 2));
    let first = a11 > 1.1 * a12;
    let second = a22 > 1.1 * a21;
    let x0 = &s.simulation.summary.x0_m;
    let evidence = format!(
        "From x0 = ({}, {}) m: x1's spectrum has amplitude {a11:.4e} m at f1 and {a12:.4e} m at f2 (f1 peak / f2 peak = {:.2}); x2's has {a21:.4e} m at f1 and {a22:.4e} m at f2 (f2 peak / f1 peak = {:.4}). \
         {} {} \
         Verdict rule: a mode dominates when its peak is > 1.1× the other.",
        x0[0], x0[1], a11 / a12, a22 / a21,
        if first { "The lower mode dominates x1." } else { "The lower mode does not dominate x1." },
        if second {
            "The higher mode governs x2."
        } else if (a22 / a21 - 1.0).abs() < 1e-3 && x0.get(1) == Some(&0.0) {
            "In x2 the two modes are equally strong — forced by x2(0) = 0 (with v0 = 0), which makes the two modal contributions to x2 equal and opposite at t = 0."
        } else {
            "The higher mode does not govern x2."
        }
    );
    claim("peak-dominance", "Sec. 3, Fig. 2(7)", "The amplitude distribution confirms that the lower mode dominates the first coordinate, while the higher mode governs the second.", Verdict::from_parts(&[first, second]), evidence)
}

pub(super) fn frequency_errors(s: &PaperStudy) -> Claim {
    let sm = &s.simulation.summary;
    let plain = sm
        .spectrum_peaks
        .iter()
        .fold(0.0f64, |m, p| m.max(p.bin_relative_error));
    let refined = sm
        .spectrum_peaks
        .iter()
        .fold(0.0f64, |m, p| m.max(p.relative_error));
    let evidence = format!(
        "Largest relative error of the FFT peak frequency against f_i: {:.3} % for the plain FFT bin of the {} s record (resolution {:.4} Hz: the error of a plain bin is at most half the bin width, set by the record length), \
         {refined:.1e} after sub-bin refinement. Verdict rule: plain-FFT error < 2 %.",
        100.0 * plain, sm.duration_s, sm.spectrum_resolution_hz
    );
    claim("frequency-errors", "Sec. 3, Fig. 2(8)", "A quantitative comparison of analytical and numerical results indicates relative errors below 2 %, which are acceptable within engineering standards. This small discrepancy may arise from finite discretization or numerical rounding.", if plain < 0.02 { Verdict::Holds } else { Verdict::DoesNotHold }, evidence)
}

pub(super) fn phase_lead(s: &PaperStudy) -> Claim {
    let runs: Vec<(String, &beatlab::simulation::SimulationSummary)> =
        std::iter::once(("default run".to_string(), &s.simulation.summary))
            .chain(
                s.pure_modes
                    .iter()
                    .enumerate()
                    .map(|(i, r)| (format!("pure mode {}", i + 1), r)),
            )
            .collect();
    let leads: Vec<f64> = runs
        .iter()
        .flat_map(|(_, r)| r.phase_lead_acc_vs_vel_deg.iter().flatten().copied())
        .collect();
    let listed: Vec<String> = runs
        .iter()
        .map(|(name, r)| {
            let per: Vec<String> = r
                .coordinates
                .iter()
                .zip(&r.phase_lead_acc_vs_vel_deg)
                .map(|(q, l)| format!("{q} {}", l.map_or("—".to_string(), |l| format!("{l:.4}°"))))
                .collect();
            format!("{name}: {}", per.join(", "))
        })
        .collect();
    let worst = leads.iter().fold(0.0f64, |m, l| m.max((l - 90.0).abs()));
    let two_peaks =
        s.modes.modes.iter().all(|m| {
            s.simulation.summary.spectrum_peaks.iter().any(|p| {
                p.mode == Some(m.index) && p.coordinate == s.simulation.summary.coordinates[0]
            })
        });
    let evidence = format!(
        "Measured phase of a(t) relative to v(t) at the dominant spectral peak — {} (largest deviation from 90°: {worst:.4}°). \
         The 90° lead holds for every harmonic component, so it does not confirm purely harmonic motion: the default response has {} spectral components. Verdict rule: within 1° of 90°, and a single component for \"purely harmonic\".",
        listed.join("; "),
        if two_peaks { "two" } else { "one" }
    );
    claim("acceleration-leads-velocity", "Sec. 3, Fig. 2(10)", "The velocity-acceleration relationships demonstrate that acceleration leads velocity by approximately 90°, confirming purely harmonic motion.", Verdict::from_parts(&[worst < 1.0, !two_peaks]), evidence)
}

pub(super) fn mode_shapes(s: &PaperStudy) -> Claim {
    let m = &s.modes.modes;
    let (r1, r2) = (
        m[0].amplitude_ratios[1].unwrap_or(f64::NAN),
        m[1].amplitude_ratios[1].unwrap_or(f64::NAN),
    );
    let evidence = format!("r1 = {r1:.4} > 0 (x1 and x2 in phase), r2 = {r2:.4} < 0 (in antiphase). Verdict rule: r1 > 0 and r2 < 0.");
    claim("mode-shapes", "Sec. 3, Fig. 2(9)", "In the first mode, both masses move together in the same direction (in-phase), whereas in the second mode they move oppositely (out-of-phase).", Verdict::from_parts(&[r1 > 0.0, r2 < 0.0]), evidence)
}

pub(super) fn acceleration_amplitudes(s: &PaperStudy) -> Claim {
    let tr = &s.simulation.trajectory;
    let amax = |j: usize| tr.a(j).iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (a1, a2) = (amax(0), amax(1));
    let x0 = &s.simulation.summary.x0_m;
    let evidence = format!("From x0 = ({}, {}) m: max |a1| = {a1:.4} m/s², max |a2| = {a2:.4} m/s². Verdict rule: max |a2| > max |a1|.", x0[0], x0[1]);
    claim("acceleration-amplitudes", "Sec. 3, Fig. 2(10)", "The higher acceleration amplitudes of the second mass highlight the influence of the high-frequency mode.", if a2 > a1 { Verdict::Holds } else { Verdict::DoesNotHold }, evidence)
}
