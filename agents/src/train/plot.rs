//! The training curves as a PNG: four panels (contrastive loss, top-1 retrieval accuracy,
//! reconstruction MSE, prediction MSE) against the step, training rows blue, held-out rows
//! red, the chance level of top-1 grey.
//!
//! Drawn with plotters' bitmap backend and encoded with `image`. The panels carry no text,
//! so no font (and no fontconfig) is needed: panel order and colours are fixed and
//! documented, and `metrics.csv` has the numbers.

use std::path::Path;

use plotters::prelude::*;

use super::error::TrainError;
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
        for (area, (_, get)) in root.split_evenly((2, 2)).iter().zip(PANELS) {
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
            let (lo, hi) = if lo.is_finite() && hi > lo {
                (lo - 0.05 * (hi - lo), hi + 0.05 * (hi - lo))
            } else if lo.is_finite() {
                (lo - 0.5, lo + 0.5)
            } else {
                (0.0, 1.0)
            };
            let mut chart = ChartBuilder::on(area)
                .margin(16)
                .build_cartesian_2d(0.0..max_step, lo..hi)
                .map_err(|e| err(&e))?;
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
            if std::ptr::fn_addr_eq(get, PANELS[1].1) && !chance.is_empty() {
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

/// Names of the panels in reading order (for documentation and the command line).
pub fn panel_names() -> [&'static str; 4] {
    PANELS.map(|p| p.0)
}
