//! `beatlab simulate`: time response, energies, spectra.

use super::{flagged, load_study};
use crate::cli::{MethodArg, SimulateArgs};
use crate::export::{
    write_measurement_csv, write_measurement_npy, write_response_csv, write_spectrum_csv,
};
use crate::format::g;
use crate::output::{commit_all, AtomicFile};
use anyhow::{anyhow, bail, Context, Result};
use beatlab::error::{IdentifyError, OptionError};
use beatlab::facade::{
    default_x0, parse_quantity, AngleCount, Dimension, FrequencyUnit, Integrator, LineKind,
    NyquistCheck, Progress, RecordDefaults, SensorOptions, SensorRecord, SimulateOptions,
    DEFAULT_DURATION_S, DEFAULT_X0_AMPLITUDE,
};
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

pub fn run(args: &SimulateArgs) -> Result<()> {
    let study = load_study(&args.model)?;
    // The options are read once the model is assembled and analysed (its
    // errors come first).
    let mut bar = None;
    let sim = study.simulate_reading(
        |defaults| {
            let options = options_from_args(args, defaults)?;
            bar = Some(ProgressBar::start(
                options.chosen_method() == Integrator::Rk45 && !args.quiet,
            ));
            Ok(options)
        },
        named,
    );
    if let Some(bar) = bar {
        bar.finish();
    }
    let sim = sim?;
    let json = serde_json::to_string_pretty(&sim.summary)?;
    let coords = &sim.summary.coordinates;
    // Everything is computed before the first file is written, and the
    // three files replace the previous ones together or not at all.
    let mut response = AtomicFile::create(&args.out.join("response.csv"))?;
    let mut spectrum = AtomicFile::create(&args.out.join("spectrum.csv"))?;
    let mut summary = AtomicFile::create(&args.out.join("summary.json"))?;
    write_response_csv(response.writer(), coords, &sim.trajectory, &sim.energy)?;
    write_spectrum_csv(spectrum.writer(), coords, &sim.spectra, args.units)?;
    writeln!(summary.writer(), "{json}")?;
    let mut files = vec![response, spectrum, summary];
    if let Some(m) = &sim.measurement {
        let grid = sim.trajectory.grid;
        let mut csv = AtomicFile::create(&args.out.join("measurement.csv"))?;
        let mut npy = AtomicFile::create(&args.out.join("measurement.npy"))?;
        let mut levels = AtomicFile::create(&args.out.join("measurement.json"))?;
        write_measurement_csv(csv.writer(), &m.record, |k| grid.time(k))?;
        write_measurement_npy(npy.writer(), &m.record)?;
        let text = serde_json::to_string_pretty(&measurement_json(args, m))?;
        writeln!(levels.writer(), "{text}")?;
        files.extend([csv, npy, levels]);
    }
    commit_all(files)?;
    let dt_text = match &args.record.dt {
        Some(text) => text.trim().to_string(),
        None => format!("{} (the default)", g(sim.summary.dt_s, 6)),
    };
    let aliasing = aliasing_note(&sim.summary.nyquist, &dt_text);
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
        if args.record.duration.is_none() && s.duration_s != DEFAULT_DURATION_S {
            println!(
                "duration {} s: the default for this model, four beat periods of modes 1–2 \
                 (at least {} s), so that the spectrum resolves them; give --duration to choose",
                g(s.duration_s, 6),
                g(DEFAULT_DURATION_S, 6)
            );
        }
        if args.x0.is_none() {
            println!("{}", default_start_note(args.mode, coords, &s.x0_m));
        }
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
        // The peaks' frequencies in --units (Hz by default).
        let u = args.units.unwrap_or(FrequencyUnit::Hz);
        let f = |hz: f64| u.convert(hz, AngleCount::Turns);
        // The symbol of the unit's quantity: ω in rad/s, f otherwise.
        let sym = if u == FrequencyUnit::RadPerS {
            "ω"
        } else {
            "f"
        };
        for p in &s.spectrum_peaks {
            let line = match (p.line, p.mode) {
                (LineKind::Forcing, _) => format!("forcing line {:.6} {u}", f(p.analytic_hz)),
                (LineKind::DampedMode, Some(i)) => {
                    format!("damped {sym}_d{i} = {:.6} {u}", f(p.analytic_hz))
                }
                (_, i) => format!(
                    "analytic {sym}{} = {:.6} {u}",
                    i.map_or("?".to_string(), |i| i.to_string()),
                    f(p.analytic_hz)
                ),
            };
            println!(
                "peak {:>4}: {:.6} {u} (FFT bin {:.4} {u}), amplitude {:.4e}; {line}, relative error {:.2e}",
                p.coordinate,
                f(p.frequency_hz),
                f(p.bin_frequency_hz),
                p.amplitude,
                p.relative_error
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
        if let Some(m) = &sim.measurement {
            println!("{}", measurement_line(args, m));
        }
        println!("wrote {}", args.out.display());
    }
    Ok(())
}

/// The facade's error, with the options named as the flags: a refused
/// value of `--duration`/`--dt`, `--mode`, `--rtol`/`--atol` or of the run
/// names its flag ([`flagged`]), a bad `--force`/`--base` is as the library
/// says it, and each refused combination is worded with the flags.
pub(crate) fn named(e: beatlab::Error) -> anyhow::Error {
    let beatlab::Error::Options(o) = e else {
        return e.into();
    };
    match o {
        OptionError::Invalid { option: "loads", cause } => (*cause).into(),
        OptionError::Invalid {
            option: "sensors",
            cause,
        } => {
            let flag = match &*cause {
                beatlab::Error::Identify(IdentifyError::Sensor { option, .. }) => {
                    format!("--{}", option.replace('_', "-"))
                }
                _ => "--sensors".to_string(),
            };
            anyhow::Error::from(*cause).context(flag)
        }
        OptionError::Invalid { cause, .. } => flagged(*cause).into(),
        OptionError::LoadsOnNonlinear => anyhow!("--force and --base apply to the linear equations; --nonlinear runs are free vibrations (give initial conditions)"),
        OptionError::ExactWithLoads => anyhow!("--method exact is the free response; with --force or --base use rk45 (the default), verlet or newmark"),
        OptionError::NonlinearNeedsRk45 { method: m } => anyhow!(
            "--method {} cannot integrate --nonlinear: exact is the modal solution of the linearised equations, and verlet and newmark here assume a constant mass matrix; use --method rk45 (the default with --nonlinear)",
            m
        ),
        OptionError::TolerancesNeedRk45 { method: m } => anyhow!(
            "--rtol and --atol apply only to --method rk45 (got --method {})",
            m
        ),
        OptionError::MaxStepsNeedRk45 { method: m } => anyhow!(
            "--max-steps applies only to --method rk45 (got --method {}, which takes one step per sample)",
            m
        ),
        OptionError::ZeroMaxSteps => anyhow!("--max-steps = 0: give at least 1 step"),
        o => beatlab::Error::from(o).into(),
    }
}

/// The line saying which start a run without `--x0` took (the library's
/// [`default_x0`], or mode N scaled to its amplitude): the values used, so
/// that a default is never mistaken for something typed.
fn default_start_note(mode: Option<usize>, coords: &[String], x0: &[f64]) -> String {
    let used: Vec<String> = x0.iter().map(|v| g(*v, 6)).collect();
    let first = coords.first().map_or("x1", String::as_str);
    let how = match mode {
        Some(k) => format!(
            "mode {k} scaled to the default amplitude {} m (or rad)",
            g(DEFAULT_X0_AMPLITUDE, 6)
        ),
        None => format!(
            "the default, {} m (or rad) on {first} and 0 elsewhere",
            g(DEFAULT_X0_AMPLITUDE, 6)
        ),
    };
    format!(
        "start x0 = ({}): {how}; give --x0 to choose",
        used.join(", ")
    )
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

/// Reads every option (the facade checks them before anything is
/// computed or written). `--duration`/`--dt` are checked here first, so that
/// their errors come before those of `--x0`, as the flags are listed.
fn options_from_args(args: &SimulateArgs, defaults: RecordDefaults) -> Result<SimulateOptions> {
    let n = defaults.dof;
    let (duration, dt) = super::record(&args.record, defaults)?;
    let x0 = match &args.x0 {
        Some(text) => components("--x0", text, n, &[Dimension::LENGTH, Dimension::NONE])?,
        None => default_x0(n),
    };
    let v0 = match &args.v0 {
        Some(text) => Some(components(
            "--v0",
            text,
            n,
            &[Dimension::VELOCITY, Dimension::FREQUENCY],
        )?),
        None => None,
    };
    Ok(SimulateOptions {
        v0,
        mode: args.mode,
        duration_s: duration,
        dt_s: dt,
        method: args.method.map(|m| match m {
            MethodArg::Exact => Integrator::Exact,
            MethodArg::Verlet => Integrator::Verlet,
            MethodArg::Newmark => Integrator::Newmark,
            MethodArg::Rk45 => Integrator::Rk45,
        }),
        rtol: args.rtol,
        atol: args.atol,
        max_steps: args.max_steps,
        forces: args.forces.clone(),
        bases: args.bases.clone(),
        nonlinear: args.nonlinear,
        window: args.window,
        progress: Some(Progress(&PROGRESS)),
        sensors: sensor_options(args),
        ..SimulateOptions::new(x0)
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
            // Coordinates count angles in radians: "90 deg" is π/2, "60 rpm" 2π rad/s.
            Ok(q.counted_in(AngleCount::Radians))
        })
        .collect::<Result<Vec<f64>>>()
        .with_context(|| format!("reading {field}"))
}

/// The sensors of `--sensors`, `--sensor-kind`, `--noise-snr-db`, `--seed`
/// (`None` without the first three: no measurement).
fn sensor_options(args: &SimulateArgs) -> Option<SensorOptions> {
    if args.sensors.is_none() && args.sensor_kind.is_none() && args.noise_snr_db.is_none() {
        return None;
    }
    let defaults = SensorOptions::default();
    Some(SensorOptions {
        sensors: args.sensors.clone().unwrap_or_default(),
        kind: args.sensor_kind.unwrap_or(defaults.kind),
        noise_snr_db: args.noise_snr_db,
        seed: args.seed.unwrap_or(defaults.seed),
    })
}

/// measurement.json: the channels, the rate and each channel's noise levels.
fn measurement_json(args: &SimulateArgs, m: &SensorRecord) -> serde_json::Value {
    let r = &m.record;
    let channels: Vec<serde_json::Value> = r
        .channels
        .iter()
        .zip(&m.noise)
        .map(|(name, n)| {
            serde_json::json!({
                "channel": name,
                "signal_rms": n.signal_rms,
                "noise_rms": n.noise_rms,
                "realised_snr_db": n.realised_snr_db,
            })
        })
        .collect();
    serde_json::json!({
        "kind": args.sensor_kind.unwrap_or_default().name(),
        "rate_hz": r.rate_hz,
        "samples": r.samples(),
        "noise_snr_db": args.noise_snr_db,
        "seed": args.noise_snr_db.map(|_| args.seed.unwrap_or(SensorOptions::default().seed)),
        "channels": channels,
    })
}

/// The text's line on the measurement: channels, kind, samples, rate, noise.
fn measurement_line(args: &SimulateArgs, m: &SensorRecord) -> String {
    let r = &m.record;
    let noise = match args.noise_snr_db {
        None => "no noise".to_string(),
        Some(db) => {
            let realised: Vec<String> = m
                .noise
                .iter()
                .map(|n| n.realised_snr_db.map_or("—".into(), |d| format!("{d:.3}")))
                .collect();
            format!(
                "noise at {} dB SNR (seed {}): realised {} dB",
                g(db, 6),
                args.seed.unwrap_or(SensorOptions::default().seed),
                realised.join(", ")
            )
        }
    };
    format!(
        "measurement: {} ({}), {} samples at {} Hz; {noise}; measurement.csv, measurement.npy",
        r.channels.join(", "),
        args.sensor_kind.unwrap_or_default().name(),
        r.samples(),
        g(r.rate_hz, 9),
    )
}
