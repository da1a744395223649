//! The named choices of the library enums (`beatlab::choice`): every list
//! names each variant once, reads back, and describes it in one line.

use beatlab::choice::Choice;
use beatlab::facade::SweepLayout;
use beatlab::frf::FrfKind;
use beatlab::spectrum::Window;
use beatlab::study::Quantity;
use beatlab::units::FrequencyUnit;

fn check<T: Choice + std::fmt::Debug>(names: &[&str]) {
    assert_eq!(T::names(), names);
    for &c in T::ALL {
        assert_eq!(T::from_name(c.name()), Some(c));
        assert!(!c.describe().is_empty() && !c.describe().ends_with('.'));
    }
    assert_eq!(T::from_name("nonsense"), None);
    assert_eq!(T::from_name(&names[0].to_uppercase()), None);
}

#[test]
fn every_list_names_each_variant_once_and_reads_back() {
    check::<FrfKind>(&["receptance", "mobility", "accelerance"]);
    check::<Window>(&["hann", "rect"]);
    check::<Quantity>(&[
        "beat-period",
        "omega1",
        "omega2",
        "separation",
        "frequency1",
        "frequency2",
        "beat-frequency",
        "zeta1",
        "zeta2",
        "damped-beat-period",
    ]);
    check::<FrequencyUnit>(&["hz", "rad/s", "rpm", "cpm"]);
    check::<SweepLayout>(&["points", "columns"]);
    assert_eq!(FrequencyUnit::Rpm.to_string(), "rpm");
    assert_eq!(FrfKind::Mobility.to_string(), "mobility");
    assert_eq!(Quantity::Zeta1.to_string(), "zeta1");
    assert_eq!(Window::Rectangular.to_string(), "rect");
}
