//! The benchmark protocol: which tasks each benchmark suite runs and which seeds a trial uses.
//! The Rust runner (`drape-bench`) and the Python harness (`drape.bench`, through the
//! `drape._drape` module) both read it from here, so the two cannot drift apart.

use crate::registry::{env_id, registry};
use crate::scenes::Dynamics;
use crate::tasks::{Start, TrackingTask};

/// The names of the benchmark suites, in the order help lists them.
pub const SUITE_NAMES: [&str; 4] = ["quick", "short", "tracking", "thesis"];

/// The dynamics version the suites run their tasks on unless told otherwise (`drape bench
/// --dynamics`, `drape.bench.run(..., dynamics=...)`): v1, the cloth the shipped cloth models
/// were trained on. A scene
/// without the version asked for (the rope has only v0) keeps v0. Records made on v0 stay
/// reproducible with `--dynamics v0`.
pub const SUITE_DYNAMICS: Dynamics = Dynamics::V1;

/// The env ids a suite runs, in a stable order; `None` for an unknown suite name.
///
/// - `quick`: FlattenRope and SmoothCloth (the main job);
/// - `short`: every short-horizon task with a random start (FlattenRope, RandomRope,
///   SmoothCloth, RandomCloth);
/// - `tracking`: every tracking task;
/// - `thesis`: the tasks of the thesis's Tables 4.1, 4.3 and 4.4 (FlattenRope, SmoothCloth,
///   RopeUnloop, ClothUnfoldI, ClothUnfoldII).
pub fn suite_tasks(name: &str) -> Option<Vec<String>> {
    let id = |task: &str| env_id(task, Dynamics::V0);
    let tracking = |tasks: &[TrackingTask]| tasks.iter().map(|t| t.id()).collect::<Vec<_>>();
    Some(match name {
        "quick" => vec![id("FlattenRope"), id("SmoothCloth")],
        "short" => registry()
            .into_iter()
            .filter(|s| {
                s.task.tracking.is_none()
                    && s.task.start == Start::Random
                    && s.task.dynamics == Dynamics::V0
            })
            .map(|s| s.id)
            .collect(),
        "tracking" => tracking(&TrackingTask::ALL),
        "thesis" => {
            let mut ids = vec![id("FlattenRope"), id("SmoothCloth")];
            ids.extend(tracking(&[
                TrackingTask::RopeUnloop,
                TrackingTask::ClothUnfoldI,
                TrackingTask::ClothUnfoldII,
            ]));
            ids
        }
        _ => return None,
    })
}

/// [`suite_tasks`] with every task on `dynamics` where its scene has that version (the
/// others keep theirs); `None` for an unknown suite name.
pub fn suite_tasks_on(name: &str, dynamics: Dynamics) -> Option<Vec<String>> {
    suite_tasks(name).map(|ids| {
        ids.iter()
            .map(|id| crate::registry::on_dynamics(id, dynamics).expect("suite ids are registered"))
            .collect()
    })
}

/// The seeds of trial `trial` of a run with base seed `seed`: `(env, agent)`. The env's start
/// (`seed + trial`) is shared by every agent, so results are paired; the agent's seed is mixed
/// so that neighbouring trials draw unrelated streams.
pub fn trial_seeds(seed: u64, trial: u64) -> (u64, u64) {
    let env = seed.wrapping_add(trial);
    let agent = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(trial)
        .rotate_left(17);
    (env, agent)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_suite_names_registered_tasks_and_short_is_the_random_start_short_tasks() {
        let ids: Vec<String> = registry().into_iter().map(|s| s.id).collect();
        for name in SUITE_NAMES {
            let tasks = suite_tasks(name).unwrap();
            assert!(
                !tasks.is_empty() && tasks.iter().all(|t| ids.contains(t)),
                "{name}"
            );
        }
        assert_eq!(
            suite_tasks("short").unwrap(),
            [
                "drape/FlattenRope-v0",
                "drape/RandomRope-v0",
                "drape/SmoothCloth-v0",
                "drape/RandomCloth-v0"
            ]
        );
        assert_eq!(
            suite_tasks("tracking").unwrap().len(),
            TrackingTask::ALL.len()
        );
        assert!(suite_tasks("long").is_none());
    }

    #[test]
    fn the_suites_run_the_cloth_on_the_version_asked_for_and_the_rope_on_v0() {
        assert_eq!(
            suite_tasks_on("quick", Dynamics::V1).unwrap(),
            ["drape/FlattenRope-v0", "drape/SmoothCloth-v1"]
        );
        // the default is the dynamics of the shipped cloth models
        assert_eq!(
            suite_tasks_on("quick", SUITE_DYNAMICS).unwrap(),
            ["drape/FlattenRope-v0", "drape/SmoothCloth-v1"]
        );
        assert_eq!(
            suite_tasks_on("short", Dynamics::V0).unwrap(),
            suite_tasks("short").unwrap()
        );
        let tracking = suite_tasks_on("tracking", Dynamics::V1).unwrap();
        assert!(tracking.contains(&"drape/RopeUnloop-v0".to_string()));
        assert!(tracking.contains(&"drape/ClothUnfoldII-v1".to_string()));
        assert!(suite_tasks_on("long", Dynamics::V1).is_none());
    }

    #[test]
    fn trial_seeds_are_the_published_ones() {
        // golden values: trials 5 and 29 of base seed 0 are those of the records kept in
        // docs/records/2026-12-15-smoothcloth; changing the mixing breaks pairing with them
        assert_eq!(trial_seeds(0, 5), (5, 655_360));
        assert_eq!(trial_seeds(0, 29), (29, 3_801_088));
        assert_eq!(trial_seeds(7, 2), (9, 12_116_079_458_078_336_776));
    }
}
