//! Paired comparisons against a baseline: on each task, every agent's final IoU minus the
//! baseline's on the same starts (the same trial and env seed), with the 95 % CI of the mean
//! difference. The baseline is another agent of the same records ([`pair_against`]) or the
//! same agent in another run, e.g. with other models ([`pair_runs`]). Pairing removes the
//! spread of the starts, so a difference too small for the two sides' own CIs to separate can
//! still be told from 0.

use std::collections::BTreeMap;

use super::stats::{Summary, summarise};
use crate::error::{BenchError, Result};
use crate::record::TrialRecord;

/// What the agents are compared with.
#[derive(Debug, Clone, PartialEq)]
pub enum Baseline {
    /// Another agent of the same records, by its spec (`mpc:8`).
    Agent(String),
    /// The same agent in other records, named by where they came from (a results folder).
    Run(String),
}

impl std::fmt::Display for Baseline {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Agent(a) => write!(f, "{a}"),
            Self::Run(r) => write!(f, "the same agent in {r}"),
        }
    }
}

/// One agent against the baseline on one task.
#[derive(Debug, Clone, PartialEq)]
pub struct Paired {
    /// The env id.
    pub task: String,
    /// The robot cell the trials ran in (`None`: the simulator).
    pub cell: Option<String>,
    /// The agent compared.
    pub agent: String,
    /// What it is compared with.
    pub baseline: Baseline,
    /// Its final IoU minus the baseline's, over the starts both ran.
    pub difference: Summary,
    /// Its hold share minus the baseline's, over the same starts (share of actions left alone).
    pub stay_difference: f64,
}

/// Where a trial started: its trial index and env seed (the same for every agent of a run).
type Start = (usize, u64);

fn start(r: &TrialRecord) -> Start {
    (r.trial, r.env_seed)
}

/// `trials` against `base` on the starts both ran: the difference of final IoU and of the
/// hold share; `None` when they share no start.
fn compare(trials: &[&TrialRecord], base: &[&TrialRecord]) -> Option<(Summary, f64)> {
    let base: BTreeMap<Start, &TrialRecord> = base.iter().map(|r| (start(r), *r)).collect();
    let both: Vec<(&TrialRecord, &TrialRecord)> = trials
        .iter()
        .filter_map(|r| base.get(&start(r)).map(|b| (*r, *b)))
        .collect();
    if both.is_empty() {
        return None;
    }
    let diffs: Vec<f64> = both
        .iter()
        .map(|(r, b)| r.final_iou - b.final_iou)
        .collect();
    let stay = super::stay_share(both.iter().map(|(r, _)| *r))
        - super::stay_share(both.iter().map(|(_, b)| *b));
    Some((summarise(&diffs), stay))
}

/// The sorted, distinct agent names of `records`, joined for a message.
fn agent_names(records: &[TrialRecord]) -> String {
    let mut agents: Vec<&str> = records.iter().map(|r| r.agent.as_str()).collect();
    agents.sort();
    agents.dedup();
    agents.join(", ")
}

/// Every agent against `baseline` on every task where both ran the same starts. An agent
/// name that has no trials in `records` is an error naming the agents that do.
pub fn pair_against(records: &[TrialRecord], baseline: &str) -> Result<Vec<Paired>> {
    if !records.iter().any(|r| r.agent == baseline) {
        return Err(BenchError::Usage(format!(
            "--against {baseline}: no trials of that agent in these records; they hold {}",
            agent_names(records)
        )));
    }
    let mut pairs = Vec::new();
    for ((task, cell), agents) in &super::by_task_and_agent(records) {
        let Some(base) = agents.get(baseline) else {
            continue;
        };
        for (agent, trials) in agents.iter().filter(|(a, _)| **a != baseline) {
            if let Some((difference, stay_difference)) = compare(trials, base) {
                pairs.push(Paired {
                    task: task.to_string(),
                    cell: cell.map(str::to_string),
                    agent: agent.to_string(),
                    baseline: Baseline::Agent(baseline.to_string()),
                    difference,
                    stay_difference,
                });
            }
        }
    }
    Ok(pairs)
}

/// Every agent of `records` against the same agent in `baseline` (another run: other models,
/// another env version of the same task ids is another task), on each task where both ran the
/// same starts; `label` says where `baseline` came from. No agent and task in common is an
/// error naming what each side holds.
pub fn pair_runs(
    records: &[TrialRecord],
    baseline: &[TrialRecord],
    label: &str,
) -> Result<Vec<Paired>> {
    let base = super::by_task_and_agent(baseline);
    let mut pairs = Vec::new();
    for (key @ (task, cell), agents) in &super::by_task_and_agent(records) {
        let Some(base_agents) = base.get(key) else {
            continue;
        };
        for (agent, trials) in agents {
            let Some(base_trials) = base_agents.get(agent) else {
                continue;
            };
            if let Some((difference, stay_difference)) = compare(trials, base_trials) {
                pairs.push(Paired {
                    task: task.to_string(),
                    cell: cell.map(str::to_string),
                    agent: agent.to_string(),
                    baseline: Baseline::Run(label.to_string()),
                    difference,
                    stay_difference,
                });
            }
        }
    }
    if pairs.is_empty() {
        return Err(BenchError::Usage(format!(
            "--against-run {label}: no agent ran the same task from the same starts in both; these records hold {}, that run holds {}",
            agent_names(records),
            agent_names(baseline)
        )));
    }
    Ok(pairs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::leaderboard::tests::record;

    #[test]
    fn differences_are_taken_on_the_same_starts_only() {
        let records = [
            record("mpc:8", 0, 0.5, 0.60, None),
            record("mpc:8", 1, 0.5, 0.70, None),
            record("mpc:8", 2, 0.5, 0.80, None),
            record("mpc:8/small=0.3", 0, 0.5, 0.65, None),
            record("mpc:8/small=0.3", 1, 0.5, 0.80, None),
            // trial 3 has no baseline trial: left out
            record("mpc:8/small=0.3", 3, 0.5, 0.10, None),
            record("random", 5, 0.5, 0.2, None),
        ];
        let pairs = pair_against(&records, "mpc:8").unwrap();
        assert_eq!(
            pairs.len(),
            1,
            "random shares no start with mpc:8: {pairs:?}"
        );
        let p = &pairs[0];
        assert_eq!(
            (p.agent.as_str(), &p.baseline),
            ("mpc:8/small=0.3", &Baseline::Agent("mpc:8".into()))
        );
        assert_eq!(p.difference.n, 2);
        assert!((p.difference.mean - 0.075).abs() < 1e-12, "{p:?}");
        // the same trial index from another base seed is another start
        let mut other_seed = record("mpc:8", 4, 0.5, 0.9, None);
        other_seed.env_seed = 1004;
        let mut small = record("mpc:8/small=0.3", 4, 0.5, 0.1, None);
        small.env_seed = 4;
        let pairs = pair_against(&[other_seed, small], "mpc:8").unwrap();
        assert!(pairs.is_empty(), "{pairs:?}");
        let err = pair_against(&records, "cem:8").unwrap_err().to_string();
        assert!(
            err.contains("cem:8") && err.contains("mpc:8, mpc:8/small=0.3, random"),
            "{err}"
        );
    }

    #[test]
    fn a_run_pairs_each_agent_with_itself_in_the_other_run() {
        let new = [
            record("mpc:8", 0, 0.5, 0.70, None),
            record("mpc:8", 1, 0.5, 0.60, None),
            record("cem:8", 0, 0.5, 0.40, None),
            // not in the other run: left out
            record("random", 0, 0.5, 0.20, None),
        ];
        let old = [
            record("mpc:8", 0, 0.5, 0.60, None),
            record("mpc:8", 1, 0.5, 0.60, None),
            record("mpc:8", 2, 0.5, 0.90, None),
            record("cem:8", 0, 0.5, 0.50, None),
        ];
        let pairs = pair_runs(&new, &old, "out/old").unwrap();
        let found: Vec<(&str, usize, f64)> = pairs
            .iter()
            .map(|p| (p.agent.as_str(), p.difference.n, p.difference.mean))
            .collect();
        assert_eq!(found.len(), 2, "{pairs:?}");
        assert_eq!((found[0].0, found[0].1), ("cem:8", 1));
        assert!((found[0].2 + 0.10).abs() < 1e-12);
        assert_eq!((found[1].0, found[1].1), ("mpc:8", 2));
        assert!((found[1].2 - 0.05).abs() < 1e-12);
        assert_eq!(pairs[0].baseline.to_string(), "the same agent in out/old");
        let err = pair_runs(&new[3..], &old, "out/old")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("out/old") && err.contains("hold random") && err.contains("cem:8, mpc:8"),
            "{err}"
        );
    }
}
