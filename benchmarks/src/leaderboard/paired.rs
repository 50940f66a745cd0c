//! Paired comparisons against a baseline agent: on each task, every other agent's final IoU
//! minus the baseline's on the same starts (the same trial and env seed), with the 95 % CI of
//! the mean difference. Pairing removes the spread of the starts, so a difference too small
//! for the two agents' own CIs to separate can still be told from 0.

use std::collections::BTreeMap;

use super::stats::{Summary, summarise};
use crate::error::{BenchError, Result};
use crate::record::TrialRecord;

/// One agent against the baseline on one task.
#[derive(Debug, Clone, PartialEq)]
pub struct Paired {
    /// The env id.
    pub task: String,
    /// The robot cell the trials ran in (`None`: the simulator).
    pub cell: Option<String>,
    /// The agent compared.
    pub agent: String,
    /// The baseline agent.
    pub baseline: String,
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

/// Every agent against `baseline` on every task where both ran the same starts. An agent
/// name that has no trials in `records` is an error naming the agents that do.
pub fn pair_against(records: &[TrialRecord], baseline: &str) -> Result<Vec<Paired>> {
    if !records.iter().any(|r| r.agent == baseline) {
        let mut agents: Vec<&str> = records.iter().map(|r| r.agent.as_str()).collect();
        agents.sort();
        agents.dedup();
        return Err(BenchError::Usage(format!(
            "--against {baseline}: no trials of that agent in these records; they hold {}",
            agents.join(", ")
        )));
    }
    let mut pairs = Vec::new();
    for ((task, cell), agents) in &super::by_task_and_agent(records) {
        let Some(base) = agents.get(baseline) else {
            continue;
        };
        let base: BTreeMap<Start, &TrialRecord> = base.iter().map(|r| (start(r), *r)).collect();
        for (agent, trials) in agents.iter().filter(|(a, _)| **a != baseline) {
            let both: Vec<(&TrialRecord, &TrialRecord)> = trials
                .iter()
                .filter_map(|r| base.get(&start(r)).map(|b| (*r, *b)))
                .collect();
            if both.is_empty() {
                continue;
            }
            let diffs: Vec<f64> = both
                .iter()
                .map(|(r, b)| r.final_iou - b.final_iou)
                .collect();
            pairs.push(Paired {
                task: task.to_string(),
                cell: cell.map(str::to_string),
                agent: agent.to_string(),
                baseline: baseline.to_string(),
                difference: summarise(&diffs),
                stay_difference: super::stay_share(both.iter().map(|(r, _)| *r))
                    - super::stay_share(both.iter().map(|(_, b)| *b)),
            });
        }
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
            (p.agent.as_str(), p.baseline.as_str()),
            ("mpc:8/small=0.3", "mpc:8")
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
}
