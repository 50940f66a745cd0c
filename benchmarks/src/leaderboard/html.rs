//! The static HTML page: one section per task with its ranked table, its plots inlined as SVG
//! (so the browser renders their text) and the rollout GIFs the runs wrote.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::Leaderboard;
use super::plots::Plot;
use super::tables::{COLUMNS, SIM_VS_REAL, cells, sim_vs_real_cells};
use crate::error::{BenchError, Result};

/// A rollout GIF copied next to the page: (task short name, file relative to the page, label).
pub type Gif = (String, String, String);

/// Copies `rollouts/<task>/*.gif` of every results folder in `sources` to `out/rollouts/`.
pub fn collect_gifs(sources: &[PathBuf], out: &Path) -> Result<Vec<Gif>> {
    let mut gifs = Vec::new();
    for src in sources.iter().filter(|s| s.is_dir()) {
        let Ok(tasks) = std::fs::read_dir(src.join("rollouts")) else {
            continue;
        };
        for task in tasks.filter_map(|e| e.ok()) {
            let name = task.file_name().to_string_lossy().into_owned();
            let Ok(files) = std::fs::read_dir(task.path()) else {
                continue;
            };
            let mut files: Vec<PathBuf> = files
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "gif"))
                .collect();
            files.sort();
            let dir = out.join("rollouts").join(&name);
            std::fs::create_dir_all(&dir).map_err(|e| BenchError::io(&dir, e))?;
            for f in files {
                let file = f
                    .file_name()
                    .expect("listed files have names")
                    .to_string_lossy()
                    .into_owned();
                let to = dir.join(&file);
                if std::fs::canonicalize(&f).ok() != std::fs::canonicalize(&to).ok() {
                    std::fs::copy(&f, &to).map_err(|e| BenchError::io(&to, e))?;
                }
                let rel = format!("rollouts/{name}/{file}");
                if !gifs.iter().any(|g: &Gif| g.1 == rel) {
                    gifs.push((name.clone(), rel, file.trim_end_matches(".gif").to_string()));
                }
            }
        }
    }
    Ok(gifs)
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The page.
pub fn page(board: &Leaderboard, plots: &[Plot], gifs: &[Gif]) -> String {
    let mut h = String::new();
    let _ = write!(
        h,
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>drape leaderboard</title>\n<style>\
         body{{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}}\
         table{{border-collapse:collapse;margin:1em 0}}td,th{{border:1px solid #ccc;padding:4px 10px;text-align:right}}\
         td:nth-child(2),th:nth-child(2){{text-align:left}}figure{{display:inline-block;margin:0.5em}}\
         .plot svg{{max-width:100%;height:auto}}img.gif{{image-rendering:pixelated;width:384px}}\
         </style></head><body>\n<h1>drape leaderboard</h1>\n<p>{} trials. Score: IoU of the final object mask with the task's goal. \
         CI: half-width of the 95&nbsp;% confidence interval of the mean. start IoU: the mean IoU of the same starts before any action; gain: mean final − start IoU with its 95&nbsp;% CI. \
         left alone: share of the actions in which the agent chose not to touch the object. † = privileged (sees the simulator state).</p>\n",
        board.trials
    );
    for t in &board.tasks {
        let head: String = COLUMNS.iter().map(|c| format!("<th>{c}</th>")).collect();
        let _ = write!(
            h,
            "<h2>{}</h2>\n<table><tr><th>rank</th><th>agent</th>{head}</tr>\n",
            esc(&t.title())
        );
        for (e, rank) in super::tables::in_board_order(&t.entries) {
            let row: String = cells(e).iter().map(|c| format!("<td>{c}</td>")).collect();
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}{}</td>{row}</tr>",
                rank.map_or("ref".to_string(), |r| r.to_string()),
                esc(&e.agent),
                if e.privileged { " †" } else { "" },
            );
        }
        h.push_str("</table>\n");
        for p in plots.iter().filter(|p| p.board == t.slug()) {
            let _ = writeln!(
                h,
                "<figure class=\"plot\">{}<figcaption>{} (<a href=\"{stem}.png\">PNG</a>, <a href=\"{stem}.svg\">SVG</a>)</figcaption></figure>",
                p.svg.trim_end(),
                esc(&p.caption),
                stem = p.stem,
            );
        }
        let name = t.slug();
        let mine: Vec<&Gif> = gifs.iter().filter(|g| g.0 == name).collect();
        if !mine.is_empty() {
            h.push_str(
                "<h3>Rollouts (observation with the action, and the active sub-goal)</h3>\n",
            );
            for g in mine {
                let _ = writeln!(
                    h,
                    "<figure><img class=\"gif\" src=\"{}\"><figcaption>{}</figcaption></figure>",
                    g.1,
                    esc(&g.2)
                );
            }
        }
    }
    if !board.sim_vs_real.is_empty() {
        let head: String = SIM_VS_REAL
            .iter()
            .map(|c| format!("<th>{c}</th>"))
            .collect();
        let _ = writeln!(
            h,
            "<h2>Sim vs real</h2>\n<p>The same agent's gain over the start (final − start IoU, mean ± 95&nbsp;% CI, trials) in the simulator and on a robot cell.</p>\n<table><tr><th>task</th><th>agent</th><th>cell</th>{head}</tr>"
        );
        for p in &board.sim_vs_real {
            let row: String = sim_vs_real_cells(p)
                .iter()
                .map(|c| format!("<td>{c}</td>"))
                .collect();
            let _ = writeln!(
                h,
                "<tr><td>{}</td><td>{}</td><td>{}</td>{row}</tr>",
                esc(&p.task),
                esc(&p.agent),
                esc(&p.cell)
            );
        }
        h.push_str("</table>\n");
    }
    if !board.provenance.is_empty() {
        let _ = writeln!(
            h,
            "<p>Records from: {}.</p>",
            esc(&board.provenance.join("; "))
        );
    }
    h.push_str("</body></html>\n");
    h
}
