//! Moved from `crates/beatlab/src/facade/sweep/dense.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::facade::sweep::dense::*;
use beatlab::model::Model;
use beatlab::study::range::ParamRange;
use beatlab::study::Spacing;

#[test]
fn too_many_points() {
    let model = Model::load("paper").unwrap();
    let r = ParamRange::parse("c1=1:2:100001", Spacing::Linear, &model).unwrap();
    assert!(matches!(
        run(&model, &r, None),
        Err(beatlab::Error::Study(
            beatlab::error::StudyError::TooManyPoints { .. }
        ))
    ));
}

#[test]
fn errors_name_the_point() {
    let model = Model::load("paper").unwrap();
    let r = ParamRange::parse("m1=1:0:2", Spacing::Linear, &model).unwrap();
    let e = run(&model, &r, None).unwrap_err();
    // The point is this level's message; the cause is its source, and
    // the report shows each once.
    assert_eq!(e.to_string(), "at m1 = 0 kg");
    let report = e.report();
    assert!(report.starts_with("at m1 = 0 kg: "), "{report}");
    assert!(
        matches!(
            e.root(),
            beatlab::Error::Model(beatlab::error::ModelError::NonPositiveInertia { .. })
        ),
        "{report}"
    );
    assert_eq!(report.matches("must be > 0").count(), 1, "{report}");
}
