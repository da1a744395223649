//! `beatlab plot PANEL`: one panel of Fig. 2 (or the beat-period map, or the
//! parameter sweeps) for any model. Only the data the panel needs is
//! computed; the file is written atomically, PNG or SVG by its extension.

use super::{load_study, parse_range};
use crate::cli::PlotArgs;
use crate::figures::{self, FigureData, Needs, PanelId};
use crate::output::write_atomic;
use anyhow::{bail, Context, Result};
use beatlab::facade::MapData;
use beatlab::facade::SweepResult as Sweep;
use beatlab::facade::{
    default_x0, Dimension, Integrator, MapOptions, Model, ModesOptions, SimulateOptions,
    SolverChoice, Spacing,
};

/// Output formats, chosen by the file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Format {
    Png,
    Svg,
}

pub fn run(args: &PlotArgs) -> Result<()> {
    let panel = args.panel.trim();
    if panel == "frf" || panel == "nyquist" {
        return frf_plot(args, panel);
    }
    let id = PanelId::parse(panel).map_err(|e| anyhow::anyhow!("PANEL: {e} (or frf, nyquist)"))?;
    let format = format_of(&args.out)?;
    let study = load_study(&args.model)?;
    let model = study.model();
    let n = model.dof();

    let mut simulation = None;
    let mut sweep = None;
    let mut map = None;
    let mut parameter_sweeps = Vec::new();
    match id.needs() {
        Needs::Simulation => {
            // The same response as `simulate` (damped when the model is),
            // its options read once the model is analysed (the default
            // duration is the model's).
            let sim = study.simulate_reading(
                |defaults| {
                    let (duration, dt) = super::record(&args.record, defaults)?;
                    let x0 = match &args.x0 {
                        Some(text) => super::simulate::components(
                            "--x0",
                            text,
                            n,
                            &[Dimension::LENGTH, Dimension::NONE],
                        )?,
                        None => default_x0(n),
                    };
                    Ok(SimulateOptions {
                        duration_s: duration,
                        dt_s: dt,
                        method: Some(Integrator::Exact),
                        ..SimulateOptions::new(x0)
                    })
                },
                super::simulate::named,
            )?;
            simulation = Some(sim);
        }
        Needs::Sweep => {
            let text = default_or(&args.param, model, &["c3"], "c3=100:1e6:241", "--param")?;
            let range = parse_range("--param", &text, Spacing::Log, model)?;
            sweep = Some(beatlab::Study::new(model.clone()).sweep(&range, &Default::default())?);
        }
        Needs::Map => {
            let x = default_or(&args.x, model, &["c1", "c2"], "c1=100:1e4:400", "--x")?;
            let y = default_or(&args.y, model, &["c1", "c2"], "c2=100:1e4:400", "--y")?;
            let x = parse_range("--x", &x, Spacing::Log, model)?;
            let y = parse_range("--y", &y, Spacing::Log, model)?;
            let beat_map = study.map(&MapOptions::new(x, y))?;
            map = Some(MapData {
                summary: beat_map.summary,
                values: beat_map.values,
            });
        }
        Needs::ParameterSweeps => {
            let texts = match &args.param {
                Some(t) => vec![t.clone()],
                None => default_parameter_sweeps(model),
            };
            if texts.is_empty() {
                bail!("--param: model {} has no positive parameter to sweep; give --param NAME=START:STOP:COUNT", model.name());
            }
            for t in texts {
                let range = parse_range("--param", &t, Spacing::Log, model)?;
                parameter_sweeps
                    .push(beatlab::Study::new(model.clone()).sweep(&range, &Default::default())?);
            }
        }
    }
    let modes = beatlab::Study::new(model.clone()).modes(&ModesOptions {
        solver: SolverChoice::Dense,
        ..ModesOptions::default()
    })?;
    let sweeps: Vec<&Sweep> = parameter_sweeps.iter().collect();
    let data = FigureData {
        modes: &modes,
        simulation: simulation.as_ref(),
        sweep: sweep.as_ref(),
        map: map.as_ref(),
        parameter_sweeps: &sweeps,
    };
    let figure = match id {
        PanelId::Parameters => figures::parameter_figure(&data),
        _ => figures::single(figures::panel(id, &data)),
    };
    let bytes = match format {
        Format::Png => beatlab_plot::render_png(&figure)?,
        Format::Svg => beatlab_plot::render_svg(&figure)?.into_bytes(),
    };
    write_atomic(&args.out, &bytes).with_context(|| format!("--out {}", args.out.display()))?;
    println!("wrote {} ({})", args.out.display(), id.name());
    Ok(())
}

/// `plot frf` and `plot nyquist`.
fn frf_plot(args: &PlotArgs, panel: &str) -> Result<()> {
    let format = format_of(&args.out)?;
    let Some(input) = &args.input else {
        bail!("plot {panel}: give --input NAME (a coordinate or an input of the model)");
    };
    let Some(freq) = &args.freq else {
        bail!("plot {panel}: give --freq START:STOP:COUNT (Hz)");
    };
    // Default outputs: the input's own coordinate (a driving-point FRF),
    // or every coordinate for a base input, which is none of them.
    let study = load_study(&args.model)?;
    let outputs = if args.outputs.is_empty() {
        let coordinates = study.model().coordinates().to_vec();
        if coordinates.contains(input) {
            vec![input.clone()]
        } else {
            coordinates
        }
    } else {
        args.outputs.clone()
    };
    let c = super::frf::compute(&super::frf::Request {
        study: &study,
        input,
        outputs: &outputs,
        freq,
        log: args.log,
        kind: args.kind,
    })?;
    let data = figures::frf::FrfData {
        names: &c.names,
        freqs: &c.frequencies_hz,
        values: &c.values,
        summary: &c.summary,
    };
    // An undamped H is real: its Nyquist "curve" is the real axis, run
    // through ∞ at every resonance — nothing to draw.
    if panel == "nyquist" && c.values.iter().flatten().all(|z| z.im == 0.0) {
        bail!(
            "plot nyquist: model {} is undamped, so H is real (the Nyquist curve is the Re H axis, \
             through ∞ at each resonance); give the model damping, or draw `plot frf` (|H| and phase)",
            c.summary.model
        );
    }
    let figure = if panel == "frf" {
        figures::frf::bode(&data)
    } else {
        figures::frf::nyquist(&data)
    };
    let bytes = match format {
        Format::Png => beatlab_plot::render_png(&figure)?,
        Format::Svg => beatlab_plot::render_svg(&figure)?.into_bytes(),
    };
    write_atomic(&args.out, &bytes).with_context(|| format!("--out {}", args.out.display()))?;
    println!("wrote {} ({panel})", args.out.display());
    Ok(())
}

/// PNG or SVG by the file's extension.
fn format_of(out: &std::path::Path) -> Result<Format> {
    match out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
    {
        Some("png") => Ok(Format::Png),
        Some("svg") => Ok(Format::Svg),
        other => bail!(
            "--out: unsupported extension `{}` in {}; allowed: .png or .svg",
            other.unwrap_or(""),
            out.display()
        ),
    }
}

/// The given range, or `default` when the model has all of `needs`.
fn default_or(
    given: &Option<String>,
    model: &Model,
    needs: &[&str],
    default: &str,
    flag: &str,
) -> Result<String> {
    if let Some(t) = given {
        return Ok(t.clone());
    }
    if needs.iter().all(|n| model.parameter_index(n).is_ok()) {
        return Ok(default.to_string());
    }
    bail!(
        "{flag}: model {} has no parameter {}, so there is no default; give {flag} NAME=START:STOP:COUNT (parameters: {})",
        model.name(),
        needs.join(" and "),
        model
            .parameters()
            .iter()
            .map(|p| p.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// Each positive parameter from a tenth to ten times its value, 241 log-spaced points.
fn default_parameter_sweeps(model: &Model) -> Vec<String> {
    model
        .parameters()
        .iter()
        .filter(|p| p.value_si > 0.0 && p.value_si.is_finite())
        .map(|p| {
            format!(
                "{}={:e}:{:e}:241",
                p.name,
                p.value_si / 10.0,
                p.value_si * 10.0
            )
        })
        .collect()
}
