//! The drawing surface: bundled fonts, text placement, clipped polylines,
//! markers and raster images on top of a plotters backend.
//!
//! All coordinates here are *device* pixels (`f64`, rounded when drawn);
//! layout code multiplies its logical sizes by [`Canvas::s`], the device
//! pixels per logical pixel (2 for the supersampled PNG, 1 for SVG).
//!
//! Fonts: DejaVu Sans (regular and bold) from the `dejavu` crate is
//! registered once with plotters' `ab_glyph` text engine, so no system font,
//! fontconfig or freetype is needed. SVG output names the family
//! `"DejaVu Sans, Verdana, sans-serif"` so viewers fall back gracefully.
//!
//! Text is positioned by its baseline; the offsets between plotters' anchor
//! conventions and the baseline differ between the bitmap and SVG backends
//! and are compensated here so that both outputs agree.
//!
//! Rasters: on the bitmap backend they are blitted directly; for SVG a
//! placeholder `<text>` is drawn and later replaced by an embedded PNG
//! `<image>` (see [`crate::encode`]), keeping SVG files small.

use std::cell::RefCell;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::element::{BitMapElement, Circle, PathElement, Polygon, Rectangle, Text};
use plotters::prelude::{DrawingArea, DrawingBackend};
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{
    Color, FontDesc, FontFamily, FontStyle, FontTransform, RGBAColor, ShapeStyle, TextStyle,
};

use crate::encode::{placeholder, PendingRaster};
use crate::error::{backend, PlotError};
pub use crate::geom::Rect;
use crate::geom::{clip_segment, dashes};
use crate::markup;
use crate::palette::Marker;

/// The em of DejaVu Sans as a fraction of ab_glyph's pixel size (which is
/// ascent − descent = 2384 font units, with 2048 units per em).
const EM: f64 = 2048.0 / 2384.0;

/// Font family name under which DejaVu Sans is registered.
pub const FAMILY: &str = "DejaVu Sans, Verdana, sans-serif";

/// Registers the bundled fonts with plotters (idempotent, thread-safe).
pub fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bytes are valid TrueType fonts shipped by the `dejavu` crate;
        // a failure here would be a packaging bug and shows up as a
        // `Backend` font error at the first text drawn.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular());
        let _ = plotters::style::register_font(FAMILY, FontStyle::Bold, dejavu::sans::bold());
    });
}

/// Which backend a canvas draws on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Bitmap,
    Svg,
}

/// A drawing surface with its scale and base font size.
pub struct Canvas<'a, DB: DrawingBackend> {
    pub area: &'a DrawingArea<DB, Shift>,
    pub kind: Kind,
    /// Device pixels per logical pixel.
    pub s: f64,
    /// Base font size in logical pixels.
    pub font: f64,
    pub rasters: RefCell<Vec<PendingRaster>>,
}

impl<DB: DrawingBackend> Canvas<'_, DB> {
    /// Logical length → device pixels.
    pub fn px(&self, logical: f64) -> f64 {
        logical * self.s
    }

    /// Device font size for `rel` times the base font size.
    pub fn fs(&self, rel: f64) -> f64 {
        self.font * rel * self.s
    }

    fn font_desc(&self, size: f64, bold: bool) -> FontDesc<'static> {
        let style = if bold {
            FontStyle::Bold
        } else {
            FontStyle::Normal
        };
        FontDesc::new(FontFamily::Name(FAMILY), size, style)
    }

    /// Width of `text` (subscript markup, see [`crate::markup`]) at device
    /// font size `size`.
    pub fn text_width(&self, text: &str, size: f64, bold: bool) -> Result<f64, PlotError> {
        if markup::is_plain(text) {
            return self.run_width(text, size, bold);
        }
        Ok(markup::layout(text, size, |t, sz| self.run_width(t, sz, bold))?.1)
    }

    /// Width of plain `text` (no markup) at device font size `size`.
    fn run_width(&self, text: &str, size: f64, bold: bool) -> Result<f64, PlotError> {
        if text.is_empty() {
            return Ok(0.0);
        }
        let style = TextStyle::from(self.font_desc(size, bold));
        let (w, _) = self
            .area
            .estimate_text_size(text, &style)
            .map_err(backend)?;
        Ok(f64::from(w))
    }

    /// Height of capital letters and digits at device font size `size`.
    pub fn cap_height(&self, size: f64) -> f64 {
        0.729 * EM * size
    }

    /// Draws `text` (subscript markup, see [`crate::markup`]) with its
    /// baseline at `baseline` (device y; for rotated text, which reads
    /// bottom to top, the baseline is a device x) and anchored horizontally
    /// at `x` (for rotated text: vertically at `x`). Plain text is one
    /// `<text>` element in SVG; marked-up text is one per run.
    #[allow(clippy::too_many_arguments)]
    pub fn text(
        &self,
        text: &str,
        x: f64,
        baseline: f64,
        size: f64,
        bold: bool,
        color: RGBAColor,
        h: HPos,
        rotated: bool,
    ) -> Result<(), PlotError> {
        if markup::is_plain(text) {
            return self.run(text, x, baseline, size, bold, color, h, rotated);
        }
        let (runs, total) = markup::layout(text, size, |t, sz| self.run_width(t, sz, bold))?;
        let start = match h {
            HPos::Left => 0.0,
            HPos::Center => -0.5 * total,
            HPos::Right => -total,
        };
        for r in runs {
            // Along the text: right for horizontal text, up for rotated text
            // (which reads bottom to top); the drop is towards the glyphs'
            // bottom: down, or right for rotated text.
            let along = if rotated {
                x - (start + r.dx)
            } else {
                x + start + r.dx
            };
            let base = baseline + r.drop;
            self.run(
                &r.text,
                along,
                base,
                r.size,
                bold,
                color,
                HPos::Left,
                rotated,
            )?;
        }
        Ok(())
    }

    /// Draws plain `text` (no markup); arguments as for [`Canvas::text`].
    #[allow(clippy::too_many_arguments)]
    fn run(
        &self,
        text: &str,
        x: f64,
        baseline: f64,
        size: f64,
        bold: bool,
        color: RGBAColor,
        h: HPos,
        rotated: bool,
    ) -> Result<(), PlotError> {
        if text.is_empty() {
            return Ok(());
        }
        // Bitmap: ab_glyph puts the baseline half a size below a top-anchored
        // position. SVG: plotters writes font-size = size / 1.24 and
        // dy = 0.76 em; the size is scaled so that the em matches ab_glyph's.
        let (offset, draw_size) = match self.kind {
            Kind::Bitmap => (0.5 * size, size),
            Kind::Svg => (0.76 * EM * size, 1.24 * EM * size),
        };
        let mut font = self.font_desc(draw_size, bold);
        let pos = if rotated {
            font = font.transform(FontTransform::Rotate270);
            (baseline - offset, x)
        } else {
            (x, baseline - offset)
        };
        let style = TextStyle {
            font,
            color: color.to_backend_color(),
            pos: Pos::new(h, VPos::Top),
        };
        let at = (pos.0.round() as i32, pos.1.round() as i32);
        self.area
            .draw(&Text::new(text.to_string(), at, style))
            .map_err(backend)
    }

    /// Draws `text` vertically centred (on its cap height) at `cy`.
    #[allow(clippy::too_many_arguments)]
    pub fn text_mid(
        &self,
        text: &str,
        x: f64,
        cy: f64,
        size: f64,
        bold: bool,
        color: RGBAColor,
        h: HPos,
    ) -> Result<(), PlotError> {
        let base = cy + 0.5 * self.cap_height(size);
        self.text(text, x, base, size, bold, color, h, false)
    }

    fn stroke(&self, color: RGBAColor, width: f64) -> ShapeStyle {
        ShapeStyle {
            color,
            filled: false,
            stroke_width: width.round().max(1.0) as u32,
        }
    }

    /// Draws an unclipped polyline.
    ///
    /// plotters fills wide paths as one polygon, which leaves holes where a
    /// path crosses itself (orbits, phase portraits); on the bitmap backend
    /// wide lines are therefore drawn segment by segment as quads, with round
    /// joins from a width of 3 device pixels. SVG keeps one `<polyline>`.
    pub fn line(&self, pts: &[(f64, f64)], color: RGBAColor, width: f64) -> Result<(), PlotError> {
        if pts.len() < 2 {
            return Ok(());
        }
        let w = width.round().max(1.0);
        if self.kind == Kind::Svg || w <= 1.0 {
            let mut ipts: Vec<(i32, i32)> = pts
                .iter()
                .map(|&(x, y)| (x.round() as i32, y.round() as i32))
                .collect();
            ipts.dedup();
            if ipts.len() < 2 {
                return Ok(());
            }
            return self
                .area
                .draw(&PathElement::new(ipts, self.stroke(color, width)))
                .map_err(backend);
        }
        let mut kept = vec![pts[0]];
        for (i, &p) in pts.iter().enumerate().skip(1) {
            let last = kept[kept.len() - 1];
            if (p.0 - last.0).hypot(p.1 - last.1) >= 0.75 || i == pts.len() - 1 {
                kept.push(p);
            }
        }
        let hw = 0.5 * w;
        let fill = color.filled();
        for seg in kept.windows(2) {
            let (a, b) = (seg[0], seg[1]);
            let len = (b.0 - a.0).hypot(b.1 - a.1);
            if len < 1e-9 {
                continue;
            }
            let (nx, ny) = (-(b.1 - a.1) / len * hw, (b.0 - a.0) / len * hw);
            let quad = [
                (a.0 + nx, a.1 + ny),
                (b.0 + nx, b.1 + ny),
                (b.0 - nx, b.1 - ny),
                (a.0 - nx, a.1 - ny),
            ];
            let q: Vec<(i32, i32)> = quad
                .iter()
                .map(|&(x, y)| (x.round() as i32, y.round() as i32))
                .collect();
            self.area.draw(&Polygon::new(q, fill)).map_err(backend)?;
        }
        if w >= 3.0 {
            let r = hw.round() as i32;
            for &(x, y) in &kept[1..kept.len() - 1] {
                let c = (x.round() as i32, y.round() as i32);
                self.area.draw(&Circle::new(c, r, fill)).map_err(backend)?;
            }
        }
        Ok(())
    }

    /// Draws a polyline clipped to `clip`, optionally dashed with the
    /// pattern `(dash, gap)` in device pixels.
    pub fn polyline(
        &self,
        pts: &[(f64, f64)],
        clip: &Rect,
        color: RGBAColor,
        width: f64,
        dash: Option<(f64, f64)>,
    ) -> Result<(), PlotError> {
        let mut run: Vec<(f64, f64)> = Vec::new();
        let mut runs: Vec<Vec<(f64, f64)>> = Vec::new();
        for w in pts.windows(2) {
            match clip_segment(w[0], w[1], clip) {
                Some((a, b)) => {
                    if run.last() != Some(&a) {
                        if run.len() >= 2 {
                            runs.push(std::mem::take(&mut run));
                        }
                        run.clear();
                        run.push(a);
                    }
                    run.push(b);
                }
                None => {
                    if run.len() >= 2 {
                        runs.push(std::mem::take(&mut run));
                    }
                    run.clear();
                }
            }
        }
        if run.len() >= 2 {
            runs.push(run);
        }
        for r in runs {
            match dash {
                None => self.line(&r, color, width)?,
                Some(pattern) => {
                    for d in dashes(&r, pattern) {
                        self.line(&d, color, width)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// Fills and/or outlines a rectangle.
    pub fn rect(
        &self,
        r: &Rect,
        fill: Option<RGBAColor>,
        stroke: Option<(RGBAColor, f64)>,
    ) -> Result<(), PlotError> {
        let corners = [
            (r.x0.round() as i32, r.y0.round() as i32),
            (r.x1.round() as i32, r.y1.round() as i32),
        ];
        if let Some(c) = fill {
            self.area
                .draw(&Rectangle::new(corners, c.filled()))
                .map_err(backend)?;
        }
        if let Some((c, w)) = stroke {
            self.area
                .draw(&Rectangle::new(corners, self.stroke(c, w)))
                .map_err(backend)?;
        }
        Ok(())
    }

    /// Draws a marker of "radius" `r` centred at `(x, y)`.
    pub fn marker(
        &self,
        shape: Marker,
        (x, y): (f64, f64),
        r: f64,
        fill: RGBAColor,
        outline: Option<(RGBAColor, f64)>,
    ) -> Result<(), PlotError> {
        let pts: Vec<(f64, f64)> = match shape {
            Marker::Circle => {
                let c = (x.round() as i32, y.round() as i32);
                let ri = r.round().max(1.0) as i32;
                self.area
                    .draw(&Circle::new(c, ri, fill.filled()))
                    .map_err(backend)?;
                if let Some((oc, w)) = outline {
                    self.area
                        .draw(&Circle::new(c, ri, self.stroke(oc, w)))
                        .map_err(backend)?;
                }
                return Ok(());
            }
            Marker::Square => {
                let q = 0.88 * r;
                vec![
                    (x - q, y - q),
                    (x + q, y - q),
                    (x + q, y + q),
                    (x - q, y + q),
                ]
            }
            Marker::Triangle => vec![
                (x, y - 1.2 * r),
                (x + 1.1 * r, y + 0.8 * r),
                (x - 1.1 * r, y + 0.8 * r),
            ],
            Marker::TriangleDown => {
                vec![
                    (x, y + 1.2 * r),
                    (x + 1.1 * r, y - 0.8 * r),
                    (x - 1.1 * r, y - 0.8 * r),
                ]
            }
            Marker::Diamond => vec![(x, y - 1.25 * r), (x + r, y), (x, y + 1.25 * r), (x - r, y)],
        };
        let ipts: Vec<(i32, i32)> = pts
            .iter()
            .map(|&(a, b)| (a.round() as i32, b.round() as i32))
            .collect();
        self.area
            .draw(&Polygon::new(ipts.clone(), fill.filled()))
            .map_err(backend)?;
        if let Some((oc, w)) = outline {
            let mut closed = ipts;
            closed.push(closed[0]);
            self.area
                .draw(&PathElement::new(closed, self.stroke(oc, w)))
                .map_err(backend)?;
        }
        Ok(())
    }

    /// Draws an RGB raster with its top-left corner at `(x, y)`.
    pub fn raster(&self, x: i32, y: i32, w: u32, h: u32, rgb: Vec<u8>) -> Result<(), PlotError> {
        match self.kind {
            Kind::Bitmap => {
                let element = BitMapElement::with_owned_buffer((x, y), (w, h), rgb)
                    .ok_or_else(|| PlotError::Backend("raster buffer size mismatch".into()))?;
                self.area.draw(&element).map_err(backend)
            }
            Kind::Svg => {
                let mut rasters = self.rasters.borrow_mut();
                let marker = placeholder(rasters.len());
                rasters.push(PendingRaster { x, y, w, h, rgb });
                drop(rasters);
                let style = TextStyle::from(self.font_desc(10.0, false));
                self.area
                    .draw(&Text::new(marker, (x, y), style))
                    .map_err(backend)
            }
        }
    }
}
