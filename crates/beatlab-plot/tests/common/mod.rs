//! Shared helpers of the integration tests: PNG decoding, pixel counts,
//! SVG text elements, and the test panels.

#![allow(dead_code)] // each test binary uses a part

use beatlab_plot::{Annotation, LinePanel, MapPanel, Series};

pub fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut buf).expect("PNG frame");
    assert_eq!(info.color_type, png::ColorType::Rgb);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

pub fn pixels(rgb: &[u8]) -> impl Iterator<Item = [u8; 3]> + '_ {
    rgb.chunks_exact(3).map(|p| [p[0], p[1], p[2]])
}

pub fn near(a: [u8; 3], b: [u8; 3], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

/// Pixels of the `w`-wide image inside `[x0, x1) × [y0, y1)` near `colour`.
pub fn count_in(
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
pub fn svg_texts(svg: &str) -> Vec<(f64, f64, String)> {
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
pub fn font_size_of(svg: &str, text: &str) -> Option<f64> {
    svg.split("<text").skip(1).find_map(|t| {
        let (tag, rest) = t.split_once('>')?;
        if rest.split("</text>").next()?.trim() != text {
            return None;
        }
        let start = tag.find(" font-size=\"")? + 12;
        tag[start..].split('"').next()?.parse().ok()
    })
}

pub fn has_text(svg: &str, text: &str) -> bool {
    svg_texts(svg).iter().any(|t| t.2 == text)
}

/// viridis(0.5) and the first palette colour (tab10 blue).
pub const VIRIDIS_MID: [u8; 3] = [0x21, 0x91, 0x8c];
pub const BLUE: [u8; 3] = [0x1f, 0x77, 0xb4];

pub fn sine_panel(title: &str) -> LinePanel {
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

pub fn bowl_map(n: usize) -> MapPanel {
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

/// Writes `bytes` for visual inspection to the temporary directory.
pub fn keep(name: &str, bytes: &[u8]) {
    let path = std::env::temp_dir().join(format!("{name}-{}.png", std::process::id()));
    std::fs::write(&path, bytes).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
    eprintln!("wrote {}", path.display());
}
