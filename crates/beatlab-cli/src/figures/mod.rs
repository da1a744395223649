//! The paper's figures, built from beatlab's results with `beatlab-plot`.
//!
//! Panels (numbered as in the paper's Fig. 2): 1 displacement with beat
//! envelope, 2 ω vs a stiffness (log axis), 3 amplitude ratios vs that
//! stiffness, 4 phase portraits, 5 orbit, 6 energies, 7 FFT spectra with the
//! analytic frequencies, 8 frequency errors, 9 mode shapes, 10 velocity vs
//! acceleration; and beyond Fig. 2: the beat-period map and ω vs each mass
//! and R. Every panel shows all coordinates or modes of any model (colours
//! and markers cycle through ten).

pub mod frf;
pub mod identify;
mod modal;
mod spectra;
mod time;

use beatlab::facade::MapData;
use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::ModalSolution;
use beatlab::facade::Simulation;
use beatlab::facade::SweepResult as Sweep;
use beatlab_plot::{escape, log_levels, Annotation, Figure, MapPanel, Panel};

/// A number in a figure label: the text report's rule ([`crate::format::g`],
/// `sig` digits) unless that writes an exponent (`1.58e4`), which a figure
/// shows as `1.58×10⁴` (as its tick labels do).
pub fn number(v: f64, sig: usize) -> String {
    let s = crate::format::g(v, sig);
    if s.contains('e') {
        beatlab_plot::format_sci(v)
    } else {
        s
    }
}

/// A panel that `beatlab plot` can draw.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PanelId {
    Displacement,
    Frequencies,
    Ratios,
    PhasePortrait,
    Orbit,
    Energy,
    Spectrum,
    FrequencyErrors,
    ModeShapes,
    VelocityAcceleration,
    BeatMap,
    Parameters,
}

impl PanelId {
    /// The ten panels of Fig. 2, in order.
    pub const FIG2: [Self; 10] = [
        Self::Displacement,
        Self::Frequencies,
        Self::Ratios,
        Self::PhasePortrait,
        Self::Orbit,
        Self::Energy,
        Self::Spectrum,
        Self::FrequencyErrors,
        Self::ModeShapes,
        Self::VelocityAcceleration,
    ];

    /// Every panel: Fig. 2's ten, then the map and the parameter sweeps.
    pub fn all() -> impl Iterator<Item = Self> {
        Self::FIG2
            .into_iter()
            .chain([Self::BeatMap, Self::Parameters])
    }

    /// The name used on the command line and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Self::Displacement => "displacement",
            Self::Frequencies => "frequencies",
            Self::Ratios => "ratios",
            Self::PhasePortrait => "phase-portrait",
            Self::Orbit => "orbit",
            Self::Energy => "energy",
            Self::Spectrum => "spectrum",
            Self::FrequencyErrors => "frequency-errors",
            Self::ModeShapes => "mode-shapes",
            Self::VelocityAcceleration => "velocity-acceleration",
            Self::BeatMap => "beat-period-map",
            Self::Parameters => "parameter-sweeps",
        }
    }

    /// What the panel shows, as a sentence (for captions).
    pub fn caption(self) -> &'static str {
        match self {
            Self::Displacement => "the displacements x_i(t) over the first beat periods, with the beat envelope of each coordinate (n = 2) and T_b marked.",
            Self::Frequencies => "the natural frequencies ω_i against the swept stiffness (log axis), with the model's value and any veering marked.",
            Self::Ratios => "the amplitude ratios r_i = φ_n/φ_1 of each mode against the swept stiffness; the dashed lines are the paper's claimed limits ±1.",
            Self::PhasePortrait => "phase portraits: velocity ẋ_i against displacement x_i for each coordinate.",
            Self::Orbit => "the orbit of the motion in the (x1, x2) plane.",
            Self::Energy => "kinetic energy T, potential energy U and their sum E against time, with E's maximal relative drift.",
            Self::Spectrum => "Hann-windowed one-sided amplitude spectra of each coordinate (log scale), with the analytic frequencies f_i marked.",
            Self::FrequencyErrors => "relative errors of the spectral peaks against the analytic f_i: the plain FFT bin (what the paper did) and beatlab's sub-bin refinement, with the paper's 2 % bound.",
            Self::ModeShapes => "the unit-length mode shapes φ_i against the coordinate index.",
            Self::VelocityAcceleration => "acceleration against velocity for each coordinate, with the measured phase lead of a over v.",
            Self::BeatMap => "the beat period over two parameters, log colour scale, contour lines, coalescence points and the model's point marked.",
            Self::Parameters => "the natural frequencies against each swept parameter.",
        }
    }

    /// File stem, e.g. `panel-07-spectrum`.
    pub fn file_stem(self) -> String {
        match Self::FIG2.iter().position(|p| *p == self) {
            Some(i) => format!("panel-{:02}-{}", i + 1, self.name()),
            None => self.name().to_string(),
        }
    }

    /// Parses a number 1–10 or a name.
    pub fn parse(s: &str) -> Result<Self, String> {
        if let Ok(k) = s.parse::<usize>() {
            if (1..=10).contains(&k) {
                return Ok(Self::FIG2[k - 1]);
            }
        }
        Self::all().find(|p| p.name() == s).ok_or_else(|| {
            let names: Vec<&str> = Self::all().map(|p| p.name()).collect();
            format!("unknown panel `{s}`; allowed: 1–10 or {}", names.join(", "))
        })
    }

    /// Whether the panel needs a parameter sweep, a map, the mass/R sweeps.
    pub fn needs(self) -> Needs {
        match self {
            Self::Frequencies | Self::Ratios => Needs::Sweep,
            Self::BeatMap => Needs::Map,
            Self::Parameters => Needs::ParameterSweeps,
            _ => Needs::Simulation,
        }
    }
}

/// What data a panel needs beyond the modal analysis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Needs {
    Simulation,
    Sweep,
    Map,
    ParameterSweeps,
}

/// Everything the panels draw from.
pub struct FigureData<'a> {
    pub modes: &'a ModesReport,
    pub simulation: Option<&'a Simulation>,
    pub sweep: Option<&'a Sweep>,
    pub map: Option<&'a MapData>,
    pub parameter_sweeps: &'a [&'a Sweep],
}

impl FigureData<'_> {
    /// The model's value of parameter `name`, SI.
    pub fn parameter(&self, name: &str) -> Option<f64> {
        self.modes
            .parameters
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.value_si)
    }
}

/// Whether `modes` is of the paper's model (a preset or file named
/// `paper`, with any overrides): only then do the panels call a bound "the
/// paper's".
pub fn is_paper(modes: &ModesReport) -> bool {
    modes.model == "paper"
}

/// One panel.
///
/// # Panics
/// If the data the panel needs (see [`PanelId::needs`]) is missing.
pub fn panel(id: PanelId, d: &FigureData) -> Panel {
    let sim = || d.simulation.expect("panel needs a simulation");
    match id {
        PanelId::Displacement => time::displacement(d.modes, sim()).into(),
        PanelId::PhasePortrait => time::phase_portrait(d.modes, sim()).into(),
        PanelId::Orbit => time::orbit(d.modes, sim()).into(),
        PanelId::Energy => time::energy(sim()).into(),
        PanelId::VelocityAcceleration => time::velocity_acceleration(d.modes, sim()).into(),
        PanelId::Spectrum => spectra::spectrum(d.modes, sim()).into(),
        PanelId::FrequencyErrors => spectra::frequency_errors(d.modes, sim()).into(),
        PanelId::Frequencies => modal::frequencies(d, d.sweep.expect("panel needs a sweep")).into(),
        PanelId::Ratios => modal::ratios(d, d.sweep.expect("panel needs a sweep")).into(),
        PanelId::ModeShapes => modal::mode_shapes(d.modes).into(),
        PanelId::BeatMap => beat_map(d, d.map.expect("panel needs a map")).into(),
        PanelId::Parameters => modal::parameter_panel(d, d.parameter_sweeps),
    }
}

/// The ten panels of Fig. 2 as one figure (2 columns × 5 rows).
pub fn fig2(d: &FigureData, title: &str) -> Figure {
    Figure::new(PanelId::FIG2.iter().map(|id| panel(*id, d)).collect())
        .title(title)
        .columns(2)
        .panel_size(620, 430)
}

/// A single panel as a figure.
pub fn single(panel: Panel) -> Figure {
    Figure::new(vec![panel]).columns(1).panel_size(760, 520)
}

/// ω vs each swept parameter (one panel per sweep).
pub fn parameter_figure(d: &FigureData) -> Figure {
    let panels = d
        .parameter_sweeps
        .iter()
        .map(|s| modal::parameter_sweep(d, s).into())
        .collect();
    Figure::new(panels)
        .title("Natural frequencies vs each parameter")
        .columns(2)
        .panel_size(620, 430)
}

/// The beat-period map: log colours, contour lines, coalescence and nominal points.
pub fn beat_map(d: &FigureData, map: &MapData) -> MapPanel {
    let s = &map.summary;
    let (xn, yn) = (&s.x.range.parameter(), &s.y.range.parameter());
    let (xl, yl) = (escape(xn), escape(yn));
    let finite: Vec<f64> = map
        .values
        .iter()
        .copied()
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let lo = finite.iter().fold(f64::INFINITY, |m, v| m.min(*v));
    let hi = finite.iter().fold(0.0f64, |m, v| m.max(*v));
    // The map is of the undamped modes 1–2 (the map engine's quantity):
    // said where it could be read as another pair or the damped T_b.
    let damped = matches!(&d.modes.solution, ModalSolution::Dense(s) if s.damped.is_some());
    let which = match (d.modes.modes.len() > 2, damped) {
        (false, false) => "",
        (true, false) => " of modes 1–2",
        (false, true) => " (undamped)",
        (true, true) => " of modes 1–2 (undamped)",
    };
    let mut p = MapPanel::new(
        format!(
            "Beat period T_b({xl}, {yl}){which}, model {}",
            escape(&d.modes.model)
        ),
        format!("{xl} ({})", s.x.range.unit()),
        format!("{yl} ({})", s.y.range.unit()),
        s.x.values.clone(),
        s.y.values.clone(),
        map.values.clone(),
    )
    .colorbar_label("T_b (s)")
    .log_color()
    .contour_levels(log_levels(lo.max(1e-12), hi, 3));
    if s.x.range.spacing() == beatlab::facade::Spacing::Log {
        p = p.log_x();
    }
    if s.y.range.spacing() == beatlab::facade::Spacing::Log {
        p = p.log_y();
    }
    if let (Some(x), Some(y)) = (d.parameter(xn), d.parameter(yn)) {
        // 4 digits: `{:.0}` printed m2 = 1.5 kg as "2".
        let label = format!("model ({}, {})", number(x, 4), number(y, 4));
        p = p.point(Annotation::point(x, y, label));
    }
    for c in &s.coalescence {
        p = p.point(Annotation::point(
            c.x,
            c.y,
            format!("ω_1 = ω_2 ({}, {})", number(c.x, 4), number(c.y, 4)),
        ));
    }
    p
}
