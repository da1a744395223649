//! Moved from `crates/beatlab/src/study/range.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Tests of `range.rs`.

use beatlab::model::Model;
use beatlab::study::range::*;

fn paper() -> Model {
    Model::load("paper").unwrap()
}

#[test]
fn parses_units_and_spacing() {
    let r = ParamRange::parse("c3=1 N/cm:1000 N/cm:200", Spacing::Linear, &paper()).unwrap();
    assert_eq!((r.start(), r.stop(), r.count()), (100.0, 100_000.0, 200));
    assert_eq!(r.unit(), "N/m");
    let v = r.values();
    assert_eq!((v[0], v[199]), (100.0, 100_000.0));
    assert!((v[1] - (100.0 + 99_900.0 / 199.0)).abs() < 1e-9);
    let r = ParamRange::parse("c1=10:1000:3", Spacing::Log, &paper()).unwrap();
    assert!((r.value(1) - 100.0).abs() < 1e-12);
    // Descending ranges are fine.
    let r = ParamRange::parse("m1=3 kg:1 kg:3", Spacing::Linear, &paper()).unwrap();
    assert_eq!(r.values(), vec![3.0, 2.0, 1.0]);
}

#[test]
fn rejects_bad_ranges() {
    let m = paper();
    let err = |t: &str, s| ParamRange::parse(t, s, &m).unwrap_err();
    let lin = Spacing::Linear;
    assert!(matches!(
        err("c1=1:2:1", lin),
        beatlab::Error::Study(beatlab::error::StudyError::RangeCount { count: 1, .. })
    ));
    assert!(
        matches!(err("c1=5:5:10", lin), beatlab::Error::Study(beatlab::error::StudyError::EmptyRange { value, .. }) if value == 5.0)
    );
    assert!(matches!(
        err("c1=inf:5:10", lin),
        beatlab::Error::Model(beatlab::error::ModelError::NonFinite { .. })
    ));
    assert!(matches!(
        err("c1=1e400:5:10", lin),
        beatlab::Error::Model(beatlab::error::ModelError::NonFinite { .. })
    ));
    assert!(matches!(
        err("c1=0:5:10", Spacing::Log),
        beatlab::Error::Study(beatlab::error::StudyError::LogRangeNotPositive { .. })
    ));
    assert!(matches!(
        err("c1=1:5:2000000", lin),
        beatlab::Error::Study(beatlab::error::StudyError::TooManyPoints { .. })
    ));
    assert!(matches!(
        err("c1=1:5:2.5", lin),
        beatlab::Error::Study(beatlab::error::StudyError::BadRange { .. })
    ));
    assert!(matches!(
        err("c1=1:5", lin),
        beatlab::Error::Study(beatlab::error::StudyError::BadRange { .. })
    ));
    assert!(matches!(
        err("c1", lin),
        beatlab::Error::Study(beatlab::error::StudyError::BadRange { .. })
    ));
    let e = err("c4=1:5:3", lin);
    assert!(
        e.to_string()
            .contains("`c4` in the range; did you mean `c1`?"),
        "{e}"
    );
    let e = err("c1=1 kg:5 kg:3", lin);
    assert!(
        matches!(
            e,
            beatlab::Error::Model(beatlab::error::ModelError::WrongDimension { .. })
        ),
        "{e}"
    );
}
