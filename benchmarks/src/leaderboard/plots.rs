//! The leaderboard's plots: per task, the mean IoU over the episode of every agent with its
//! 95 % confidence band, and for agents with several models which model planned when (stacked
//! bars over tenths of the episode, as in the thesis's Figure 4-11). Each is written as
//! `plots/<name>.svg` (inlined in the HTML page, text rendered by the browser) and
//! `plots/<name>.png` (for the docs).

use std::path::Path;

use drape_figures::{Axis, Chart, Figure, FigureError, Series, color};

use super::{Entry, Leaderboard, TaskBoard};
use crate::error::{BenchError, Result};

/// A drawn plot: its task, file stem relative to the output folder, caption and SVG text.
#[derive(Debug, Clone, PartialEq)]
pub struct Plot {
    /// The board it belongs to ([`TaskBoard::slug`](super::TaskBoard::slug)).
    pub board: String,
    /// `plots/<name>` (add `.svg` or `.png`), relative to the output folder.
    pub stem: String,
    /// What it shows, in a sentence.
    pub caption: String,
    /// The SVG document (written to `<stem>.svg` too).
    pub svg: String,
}

/// Pixel size of a leaderboard plot.
const SIZE: (u32, u32) = (820, 400);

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
    let mut save = |board: &str, stem: String, caption: String, chart: Chart| -> Result<()> {
        let figure = Figure::single(chart, SIZE);
        let path = out.join(&stem);
        let failed = |e: FigureError| BenchError::io(&path, std::io::Error::other(e.to_string()));
        let svg = figure.write(&path).map_err(failed)?;
        plots.push(Plot {
            board: board.to_string(),
            stem,
            caption,
            svg,
        });
        Ok(())
    };
    for t in &board.tasks {
        save(
            &t.slug(),
            format!("plots/{}-iou", t.slug()),
            "Mean IoU with the final goal after each action; the band is the 95 % confidence \
             interval of the mean over the trials (a trial that ended early counts with its \
             final IoU)."
                .into(),
            iou_curves(t),
        )?;
        for e in t.entries.iter().filter(|e| e.switching.len() > 1) {
            let agent = crate::spec::file_stem(&e.agent);
            save(
                &t.slug(),
                format!("plots/{}-{agent}-switching", t.slug()),
                format!(
                    "{}: how many steps each model planned, per tenth of the episode, summed \
                     over all trials.",
                    e.agent
                ),
                switching(&t.task, e),
            )?;
        }
    }
    Ok(plots)
}

/// One line per agent (ranked order, so colours follow the table), with its CI band.
fn iou_curves(t: &TaskBoard) -> Chart {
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
        .flat_map(|e| e.iou_curve.iter().map(|s| s.mean + s.ci95.min(1.0)))
        .fold(0.0f64, f64::max);
    let top = ((top * 1.05).min(1.0) * 10.0).ceil() / 10.0;
    let mut chart = Chart::new(
        format!("{}: IoU over the episode", t.title()),
        Axis::new("action (0 = start)", 0.0..len as f64),
        Axis::new("IoU with the final goal", 0.0..top.max(0.1)),
    );
    for (i, e) in t.entries.iter().enumerate() {
        let points = e
            .iou_curve
            .iter()
            .enumerate()
            .map(|(x, s)| (x as f64, s.mean))
            .collect();
        let band = e
            .iou_curve
            .iter()
            .map(|s| (s.mean - s.ci95, s.mean + s.ci95))
            .collect();
        let label = format!("{} ({} trials)", e.agent, e.final_iou.n);
        chart = chart.with(Series::line(label, color(i), points).with_band(band));
    }
    chart
}

/// Stacked bars: for each tenth of the episode, the steps planned with each model.
fn switching(task: &str, e: &Entry) -> Chart {
    let top = (0..10)
        .map(|b| e.switching.iter().map(|m| m[b]).sum::<usize>())
        .max()
        .unwrap_or(1)
        .max(1);
    let mut chart = Chart::new(
        format!("{}: {}, model used per step", short(task), e.agent),
        Axis::new("tenth of the episode", 0.0..10.0),
        Axis::new("steps planned (all trials)", 0.0..top as f64 * 1.1),
    );
    for (m, counts) in e.switching.iter().enumerate() {
        let base = |b: usize| e.switching[..m].iter().map(|c| c[b]).sum::<usize>() as f64;
        let rects = (0..10)
            .map(|b| {
                let y0 = base(b);
                (b as f64 + 0.1, b as f64 + 0.9, y0, y0 + counts[b] as f64)
            })
            .collect();
        // a model that never planned left no latent size in the records
        let label = match e.latent_sizes.get(m).copied().unwrap_or(0) {
            0 => format!("model {m} (never chosen)"),
            k => format!("model {m} (k = {k})"),
        };
        chart = chart.with(Series::bars(label, color(m), rects));
    }
    chart
}
