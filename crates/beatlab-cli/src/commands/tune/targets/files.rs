//! The files of `beatlab tune --target … --out DIR`:
//!
//! | file | what it holds |
//! |---|---|
//! | `summary.json` | the `--json` output |
//! | `solutions.csv` | one row per distinct solution, nearest first: `solution`, `change_log`, each varied parameter `NAME_si`, `max_relative_error`, `f1_hz` … |
//! | `curve.csv` | the solution curve (when there is one): `arclength_log`, `NAME_si` …, `f1_hz` … |
//! | `curve.png` | the curve over the T_b map of the two varied parameters (two varied parameters only) |

use crate::figures::{number, single};
use crate::output::AtomicFile;
use anyhow::Context;
use beatlab::facade::{MapOptions, ParamRange, Spacing, Study, TuneResult};
use beatlab_plot::{escape, log_levels, render_png, Annotation, MapPanel};
use std::io::Write;
use std::path::Path;

/// Grid points per axis of the figure's map.
const MAP_POINTS: usize = 80;

pub fn write(
    dir: &Path,
    study: &Study,
    r: &TuneResult,
    json: &str,
) -> anyhow::Result<Vec<AtomicFile>> {
    let mut files = Vec::new();
    let mut summary = AtomicFile::create(&dir.join("summary.json"))?;
    writeln!(summary.writer(), "{json}")?;
    files.push(summary);

    let names: Vec<&str> = r.varied.iter().map(|v| v.name.as_str()).collect();
    let modes = r.answer.frequencies_hz.len();
    let f_cols: Vec<String> = (1..=modes).map(|i| format!("f{i}_hz")).collect();
    let p_cols: Vec<String> = names.iter().map(|n| format!("{n}_si")).collect();

    let mut csv = AtomicFile::create(&dir.join("solutions.csv"))?;
    let w = csv.writer();
    writeln!(
        w,
        "solution,change_log,{},max_relative_error,{}",
        p_cols.join(","),
        f_cols.join(",")
    )?;
    let rows = if r.solutions.is_empty() {
        std::slice::from_ref(&r.answer)
    } else {
        &r.solutions[..]
    };
    for (k, s) in rows.iter().enumerate() {
        let p: Vec<String> = names
            .iter()
            .map(|n| format!("{:e}", s.parameters_si[*n]))
            .collect();
        let f: Vec<String> = s.frequencies_hz.iter().map(|x| format!("{x:e}")).collect();
        writeln!(
            w,
            "{},{:e},{},{:e},{}",
            k + 1,
            s.change_log,
            p.join(","),
            s.max_relative_error,
            f.join(",")
        )?;
    }
    files.push(csv);

    if let Some(c) = &r.curve {
        let mut csv = AtomicFile::create(&dir.join("curve.csv"))?;
        let w = csv.writer();
        writeln!(w, "arclength_log,{},{}", p_cols.join(","), f_cols.join(","))?;
        for pt in &c.points {
            let p: Vec<String> = names
                .iter()
                .map(|n| format!("{:e}", pt.parameters_si[*n]))
                .collect();
            let f: Vec<String> = pt.frequencies_hz.iter().map(|x| format!("{x:e}")).collect();
            writeln!(w, "{:e},{},{}", pt.arclength_log, p.join(","), f.join(","))?;
        }
        files.push(csv);
        if names.len() == 2 {
            let png = figure(study, r).context("--out: the curve figure")?;
            let mut file = AtomicFile::create(&dir.join("curve.png"))?;
            file.writer().write_all(&png)?;
            files.push(file);
        }
    }
    Ok(files)
}

/// The curve over the T_b map of the two varied parameters (log axes, the
/// bounds as the map's extent), with the start and the answer marked.
fn figure(study: &Study, r: &TuneResult) -> anyhow::Result<Vec<u8>> {
    let model = study.model();
    let range = |k: usize| {
        let v = &r.varied[k];
        ParamRange::new(
            model,
            &v.name,
            Spacing::Log,
            v.lower_si,
            v.upper_si,
            MAP_POINTS,
        )
    };
    let map = study.map(&MapOptions::new(range(0)?, range(1)?))?;
    let (xn, yn) = (&r.varied[0].name, &r.varied[1].name);
    let finite: Vec<f64> = map
        .values
        .iter()
        .copied()
        .filter(|v| v.is_finite() && *v > 0.0)
        .collect();
    let lo = finite.iter().fold(f64::INFINITY, |m, v| m.min(*v));
    let hi = finite.iter().fold(0.0f64, |m, v| m.max(*v));
    // The targets in the title (what the curve solves), the parameters'
    // units on the axes.
    let targets: Vec<String> = r.targets.iter().map(|t| escape(&t.text)).collect();
    let mut panel = MapPanel::new(
        format!(
            "Solutions of {} over T_b({}, {}), model {}",
            targets.join(", "),
            escape(xn),
            escape(yn),
            escape(&r.model)
        ),
        format!("{} ({})", escape(xn), map.summary.x.range.unit()),
        format!("{} ({})", escape(yn), map.summary.y.range.unit()),
        map.summary.x.values.clone(),
        map.summary.y.values.clone(),
        map.values.clone(),
    )
    .colorbar_label("T_b (s)")
    .log_color()
    .log_x()
    .log_y()
    .contour_levels(log_levels(lo.max(1e-12), hi, 3));
    if let Some(c) = &r.curve {
        for p in &c.points {
            panel = panel.point(Annotation::point(
                p.parameters_si[xn],
                p.parameters_si[yn],
                "",
            ));
        }
    }
    panel = panel.point(Annotation::point(r.start_si[xn], r.start_si[yn], "start"));
    let a = &r.answer.parameters_si;
    panel = panel.point(Annotation::point(
        a[xn],
        a[yn],
        format!("answer ({}, {})", number(a[xn], 4), number(a[yn], 4)),
    ));
    Ok(render_png(&single(panel.into()))?)
}
