//! Time-domain panels: displacement with beat envelope (1), phase portraits
//! (4), orbit (5), energies (6), velocity vs acceleration (10).
//!
//! The displayed window is the first max(2 s, 4·T_b) of the record (at most
//! the whole record), decimated to at most 4000 points per curve.

use beatlab::report::ModesReport;
use beatlab::simulation::{beat_envelope, Simulation};
use beatlab_plot::{Annotation, LinePanel, Series, Style};

const MAX_POINTS: usize = 4000;

/// Sample indices shown: the window, decimated.
fn window(modes: &ModesReport, sim: &Simulation) -> Vec<usize> {
    let grid = sim.trajectory.grid;
    let total = grid.time(grid.samples - 1);
    let tb = modes.beat_period_s.unwrap_or(0.0);
    let t_end = (4.0 * tb).max(2.0).min(total);
    let last = ((t_end / grid.dt_s).round() as usize).min(grid.samples - 1);
    let stride = (last / MAX_POINTS).max(1);
    (0..=last).step_by(stride).collect()
}

fn pick(v: &[f64], idx: &[usize]) -> Vec<f64> {
    idx.iter().map(|&k| v[k]).collect()
}

fn times(sim: &Simulation, idx: &[usize]) -> Vec<f64> {
    idx.iter().map(|&k| sim.trajectory.grid.time(k)).collect()
}

fn sub(q: &str) -> String {
    q.to_string()
}

/// Panel 1: x_j(t), and for two vibrating modes the envelope
/// ±√(a² + b² + 2ab·cos((ω₂ − ω₁)t + β₂ − β₁)) with a = A₁ψ₁ⱼ, b = A₂ψ₂ⱼ.
pub fn displacement(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let t = times(sim, &idx);
    let mut p = LinePanel::new(
        "(1) Displacement and beat envelope",
        "time t (s)",
        "displacement (m)",
    );
    let n = modes.coordinates.len();
    for (j, q) in modes.coordinates.iter().enumerate() {
        p = p.series(
            Series::new(sub(q), t.clone(), pick(sim.trajectory.x(j), &idx))
                .color(j)
                .width(1),
        );
    }
    let m = &sim.summary.modal;
    let two_vibrating = modes.modes.len() == 2 && modes.modes.iter().all(|m| !m.rigid_body);
    if two_vibrating {
        let (w1, w2) = (modes.modes[0].omega_rad_s, modes.modes[1].omega_rad_s);
        for (j, q) in modes.coordinates.iter().enumerate() {
            let a = m.amplitudes[0] * modes.modes[0].shape_unit[j];
            let b = m.amplitudes[1] * modes.modes[1].shape_unit[j];
            let phases = [0, 1].map(|i| m.phases_rad[i].unwrap_or(0.0));
            let env = beat_envelope([a, b], [w1, w2], phases, &t);
            let neg: Vec<f64> = env.iter().map(|v| -v).collect();
            p = p.series(
                Series::new(format!("envelope of {q}"), t.clone(), env)
                    .style(Style::Dashed)
                    .color(j + n),
            );
            p = p.series(
                Series::new("", t.clone(), neg)
                    .style(Style::Dashed)
                    .color(j + n),
            );
        }
    }
    if let Some(tb) = modes.beat_period_s {
        if tb < *t.last().unwrap_or(&0.0) {
            p = p.annotation(Annotation::vline(tb, format!("T_b = {tb:.3} s")));
        }
    }
    p
}

/// Panel 4: v_j against x_j.
pub fn phase_portrait(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let mut p = LinePanel::new(
        "(4) Phase portraits",
        "displacement x (m)",
        "velocity v (m/s)",
    );
    for (j, q) in modes.coordinates.iter().enumerate() {
        p = p.series(
            Series::new(
                sub(q),
                pick(sim.trajectory.x(j), &idx),
                pick(sim.trajectory.v(j), &idx),
            )
            .color(j)
            .width(1),
        );
    }
    p
}

/// Panel 5: x_j against x_1 for j ≥ 2.
pub fn orbit(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let q = &modes.coordinates;
    let y_label = if q.len() == 2 {
        format!("{} (m)", q[1])
    } else {
        "x_j (m)".to_string()
    };
    let mut p = LinePanel::new(
        "(5) Coupled motion trajectory",
        format!("{} (m)", q[0]),
        y_label,
    )
    .equal_aspect();
    for j in 1..q.len() {
        p = p.series(
            Series::new(
                format!("{} vs {}", q[j], q[0]),
                pick(sim.trajectory.x(0), &idx),
                pick(sim.trajectory.x(j), &idx),
            )
            .color(j)
            .width(1),
        );
    }
    p
}

/// Panel 6: T, U and E = T + U.
pub fn energy(sim: &Simulation) -> LinePanel {
    let grid = sim.trajectory.grid;
    let total = grid.time(grid.samples - 1);
    let last = ((2.0f64.min(total) / grid.dt_s).round() as usize).min(grid.samples - 1);
    let idx: Vec<usize> = (0..=last).step_by((last / MAX_POINTS).max(1)).collect();
    let t = times(sim, &idx);
    let e = &sim.energy;
    let total_e: Vec<f64> = idx
        .iter()
        .map(|&k| e.kinetic_j[k] + e.potential_j[k])
        .collect();
    LinePanel::new(
        "(6) Kinetic, potential and total energy",
        "time t (s)",
        "energy (J)",
    )
    .series(
        Series::new("kinetic T", t.clone(), pick(&e.kinetic_j, &idx))
            .color(0)
            .width(1),
    )
    .series(
        Series::new("potential U", t.clone(), pick(&e.potential_j, &idx))
            .color(1)
            .width(1),
    )
    .series(
        Series::new(
            format!("total E (drift {:.1e})", e.max_relative_drift),
            t,
            total_e,
        )
        .color(3)
        .width(2),
    )
}

/// Panel 10: a_j against v_j.
pub fn velocity_acceleration(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let leads = &sim.summary.phase_lead_acc_vs_vel_deg;
    let mut p = LinePanel::new(
        "(10) Velocity vs acceleration",
        "velocity v (m/s)",
        "acceleration a (m/s²)",
    );
    for (j, q) in modes.coordinates.iter().enumerate() {
        let lead = leads
            .get(j)
            .copied()
            .flatten()
            .map_or(String::new(), |d| format!(" (a leads v by {d:.2}°)"));
        p = p.series(
            Series::new(
                format!("{q}{lead}"),
                pick(sim.trajectory.v(j), &idx),
                pick(sim.trajectory.a(j), &idx),
            )
            .color(j)
            .width(1),
        );
    }
    p
}
