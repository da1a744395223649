//! Unit tests of energies in a model: the quadratic-form proof and its
//! errors, and the names an energy may use.

use crate::model::{EquilibriumText, Model};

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
