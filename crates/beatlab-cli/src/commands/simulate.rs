//! `beatlab simulate`: time response, energies, spectra.

use super::{flagged, load_model};
use crate::cli::{MethodArg, SimulateArgs};
use crate::export::{write_response_csv, write_spectrum_csv};
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use anyhow::{bail, Context, Result};
use beatlab::damping::Damping;
use beatlab::integrate::{Method, Progress, Rk45Options, StepControl, DEFAULT_MAX_STEPS};
use beatlab::loads::Loads;
use beatlab::modal::ModalAnalysis;
use beatlab::response::TimeGrid;
use beatlab::simulation::{pure_mode_start, LineKind, Simulation, SimulationSpec};
use beatlab::spectrum::nyquist::NyquistCheck;
use beatlab::spectrum::Window;
use beatlab::units::{parse_quantity, Dimension};
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

pub fn run(args: &SimulateArgs) -> Result<()> {
    let model = load_model(&args.model)?;
    let system = model.assemble()?;
    let modal = ModalAnalysis::new(&system)?;
    let n = system.dof();
    let spec = spec_from_args(args, n, &modal)?;
    let loaded = !args.forces.is_empty() || !args.bases.is_empty();
    if args.nonlinear && loaded {
        bail!("--force and --base apply to the linear equations; --nonlinear runs are free vibrations (give initial conditions)");
    }
    let bar = ProgressBar::start(matches!(spec.method, Method::Rk45(_)) && !args.quiet);
    let sim = if args.nonlinear {
        Simulation::run_nonlinear(&model, &system, &modal, &spec)
            .map_err(flagged)
            .map_err(anyhow::Error::from)
    } else {
        linear(&model, &system, &modal, &spec, &args.forces, &args.bases)
    };
    bar.finish();
    let sim = sim?;
    let json = serde_json::to_string_pretty(&sim.summary)?;
    let coords = &system.coordinates;
    // Everything is computed before the first file is written, and the
    // three files replace the previous ones together or not at all.
    let mut response = AtomicFile::create(&args.out.join("response.csv"))?;
    let mut spectrum = AtomicFile::create(&args.out.join("spectrum.csv"))?;
    let mut summary = AtomicFile::create(&args.out.join("summary.json"))?;
    write_response_csv(response.writer(), coords, &sim.trajectory, &sim.energy)?;
    write_spectrum_csv(spectrum.writer(), coords, &sim.spectra)?;
    writeln!(summary.writer(), "{json}")?;
    commit_all(vec![response, spectrum, summary])?;
    let aliasing = aliasing_note(&sim.summary.nyquist, &args.record.dt);
    if let Some(note) = &aliasing {
        eprintln!("warning: {note}");
    }
    if args.json {
        println!("{json}");
    } else {
        let s = &sim.summary;
        println!(
            "{} on {}: {} samples, dt = {} s",
            s.method, s.model, s.samples, s.dt_s
        );
        match &s.work {
            None => println!(
                "energy E0 = {:.6e} J, max relative drift {:.3e}",
                s.energy.initial_j, s.energy.max_relative_drift
            ),
            Some(w) => {
                println!(
                    "energy E0 = {:.6e} J, E(T) = {:.6e} J; dissipated {:.6e} J{}, input {:.6e} J",
                    s.energy.initial_j,
                    s.energy.final_j,
                    w.dissipated_energy_j,
                    w.dissipated_fraction
                        .map_or(String::new(), |f| format!(" ({:.1} %)", 100.0 * f)),
                    w.input_energy_j
                );
                println!(
                    "power balance E(t) − E(0) = W_in − ∫q̇ᵀCq̇ dt: error {:.2e}{}",
                    w.power_balance_relative_error,
                    w.power_balance_tolerance
                        .map_or(" (integrator's energy error)".to_string(), |t| format!(
                            " (tolerance {t:.0e})"
                        ))
                );
            }
        }
        if let Some(e) = s.max_error_vs_exact {
            println!("max error vs exact {e:.3e}");
        }
        if let Some(nl) = &s.nonlinear {
            println!(
                "nonlinear equations about the equilibrium {}; max deviation from the linearised motion {:.3e}",
                nl.equilibrium, nl.max_deviation_from_linear
            );
        }
        for p in &s.spectrum_peaks {
            let line = match (p.line, p.mode) {
                (LineKind::Forcing, _) => format!("forcing line {:.6} Hz", p.analytic_hz),
                (LineKind::DampedMode, Some(i)) => {
                    format!("damped f_d{i} = {:.6} Hz", p.analytic_hz)
                }
                (_, i) => format!(
                    "analytic f{} = {:.6} Hz",
                    i.map_or("?".to_string(), |i| i.to_string()),
                    p.analytic_hz
                ),
            };
            println!(
                "peak {:>4}: {:.6} Hz (FFT bin {:.4} Hz), amplitude {:.4e}; {line}, relative error {:.2e}",
                p.coordinate, p.frequency_hz, p.bin_frequency_hz, p.amplitude, p.relative_error
            );
        }
        if let Some(note) = &aliasing {
            println!("spectrum: {note}");
        }
        for (q, lead) in s.coordinates.iter().zip(&s.phase_lead_acc_vs_vel_deg) {
            println!(
                "phase lead of a over v, {q}: {}",
                lead.map_or("—".to_string(), |d| format!("{d:.4}°"))
            );
        }
        println!("wrote {}", args.out.display());
    }
    Ok(())
}

/// The run of the linear equations that `simulate` makes, and `plot`'s
/// time panels show: damped and forced when the model or the loads say so
/// (the same [`Simulation::run_damped`] for both commands), else undamped.
pub(crate) fn linear(
    model: &beatlab::model::Model,
    system: &beatlab::model::System,
    modal: &ModalAnalysis,
    spec: &SimulationSpec,
    forces: &[String],
    bases: &[String],
) -> Result<Simulation> {
    let loaded = !forces.is_empty() || !bases.is_empty();
    Ok(if model.is_damped() || loaded {
        let damping = Damping::new(model, system, modal)?;
        let loads = Loads::new(model, &damping, forces, bases)?;
        Simulation::run_damped(model.name(), system, modal, &damping, &loads, spec)
    } else {
        Simulation::run(model.name(), system, modal, spec)
    }
    .map_err(flagged)?)
}

/// Where rk45 reports the fraction of the duration done.
static PROGRESS: AtomicU64 = AtomicU64::new(0);

/// A progress bar of rk45 runs on stderr, drawn by a thread that polls
/// [`PROGRESS`] when stderr is a terminal and the run has lasted over a
/// second.
struct ProgressBar {
    stop: Option<(Arc<AtomicBool>, std::thread::JoinHandle<()>)>,
}

impl ProgressBar {
    fn start(wanted: bool) -> Self {
        PROGRESS.store(0f64.to_bits(), Ordering::Relaxed);
        if !(wanted && std::io::stderr().is_terminal()) {
            return Self { stop: None };
        }
        let stop = Arc::new(AtomicBool::new(false));
        let flag = stop.clone();
        let handle = std::thread::spawn(move || {
            const UNITS: u64 = 1000;
            let bar = indicatif::ProgressBar::with_draw_target(
                Some(UNITS),
                indicatif::ProgressDrawTarget::hidden(),
            );
            if let Ok(style) = indicatif::ProgressStyle::with_template(
                "{bar:40} {percent}% of the duration  {elapsed} (eta {eta})",
            ) {
                bar.set_style(style);
            }
            let begun = Instant::now();
            let mut shown = false;
            while !flag.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(100));
                if !shown && begun.elapsed() > Duration::from_secs(1) {
                    bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
                    shown = true;
                }
                let f = Progress(&PROGRESS).fraction().clamp(0.0, 1.0);
                bar.set_position((f * UNITS as f64) as u64);
            }
            bar.finish_and_clear();
        });
        Self {
            stop: Some((stop, handle)),
        }
    }

    fn finish(self) {
        if let Some((stop, handle)) = self.stop {
            stop.store(true, Ordering::Relaxed);
            let _ = handle.join();
        }
    }
}

/// The sentence saying which natural frequencies are at or above the
/// Nyquist frequency (so the peaks and phases were not compared), or `None`.
fn aliasing_note(n: &NyquistCheck, dt_text: &str) -> Option<String> {
    let largest = n.largest_dt_s()?;
    // Rounded down to 4 digits, so that the advice itself resolves f_max.
    let unit = 10f64.powf(largest.log10().floor() - 3.0);
    let largest = (largest / unit).floor() * unit;
    let modes: Vec<String> = n
        .at_or_above_nyquist
        .iter()
        .map(|m| {
            format!(
                "f{} = {} Hz (it appears at {} Hz)",
                m.mode,
                g(m.frequency_hz, 6),
                g(m.alias_hz, 6)
            )
        })
        .collect();
    Some(format!(
        "{} {} at or above the Nyquist frequency {} Hz of --dt {}: the spectral peaks may be aliases, so they are not compared with the natural frequencies and the phases are not measured; use --dt below {} s",
        modes.join(", "),
        if modes.len() == 1 { "is" } else { "are" },
        g(n.nyquist_hz, 6),
        dt_text.trim(),
        g(largest, 4)
    ))
}

/// Validates every option before anything is computed or written.
fn spec_from_args(args: &SimulateArgs, n: usize, modal: &ModalAnalysis) -> Result<SimulationSpec> {
    let duration = parse_quantity("--duration", &args.record.duration, Some(Dimension::TIME))?.si;
    let dt = parse_quantity("--dt", &args.record.dt, Some(Dimension::TIME))?.si;
    let grid = TimeGrid::new(duration, dt, n).map_err(flagged)?;
    let mut x0 = components("--x0", &args.x0, n, &[Dimension::LENGTH, Dimension::NONE])?;
    let mut v0 = match &args.v0 {
        Some(text) => components(
            "--v0",
            text,
            n,
            &[Dimension::VELOCITY, Dimension::FREQUENCY],
        )?,
        None => vec![0.0; n],
    };
    if let Some(k) = args.mode {
        (x0, v0) = pure_mode_start(modal, k, &x0).map_err(flagged)?;
    }
    let loaded = !args.forces.is_empty() || !args.bases.is_empty();
    let chosen = args.method.unwrap_or(if args.nonlinear || loaded {
        MethodArg::Rk45
    } else {
        MethodArg::Exact
    });
    if loaded && chosen == MethodArg::Exact {
        bail!("--method exact is the free response; with --force or --base use rk45 (the default), verlet or newmark");
    }
    if args.nonlinear && chosen != MethodArg::Rk45 {
        bail!(
            "--method {} cannot integrate --nonlinear: exact is the modal solution of the linearised equations, and verlet and newmark here assume a constant mass matrix; use --method rk45 (the default with --nonlinear)",
            chosen.name()
        );
    }
    let method = match chosen {
        MethodArg::Exact => Method::Exact,
        MethodArg::Verlet => Method::Verlet,
        MethodArg::Newmark => Method::Newmark,
        MethodArg::Rk45 => {
            let StepControl::Adaptive { rtol, atol } = Rk45Options::default().control else {
                unreachable!("default is adaptive")
            };
            let rtol = args.rtol.unwrap_or(rtol);
            let atol = args.atol.unwrap_or(atol);
            let control = StepControl::adaptive(rtol, atol).map_err(flagged)?;
            let max_steps = match args.max_steps {
                Some(0) => bail!("--max-steps = 0: give at least 1 step"),
                Some(n) => n,
                None => DEFAULT_MAX_STEPS,
            };
            Method::Rk45(Rk45Options {
                control,
                max_steps,
                progress: Some(Progress(&PROGRESS)),
            })
        }
    };
    if chosen != MethodArg::Rk45 && (args.rtol.is_some() || args.atol.is_some()) {
        bail!(
            "--rtol and --atol apply only to --method rk45 (got --method {})",
            chosen.name()
        );
    }
    if chosen != MethodArg::Rk45 && args.max_steps.is_some() {
        bail!(
            "--max-steps applies only to --method rk45 (got --method {}, which takes one step per sample)",
            chosen.name()
        );
    }
    let window: Window = args.window;
    Ok(SimulationSpec {
        x0,
        v0,
        grid,
        method,
        window,
    })
}

/// "a,b,c" with optional units, exactly `n` components of an allowed dimension.
pub(crate) fn components(
    field: &str,
    text: &str,
    n: usize,
    allowed: &[Dimension],
) -> Result<Vec<f64>> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != n {
        bail!(
            "{field} = \"{text}\" has {} components, but the model has {n} coordinates",
            parts.len()
        );
    }
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let q = parse_quantity(&format!("{field}[{}]", i + 1), p, None)?;
            if let Some(d) = q.dimension {
                if !allowed.contains(&d) {
                    let names: Vec<String> = allowed.iter().map(|d| d.describe()).collect();
                    bail!(
                        "{field}[{}] = \"{}\" is {}, but must be {}",
                        i + 1,
                        p.trim(),
                        d.describe(),
                        names.join(" or ")
                    );
                }
            }
            Ok(q.si)
        })
        .collect::<Result<Vec<f64>>>()
        .with_context(|| format!("reading {field}"))
}
