//! PNG plots of the leaderboard: mean IoU over the episode per agent (one plot per task) and,
//! for agents with several models, which model planned when (stacked bars over tenths of the
//! episode, as in the thesis's Figure 4-11). The pictures carry only numbers (drawn with the
//! built-in pixel font, so no font files are needed); titles and legends are in the HTML page,
//! with the same colours ([`COLORS`]).

use std::path::Path;

use drape_agents::train::glyphs::{draw_text, format_number};
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Entry, Leaderboard, TaskBoard};
use crate::error::{BenchError, Result};

/// A drawn plot: its task, file name relative to the output folder, caption, and legend
/// (label, colour as `#rrggbb`).
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The env id.
    pub task: String,
    /// File name relative to the output folder.
    pub file: String,
    /// What it shows.
    pub caption: String,
    /// Series labels with their colours.
    pub legend: Vec<(String, String)>,
}

/// Line and bar colours, in series order.
pub const COLORS: [(u8, u8, u8); 8] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
];

const SIZE: (u32, u32) = (640, 360);

fn color(i: usize) -> RGBColor {
    let (r, g, b) = COLORS[i % COLORS.len()];
    RGBColor(r, g, b)
}

fn hex(i: usize) -> String {
    let (r, g, b) = COLORS[i % COLORS.len()];
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The task's short name, e.g. `SmoothCloth`.
pub fn short(task: &str) -> String {
    task.trim_start_matches("drape/")
        .trim_end_matches("-v0")
        .to_string()
}

/// Draws every plot into `out/plots/`.
pub fn draw(board: &Leaderboard, out: &Path) -> Result<Vec<Plot>> {
    let dir = out.join("plots");
    std::fs::create_dir_all(&dir).map_err(|e| BenchError::io(&dir, e))?;
    let mut plots = Vec::new();
    for t in &board.tasks {
        let file = format!("plots/{}-iou.png", short(&t.task));
        render(&out.join(&file), |area| iou_curves(t, area))?;
        plots.push(Plot {
            task: t.task.clone(),
            file,
            caption: "mean IoU with the final goal (y) after each action (x)".into(),
            legend: t
                .entries
                .iter()
                .enumerate()
                .map(|(i, e)| (e.agent.clone(), hex(i)))
                .collect(),
        });
        for e in t.entries.iter().filter(|e| e.switching.len() > 1) {
            let agent = crate::spec::file_stem(&e.agent);
            let file = format!("plots/{}-{agent}-switching.png", short(&t.task));
            render(&out.join(&file), |area| switching(e, area))?;
            plots.push(Plot {
                task: t.task.clone(),
                file,
                caption: format!(
                    "{}: steps planned by each model (y) per tenth of the episode (x), all trials",
                    e.agent
                ),
                legend: e
                    .latent_sizes
                    .iter()
                    .enumerate()
                    .map(|(m, k)| (format!("k = {k}"), hex(m)))
                    .collect(),
            });
        }
    }
    Ok(plots)
}

type DrawResult = std::result::Result<(), Box<dyn std::error::Error>>;

fn render(
    path: &Path,
    f: impl FnOnce(&DrawingArea<BitMapBackend<'_>, Shift>) -> DrawResult,
) -> Result<()> {
    let err =
        |e: &dyn std::fmt::Display| BenchError::io(path, std::io::Error::other(e.to_string()));
    let mut buf = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(&e))?;
        f(&root).map_err(|e| err(&e))?;
        root.present().map_err(|e| err(&e))?;
    }
    image::save_buffer(path, &buf, SIZE.0, SIZE.1, image::ExtendedColorType::Rgb8)
        .map_err(|e| err(&e))
}

/// A chart area with a frame and the y range written at the left, the x range below.
type Chart<'a, 'b> = ChartContext<
    'a,
    BitMapBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

fn frame<'a, 'b>(
    area: &'a DrawingArea<BitMapBackend<'b>, Shift>,
    x: f64,
    y: f64,
) -> std::result::Result<Chart<'a, 'b>, Box<dyn std::error::Error>> {
    let chart = ChartBuilder::on(area)
        .margin(14)
        .margin_left(48)
        .margin_bottom(30)
        .build_cartesian_2d(0.0..x, 0.0..y)?;
    chart
        .plotting_area()
        .draw(&Rectangle::new([(0.0, 0.0), (x, y)], BLACK.stroke_width(1)))?;
    let (w, h) = (SIZE.0 as i32, SIZE.1 as i32);
    draw_text(area, &format_number(y), (6, 14), 2, BLACK)?;
    draw_text(area, "0", (30, h - 40), 2, BLACK)?;
    draw_text(area, "0", (48, h - 22), 2, BLACK)?;
    draw_text(area, &format_number(x), (w - 40, h - 22), 2, BLACK)?;
    Ok(chart)
}

fn iou_curves(t: &TaskBoard, area: &DrawingArea<BitMapBackend<'_>, Shift>) -> DrawResult {
    let len = t
        .entries
        .iter()
        .map(|e| e.iou_curve.len())
        .max()
        .unwrap_or(2)
        .max(2)
        - 1;
    let top = t
        .entries
        .iter()
        .flat_map(|e| e.iou_curve.iter().copied())
        .fold(0.0f64, f64::max);
    let top = ((top * 1.1).min(1.0) * 10.0).ceil() / 10.0;
    let mut chart = frame(area, len as f64, top.max(0.1))?;
    for (i, e) in t.entries.iter().enumerate() {
        let pts = e.iou_curve.iter().enumerate().map(|(x, y)| (x as f64, *y));
        chart.draw_series(LineSeries::new(pts, color(i).stroke_width(2)))?;
    }
    Ok(())
}

fn switching(e: &Entry, area: &DrawingArea<BitMapBackend<'_>, Shift>) -> DrawResult {
    let top = (0..10)
        .map(|b| e.switching.iter().map(|m| m[b]).sum::<usize>())
        .max()
        .unwrap_or(1)
        .max(1);
    let mut chart = frame(area, 10.0, top as f64 * 1.1)?;
    for (m, counts) in e.switching.iter().enumerate() {
        let base = |b: usize| e.switching[..m].iter().map(|c| c[b]).sum::<usize>() as f64;
        chart.draw_series((0..10).map(|b| {
            let y0 = base(b);
            Rectangle::new(
                [
                    (b as f64 + 0.1, y0),
                    (b as f64 + 0.9, y0 + counts[b] as f64),
                ],
                color(m).filled(),
            )
        }))?;
    }
    Ok(())
}
