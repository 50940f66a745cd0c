//! The training curves as a PNG: four panels (contrastive loss, top-1 retrieval accuracy,
//! reconstruction MSE, prediction MSE) against the step, training rows blue, held-out rows
//! red, the chance level of top-1 grey.
//!
//! Drawn with plotters' bitmap backend and encoded with `image`. Labels (panel title, y range,
//! last step, legend) use the built-in pixel font of [`super::glyphs`], so no font file and no
//! fontconfig are needed; `metrics.csv` has the exact numbers.

use std::path::Path;

use plotters::prelude::*;

use super::error::TrainError;
use super::glyphs::{draw_text, format_number, text_width};
use super::metrics::MetricsRow;

/// Picture size in pixels.
const SIZE: (u32, u32) = (960, 720);

type Getter = fn(&MetricsRow) -> Option<f64>;

/// The panels, in reading order (left to right, top to bottom).
const PANELS: [(&str, Getter); 4] = [
    ("contrastive loss", |r| Some(r.metrics.contrastive_loss)),
    ("top-1 accuracy", |r| Some(r.metrics.top1)),
    ("reconstruction MSE", |r| r.metrics.recon_mse),
    ("prediction MSE", |r| r.metrics.pred_mse),
];

/// Writes the curves of `rows` to `path`.
pub fn plot_curves(rows: &[MetricsRow], path: &Path) -> Result<(), TrainError> {
    let err = |e: &dyn std::fmt::Display| TrainError::Plot {
        path: path.to_path_buf(),
        reason: e.to_string(),
    };
    let mut buf = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        let max_step = rows.iter().map(|r| r.step).max().unwrap_or(1).max(1) as f64;
        for (area, (title, get)) in root.split_evenly((2, 2)).iter().zip(PANELS) {
            let series = |split: &str| -> Vec<(f64, f64)> {
                rows.iter()
                    .filter(|r| r.split == split)
                    .filter_map(|r| get(r).filter(|v| v.is_finite()).map(|v| (r.step as f64, v)))
                    .collect()
            };
            let (train, test) = (series("train"), series("test"));
            let values = train.iter().chain(&test).map(|p| p.1);
            let lo = values.clone().fold(f64::INFINITY, f64::min);
            let hi = values.fold(f64::NEG_INFINITY, f64::max);
            let top1 = std::ptr::fn_addr_eq(get, PANELS[1].1);
            let (lo, hi) = if top1 {
                (0.0, 1.0)
            } else if lo.is_finite() && hi > lo {
                (lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
            } else if lo.is_finite() {
                (lo - 0.5, lo + 0.5)
            } else {
                (0.0, 1.0)
            };
            let mut chart = ChartBuilder::on(area)
                .margin(16)
                .margin_top(34)
                .margin_bottom(26)
                .build_cartesian_2d(0.0..max_step, lo..hi)
                .map_err(|e| err(&e))?;
            label_panel(area, title, (lo, hi), max_step).map_err(|e| err(&e))?;
            chart
                .plotting_area()
                .draw(&Rectangle::new(
                    [(0.0, lo), (max_step, hi)],
                    BLACK.stroke_width(1),
                ))
                .map_err(|e| err(&e))?;
            let chance: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.split == "test")
                .map(|r| (r.step as f64, r.metrics.chance))
                .collect();
            if top1 && !chance.is_empty() {
                chart
                    .draw_series(LineSeries::new(
                        chance,
                        RGBColor(160, 160, 160).stroke_width(1),
                    ))
                    .map_err(|e| err(&e))?;
            }
            chart
                .draw_series(LineSeries::new(train, BLUE.stroke_width(2)))
                .map_err(|e| err(&e))?;
            chart
                .draw_series(LineSeries::new(test, RED.stroke_width(2)))
                .map_err(|e| err(&e))?;
        }
        root.present().map_err(|e| err(&e))?;
    }
    image::save_buffer(path, &buf, SIZE.0, SIZE.1, image::ExtendedColorType::Rgb8)
        .map_err(|e| err(&e))
}

/// Title and legend above the panel, y range at its left edge, last step under it.
fn label_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    (lo, hi): (f64, f64),
    max_step: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, h) = area.dim_in_pixel();
    let (w, h) = (w as i32, h as i32);
    let black = RGBColor(0, 0, 0);
    draw_text(area, title, (16, 10), 3, black)?;
    let legend_x = w - 16 - text_width("TRAIN  TEST", 3);
    draw_text(area, "TRAIN", (legend_x, 10), 3, BLUE)?;
    draw_text(
        area,
        "TEST",
        (legend_x + text_width("TRAIN  ", 3), 10),
        3,
        RED,
    )?;
    draw_text(area, &format_number(hi), (20, 38), 2, black)?;
    draw_text(area, &format_number(lo), (20, h - 26 - 14), 2, black)?;
    draw_text(area, "0", (16, h - 20), 2, black)?;
    let steps = format!("STEP {}", max_step as usize);
    draw_text(
        area,
        &steps,
        (w - 16 - text_width(&steps, 2), h - 20),
        2,
        black,
    )
}

/// Names of the panels in reading order (for documentation and the command line).
pub fn panel_names() -> [&'static str; 4] {
    PANELS.map(|p| p.0)
}
