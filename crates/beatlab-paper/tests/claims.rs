//! The rules the claims use, on models with closed forms.

#[path = "../../beatlab-tests/tests/common/mod.rs"]
mod common;
use beatlab::model::Model;
use beatlab::study::{ParamRange, Spacing};
use beatlab_paper::{entry, frequency_spread, paper_numbers};
use common::*;

#[test]
fn frequency_spread_of_the_pendulums_is_the_closed_form() {
    // Two pendulums coupled by a spring k (models/pendulums.toml), k from 0 to 30 N/m.
    let model = Model::from_path(&model_path("pendulums.toml")).unwrap();
    let range = ParamRange::parse("k=0:30:4", Spacing::Linear, &model).unwrap();
    let sweep = beatlab::Study::new(model.clone())
        .sweep(&range, &Default::default())
        .unwrap();
    // The spread of ω over the sweep: ω1 does not depend on k, ω2 does.
    assert!(frequency_spread(&sweep, 0) <= 1e-15);
    let (lo, hi) = (
        pendulum_omegas(&model, 0.0)[1],
        pendulum_omegas(&model, 30.0)[1],
    );
    assert_rel(
        frequency_spread(&sweep, 1),
        (hi - lo) / hi,
        1e-12,
        "ω2 spread",
    );
}

/// Moved from `src/numbers.rs` (the crate has no unit-test harness, issue 27).
#[test]
fn every_printed_number_matches_and_a_wrong_one_would_not() {
    let r = beatlab::Study::new(Model::load("paper").unwrap())
        .modes(&Default::default())
        .unwrap();
    let table = paper_numbers(&r);
    assert_eq!(table.len(), 21);
    for row in &table {
        assert!(row.matches, "{row:?}");
    }
    assert!(!entry("x", 18.6518, 18.65186, 4, "").matches);
    assert!(entry("x", 18.6518, 18.65184, 4, "").matches);
}
