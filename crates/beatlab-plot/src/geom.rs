//! Plane geometry in device pixels: rectangles, clipping of segments to a
//! rectangle (Liang–Barsky) and splitting of polylines into dashes.
//!
//! Clipping is done here rather than by the backends so that lines leaving
//! a fixed axis range end exactly at the frame in both PNG and SVG output,
//! and dashes are computed here so that both outputs show the same pattern.

/// An axis-aligned rectangle in device pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub x0: f64,
    pub y0: f64,
    pub x1: f64,
    pub y1: f64,
}

impl Rect {
    pub fn w(&self) -> f64 {
        self.x1 - self.x0
    }
    pub fn h(&self) -> f64 {
        self.y1 - self.y0
    }
    pub fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 < o.x1 && o.x0 < self.x1 && self.y0 < o.y1 && o.y0 < self.y1
    }
}

/// Liang–Barsky clipping of the segment `a`–`b` to `r`.
pub(crate) fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    r: &Rect,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0: f64 = 0.0;
    let mut t1: f64 = 1.0;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// Splits a polyline into dashes of length `dash` separated by `gap`.
pub(crate) fn dashes(pts: &[(f64, f64)], (dash, gap): (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut current = vec![pts[0]];
    let mut on = true;
    let mut left = dash;
    for w in pts.windows(2) {
        let (mut a, b) = (w[0], w[1]);
        let mut len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        while len > left {
            let t = left / len;
            let p = (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
            if on {
                current.push(p);
                out.push(std::mem::take(&mut current));
            } else {
                current = vec![p];
            }
            on = !on;
            len -= left;
            left = if on { dash } else { gap };
            a = p;
        }
        left -= len;
        if on {
            current.push(b);
        }
    }
    if on && current.len() >= 2 {
        out.push(current);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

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
}
