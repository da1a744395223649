//! Unit tests of tick choice (linear, index, log) and tick labels: nice
//! steps, counts, ticks inside the range, degenerate, tiny, huge and
//! negative ranges, multipliers and compact value labels.
//!
//! Moved from `crates/beatlab-plot/src/ticks/tests.rs` (issue 27: the library compiles once).

use beatlab_plot::__internals::series::Scale;
use beatlab_plot::__internals::ticks::*;

#[test]
fn index_ticks_are_whole_numbers() {
    for (lo, hi) in [(0.8, 2.2), (0.5, 10.5), (0.6, 1.4), (-3.0, 250.0)] {
        let all = candidates(Scale::Index, lo, hi);
        assert!(!all.is_empty(), "{lo}..{hi}");
        for t in all {
            assert!(!t.major.is_empty(), "{lo}..{hi}");
            for tick in &t.major {
                assert_eq!(tick.pos.fract(), 0.0, "{lo}..{hi}: {}", tick.pos);
                assert!(!tick.label.contains('.'), "{}", tick.label);
            }
        }
    }
    let first = &candidates(Scale::Index, 0.8, 2.2)[0];
    let at: Vec<f64> = first.major.iter().map(|t| t.pos).collect();
    assert_eq!(at, vec![1.0, 2.0]);
}

#[test]
fn linear_ticks_are_nice() {
    let t = &candidates(Scale::Linear, 0.0, 1.0)[0];
    assert!(t.major.len() >= 5 && t.major.len() <= 12);
    let sparse = candidates(Scale::Linear, -0.3, 2.7).pop().unwrap();
    let labels: Vec<_> = sparse.major.iter().map(|t| t.label.as_str()).collect();
    assert!(labels.len() <= 3, "{labels:?}");
}

#[test]
fn large_values_get_a_multiplier() {
    let t = &candidates(Scale::Linear, 0.0, 5e4)[0];
    assert_eq!(t.multiplier.as_deref(), Some("×10³"));
    assert!(t.major.iter().any(|t| t.label == "50"));
    let t = &candidates(Scale::Linear, -2e-3, 2e-3)[0];
    assert_eq!(t.multiplier.as_deref(), Some("×10⁻³"));
    assert!(t.major.iter().any(|t| t.label == "−2" || t.label == "−2.0"));
}

#[test]
fn log_ticks_at_decades() {
    let t = &candidates(Scale::Log10, 0.0, 3.0)[0];
    let labels: Vec<_> = t.major.iter().map(|t| t.label.as_str()).collect();
    assert_eq!(labels, ["10⁰", "10¹", "10²", "10³"]);
    assert_eq!(t.minor.len(), 24);
    let wide = candidates(Scale::Log10, -16.0, 0.0);
    assert!(wide.iter().any(|t| t.major.len() <= 5));
    let narrow = &candidates(Scale::Log10, 2.4f64.log10(), 8.0f64.log10())[0];
    assert!(narrow.major.len() >= 2);
    let tiny = &candidates(Scale::Log10, 300f64.log10(), 420f64.log10())[0];
    assert!(tiny.major.len() >= 2, "{tiny:?}");
    let one = candidates(Scale::Log10, 3.0, 4.0);
    let labels: Vec<_> = one[1].major.iter().map(|t| t.label.as_str()).collect();
    assert_eq!(labels, ["10³", "2×10³", "5×10³", "10⁴"]);
}

#[test]
fn values_format_compactly() {
    assert_eq!(format_value(0.5), "0.5");
    assert_eq!(format_value(1234.0), "1234");
    assert_eq!(format_value(2e5), "2×10⁵");
    assert_eq!(format_value(1e-6), "10⁻⁶");
    assert_eq!(format_value(-2.5e-4), "−2.5×10⁻⁴");
    assert_eq!(superscript(-12), "⁻¹²");
}

#[test]
fn degenerate_ranges_are_widened() {
    assert_eq!(padded_range(Scale::Linear, 0.0, 0.0), (-1.0, 1.0));
    let (lo, hi) = padded_range(Scale::Linear, 5.0, 5.0);
    assert!(lo < 5.0 && hi > 5.0);
    assert_eq!(nondegenerate(Scale::Log10, 1.0, 1.0), (0.5, 1.5));
}

/// Inverse of [`superscript`] followed by `10^k`: "×10⁻³" → 1e-3.
fn multiplier_value(m: &Option<String>) -> f64 {
    let Some(m) = m else { return 1.0 };
    let digits: String = m
        .trim_start_matches("×10")
        .chars()
        .map(|c| match "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c) {
            Some(d) => char::from_digit(d as u32, 10).unwrap(),
            None => '-',
        })
        .collect();
    10f64.powi(digits.parse().unwrap())
}

fn positions(t: &Ticks) -> Vec<f64> {
    t.major.iter().map(|t| t.pos).collect()
}

fn labels(t: &Ticks) -> Vec<&str> {
    t.major.iter().map(|t| t.label.as_str()).collect()
}

/// Every linear candidate: 1..=12 ticks, equally spaced by a step
/// m × 10ᵏ with m ∈ {1, 2, 2.5, 5}, inside the range, labelled with the
/// tick value (times the multiplier); candidates run dense to sparse.
fn assert_nice_linear(lo: f64, hi: f64) {
    let all = candidates(Scale::Linear, lo, hi);
    assert!(!all.is_empty(), "{lo}..{hi}: no candidates");
    let mut last_count = usize::MAX;
    for t in &all {
        let at = positions(t);
        assert!((1..=12).contains(&at.len()), "{lo}..{hi}: {at:?}");
        assert!(at.len() <= last_count, "{lo}..{hi}: not dense to sparse");
        last_count = at.len();
        let unit = multiplier_value(&t.multiplier);
        for tick in &t.major {
            let shown: f64 = tick.label.replace('−', "-").parse().unwrap();
            assert!(
                (shown * unit - tick.pos).abs() <= 1e-9 * (hi - lo),
                "{lo}..{hi}: label {} × {unit} at {}",
                tick.label,
                tick.pos
            );
        }
        if at.len() < 2 {
            continue;
        }
        let step = at[1] - at[0];
        let mantissa = step / 10f64.powf(step.log10().floor());
        assert!(
            [1.0, 2.0, 2.5, 5.0, 10.0]
                .iter()
                .any(|m| (mantissa - m).abs() < 1e-9),
            "{lo}..{hi}: step {step}"
        );
        for w in at.windows(2) {
            assert!(((w[1] - w[0]) - step).abs() <= 1e-9 * step, "{at:?}");
        }
        let slack = 1e-9 * step;
        assert!(
            at[0] >= lo - slack && at[at.len() - 1] <= hi + slack,
            "{at:?}"
        );
        // No nice tick is missing at either end.
        assert!(at[0] - step < lo - slack && at[at.len() - 1] + step > hi + slack);
    }
}

#[test]
fn linear_steps_are_one_two_five() {
    for (lo, hi) in [
        (0.0, 1.0),
        (-7.3, -2.1),
        (-1e-3, 4e-3),
        (2e-9, 8e-9),
        (0.0, 3e12),
        (-5e7, 5e7),
        (1e6, 1e6 + 3.0),
        (0.1, 0.9),
        (-123.4, 567.8),
    ] {
        assert_nice_linear(lo, hi);
    }
}

#[test]
fn linear_candidates_hand_computed() {
    // [0, 1]: steps 0.1, 0.2, 0.25, 0.5, 1.
    let all = candidates(Scale::Linear, 0.0, 1.0);
    let steps: Vec<f64> = all
        .iter()
        .map(|t| t.major[1].pos - t.major[0].pos)
        .collect();
    assert_eq!(steps.len(), 5);
    for (s, want) in steps.iter().zip([0.1, 0.2, 0.25, 0.5, 1.0]) {
        assert!((s - want).abs() < 1e-12, "{steps:?}");
    }
    assert_eq!(
        labels(&all[0]),
        ["0.0", "0.1", "0.2", "0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1.0"]
    );
    assert_eq!(labels(&all[2]), ["0.00", "0.25", "0.50", "0.75", "1.00"]);
    assert_eq!(labels(&all[4]), ["0", "1"]);
    assert!(all
        .iter()
        .all(|t| t.multiplier.is_none() && t.minor.is_empty()));

    // A negative range: steps 0.5, 1, 2; typographic minus signs.
    let neg = candidates(Scale::Linear, -7.3, -2.1);
    assert_eq!(neg.len(), 3);
    assert_eq!(neg[0].major.len(), 10);
    assert_eq!(labels(&neg[1]), ["−7", "−6", "−5", "−4", "−3"]);
    assert_eq!(labels(&neg[2]), ["−6", "−4"]);

    // Huge values: labels in units of 10¹².
    let huge = candidates(Scale::Linear, 0.0, 3e12);
    assert_eq!(huge.len(), 3);
    assert_eq!(huge[0].multiplier.as_deref(), Some("×10¹²"));
    assert_eq!(
        labels(&huge[0]),
        ["0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0"]
    );
    assert_eq!(labels(&huge[1]), ["0", "1", "2", "3"]);

    // Tiny values: labels in units of 10⁻⁹.
    let tiny = candidates(Scale::Linear, 2e-9, 8e-9);
    assert!(tiny
        .iter()
        .all(|t| t.multiplier.as_deref() == Some("×10⁻⁹")));
    let last = tiny.last().unwrap();
    assert_eq!(labels(last), ["5"]);
    assert!(tiny.iter().any(|t| labels(t) == ["2", "4", "6", "8"]));

    // Around a large offset the labels keep the digits that differ.
    let offset = candidates(Scale::Linear, 1e6, 1e6 + 3.0);
    assert_eq!(offset[0].multiplier.as_deref(), Some("×10⁶"));
    assert!(offset
        .iter()
        .any(|t| labels(t) == ["1.000000", "1.000001", "1.000002", "1.000003"]));
}

#[test]
fn degenerate_and_invalid_ranges_give_no_ticks() {
    for (lo, hi) in [
        (3.0, 3.0),
        (2.0, 1.0),
        (f64::NAN, 1.0),
        (0.0, f64::INFINITY),
    ] {
        assert!(candidates(Scale::Linear, lo, hi).is_empty(), "{lo}..{hi}");
        assert_eq!(choose(Scale::Linear, lo, hi, |_| true), Ticks::default());
    }
    // Constant data are widened first, then get proper ticks.
    let (lo, hi) = padded_range(Scale::Linear, 5.0, 5.0);
    assert_eq!((lo, hi), (4.5, 5.5));
    let t = choose(Scale::Linear, lo, hi, |t| t.major.len() <= 6);
    assert_eq!(labels(&t), ["4.6", "4.8", "5.0", "5.2", "5.4"]);
}

#[test]
fn choose_takes_the_densest_fitting_candidate() {
    let all = candidates(Scale::Linear, 0.0, 1.0);
    let t = choose(Scale::Linear, 0.0, 1.0, |t| t.major.len() <= 6);
    assert_eq!(t, all[1]);
    // Nothing fits: the sparsest.
    let t = choose(Scale::Linear, 0.0, 1.0, |_| false);
    assert_eq!(t, all[4]);
}

#[test]
fn log_candidates_hand_computed() {
    // 0.2 … 30: mantissa sets {1..9}, {1, 2, 5}, {1, 3}, {1}, then decades.
    let (lo, hi) = (0.2f64.log10(), 30f64.log10());
    let all = candidates(Scale::Log10, lo, hi);
    assert_eq!(all.len(), 5);
    assert_eq!(all[0].major.len(), 20);
    assert_eq!(labels(&all[1]), ["0.2", "0.5", "1", "2", "5", "10", "20"]);
    assert_eq!(all[1].minor.len(), 13);
    assert_eq!(labels(&all[2]), ["0.3", "1", "3", "10", "30"]);
    assert_eq!(labels(&all[3]), ["1", "10"]);
    assert_eq!(labels(&all[4]), ["10⁰", "10¹"]);
    assert_eq!(positions(&all[4]), [0.0, 1.0]);
    assert_eq!(all[4].minor.len(), 18);
    for t in &all {
        let at = positions(t);
        assert!(at.windows(2).all(|w| w[0] < w[1]), "{at:?}");
        assert!(at
            .iter()
            .chain(&t.minor)
            .all(|&p| p >= lo - 1e-9 && p <= hi + 1e-9));
    }
    for (tick, m) in all[1]
        .major
        .iter()
        .zip([0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0])
    {
        assert!((tick.pos - f64::log10(m)).abs() < 1e-12);
    }

    // Sixteen decades: every 1, 2, 3, 4, 5, 10 decades; the minor ticks are
    // the skipped decades.
    let wide = candidates(Scale::Log10, -16.0, 0.0);
    let counts: Vec<usize> = wide.iter().map(|t| t.major.len()).collect();
    assert_eq!(counts, [17, 9, 6, 5, 4, 2]);
    assert!(wide[0].minor.is_empty());
    assert_eq!(wide[1].minor.len(), 8);
    assert_eq!(labels(&wide[5]), ["10⁻¹⁰", "10⁰"]);
    assert_eq!(labels(&wide[3]), ["10⁻¹⁶", "10⁻¹²", "10⁻⁸", "10⁻⁴", "10⁰"]);

    // Tiny and huge magnitudes inside one decade: m×10ᵏ labels.
    let small = candidates(Scale::Log10, -7.0, -6.0);
    assert_eq!(labels(&small[1]), ["10⁻⁷", "2×10⁻⁷", "5×10⁻⁷", "10⁻⁶"]);
    let big = candidates(Scale::Log10, 9.0, 9.5);
    assert_eq!(labels(&big[1]), ["10⁹", "2×10⁹"]);
}

#[test]
fn narrow_log_ranges() {
    // 300 … 420 holds the mantissa ticks 3 and 4 × 10² only.
    let (lo, hi) = (300f64.log10(), 420f64.log10());
    let all = candidates(Scale::Log10, lo, hi);
    assert_eq!(all.len(), 1);
    assert_eq!(labels(&all[0]), ["300", "400"]);
    assert_eq!(positions(&all[0]), [300f64.log10(), 400f64.log10()]);
    // 310 … 390 holds none: linear ticks in data space, steps 10, 20, 25, 50.
    let all = candidates(Scale::Log10, 310f64.log10(), 390f64.log10());
    assert_eq!(all.len(), 4);
    assert_eq!(all[0].major.len(), 9);
    assert_eq!(labels(&all[1]), ["320", "340", "360", "380"]);
    assert_eq!(labels(&all[2]), ["325", "350", "375"]);
    assert_eq!(labels(&all[3]), ["350"]);
    for t in &all {
        assert!(t.minor.is_empty() && t.multiplier.is_none());
        for tick in &t.major {
            let shown: f64 = tick.label.parse().unwrap();
            assert!((tick.pos - shown.log10()).abs() < 1e-12, "{}", tick.label);
        }
    }
}

#[test]
fn labels_format_exactly() {
    assert_eq!(format_value(0.001234), "0.001234");
    assert_eq!(format_value(99999.0), "99999");
    assert_eq!(format_value(1e5), "10⁵");
    assert_eq!(format_value(123456.0), "1.23×10⁵");
    assert_eq!(format_value(-0.5), "−0.5");
    assert_eq!(format_value(0.0), "0");
    assert_eq!(format_value(-0.0), "0");
    assert_eq!(format_value(1.23456), "1.235");
    assert_eq!(format_value(f64::INFINITY), "inf");
    assert_eq!(format_value(f64::NEG_INFINITY), "−inf");
    assert_eq!(format_sci(9.999e3), "10⁴");
    assert_eq!(format_sci(-1e-7), "−10⁻⁷");
    assert_eq!(format_sci(2.5e-4), "2.5×10⁻⁴");
    assert_eq!(superscript(0), "⁰");
    assert_eq!(superscript(4567), "⁴⁵⁶⁷");
}

#[test]
fn ranges_are_padded_by_five_percent() {
    assert_eq!(padded_range(Scale::Linear, 0.0, 10.0), (-0.5, 10.5));
    assert_eq!(padded_range(Scale::Linear, -2.0, -2.0), (-2.2, -1.8));
    assert_eq!(padded_range(Scale::Log10, 2.0, 2.0), (1.5, 2.5));
    assert_eq!(nondegenerate(Scale::Linear, 1.0, 3.0), (1.0, 3.0));
    let (lo, hi) = nondegenerate(Scale::Linear, 3.0, 3.0);
    assert!(
        (lo - 2.7).abs() < 1e-15 && (hi - 3.3).abs() < 1e-15,
        "{lo} {hi}"
    );
}

#[test]
fn round_end_lands_on_a_tick_of_a_readable_step() {
    // The spectrum's 2·f_max = 11.3 Hz (issue 27): step 2, end 12.
    assert_eq!(round_end(0.0, 11.3), 12.0);
    assert_eq!(round_end(0.0, 11.42), 12.0);
    // Already on a tick: unchanged.
    assert_eq!(round_end(0.0, 10.0), 10.0);
    assert_eq!(round_end(0.0, 2.0), 2.0);
    assert_eq!(round_end(0.0, 0.73), 0.8);
    assert_eq!(round_end(-5.0, 37.0), 40.0);
    // The end is a tick of a candidate set over the rounded range.
    for hi in [0.37, 3.3, 11.3, 57.0, 613.0] {
        let end = round_end(0.0, hi);
        assert!(end >= hi && end < 1.5 * hi, "{hi} → {end}");
        let ticks = &candidates(Scale::Linear, 0.0, end);
        assert!(
            ticks.iter().any(|t| t
                .major
                .last()
                .is_some_and(|l| (l.pos - end).abs() <= 1e-9 * end)),
            "{hi} → {end}"
        );
    }
    assert!(round_end(1.0, f64::INFINITY).is_infinite());
    assert_eq!(round_end(3.0, 3.0), 3.0);
}
