//! The leaderboard as Markdown and CSV.

use std::fmt::Write as _;

use super::{Leaderboard, Summary};

fn cell(s: &Summary) -> String {
    let ci = if s.ci95.is_finite() {
        format!("± {:.3}", s.ci95)
    } else {
        "–".into()
    };
    format!("{:.3} | {:.3} | {ci}", s.mean, s.std)
}

/// One table per task: rank, agent, mean, std and 95 % CI of the final IoU, shape distance,
/// trials.
pub fn to_markdown(board: &Leaderboard) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# drape leaderboard\n");
    let _ = writeln!(
        md,
        "{} trials{}. Score: IoU of the final object mask with the task's goal (higher is better); \
         shape: mean distance of the object's vertices to the goal's, allowing its symmetries (cm, lower is better). \
         CI: half-width of the 95 % confidence interval of the mean. Agents marked † see the simulator's state.\n",
        board.trials,
        if board.duplicates > 0 {
            format!(" ({} duplicate records ignored)", board.duplicates)
        } else {
            String::new()
        }
    );
    for t in &board.tasks {
        let _ = writeln!(md, "## {}\n", t.task);
        let _ = writeln!(
            md,
            "| rank | agent | final IoU | std | 95 % CI | shape (cm) | trials |"
        );
        let _ = writeln!(md, "|---:|---|---:|---:|---:|---:|---:|");
        for (i, e) in t.entries.iter().enumerate() {
            let shape = e
                .final_shape_distance
                .map_or("–".into(), |s| format!("{:.2}", s.mean * 100.0));
            let mark = if e.privileged { " †" } else { "" };
            let _ = writeln!(
                md,
                "| {} | {}{mark} | {} | {shape} | {} |",
                i + 1,
                e.agent,
                cell(&e.final_iou),
                e.final_iou.n
            );
        }
        let _ = writeln!(md);
    }
    if !board.provenance.is_empty() {
        let _ = writeln!(md, "Records from: {}.", board.provenance.join("; "));
    }
    md
}

/// One row per (task, agent).
pub fn to_csv(board: &Leaderboard) -> String {
    let mut csv = String::from(
        "task,rank,agent,privileged,trials,final_iou_mean,final_iou_std,final_iou_ci95,shape_distance_mean\n",
    );
    for t in &board.tasks {
        for (i, e) in t.entries.iter().enumerate() {
            let s = &e.final_iou;
            let shape = e
                .final_shape_distance
                .map_or(String::new(), |d| format!("{:.6}", d.mean));
            let ci = if s.ci95.is_finite() {
                format!("{:.6}", s.ci95)
            } else {
                String::new()
            };
            let _ = writeln!(
                csv,
                "{},{},\"{}\",{},{},{:.6},{:.6},{ci},{shape}",
                t.task,
                i + 1,
                e.agent,
                e.privileged,
                s.n,
                s.mean,
                s.std
            );
        }
    }
    csv
}
