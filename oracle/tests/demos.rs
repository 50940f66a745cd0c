//! Demonstrations on disk and tracking episodes reset from them.

use std::path::Path;

use drape_envs::protocol::TrackingStarts;
use drape_envs::scenes::Dynamics;
use drape_envs::tasks::{TaskSpec, TrackingTask};
use drape_envs::{Env, EnvConfig, GoalEnv, ManipulationEnv, StatefulEnv};
use drape_oracle::store::{Manifest, ManifestEntry, load, save, save_manifest};
use drape_oracle::{OracleError, generate, make_from_demos};

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("drape-oracle-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn save_load_round_trip_is_exact() {
    let demo = generate(
        TrackingTask::RopeUnloop,
        Dynamics::V0,
        3,
        &EnvConfig::default(),
    )
    .unwrap();
    let dir = tmp("roundtrip");
    save(&demo, &dir).unwrap();
    let back = load(&dir).unwrap();
    assert_eq!(back, demo, "a loaded demonstration equals the saved one");
    assert_eq!(back.subgoals().len(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn corrupt_error(dir: &Path) -> String {
    match load(dir) {
        Err(e @ (OracleError::Corrupt { .. } | OracleError::Io { .. })) => e.to_string(),
        other => panic!("expected a file error, got {other:?}"),
    }
}

#[test]
fn corrupt_files_are_named_in_the_error() {
    let demo = generate(
        TrackingTask::RopeUnloop,
        Dynamics::V0,
        4,
        &EnvConfig::default(),
    )
    .unwrap();
    let dir = tmp("corrupt");
    save(&demo, &dir).unwrap();
    // one flipped byte in an array file
    let depth = dir.join("recorded_depth.npy");
    let mut bytes = std::fs::read(&depth).unwrap();
    let n = bytes.len();
    bytes[n - 3] ^= 0x40;
    std::fs::write(&depth, &bytes).unwrap();
    let err = corrupt_error(&dir);
    assert!(
        err.contains("recorded_depth.npy") && err.contains("checksum"),
        "{err}"
    );
    // a truncated demo.json
    save(&demo, &dir).unwrap();
    let json = dir.join("demo.json");
    let text = std::fs::read_to_string(&json).unwrap();
    std::fs::write(&json, &text[..text.len() / 2]).unwrap();
    let err = corrupt_error(&dir);
    assert!(
        err.contains("demo.json") && err.contains("drape oracle generate"),
        "{err}"
    );
    // a missing array file
    save(&demo, &dir).unwrap();
    std::fs::remove_file(dir.join("actions.npy")).unwrap();
    let err = corrupt_error(&dir);
    assert!(err.contains("actions.npy"), "{err}");
    // a newer format version
    save(&demo, &dir).unwrap();
    let text = std::fs::read_to_string(&json).unwrap();
    std::fs::write(
        &json,
        text.replace("\"format_version\": 1", "\"format_version\": 99"),
    )
    .unwrap();
    let err = corrupt_error(&dir);
    assert!(err.contains("format version 99"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn tracking_env_resets_exactly_from_a_stored_demonstration() {
    let config = EnvConfig::default();
    let task = TrackingTask::RopeUnloop;
    let demo = generate(task, Dynamics::V0, 5, &config).unwrap();
    let set = tmp("set");
    let dir = set.join("RopeUnloop-0005");
    save(&demo, &dir).unwrap();
    save_manifest(
        &Manifest {
            format_version: 1,
            demos: vec![ManifestEntry {
                dir: "RopeUnloop-0005".into(),
                task: task.name().into(),
                seed: 5,
                reached: true,
            }],
        },
        &set,
    )
    .unwrap();
    let mut from_disk = make_from_demos(&task.id(), &config, &set).unwrap();
    let (obs, info) = from_disk.reset(Some(11)).unwrap();
    assert_eq!(
        obs, demo.start_obs,
        "the episode starts bit-identical to the demonstration"
    );
    assert_eq!(from_disk.subgoals(), demo.subgoals());
    assert_eq!(
        from_disk.goal(),
        Some(&demo.subgoals()[0]),
        "the first sub-goal is active"
    );
    assert_eq!(info["stage"], 0);
    // the same actions from the in-memory state and from the stored one give identical frames
    let mut in_memory = drape_oracle::make(&task.id(), &config).unwrap();
    let (obs2, _) = in_memory.reset_from(Some(0), &demo.start).unwrap();
    assert_eq!(obs2, obs);
    let budget = from_disk.stage_budget().unwrap();
    assert_eq!(budget, 20);
    for k in 0..budget + 1 {
        let a = drape_envs::PickPull::new(0.1 * (k % 5) as f32 - 0.2, 0.0, 0.0, 0.3, -0.2, 0.0);
        let s1 = from_disk.step(&a).unwrap();
        let s2 = in_memory.step(&a).unwrap();
        assert_eq!(s1.obs, s2.obs, "step {k}");
        assert_eq!(s1.info, s2.info, "step {k}");
        // stage 0 for the first `budget` actions, then stage 1 becomes active
        assert_eq!(s1.info["stage"], if k < budget { 0 } else { 1 }, "step {k}");
        assert_eq!(
            s1.info["next_stage"],
            if k + 1 < budget { 0 } else { 1 },
            "step {k}"
        );
    }
    assert_eq!(from_disk.goal(), Some(&demo.subgoals()[1]));
    std::fs::remove_dir_all(&set).unwrap();
}

#[test]
fn tracking_ids_without_references_are_refused_with_the_fix() {
    let says_how =
        |err: &str| err.contains("drape_oracle::make") && err.contains("drape oracle generate");
    let err = match drape_envs::make("drape/ClothFold-v0", &EnvConfig::default()) {
        Ok(_) => panic!("make built a tracking env without references"),
        Err(e) => e.to_string(),
    };
    assert!(says_how(&err), "{err}");
    // the bare env refuses a plain reset the same way
    let task = TaskSpec::tracking(TrackingTask::ClothFold);
    let mut env = ManipulationEnv::new(task, EnvConfig::default()).unwrap();
    let err = env.reset(Some(0)).unwrap_err().to_string();
    assert!(says_how(&err), "{err}");
    // a short-horizon state is refused by a tracking env
    let mut short = drape_envs::make("drape/SmoothCloth-v0", &EnvConfig::default()).unwrap();
    short.reset(Some(0)).unwrap();
    let state = short.get_state().unwrap();
    let err = env.reset_from(Some(0), &state).unwrap_err().to_string();
    assert!(err.contains("no sub-goals"), "{err}");
}

fn conform(id: &str) {
    // the rope with a reference per seed (every seed its own start); the cloth tasks with the
    // single reference, since each cloth reference costs an oracle run (tests/starts.rs checks
    // the per-seed starts); the time limit is checked on the rope (80 actions), the cloth's
    // 4 × 40 would take minutes
    let rope = id.contains("Rope");
    let starts = if rope {
        TrackingStarts::PerSeed
    } else {
        TrackingStarts::Single
    };
    let mut env = drape_oracle::make_with_starts(id, &EnvConfig::default(), starts).unwrap();
    let spec = env.spec().unwrap().clone();
    let opts = drape_envs::CheckOptions {
        seed: 2,
        steps: 3,
        random_start: rope,
        horizon: (spec.task.scene == drape_envs::scenes::SceneKind::Rope)
            .then_some(spec.task.horizon),
    };
    drape_envs::check_stateful_env(&mut env, &opts).unwrap_or_else(|e| panic!("{id}: {e}"));
    // after a reset the env carries its sub-goals
    assert_eq!(
        spec.task.horizon,
        env.subgoals().len() * env.stage_budget().unwrap()
    );
    assert_eq!(
        spec.task.horizon,
        env.subgoals().len() * env.stage_budget().unwrap()
    );
}

#[test]
fn rope_unloop_conforms() {
    conform("drape/RopeUnloop-v0");
}

#[test]
fn cloth_unfold_one_conforms() {
    conform("drape/ClothUnfoldI-v0");
}

#[test]
fn cloth_unfold_two_conforms() {
    conform("drape/ClothUnfoldII-v0");
}

#[test]
fn cloth_fold_conforms() {
    conform("drape/ClothFold-v0");
}

#[test]
fn cloth_cover_conforms() {
    conform("drape/ClothCover-v0");
}

#[test]
fn every_tracking_id_has_a_conformance_test() {
    let src = include_str!("demos.rs");
    for t in TrackingTask::ALL {
        assert!(
            src.contains(&format!("conform(\"{}\")", t.id())),
            "{} has no conformance test",
            t.id()
        );
    }
}

#[test]
fn demonstrations_on_the_v1_cloth_build_the_v1_env_and_only_it() {
    let config = EnvConfig::default();
    let task = TrackingTask::ClothFold;
    let demo = generate(task, Dynamics::V1, 0, &config).unwrap();
    assert_eq!(demo.meta.env_id, "drape/ClothFold-v1");
    let set = tmp("v1-set");
    save(&demo, &set.join("ClothFold-0000")).unwrap();
    save_manifest(
        &Manifest {
            format_version: 1,
            demos: vec![ManifestEntry {
                dir: "ClothFold-0000".into(),
                task: task.name().into(),
                seed: 0,
                reached: true,
            }],
        },
        &set,
    )
    .unwrap();
    let mut env = make_from_demos(&task.id_at(Dynamics::V1), &config, &set).unwrap();
    let (obs, _) = env.reset(Some(0)).unwrap();
    assert_eq!(obs, demo.start_obs);
    let err = make_from_demos(&task.id(), &config, &set)
        .err()
        .expect("v1 demonstrations do not build the v0 env")
        .to_string();
    assert!(
        err.contains("made for drape/ClothFold-v1, not drape/ClothFold-v0")
            && err.contains("drape oracle generate --task drape/ClothFold-v0"),
        "{err}"
    );
    std::fs::remove_dir_all(&set).unwrap();
}
