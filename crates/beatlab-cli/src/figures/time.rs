//! Time-domain panels: displacement with beat envelope (1), phase portraits
//! (4), orbit (5), energies (6), velocity vs acceleration (10).
//!
//! The displayed window is the first max(2 s, 4·T_b) of the record (at most
//! the whole record), decimated to at most 4000 points per curve.

use beatlab::facade::ModalResult as ModesReport;
use beatlab::facade::{beat_envelopes, CoordinateKind, ModalSolution, Simulation};
use beatlab_plot::{escape, format_sci, format_value, Annotation, LinePanel, Series, Style};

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

/// A coordinate name from the model file, drawn literally (an `_` in it is
/// not subscript markup).
fn sub(q: &str) -> String {
    escape(q)
}

/// The axis label of a quantity of the coordinates `js`: `length` or
/// `angle` with its unit by `unit` (the model's `angles`), both when they
/// mix — "displacement (m)", "angle (rad)", "displacement (m) or angle
/// (rad)".
fn axis_label(
    modes: &ModesReport,
    js: impl Iterator<Item = usize>,
    (length, angle): (&str, &str),
    unit: UnitOf,
) -> String {
    let kinds: Vec<CoordinateKind> = js.map(|j| modes.coordinate_kind(j)).collect();
    let l = format!("{length} ({})", unit(CoordinateKind::Length));
    let a = format!("{angle} ({})", unit(CoordinateKind::Angle));
    match (
        kinds.contains(&CoordinateKind::Length),
        kinds.contains(&CoordinateKind::Angle),
    ) {
        (_, false) => l,
        (false, true) => a,
        (true, true) => format!("{l} or {a}"),
    }
}

/// A quantity of every coordinate, as an axis names it.
#[derive(Clone, Copy)]
enum Quantity {
    /// q, in words ("displacement", "angle").
    Displacement,
    /// q with its symbol ("displacement x", "angle θ").
    DisplacementSymbol,
    /// q̇.
    Velocity,
    /// q̈.
    Acceleration,
}

/// The unit of a quantity of a coordinate of a kind.
type UnitOf = fn(CoordinateKind) -> &'static str;

/// The axis label of `what` for every coordinate ([`axis_label`]).
fn label(modes: &ModesReport, what: Quantity) -> String {
    let (names, unit): ((&str, &str), UnitOf) = match what {
        Quantity::Displacement => (("displacement", "angle"), CoordinateKind::unit),
        Quantity::DisplacementSymbol => (("displacement x", "angle θ"), CoordinateKind::unit),
        Quantity::Velocity => (
            ("velocity v", "angular velocity ω"),
            CoordinateKind::velocity_unit,
        ),
        Quantity::Acceleration => (
            ("acceleration a", "angular acceleration α"),
            CoordinateKind::acceleration_unit,
        ),
    };
    axis_label(modes, 0..modes.coordinates.len(), names, unit)
}

/// Panel 1: x_j(t), and for two vibrating modes the envelope
/// ±√(a² + b² + 2ab·cos((ω₂ − ω₁)t + β₂ − β₁)) with a = A₁ψ₁ⱼ, b = A₂ψ₂ⱼ
/// (the facade's [`beat_envelopes`], damped too).
pub fn displacement(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let t = times(sim, &idx);
    let envelopes = beat_envelopes(modes, sim, &t);
    // The title names the envelope only when one is drawn.
    let title = match envelopes {
        Some(_) => "(1) Displacement and beat envelope",
        None => "(1) Displacement",
    };
    let mut p = LinePanel::new(title, "time t (s)", label(modes, Quantity::Displacement));
    let n = modes.coordinates.len();
    for (j, q) in modes.coordinates.iter().enumerate() {
        p = p.series(
            Series::new(sub(q), t.clone(), pick(sim.trajectory.x(j), &idx))
                .color(j)
                .width(1),
        );
    }
    if let Some(envelopes) = envelopes {
        for (j, (q, env)) in modes.coordinates.iter().zip(&envelopes).enumerate() {
            // ±|A(t)|: Eq. (13)'s signed envelope changes sign (x2 of the
            // paper's system), and the two lines must not cross.
            for s in Series::envelope_pair(format!("envelope of {}", sub(q)), &t, env, j + n) {
                p = p.series(s);
            }
        }
    }
    let end = *t.last().unwrap_or(&0.0);
    // A beat needs two vibrating modes: with a rigid-body mode in the pair
    // "T_b" is the other mode's period, not a beat (free-pair).
    let vibrating = |index: usize| {
        modes
            .modes
            .iter()
            .find(|m| m.index == index)
            .is_some_and(|m| !m.rigid_body)
    };
    match &modes.solution {
        // More than two modes: every adjacent pair's beat that fits the
        // window, named by its pair (modes 1–2 alone missed a slower beat
        // of modes 2–3 that the record shows).
        ModalSolution::Dense(s) if modes.modes.len() > 2 => {
            for b in s
                .beat_periods
                .iter()
                .filter(|b| b.modes.iter().all(|&i| vibrating(i)))
            {
                if let Some(tb) = b.beat_period_s.filter(|&tb| tb < end) {
                    let [i, j] = b.modes;
                    p = p.annotation(Annotation::vline(tb, format!("T_b({i},{j}) = {tb:.3} s")));
                }
            }
        }
        _ if vibrating(1) && vibrating(2) => {
            if let Some(tb) = modes.beat_period_s.filter(|&tb| tb < end) {
                p = p.annotation(Annotation::vline(tb, format!("T_b = {tb:.3} s")));
            }
        }
        _ => {}
    }
    p
}

/// Panel 4: v_j against x_j.
pub fn phase_portrait(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let mut p = LinePanel::new(
        "(4) Phase portraits",
        label(modes, Quantity::DisplacementSymbol),
        label(modes, Quantity::Velocity),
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
    let unit = |j: usize| modes.coordinate_kind(j).unit();
    let y_label = if q.len() == 2 {
        format!("{} ({})", sub(&q[1]), unit(1))
    } else {
        axis_label(modes, 1..q.len(), ("x_j", "θ_j"), CoordinateKind::unit)
    };
    let mut p = LinePanel::new(
        "(5) Coupled motion trajectory",
        format!("{} ({})", sub(&q[0]), unit(0)),
        y_label,
    );
    // Equal scales only compare like with like (m with m, rad with rad).
    if (1..q.len()).all(|j| modes.coordinate_kind(j) == modes.coordinate_kind(0)) {
        p = p.equal_aspect();
    }
    for j in 1..q.len() {
        p = p.series(
            Series::new(
                format!("{} vs {}", sub(&q[j]), sub(&q[0])),
                pick(sim.trajectory.x(0), &idx),
                pick(sim.trajectory.x(j), &idx),
            )
            .color(j)
            .width(1),
        );
    }
    p
}

/// Panel 6: T, U and E = T + U; for a damped or forced run also
/// E + W_d − W_in, constant by the power balance, with the energy dissipated
/// and the balance error of `simulate`'s summary (not a "drift").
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
    // A damped run: what was dissipated within the panel's window and over
    // the whole record, each said with its time (the window is the first
    // 2 s; "100.0 % over the record" read as if of the window).
    let label = match (&sim.summary.work, &sim.work_history) {
        (None, _) => format!("total E (drift {})", format_sci(e.max_relative_drift)),
        (Some(w), history) => {
            let by_window = history.as_ref().map_or(String::new(), |h| {
                format!(
                    "{} J by t = {} s, ",
                    format_value(h.dissipated_j[last]),
                    format_value(grid.time(last))
                )
            });
            format!(
                "total E (dissipated {by_window}{} J over the {} s record)",
                format_value(w.dissipated_energy_j),
                format_value(total)
            )
        }
    };
    let mut p = LinePanel::new(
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
        Series::new(label, t.clone(), total_e.clone())
            .color(3)
            .width(2),
    );
    if let (Some(h), Some(w)) = (&sim.work_history, &sim.summary.work) {
        let balance: Vec<f64> = idx
            .iter()
            .zip(&total_e)
            .map(|(&k, e)| e + h.dissipated_j[k] - h.input_j[k])
            .collect();
        p = p.series(
            Series::new(
                format!(
                    "E + W_d − W_{{in}} (balance error {})",
                    format_sci(w.power_balance_relative_error)
                ),
                t,
                balance,
            )
            .style(Style::Dashed)
            .color(4)
            .width(1),
        );
    }
    p
}

/// Panel 10: a_j against v_j.
pub fn velocity_acceleration(modes: &ModesReport, sim: &Simulation) -> LinePanel {
    let idx = window(modes, sim);
    let leads = &sim.summary.phase_lead_acc_vs_vel_deg;
    let mut p = LinePanel::new(
        "(10) Velocity vs acceleration",
        label(modes, Quantity::Velocity),
        label(modes, Quantity::Acceleration),
    );
    for (j, q) in modes.coordinates.iter().enumerate() {
        let lead = leads
            .get(j)
            .copied()
            .flatten()
            .map_or(String::new(), |d| format!(" (a leads v by {d:.2}°)"));
        p = p.series(
            Series::new(
                format!("{}{lead}", sub(q)),
                pick(sim.trajectory.v(j), &idx),
                pick(sim.trajectory.a(j), &idx),
            )
            .color(j)
            .width(1),
        );
    }
    p
}
