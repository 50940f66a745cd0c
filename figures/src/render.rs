//! Drawing a figure (a grid of charts and one legend) with plotters, onto an SVG string or a
//! PNG file. Both outputs come from the same [`draw`] function.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::Color as _;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::chart::{Chart, Color, SeriesKind};
use crate::error::FigureError;
use crate::font::{FAMILY, ensure_registered};

/// Charts in a grid, read left to right and top to bottom, with one legend at the right
/// listing every series label once (and what a shaded band means, when a chart has one).
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The charts.
    pub charts: Vec<Chart>,
    /// Charts per row.
    pub columns: usize,
    /// Width and height in pixels (for SVG: user units).
    pub size: (u32, u32),
}

/// One legend row: label, colour, and whether it is a filled box (bars, bands) or a line.
type LegendRow = (String, Color, Swatch);

#[derive(Debug, Clone, Copy, PartialEq)]
enum Swatch {
    Line,
    Box,
    Band,
}

/// What the legend says of a shaded band.
pub(crate) const BAND_LABEL: &str = "shaded: 95 % CI";

impl Figure {
    /// One chart.
    pub fn single(chart: Chart, size: (u32, u32)) -> Self {
        Figure {
            charts: vec![chart],
            columns: 1,
            size,
        }
    }

    /// A grid of `charts`, `columns` per row.
    pub fn grid(charts: Vec<Chart>, columns: usize, size: (u32, u32)) -> Self {
        Figure {
            charts,
            columns: columns.max(1),
            size,
        }
    }

    /// The figure as an SVG document (text as `<text>` in the `sans-serif` family).
    pub fn to_svg(&self) -> Result<String, FigureError> {
        self.check()?;
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size).into_drawing_area();
            draw(self, &root).map_err(|e| FigureError::Draw(e.to_string()))?;
        }
        Ok(svg)
    }

    /// Writes the figure as a PNG file at `path`.
    pub fn write_png(&self, path: &Path) -> Result<(), FigureError> {
        self.check()?;
        let (w, h) = self.size;
        let mut buf = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, self.size).into_drawing_area();
            draw(self, &root).map_err(|e| FigureError::Draw(e.to_string()))?;
        }
        image::save_buffer(path, &buf, w, h, image::ExtendedColorType::Rgb8).map_err(|e| {
            FigureError::Write {
                path: path.to_path_buf(),
                reason: e.to_string(),
            }
        })
    }

    /// Writes `<stem>.svg` and `<stem>.png` (the extensions are appended, so a stem may hold
    /// dots) and returns the SVG text.
    pub fn write(&self, stem: &Path) -> Result<String, FigureError> {
        let with = |ext: &str| {
            let mut p = stem.as_os_str().to_owned();
            p.push(ext);
            std::path::PathBuf::from(p)
        };
        let text = self.to_svg()?;
        let svg = with(".svg");
        std::fs::write(&svg, &text).map_err(|e| FigureError::Write {
            path: svg,
            reason: e.to_string(),
        })?;
        self.write_png(&with(".png"))?;
        Ok(text)
    }

    fn check(&self) -> Result<(), FigureError> {
        if self.size.0 < 200 || self.size.1 < 150 {
            return Err(FigureError::Invalid {
                chart: self
                    .charts
                    .first()
                    .map_or(String::new(), |c| c.title.clone()),
                reason: format!(
                    "the figure is {}×{} pixels; it must be at least 200×150",
                    self.size.0, self.size.1
                ),
            });
        }
        for c in &self.charts {
            c.check().map_err(|reason| FigureError::Invalid {
                chart: c.title.clone(),
                reason,
            })?;
        }
        Ok(())
    }

    /// Every label once, in order of first appearance, then the band note if any band.
    fn legend(&self) -> Vec<LegendRow> {
        let mut rows: Vec<LegendRow> = Vec::new();
        let mut band = false;
        for s in self.charts.iter().flat_map(|c| &c.series) {
            let swatch = match &s.kind {
                SeriesKind::Line { band: b, .. } => {
                    band |= b.is_some();
                    Swatch::Line
                }
                SeriesKind::Bars { .. } => Swatch::Box,
            };
            if !s.label.is_empty() && !rows.iter().any(|r| r.0 == s.label) {
                rows.push((s.label.clone(), s.color, swatch));
            }
        }
        if band {
            rows.push((BAND_LABEL.into(), Color(120, 120, 120), Swatch::Band));
        }
        rows
    }
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

fn rgb(c: Color) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

/// Draws `fig` onto `root`: the charts' grid, then the legend column at the right.
fn draw<DB: DrawingBackend>(fig: &Figure, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
    ensure_registered();
    root.fill(&WHITE)?;
    let legend = fig.legend();
    let label_font = TextStyle::from((FAMILY, 16).into_font());
    let widest = legend
        .iter()
        .map(|r| root.estimate_text_size(&r.0, &label_font).map(|s| s.0))
        .collect::<Result<Vec<_>, _>>()?
        .into_iter()
        .max();
    let (w, _) = root.dim_in_pixel();
    let plots = match widest {
        Some(text) => {
            let key_w = (text + 48).min(w * 2 / 5) as i32;
            let (plots, key) = root.split_horizontally(w as i32 - key_w);
            draw_legend(&legend, &key)?;
            plots
        }
        None => root.clone(),
    };
    let rows = fig.charts.len().div_ceil(fig.columns).max(1);
    for (chart, area) in fig
        .charts
        .iter()
        .zip(plots.split_evenly((rows, fig.columns)))
    {
        draw_chart(chart, &area)?;
    }
    root.present()
}

fn draw_chart<DB: DrawingBackend>(chart: &Chart, area: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
    let mut c = ChartBuilder::on(area)
        .caption(&chart.title, (FAMILY, 20))
        .margin(8)
        .margin_right(18)
        .x_label_area_size(42)
        .y_label_area_size(60)
        .build_cartesian_2d(chart.x.range.clone(), chart.y.range.clone())?;
    c.configure_mesh()
        .x_desc(chart.x.title.as_str())
        .y_desc(chart.y.title.as_str())
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 16))
        .bold_line_style(RGBColor(225, 225, 225))
        .light_line_style(RGBColor(245, 245, 245))
        .x_labels(8)
        .y_labels(6)
        .x_label_formatter(&|v| tick(*v, &chart.x.range))
        .y_label_formatter(&|v| tick(*v, &chart.y.range))
        .draw()?;
    let (lo, hi) = (chart.y.range.start, chart.y.range.end);
    for s in &chart.series {
        let col = rgb(s.color);
        match &s.kind {
            SeriesKind::Line {
                points,
                band,
                width,
            } => {
                if let Some(band) = band {
                    // Bands of one-trial means are infinite: clamp them to the plot.
                    let clamp = |v: f64, y: f64| if v.is_nan() { y } else { v.clamp(lo, hi) };
                    let upper = points.iter().zip(band).map(|(p, b)| (p.0, clamp(b.1, p.1)));
                    let lower = points.iter().zip(band).map(|(p, b)| (p.0, clamp(b.0, p.1)));
                    let outline: Vec<(f64, f64)> =
                        upper.chain(lower.rev().collect::<Vec<_>>()).collect();
                    c.draw_series(std::iter::once(Polygon::new(
                        outline,
                        col.mix(0.18).filled(),
                    )))?;
                }
                c.draw_series(LineSeries::new(
                    points.iter().copied(),
                    col.stroke_width(*width),
                ))?;
            }
            SeriesKind::Bars { rects } => {
                c.draw_series(
                    rects.iter().map(|&(x0, x1, y0, y1)| {
                        Rectangle::new([(x0, y0), (x1, y1)], col.filled())
                    }),
                )?;
            }
        }
    }
    Ok(())
}

/// A tick label with as many decimals as the axis's tick spacing needs (`10`, `0.2`, `0.015`).
fn tick(v: f64, range: &std::ops::Range<f64>) -> String {
    let step = (range.end - range.start) / 6.0;
    let decimals = (-step.log10().floor()).clamp(0.0, 6.0) as usize;
    let text = format!("{v:.decimals$}");
    // no "-0"
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

fn draw_legend<DB: DrawingBackend>(
    rows: &[LegendRow],
    area: &DrawingArea<DB, Shift>,
) -> DrawResult<DB> {
    let style = TextStyle::from((FAMILY, 16).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, color, swatch)) in rows.iter().enumerate() {
        let y = 44 + i as i32 * 22;
        let col = rgb(*color);
        match swatch {
            Swatch::Line => area.draw(&PathElement::new(
                vec![(6, y), (30, y)],
                col.stroke_width(3),
            ))?,
            Swatch::Box => area.draw(&Rectangle::new([(8, y - 6), (28, y + 6)], col.filled()))?,
            Swatch::Band => area.draw(&Rectangle::new(
                [(6, y - 6), (30, y + 6)],
                col.mix(0.25).filled(),
            ))?,
        }
        area.draw(&Text::new(label.clone(), (38, y), style.clone()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::tick;

    #[test]
    fn tick_labels_carry_the_decimals_the_axis_needs() {
        assert_eq!(tick(10.0, &(0.0..40.0)), "10");
        assert_eq!(tick(0.2, &(0.0..1.0)), "0.2");
        assert_eq!(tick(0.015, &(0.01..0.03)), "0.015");
        assert_eq!(tick(-0.0, &(-1.0..1.0)), "0.0");
    }
}
