//! `beatlab paper`: the paper's whole study in one command.
//!
//! Computes everything first ([`PaperStudy::run`], the `beatlab-paper`
//! crate, which also says what the report says), renders every figure in
//! parallel, then writes the files under temporary names and renames them all
//! at the end ([`commit_all`]): a failed run leaves the previous report intact.
//!
//! Layout of DIR: `report.md`, `report.html`, `results.json`,
//! `figure.{png,svg}`, `beat_period_map.{png,svg}`,
//! `parameter_sweeps.{png,svg}`, `panels/panel-NN-<name>.{png,svg}`, and
//! `data/` with `response.csv`, `spectrum.csv`, `sweep_<p>.csv`, `map.npy`,
//! `map.csv`.

use crate::cli::PaperArgs;
use crate::export::{write_map_csv, write_response_csv, write_spectrum_csv, write_sweep_csv};
use crate::figures::{self, FigureData, PanelId};
use crate::output::{commit_all, AtomicFile};
use anyhow::{Context, Result};
use beatlab::facade::NpyWriter;
use beatlab::facade::SweepResult as Sweep;
use beatlab_paper::report::{self, Panel};
use beatlab_paper::{PaperOptions, PaperStudy};
use beatlab_plot::{render_png, render_svg, Figure};
use rayon::prelude::*;
use std::collections::HashMap;
use std::io::Write;
use std::path::Path;

/// A rendered figure: file stem (relative to DIR) with its PNG and SVG.
pub(crate) struct Rendered {
    pub stem: String,
    pub png: Vec<u8>,
    pub svg: String,
}

pub fn run(args: &PaperArgs) -> Result<()> {
    let study = PaperStudy::run(&PaperOptions::default())?;
    let written = write_report(&study, &args.out)?;
    let s = &study;
    let matched = s.paper_numbers.iter().filter(|n| n.matches).count();
    println!(
        "beatlab paper: {matched} of {} printed numbers match; {} claims checked",
        s.paper_numbers.len(),
        s.claims.len()
    );
    for c in &s.claims {
        println!("  {:<14} {}", c.verdict.as_str(), c.claim);
    }
    println!(
        "wrote {} files to {} (open {})",
        written,
        args.out.display(),
        args.out.join("report.html").display()
    );
    Ok(())
}

/// Renders and writes the whole report; returns the number of files written.
pub(crate) fn write_report(study: &PaperStudy, out: &Path) -> Result<usize> {
    let sweeps: Vec<&Sweep> = study
        .mass_sweeps
        .iter()
        .chain(std::iter::once(&study.radius_sweep))
        .collect();
    let data = FigureData {
        modes: &study.modes,
        simulation: Some(&study.simulation),
        sweep: Some(&study.stiffness_sweep),
        map: Some(&study.map),
        parameter_sweeps: &sweeps,
    };
    let title = format!(
        "Fig. 2 recomputed by beatlab: the paper's system (T_b = {} s)",
        study
            .modes
            .beat_period_s
            .map_or("∞".to_string(), |t| crate::format::g(t, 5))
    );
    // Figures are built lazily inside the parallel loop: each job builds and
    // renders its own figure.
    type Build<'a> = Box<dyn Fn() -> Figure + Send + Sync + 'a>;
    let mut jobs: Vec<(String, Build)> = vec![
        ("figure".into(), Box::new(|| figures::fig2(&data, &title))),
        (
            "beat_period_map".into(),
            Box::new(|| figures::single(figures::beat_map(&data, &study.map).into())),
        ),
        (
            "parameter_sweeps".into(),
            Box::new(|| figures::parameter_figure(&data)),
        ),
    ];
    let data = &data;
    for id in PanelId::FIG2 {
        jobs.push((
            format!("panels/{}", id.file_stem()),
            Box::new(move || figures::single(figures::panel(id, data))),
        ));
    }
    let rendered: Vec<Rendered> = jobs
        .par_iter()
        .map(|(stem, build)| -> Result<Rendered> {
            let fig = build();
            let (png, svg) = rayon::join(|| render_png(&fig), || render_svg(&fig));
            Ok(Rendered {
                stem: stem.clone(),
                png: png.with_context(|| format!("cannot draw {stem}.png"))?,
                svg: svg.with_context(|| format!("cannot draw {stem}.svg"))?,
            })
        })
        .collect::<Result<_>>()?;

    let mut files: Vec<AtomicFile> = Vec::new();
    let mut put = |rel: &str, bytes: &[u8]| -> Result<()> {
        let mut f = AtomicFile::create(&out.join(rel))?;
        f.writer().write_all(bytes)?;
        files.push(f);
        Ok(())
    };
    let images: HashMap<String, &[u8]> = rendered
        .iter()
        .map(|r| (format!("{}.png", r.stem), r.png.as_slice()))
        .collect();
    for r in &rendered {
        put(&format!("{}.png", r.stem), &r.png)?;
        put(&format!("{}.svg", r.stem), r.svg.as_bytes())?;
    }

    let coords = &study.system.coordinates;
    let sim = &study.simulation;
    let mut buf = Vec::new();
    write_response_csv(&mut buf, coords, &sim.trajectory, &sim.energy)?;
    put("data/response.csv", &buf)?;
    buf.clear();
    write_spectrum_csv(&mut buf, coords, &sim.spectra, None)?;
    put("data/spectrum.csv", &buf)?;
    for sw in std::iter::once(&study.stiffness_sweep).chain(sweeps.iter().copied()) {
        buf.clear();
        write_sweep_csv(&mut buf, sw, None)?;
        put(&format!("data/sweep_{}.csv", sw.parameter), &buf)?;
    }
    let m = &study.map;
    let [ny, nx] = m.summary.shape;
    buf.clear();
    let mut npy = NpyWriter::new(&mut buf, &[ny, nx])?;
    npy.write(&m.values)?;
    npy.finish()?;
    put("data/map.npy", &buf)?;
    buf.clear();
    write_map_csv(&mut buf, &m.summary, &m.values)?;
    put("data/map.csv", &buf)?;

    let json = serde_json::to_string_pretty(&study.results())?;
    put("results.json", format!("{json}\n").as_bytes())?;
    let panels: Vec<Panel> = PanelId::FIG2
        .iter()
        .map(|id| Panel {
            stem: id.file_stem(),
            caption: id.caption().to_string(),
        })
        .collect();
    let blocks = report::build(study, &panels);
    put("report.md", report::markdown::render(&blocks).as_bytes())?;
    let html = report::html::render(
        "beatlab: the beat-period study, reproduced and checked",
        &blocks,
        &images,
    );
    put("report.html", html.as_bytes())?;
    let count = files.len();
    commit_all(files)?;
    Ok(count)
}
