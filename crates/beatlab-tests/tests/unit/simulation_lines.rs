//! Moved from `crates/beatlab/src/simulation/lines.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab::simulation::lines::*;
use beatlab::spectrum::peaks::Peak;

fn peak(f: f64) -> Peak {
    Peak {
        frequency_hz: f,
        amplitude: 1.0,
        bin_frequency_hz: f,
    }
}

#[test]
fn a_peak_takes_the_nearest_line_and_a_tie_goes_to_the_forcing() {
    let lines = SpectralLines {
        natural_kind: LineKind::DampedMode,
        natural: vec![
            ModeLine {
                mode: 1,
                frequency_hz: 10.0,
            },
            ModeLine {
                mode: 2,
                frequency_hz: 24.0,
            },
        ],
        forcing_hz: vec![5.0, 24.0],
        rigid_body: false,
    };
    let a = lines.classify("x1", peak(23.9));
    assert_eq!(
        (a.line, a.mode, a.analytic_hz),
        (LineKind::Forcing, None, 24.0)
    );
    let b = lines.classify("x1", peak(10.1));
    assert_eq!((b.line, b.mode), (LineKind::DampedMode, Some(1)));
    assert!((b.relative_error - 0.01).abs() < 1e-12);
    let c = lines.classify("x1", peak(5.02));
    assert_eq!((c.line, c.analytic_hz), (LineKind::Forcing, 5.0));
    assert_eq!(
        forcing_lines([peak(5.0), peak(5.05), peak(7.0)], 0.1),
        vec![5.0, 7.0]
    );
}

#[test]
fn a_rigid_body_modes_content_is_what_lies_nearer_0_hz_than_every_line() {
    let mut lines = SpectralLines {
        natural_kind: LineKind::UndampedMode,
        natural: vec![ModeLine {
            mode: 2,
            frequency_hz: 6.0,
        }],
        forcing_hz: vec![],
        rigid_body: true,
    };
    assert!(lines.is_rigid_body_content(&peak(0.1)));
    assert!(lines.is_rigid_body_content(&peak(2.99)));
    assert!(!lines.is_rigid_body_content(&peak(3.01)));
    // A forcing line at 2 Hz claims what is nearer it.
    lines.forcing_hz = vec![2.0];
    assert!(!lines.is_rigid_body_content(&peak(1.5)));
    assert!(lines.is_rigid_body_content(&peak(0.5)));
    // Without a rigid-body mode nothing is set aside.
    lines.rigid_body = false;
    assert!(!lines.is_rigid_body_content(&peak(0.1)));
}
