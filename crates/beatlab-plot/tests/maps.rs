//! End-to-end tests of map panels: `+inf` cells hatched and `NaN` cells
//! grey in the map and as swatches by the colour bar, and a 400 × 400 map
//! rendering fast into small files.

mod common;

use beatlab_plot::{log_levels, render_png, render_svg, Figure, MapFill, MapPanel};
use common::*;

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
    // "T_b (s)" is drawn as "T", subscript "b", " (s)".
    for text in [
        "degenerate diagonal",
        "∞",
        "n/a",
        "T",
        "b",
        "(s)",
        "c₁",
        "c₂",
    ] {
        assert!(has_text(&svg, text), "no text {text:?}");
    }
}
