//! The board of record (`drape leaderboard --publish`): which records may stand on it. Every
//! record must come from the test split, from a clean build of one agent-code commit, under
//! the current protocol, and — for an agent with models — name the sha256 of every model and
//! critic file it planned with. Each refusal says how many records fail, shows one, and names
//! the fix.

use drape_envs::protocol::{PROTOCOL_VERSION, Split};

use crate::error::{BenchError, Result};
use crate::record::TrialRecord;
use crate::weights::weight_files;

/// One rule of the board of record: what it refuses and how to fix it.
struct Rule {
    /// Whether a record breaks the rule.
    breaks: fn(&TrialRecord) -> bool,
    /// What is wrong, and the fix.
    why: &'static str,
}

const RULES: [Rule; 4] = [
    Rule {
        breaks: |r| r.split_of_start() != Some(Split::Test),
        why: "start outside the test split (dev starts are where settings are chosen; the board of record runs the test split once): run `drape bench --split test`",
    },
    Rule {
        breaks: |r| r.provenance.build_dirty != "false",
        why: "come from a build with uncommitted changes, or one that did not record it: commit, rebuild, and run them again",
    },
    Rule {
        breaks: |r| r.protocol != Some(PROTOCOL_VERSION),
        why: "were made under another protocol version than this drape's (or before records named it): run them again with this drape",
    },
    Rule {
        breaks: |r| {
            weight_files(&r.agent_config)
                .iter()
                .any(|f| !r.weights.contains_key(f))
        },
        why: "plan with models but do not name the sha256 of every model and critic file they loaded: run them again with this drape",
    },
];

/// A trial, as a refusal names it.
fn describe(r: &TrialRecord) -> String {
    format!(
        "trial {} of {} on {} (env seed {}, commit {}, dirty {})",
        r.trial,
        r.agent,
        r.task,
        r.env_seed,
        if r.provenance.build_commit.is_empty() {
            "unrecorded"
        } else {
            &r.provenance.build_commit
        },
        if r.provenance.build_dirty.is_empty() {
            "unrecorded"
        } else {
            &r.provenance.build_dirty
        },
    )
}

/// Checks that `records` may make the board of record; the error lists every rule broken.
pub fn check(records: &[TrialRecord]) -> Result<()> {
    let mut refusals = Vec::new();
    for rule in &RULES {
        let broken: Vec<&TrialRecord> = records.iter().filter(|r| (rule.breaks)(r)).collect();
        if let Some(first) = broken.first() {
            refusals.push(format!(
                "{} of {} records {} (e.g. {})",
                broken.len(),
                records.len(),
                rule.why,
                describe(first)
            ));
        }
    }
    let mut commits: Vec<&str> = records
        .iter()
        .map(|r| r.provenance.build_commit.as_str())
        .collect();
    commits.sort_unstable();
    commits.dedup();
    if commits.len() > 1 {
        refusals.push(format!(
            "the records come from {} agent-code commits ({}): run every suite of the board at one commit",
            commits.len(),
            commits
                .iter()
                .map(|c| if c.is_empty() { "unrecorded" } else { c })
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    if refusals.is_empty() {
        return Ok(());
    }
    Err(BenchError::Usage(format!(
        "these records cannot make the board of record:\n  - {}\n(without --publish, `drape leaderboard` ranks any records)",
        refusals.join("\n  - ")
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use drape_envs::protocol::TEST_SEEDS;

    /// A record that may stand on the board: test start, clean build, current protocol, a
    /// learned agent naming its weights.
    fn good(trial: usize) -> TrialRecord {
        let mut r = super::super::tests::record("mpc:8", trial, 0.5, 0.6, None);
        r.env_seed = TEST_SEEDS.start + trial as u64;
        r.split = Some(Split::Test);
        r.protocol = Some(PROTOCOL_VERSION);
        r.provenance.build_commit = "abc123".into();
        r.provenance.build_dirty = "false".into();
        r.agent_config = serde_json::json!({"models": [{"k": 8, "label": "cloth-k8-c4+critic"}]});
        for f in ["cloth-k8-c4/cfm.bpk", "cloth-k8-c4/critic.bpk"] {
            r.weights.insert(f.into(), "00ff".into());
        }
        r
    }

    #[test]
    fn the_board_of_record_refuses_each_bad_case_with_its_fix() {
        let records: Vec<TrialRecord> = (0..3).map(good).collect();
        check(&records).unwrap();
        let refused = |edit: fn(&mut TrialRecord), want: &str| {
            let mut bad = records.clone();
            edit(&mut bad[1]);
            let e = check(&bad).unwrap_err().to_string();
            assert!(
                e.contains(want) && e.contains("1 of 3 records"),
                "{want}: {e}"
            );
            assert!(e.contains("trial 1 of mpc:8"), "{e}");
        };
        refused(|r| r.env_seed = 1, "--split test");
        refused(|r| r.provenance.build_dirty = "true".into(), "uncommitted");
        refused(|r| r.provenance.build_dirty = String::new(), "uncommitted");
        refused(|r| r.protocol = None, "protocol version");
        refused(
            |r| {
                r.weights.remove("cloth-k8-c4/critic.bpk");
            },
            "sha256",
        );
        let mut two_commits = records.clone();
        two_commits[2].provenance.build_commit = "def456".into();
        let e = check(&two_commits).unwrap_err().to_string();
        assert!(e.contains("2 agent-code commits (abc123, def456)"), "{e}");
        // an agent without models needs no weights
        let mut random = good(0);
        random.agent_config = serde_json::json!({"picks": "on the object mask"});
        random.weights.clear();
        check(&[random]).unwrap();
    }
}
