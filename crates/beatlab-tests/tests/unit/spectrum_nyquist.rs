//! Moved from `crates/beatlab/src/spectrum/nyquist.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::spectrum::nyquist::*;

#[test]
fn aliases_fold_into_the_band() {
    // Δt = 0.1 s: f_N = 5 Hz, f_s = 10 Hz.
    let c = NyquistCheck::new(
        [(1, 2.968523215), (2, 5.710819383), (3, 13.0), (4, 5.0)],
        0.1,
    );
    assert_eq!(c.nyquist_hz, 5.0);
    assert_eq!(c.peaks_and_phases, Comparison::Withheld);
    let got: Vec<(usize, f64)> = c
        .at_or_above_nyquist
        .iter()
        .map(|m| (m.mode, m.alias_hz))
        .collect();
    assert_eq!(got.len(), 3);
    assert_eq!(got[0], (4, 5.0));
    assert_eq!(got[1].0, 2);
    assert!((got[1].1 - 4.289180617).abs() < 1e-12, "{got:?}");
    assert_eq!(got[2].0, 3);
    assert!((got[2].1 - 3.0).abs() < 1e-12, "{got:?}");
    assert_eq!(c.largest_dt_s(), Some(0.5 / 13.0));
    let ok = NyquistCheck::new([(1, 2.9), (2, 4.99)], 0.1);
    assert_eq!(ok.peaks_and_phases, Comparison::Made);
    assert!(ok.at_or_above_nyquist.is_empty() && ok.largest_dt_s().is_none());
}
