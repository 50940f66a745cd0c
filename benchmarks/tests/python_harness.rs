//! Records written by the Python agent harness (`drape.bench.run`) are in the Rust runner's
//! format — the Rust reader, which refuses unknown or missing fields, reads them — and rank on
//! the same leaderboard as Rust agents; the harness's suites name the same tasks.

use std::path::{Path, PathBuf};
use std::process::Command;

use drape_bench::runner::read_records;
use drape_bench::spec::AgentContext;
use drape_bench::{AgentSpec, RunOptions, Shard, Suite, leaderboard};
use drape_envs::EnvConfig;

/// Runs the project venv's Python with `args`; returns its stdout, failing with its stderr.
fn python_ok<I, S>(args: I) -> Vec<u8>
where
    I: IntoIterator<Item = S>,
    S: AsRef<std::ffi::OsStr>,
{
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv/bin/python");
    assert!(
        p.exists(),
        "no project venv at {}: run `bash scripts/setup.sh`",
        p.display()
    );
    let out = Command::new(p).args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

#[test]
fn python_records_rank_next_to_rust_records() {
    let dir = std::env::temp_dir().join(format!("drape-py-harness-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let example = Path::new(env!("CARGO_MANIFEST_DIR")).join("../python/examples/greedy_agent.py");
    python_ok([
        example.as_os_str(),
        "--suite".as_ref(),
        "short".as_ref(),
        "--tasks".as_ref(),
        "FlattenRope".as_ref(),
        "--trials".as_ref(),
        "2".as_ref(),
        "--max-actions".as_ref(),
        "2".as_ref(),
        "--out".as_ref(),
        dir.as_os_str(),
    ]);
    let py = read_records(&dir.join("results-python.jsonl")).unwrap();
    assert_eq!(py.len(), 2);
    assert!(
        py.iter()
            .all(|r| r.provenance.runner == "python" && r.steps.len() == 2)
    );

    let mut suite = Suite::named("short", Some(&["random".parse::<AgentSpec>().unwrap()])).unwrap();
    suite.entries.retain(|(t, _)| t == "drape/FlattenRope-v0");
    let options = RunOptions {
        suite,
        trials: 2,
        seed: 0,
        workers: 1,
        shard: Shard::default(),
        out: dir.clone(),
        agents: AgentContext {
            models: PathBuf::from("models"),
            env_config: EnvConfig::default(),
        },
        max_actions: Some(2),
        frames_for_trials: 0,
    };
    drape_bench::run(&options, |_, _, _| {}).unwrap();
    let rust = read_records(&dir.join("results.jsonl")).unwrap();
    // the same seeds give the same starts in both runners
    for (p, r) in py.iter().zip(&rust) {
        assert_eq!(
            (p.trial, p.env_seed, p.agent_seed),
            (r.trial, r.env_seed, r.agent_seed)
        );
        assert_eq!(p.start_iou, r.start_iou);
    }
    let (records, _) = leaderboard::load(std::slice::from_ref(&dir)).unwrap();
    let board = leaderboard::rank(&records, 0);
    let agents: Vec<&str> = board.tasks[0]
        .entries
        .iter()
        .map(|e| e.agent.as_str())
        .collect();
    assert!(
        agents.contains(&"py:greedy-mask") && agents.contains(&"random"),
        "{agents:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_python_suites_name_the_rust_suites_tasks() {
    let stdout = python_ok([
        "-c",
        "import json, drape.bench; print(json.dumps(drape.bench.SUITES))",
    ]);
    let py: std::collections::BTreeMap<String, Vec<String>> =
        serde_json::from_slice(&stdout).unwrap();
    for name in Suite::NAMES {
        let mut tasks: Vec<String> = Vec::new();
        for (t, _) in Suite::named(name, None).unwrap().entries {
            let short = t
                .trim_start_matches("drape/")
                .trim_end_matches("-v0")
                .to_string();
            if !tasks.contains(&short) {
                tasks.push(short);
            }
        }
        assert_eq!(py.get(name), Some(&tasks), "suite {name}");
    }
}
