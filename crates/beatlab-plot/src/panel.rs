//! The two kinds of panel: [`LinePanel`] (series against axes) and
//! [`MapPanel`] (a scalar field on a grid with colour bar and contour lines).
//!
//! Both are plain data with public fields plus small builders; nothing here
//! draws. Defaults: linear axes, automatic ranges (data extent plus 5 %
//! padding, non-finite values ignored, a constant range widened), automatic
//! legend placement, no fixed aspect ratio.

use crate::series::{Annotation, LegendPos, Scale, Series};

/// A panel of series (lines, markers, stems) against x and y axes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinePanel {
    /// Title above the panel.
    pub title: String,
    /// Label under the x axis.
    pub x_label: String,
    /// Label left of the y axis (written vertically).
    pub y_label: String,
    /// Scale of the x axis.
    pub x_scale: Scale,
    /// Scale of the y axis.
    pub y_scale: Scale,
    /// The data; drawn in order, later series on top.
    pub series: Vec<Series>,
    /// Vertical lines and labelled points drawn over the data.
    pub annotations: Vec<Annotation>,
    /// Fixed x range (in data units); `None` = automatic.
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range (in data units); `None` = automatic.
    pub y_range: Option<(f64, f64)>,
    /// One data unit is as long on both axes (orbits, circles look round);
    /// the automatic ranges are widened to achieve it. Only meaningful when
    /// both axes are linear; ignored otherwise.
    pub equal_aspect: bool,
    /// Legend placement. A legend is drawn when at least one series carries
    /// a label.
    pub legend: LegendPos,
}

impl LinePanel {
    /// An empty panel with linear axes.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        LinePanel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            ..LinePanel::default()
        }
    }

    /// Adds a series.
    pub fn series(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Adds an annotation.
    pub fn annotation(mut self, annotation: Annotation) -> Self {
        self.annotations.push(annotation);
        self
    }

    /// Makes the x axis logarithmic.
    pub fn log_x(mut self) -> Self {
        self.x_scale = Scale::Log10;
        self
    }

    /// Makes the y axis logarithmic.
    pub fn log_y(mut self) -> Self {
        self.y_scale = Scale::Log10;
        self
    }

    /// Ticks on whole numbers only along x (mode numbers, coordinate indices).
    pub fn index_x(mut self) -> Self {
        self.x_scale = Scale::Index;
        self
    }

    /// Fixes the x range.
    pub fn x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    /// Fixes the y range.
    pub fn y_range(mut self, lo: f64, hi: f64) -> Self {
        self.y_range = Some((lo, hi));
        self
    }

    /// Requests equal data units on both axes.
    pub fn equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }

    /// Sets the legend placement.
    pub fn legend(mut self, legend: LegendPos) -> Self {
        self.legend = legend;
        self
    }
}

/// How a map's cells are coloured.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MapFill {
    /// Continuous colour map, bilinearly interpolated between grid nodes
    /// (in colour-scale space).
    #[default]
    Smooth,
    /// Filled contours: one flat colour per band between consecutive
    /// `contour_levels` (falls back to `Smooth` without levels).
    Bands,
}

/// A scalar field `values[i * nx + j] = f(x[j], y[i])` drawn as a colour
/// raster with a colour bar, labelled contour lines and marked points.
///
/// Colours use the viridis map over the finite values (positive ones on a
/// logarithmic colour scale), or over `color_range` when given. Special
/// cells: `+inf` ("degenerate", e.g. an infinite beat period) is drawn white
/// with grey hatching and listed as "∞" beside the colour bar; `NaN`, `-inf`
/// and (on a log colour scale) values `<= 0` are drawn light grey and listed
/// as "n/a". Contour lines are not drawn through cells with such corners.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MapPanel {
    /// Title above the panel.
    pub title: String,
    /// Label under the x axis.
    pub x_label: String,
    /// Label left of the y axis.
    pub y_label: String,
    /// Scale of the x axis (the grid is interpolated in this space).
    pub x_scale: Scale,
    /// Scale of the y axis.
    pub y_scale: Scale,
    /// Grid abscissae, `nx >= 2`, strictly ascending.
    pub x: Vec<f64>,
    /// Grid ordinates, `ny >= 2`, strictly ascending.
    pub y: Vec<f64>,
    /// Row-major `ny × nx` values; row `i` belongs to `y[i]`.
    pub values: Vec<f64>,
    /// Scale of the colour axis.
    pub color_scale: Scale,
    /// Fixed colour range (data units); `None` = extent of the finite values.
    pub color_range: Option<(f64, f64)>,
    /// Label of the colour bar (written vertically to its right).
    pub colorbar_label: String,
    /// Values at which contour lines are drawn and labelled.
    pub contour_levels: Vec<f64>,
    /// Colouring of the cells.
    pub fill: MapFill,
    /// Marked points (or vertical lines) drawn over the map.
    pub points: Vec<Annotation>,
}

impl MapPanel {
    /// A map with linear axes and colour scale.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x: Vec<f64>,
        y: Vec<f64>,
        values: Vec<f64>,
    ) -> Self {
        MapPanel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x,
            y,
            values,
            ..MapPanel::default()
        }
    }

    /// Makes the x axis logarithmic.
    pub fn log_x(mut self) -> Self {
        self.x_scale = Scale::Log10;
        self
    }

    /// Makes the y axis logarithmic.
    pub fn log_y(mut self) -> Self {
        self.y_scale = Scale::Log10;
        self
    }

    /// Makes the colour scale logarithmic.
    pub fn log_color(mut self) -> Self {
        self.color_scale = Scale::Log10;
        self
    }

    /// Fixes the colour range.
    pub fn color_range(mut self, lo: f64, hi: f64) -> Self {
        self.color_range = Some((lo, hi));
        self
    }

    /// Sets the colour bar label.
    pub fn colorbar_label(mut self, label: impl Into<String>) -> Self {
        self.colorbar_label = label.into();
        self
    }

    /// Sets the contour levels.
    pub fn contour_levels(mut self, levels: Vec<f64>) -> Self {
        self.contour_levels = levels;
        self
    }

    /// Sets the fill mode.
    pub fn fill(mut self, fill: MapFill) -> Self {
        self.fill = fill;
        self
    }

    /// Adds a marked point or line.
    pub fn point(mut self, point: Annotation) -> Self {
        self.points.push(point);
        self
    }
}

/// One cell of a figure.
#[derive(Debug, Clone, PartialEq)]
pub enum Panel {
    /// Series against axes.
    Lines(LinePanel),
    /// Scalar field with colour bar.
    Map(MapPanel),
}

impl Panel {
    /// The panel's title.
    pub fn title(&self) -> &str {
        match self {
            Panel::Lines(p) => &p.title,
            Panel::Map(p) => &p.title,
        }
    }
}

impl From<LinePanel> for Panel {
    fn from(p: LinePanel) -> Self {
        Panel::Lines(p)
    }
}

impl From<MapPanel> for Panel {
    fn from(p: MapPanel) -> Self {
        Panel::Map(p)
    }
}
