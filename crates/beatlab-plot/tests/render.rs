//! End-to-end tests of figures and line panels: rendered PNGs decode with
//! the right size and real content (series colours in the expected panels,
//! text pixels), SVGs carry their text (inside the figure), long titles
//! shrink, tiny and huge values get multipliers, and bad input is refused
//! with the right error. Maps: `tests/maps.rs`.

mod common;

use beatlab_plot::{
    log_levels, render_png, render_svg, Annotation, Figure, LinePanel, MapPanel, Panel, PlotError,
    Series, Style,
};
use common::*;

#[test]
fn png_has_figure_size_colours_and_text() {
    let fig = Figure::new(vec![
        sine_panel("Sines").into(),
        sine_panel("More sines").log_x().into(),
        bowl_map(60).into(),
    ])
    .title("Overall title")
    .panel_size(400, 300);
    let (w, h, rgb) = decode(&render_png(&fig).unwrap());
    assert_eq!((w, h), fig.size());
    assert_eq!(w, 2 * 400);
    assert_eq!(h, 2 * 300 + fig.title_height());
    let total = (w * h) as usize;
    let ink = pixels(&rgb).filter(|&p| p != [255, 255, 255]).count();
    assert!(
        ink * 10 > total,
        "only {ink} of {total} pixels are not background"
    );
    // The first two palette colours (series) and a viridis colour (map).
    for colour in [[0x1f, 0x77, 0xb4], [0xff, 0x7f, 0x0e], [0x44, 0x01, 0x54]] {
        let n = pixels(&rgb).filter(|&p| near(p, colour, 12)).count();
        assert!(n > 50, "colour {colour:?} found {n} times");
    }
    let mut distinct: Vec<[u8; 3]> = pixels(&rgb)
        .map(|p| [p[0] >> 4, p[1] >> 4, p[2] >> 4])
        .collect();
    distinct.sort();
    distinct.dedup();
    assert!(distinct.len() > 50, "{} distinct colours", distinct.len());
    // The title strip contains dark text pixels.
    let strip = &rgb[..(w * fig.title_height() * 3) as usize];
    let dark = pixels(strip).filter(|p| p.iter().all(|&c| c < 100)).count();
    assert!(dark > 200, "title strip has {dark} dark pixels");
}

#[test]
fn svg_contains_text_elements() {
    let fig = Figure::new(vec![
        sine_panel("Sines in SVG")
            .annotation(Annotation::vline(3.0, "marker three"))
            .into(),
        bowl_map(40).into(),
    ])
    .title("Figure heading");
    let svg = render_svg(&fig).unwrap();
    assert!(svg.starts_with("<svg"));
    for text in [
        "Figure heading",
        "Sines in SVG",
        "time t (s)",
        "displacement x (m)",
        "first mass",
        "second mass",
        "marker three",
        "bowl",
        "f(x, y)",
        "minimum",
    ] {
        let element = svg
            .split("<text")
            .skip(1)
            .any(|t| t.contains(&format!("\n{text}\n")));
        assert!(element, "no <text> element {text:?}");
    }
    assert_eq!(
        svg.matches("<image").count(),
        2,
        "map raster and colour bar are embedded PNGs"
    );
    assert!(svg.contains("data:image/png;base64,"));
    assert!(!svg.contains("BEATLABRASTER"), "placeholders replaced");
}

#[test]
fn errors_are_reported() {
    let bad = LinePanel::new("bad", "x", "y").series(Series::new("s", vec![1.0, 2.0], vec![1.0]));
    let err = render_png(&Figure::new(vec![bad.into()])).unwrap_err();
    assert!(
        matches!(&err, PlotError::LengthMismatch { series, x_len: 2, y_len: 1, .. } if series == "s"),
        "{err}"
    );

    assert_eq!(
        render_svg(&Figure::new(vec![])).unwrap_err(),
        PlotError::EmptyFigure
    );

    let neg = LinePanel::new("log", "x", "y").log_y().series(Series::new(
        "s",
        vec![1.0, 2.0],
        vec![-1.0, 0.0],
    ));
    let err = render_png(&Figure::new(vec![neg.into()])).unwrap_err();
    assert!(
        matches!(err, PlotError::NonPositiveOnLogAxis { axis: "y", value, .. } if value == -1.0),
        "{err}"
    );

    // Some non-positive points on a log axis are merely skipped.
    let mixed = LinePanel::new("log", "x", "y").log_x().series(Series::new(
        "s",
        vec![-1.0, 0.0, 1.0, 10.0],
        vec![1.0; 4],
    ));
    render_png(&Figure::new(vec![mixed.into()])).unwrap();

    let map = MapPanel::new(
        "m",
        "x",
        "y",
        vec![0.0, 1.0, 2.0],
        vec![0.0, 1.0],
        vec![1.0; 5],
    );
    let err = render_png(&Figure::new(vec![map.into()])).unwrap_err();
    assert!(
        matches!(
            err,
            PlotError::GridMismatch {
                nx: 3,
                ny: 2,
                len: 5,
                ..
            }
        ),
        "{err}"
    );

    let nothing =
        LinePanel::new("nan", "x", "y").series(Series::new("s", vec![f64::NAN], vec![1.0]));
    let err = render_png(&Figure::new(vec![nothing.into()])).unwrap_err();
    assert!(
        matches!(&err, PlotError::EmptyData { panel } if panel.contains("nan")),
        "{err}"
    );

    let fig = Figure::new(vec![sine_panel("ok").into()]).columns(0);
    assert!(matches!(
        render_png(&fig),
        Err(PlotError::InvalidLayout { .. })
    ));

    let range = sine_panel("r").x_range(2.0, 1.0);
    assert!(matches!(
        render_png(&Figure::new(vec![range.into()])),
        Err(PlotError::InvalidRange { .. })
    ));
}

#[test]
fn constant_and_sparse_data_render() {
    let fig = Figure::new(vec![
        LinePanel::new("constant", "x", "y")
            .series(Series::new("c", vec![1.0, 2.0, 3.0], vec![5.0; 3]))
            .into(),
        LinePanel::new("single", "x", "y")
            .series(Series::new("p", vec![0.0], vec![0.0]).style(Style::Markers))
            .into(),
        LinePanel::new("log const", "x", "y")
            .log_x()
            .log_y()
            .series(Series::new("c", vec![3.0; 2], vec![7.0; 2]))
            .into(),
        LinePanel::new("gaps", "x", "y")
            .series(Series::new(
                "g",
                vec![0.0, 1.0, f64::NAN, 3.0, 4.0],
                vec![0.0, 1.0, 2.0, f64::INFINITY, 4.0],
            ))
            .annotation(Annotation::vline(2.0, "two"))
            .into(),
        LinePanel::new("only a line", "x", "y")
            .annotation(Annotation::vline(1.0, "one"))
            .into(),
        MapPanel::new(
            "flat map",
            "x",
            "y",
            vec![0.0, 1.0],
            vec![0.0, 1.0],
            vec![3.0; 4],
        )
        .contour_levels(vec![3.0])
        .into(),
    ]);
    // Six 560 × 400 panels in two columns.
    let (w, h, rgb) = decode(&render_png(&fig).unwrap());
    assert_eq!((w, h), (1120, 1200));
    let panel = |i: u32| {
        let (x0, y0) = (560 * (i % 2), 400 * (i / 2));
        (x0, y0, x0 + 560, y0 + 400)
    };
    // Constant data: widened to 4.5 … 5.5, the line drawn across.
    assert!(count_in(&rgb, w, panel(0), BLUE, 12) > 300);
    // A single marker at (0, 0), centred in its widened ±1 ranges.
    // (The legend shows the marker too.)
    let (x0, y0, ..) = panel(1);
    let markers = count_in(&rgb, w, panel(1), BLUE, 12);
    let centre = count_in(&rgb, w, (x0 + 250, y0 + 150, x0 + 350, y0 + 250), BLUE, 12);
    assert!(
        centre >= 10 && markers < 400,
        "{centre} of {markers} marker pixels"
    );
    // The gappy series still draws its finite pieces.
    assert!(count_in(&rgb, w, panel(3), BLUE, 12) > 100);
    // A flat map has one colour: the middle of its widened colour range.
    let flat = count_in(&rgb, w, panel(5), VIRIDIS_MID, 8);
    assert!(flat > 60_000, "{flat} pixels of viridis(0.5)");

    let svg = render_svg(&fig).unwrap();
    for text in [
        "constant",
        "single",
        "log const",
        "gaps",
        "two",
        "only a line",
        "one",
        "flat map",
        "5.0",
        "0.0",
    ] {
        assert!(has_text(&svg, text), "no text {text:?}");
    }
    // Every text anchor lies inside the figure.
    for (x, y, text) in svg_texts(&svg) {
        assert!(
            (0.0..=1120.0).contains(&x) && (0.0..=1200.0).contains(&y),
            "{text:?} at {x}, {y}"
        );
    }
}

#[test]
fn log_levels_are_nice() {
    assert_eq!(log_levels(1.0, 100.0, 1), vec![1.0, 10.0, 100.0]);
    assert_eq!(log_levels(0.15, 6.0, 3), vec![0.2, 0.5, 1.0, 2.0, 5.0]);
    assert_eq!(log_levels(1.0, 10.0, 2), vec![1.0, 3.0, 10.0]);
    assert_eq!(log_levels(1.0, 10.0, 4), vec![1.0, 1.8, 3.2, 5.6, 10.0]);
    assert!(log_levels(0.0, 1.0, 3).is_empty() && log_levels(2.0, 1.0, 3).is_empty());
}

#[test]
fn panels_convert_and_keep_titles() {
    let p: Panel = sine_panel("t").into();
    assert_eq!(p.title(), "t");
}

#[test]
fn write_stress_figure() {
    let x: Vec<f64> = (1..=200).map(|i| f64::from(i) * 0.05).collect();
    let title = "A rather long panel title that needs to shrink to fit the narrow panel";
    let mut many = LinePanel::new(
        title,
        "a very long x axis label with units (N·m/rad)",
        "response amplitude |X| (m)",
    )
    .log_y();
    for k in 0..10 {
        let y = x
            .iter()
            .map(|&x| (x * (k + 1) as f64).sin().abs() * 10f64.powi(-k))
            .collect();
        many = many.series(Series::new(format!("coordinate q{k}"), x.clone(), y));
    }
    let tiny = LinePanel::new("tiny values", "t", "y").series(
        Series::new("s", x.clone(), x.iter().map(|v| v * 1e-7).collect()).style(Style::LineMarkers),
    );
    let huge = LinePanel::new("huge values", "t", "y").series(Series::new(
        "s",
        x.iter().map(|v| v * 1e6).collect(),
        x.iter().map(|v| -v * 3e5).collect(),
    ));
    let fig = Figure::new(vec![
        many.into(),
        tiny.into(),
        huge.into(),
        bowl_map(50).into(),
    ])
    .panel_size(360, 260)
    .font_size(12.0);
    let png = render_png(&fig).unwrap();
    keep("plot-stress", &png);
    let (w, h, _) = decode(&png);
    assert_eq!((w, h), (720, 520));
    let svg = render_svg(&fig).unwrap();
    let texts = svg_texts(&svg);
    // The long title shrinks (to no less than 70 %) instead of being
    // clipped: SVG font size (one em) (2048 / 2384) · 1.15 · 12 px at 100 %.
    let full = 2048.0 / 2384.0 * 1.15 * 12.0;
    let size = font_size_of(&svg, title).expect("title element");
    assert!(
        size < 0.95 * full && size >= 0.7 * full - 1e-9,
        "{size} vs {full}"
    );
    // Tiny and huge values get multipliers; all ten legend entries show.
    assert!(has_text(&svg, "×10⁻⁶"), "tiny y: ×10⁻⁶");
    assert!(has_text(&svg, "×10⁶"), "huge x and y: ×10⁶");
    for k in 0..10 {
        assert!(
            has_text(&svg, &format!("coordinate q{k}")),
            "legend entry {k}"
        );
    }
    for (x, y, text) in texts {
        assert!(
            (0.0..=720.0).contains(&x) && (0.0..=520.0).contains(&y),
            "{text:?} at {x}, {y}"
        );
    }
}

#[test]
fn subscripts_are_drawn_smaller_and_lower_and_escapes_literally() {
    let panel = LinePanel::new("Beat period T_b", "f_{d,1} (Hz)", "x (m)").series(Series::new(
        beatlab_plot::escape("k_left"),
        vec![0.0, 1.0],
        vec![0.0, 1.0],
    ));
    let svg = render_svg(&Figure::new(vec![panel.into()]).columns(1)).unwrap();
    let texts = svg_texts(&svg);
    let y_of = |s: &str| {
        texts
            .iter()
            .find(|t| t.2 == s)
            .unwrap_or_else(|| panic!("{s}: {texts:?}"))
            .1
    };
    let size = |s: &str| font_size_of(&svg, s).unwrap_or_else(|| panic!("{s}"));
    for (base, sub) in [("Beat period T", "b"), ("f", "d,1")] {
        assert!(
            size(sub) < size(base),
            "{sub}: {} vs {}",
            size(sub),
            size(base)
        );
        assert!(
            y_of(sub) > y_of(base),
            "{sub}: y {} vs {}",
            y_of(sub),
            y_of(base)
        );
    }
    assert!(!svg.contains("T_b") && !svg.contains("f_{d"));
    assert!(has_text(&svg, "k_left"), "{texts:?}");
}

#[test]
fn an_envelope_pair_never_crosses() {
    // Eq. (13)'s signed envelope 2A cos(Δω t/2) changes sign at t = π/Δω.
    let t: Vec<f64> = (0..500).map(|i| f64::from(i) * 0.01).collect();
    let signed: Vec<f64> = t.iter().map(|t| 0.008 * (1.5 * t).cos()).collect();
    assert!(signed.iter().any(|v| *v < 0.0) && signed.iter().any(|v| *v > 0.0));
    let [upper, lower] = Series::envelope_pair("envelope of x2", &t, &signed, 3);
    assert_eq!(
        (upper.label.as_str(), lower.label.as_str()),
        ("envelope of x2", "")
    );
    assert_eq!((upper.x.clone(), lower.x.clone()), (t.clone(), t));
    for ((u, l), s) in upper.y.iter().zip(&lower.y).zip(&signed) {
        assert!(u >= l && *u >= 0.0, "{u} < {l}");
        assert_eq!((*u, *l), (s.abs(), -s.abs()));
    }
    assert_eq!((upper.style, upper.color), (Style::Dashed, Some(3)));
}
