//! The leaderboard as Markdown and CSV.

use std::fmt::Write as _;

use super::{Baseline, Entry, Leaderboard};

/// Column names of a task's table (after rank and agent).
pub(super) const COLUMNS: [&str; 8] = [
    "final IoU",
    "std",
    "95 % CI",
    "start IoU",
    "gain (95 % CI)",
    "left alone",
    "shape (cm)",
    "trials",
];

/// The cells of `e` under [`COLUMNS`].
pub(super) fn cells(e: &Entry) -> [String; 8] {
    let s = &e.final_iou;
    let ci = if s.ci95.is_finite() {
        format!("± {:.3}", s.ci95)
    } else {
        "–".into()
    };
    let shape = e
        .final_shape_distance
        .map_or("–".into(), |d| format!("{:.2}", d.mean * 100.0));
    let gain = if e.gain.ci95.is_finite() {
        format!("{:+.3} ± {:.3}", e.gain.mean, e.gain.ci95)
    } else {
        format!("{:+.3}", e.gain.mean)
    };
    [
        format!("{:.3}", s.mean),
        format!("{:.3}", s.std),
        ci,
        format!("{:.3}", e.start_iou),
        gain,
        format!("{:.0} %", e.stay_fraction * 100.0),
        shape,
        s.n.to_string(),
    ]
}

/// Whether the records' agent `spelling` is a reference (the keypoint oracle, the planners that
/// see the simulator): boards list it beside the ranking, not in it.
pub fn is_reference(spelling: &str) -> bool {
    spelling
        .parse::<crate::spec::AgentSpec>()
        .is_ok_and(|s| s.kind().reference)
}

/// The task's ceiling: of the true-dynamics planners on it (CEM through the true simulator,
/// scored in the simulator's own terms), the one with the largest mean gain, if it gained.
pub(super) fn ceiling(entries: &[super::Entry]) -> Option<&super::Entry> {
    entries
        .iter()
        .filter(|e| {
            e.gain.mean > 0.0
                && e.agent
                    .parse::<crate::spec::AgentSpec>()
                    .is_ok_and(|s| s.kind().name == "true-cem")
        })
        .max_by(|a, b| a.gain.mean.total_cmp(&b.gain.mean))
}

/// The line under a task's table that gives each ranked agent's mean gain as a share of the
/// ceiling's (empty without a ceiling).
fn ceiling_shares(entries: &[super::Entry]) -> String {
    let Some(top) = ceiling(entries) else {
        return String::new();
    };
    let shares: Vec<String> = in_board_order(entries)
        .into_iter()
        .filter(|(_, rank)| rank.is_some())
        .map(|(e, _)| format!("{} {:.0} %", e.agent, 100.0 * e.gain.mean / top.gain.mean))
        .collect();
    format!(
        "Share of the ceiling's gain (mean gain over the ceiling's, `{}` †: {:+.3} over {} trials): {}.\n\n",
        top.agent,
        top.gain.mean,
        top.gain.n,
        shares.join(", ")
    )
}

/// Each entry's rank among the entries that are not references (`None` for a reference), in
/// the entries' order.
fn ranks(entries: &[super::Entry]) -> Vec<Option<usize>> {
    let mut next = 0;
    entries
        .iter()
        .map(|e| {
            (!is_reference(&e.agent)).then(|| {
                next += 1;
                next
            })
        })
        .collect()
}

/// The entries as a board lists them, each with its rank: the ranked agents in order, then the
/// references (rank `None`).
pub(super) fn in_board_order(entries: &[super::Entry]) -> Vec<(&super::Entry, Option<usize>)> {
    let ranked = entries.iter().zip(ranks(entries));
    let (mut rows, references): (Vec<_>, Vec<_>) = ranked.partition(|(_, r)| r.is_some());
    rows.extend(references);
    rows
}

/// One table per task: rank, agent, mean, std and 95 % CI of the final IoU, mean start IoU,
/// share of actions that left the object alone, shape distance, trials.
pub fn to_markdown(board: &Leaderboard) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# drape leaderboard\n");
    let _ = writeln!(
        md,
        "{} trials{}. Score: IoU of the final object mask with the task's goal (higher is better); \
         shape: mean distance of the object's vertices to the goal's, allowing its symmetries (cm, lower is better). \
         CI: half-width of the 95 % confidence interval of the mean. start IoU: the mean IoU of the same starts before any action \
         (a final IoU below it means the agent made things worse). gain: the mean of final − start IoU over the trials, with its 95 % CI (a CI that stays above 0 means the agent improved on the start). left alone: share of the actions in which the agent chose not to touch the object. \
         Agents marked † see the simulator's state. Rows ranked ref are references, listed below the ranking: the keypoint oracle \
         (it replays the script that made the sub-goals) and the planners that see the simulator.\n",
        board.trials,
        if board.duplicates > 0 {
            format!(" ({} duplicate records ignored)", board.duplicates)
        } else {
            String::new()
        }
    );
    for t in &board.tasks {
        let _ = writeln!(md, "## {}\n", t.title());
        let _ = writeln!(md, "| rank | agent | {} |", COLUMNS.join(" | "));
        let _ = writeln!(md, "|---:|---|{}", "---:|".repeat(COLUMNS.len()));
        for (e, rank) in in_board_order(&t.entries) {
            let mark = if e.privileged { " †" } else { "" };
            let rank = rank.map_or("ref".to_string(), |r| r.to_string());
            let _ = writeln!(
                md,
                "| {rank} | {}{mark} | {} |",
                e.agent,
                cells(e).join(" | ")
            );
        }
        let _ = writeln!(md);
        md.push_str(&ceiling_shares(&t.entries));
    }
    md.push_str(&super::stages::to_markdown(board));
    if !board.sim_vs_real.is_empty() {
        let _ = writeln!(
            md,
            "## Sim vs real\n\nThe same agent's gain over the start (final − start IoU, mean ± 95 % CI, trials) in the simulator and on a robot cell.\n"
        );
        let _ = writeln!(md, "| task | agent | cell | {} |", SIM_VS_REAL.join(" | "));
        let _ = writeln!(md, "|---|---|---|{}", "---:|".repeat(SIM_VS_REAL.len()));
        for p in &board.sim_vs_real {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} |",
                p.task,
                p.agent,
                p.cell,
                sim_vs_real_cells(p).join(" | ")
            );
        }
        let _ = writeln!(md);
    }
    if let Some(first) = board.paired.first() {
        // the heading, whose IoU is subtracted, and the difference column's name
        let (title, minus, column) = match &first.baseline {
            Baseline::Agent(a) => (a.clone(), format!("{a}'s"), format!("− {a}")),
            Baseline::Run(r) => (
                format!("the same agents in {r}"),
                format!("the same agent's in {r}"),
                "− the same agent there".to_string(),
            ),
        };
        let _ = writeln!(
            md,
            "## Paired against {title}\n\nEach agent's final IoU minus {minus} on the same starts (the same trial and env seed), mean ± 95 % CI over the starts both ran; a CI that excludes 0 tells the two apart. held: its share of actions left alone minus the baseline's.\n"
        );
        let _ = writeln!(md, "| task | agent | {column}, paired | held | starts |");
        let _ = writeln!(md, "|---|---|---:|---:|---:|");
        for p in &board.paired {
            let task = match &p.cell {
                None => p.task.clone(),
                Some(c) => format!("{} (cell {c})", p.task),
            };
            let d = &p.difference;
            let diff = if d.ci95.is_finite() {
                format!("{:+.3} ± {:.3}", d.mean, d.ci95)
            } else {
                format!("{:+.3}", d.mean)
            };
            let _ = writeln!(
                md,
                "| {task} | {} | {diff} | {:+.0} pp | {} |",
                p.agent,
                p.stay_difference * 100.0,
                d.n
            );
        }
        let _ = writeln!(md);
    }
    md.push_str(&super::calibration::to_markdown(&board.calibration));
    if !board.provenance.is_empty() {
        let _ = writeln!(md, "Records from: {}.", board.provenance.join("; "));
    }
    md
}

/// Column names of the sim-vs-real table (after task, agent and cell).
pub(super) const SIM_VS_REAL: [&str; 5] = [
    "sim start IoU",
    "sim gain",
    "real start IoU",
    "real gain",
    "real − sim gain",
];

/// A gain as `+0.012 ± 0.034 (n = 5)`.
fn gain(s: &super::Summary) -> String {
    if s.ci95.is_finite() {
        format!("{:+.3} ± {:.3} (n = {})", s.mean, s.ci95, s.n)
    } else {
        format!("{:+.3} (n = {})", s.mean, s.n)
    }
}

/// The cells of a sim-vs-real row under [`SIM_VS_REAL`].
pub(super) fn sim_vs_real_cells(p: &super::SimVsReal) -> [String; 5] {
    [
        format!("{:.3}", p.sim_start),
        gain(&p.sim),
        format!("{:.3}", p.real_start),
        gain(&p.real),
        format!("{:+.3}", p.real.mean - p.sim.mean),
    ]
}

/// One row per (task, agent).
pub fn to_csv(board: &Leaderboard) -> String {
    let mut csv = String::from(
        "task,cell,rank,agent,privileged,trials,final_iou_mean,final_iou_std,final_iou_ci95,shape_distance_mean,start_iou_mean,gain_mean,gain_ci95,stay_fraction\n",
    );
    for t in &board.tasks {
        for (e, rank) in t.entries.iter().zip(ranks(&t.entries)) {
            let s = &e.final_iou;
            let shape = e
                .final_shape_distance
                .map_or(String::new(), |d| format!("{:.6}", d.mean));
            let ci = if s.ci95.is_finite() {
                format!("{:.6}", s.ci95)
            } else {
                String::new()
            };
            let gain_ci = if e.gain.ci95.is_finite() {
                format!("{:.6}", e.gain.ci95)
            } else {
                String::new()
            };
            let _ = writeln!(
                csv,
                "{},{},{},\"{}\",{},{},{:.6},{:.6},{ci},{shape},{:.6},{:.6},{gain_ci},{:.6}",
                t.task,
                t.cell.as_deref().unwrap_or(""),
                rank.map_or(String::new(), |r| r.to_string()),
                e.agent,
                e.privileged,
                s.n,
                s.mean,
                s.std,
                e.start_iou,
                e.gain.mean,
                e.stay_fraction
            );
        }
    }
    csv
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_task_with_a_ceiling_gives_each_ranked_agents_gain_as_its_share() {
        use crate::leaderboard::tests::record;
        let mut records = Vec::new();
        for trial in 0..4 {
            for (agent, end) in [
                ("true-cem/budget=64x3", 0.9),
                ("true-cem", 0.7),
                ("mpc:8", 0.6),
                ("random", 0.4),
            ] {
                let mut r = record(agent, trial, 0.5, end, None);
                r.privileged = agent.starts_with("true-cem");
                records.push(r);
            }
        }
        let board = crate::leaderboard::rank(&records, 0);
        let md = to_markdown(&board);
        assert!(
            md.contains("Share of the ceiling's gain (mean gain over the ceiling's, `true-cem/budget=64x3` †: +0.400 over 4 trials): mpc:8 25 %, random -25 %."),
            "{md}"
        );
        // no ceiling, no line
        records.retain(|r| !r.agent.starts_with("true-cem"));
        let md = to_markdown(&crate::leaderboard::rank(&records, 0));
        assert!(!md.contains("Share of the ceiling"), "{md}");
    }

    #[test]
    fn the_oracle_and_the_privileged_planners_are_references_and_the_rest_are_ranked() {
        for reference in ["oracle", "true-cem", "latent-cem:8"] {
            assert!(is_reference(reference), "{reference}");
        }
        for agent in ["random", "mpc:8/cost=critic", "hybrid-prox:8,32", "cem:8"] {
            assert!(!is_reference(agent), "{agent}");
        }
    }
}
