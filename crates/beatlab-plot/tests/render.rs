//! End-to-end tests: rendered PNGs decode with the right size and real
//! content (series colours in the expected panels, text pixels, the ∞ hatch
//! and n/a grey in map and colour bar), SVGs carry their text (inside the
//! figure), large maps stay small, and bad input is refused with the right
//! error.

use beatlab_plot::{
    log_levels, render_png, render_svg, Annotation, Figure, LinePanel, MapFill, MapPanel, Panel,
    PlotError, Series, Style,
};

fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut buf).expect("PNG frame");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

fn pixels(rgb: &[u8]) -> impl Iterator<Item = [u8; 3]> + '_ {
    rgb.chunks_exact(3).map(|p| [p[0], p[1], p[2]])
}

fn near(a: [u8; 3], b: [u8; 3], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

/// Pixels of the `w`-wide image inside `[x0, x1) × [y0, y1)` near `colour`.
fn count_in(
    rgb: &[u8],
    w: u32,
    (x0, y0, x1, y1): (u32, u32, u32, u32),
    colour: [u8; 3],
    tol: u8,
) -> usize {
    let mut n = 0;
    for y in y0..y1 {
        for x in x0..x1 {
            let i = 3 * (y * w + x) as usize;
            n += usize::from(near([rgb[i], rgb[i + 1], rgb[i + 2]], colour, tol));
        }
    }
    n
}

/// The `<text>` elements of an SVG: anchor position and content.
fn svg_texts(svg: &str) -> Vec<(f64, f64, String)> {
    let attr = |tag: &str, name: &str| -> f64 {
        let start = tag.find(&format!(" {name}=\"")).expect("attribute") + name.len() + 3;
        let len = tag[start..].find('"').expect("closing quote");
        tag[start..start + len].parse().expect("number")
    };
    svg.split("<text")
        .skip(1)
        .map(|t| {
            let (tag, rest) = t.split_once('>').expect("tag end");
            let text = rest
                .split("</text>")
                .next()
                .unwrap_or("")
                .trim()
                .to_string();
            (attr(tag, "x"), attr(tag, "y"), text)
        })
        .collect()
}

/// The font size of the `<text>` element showing `text`.
fn font_size_of(svg: &str, text: &str) -> Option<f64> {
    svg.split("<text").skip(1).find_map(|t| {
        let (tag, rest) = t.split_once('>')?;
        if rest.split("</text>").next()?.trim() != text {
            return None;
        }
        let start = tag.find(" font-size=\"")? + 12;
        tag[start..].split('"').next()?.parse().ok()
    })
}

fn has_text(svg: &str, text: &str) -> bool {
    svg_texts(svg).iter().any(|t| t.2 == text)
}

/// viridis(0.5) and the first palette colour (tab10 blue).
const VIRIDIS_MID: [u8; 3] = [0x21, 0x91, 0x8c];
const BLUE: [u8; 3] = [0x1f, 0x77, 0xb4];

fn sine_panel(title: &str) -> LinePanel {
    let t: Vec<f64> = (0..500).map(|i| i as f64 * 0.02).collect();
    LinePanel::new(title, "time t (s)", "displacement x (m)")
        .series(Series::new(
            "first mass",
            t.clone(),
            t.iter().map(|t| t.sin()).collect(),
        ))
        .series(Series::new(
            "second mass",
            t.clone(),
            t.iter().map(|t| 0.5 * t.cos()).collect(),
        ))
}

fn bowl_map(n: usize) -> MapPanel {
    let x: Vec<f64> = (0..n)
        .map(|j| -2.0 + 4.0 * j as f64 / (n - 1) as f64)
        .collect();
    let values = x
        .iter()
        .flat_map(|&y| x.iter().map(move |&x| x * x + y * y + 0.1))
        .collect();
    MapPanel::new("bowl", "x", "y", x.clone(), x, values)
        .log_color()
        .colorbar_label("f(x, y)")
        .contour_levels(vec![0.5, 1.0, 2.0, 4.0])
        .point(Annotation::point(0.0, 0.0, "minimum"))
}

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

fn degenerate_map(special: bool) -> Figure {
    let x: Vec<f64> = (1..=30).map(f64::from).collect();
    let mut values: Vec<f64> = x
        .iter()
        .flat_map(|&a| x.iter().map(move |&b| 2.0 / ((a - b).abs() + 0.5)))
        .collect();
    if special {
        for i in 0..30 {
            values[i * 30 + i] = f64::INFINITY;
        }
        for i in 20..28 {
            for j in 2..10 {
                values[i * 30 + j] = f64::INFINITY;
                values[j * 30 + i] = f64::NAN;
            }
        }
        values[5] = -3.0;
    }
    let map = MapPanel::new("degenerate diagonal", "c₁", "c₂", x.clone(), x, values)
        .log_color()
        .colorbar_label("T_b (s)")
        .contour_levels(log_levels(0.05, 2.0, 3))
        .fill(MapFill::Bands);
    Figure::new(vec![map.into()]).columns(1)
}

#[test]
fn infinite_and_missing_cells_render() {
    let count = |fig: &Figure| {
        let (_, _, rgb) = decode(&render_png(fig).unwrap());
        let hatch = pixels(&rgb)
            .filter(|&p| near(p, [0x99, 0x99, 0x99], 0x18))
            .count();
        let grey = pixels(&rgb).filter(|&p| p == [0xcc, 0xcc, 0xcc]).count();
        (hatch, grey)
    };
    let (hatch, grey) = count(&degenerate_map(true));
    let (hatch0, grey0) = count(&degenerate_map(false));
    assert!(
        hatch > hatch0 + 500,
        "hatch pixels {hatch} vs {hatch0} without +inf cells"
    );
    assert!(
        grey > grey0 + 2000,
        "grey pixels {grey} vs {grey0} without NaN cells"
    );
    let svg = render_svg(&degenerate_map(true)).unwrap();
    assert!(svg.contains("\n∞\n") && svg.contains("\nn/a\n"));
    let svg = render_svg(&degenerate_map(false)).unwrap();
    assert!(!svg.contains("\n∞\n") && !svg.contains("\nn/a\n"));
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
fn large_map_stays_fast_and_small() {
    let fig = Figure::new(vec![bowl_map(400).into()])
        .columns(1)
        .panel_size(640, 520);
    let t = std::time::Instant::now();
    let png = render_png(&fig).unwrap();
    let t_png = t.elapsed();
    let t = std::time::Instant::now();
    let svg = render_svg(&fig).unwrap();
    let t_svg = t.elapsed();
    eprintln!(
        "400×400 map: PNG {t_png:?} ({} B), SVG {t_svg:?} ({} B)",
        png.len(),
        svg.len()
    );
    // About 0.1 s each in release builds; the bound allows debug builds and a
    // busy machine but catches a per-cell drawing path.
    assert!(t_png.as_secs() < 30 && t_svg.as_secs() < 30);
    let (w, h, rgb) = decode(&png);
    assert_eq!((w, h), (640, 520));
    // The 160 000 cells are one raster: small files, two <image>s (map and
    // colour bar), no per-cell elements.
    assert!(png.len() < 400 << 10, "PNG {} B", png.len());
    assert!(svg.len() < 800 << 10, "SVG {} B", svg.len());
    assert_eq!(svg.matches("<image").count(), 2);
    assert!(svg.matches("<rect").count() < 50);
    assert!(svg.matches("<polyline").count() + svg.matches("<path").count() < 2000);
    // The bowl's minimum (0.1, dark) is in the middle, its rim (8.1,
    // yellow) in the corners.
    let at = |x: u32, y: u32| {
        let i = 3 * (y * w + x) as usize;
        [rgb[i], rgb[i + 1], rgb[i + 2]]
    };
    let dark = (0..w * h)
        .filter(|&i| near(at(i % w, i / w), [0x44, 0x01, 0x54], 16))
        .count();
    let yellow = (0..w * h)
        .filter(|&i| near(at(i % w, i / w), [0xfd, 0xe7, 0x25], 16))
        .count();
    assert!(dark > 200 && yellow > 200, "dark {dark}, yellow {yellow}");
    assert!(has_text(&svg, "f(x, y)") && has_text(&svg, "minimum"));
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

/// Writes `bytes` for visual inspection to the temporary directory.
fn keep(name: &str, bytes: &[u8]) {
    let path = std::env::temp_dir().join(format!("{name}-{}.png", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
    eprintln!("wrote {}", path.display());
}

#[test]
fn write_degenerate_map() {
    let fig = degenerate_map(true);
    let png = render_png(&fig).unwrap();
    keep("plot-degenerate", &png);
    let (w, h, rgb) = decode(&png);
    assert_eq!((w, h), (560, 400));
    // The colour bar (right quarter) carries the hatched "∞" swatch and the
    // grey "n/a" swatch above the bar, in the plot's top 80 px.
    let bar_top = (w * 3 / 4, 0, w, 80);
    let hatch = count_in(&rgb, w, bar_top, [0x99, 0x99, 0x99], 0x18);
    let grey = count_in(&rgb, w, bar_top, [0xcc, 0xcc, 0xcc], 0);
    assert!(hatch > 20 && grey > 100, "hatch {hatch}, grey {grey}");
    let plain = decode(&render_png(&degenerate_map(false)).unwrap()).2;
    assert_eq!(count_in(&plain, w, bar_top, [0xcc, 0xcc, 0xcc], 0), 0);
    // The map itself: hatching along the diagonal and in the 8 × 8 block.
    let map = (0, 0, w * 3 / 4, h);
    assert!(count_in(&rgb, w, map, [0x99, 0x99, 0x99], 0x18) > 800);
    let svg = render_svg(&fig).unwrap();
    for text in ["degenerate diagonal", "∞", "n/a", "T_b (s)", "c₁", "c₂"] {
        assert!(has_text(&svg, text), "no text {text:?}");
    }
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
