//! Figures: a grid of panels with an optional overall title, checked as a
//! whole and rendered to PNG bytes or SVG text; plus [`log_levels`].
//!
//! Layout: `columns` panels per row, as many rows as needed, each panel
//! `panel_width × panel_height` logical pixels; the overall title adds a
//! strip of `round(2.6 · font_size)` pixels on top. The PNG has exactly these
//! pixel dimensions (drawn at 2× and downsampled for antialiasing); the SVG
//! uses them as its user units. Every panel is checked before anything is
//! drawn, so an error never leaves a half-rendered figure.

use std::cell::RefCell;

use plotters::prelude::{BitMapBackend, DrawingBackend, IntoDrawingArea, SVGBackend};
use plotters::style::text_anchor::HPos;
use plotters::style::{Color, WHITE};

use crate::canvas::{register_fonts, Canvas, Kind, Rect};
use crate::encode::{downsample, embed_rasters, png_bytes, SUPERSAMPLE};
use crate::error::{backend, PlotError};
use crate::palette::INK;
use crate::panel::Panel;
use crate::{line_panel, map_check, map_panel};

/// A grid of panels.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Overall title (bold, centred on top); `None` = no title strip.
    pub title: Option<String>,
    /// The panels, filled row by row.
    pub panels: Vec<Panel>,
    /// Panels per row (default 2).
    pub columns: usize,
    /// Width of one panel in pixels (default 560, minimum 160).
    pub panel_width: u32,
    /// Height of one panel in pixels (default 400, minimum 120).
    pub panel_height: u32,
    /// Base font size in pixels (default 14); all text scales with it.
    pub font_size: f64,
}

impl Default for Figure {
    fn default() -> Self {
        Figure {
            title: None,
            panels: Vec::new(),
            columns: 2,
            panel_width: 560,
            panel_height: 400,
            font_size: 14.0,
        }
    }
}

impl Figure {
    /// A figure of the given panels with default layout.
    pub fn new(panels: Vec<Panel>) -> Self {
        Figure {
            panels,
            ..Figure::default()
        }
    }

    /// Sets the overall title.
    pub fn title(mut self, title: impl Into<String>) -> Self {
        self.title = Some(title.into());
        self
    }

    /// Sets the number of columns.
    pub fn columns(mut self, columns: usize) -> Self {
        self.columns = columns;
        self
    }

    /// Sets the size of each panel.
    pub fn panel_size(mut self, width: u32, height: u32) -> Self {
        self.panel_width = width;
        self.panel_height = height;
        self
    }

    /// Sets the base font size.
    pub fn font_size(mut self, size: f64) -> Self {
        self.font_size = size;
        self
    }

    /// Number of panel rows.
    pub fn rows(&self) -> usize {
        self.panels.len().div_ceil(self.columns.max(1))
    }

    /// Height of the title strip in pixels (0 without title).
    pub fn title_height(&self) -> u32 {
        if self.title.is_some() {
            (2.6 * self.font_size).round() as u32
        } else {
            0
        }
    }

    /// Output size in pixels: `(columns · panel_width, rows · panel_height +
    /// title_height)`.
    pub fn size(&self) -> (u32, u32) {
        let w = self.columns as u32 * self.panel_width;
        (
            w,
            self.rows() as u32 * self.panel_height + self.title_height(),
        )
    }
}

enum Checked<'a> {
    Lines(line_panel::Checked<'a>),
    Map(map_check::Checked<'a>),
}

fn check(fig: &Figure) -> Result<Vec<Checked<'_>>, PlotError> {
    if fig.panels.is_empty() {
        return Err(PlotError::EmptyFigure);
    }
    let bad = |reason: String| Err(PlotError::InvalidLayout { reason });
    if fig.columns == 0 {
        return bad("columns must be at least 1".into());
    }
    if fig.panel_width < 160 || fig.panel_height < 120 {
        return bad(format!(
            "panels of {}×{} px are too small (min 160×120)",
            fig.panel_width, fig.panel_height
        ));
    }
    if !(fig.font_size >= 6.0 && fig.font_size <= 48.0) {
        return bad(format!("font size {} outside 6..=48 px", fig.font_size));
    }
    let (w, h) = fig.size();
    if w > 16384 || h > 16384 {
        return bad(format!("figure of {w}×{h} px exceeds 16384 px"));
    }
    fig.panels
        .iter()
        .enumerate()
        .map(|(i, p)| match p {
            Panel::Lines(l) => line_panel::check(i, l).map(Checked::Lines),
            Panel::Map(m) => map_check::check(i, m).map(Checked::Map),
        })
        .collect()
}

fn draw<DB: DrawingBackend>(
    c: &Canvas<'_, DB>,
    fig: &Figure,
    checked: &[Checked<'_>],
) -> Result<(), PlotError> {
    c.area.fill(&WHITE).map_err(backend)?;
    let top = c.px(f64::from(fig.title_height()));
    if let Some(title) = &fig.title {
        let fs = c.fs(1.4);
        let (w, _) = fig.size();
        let base = 0.5 * top + 0.5 * c.cap_height(fs);
        c.text(
            title,
            c.px(f64::from(w) / 2.0),
            base,
            fs,
            true,
            INK.to_rgba(),
            HPos::Center,
            false,
        )?;
    }
    let (pw, ph) = (
        c.px(f64::from(fig.panel_width)),
        c.px(f64::from(fig.panel_height)),
    );
    for (i, k) in checked.iter().enumerate() {
        let (col, row) = (i % fig.columns, i / fig.columns);
        let x0 = col as f64 * pw;
        let y0 = top + row as f64 * ph;
        let area = Rect {
            x0,
            y0,
            x1: x0 + pw,
            y1: y0 + ph,
        };
        match k {
            Checked::Lines(l) => line_panel::draw(c, area, l)?,
            Checked::Map(m) => map_panel::draw(c, area, m)?,
        }
    }
    Ok(())
}

/// Renders the figure as PNG bytes of [`Figure::size`] pixels.
pub fn render_png(fig: &Figure) -> Result<Vec<u8>, PlotError> {
    let checked = check(fig)?;
    register_fonts();
    let (w, h) = fig.size();
    let (sw, sh) = (w * SUPERSAMPLE, h * SUPERSAMPLE);
    let mut buf = vec![255u8; (sw as usize) * (sh as usize) * 3];
    {
        let area = BitMapBackend::with_buffer(&mut buf, (sw, sh)).into_drawing_area();
        let canvas = Canvas {
            area: &area,
            kind: Kind::Bitmap,
            s: f64::from(SUPERSAMPLE),
            font: fig.font_size,
            rasters: RefCell::new(Vec::new()),
        };
        draw(&canvas, fig, &checked)?;
        area.present().map_err(backend)?;
    }
    png_bytes(&downsample(&buf, w, h, SUPERSAMPLE), w, h)
}

/// Renders the figure as an SVG document of [`Figure::size`] user units.
/// Text stays text (`<text>` elements); map rasters are embedded PNGs.
pub fn render_svg(fig: &Figure) -> Result<String, PlotError> {
    let checked = check(fig)?;
    register_fonts();
    let (w, h) = fig.size();
    let mut svg = String::new();
    let rasters = {
        let area = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        let canvas = Canvas {
            area: &area,
            kind: Kind::Svg,
            s: 1.0,
            font: fig.font_size,
            rasters: RefCell::new(Vec::new()),
        };
        draw(&canvas, fig, &checked)?;
        area.present().map_err(backend)?;
        canvas.rasters.into_inner()
    };
    embed_rasters(&mut svg, &rasters)?;
    Ok(svg)
}

/// Contour levels between `min` and `max` (inclusive), `per_decade` per
/// decade, roughly equally spaced on a log scale: 1 → {1}, 2 → {1, 3},
/// 3 → {1, 2, 5} × 10ᵏ; larger counts use 10^(i/n) rounded to two
/// significant digits. Empty if `min <= 0`, `min > max`, a bound is not
/// finite or `per_decade == 0`.
pub fn log_levels(min: f64, max: f64, per_decade: usize) -> Vec<f64> {
    if !(min > 0.0 && min.is_finite() && max.is_finite() && min <= max) || per_decade == 0 {
        return Vec::new();
    }
    let mantissas: Vec<f64> = match per_decade {
        1 => vec![1.0],
        2 => vec![1.0, 3.0],
        3 => vec![1.0, 2.0, 5.0],
        n => (0..n)
            .map(|i| {
                let m = 10f64.powf(i as f64 / n as f64);
                (m * 10.0).round() / 10.0
            })
            .collect(),
    };
    let (k0, k1) = (
        min.log10().floor() as i32 - 1,
        max.log10().ceil() as i32 + 1,
    );
    let tol = 1e-9;
    let mut out = Vec::new();
    for k in k0..=k1 {
        for &m in &mantissas {
            let v = m * 10f64.powi(k);
            if v >= min * (1.0 - tol) && v <= max * (1.0 + tol) {
                out.push(v);
            }
        }
    }
    out.dedup();
    out
}
