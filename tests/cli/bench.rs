//! `drape bench`: records, GIFs, tables and the page; refused agents and tasks; models met on other
//! dynamics; the goal critic.

use crate::{drape, refused, run_ok, run_ok_with_stderr};

#[test]
fn bench_then_leaderboard_write_records_gifs_tables_and_the_page() {
    let dir = std::env::temp_dir().join(format!("drape-bench-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let models = concat!(env!("CARGO_MANIFEST_DIR"), "/models");
    let out = run_ok(
        &[
            "bench",
            "--suite",
            "short",
            "--agents",
            "random,mpc:8",
            "--trials",
            "2",
            "--max-actions",
            "2",
            "--workers",
            "2",
            "--models",
            models,
            "--out",
        ],
        &dir,
    );
    assert!(out.contains("ran now"), "{out}");
    let lines = std::fs::read_to_string(dir.join("results.jsonl")).unwrap();
    // 4 short tasks × 2 agents (k = 8 models ship for both scenes) × 2 trials, each once
    let mut keys: Vec<(String, String, u64)> = lines
        .lines()
        .map(|l| {
            let r: serde_json::Value = serde_json::from_str(l).unwrap();
            (
                r["task"].as_str().unwrap().to_string(),
                r["agent"].as_str().unwrap().to_string(),
                r["trial"].as_u64().unwrap(),
            )
        })
        .collect();
    assert_eq!(keys.len(), 16, "{lines}");
    keys.sort();
    keys.dedup();
    assert_eq!(
        keys.len(),
        16,
        "every (task, agent, trial) exactly once: {lines}"
    );
    // the cloth runs on its current dynamics (v4); the rope has only v0
    let tasks: std::collections::BTreeSet<&str> = keys.iter().map(|k| k.0.as_str()).collect();
    assert_eq!(
        tasks.into_iter().collect::<Vec<_>>(),
        [
            "drape/FlattenRope-v0",
            "drape/RandomCloth-v4",
            "drape/RandomRope-v0",
            "drape/SmoothCloth-v4"
        ]
    );
    assert!(dir.join("rollouts/FlattenRope/mpc_8-0.gif").is_file());
    assert!(
        !dir.join("rollouts/FlattenRope/mpc_8-1.gif").exists(),
        "only the first trial by default"
    );
    let board = dir.join("board");
    let table = run_ok(&["leaderboard", dir.to_str().unwrap(), "--out"], &board);
    assert!(
        table.contains("## drape/FlattenRope-v0") && table.contains("| random |"),
        "{table}"
    );
    for f in [
        "leaderboard.md",
        "leaderboard.csv",
        "index.html",
        "plots/FlattenRope-iou.png",
        "plots/FlattenRope-iou.svg",
        "rollouts/FlattenRope/random-0.gif",
    ] {
        assert!(board.join(f).is_file(), "{f} missing");
    }
    let html = std::fs::read_to_string(board.join("index.html")).unwrap();
    assert!(
        html.contains("rollouts/FlattenRope/random-0.gif")
            && html.contains("plots/FlattenRope-iou.png")
    );
    // a real browser shows every plot with its text and decodes every GIF
    crate::browser::assert_page_renders(&board);
    // paired against mpc:8: random on the same two starts of every task, and an agent that
    // did not run is refused with the ones that did
    let paired = run_ok(
        &[
            "leaderboard",
            dir.to_str().unwrap(),
            "--against",
            "mpc:8",
            "--out",
        ],
        &dir.join("paired"),
    );
    assert!(paired.contains("## Paired against mpc:8"), "{paired}");
    let rows: Vec<&str> = paired
        .lines()
        .filter(|l| l.starts_with("| drape/") && l.contains(" | random | "))
        .filter(|l| l.ends_with(" pp | 2 |"))
        .collect();
    assert_eq!(rows.len(), 4, "one row per task: {paired}");
    let refused = drape()
        .args([
            "leaderboard",
            dir.to_str().unwrap(),
            "--against",
            "cem:8",
            "--out",
        ])
        .arg(dir.join("never"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && err.contains("cem:8") && err.contains("mpc:8, random"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bench_refuses_an_unknown_agent_and_says_what_is_allowed() {
    let err = refused(&["bench", "--agents", "greedy", "--out", "/tmp/never-written"]);
    assert!(err.contains("greedy") && err.contains("mpc:K"), "{err}");
}

#[test]
fn bench_refuses_an_unknown_task_and_lists_the_suites_tasks_once() {
    let err = refused(&[
        "bench",
        "--suite",
        "quick",
        "--tasks",
        "Nope",
        "--out",
        "/tmp/never-written",
    ]);
    assert!(
        err.contains("drape/Nope-v0 is not a task of the quick suite"),
        "{err}"
    );
    for task in ["drape/FlattenRope-v0", "drape/SmoothCloth-v4"] {
        assert_eq!(err.matches(task).count(), 1, "{task} once: {err}");
    }
}

#[test]
fn bench_names_a_model_that_meets_other_dynamics_than_it_was_trained_on() {
    let dir = std::env::temp_dir().join(format!("drape-bench-dynamics-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let models = concat!(env!("CARGO_MANIFEST_DIR"), "/models");
    // no shipped cloth model is trained on the -v0 reference cloth
    let (_, stderr) = run_ok_with_stderr(
        &[
            "bench",
            "--suite",
            "quick",
            "--tasks",
            "SmoothCloth",
            "--agents",
            "mpc:8",
            "--dynamics",
            "v0",
            "--trials",
            "1",
            "--max-actions",
            "1",
            "--gifs",
            "0",
            "--workers",
            "1",
            "--models",
            models,
            "--out",
        ],
        &dir,
    );
    let notes: Vec<&str> = stderr.lines().filter(|l| l.starts_with("note: ")).collect();
    assert_eq!(notes.len(), 1, "{stderr}");
    assert!(
        notes[0].contains("cloth-k8-c4 was trained on v")
            && notes[0].contains("plans here on v0 tasks such as drape/SmoothCloth-v0")
            && notes[0].contains("--dynamics v1 runs it"),
        "{}",
        notes[0]
    );
    // it ran all the same: the note informs, it does not refuse a transfer experiment
    assert!(dir.join("results.jsonl").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bench_plans_with_the_shipped_goal_critic_and_names_the_fix_where_a_folder_has_none() {
    let dir = std::env::temp_dir().join(format!("drape-bench-critic-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let models = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/models"));
    let bench = |models: &std::path::Path, out: &std::path::Path| {
        drape()
            .args(["bench", "--suite", "short", "--tasks", "SmoothCloth"])
            .args(["--agents", "mpc:8,mpc:8/cost=critic", "--trials", "1"])
            .args(["--max-actions", "3", "--gifs", "0", "--workers", "1"])
            .arg("--models")
            .arg(models)
            .arg("--out")
            .arg(out)
            .output()
            .unwrap()
    };
    let ran = bench(&models, &dir);
    assert!(
        ran.status.success(),
        "{}",
        String::from_utf8_lossy(&ran.stderr)
    );
    let text = std::fs::read_to_string(dir.join("results.jsonl")).unwrap();
    let records: Vec<serde_json::Value> = text
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    let of = |agent: &str| {
        records
            .iter()
            .find(|r| r["agent"] == agent)
            .unwrap_or_else(|| panic!("no record of {agent}"))
    };
    let (plain, record) = (of("mpc:8"), of("mpc:8/cost=critic"));
    assert_eq!(
        record["agent_config"]["models"][0]["label"], "cloth-k8-c4+critic",
        "{record}"
    );
    // the record names the weights it planned with, critic included, by checksum
    let sum = |file: &str| {
        let out = std::process::Command::new("sha256sum")
            .arg(models.join(file))
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout)
            .split_whitespace()
            .next()
            .unwrap()
            .to_string()
    };
    for file in ["cloth-k8-c4/cfm.bpk", "cloth-k8-c4/critic.bpk"] {
        assert_eq!(record["weights"][file], sum(file), "{file}: {record}");
    }
    assert!(plain["weights"].get("cloth-k8-c4/critic.bpk").is_none());
    // the critic changes the plan: from the same start with the same planner seed, the
    // chosen actions differ from the latent cost's
    assert_eq!(plain["env_seed"], record["env_seed"]);
    let actions = |r: &serde_json::Value| {
        r["steps"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| s["action"].clone())
            .collect::<Vec<_>>()
    };
    assert_ne!(
        actions(plain),
        actions(record),
        "/cost=critic chose the same actions as the latent cost"
    );
    // a models folder whose model has no critic: refused with the command that makes one
    let bare = dir.join("bare");
    std::fs::create_dir_all(bare.join("cloth-k8-c4")).unwrap();
    for entry in std::fs::read_dir(models.join("cloth-k8-c4")).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if !name.starts_with("critic") {
            std::fs::copy(&path, bare.join("cloth-k8-c4").join(&name)).unwrap();
        }
    }
    let refused = bench(&bare, &dir.join("bare-out"));
    assert!(!refused.status.success());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        err.contains("no goal critic") && err.contains("drape critic --model"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
