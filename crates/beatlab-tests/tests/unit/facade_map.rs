//! Moved from `crates/beatlab/src/facade/map.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! [`Study::map`] against the closed form of two equal masses coupled by a
//! spring (T_b = 2π/(ω₂ − ω₁), ω₁² = k/m, ω₂² = (k + 2k2)/m), and the
//! row blocks of [`Study::map_plan`] against the whole map, bit for bit.

use crate::unit::facade_test_models::{study, PAIR};
use beatlab::__internals::facade::map::*;
use beatlab::facade::Spacing;
use beatlab::facade::Study;
use beatlab::units::FrequencyUnit;
use std::f64::consts::PI;

fn options(study: &Study) -> MapOptions {
    let m = study.model();
    MapOptions::new(
        ParamRange::parse("k2=1:50:7", Spacing::Linear, m).unwrap(),
        ParamRange::parse("k=50:500:5", Spacing::Log, m).unwrap(),
    )
}

#[test]
fn the_beat_period_map_is_the_closed_form() {
    let study = study(PAIR);
    let o = options(&study);
    let r = study.map(&o).unwrap();
    assert_eq!(r.summary.shape, [5, 7]);
    let (xs, ys) = (o.x.values(), o.y.values());
    for (i, k) in ys.iter().enumerate() {
        for (j, k2) in xs.iter().enumerate() {
            let want = 2.0 * PI / ((k + 2.0 * k2).sqrt() - k.sqrt());
            let got = r.values[i * 7 + j];
            assert!(
                (got - want).abs() < 1e-12 * want,
                "k = {k}, k2 = {k2}: {got} s"
            );
        }
    }
}

#[test]
fn row_blocks_are_the_rows_of_the_whole_map() {
    let study = study(PAIR);
    let o = MapOptions {
        quantity: Quantity::Omega2,
        ..options(&study)
    };
    let whole = study.map(&o).unwrap().values;
    let plan = study.map_plan(&o).unwrap();
    let mut block = vec![f64::NAN; 2 * 7];
    plan.values_into(2..4, &mut block).unwrap();
    assert_eq!(block, whole[2 * 7..4 * 7]);
    assert!(plan.values_into(4..6, &mut block).is_err());
}

#[test]
fn frequencies_in_hz_and_in_any_unit_are_the_angular_map_converted() {
    let study = study(PAIR);
    let map = |quantity, units| {
        study
            .map(&MapOptions {
                quantity,
                units,
                ..options(&study)
            })
            .unwrap()
    };
    let w1 = map(Quantity::Omega1, None);
    let f1 = map(Quantity::Frequency1, None);
    let rpm = map(Quantity::Omega1, Some(FrequencyUnit::Rpm));
    let hz = map(Quantity::Omega1, Some(FrequencyUnit::Hz));
    assert_eq!((w1.summary.unit, f1.summary.unit), ("rad/s", "Hz"));
    assert_eq!(rpm.summary.unit, "rpm");
    // f = ω/2π bit for bit (the rule of `modes`), rpm = 60·f.
    for (i, &w) in w1.values.iter().enumerate() {
        assert_eq!(f1.values[i], w / (2.0 * std::f64::consts::PI));
        assert_eq!(hz.values[i], f1.values[i]);
        assert_eq!(rpm.values[i], 60.0 * f1.values[i]);
    }
    assert_eq!(
        f1.summary.min,
        Some(f1.values.iter().copied().fold(f64::INFINITY, f64::min))
    );
    // The beat frequency is 1/T_b.
    let tb = map(Quantity::BeatPeriod, None).values;
    let fb = map(Quantity::BeatFrequency, None).values;
    for (t, f) in tb.iter().zip(&fb) {
        assert!((t * f - 1.0).abs() < 1e-12, "{t} · {f}");
    }
    // A unit of frequency on a time is refused, naming both.
    let e = study
        .map_plan(&MapOptions {
            units: Some(FrequencyUnit::Rpm),
            ..options(&study)
        })
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--units rpm") && e.contains("beat-period"),
        "{e}"
    );
}
