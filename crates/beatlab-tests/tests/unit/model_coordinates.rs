//! Moved from `crates/beatlab/src/model/coordinates.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::__internals::model::coordinates::*;
use beatlab::__internals::sparse::matrix::PARALLEL_MIN_DIM;

#[test]
fn generated_names_are_made_only_when_asked_for_and_match_their_rule() {
    let c = Coordinates::generated("q", 12);
    assert_eq!(c.len(), 12);
    assert!(!c.made(), "len made the names");
    assert_eq!(c.position("q12"), Some(11));
    assert!(!c.made(), "position made the names");
    let want: Vec<String> = (1..=12).map(|i| format!("q{i}")).collect();
    assert_eq!(c.names(), &want[..]);
    for (i, name) in want.iter().enumerate() {
        assert_eq!(c.position(name), Some(i));
    }
}

#[test]
fn a_generated_position_refuses_what_the_list_does_not_hold() {
    let c = Coordinates::generated("x_", 100);
    for bad in [
        "x_0",
        "x_101",
        "x_007",
        "x_",
        "x_1a",
        "x_+1",
        "y_1",
        "x_-1",
        "X_1",
        "x_ 1",
        "x_99999999999999999999999",
    ] {
        assert_eq!(c.position(bad), None, "{bad}");
        assert!(!c.names().iter().any(|n| n == bad), "{bad}");
    }
    assert_eq!(c.position("x_100"), Some(99));
}

#[test]
fn a_written_position_is_the_index_of_the_name_in_the_list() {
    let names: Vec<String> = ["x2", "theta", "x10", "x1", "b", "a_1", "x"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let c = Coordinates::written(names.clone());
    for (i, name) in names.iter().enumerate() {
        assert_eq!(c.position(name), Some(i), "{name}");
    }
    for absent in ["", "x3", "X1", "a", "theta'", "zz", "x1 "] {
        assert_eq!(c.position(absent), None, "{absent}");
    }
    assert_eq!(Coordinates::written(Vec::new()).position("x"), None);
}

#[test]
fn lists_are_equal_by_their_names_however_made() {
    let written = Coordinates::written(vec!["q1".into(), "q2".into(), "q3".into()]);
    assert_eq!(Coordinates::generated("q", 3), written);
    assert_eq!(written, Coordinates::generated("q", 3));
    assert_ne!(Coordinates::generated("q", 4), written);
    assert_ne!(Coordinates::generated("p", 3), written);
    assert_ne!(
        Coordinates::generated("q", 3),
        Coordinates::generated("q", 2)
    );
    let clone = Coordinates::generated("q", 3).clone();
    assert_eq!(clone.len(), 3);
    assert_eq!(clone, written);
}

#[test]
fn generated_names_in_parallel_are_the_sequential_ones() {
    let n = PARALLEL_MIN_DIM + 3;
    let c = Coordinates::generated("m", n);
    assert_eq!(c.len(), n);
    assert_eq!(c.names()[0], "m1");
    assert_eq!(c.names()[n - 1], format!("m{n}"));
    assert!(c
        .names()
        .iter()
        .enumerate()
        .all(|(i, s)| *s == format!("m{}", i + 1)));
}
