//! Tracking tasks stage by stage: how close each sub-goal got while it was the active one,
//! and where the IoU with the final goal stood when its stage ended — where along the
//! sub-goals an agent gains or loses.

use std::fmt::Write as _;

use super::{Leaderboard, Summary, summarise};
use crate::record::TrialRecord;

/// One sub-goal's stage over an agent's trials.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// The sub-goal's index (0 first).
    pub stage: usize,
    /// IoU with the sub-goal after the stage's first pull.
    pub first: Summary,
    /// IoU with the sub-goal after the stage's last pull.
    pub last: Summary,
    /// The best IoU with the sub-goal during the stage (mean over the trials of each trial's
    /// best).
    pub best: f64,
    /// IoU with the final goal after the stage's last pull.
    pub final_iou: Summary,
    /// Share of the stage's actions that left the object alone.
    pub stay_fraction: f64,
    /// Steps the stage lasted, mean over the trials that reached it.
    pub steps: f64,
}

/// The stages of `trials`, in order; empty when no step left stage 0 (a short-horizon task).
/// A stage counts the trials that reached it.
pub fn stages(trials: &[&TrialRecord]) -> Vec<Stage> {
    let count = trials
        .iter()
        .flat_map(|r| r.steps.iter().map(|s| s.stage + 1))
        .max()
        .unwrap_or(0);
    if count < 2 {
        return Vec::new();
    }
    (0..count)
        .map(|stage| {
            let runs: Vec<Vec<&crate::record::StepRecord>> = trials
                .iter()
                .map(|r| r.steps.iter().filter(|s| s.stage == stage).collect())
                .filter(|steps: &Vec<_>| !steps.is_empty())
                .collect();
            let pick = |f: &dyn Fn(&[&crate::record::StepRecord]) -> f64| {
                summarise(&runs.iter().map(|s| f(s)).collect::<Vec<_>>())
            };
            let (stays, actions) = runs.iter().fold((0, 0), |(st, n), s| {
                (st + s.iter().filter(|x| x.stay).count(), n + s.len())
            });
            Stage {
                stage,
                first: pick(&|s| s[0].reward),
                last: pick(&|s| s[s.len() - 1].reward),
                best: pick(&|s| s.iter().map(|x| x.reward).fold(f64::MIN, f64::max)).mean,
                final_iou: pick(&|s| s[s.len() - 1].iou),
                stay_fraction: stays as f64 / actions.max(1) as f64,
                steps: actions as f64 / runs.len().max(1) as f64,
            }
        })
        .collect()
}

/// The Markdown section of every tracking task's stages (empty when no task has any).
pub fn to_markdown(board: &Leaderboard) -> String {
    let mut md = String::new();
    let rows: Vec<_> = board
        .tasks
        .iter()
        .flat_map(|t| t.entries.iter().map(move |e| (t, e)))
        .filter(|(_, e)| !e.stages.is_empty())
        .collect();
    if rows.is_empty() {
        return md;
    }
    let _ = writeln!(
        md,
        "## Sub-goals, stage by stage\n\nThe tracking tasks' sub-goals while each was the active one (mean over the trials): IoU with the sub-goal after the stage's first and last pull, the best during the stage, IoU with the final goal when the stage ended, and the share of the stage's actions that left the object alone.\n"
    );
    let _ = writeln!(
        md,
        "| task | agent | stage | steps | sub-goal IoU, first → last pull | best | final-goal IoU at its end | left alone |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---|---:|---:|---:|");
    for (t, e) in rows {
        for s in &e.stages {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {:.0} | {:.3} → {:.3} | {:.3} | {:.3} | {:.0} % |",
                t.title(),
                e.agent,
                s.stage + 1,
                s.steps,
                s.first.mean,
                s.last.mean,
                s.best,
                s.final_iou.mean,
                s.stay_fraction * 100.0
            );
        }
    }
    let _ = writeln!(md);
    md
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::leaderboard::tests::record;
    use crate::record::StepRecord;

    fn step(stage: usize, reward: f64, iou: f64, stay: bool) -> StepRecord {
        StepRecord {
            action: [0.0; 6],
            reward,
            iou,
            shape_distance: None,
            stage,
            grasped: None,
            refused: None,
            stay,
            model: None,
            latent_size: None,
            distance: None,
            selector_value: None,
            hold_cost: None,
            best_cost: None,
            prediction_error: None,
            predicted: None,
            actual: None,
        }
    }

    #[test]
    fn every_sub_goal_is_summarised_over_the_trials_that_reached_it() {
        let mut a = record("mpc:8", 0, 0.1, 0.5, None);
        a.steps = vec![
            step(0, 0.2, 0.15, false),
            step(0, 0.6, 0.3, true),
            step(1, 0.4, 0.45, false),
            step(1, 0.5, 0.5, false),
        ];
        let mut b = record("mpc:8", 1, 0.1, 0.2, None);
        b.steps = vec![step(0, 0.4, 0.2, false), step(0, 0.3, 0.2, true)];
        let s = stages(&[&a, &b]);
        assert_eq!(s.len(), 2);
        assert!((s[0].first.mean - 0.3).abs() < 1e-12);
        assert!((s[0].last.mean - 0.45).abs() < 1e-12);
        assert!((s[0].best - 0.5).abs() < 1e-12, "{}", s[0].best);
        assert!((s[0].final_iou.mean - 0.25).abs() < 1e-12);
        assert!((s[0].stay_fraction - 0.5).abs() < 1e-12);
        // only the first trial reached the second sub-goal
        assert_eq!(s[1].first.n, 1);
        assert!((s[1].last.mean - 0.5).abs() < 1e-12 && s[1].stay_fraction == 0.0);
        assert_eq!(s[1].steps, 2.0);
        // a short-horizon task has no stages to show
        assert!(stages(&[&b]).is_empty());
    }
}
