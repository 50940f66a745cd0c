//! Whether a planner's predicted gains are real: the pulls an agent made, sorted by how much
//! better than holding it predicted them to be, in five equal groups, beside what each group
//! actually did to the IoU with the sub-goal it aimed at.
//!
//! A planner that picks the best of many noisy predictions overrates its pick (the winner's
//! curse), and a hold margin (`/hold=F`) is only as good as the predicted gain it is compared
//! with. This table is what a margin is chosen from: the predicted gain above which the pulls
//! made gained on average is where holding stops winning.

use std::fmt::Write as _;

use super::{Summary, by_task_and_agent, summarise};
use crate::record::{StepRecord, TrialRecord};

/// How many groups a sample of pulls is split into (fewer when there are few pulls).
const GROUPS: usize = 5;

/// The fewest pulls per group: below it the groups' means are noise.
const MIN_PER_GROUP: usize = 5;

/// One group of pulls with neighbouring predicted gains.
#[derive(Debug, Clone, PartialEq)]
pub struct GainGroup {
    /// The smallest predicted gain in the group.
    pub lowest: f64,
    /// The largest predicted gain in the group.
    pub highest: f64,
    /// What the pulls did to the IoU with the active sub-goal (after the step − before).
    pub actual: Summary,
    /// Share of the group's pulls that raised that IoU.
    pub improved: f64,
}

/// One agent's pulls on one task.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The env id, with the robot cell's name when the trials ran on one.
    pub task: String,
    /// The agent spec.
    pub agent: String,
    /// The pulls' groups, lowest predicted gain first.
    pub groups: Vec<GainGroup>,
    /// Actions left alone in the same trials (not in any group).
    pub holds: usize,
}

/// A pull made on `step`: its predicted gain (the hold's cost minus the chosen pull's) and
/// what it did to the IoU with the sub-goal it aimed at, given that IoU before the step.
/// `None` for holds, refused actions and agents that record no costs.
fn pull(step: &StepRecord, before: f64) -> Option<(f64, f64)> {
    if step.stay || step.refused.is_some() {
        return None;
    }
    let predicted = f64::from(step.hold_cost? - step.best_cost?);
    Some((predicted, step.reward - before))
}

/// The pulls of `trials` as (predicted gain, actual gain). A step counts only when the step
/// before it aimed at the same sub-goal, so its IoU before the pull is in the record (the
/// first step of a trial and of each stage are left out), and only when the predicted gain
/// is finite.
fn pulls(trials: &[&TrialRecord]) -> (Vec<(f64, f64)>, usize) {
    let mut made = Vec::new();
    let mut holds = 0;
    for r in trials {
        holds += r.steps.iter().filter(|s| s.stay).count();
        for pair in r.steps.windows(2) {
            let (prev, step) = (&pair[0], &pair[1]);
            if prev.stage != step.stage {
                continue;
            }
            if let Some(p) = pull(step, prev.reward).filter(|(g, _)| g.is_finite()) {
                made.push(p);
            }
        }
    }
    (made, holds)
}

/// `pulls` sorted by predicted gain and split into up to [`GROUPS`] groups of (nearly) equal
/// size, each of at least [`MIN_PER_GROUP`] pulls.
fn groups(mut pulls: Vec<(f64, f64)>) -> Vec<GainGroup> {
    pulls.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let count = GROUPS.min(pulls.len() / MIN_PER_GROUP);
    (0..count)
        .map(|g| {
            let part = &pulls[g * pulls.len() / count..(g + 1) * pulls.len() / count];
            let actual: Vec<f64> = part.iter().map(|p| p.1).collect();
            GainGroup {
                lowest: part[0].0,
                highest: part[part.len() - 1].0,
                actual: summarise(&actual),
                improved: actual.iter().filter(|a| **a > 0.0).count() as f64 / part.len() as f64,
            }
        })
        .collect()
}

/// The calibration of every agent on every task of `records` that recorded its planning costs
/// and made enough pulls for one group.
pub fn calibrate(records: &[TrialRecord]) -> Vec<Calibration> {
    let mut out = Vec::new();
    for ((task, cell), agents) in by_task_and_agent(records) {
        for (agent, trials) in agents {
            let (made, holds) = pulls(&trials);
            let groups = groups(made);
            if groups.is_empty() {
                continue;
            }
            out.push(Calibration {
                task: match cell {
                    None => task.to_string(),
                    Some(c) => format!("{task} (cell {c})"),
                },
                agent: agent.to_string(),
                groups,
                holds,
            });
        }
    }
    out
}

/// The calibration tables as Markdown (empty without any).
pub fn to_markdown(calibrations: &[Calibration]) -> String {
    let mut md = String::new();
    if calibrations.is_empty() {
        return md;
    }
    let _ = writeln!(
        md,
        "## Predicted against actual gains\n\n\
         The pulls each agent made, sorted by their predicted gain (the agent's cost of holding \
         minus its chosen pull's: predicted IoU for /cost=critic, squared latent distance for the \
         latent cost, whose /hold unit is the model's median one-action step in latent_scale.json; \
         with /judge the planning model's costs, not the judge's) and split into five equal groups, beside what they did to the IoU with the sub-goal \
         aimed at (after the step − before, mean ± 95 % CI; improved: share that raised it). A \
         group whose actual gain stays below 0 is one where holding would have won; the first \
         step of each trial and of each stage is left out (its IoU before is not recorded).\n"
    );
    let _ = writeln!(
        md,
        "| task | agent | predicted gain | pulls | actual gain (95 % CI) | improved | holds |"
    );
    let _ = writeln!(md, "|---|---|---:|---:|---:|---:|---:|");
    for c in calibrations {
        for (i, g) in c.groups.iter().enumerate() {
            let ci = if g.actual.ci95.is_finite() {
                format!(" ± {:.4}", g.actual.ci95)
            } else {
                String::new()
            };
            let (task, agent, holds) = if i == 0 {
                (c.task.as_str(), c.agent.as_str(), c.holds.to_string())
            } else {
                ("", "", String::new())
            };
            let _ = writeln!(
                md,
                "| {task} | {agent} | {:.3} to {:.3} | {} | {:+.4}{ci} | {:.0} % | {holds} |",
                g.lowest,
                g.highest,
                g.actual.n,
                g.actual.mean,
                g.improved * 100.0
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

    fn step(stage: usize, reward: f64, stay: bool, gain: Option<f32>) -> StepRecord {
        let mut s: StepRecord = serde_json::from_value(serde_json::json!({
            "action": [0.0, 0.0, 0.0, 0.0, 0.0, 0.0], "reward": reward, "iou": reward, "shape_distance": null,
            "stage": stage, "grasped": null, "stay": stay, "model": null, "latent_size": null,
            "distance": null, "selector_value": null, "prediction_error": null,
            "predicted": null, "actual": null
        }))
        .unwrap();
        s.hold_cost = gain.map(|g| 1.0 + g);
        s.best_cost = gain.map(|_| 1.0);
        s
    }

    #[test]
    fn pulls_are_grouped_by_predicted_gain_beside_what_they_did() {
        // 25 pulls: predicted gain i / 100, actual gain +0.01 for the upper half, −0.01 below;
        // a hold and a stage change in between, neither of which is a pull to count
        let mut steps = vec![step(0, 0.5, false, Some(9.0))];
        let mut iou = 0.5;
        for i in 0..25 {
            let actual = if i >= 12 { 0.01 } else { -0.01 };
            iou += actual;
            steps.push(step(0, iou, false, Some(i as f32 / 100.0)));
            if i == 3 {
                steps.push(step(0, iou, true, Some(-0.5)));
            }
        }
        steps.push(step(1, 0.1, false, Some(5.0)));
        let mut r = record("mpc:8/cost=critic", 0, 0.5, iou, None);
        r.steps = steps;
        let cal = calibrate(&[r]);
        assert_eq!(cal.len(), 1);
        let c = &cal[0];
        assert_eq!(c.holds, 1);
        // the first step and the next stage's first step are left out: 25 pulls in 5 groups
        assert_eq!(c.groups.len(), 5);
        assert!(c.groups.iter().all(|g| g.actual.n == 5));
        let g0 = &c.groups[0];
        assert!((g0.lowest - 0.0).abs() < 1e-6 && (g0.highest - 0.04).abs() < 1e-6);
        assert!((g0.actual.mean + 0.01).abs() < 1e-9 && g0.improved == 0.0);
        let g4 = &c.groups[4];
        assert!((g4.lowest - 0.20).abs() < 1e-6 && (g4.highest - 0.24).abs() < 1e-6);
        assert!((g4.actual.mean - 0.01).abs() < 1e-9 && g4.improved == 1.0);
        let md = to_markdown(&cal);
        assert!(
            md.contains("| 0.200 to 0.240 | 5 | +0.0100 ± 0.0000 | 100 % |"),
            "{md}"
        );
    }

    #[test]
    fn agents_without_costs_or_with_too_few_pulls_get_no_table() {
        let mut r = record("random", 0, 0.5, 0.5, None);
        r.steps = (0..30).map(|i| step(0, i as f64, false, None)).collect();
        let mut few = record("mpc:8", 0, 0.5, 0.5, None);
        few.steps = (0..5)
            .map(|i| step(0, i as f64, false, Some(0.1)))
            .collect();
        assert!(calibrate(&[r, few]).is_empty());
        assert_eq!(to_markdown(&[]), "");
    }
}
