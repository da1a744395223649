//! What a screenshot or an exported PNG shows, measured: its size, its
//! distinct colours, the share of pixels that differ from the most common
//! colour (the background, light or dark) and the standard deviation of the
//! luminance Y = 0.2126 R + 0.7152 G + 0.0722 B (0–255).
//!
//! A blank page is one colour: 1 colour, 0 % drawn, σ = 0.

use std::collections::HashMap;

/// The measured content of a decoded PNG.
#[derive(Debug, Clone, Copy)]
pub struct Content {
    pub width: u32,
    pub height: u32,
    /// Distinct RGB colours.
    pub colours: usize,
    /// Share of pixels whose colour is not the most common one.
    pub drawn: f64,
    /// Standard deviation of the luminance, 0–255.
    pub luminance_sd: f64,
}

/// Decodes `png` (8-bit RGB, RGBA, grey or grey-alpha; alpha is ignored,
/// as a browser shows an opaque page) and measures it.
///
/// # Errors
/// When `png` is not a PNG of those kinds.
pub fn content(png: &[u8]) -> Result<Content, String> {
    let mut reader = png::Decoder::new(std::io::Cursor::new(png))
        .read_info()
        .map_err(|e| format!("not a PNG: {e}"))?;
    let mut buffer = vec![0; reader.output_buffer_size().ok_or("PNG too large")?];
    let info = reader
        .next_frame(&mut buffer)
        .map_err(|e| format!("PNG does not decode: {e}"))?;
    if info.bit_depth != png::BitDepth::Eight {
        return Err(format!("a {:?}-bit PNG", info.bit_depth));
    }
    buffer.truncate(info.buffer_size());
    let channels = info.color_type.samples();
    let mut counts: HashMap<[u8; 3], usize> = HashMap::new();
    let (mut sum, mut sum2) = (0.0, 0.0);
    for p in buffer.chunks_exact(channels) {
        let rgb = if channels >= 3 {
            [p[0], p[1], p[2]]
        } else {
            [p[0]; 3]
        };
        *counts.entry(rgb).or_default() += 1;
        let y =
            0.2126 * f64::from(rgb[0]) + 0.7152 * f64::from(rgb[1]) + 0.0722 * f64::from(rgb[2]);
        sum += y;
        sum2 += y * y;
    }
    let n = (buffer.len() / channels) as f64;
    let background = counts.values().copied().max().unwrap_or(0) as f64;
    let mean = sum / n;
    Ok(Content {
        width: info.width,
        height: info.height,
        colours: counts.len(),
        drawn: 1.0 - background / n,
        luminance_sd: (sum2 / n - mean * mean).max(0.0).sqrt(),
    })
}

impl Content {
    /// Whether this looks like a picture rather than an empty page: at
    /// least `min_colours` colours, 1 % of the pixels off the background and
    /// a luminance spread of at least 2 (of 255).
    pub fn is_picture(&self, min_colours: usize) -> bool {
        self.colours >= min_colours && self.drawn >= 0.01 && self.luminance_sd >= 2.0
    }
}
