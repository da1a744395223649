//! Moved from `crates/beatlab/src/model/energy.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Unit tests of energies in a model: the quadratic-form proof and its
//! errors, and the names an energy may use.

use beatlab::model::{EquilibriumText, Model};

fn two_dof() -> Model {
    Model::new("t", &["x1", "x2"])
        .unwrap()
        .with_parameter("m", "2")
        .unwrap()
        .with_parameter("k", "50")
        .unwrap()
}

#[test]
fn kinetic_energy_must_be_a_quadratic_form() {
    let cases = [
        ("1/2*m*x1'^2 + m*x1'", "linear in x1'"),
        ("1/2*m*x1'^2 + m*x2'^3", "depends on x2'"),
        ("1/2*m*x1'^2 + m*x2", "without any velocity"),
        ("1/2*m*x1'^2*x2'^2", "depends on x2'"),
    ];
    for (t, want) in cases {
        let e = two_dof()
            .with_energies(Some(t), Some("1/2*k*x1^2"), EquilibriumText::Origin)
            .unwrap_err()
            .to_string();
        assert!(e.contains(want), "{t}: {e}");
        assert!(e.contains("quadratic form"), "{e}");
    }
    let ok = two_dof().with_energies(
        Some("1/2*m*(x1'^2 + x2'^2) + m*x1'*x2'*cos(x1 - x2)"),
        None,
        EquilibriumText::Origin,
    );
    assert!(ok.is_ok(), "{ok:?}");
}

#[test]
fn names_in_energies() {
    let e = two_dof()
        .with_energies(Some("1/2*m*x3'^2"), None, EquilibriumText::Origin)
        .unwrap_err()
        .to_string();
    assert!(e.contains("unknown name `x3'`") && e.contains("x1'"), "{e}");
    // The potential cannot depend on velocities.
    let e = two_dof()
        .with_energies(
            Some("1/2*m*x1'^2"),
            Some("k*x1'^2"),
            EquilibriumText::Origin,
        )
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("unknown name `x1'`") && e.contains("potential"),
        "{e}"
    );
}

#[test]
fn negative_cross_terms_are_quadratic_forms() {
    // ∂T/∂x1' at rest simplifies to −(+0) = −0, which is zero too.
    let m = two_dof()
        .with_energies(
            Some("1/2*m*x1'^2 - k/100*x1'*x2' + 1/2*m*x2'^2"),
            Some("1/2*k*(x1^2 + x2^2)"),
            EquilibriumText::Origin,
        )
        .unwrap();
    let s = m.assemble().unwrap();
    assert_eq!(s.mass_matrix[(0, 1)], -0.5);
    assert_eq!(s.mass_matrix[(0, 0)], 2.0);
}

#[test]
fn a_parameter_may_not_share_a_coordinates_name_in_energies() {
    let e = Model::new("t", &["x"])
        .unwrap()
        .with_parameter("x", "2")
        .unwrap()
        .with_energies(Some("1/2*x'^2"), Some("1/2*x^2"), EquilibriumText::Origin)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`x`") && e.contains("parameter and a coordinate"),
        "{e}"
    );
}

#[test]
fn an_infinite_force_is_not_an_equilibrium() {
    let e = Model::new("t", &["x"])
        .unwrap()
        .with_energies(Some("1/2*x'^2"), Some("1/x"), EquilibriumText::Origin)
        .unwrap()
        .equilibrium()
        .unwrap_err()
        .to_string();
    assert!(e.contains("∂U/∂x"), "{e}");
}
