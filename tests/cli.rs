//! End-to-end tests of the `drape` command line.

use std::process::Command;

mod browser;

fn drape() -> Command {
    Command::new(env!("CARGO_BIN_EXE_drape"))
}

/// Runs `drape` with `args` and `path` appended, asserts success and returns its stdout.
fn run_ok(args: &[&str], path: &std::path::Path) -> String {
    run_ok_with_stderr(args, path).0
}

/// [`run_ok`], returning what it wrote to stderr too (notes and progress).
fn run_ok_with_stderr(args: &[&str], path: &std::path::Path) -> (String, String) {
    let out = drape().args(args).arg(path).output().unwrap();
    assert!(
        out.status.success(),
        "drape {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs `drape` with `args`, asserts that it fails and returns what it wrote to stderr.
fn refused(args: &[&str]) -> String {
    let out = drape().args(args).output().unwrap();
    assert!(
        !out.status.success(),
        "drape {args:?} should have been refused"
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn envs_lists_every_registered_id() {
    let out = drape().arg("envs").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for s in drape_envs::registry() {
        assert!(text.contains(&s.id), "{} missing from `drape envs`", s.id);
    }
}

#[test]
fn rollout_writes_gif_strip_and_summary() {
    let dir = std::env::temp_dir().join(format!("drape-rollout-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/FlattenRope-v0",
            "--agent",
            "random",
            "--seed",
            "3",
            "--picture-size",
            "96",
            "--out",
        ],
        &dir,
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let steps = summary["steps"].as_u64().unwrap() as usize;
    let ious = summary["iou_per_step"].as_array().unwrap();
    assert_eq!(
        ious.len(),
        steps + 1,
        "one IoU for the reset and one per step"
    );
    assert_eq!(summary["final_iou"], *ious.last().unwrap());
    assert!(
        steps == 20 || summary["terminated"] == true,
        "the episode runs to the rope horizon unless it terminates"
    );
    let gif = std::fs::read(dir.join("episode.gif")).unwrap();
    assert_eq!(&gif[..6], b"GIF89a");
    let strip = image::open(dir.join("frames.png")).unwrap();
    assert!(strip.width() > 96 && strip.height() >= 96);
    // same seed, same episode
    let again = std::env::temp_dir().join(format!("drape-rollout-again-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/FlattenRope-v0",
            "--seed",
            "3",
            "--picture-size",
            "96",
            "--out",
        ],
        &again,
    );
    assert_eq!(
        std::fs::read(dir.join("summary.json")).unwrap(),
        std::fs::read(again.join("summary.json")).unwrap()
    );
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&again);
}

#[test]
fn a_misspelt_env_id_fails_and_lists_the_ids() {
    let err = refused(&[
        "rollout",
        "--env",
        "drape/FlatenRope-v0",
        "--out",
        "/tmp/drape-never",
    ]);
    assert!(
        err.contains("unknown environment id") && err.contains("drape/FlattenRope-v0"),
        "{err}"
    );
}

#[test]
fn oracle_generate_then_show() {
    let dir = std::env::temp_dir().join(format!("drape-oracle-cli-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let text = run_ok(
        &[
            "oracle",
            "generate",
            "--task",
            "RopeUnloop",
            "--n",
            "2",
            "--seed",
            "7",
            "--out",
        ],
        &dir,
    );
    assert!(text.contains("reached in 2/2"), "{text}");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("manifest.json")).unwrap()).unwrap();
    assert_eq!(manifest["demos"].as_array().unwrap().len(), 2);
    let demo = dir.join("RopeUnloop-0008");
    for f in [
        "demo.json",
        "recorded_rgb.npy",
        "recorded_depth.npy",
        "recorded_mask.npy",
        "actions.npy",
    ] {
        assert!(demo.join(f).exists(), "{f} missing");
    }
    let png = dir.join("show.png");
    let mut show = drape();
    show.args(["oracle", "show", "--scale", "2", "--out"])
        .arg(&png);
    let out = show.arg("--demo").arg(&demo).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let img = image::open(&png).unwrap();
    // two rows (the oracle's run, the episode's sub-goals) of five 128-px panels
    assert_eq!((img.width(), img.height()), (5 * 128 + 4 * 2, 2 * 128 + 2));
    // a damaged array file is refused with its name
    std::fs::write(demo.join("recorded_mask.npy"), b"not an array").unwrap();
    let out = drape()
        .args(["oracle", "show", "--demo"])
        .arg(&demo)
        .arg("--out")
        .arg(&png)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("recorded_mask.npy") && err.contains("checksum"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn oracle_names_the_tasks_on_a_typo() {
    let out = drape()
        .args([
            "oracle",
            "generate",
            "--task",
            "RopeUnlop",
            "--out",
            "unused",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("ClothUnfoldII") && err.contains("RopeUnloop"),
        "{err}"
    );
}

#[test]
fn rollout_runs_a_tracking_task() {
    let dir = std::env::temp_dir().join(format!("drape-rollout-track-{}", std::process::id()));
    run_ok(
        &[
            "rollout",
            "--env",
            "drape/RopeUnloop-v0",
            "--seed",
            "1",
            "--picture-size",
            "64",
            "--out",
        ],
        &dir,
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    // 4 sub-goals × 20 actions, unless the rope leaves the view
    let steps = summary["steps"].as_u64().unwrap();
    assert!(
        steps == 80 || summary["terminated"] == true,
        "{steps} steps"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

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
    // the cloth runs on the dynamics the shipped cloth models were trained on (v1); the rope
    // has only v0
    let tasks: std::collections::BTreeSet<&str> = keys.iter().map(|k| k.0.as_str()).collect();
    assert_eq!(
        tasks.into_iter().collect::<Vec<_>>(),
        [
            "drape/FlattenRope-v0",
            "drape/RandomCloth-v1",
            "drape/RandomRope-v0",
            "drape/SmoothCloth-v1"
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
    browser::assert_page_renders(&board);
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
    for task in ["drape/FlattenRope-v0", "drape/SmoothCloth-v1"] {
        assert_eq!(err.matches(task).count(), 1, "{task} once: {err}");
    }
}

#[test]
fn sim_robot_serves_for_the_given_seconds_then_stops() {
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sim2real/config/sim.toml");
    let domain = (std::process::id() % 200 + 15).to_string();
    let start = std::time::Instant::now();
    let out = run_ok(
        &[
            "sim-robot",
            "--scene",
            "cloth",
            "--seconds",
            "2",
            "--domain-id",
            &domain,
            "--config",
        ],
        &config,
    );
    assert!(start.elapsed().as_secs_f64() < 30.0, "it stops by itself");
    let report: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(report["motions"], 0);
    assert!(report["frames"].as_u64().unwrap() >= 2, "{report}");
    // a configuration whose crop the simulated camera cannot hold is refused by name
    let example =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("sim2real/config/example.toml");
    let out = drape()
        .args(["sim-robot", "--scene", "rope", "--seconds", "1", "--config"])
        .arg(&example)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("does not fit the simulated 640×480 camera"),
        "{err}"
    );
}

#[test]
fn eval_model_reports_planning_diagnostics_without_a_dataset() {
    let dir = std::env::temp_dir().join(format!("drape-eval-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("report.json");
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let (k8, k16) = (models.join("rope-k8-c3"), models.join("rope-k16-c3"));
    let text = run_ok(
        &[
            "eval-model",
            "--model",
            k8.to_str().unwrap(),
            k16.to_str().unwrap(),
            "--plan-states",
            "3",
            "--plan-candidates",
            "6",
            "--plan-tasks",
            "drape/FlattenRope-v0",
            "--json",
        ],
        &json,
    );
    assert!(
        text.contains("planning rank") && text.contains("top 10 %"),
        "{text}"
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let reports = report.as_array().expect("two models: an array");
    assert_eq!(reports.len(), 2);
    for (r, k) in reports.iter().zip([8, 16]) {
        assert_eq!(r["planning"]["k"], k);
        let task = &r["planning"]["tasks"][0];
        assert_eq!(task["task"], "drape/FlattenRope-v0");
        assert_eq!(
            (task["states"].as_u64(), task["candidates"].as_u64()),
            (Some(3), Some(6))
        );
        let rho = task["rank_iou"]["mean"].as_f64().unwrap();
        assert!((-1.0..=1.0).contains(&rho), "{rho}");
        for share in [
            "top10_iou",
            "top10_latent",
            "beats_no_change",
            "shuffled_top1",
        ] {
            let v = task[share].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&v), "{share} = {v}");
        }
        // the best candidate is at least as good as the model's choice and a random one
        let best = task["best_iou"].as_f64().unwrap();
        assert!(best >= task["chosen_iou"].as_f64().unwrap());
        assert!(best >= task["random_iou"].as_f64().unwrap());
    }
    // both models were scored on the same simulated set
    let starts: Vec<_> = reports
        .iter()
        .map(|r| &r["planning"]["tasks"][0]["start_iou"])
        .collect();
    assert_eq!(starts[0], starts[1]);

    // nothing to do, and a tracking task, are refused with the fix
    let out = drape()
        .args(["eval-model", "--plan-states", "0", "--model"])
        .arg(models.join("rope-k8-c3"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--data DATASET"));
    let out = drape()
        .args([
            "eval-model",
            "--plan-tasks",
            "drape/RopeUnloop-v0",
            "--model",
        ])
        .arg(models.join("rope-k8-c3"))
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("drape/FlattenRope-v0"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_kept_records_rebuild_the_published_tables() {
    // docs/records/ keeps the raw records behind docs/leaderboard.md's newer tables; every row
    // `drape leaderboard` makes of them must stand in the published page, word for word
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let published = std::fs::read_to_string(root.join("docs/leaderboard.md")).unwrap();
    let records = root.join("docs/records");
    let mut sets: Vec<_> = std::fs::read_dir(&records)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir())
        .collect();
    sets.sort();
    assert!(!sets.is_empty(), "no record sets in {}", records.display());
    for set in sets {
        let out = std::env::temp_dir().join(format!(
            "drape-kept-{}-{}",
            std::process::id(),
            set.file_name().unwrap().to_string_lossy()
        ));
        let _ = std::fs::remove_dir_all(&out);
        let run = drape()
            .arg("leaderboard")
            .arg(&set)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(
            run.status.success(),
            "drape leaderboard {}: {}",
            set.display(),
            String::from_utf8_lossy(&run.stderr)
        );
        let board = std::fs::read_to_string(out.join("leaderboard.md"))
            .unwrap_or_else(|e| panic!("leaderboard of {}: {e}", set.display()));
        let rows: Vec<&str> = board
            .lines()
            .filter(|l| l.starts_with("| ") && l.chars().nth(2).is_some_and(|c| c.is_ascii_digit()))
            .collect();
        assert!(!rows.is_empty(), "{board}");
        // the page of the kept records (hybrids' switching plots among them) renders
        browser::assert_page_renders(&out);
        for row in rows {
            // without the rank, which depends on which agents a table holds
            let cells = row.splitn(3, '|').nth(2).unwrap();
            assert!(
                published.contains(cells),
                "{}: the row `{row}` is not in docs/leaderboard.md; rebuild it with `drape leaderboard {}`",
                set.display(),
                set.display()
            );
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
}

#[test]
fn a_rerun_reproduces_the_kept_records_bit_for_bit() {
    // the kept SmoothCloth records (docs/records) were made before the Env trait split and the
    // table of agents, on the -v0 cloth with the first k = 8 cloth model (kept beside them);
    // the same seeds must give the same actions, IoUs and traces today
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let kept_models = root.join("docs/records/2026-12-15-smoothcloth/models");
    let kept = drape_bench::runner::read_records(
        &root.join("docs/records/2026-12-15-smoothcloth/zero.jsonl.gz"),
    )
    .unwrap();
    let out = std::env::temp_dir().join(format!("drape-rerun-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let run = drape()
        .args(["bench", "--suite", "short", "--tasks", "SmoothCloth"])
        .args(["--agents", "mpc:8,mpc:8/zero=relative", "--trials", "2"])
        .args(["--dynamics", "v0", "--models"])
        .arg(&kept_models)
        .args(["--workers", "2", "--gifs", "0", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let fresh = drape_bench::runner::read_records(&out.join("results.jsonl")).unwrap();
    assert_eq!(fresh.len(), 4);
    // The encoder's float kernels are chosen by the CPU's SIMD instruction set, so latents
    // (and the costs made of them) are bit-identical only on the same kind of CPU; elsewhere
    // they agree to float precision and everything the agent did must still be identical.
    let same_cpu = kept[0].provenance.machine == fresh[0].provenance.machine;
    if !same_cpu {
        eprintln!(
            "records kept on {}, rerun on {}: latents compared to 1e-5",
            kept[0].provenance.machine, fresh[0].provenance.machine
        );
    }
    for r in &fresh {
        let old = kept
            .iter()
            .find(|k| k.agent == r.agent && k.trial == r.trial)
            .unwrap_or_else(|| panic!("no kept record of {} trial {}", r.agent, r.trial));
        let what = format!("{} trial {}", r.agent, r.trial);
        assert_eq!(
            (r.env_seed, r.agent_seed),
            (old.env_seed, old.agent_seed),
            "{what}"
        );
        assert_eq!(
            (r.start_iou, r.final_iou),
            (old.start_iou, old.final_iou),
            "{what}"
        );
        assert_eq!(r.agent_config, old.agent_config, "{what}");
        assert_eq!(r.steps.len(), old.steps.len(), "{what}");
        for (t, (now, then)) in r.steps.iter().zip(&old.steps).enumerate() {
            let (now, then) = (
                serde_json::to_value(now).unwrap(),
                serde_json::to_value(then).unwrap(),
            );
            let (now, then) = (now.as_object().unwrap(), then.as_object().unwrap());
            for (key, value) in then {
                let got = now.get(key);
                if same_cpu || !LATENT_FIELDS.contains(&key.as_str()) {
                    assert_eq!(got, Some(value), "{what}, step {t}: {key} differs");
                } else {
                    assert_close(got.unwrap(), value, &format!("{what}, step {t}: {key}"));
                }
            }
            // the trace fields added after these records were made (the zero action's costs)
            for key in now.keys().filter(|k| !then.contains_key(*k)) {
                assert!(
                    ["hold_cost", "best_cost"].contains(&key.as_str()),
                    "{what}, step {t}: a new field {key}"
                );
            }
        }
    }
    std::fs::remove_dir_all(&out).unwrap();
}

/// The trace fields made of latents (floats from the encoder and the forward model).
const LATENT_FIELDS: [&str; 7] = [
    "distance",
    "selector_value",
    "hold_cost",
    "best_cost",
    "prediction_error",
    "predicted",
    "actual",
];

/// Two JSON numbers (or arrays of them, or nulls) agree to 1e-5 (relative beyond 1).
fn assert_close(a: &serde_json::Value, b: &serde_json::Value, what: &str) {
    match (a, b) {
        (serde_json::Value::Array(x), serde_json::Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "{what}: lengths");
            for (p, q) in x.iter().zip(y) {
                assert_close(p, q, what);
            }
        }
        (serde_json::Value::Number(x), serde_json::Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-5 * x.abs().max(y.abs()).max(1.0),
                "{what}: {x} vs {y}"
            );
        }
        _ => assert_eq!(a, b, "{what}"),
    }
}

#[test]
fn perf_dynamics_compares_a_change_with_the_unchanged_cloth_from_the_same_states() {
    let json = std::env::temp_dir().join(format!("drape-dynamics-{}.json", std::process::id()));
    run_ok(
        &[
            "perf",
            "dynamics",
            "--states",
            "2",
            "--variants",
            "tolerance-1e-6",
            "--rest-steps",
            "20",
            "--fold-seeds",
            "1",
            "--json",
        ],
        &json,
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let variants = report["variants"].as_array().unwrap();
    // v0, the chaos floor (v0 from starts moved 0.1 mm), then the change
    assert_eq!(variants.len(), 3, "{report}");
    assert_eq!(variants[0]["speedup_vs_v0"], 1.0);
    assert_eq!(variants[0]["mean_mask_iou_to_v0"], 1.0);
    assert!(
        variants[1]["variant"]
            .as_str()
            .unwrap()
            .contains("chaos floor")
    );
    assert_eq!(variants[2]["variant"], "tolerance-1e-6");
    // the oracle's fold: v0 folds as itself, the chaos floor is not folded
    assert_eq!(variants[0]["folds_as_v0"], 1);
    assert!(variants[1]["folds_as_v0"].is_null());
    for v in &variants[1..] {
        let iou = v["mean_mask_iou_to_v0"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&iou), "{report}");
        assert_eq!(v["pulls"], 2);
        assert!(v["physics_steps_per_pull"].as_f64().unwrap() > 20.0);
    }
    std::fs::remove_file(&json).unwrap();
    let err = refused(&["perf", "dynamics", "--variants", "tolerance-1e-6+faster"]);
    assert!(
        err.contains("'faster'") && err.contains("timestep-4ms"),
        "{err}"
    );
    let err = refused(&["perf", "dynamics", "--scene", "ropes"]);
    assert!(
        err.contains("'ropes'") && err.contains("rope or cloth"),
        "{err}"
    );
}

#[test]
fn perf_dynamics_resets_make_every_variants_starts_from_the_same_draws() {
    let json = std::env::temp_dir().join(format!("drape-perf-resets-{}.json", std::process::id()));
    run_ok(
        &[
            "perf",
            "dynamics",
            "--states",
            "0",
            "--resets",
            "2",
            "--variants",
            "reset-settle-last",
            "--json",
        ],
        &json,
    );
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    // no pulls were asked for: only the resets of v0 and the change (no chaos floor)
    assert_eq!(report["variants"].as_array().unwrap().len(), 0, "{report}");
    let rows = report["reset_variants"].as_array().unwrap();
    assert_eq!(rows.len(), 2, "{report}");
    assert_eq!(rows[0]["mean_mask_iou_to_v0_start"], 1.0);
    assert_eq!(rows[0]["start_iou_minus_v0_mean"], 0.0);
    assert_eq!(rows[1]["variant"], "reset-settle-last");
    for r in rows {
        let starts = r["start_iou"].as_array().unwrap();
        assert_eq!(starts.len(), 2, "{report}");
        // a crumpled start covers part of the flat cloth, never none or all of it
        assert!(
            starts
                .iter()
                .all(|x| (0.05..0.99).contains(&x.as_f64().unwrap())),
            "{report}"
        );
    }
    let steps = |r: &serde_json::Value| r["physics_steps_per_reset"].as_f64().unwrap();
    assert!(steps(&rows[1]) < steps(&rows[0]), "{report}");
    let err = refused(&["perf", "dynamics", "--scene", "rope", "--resets", "3"]);
    assert!(
        err.contains("--scene cloth") && err.contains("--resets 0"),
        "{err}"
    );
    let err = refused(&["perf", "dynamics", "--states", "0"]);
    assert!(err.contains("--states 0 --resets 0"), "{err}");
}

#[test]
fn perf_env_measures_every_version_in_interleaved_rounds_against_its_v0() {
    let json = std::env::temp_dir().join(format!("drape-perf-env-{}.json", std::process::id()));
    let out = run_ok(
        &[
            "perf",
            "env",
            "--actions",
            "3",
            "--rounds",
            "2",
            "--renders",
            "1",
            "--raw-steps",
            "10",
            "--json",
        ],
        &json,
    );
    assert!(out.contains("in 2 rounds"), "{out}");
    let rows: Vec<serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    std::fs::remove_file(&json).unwrap();
    let names: Vec<String> = rows
        .iter()
        .map(|r| {
            format!(
                "{}-{}",
                r["scene"].as_str().unwrap(),
                r["dynamics"].as_str().unwrap()
            )
        })
        .collect();
    let cloth_versions =
        drape_envs::scenes::Dynamics::of_scene(drape_envs::scenes::SceneKind::Cloth);
    assert_eq!(names.len(), 1 + cloth_versions.len(), "{names:?}");
    assert_eq!(names[0], "rope-v0");
    for (row, name) in rows.iter().zip(&names) {
        assert_eq!(row["rounds"], 2, "{name}");
        let ratio = row["pulls_per_s_vs_v0"].as_f64().unwrap();
        if name.ends_with("-v0") {
            assert_eq!(ratio, 1.0, "{name} is its own baseline");
        } else {
            assert!(ratio > 0.0, "{name}: {ratio}");
        }
        assert!(
            row["physics_steps_per_pull"].as_f64().unwrap() > 0.0,
            "{name}"
        );
    }
    let err = refused(&["perf", "env", "--actions", "3", "--rounds", "4"]);
    assert!(
        err.contains("--rounds 4") && err.contains("at most --actions"),
        "{err}"
    );
}

#[test]
fn perf_stability_checks_every_pull_and_resumes_from_its_episodes_file() {
    let dir = std::env::temp_dir().join(format!("drape-stability-{}", std::process::id()));
    let out = dir.join("v1.jsonl");
    let args = |o: &std::path::Path| {
        vec![
            "perf".to_string(),
            "stability".into(),
            "--env".into(),
            "drape/SmoothCloth-v1".into(),
            "--actions".into(),
            "40".into(),
            "--out".into(),
            o.display().to_string(),
        ]
    };
    // what a run prints, which must succeed; and what a refused one says
    let ok = |args: &[String]| {
        let run = drape().args(args).output().unwrap();
        let text = String::from_utf8_lossy(&run.stdout).into_owned();
        assert!(
            run.status.success(),
            "{text}{}",
            String::from_utf8_lossy(&run.stderr)
        );
        text
    };
    let refused = |args: &[String]| {
        let run = drape().args(args).output().unwrap();
        assert!(!run.status.success(), "{args:?} ran");
        String::from_utf8_lossy(&run.stderr).into_owned()
    };
    let text = ok(&args(&out));
    assert!(
        text.contains("1 episodes, 40 pick-pulls; diverged in 0 episodes"),
        "{text}"
    );
    assert!(
        text.contains("one layer through another (parts >= 3 edges apart) after 0 pick-pulls"),
        "{text}"
    );
    let lines = std::fs::read_to_string(&out).unwrap();
    let episode: serde_json::Value = serde_json::from_str(lines.trim()).unwrap();
    assert_eq!(
        (episode["episode"].as_u64(), episode["actions"].as_u64()),
        (Some(0), Some(40))
    );
    // a second run finds the episode done and plays nothing
    let text = ok(&args(&out));
    assert!(
        text.contains("1 already in") && text.contains("0 to play"),
        "{text}"
    );
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        lines,
        "nothing is appended"
    );
    // the file of another env is refused, and so is a tracking task
    let mut other = args(&out);
    other[3] = "drape/SmoothCloth-v0".into();
    let err = refused(&other);
    assert!(
        err.contains("holds episodes of drape/SmoothCloth-v1"),
        "{err}"
    );
    other[3] = "drape/ClothFold-v1".into();
    let err = refused(&other);
    assert!(err.contains("tracking task"), "{err}");
    // a candidate on top of the version is played with its changes, under its own label
    let steps = |line: &str| {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        (
            v["env"].as_str().unwrap().to_string(),
            v["physics_steps"].as_u64().unwrap(),
        )
    };
    let with_changes = |file: &str, changes: &str| {
        let mut a = args(&dir.join(file));
        a.extend(["--changes".into(), changes.into()]);
        a
    };
    let text = ok(&with_changes("capped.jsonl", "settle-cap-0.2s"));
    assert!(
        text.contains("drape/SmoothCloth-v1+settle-cap-0.2s: 1 episodes"),
        "{text}"
    );
    let (label, capped_steps) = steps(&std::fs::read_to_string(dir.join("capped.jsonl")).unwrap());
    let (_, plain_steps) = steps(lines.trim());
    assert_eq!(label, "drape/SmoothCloth-v1+settle-cap-0.2s");
    assert!(
        capped_steps < plain_steps * 4 / 5,
        "the cap settles in fewer steps: {capped_steps} vs {plain_steps}"
    );
    // the plain env's file refuses the candidate, and an unknown change names the known ones
    let err = refused(&with_changes("v1.jsonl", "settle-cap-0.2s"));
    assert!(
        err.contains("not drape/SmoothCloth-v1+settle-cap-0.2s"),
        "{err}"
    );
    let err = refused(&with_changes("unknown.jsonl", "faster"));
    assert!(
        err.contains("'faster'") && err.contains("timestep-4ms"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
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
            && notes[0].contains("give --dynamics v"),
        "{}",
        notes[0]
    );
    // it ran all the same: the note informs, it does not refuse a transfer experiment
    assert!(dir.join("results.jsonl").is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn collect_says_when_its_shards_leave_a_worker_waiting() {
    let dir = std::env::temp_dir().join(format!("drape-collect-shards-{}", std::process::id()));
    let collect = |shard_size: &str, out: &std::path::Path| {
        run_ok_with_stderr(
            &[
                "collect",
                "--scene",
                "rope",
                "--samples",
                "33",
                "--traj-len",
                "2",
                "--workers",
                "2",
                "--seed",
                "1",
                "--shard-size",
                shard_size,
                "--out",
            ],
            out,
        )
    };
    // 11 trajectories in shards of 8 and 3: one worker collects 8 while the other waits
    let (stdout, stderr) = collect("8", &dir.join("uneven"));
    assert!(stdout.contains("11 trajectories"), "{stdout}");
    assert!(
        stderr.contains("busy only 69 %") && stderr.contains("`--shard-size 6`"),
        "no note of the waiting worker: {stderr}"
    );
    // shards of 6 and 5 are as even as 11 gets: no note
    let (_, stderr) = collect("6", &dir.join("even"));
    assert!(!stderr.contains("--shard-size"), "{stderr}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn leaderboard_pairs_each_agent_with_itself_in_another_run() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let records = |set: &str| root.join("docs/records").join(set);
    let out = std::env::temp_dir().join(format!("drape-against-run-{}", std::process::id()));
    // mpc:8 on FlattenRope with the same model from the same 30 starts, in two runs made days
    // apart: the paired difference is exactly 0 (bit-identical episodes)
    let (small, rope22k) = (
        records("2026-12-20-small-pulls"),
        records("2026-12-18-rope22k"),
    );
    let md = run_ok(
        &[
            "leaderboard",
            small.to_str().unwrap(),
            "--against-run",
            rope22k.to_str().unwrap(),
            "--out",
        ],
        &out,
    );
    assert!(
        md.contains("## Paired against the same agents in")
            && md.contains("| drape/FlattenRope-v0 | mpc:8 | +0.000 ± 0.000 | +0 pp | 30 |"),
        "{md}"
    );
    // runs that share no agent on a task are refused with what each holds
    let err = refused(&[
        "leaderboard",
        records("2026-12-15-smoothcloth").to_str().unwrap(),
        "--against-run",
        rope22k.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        err.contains("no agent ran the same task") && err.contains("that run holds"),
        "{err}"
    );
    // one baseline at a time
    let err = refused(&[
        "leaderboard",
        rope22k.to_str().unwrap(),
        "--against",
        "mpc:8",
        "--against-run",
        rope22k.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(err.contains("cannot be used with"), "{err}");
    std::fs::remove_dir_all(&out).ok();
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
