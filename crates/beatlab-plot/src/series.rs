//! Data series, axis scales, line styles and annotations: the vocabulary of a
//! line panel.
//!
//! A [`Series`] is a list of `(x, y)` points. Points with a non-finite
//! coordinate, or a coordinate `<= 0` on a logarithmic axis, are skipped and
//! break the line there. Colours are indices into the ten-colour palette
//! (matplotlib's tab10: blue, orange, green, red, purple, brown, pink, grey,
//! olive, cyan); `None` means "the series' position in its panel".

/// How values map onto an axis (or onto the colour bar of a map).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// Linear axis with "nice" 1-2-2.5-5 ticks.
    #[default]
    Linear,
    /// Base-10 logarithmic axis with ticks at decades (and 2…9 minor grid
    /// lines); values `<= 0` cannot be shown.
    Log10,
    /// Linear axis whose ticks fall on whole numbers only (mode numbers,
    /// coordinate indices).
    Index,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// Solid polyline.
    #[default]
    Line,
    /// Dashed polyline.
    Dashed,
    /// Markers only (shape cycles with the colour index: circle, square,
    /// triangle, diamond, inverted triangle).
    Markers,
    /// Solid polyline with markers at the points.
    LineMarkers,
    /// Vertical stems from the axis base (0 on a linear y axis, the bottom of
    /// a logarithmic one) to each point, with a marker on top: for spectra
    /// and per-mode errors.
    Stems,
}

impl Style {
    /// Whether the style draws a connecting line.
    pub fn has_line(self) -> bool {
        matches!(self, Style::Line | Style::Dashed | Style::LineMarkers)
    }

    /// Whether the style draws markers.
    pub fn has_markers(self) -> bool {
        matches!(self, Style::Markers | Style::LineMarkers | Style::Stems)
    }
}

/// One data series of a line panel.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label; an empty label keeps the series out of the legend.
    pub label: String,
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates; must have the same length as `x`.
    pub y: Vec<f64>,
    /// Drawing style (default [`Style::Line`]).
    pub style: Style,
    /// Palette index (0–9, taken modulo 10); `None` = position in the panel.
    pub color: Option<usize>,
    /// Line width in pixels (default 2, 0 is taken as 1); markers scale
    /// with it.
    pub width: u32,
}

impl Default for Series {
    /// An empty, unlabelled solid line of width 2 with automatic colour.
    fn default() -> Self {
        Series::new("", Vec::new(), Vec::new())
    }
}

impl Series {
    /// A solid line series of width 2 with automatic colour.
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            style: Style::Line,
            color: None,
            width: 2,
        }
    }

    /// Sets the drawing style.
    pub fn style(mut self, style: Style) -> Self {
        self.style = style;
        self
    }

    /// Sets the palette index.
    pub fn color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }

    /// Sets the line width in pixels.
    pub fn width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }

    /// An envelope as two dashed series, `+|a(t)|` (labelled) and `−|a(t)|`
    /// (unlabelled), in palette colour `color`. Taking the magnitude means the
    /// two lines never cross, even where a signed amplitude such as Eq. (13)'s
    /// `2A cos(Δω t/2)` changes sign; a non-finite value stays non-finite
    /// (a gap in both lines).
    pub fn envelope_pair(
        label: impl Into<String>,
        t: &[f64],
        a: &[f64],
        color: usize,
    ) -> [Series; 2] {
        let upper: Vec<f64> = a.iter().map(|v| v.abs()).collect();
        let lower: Vec<f64> = upper.iter().map(|v| -v).collect();
        [(label.into(), upper), (String::new(), lower)].map(|(l, y)| {
            Series::new(l, t.to_vec(), y)
                .style(Style::Dashed)
                .color(color)
        })
    }
}

/// A marked position in a panel.
///
/// With `y == None` it is a dashed vertical line across the whole panel at
/// `x` (e.g. an analytic frequency in a spectrum); with `Some(y)` it is a
/// labelled point marker (e.g. a coalescence point on a map). Labels are
/// written next to the mark; labels of neighbouring vertical lines are
/// staggered so that they do not overlap.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Annotation {
    /// Abscissa of the line or point.
    pub x: f64,
    /// Ordinate of the point; `None` for a vertical line.
    pub y: Option<f64>,
    /// Text written next to the mark (may be empty).
    pub label: String,
}

impl Annotation {
    /// A vertical line at `x`.
    pub fn vline(x: f64, label: impl Into<String>) -> Self {
        Annotation {
            x,
            y: None,
            label: label.into(),
        }
    }

    /// A labelled point marker at `(x, y)`.
    pub fn point(x: f64, y: f64, label: impl Into<String>) -> Self {
        Annotation {
            x,
            y: Some(y),
            label: label.into(),
        }
    }
}

/// Where the legend of a line panel goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendPos {
    /// The inside corner that hides the fewest data points (ties: upper
    /// right, upper left, lower right, lower left). If every corner hides
    /// more than 0.5 % of the points: with an automatic y range and a legend
    /// at most about a third of the plot high, the y range is extended
    /// upwards to make room above the data; otherwise a legend of four or
    /// more entries goes outside on the right.
    #[default]
    Auto,
    /// Inside, upper right corner.
    UpperRight,
    /// Inside, upper left corner.
    UpperLeft,
    /// Inside, lower right corner.
    LowerRight,
    /// Inside, lower left corner.
    LowerLeft,
    /// Outside, right of the plot (which narrows accordingly).
    Right,
    /// No legend.
    Hidden,
}

/// Transforms a value into axis space: identity or `log10`; `None` when the
/// value cannot be shown (non-finite, or `<= 0` on a log axis).
pub fn to_axis(scale: Scale, v: f64) -> Option<f64> {
    match scale {
        Scale::Linear | Scale::Index => v.is_finite().then_some(v),
        Scale::Log10 => (v.is_finite() && v > 0.0).then(|| v.log10()),
    }
}

/// Inverse of [`to_axis`].
pub fn from_axis(scale: Scale, t: f64) -> f64 {
    match scale {
        Scale::Linear | Scale::Index => t,
        Scale::Log10 => 10f64.powf(t),
    }
}
