//! Moved from `crates/beatlab-plot/src/geom.rs` (its `tests` module; issue 27: the library compiles once).

use beatlab_plot::__internals::geom::*;

const R: Rect = Rect {
    x0: 0.0,
    y0: 0.0,
    x1: 10.0,
    y1: 10.0,
};

fn length(l: &[(f64, f64)]) -> f64 {
    l.windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum()
}

#[test]
fn rect_predicates() {
    assert_eq!((R.w(), R.h()), (10.0, 10.0));
    assert!(R.contains((0.0, 10.0)) && R.contains((5.0, 5.0)));
    assert!(!R.contains((10.5, 5.0)) && !R.contains((5.0, -0.1)));
    let touching = Rect {
        x0: 10.0,
        y0: 0.0,
        x1: 20.0,
        y1: 10.0,
    };
    assert!(!R.intersects(&touching), "shared edges do not overlap");
    let overlapping = Rect {
        x0: 9.5,
        ..touching
    };
    assert!(R.intersects(&overlapping) && overlapping.intersects(&R));
}

#[test]
fn clip_closed_form_cases() {
    // Inside: unchanged.
    assert_eq!(
        clip_segment((1.0, 2.0), (8.0, 9.0), &R),
        Some(((1.0, 2.0), (8.0, 9.0)))
    );
    // Through opposite corners.
    assert_eq!(
        clip_segment((-5.0, -5.0), (15.0, 15.0), &R),
        Some(((0.0, 0.0), (10.0, 10.0)))
    );
    // Leaving through the bottom edge (device y grows downwards).
    assert_eq!(
        clip_segment((5.0, 5.0), (5.0, 20.0), &R),
        Some(((5.0, 5.0), (5.0, 10.0)))
    );
    // y = x + 9 cuts the corner (0, 9)–(1, 10).
    assert_eq!(
        clip_segment((-1.0, 8.0), (3.0, 12.0), &R),
        Some(((0.0, 9.0), (1.0, 10.0)))
    );
    // y = x + 11 passes outside the corner.
    assert_eq!(clip_segment((-2.0, 9.0), (2.0, 13.0), &R), None);
    // Direction does not matter.
    assert_eq!(
        clip_segment((15.0, 5.0), (-5.0, 5.0), &R),
        Some(((10.0, 5.0), (0.0, 5.0)))
    );
    // A point inside is kept, one outside is not.
    assert_eq!(
        clip_segment((5.0, 5.0), (5.0, 5.0), &R),
        Some(((5.0, 5.0), (5.0, 5.0)))
    );
    assert_eq!(clip_segment((11.0, 5.0), (11.0, 5.0), &R), None);
}

#[test]
fn dashes_follow_the_pattern() {
    // 20 px with (4, 2): on 0–4, 6–10, 12–16, 18–20.
    let d = dashes(&[(0.0, 0.0), (20.0, 0.0)], (4.0, 2.0));
    let spans: Vec<(f64, f64)> = d.iter().map(|l| (l[0].0, l[l.len() - 1].0)).collect();
    assert_eq!(spans, [(0.0, 4.0), (6.0, 10.0), (12.0, 16.0), (18.0, 20.0)]);
    // Around a corner: (2, 1) on a 3 + 4 px L.
    let d = dashes(&[(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)], (2.0, 1.0));
    assert_eq!(
        d,
        [
            vec![(0.0, 0.0), (2.0, 0.0)],
            vec![(3.0, 0.0), (3.0, 2.0)],
            vec![(3.0, 3.0), (3.0, 4.0)],
        ]
    );
    // A dash that spans the corner keeps the corner point.
    let d = dashes(&[(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)], (4.0, 1.0));
    assert_eq!(
        d,
        [
            vec![(0.0, 0.0), (3.0, 0.0), (3.0, 1.0)],
            vec![(3.0, 2.0), (3.0, 4.0)]
        ]
    );
    // Drawn length = whole periods · dash + min(rest, dash), for
    // lines of any direction and length.
    for (len, dash, gap) in [
        (100.0, 6.0, 3.5),
        (37.3, 5.0, 3.0),
        (2.0, 5.0, 3.0),
        (50.0, 1.0, 9.0),
    ] {
        let (ux, uy) = (0.6f64, -0.8f64);
        let d = dashes(
            &[(10.0, 10.0), (10.0 + len * ux, 10.0 + len * uy)],
            (dash, gap),
        );
        let period: f64 = dash + gap;
        let want = (len / period).floor() * dash + (len % period).min(dash);
        let drawn: f64 = d.iter().map(|l| length(l)).sum();
        assert!(
            (drawn - want).abs() < 1e-9,
            "{len} ({dash}, {gap}): {drawn} vs {want}"
        );
        for l in &d {
            assert!(length(l) <= dash + 1e-9);
        }
        assert_eq!(
            d.len(),
            (len / period).floor() as usize + usize::from(len % period > 0.0)
        );
    }
}

#[test]
fn clipping_and_dashing() {
    let r = Rect {
        x0: 0.0,
        y0: 0.0,
        x1: 10.0,
        y1: 10.0,
    };
    let (a, b) = clip_segment((-5.0, 5.0), (15.0, 5.0), &r).unwrap();
    assert_eq!((a, b), ((0.0, 5.0), (10.0, 5.0)));
    assert!(clip_segment((-5.0, -1.0), (15.0, -1.0), &r).is_none());
    let d = dashes(&[(0.0, 0.0), (20.0, 0.0)], (4.0, 2.0));
    assert_eq!(d.len(), 4);
    assert!((d[1][0].0 - 6.0).abs() < 1e-12);
}
