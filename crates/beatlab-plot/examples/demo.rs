//! Renders a demonstration figure with every panel kind to
//! `/tmp/plot-demo.png` and `/tmp/plot-demo.svg` (plus the ten line panels
//! as a 5 × 2 grid in `/tmp/plot-demo-wide.png` and the map alone in
//! `/tmp/plot-map.{png,svg}`) and prints render timings.
//!
//! The data are synthetic (closed-form two-mode beats, a ten-mass chain, a
//! beat-period map with a degenerate diagonal); this crate knows nothing
//! about mechanics. Run with
//! `cargo run --release -p beatlab-plot --example demo`.

use std::f64::consts::PI;
use std::time::Instant;

use beatlab_plot::{
    log_levels, render_png, render_svg, Annotation, Figure, LinePanel, MapPanel, Panel, Series,
    Style,
};

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| a + (b - a) * i as f64 / (n - 1) as f64)
        .collect()
}

fn logspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    linspace(a.log10(), b.log10(), n)
        .into_iter()
        .map(|e| 10f64.powf(e))
        .collect()
}

/// A beat-period map T_b = 2π/|ω₂ − ω₁| with ω_i = √(c_i/m): infinite on the
/// diagonal c₁ = c₂.
pub fn beat_map(n: usize) -> MapPanel {
    let c = logspace(1e3, 1e4, n);
    let mut values = Vec::with_capacity(n * n);
    for &c2 in &c {
        for &c1 in &c {
            let (w1, w2) = ((c1 / 2.0f64).sqrt(), (c2 / 2.0f64).sqrt() + 0.0);
            values.push(2.0 * PI / (w2 - w1).abs());
        }
    }
    MapPanel::new(
        "Beat period T_b(c₁, c₂)",
        "c₁ (N/m)",
        "c₂ (N/m)",
        c.clone(),
        c,
        values,
    )
    .log_x()
    .log_y()
    .log_color()
    .colorbar_label("T_b (s)")
    .contour_levels(log_levels(0.1, 100.0, 3))
    .point(Annotation::point(2000.0, 4000.0, "nominal"))
    .point(Annotation::point(5000.0, 5000.0, "coalescence"))
}

fn panels() -> Vec<Panel> {
    let (w1, w2) = (30.0, 33.0);
    let t = linspace(0.0, 4.0, 4000);
    let x1: Vec<f64> = t
        .iter()
        .map(|&t| 0.5e-3 * ((w1 * t).cos() + (w2 * t).cos()))
        .collect();
    let x2: Vec<f64> = t
        .iter()
        .map(|&t| 0.5e-3 * ((w1 * t).cos() - (w2 * t).cos()))
        .collect();
    let env: Vec<f64> = t
        .iter()
        .map(|&t| 1e-3 * (0.5 * (w2 - w1) * t).cos().abs())
        .collect();
    let v1: Vec<f64> = t
        .iter()
        .map(|&t| -0.5e-3 * (w1 * (w1 * t).sin() + w2 * (w2 * t).sin()))
        .collect();
    let v2: Vec<f64> = t
        .iter()
        .map(|&t| -0.5e-3 * (w1 * (w1 * t).sin() - w2 * (w2 * t).sin()))
        .collect();
    let a1: Vec<f64> = t
        .iter()
        .map(|&t| -0.5e-3 * (w1 * w1 * (w1 * t).cos() + w2 * w2 * (w2 * t).cos()))
        .collect();
    let neg: Vec<f64> = env.iter().map(|e| -e).collect();
    let displacement = LinePanel::new(
        "Displacement and beat envelope",
        "Time t (s)",
        "Displacement (m)",
    )
    .series(Series::new("x₁", t.clone(), x1.clone()).width(1))
    .series(Series::new("x₂", t.clone(), x2.clone()).width(1))
    .series(
        Series::new("envelope", t.clone(), env.clone())
            .style(Style::Dashed)
            .color(3),
    )
    .series(
        Series::new("", t.clone(), neg)
            .style(Style::Dashed)
            .color(3),
    )
    .annotation(Annotation::vline(2.0 * PI / (w2 - w1), "T_b"));

    let c = logspace(1e2, 1e5, 200);
    let om1: Vec<f64> = c.iter().map(|&c| (c / 14.0).sqrt()).collect();
    let om2: Vec<f64> = c.iter().map(|&c| (c / 6.0 + 300.0).sqrt()).collect();
    let frequencies = LinePanel::new("Natural frequencies vs stiffness", "c₂ (N/m)", "ω (rad/s)")
        .log_x()
        .series(Series::new("ω₁", c.clone(), om1.clone()))
        .series(Series::new("ω₂", c.clone(), om2.clone()))
        .annotation(Annotation::vline(4000.0, "nominal c₂"));
    let ratios = LinePanel::new("Mode-shape ratios", "c₂ (N/m)", "κ = X₂/X₁")
        .log_x()
        .series(Series::new(
            "κ₁",
            c.clone(),
            c.iter().map(|&c| 1.0 + 1e3 / (c + 500.0)).collect(),
        ))
        .series(Series::new(
            "κ₂",
            c.clone(),
            c.iter().map(|&c| -2.0 + 0.4 * (c / 1e3).ln()).collect(),
        ));
    let phase = LinePanel::new("Phase portraits", "x (m)", "v (m/s)")
        .series(Series::new("mass 1", x1.clone(), v1.clone()).width(1))
        .series(Series::new("mass 2", x2.clone(), v2.clone()).width(1));
    let orbit = LinePanel::new("Orbit", "x₁ (m)", "x₂ (m)")
        .equal_aspect()
        .series(Series::new("", x1.clone(), x2.clone()).width(1).color(4));
    let ek: Vec<f64> = v1
        .iter()
        .zip(&v2)
        .map(|(a, b)| 0.5 * (14.0 * a * a + 6.0 * b * b))
        .collect();
    let total = ek
        .iter()
        .map(|_| 0.0)
        .zip(&ek)
        .map(|(_, e)| e)
        .fold(0.0f64, |m, e| m.max(*e));
    let ep: Vec<f64> = ek.iter().map(|e| total - e).collect();
    let energies = LinePanel::new("Energies", "Time t (s)", "Energy (J)")
        .series(Series::new("kinetic T", t.clone(), ek.clone()).width(1))
        .series(Series::new("potential U", t.clone(), ep.clone()).width(1))
        .series(Series::new("total E", t.clone(), vec![total; t.len()]).color(3));
    let freq = linspace(0.0, 60.0, 600);
    let spec: Vec<f64> = freq
        .iter()
        .map(|&f| {
            1e-6 + 1.0 / (1.0 + ((f - w1) / 0.4).powi(2)) + 0.8 / (1.0 + ((f - w2) / 0.4).powi(2))
        })
        .collect();
    let spectrum = LinePanel::new("Spectrum of x₁", "ω (rad/s)", "|X(ω)|")
        .log_y()
        .series(Series::new("FFT", freq, spec))
        .annotation(Annotation::vline(w1, "ω₁ analytic"))
        .annotation(Annotation::vline(w2, "ω₂ analytic"));
    let errors = LinePanel::new("Frequency errors", "mode", "relative error")
        .log_y()
        .series(
            Series::new("eigen solver", vec![1.0, 2.0], vec![2.2e-16, 8.9e-16]).style(Style::Stems),
        )
        .series(Series::new("FFT peak", vec![1.1, 2.1], vec![3e-4, 1.2e-3]).style(Style::Markers))
        .x_range(0.5, 2.6);
    let mut shapes = LinePanel::new("Mode shapes of a 10-mass chain", "coordinate", "amplitude");
    let idx: Vec<f64> = (1..=10).map(f64::from).collect();
    for k in 1..=10 {
        let y = idx
            .iter()
            .map(|&i| (k as f64 * i * PI / 11.0).sin())
            .collect();
        shapes = shapes.series(
            Series::new(format!("mode {k}"), idx.clone(), y)
                .style(Style::LineMarkers)
                .width(1),
        );
    }
    let va = LinePanel::new("Velocity vs acceleration", "v₁ (m/s)", "a₁ (m/s²)")
        .series(Series::new("", v1, a1).width(1).color(5));
    vec![
        displacement.into(),
        frequencies.into(),
        ratios.into(),
        phase.into(),
        orbit.into(),
        energies.into(),
        spectrum.into(),
        errors.into(),
        shapes.into(),
        va.into(),
        beat_map(400).into(),
    ]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let fig = Figure::new(panels()).title("beatlab-plot demonstration: every panel kind");
    let t0 = Instant::now();
    let png = render_png(&fig)?;
    let t_png = t0.elapsed();
    let t0 = Instant::now();
    let svg = render_svg(&fig)?;
    let t_svg = t0.elapsed();
    std::fs::write("/tmp/plot-demo.png", &png)?;
    std::fs::write("/tmp/plot-demo.svg", &svg)?;
    let (w, h) = fig.size();
    println!(
        "figure {w}×{h}: PNG {:.0} ms ({} kB), SVG {:.0} ms ({} kB)",
        t_png.as_secs_f64() * 1e3,
        png.len() / 1024,
        t_svg.as_secs_f64() * 1e3,
        svg.len() / 1024
    );
    let mut wide = panels();
    wide.pop();
    let wide = Figure::new(wide)
        .columns(5)
        .panel_size(400, 300)
        .font_size(12.0);
    std::fs::write("/tmp/plot-demo-wide.png", render_png(&wide)?)?;
    let map = Figure::new(vec![beat_map(400).into()])
        .columns(1)
        .panel_size(640, 520);
    let t0 = Instant::now();
    let png = render_png(&map)?;
    let t_png = t0.elapsed();
    let t0 = Instant::now();
    let svg = render_svg(&map)?;
    let t_svg = t0.elapsed();
    std::fs::write("/tmp/plot-map.png", &png)?;
    std::fs::write("/tmp/plot-map.svg", &svg)?;
    println!(
        "400×400 map alone: PNG {:.0} ms ({} kB), SVG {:.0} ms ({} kB)",
        t_png.as_secs_f64() * 1e3,
        png.len() / 1024,
        t_svg.as_secs_f64() * 1e3,
        svg.len() / 1024
    );
    Ok(())
}
