//! Output encoding: supersampled RGB buffer → downsampled PNG bytes, and
//! replacement of raster placeholders in SVG text by embedded PNG images.
//!
//! PNG: the figure is drawn at [`SUPERSAMPLE`]× resolution and box-filtered
//! down, which antialiases lines and markers (plotters' bitmap backend draws
//! them aliased). Encoding uses the `png` crate (its fast fdeflate
//! compression, adaptive filtering).
//!
//! SVG: each map raster (and colour bar) is embedded once as a base64 PNG
//! `<image>` at the plot's pixel resolution instead of one `<rect>` per
//! cell, so a 400×400 map costs about as much as a small PNG (typically
//! 50–300 kB) rather than tens of megabytes.

use base64::Engine;

use crate::error::{backend, PlotError};

/// A raster collected for SVG embedding: position, size, RGB bytes.
pub struct PendingRaster {
    pub x: i32,
    pub y: i32,
    pub w: u32,
    pub h: u32,
    pub rgb: Vec<u8>,
}

/// Marker text of the SVG placeholder for raster `i`.
pub fn placeholder(i: usize) -> String {
    format!("BEATLABRASTER{i}END")
}

/// Device pixels per output pixel for PNG rendering.
pub const SUPERSAMPLE: u32 = 2;

/// Averages `f × f` blocks of an RGB image of size `(w·f) × (h·f)`.
pub fn downsample(src: &[u8], w: u32, h: u32, f: u32) -> Vec<u8> {
    if f == 1 {
        return src.to_vec();
    }
    let (w, h, f) = (w as usize, h as usize, f as usize);
    let sw = w * f;
    if f == 2 {
        // The common case, with fixed-size inner loops.
        let mut out = vec![0u8; w * h * 3];
        for (y, orow) in out.chunks_exact_mut(3 * w).enumerate() {
            let r0 = &src[(2 * y) * sw * 3..(2 * y + 1) * sw * 3];
            let r1 = &src[(2 * y + 1) * sw * 3..(2 * y + 2) * sw * 3];
            for ((o, a), b) in orow
                .chunks_exact_mut(3)
                .zip(r0.chunks_exact(6))
                .zip(r1.chunks_exact(6))
            {
                for ch in 0..3 {
                    let sum = u16::from(a[ch])
                        + u16::from(a[ch + 3])
                        + u16::from(b[ch])
                        + u16::from(b[ch + 3]);
                    o[ch] = ((sum + 2) / 4) as u8;
                }
            }
        }
        return out;
    }
    let mut out = vec![0u8; w * h * 3];
    let n = (f * f) as u32;
    for y in 0..h {
        for x in 0..w {
            let mut acc = [0u32; 3];
            for dy in 0..f {
                let row = (y * f + dy) * sw;
                for dx in 0..f {
                    let i = 3 * (row + x * f + dx);
                    acc[0] += u32::from(src[i]);
                    acc[1] += u32::from(src[i + 1]);
                    acc[2] += u32::from(src[i + 2]);
                }
            }
            let o = 3 * (y * w + x);
            for ch in 0..3 {
                out[o + ch] = ((acc[ch] + n / 2) / n) as u8;
            }
        }
    }
    out
}

/// Encodes an RGB image as PNG.
pub fn png_bytes(rgb: &[u8], w: u32, h: u32) -> Result<Vec<u8>, PlotError> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        // fdeflate's PNG-tuned mode: several times faster than the default
        // at ~10-20 % larger files (plots are mostly flat colour).
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(backend)?;
        writer.write_image_data(rgb).map_err(backend)?;
        writer.finish().map_err(backend)?;
    }
    Ok(out)
}

/// Replaces every raster placeholder `<text>` element in `svg` by an
/// `<image>` holding the raster as a base64 PNG, and declares the xlink
/// namespace for older viewers.
pub fn embed_rasters(svg: &mut String, rasters: &[PendingRaster]) -> Result<(), PlotError> {
    if rasters.is_empty() {
        return Ok(());
    }
    if let Some(at) = svg.find("<svg ") {
        svg.insert_str(at + 5, "xmlns:xlink=\"http://www.w3.org/1999/xlink\" ");
    }
    for (i, r) in rasters.iter().enumerate() {
        let marker = placeholder(i);
        let missing = || PlotError::Backend(format!("SVG raster placeholder {i} not found"));
        let m = svg.find(&marker).ok_or_else(missing)?;
        let start = svg[..m].rfind("<text").ok_or_else(missing)?;
        let end = m + svg[m..].find("</text>").ok_or_else(missing)? + "</text>".len();
        let data = base64::engine::general_purpose::STANDARD.encode(png_bytes(&r.rgb, r.w, r.h)?);
        let image = format!(
            "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" \
             href=\"data:image/png;base64,{data}\" xlink:href=\"data:image/png;base64,{data}\"/>",
            r.x, r.y, r.w, r.h
        );
        svg.replace_range(start..end, &image);
    }
    Ok(())
}
