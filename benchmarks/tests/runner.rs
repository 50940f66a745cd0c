//! The runner and the leaderboard end to end on real environments: record counts, resuming
//! after an interruption, determinism, and sharding.

use std::path::{Path, PathBuf};

use drape_bench::leaderboard;
use drape_bench::runner::read_records;
use drape_bench::spec::AgentContext;
use drape_bench::{AgentSpec, RunOptions, Shard, Suite, TrialRecord};
use drape_envs::EnvConfig;

struct TempDir(PathBuf);

impl TempDir {
    fn new(name: &str) -> Self {
        let p = std::env::temp_dir().join(format!("drape-bench-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        Self(p)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn options(out: &Path, shard: Shard) -> RunOptions {
    let agents: Vec<AgentSpec> = ["random", "mpc:8"]
        .iter()
        .map(|a| a.parse().unwrap())
        .collect();
    let mut suite = Suite::named("short", Some(&agents)).unwrap();
    suite.entries.retain(|(task, _)| task.contains("Rope"));
    RunOptions {
        suite,
        trials: 3,
        seed: 5,
        workers: 2,
        shard,
        out: out.to_path_buf(),
        agents: AgentContext {
            models: Path::new(env!("CARGO_MANIFEST_DIR")).join("../models"),
            env_config: EnvConfig::default(),
        },
        max_actions: Some(3),
        frames_for_trials: 1,
    }
}

fn sorted(mut r: Vec<TrialRecord>) -> Vec<TrialRecord> {
    r.sort_by_key(TrialRecord::key);
    r
}

#[test]
fn a_tiny_run_resumes_replays_and_shards_to_the_same_leaderboard() {
    // 2 agents × 2 rope tasks × 3 trials
    let full = TempDir::new("full");
    let mut framed = 0;
    let summary = drape_bench::run(&options(&full.0, Shard::default()), |r, _, _| {
        // trial 0 keeps its frames (start + 3 steps) and the goal for the rollout pictures
        if r.record.trial == 0 {
            assert_eq!((r.frames.len(), r.subgoals.len()), (4, 1));
            framed += 1;
        } else {
            assert!(r.frames.is_empty());
        }
    })
    .unwrap();
    assert_eq!(framed, 4);
    assert_eq!((summary.planned, summary.ran, summary.skipped), (12, 12, 0));
    let file = full.0.join("results.jsonl");
    let records = sorted(read_records(&file).unwrap());
    assert_eq!(records.len(), 12);
    for r in &records {
        assert_eq!(r.steps.len(), 3);
        assert!(r.final_iou >= 0.0 && r.final_iou <= 1.0);
        assert_eq!(r.provenance.runner, "rust");
        // the build's own commit, not the checkout's at run time
        let built = &r.provenance.build_commit;
        assert!(
            built == "unknown"
                || (built.len() == 12 && built.chars().all(|c| c.is_ascii_hexdigit())),
            "{built}"
        );
        assert!(["true", "false", "unknown"].contains(&r.provenance.build_dirty.as_str()));
        if r.agent == "mpc:8" {
            assert!(r.steps.iter().all(|s| s.latent_size == Some(8)
                && s.prediction_error.is_some()
                && s.best_cost.is_some()
                && (s.stay || s.hold_cost.is_none_or(|h| h > s.best_cost.unwrap()))));
            assert!(r.timing.plan_ms_median.is_some());
        }
    }
    // paired starts: every agent's trial t starts from the same state
    let starts = |agent: &str| -> Vec<f64> {
        records
            .iter()
            .filter(|r| r.agent == agent)
            .map(|r| r.start_iou)
            .collect()
    };
    assert_eq!(starts("random"), starts("mpc:8"));

    // the same seeds again give the same records (timings aside)
    let again = TempDir::new("again");
    drape_bench::run(&options(&again.0, Shard::default()), |_, _, _| {}).unwrap();
    let replay = sorted(read_records(&again.0.join("results.jsonl")).unwrap());
    assert_eq!(replay.len(), 12);
    for (a, b) in records.iter().zip(&replay) {
        assert!(a.outcome_eq(b), "{:?} differs", a.key());
    }

    // an interrupted run: 5 complete lines and half of the sixth on file
    let cut = TempDir::new("cut");
    std::fs::create_dir_all(&cut.0).unwrap();
    let text = std::fs::read_to_string(&file).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let partial = format!(
        "{}\n{}",
        lines[..5].join("\n"),
        &lines[5][..lines[5].len() / 2]
    );
    std::fs::write(cut.0.join("results.jsonl"), partial).unwrap();
    let resumed = drape_bench::run(&options(&cut.0, Shard::default()), |_, _, _| {}).unwrap();
    assert_eq!((resumed.skipped, resumed.ran), (5, 7));
    let after = sorted(read_records(&cut.0.join("results.jsonl")).unwrap());
    assert_eq!(after.len(), 12, "no duplicates, nothing lost");
    for (a, b) in records.iter().zip(&after) {
        assert!(a.outcome_eq(b));
    }

    // two shards merge to the unsharded leaderboard
    let shards = TempDir::new("shards");
    for index in 0..2 {
        let s =
            drape_bench::run(&options(&shards.0, Shard { index, count: 2 }), |_, _, _| {}).unwrap();
        assert_eq!(s.planned, 6);
    }
    let (merged, dups) = leaderboard::load(&[shards.0.clone(), again.0.clone()]).unwrap();
    assert_eq!(
        (merged.len(), dups),
        (12, 12),
        "the second copy of each trial is dropped"
    );
    let (whole, _) = leaderboard::load(std::slice::from_ref(&full.0)).unwrap();
    let a = leaderboard::rank(&merged, 0);
    let b = leaderboard::rank(&whole, 0);
    assert_eq!(a.tasks, b.tasks);

    // every agent of a task saw the same starts; the table says how often each left the
    // object alone (random never does: it always picks on the mask)
    for t in &b.tasks {
        let starts: Vec<f64> = whole
            .iter()
            .filter(|r| r.task == t.task)
            .map(|r| r.start_iou)
            .collect();
        let mean = starts.iter().sum::<f64>() / starts.len() as f64;
        for e in &t.entries {
            assert!(
                (e.start_iou - mean).abs() < 1e-12,
                "{}: {}",
                t.task,
                e.agent
            );
            assert!((0.0..=1.0).contains(&e.stay_fraction));
            // the gain is the per-trial final − start, so its mean is the difference of means
            assert!(
                (e.gain.mean - (e.final_iou.mean - e.start_iou)).abs() < 1e-12,
                "{}: {}",
                t.task,
                e.agent
            );
            assert_eq!(e.gain.n, e.final_iou.n);
            if e.agent == "random" {
                assert_eq!(e.stay_fraction, 0.0);
            }
        }
    }

    let board_dir = full.0.join("board");
    let md = leaderboard::write(&b, std::slice::from_ref(&full.0), &board_dir).unwrap();
    assert!(
        md.contains("## drape/FlattenRope-v0")
            && md.contains("| mpc:8 |")
            && md.contains("| gain (95 % CI) |"),
        "{md}"
    );
    for f in [
        "leaderboard.md",
        "leaderboard.csv",
        "index.html",
        "plots/FlattenRope-iou.png",
    ] {
        assert!(board_dir.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(board_dir.join("leaderboard.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 4);
    assert!(csv.lines().next().unwrap().contains("gain_mean,gain_ci95"));
}

#[test]
fn a_corrupt_results_line_is_an_error_naming_file_and_line() {
    let dir = TempDir::new("corrupt");
    std::fs::create_dir_all(&dir.0).unwrap();
    std::fs::write(dir.0.join("results.jsonl"), "{\"format\": 1}\n").unwrap();
    let err = drape_bench::run(&options(&dir.0, Shard::default()), |_, _, _| {})
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("results.jsonl line 1") && err.contains("delete the line"),
        "{err}"
    );
    assert!("3/2".parse::<Shard>().is_err() && "1/4".parse::<Shard>().is_ok());
}

#[test]
fn an_agent_that_does_not_apply_to_a_task_is_named_not_dropped_silently() {
    let out = TempDir::new("not-applicable");
    let spec = |t: &str| -> AgentSpec { t.parse().unwrap() };
    let mut o = options(&out.0, Shard::default());
    // the oracle runs on the forward tracking task only: alone on ClothUnfoldI there is nothing
    // to run, and the error says why
    o.suite = Suite::named("tracking", Some(&[spec("oracle")])).unwrap();
    o.suite
        .entries
        .retain(|(task, _)| task == "drape/ClothUnfoldI-v0");
    let err = drape_bench::run(&o, |_, _, _| {}).unwrap_err().to_string();
    assert!(
        err.contains("oracle does not apply to drape/ClothUnfoldI-v0") && err.contains("ClothFold"),
        "{err}"
    );
    // beside an agent that applies, the rest runs and the summary names the pair left out
    o.suite = Suite::named("short", Some(&[spec("random"), spec("oracle")])).unwrap();
    o.suite
        .entries
        .retain(|(task, _)| task == "drape/FlattenRope-v0");
    o.trials = 1;
    let summary = drape_bench::run(&o, |_, _, _| {}).unwrap();
    assert_eq!(summary.ran, 1);
    assert_eq!(
        summary.not_applicable,
        [("drape/FlattenRope-v0".to_string(), spec("oracle"))]
    );
}
