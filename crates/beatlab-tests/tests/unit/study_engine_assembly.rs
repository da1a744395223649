//! Moved from `crates/beatlab/src/study/engine/assembly.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::study::engine::assembly::*;
use beatlab::model::Model;

/// The paper's T and c3 as energies, c1 and c2 as springs: sweeping c1,
/// c2 leaves the energies' part static.
const MIXED: &str = r#"
coordinates = ["x1", "x2"]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2 + 1/2*m3*(x1' + x2'/2)^2 + 1/2*(m3*R^2/2)*((x1' + x2'/2)/R)^2"
potential = "1/2*c3*(x1 + x2/2)^2"
[parameters]
m1 = 2
m2 = 3
m3 = 8
R = 0.4
c1 = 2000
c2 = 4000
c3 = 3000
[[spring]]
value = "c1"
stretch = { x1 = 1 }
[[spring]]
value = "c2"
stretch = { x2 = 1 }
"#;

#[test]
fn matches_the_model_assembly() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");
    for (name, swept) in [
        ("paper", ["c1", "c2"]),
        ("paper", ["m3", "R"]),
        ("chain", ["k", "m"]),
        // Energies that vary with the swept parameters (re-linearised per point)…
        ("double-pendulum.toml", ["m2", "L2"]),
        ("pendulum-pushed.toml", ["F", "L"]),
        // …and energies that do not (their linearisation is static).
        ("mixed", ["c1", "c2"]),
    ] {
        let model = match name {
            "mixed" => Model::from_toml(MIXED).unwrap(),
            n if n.ends_with(".toml") => Model::load(&format!("{dir}{n}")).unwrap(),
            n => Model::load(n).unwrap(),
        };
        let idx: Vec<usize> = swept
            .iter()
            .map(|s| model.parameter_index(s).unwrap())
            .collect();
        let p = Parametric::new(&model, &idx).unwrap();
        assert_eq!(p.energies_vary, name.ends_with(".toml"), "{name}");
        let n = p.dof();
        let (mut m, mut k) = (vec![0.0; n * n], vec![0.0; n * n]);
        let mut s = p.scratch();
        for at in [[1.5, 2.5], [700.0, 0.3], [3.0, 9000.0]] {
            p.assemble(&at, &mut s, &mut m, &mut k).unwrap();
            let mut params = model.parameter_values();
            params[idx[0]] = at[0];
            params[idx[1]] = at[1];
            let (m0, k0) = model.assemble_with(&params).unwrap();
            for (a, b) in m
                .iter()
                .chain(&k)
                .zip(m0.as_slice().iter().chain(k0.as_slice()))
            {
                assert!(
                    (a - b).abs() <= 1e-14 * b.abs().max(1.0),
                    "{name}: {a} vs {b}"
                );
            }
        }
    }
}

#[test]
fn checks_values_at_each_point() {
    let model = Model::load("paper").unwrap();
    let p = Parametric::new(&model, &[model.parameter_index("m1").unwrap()]).unwrap();
    assert!(!p.mass_constant());
    let (mut m, mut k) = (vec![0.0; 4], vec![0.0; 4]);
    let e = p
        .assemble(&[-1.0], &mut p.scratch(), &mut m, &mut k)
        .unwrap_err();
    assert!(
        matches!(e, beatlab::Error::Model(beatlab::error::ModelError::NonPositiveInertia { value, .. }) if value == -1.0),
        "{e}"
    );
}
