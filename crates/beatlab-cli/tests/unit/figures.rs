//! Moved from `crates/beatlab-cli/src/figures/mod.rs` (its `tests` module; issue 27: the CLI compiles once).

use beatlab_cli::__internals::figures::number;

#[test]
fn figure_numbers_never_show_a_code_exponent() {
    // The veering point of the paper's c3 sweep, and plain values.
    assert_eq!(beatlab_cli::__internals::format::g(15_849.0, 3), "1.58e4");
    assert_eq!(number(15_849.0, 3), "1.58×10⁴");
    assert_eq!(number(374.2, 3), "374");
    assert_eq!(number(3000.0, 6), "3000");
    assert_eq!(number(2.9664, 4), "2.966");
    assert_eq!(number(1.5, 4), "1.5");
}

/// The time panels' axes say what the coordinates are: `pendulum-cart`
/// lists `th` among its `angles` (x stays a length), `pendulums` both of
/// its coordinates, the paper's none.
#[test]
fn time_panels_name_angles_in_rad_and_lengths_in_m() {
    use beatlab::facade::{
        default_x0, Integrator, ModesOptions, SimulateOptions, SolverChoice, Study,
    };
    use beatlab_cli::__internals::figures::{panel, FigureData, PanelId};
    use beatlab_plot::Panel;
    let labels = |model: &str| {
        let study = Study::load(&format!(
            "{}/../../models/{model}.toml",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let modes = study
            .modes(&ModesOptions {
                solver: SolverChoice::Dense,
                ..ModesOptions::default()
            })
            .unwrap();
        let n = modes.coordinates.len();
        let sim = study
            .simulate(&SimulateOptions {
                duration_s: 2.0,
                method: Some(Integrator::Exact),
                ..SimulateOptions::new(default_x0(n))
            })
            .unwrap();
        let d = FigureData {
            modes: &modes,
            simulation: Some(&sim),
            sweep: None,
            map: None,
            parameter_sweeps: &[],
        };
        [
            PanelId::Displacement,
            PanelId::PhasePortrait,
            PanelId::Orbit,
            PanelId::VelocityAcceleration,
        ]
        .map(|id| match panel(id, &d) {
            Panel::Lines(p) => (p.x_label, p.y_label),
            Panel::Map(_) => panic!("a line panel"),
        })
    };
    let cart = labels("pendulum-cart");
    assert_eq!(cart[0].1, "displacement (m) or angle (rad)");
    assert_eq!(
        cart[1],
        (
            "displacement x (m) or angle θ (rad)".to_string(),
            "velocity v (m/s) or angular velocity ω (rad/s)".to_string()
        )
    );
    assert_eq!(cart[2], ("x (m)".to_string(), "th (rad)".to_string()));
    assert_eq!(
        cart[3].1,
        "acceleration a (m/s²) or angular acceleration α (rad/s²)"
    );
    let pendulums = labels("pendulums");
    assert_eq!(pendulums[0].1, "angle (rad)");
    assert_eq!(pendulums[3].0, "angular velocity ω (rad/s)");
    let paper = labels("paper");
    assert_eq!(paper[0].1, "displacement (m)");
    assert_eq!(paper[1].1, "velocity v (m/s)");
}
