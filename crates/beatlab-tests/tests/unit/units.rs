//! Moved from `crates/beatlab/src/units/mod.rs` (its `tests` module; issue 27: the library compiles once).
//!
//! Tests of quantities: the unit table's closed forms, round trips, the
//! prefix rule's ambiguities, turns and radians.

use beatlab::units::*;

fn si(t: &str) -> f64 {
    parse_quantity("x", t, None).unwrap().si
}

#[test]
fn paper_units() {
    assert_eq!(si("20 N/cm"), 2000.0);
    assert_eq!(si("40 cm"), 0.4);
    assert_eq!(si("8 kg"), 8.0);
    assert_eq!(si("800 g"), 0.8);
    assert_eq!(si("3 kN/m"), 3000.0);
    assert_eq!(si("5 ms"), 0.005);
    assert_eq!(si("2.5e3"), 2500.0);
    assert_eq!(si("1 kg*m^2"), 1.0);
    assert_eq!(si("1 kg·m²"), 1.0);
    assert!((si("180 deg") - std::f64::consts::PI).abs() < 1e-15);
}

#[test]
fn dimensions_are_checked() {
    let q = parse_quantity("c1", "20 N/cm", Some(Dimension::STIFFNESS)).unwrap();
    assert_eq!(q.dimension, Some(Dimension::STIFFNESS));
    let e = parse_quantity("duration", "20 N/cm", Some(Dimension::TIME)).unwrap_err();
    assert!(e.to_string().contains("a time (s)"), "{e}");
    assert!(e.to_string().contains("a stiffness (N/m)"), "{e}");
    // A pressure given for a stiffness is named as one (psi is lbf/in²).
    let e = parse_quantity("c1", "1 psi", Some(Dimension::STIFFNESS)).unwrap_err();
    assert!(e.to_string().contains("a pressure or stress (Pa"), "{e}");
    assert_eq!(Dimension::new(1, -1, -2).si_unit(), "Pa");
    // rad is dimensionless: rad/s is a frequency.
    let q = parse_quantity("w", "3 rad/s", Some(Dimension::FREQUENCY)).unwrap();
    assert_eq!(q.si, 3.0);
}

#[test]
fn bad_quantities() {
    let e = parse_quantity("c1", "20 N/cn", None).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("`cn`") && msg.contains("did you mean `cm`"),
        "{msg}"
    );
    assert!(parse_quantity("c1", "abc", None).is_err());
    assert!(matches!(
        parse_quantity("c1", "inf", None),
        Err(beatlab::Error::Model(
            beatlab::error::ModelError::NonFinite { .. }
        ))
    ));
    assert!(parse_quantity("c1", "1 m^x", None).is_err());
}

fn dim(t: &str) -> Option<Dimension> {
    parse_quantity("x", t, None).unwrap().dimension
}

/// Relative agreement to a few ulps (a product of two or three rounded factors).
fn close(got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 4.0 * f64::EPSILON * want.abs(),
        "{got} vs {want}"
    );
}

#[test]
fn imperial_units_are_their_exact_definitions() {
    let g0 = 9.80665;
    let lb = 0.45359237;
    assert_eq!(si("1 lb"), lb);
    assert_eq!(si("1 in"), 0.0254);
    assert_eq!(si("1 ft"), 0.3048);
    assert_eq!(si("1 yd"), 0.9144);
    assert_eq!(si("1 mi"), 1609.344);
    assert_eq!(si("16 oz"), lb);
    assert_eq!(si("1 lbf"), lb * g0);
    close(si("1 kip"), 1000.0 * lb * g0);
    close(si("1 slug"), lb * g0 / 0.3048);
    close(si("1 psi"), lb * g0 / (0.0254 * 0.0254));
    close(si("1 ksi"), 1000.0 * si("1 psi"));
    // 1 slug = 1 lbf·s²/ft and 1 psi = 1 lbf/in², as products of symbols.
    close(si("1 lbf*s^2/ft"), si("1 slug"));
    close(si("1 lbf/in^2"), si("1 psi"));
    // The case and the usual compound units.
    close(si("25 lbf/in"), 25.0 * lb * g0 / 0.0254);
    close(si("2 lbf·s/in"), 2.0 * lb * g0 / 0.0254);
    close(si("3 lb·in²"), 3.0 * lb * 0.0254 * 0.0254);
    close(si("4 in·lbf/rad"), 4.0 * 0.0254 * lb * g0);
    assert_eq!(dim("1 lbf/in"), Some(Dimension::STIFFNESS));
    assert_eq!(dim("1 lbf*s/in"), Some(Dimension::new(1, 0, -1)));
    assert_eq!(dim("1 lb*in^2"), Some(Dimension::new(1, 2, 0)));
    assert_eq!(dim("1 in*lbf/rad"), Some(Dimension::new(1, 2, -2)));
    assert_eq!(dim("1 slug"), Some(Dimension::MASS));
    assert_eq!(dim("1 psi"), Some(Dimension::new(1, -1, -2)));
    // Known conversions: 1 lbf ≈ 4.448 N, 1 psi ≈ 6894.76 Pa, 1 slug ≈ 14.59 kg.
    assert!((si("1 lbf") - 4.448_221_615_260_5).abs() < 1e-12);
    assert!((si("1 psi") - 6_894.757_293_168).abs() < 1e-8);
    assert!((si("1 slug") - 14.593_902_937_206).abs() < 1e-11);
}

#[test]
fn si_prefixes_follow_one_rule() {
    let cases = [
        ("1 ng", 1e-12),
        ("1 µg", 1e-9),
        ("1 ug", 1e-9),
        ("1 mg", 1e-6),
        ("1 Mg", 1e3),
        ("1 nm", 1e-9),
        ("1 um", 1e-6),
        ("1 µm", 1e-6),
        ("1 mm", 1e-3),
        ("1 cm", 1e-2),
        ("1 km", 1e3),
        ("1 Mm", 1e6),
        ("1 ns", 1e-9),
        ("1 µs", 1e-6),
        ("1 ms", 1e-3),
        ("1 ks", 1e3),
        ("1 mN", 1e-3),
        ("1 kN", 1e3),
        ("1 MN", 1e6),
        ("1 GN", 1e9),
        ("1 mJ", 1e-3),
        ("1 kJ", 1e3),
        ("1 kPa", 1e3),
        ("1 MPa", 1e6),
        ("1 GPa", 1e9),
        ("1 mHz", 1e-3),
        ("1 kHz", 1e3),
        ("1 MHz", 1e6),
        ("1 mrad", 1e-3),
        ("1 µrad", 1e-6),
    ];
    for (text, want) in cases {
        // The correctly rounded power of ten, not a product of two factors.
        assert_eq!(si(text), want, "{text}");
    }
    // The units of the paper and of earlier versions keep their values.
    assert_eq!(si("20 N/cm"), 20.0 / 1e-2);
    assert_eq!(si("0.5 ms"), 0.5 * 1e-3);
}

#[test]
fn ambiguous_spellings_are_settled_by_exact_symbols_first() {
    // min is the minute, not a milli-inch; mi the mile, not milli-something.
    assert_eq!(si("1 min"), 60.0);
    assert_eq!(dim("1 min"), Some(Dimension::TIME));
    assert_eq!(si("1 mi"), 1609.344);
    // mm is the millimetre, ms the millisecond (metre·second is m*s).
    assert_eq!(si("1 mm"), 1e-3);
    assert_eq!(dim("1 ms"), Some(Dimension::TIME));
    assert_eq!(dim("1 m*s"), Some(Dimension::new(0, 1, 1)));
    // t is the tonne and takes no prefix; kg takes none either.
    assert_eq!(si("1 t"), 1000.0);
    assert_eq!(si("1 Mg"), si("1 t"));
    // ft is the foot (f is no prefix); h the hour (h is no prefix).
    assert_eq!(si("1 ft"), 0.3048);
    assert_eq!(si("1 h"), 3600.0);
    // Pa is the pascal; g is the gram (not g₀).
    assert_eq!(si("1 Pa"), 1.0);
    assert_eq!(si("1 g"), 1e-3);
    // Not units: candela, poise, centisecond, a prefix on kg, two prefixes,
    // a prefix on a non-SI symbol, hecto.
    for bad in [
        "cd", "P", "cs", "mkg", "kkm", "kin", "klb", "hPa", "mmin", "krpm",
    ] {
        let e = parse_quantity("x", &format!("1 {bad}"), None).unwrap_err();
        assert!(
            e.to_string().contains(&format!("unknown unit `{bad}`")),
            "{bad}: {e}"
        );
    }
}

#[test]
fn quantities_round_trip_through_their_unit() {
    // v written in a unit, read back, divided by the unit's factor: v again
    // (to an ulp or two of the two roundings).
    let units = [
        "lb",
        "lbf",
        "in",
        "ft",
        "slug",
        "psi",
        "ksi",
        "kip",
        "oz",
        "yd",
        "mi",
        "lbf/in",
        "lbf*s/in",
        "lb*in^2",
        "in*lbf/rad",
        "N/mm",
        "kN*s/m",
        "g*cm^2",
        "MPa",
        "rpm",
        "cpm",
        "deg/s",
        "kHz",
        "min",
        "h",
        "t",
    ];
    for unit in units {
        let one = si(&format!("1 {unit}"));
        for v in [1e-3, 0.7, 25.0, 3.5e4] {
            let back = si(&format!("{v} {unit}")) / one;
            assert!(
                (back - v).abs() <= 2.0 * f64::EPSILON * v,
                "{v} {unit}: {back}"
            );
        }
    }
}

#[test]
fn turns_and_radians_convert_into_the_field_count() {
    use std::f64::consts::PI;
    let hz = |t: &str| parse_frequency("f", t, AngleCount::Turns).unwrap();
    let rad_s = |t: &str| parse_frequency("w", t, AngleCount::Radians).unwrap();
    // A field in Hz.
    assert_eq!(hz("3"), 3.0);
    assert_eq!(hz("3 Hz"), 3.0);
    assert_eq!(hz("3 s^-1"), 3.0);
    assert_eq!(hz("2 kHz"), 2000.0);
    assert_eq!(hz("60 rpm"), 1.0);
    assert_eq!(hz("120 cpm"), 2.0);
    assert_eq!(hz("5 rps"), 5.0);
    assert_eq!(hz("1 rev/s"), 1.0);
    assert_eq!(hz("1 cycle/min"), 1.0 / 60.0);
    close(hz("6.283185307179586 rad/s"), 1.0);
    close(hz("360 deg/s"), 1.0);
    // A field in rad/s.
    assert_eq!(rad_s("3"), 3.0);
    assert_eq!(rad_s("3 rad/s"), 3.0);
    assert_eq!(rad_s("3 s^-1"), 3.0);
    close(rad_s("1 Hz"), 2.0 * PI);
    close(rad_s("60 rpm"), 2.0 * PI);
    close(rad_s("60 cpm"), 2.0 * PI);
    close(rad_s("180 deg/s"), PI);
    // Round trip: Hz → rad/s → Hz through the output units.
    for f in [0.1, 2.97, 1e4] {
        let w = rad_s(&format!("{f} Hz"));
        close(FrequencyUnit::Hz.convert(w, AngleCount::Radians), f);
        close(FrequencyUnit::Rpm.convert(w, AngleCount::Radians), 60.0 * f);
        assert_eq!(FrequencyUnit::RadPerS.convert(w, AngleCount::Radians), w);
        close(FrequencyUnit::RadPerS.convert(f, AngleCount::Turns), w);
        assert_eq!(FrequencyUnit::Cpm.convert(f, AngleCount::Turns), 60.0 * f);
    }
    // The generic value counts each angle as written (what every field
    // without a count has always read): 3 Hz and 3 rad/s are both 3.
    assert_eq!(si("3 Hz"), 3.0);
    assert_eq!(si("3 rad/s"), 3.0);
    assert_eq!(si("60 rpm"), 1.0);
    // Angles: a revolution is 2π rad in a field counting radians.
    let q = parse_quantity("x0", "0.25 rev", None).unwrap();
    close(q.counted_in(AngleCount::Radians), PI / 2.0);
    assert_eq!(q.angle_count(), Some(AngleCount::Turns));
    let q = parse_quantity("x0", "90 deg", None).unwrap();
    close(q.counted_in(AngleCount::Turns), 0.25);
    assert_eq!(q.angle_count(), Some(AngleCount::Radians));
    assert_eq!(
        parse_quantity("x", "1 rev/rad", None)
            .unwrap()
            .angle_count(),
        None
    );
    assert_eq!(
        parse_quantity("x", "1 s^-1", None).unwrap().angle_count(),
        None
    );
    // Not a frequency: the error names the field, the value and the units.
    let e = parse_frequency("--freq START", "3 m", AngleCount::Turns)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("--freq START = \"3 m\"") && e.contains("Hz, rad/s, rpm, cpm"),
        "{e}"
    );
}

#[test]
fn an_unknown_unit_suggests_and_lists_the_known_ones() {
    for bad in ["furlong", "lbf/inch", "Nm"] {
        let e = parse_quantity("c1", &format!("25 {bad}"), None)
            .unwrap_err()
            .to_string();
        assert!(e.contains("known units:") && e.contains("lbf"), "{e}");
        assert!(e.contains("take the prefixes"), "{e}");
    }
    let e = parse_quantity("c1", "25 lbs/in", None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("`lbs`") && e.contains("did you mean `lb"), "{e}");
    let e = parse_quantity("c1", "3 kpa", None).unwrap_err().to_string();
    assert!(e.contains("did you mean `kPa`"), "{e}");
}

#[test]
fn the_unit_beside_hz_and_rad_s_is_rpm_or_cpm_else_hz() {
    use FrequencyUnit::{Cpm, Hz, RadPerS, Rpm};
    let beside = FrequencyUnit::beside_hz_and_rad_s;
    assert_eq!(
        [None, Some(Hz), Some(RadPerS), Some(Rpm), Some(Cpm)].map(beside),
        [Hz, Hz, Hz, Rpm, Cpm]
    );
    // Hz, the default of every output, is returned as it is.
    for f in [0.1, 2.97, 1e4, f64::INFINITY] {
        assert_eq!(Hz.convert(f, AngleCount::Turns), f);
    }
}
