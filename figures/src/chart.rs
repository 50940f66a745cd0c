//! What a chart shows: a title, two titled axes and its series (lines with optional
//! confidence bands, or bars).

use std::ops::Range;

/// A colour, `(red, green, blue)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Color(pub u8, pub u8, pub u8);

impl Color {
    /// The colour as CSS writes it, `#rrggbb`.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.0, self.1, self.2)
    }
}

/// Series colours, in series order (colour-blind-safe "tab10" order).
pub const PALETTE: [Color; 8] = [
    Color(31, 119, 180),
    Color(255, 127, 14),
    Color(44, 160, 44),
    Color(214, 39, 40),
    Color(148, 103, 189),
    Color(140, 86, 75),
    Color(227, 119, 194),
    Color(127, 127, 127),
];

/// The `i`-th colour of [`PALETTE`] (cycling).
pub fn color(i: usize) -> Color {
    PALETTE[i % PALETTE.len()]
}

/// One axis: its title (say the unit) and the range shown.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The title, e.g. `"IoU with the goal"` or `"training step"`.
    pub title: String,
    /// The values shown, low to high.
    pub range: Range<f64>,
}

impl Axis {
    /// An axis titled `title` showing `range`.
    pub fn new(title: impl Into<String>, range: Range<f64>) -> Self {
        Axis {
            title: title.into(),
            range,
        }
    }

    /// An axis titled `title` whose range covers `values` with 5 % room on each side (a
    /// unit-wide range around a single value; 0..1 when there are no finite values).
    pub fn fit(title: impl Into<String>, values: impl IntoIterator<Item = f64>) -> Self {
        let (lo, hi) = values
            .into_iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let range = if !lo.is_finite() {
            0.0..1.0
        } else if hi > lo {
            let pad = 0.05 * (hi - lo);
            lo - pad..hi + pad
        } else {
            lo - 0.5..lo + 0.5
        };
        Axis::new(title, range)
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum SeriesKind {
    /// A line through `points`, with an optional shaded band (`(low, high)` at each point's x,
    /// for example the 95 % confidence interval of a mean).
    Line {
        /// `(x, y)` in drawing order.
        points: Vec<(f64, f64)>,
        /// `(low, high)` per point, or none.
        band: Option<Vec<(f64, f64)>>,
        /// Line width in pixels.
        width: u32,
    },
    /// Filled rectangles `(x0, x1, y0, y1)`, e.g. one segment of stacked bars.
    Bars {
        /// The rectangles.
        rects: Vec<(f64, f64, f64, f64)>,
    },
}

/// One labelled series; its label and colour go in the figure's legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend label.
    pub label: String,
    /// Its colour.
    pub color: Color,
    /// What is drawn.
    pub kind: SeriesKind,
}

impl Series {
    /// A 2-pixel line through `points`.
    pub fn line(label: impl Into<String>, color: Color, points: Vec<(f64, f64)>) -> Self {
        Series {
            label: label.into(),
            color,
            kind: SeriesKind::Line {
                points,
                band: None,
                width: 2,
            },
        }
    }

    /// Filled rectangles `(x0, x1, y0, y1)`.
    pub fn bars(label: impl Into<String>, color: Color, rects: Vec<(f64, f64, f64, f64)>) -> Self {
        Series {
            label: label.into(),
            color,
            kind: SeriesKind::Bars { rects },
        }
    }

    /// The line with a shaded band, `(low, high)` at each of its points (ignored for bars).
    pub fn with_band(mut self, band: Vec<(f64, f64)>) -> Self {
        if let SeriesKind::Line { band: b, .. } = &mut self.kind {
            *b = Some(band);
        }
        self
    }

    /// The line drawn `width` pixels wide (ignored for bars).
    pub fn with_width(mut self, width: u32) -> Self {
        if let SeriesKind::Line { width: w, .. } = &mut self.kind {
            *w = width;
        }
        self
    }
}

/// A chart: title, axes and series.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Shown above the plot area.
    pub title: String,
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// Drawn in order (later on top).
    pub series: Vec<Series>,
}

impl Chart {
    /// An empty chart.
    pub fn new(title: impl Into<String>, x: Axis, y: Axis) -> Self {
        Chart {
            title: title.into(),
            x,
            y,
            series: Vec::new(),
        }
    }

    /// The chart with `series` added on top.
    pub fn with(mut self, series: Series) -> Self {
        self.series.push(series);
        self
    }

    /// Why the chart cannot be drawn, if it cannot.
    pub(crate) fn check(&self) -> Result<(), String> {
        for (name, a) in [("x", &self.x), ("y", &self.y)] {
            if !(a.range.start.is_finite() && a.range.end.is_finite())
                || a.range.start >= a.range.end
            {
                return Err(format!(
                    "the {name} axis '{}' has the range {:?}; it must be finite and low < high",
                    a.title, a.range
                ));
            }
        }
        for s in &self.series {
            if let SeriesKind::Line {
                points,
                band: Some(band),
                ..
            } = &s.kind
                && band.len() != points.len()
            {
                return Err(format!(
                    "the band of '{}' has {} values for {} points; give one (low, high) per point",
                    s.label,
                    band.len(),
                    points.len()
                ));
            }
        }
        Ok(())
    }
}
