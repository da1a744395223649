//! What the report says: every number and verdict comes from the study.

use super::{Block, Panel};
use crate::{frequency_spread, PaperStudy};
use beatlab::text::g;

/// The report's blocks; `panels` are the ten panels of Fig. 2 in the
/// paper's order, as the caller drew them.
pub fn build(s: &PaperStudy, panels: &[Panel]) -> Vec<Block> {
    let mut b = Vec::new();
    let modes = &s.modes;
    let (m1, m2) = (&modes.modes[0], &modes.modes[1]);
    b.push(Block::Heading(1, "The beat-period study of Zhauyt, Bauyrzhan & Tursynkali, reproduced and checked by beatlab".into()));
    b.push(Block::Paragraph(format!(
        "Paper: “Influence of stiffness parameters on the beat period of a coupled two degree of freedom oscillatory system”. \
         System: masses m1, m2 and a rolling rigid body m3 (radius R, inertia m3R²/2) coupled by springs c1, c2, c3; parameters {}. \
         Every number below was computed by `beatlab paper` (beatlab {}); every verdict is derived from those numbers by the rule stated beside it.",
        modes.parameters.iter().map(parameter_text).collect::<Vec<_>>().join(", "),
        env!("CARGO_PKG_VERSION")
    )));
    let matched = s.paper_numbers.iter().filter(|n| n.matches).count();
    let verdicts = |v: &str| s.claims.iter().filter(|c| c.verdict.as_str() == v).count();
    b.push(Block::Heading(2, "Summary".into()));
    b.push(Block::List(vec![
        format!("**{matched} of {}** printed numbers (a_ij, c_ij, A, B, C, k², ω, f, Φ, r) match beatlab at the paper's printed precision.", s.paper_numbers.len()),
        format!("Natural frequencies: ω1 = {} rad/s (f1 = {} Hz), ω2 = {} rad/s (f2 = {} Hz); beat period T_b = 2π/(ω2 − ω1) = {} s.", g(m1.omega_rad_s, 9), g(m1.frequency_hz, 6), g(m2.omega_rad_s, 9), g(m2.frequency_hz, 6), modes.beat_period_s.map_or("∞".into(), |t| g(t, 6))),
        format!("Of {} qualitative claims, {} hold, {} partly hold and {} do not hold.", s.claims.len(), verdicts("holds"), verdicts("partly holds"), verdicts("does not hold")),
        coalescence_sentence(s),
    ]));
    b.push(Block::Image { file: "figure.png".into(), caption: "Fig. 2 recomputed: the ten panels of the paper's figure for the paper's system (x0 = (0.01, 0) m, v0 = 0, exact modal superposition, 10 s at 1 ms).".into() });

    b.push(Block::Heading(2, "The paper's numbers".into()));
    b.push(Block::Paragraph("A value matches when beatlab's value rounds to the printed one at the printed number of decimals.".into()));
    b.push(Block::Table {
        head: vec![
            "quantity".into(),
            "paper".into(),
            "beatlab".into(),
            "match".into(),
            "note".into(),
        ],
        rows: s
            .paper_numbers
            .iter()
            .map(|n| {
                vec![
                    n.quantity.clone(),
                    format!("{:.*}", n.decimals.max(0) as usize, n.paper),
                    g(n.beatlab, 12),
                    if n.matches { "yes".into() } else { "no".into() },
                    n.note.clone(),
                ]
            })
            .collect(),
        verdict_column: Some(3),
    });

    b.push(Block::Heading(2, "The paper's claims".into()));
    b.push(Block::Paragraph("Each claim is quoted from the paper and treated as a hypothesis. The evidence is computed on every run; the verdict follows from it by the stated rule.".into()));
    b.push(Block::Table {
        head: vec![
            "claim (quoted)".into(),
            "where".into(),
            "verdict".into(),
            "evidence".into(),
        ],
        rows: s
            .claims
            .iter()
            .map(|c| {
                vec![
                    format!("“{}”", c.claim),
                    c.source.to_string(),
                    c.verdict.as_str().to_string(),
                    c.evidence.clone(),
                ]
            })
            .collect(),
        verdict_column: Some(2),
    });

    b.push(Block::Heading(2, "Beat period over (c1, c2)".into()));
    let degenerate = if s.map.summary.degenerate_cells > 0 {
        format!(
            "; {} cells are degenerate (ω1 = ω2 within 1e-9, T_b = ∞)",
            s.map.summary.degenerate_cells
        )
    } else {
        String::new()
    };
    b.push(Block::Image {
        file: "beat_period_map.png".into(),
        caption: format!(
            "T_b(c1, c2) for c3 = {} N/m on a {} × {} log grid; contour lines on a log scale{degenerate}; the dots mark the paper's (c1, c2) and the coalescence point(s).",
            g(param(s, "c3"), 6),
            s.map.summary.shape[1],
            s.map.summary.shape[0]
        ),
    });
    let m = &s.map.summary;
    let mut items = vec![
        format!(
            "Shortest T_b in the map: {} s; longest finite: {} s at (c1, c2) = ({}, {}) N/m.",
            m.min.map_or("—".into(), |v| g(v, 6)),
            m.max_finite.map_or("—".into(), |v| g(v, 6)),
            m.argmax_finite.map_or("—".into(), |l| g(l.x, 6)),
            m.argmax_finite.map_or("—".into(), |l| g(l.y, 6))
        ),
        format!("Cells with ω1 = ω2 on the grid: {}.", m.degenerate_cells),
    ];
    for c in &m.coalescence {
        items.push(format!("Coalescence ω1 = ω2 = {} rad/s at (c1, c2) = ({}, {}) N/m, located by solving K = λM (relative gap there {:.1e}).", g(c.omega_rad_s, 9), g(c.x, 10), g(c.y, 10), c.gap_relative));
    }
    b.push(Block::List(items));

    b.push(Block::Heading(
        2,
        "Frequencies against the masses and R".into(),
    ));
    let r = &s.radius_sweep;
    let r_spread = frequency_spread(r, 0).max(frequency_spread(r, 1));
    b.push(Block::Image {
        file: "parameter_sweeps.png".into(),
        caption: format!(
            "ω1, ω2 against m1, m2, m3 and R (log axes; the dashed line is the paper's value). Over R ∈ [{}, {}] m the frequencies vary by {:.1e} relative: {}",
            g(r.values[0], 3),
            g(r.values[r.values.len() - 1], 3),
            r_spread,
            if r_spread < 1e-12 { "R cancels from the rolling body's kinetic energy (½·m3R²/2·(v/R)² = ¼m3v²), so it has no effect." } else { "R does change the frequencies of this model." }
        ),
    });

    b.push(Block::Heading(
        2,
        "Time integration against the exact solution".into(),
    ));
    let mut rows = vec![row_of(&s.simulation.summary)];
    rows.extend(s.integrators.iter().map(row_of));
    b.push(Block::Table {
        head: vec![
            "method".into(),
            "max |x − x_exact| / max |x_exact|".into(),
            "energy drift".into(),
            "steps (rejected)".into(),
            "acceleration evaluations".into(),
            "linear solves".into(),
        ],
        rows,
        verdict_column: None,
    });

    b.push(Block::Heading(2, "The ten panels, one by one".into()));
    for (k, p) in panels.iter().enumerate() {
        b.push(Block::Image {
            file: format!("panels/{}.png", p.stem),
            caption: format!("Fig. 2({}): {}", k + 1, p.caption),
        });
    }

    b.push(Block::Heading(2, "Files".into()));
    b.push(Block::List(vec![
        "`results.json` — every number of this report (`model`, `paper_numbers`, `claims`, `modes`, `simulation`, `integrators`, `pure_modes`, `sweeps`, `map`).".into(),
        "`figure.png`, `figure.svg` — the ten panels; `panels/` — each panel alone (PNG and SVG).".into(),
        "`beat_period_map.png`/`.svg`, `parameter_sweeps.png`/`.svg`.".into(),
        "`data/response.csv` (t, x, v, a, T, U, E), `data/spectrum.csv`, `data/sweep_<param>.csv`, `data/map.npy` (float64, shape (ny, nx), row i = c2[i]), `data/map.csv` (c1, c2, T_b; inf where degenerate).".into(),
    ]));
    b
}

fn param(s: &PaperStudy, name: &str) -> f64 {
    s.modes
        .parameters
        .iter()
        .find(|p| p.name == name)
        .map_or(f64::NAN, |p| p.value_si)
}

fn coalescence_sentence(s: &PaperStudy) -> String {
    match s.map.summary.coalescence.first() {
        Some(c) => format!(
            "The beat period is infinite only where K ∝ M: at (c1, c2) = ({}, {}) N/m for c3 = {} N/m, where c2/c1 = {} — not on the diagonal c1 = c2 as the paper states.",
            g(c.x, 6), g(c.y, 6), g(param(s, "c3"), 6), g(c.y / c.x, 4)
        ),
        None => "No point with ω1 = ω2 lies inside the mapped domain.".into(),
    }
}

fn row_of(r: &beatlab::simulation::SimulationSummary) -> Vec<String> {
    vec![
        r.method.clone(),
        r.max_error_vs_exact
            .map_or_else(|| "—".into(), |e| format!("{e:.2e}")),
        format!("{:.2e}", r.energy.max_relative_drift),
        format!("{} ({})", r.stats.steps, r.stats.rejected_steps),
        r.stats.evaluations.to_string(),
        r.stats.linear_solves.to_string(),
    ]
}

/// `c1 = 20 N/cm (2000 N/m)`: the value as written and, when its unit is not
/// the SI one, the SI value with its unit.
fn parameter_text(p: &beatlab::model::Parameter) -> String {
    let written = p.written.trim();
    let unit = beatlab::units::parse_quantity(&p.name, written, None)
        .ok()
        .and_then(|q| q.dimension)
        .map(beatlab::study::range::si_unit);
    match unit {
        Some(u) if written != format!("{} {u}", g(p.value_si, 12)) => {
            format!("{} = {written} ({} {u})", p.name, g(p.value_si, 6))
        }
        Some(_) => format!("{} = {written}", p.name),
        None => format!("{} = {}", p.name, g(p.value_si, 6)),
    }
}
