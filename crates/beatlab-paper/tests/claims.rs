//! The rules the claims use, on models with closed forms.

#[path = "../../beatlab/tests/common/mod.rs"]
mod common;
use beatlab::model::Model;
use beatlab::study::{ParamRange, Spacing};
use beatlab_paper::frequency_spread;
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
