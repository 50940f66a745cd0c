//! The training curves as a PNG: four panels (contrastive loss, top-1 retrieval accuracy,
//! reconstruction MSE, prediction MSE) against the training step, training batches blue,
//! held-out batches red, the chance level of top-1 grey; axis titles with units and one
//! legend. `metrics.csv` has the exact numbers.

use std::path::Path;

use drape_figures::{Axis, Chart, Color, Figure, Series, color};

use super::error::TrainError;
use super::metrics::MetricsRow;

/// Picture size in pixels.
const SIZE: (u32, u32) = (960, 720);

type Getter = fn(&MetricsRow) -> Option<f64>;

/// The panels in reading order (left to right, top to bottom): title, y-axis title, value.
const PANELS: [(&str, &str, Getter); 4] = [
    ("contrastive loss", "InfoNCE loss (nats)", |r| {
        Some(r.metrics.contrastive_loss)
    }),
    ("top-1 accuracy", "top-1 retrieval accuracy", |r| {
        Some(r.metrics.top1)
    }),
    ("reconstruction MSE", "MSE (pixels in [−1, 1])", |r| {
        r.metrics.recon_mse
    }),
    ("prediction MSE", "MSE (pixels in [−1, 1])", |r| {
        r.metrics.pred_mse
    }),
];

/// The legend labels of the splits, as `metrics.csv` names them (`train`, `test`).
const SPLITS: [(&str, &str); 2] = [("train", "training batches"), ("test", "held-out batches")];

/// Writes the curves of `rows` to `path`.
pub fn plot_curves(rows: &[MetricsRow], path: &Path) -> Result<(), TrainError> {
    let max_step = rows.iter().map(|r| r.step).max().unwrap_or(1).max(1) as f64;
    let charts = PANELS
        .iter()
        .enumerate()
        .map(|(panel, (title, y_title, get))| {
            let series = |split: &str| -> Vec<(f64, f64)> {
                rows.iter()
                    .filter(|r| r.split == split)
                    .filter_map(|r| get(r).filter(|v| v.is_finite()).map(|v| (r.step as f64, v)))
                    .collect()
            };
            let lines: Vec<(&str, Vec<(f64, f64)>)> = SPLITS
                .iter()
                .map(|(split, label)| (*label, series(split)))
                .collect();
            let top1 = panel == 1;
            let y = if top1 {
                Axis::new(*y_title, 0.0..1.0)
            } else {
                Axis::fit(*y_title, lines.iter().flat_map(|l| l.1.iter().map(|p| p.1)))
            };
            let mut chart = Chart::new(*title, Axis::new("training step", 0.0..max_step), y);
            if top1 {
                let chance = rows
                    .iter()
                    .filter(|r| r.split == "test")
                    .map(|r| (r.step as f64, r.metrics.chance))
                    .collect();
                chart = chart.with(
                    Series::line("chance (top-1)", Color(160, 160, 160), chance).with_width(1),
                );
            }
            for (i, (label, points)) in lines.into_iter().enumerate() {
                chart = chart.with(Series::line(label, split_color(i), points));
            }
            chart
        })
        .collect();
    Figure::grid(charts, 2, SIZE)
        .write_png(path)
        .map_err(|e| TrainError::Plot {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })
}

/// Training blue, held-out red (the palette's first and fourth colours).
fn split_color(i: usize) -> Color {
    [color(0), color(3)][i]
}

/// Names of the panels in reading order (for documentation and the command line).
pub fn panel_names() -> [&'static str; 4] {
    PANELS.map(|p| p.0)
}
