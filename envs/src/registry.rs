//! The registry of environment ids (`drape/<Task>-v<N>`) and `make`.
//!
//! `make` always builds the same stack: `ActionChecker(TimeLimit(ManipulationEnv))`. Versions
//! bump whenever dynamics, observations or rewards change, so results stay comparable per id.

pub use crate::env_spec::EnvSpec;
use crate::error::{EnvError, Result};
use crate::ids::env_id;
use crate::manipulation::{EnvConfig, EnvState, ManipulationEnv};
use crate::pickpull_env::SimEnv;
use crate::scenes::{Dynamics, SceneKind, Standing};
use crate::tasks::{Goal, Start, TaskSpec, TrackingTask};
use crate::wrappers::{ActionChecker, TimeLimit};

/// Seed of the fixed start of the "-X" variants.
pub const FIXED_START_SEED: u64 = 2020;

/// One short-horizon task, before it is paired with the dynamics versions of its scene.
struct ShortTask {
    name: &'static str,
    scene: SceneKind,
    start: Start,
    goal: Goal,
    description: &'static str,
}

/// The short-horizon tasks, in a stable order.
const SHORT_TASKS: [ShortTask; 6] = {
    use SceneKind::{Cloth, Rope};
    const fn task(
        name: &'static str,
        scene: SceneKind,
        start: Start,
        goal: Goal,
        description: &'static str,
    ) -> ShortTask {
        ShortTask {
            name,
            scene,
            start,
            goal,
            description,
        }
    }
    [
        task(
            "FlattenRope",
            Rope,
            Start::Random,
            Goal::Flat,
            "straighten a randomly bent rope (20 actions)",
        ),
        task(
            "RandomRope",
            Rope,
            Start::Random,
            Goal::Random,
            "bring a random rope into another random shape (20 actions)",
        ),
        task(
            "FlattenRopeX",
            Rope,
            Start::Fixed(FIXED_START_SEED),
            Goal::Flat,
            "FlattenRope from one fixed start, for side-by-side comparisons (20 actions)",
        ),
        task(
            "SmoothCloth",
            Cloth,
            Start::Random,
            Goal::Flat,
            "smooth a crumpled cloth flat (40 actions)",
        ),
        task(
            "RandomCloth",
            Cloth,
            Start::Random,
            Goal::Random,
            "bring a crumpled cloth into another random configuration (40 actions)",
        ),
        task(
            "SmoothClothX",
            Cloth,
            Start::Fixed(FIXED_START_SEED),
            Goal::Flat,
            "SmoothCloth from one fixed start, for side-by-side comparisons (40 actions)",
        ),
    ]
};

/// `task` registered once per dynamics version of its scene, oldest first.
fn versions(name: &str, task: TaskSpec, description: &str) -> Vec<EnvSpec> {
    Dynamics::of_scene(task.scene)
        .into_iter()
        .map(|d| EnvSpec {
            id: env_id(name, d),
            description: match d {
                Dynamics::V0 => description.to_string(),
                _ => format!("{description}; {d}: {}", d.summary()),
            },
            task: task.clone().with_dynamics(d),
        })
        .collect()
}

/// Every registered environment, in a stable order: the short-horizon tasks, then the tracking
/// tasks, each once per dynamics version of its scene (`-v0` and the MuJoCo 4.2 preview `-v5`
/// for every task, `-v1` to `-v4` for the cloth tasks).
pub fn registry() -> Vec<EnvSpec> {
    let short = SHORT_TASKS.iter().flat_map(|t| {
        versions(
            t.name,
            TaskSpec::short(t.scene, t.start, t.goal),
            t.description,
        )
    });
    let tracking = TrackingTask::ALL
        .into_iter()
        .flat_map(|t| versions(t.name(), TaskSpec::tracking(t), t.description()));
    short.chain(tracking).collect()
}

/// One task with the ids of its dynamics versions, as `drape envs` and the README list it.
#[derive(Debug, Clone)]
pub struct TaskIds {
    /// The task's name (`SmoothCloth`).
    pub name: String,
    /// Its ids, oldest version first.
    pub versions: Vec<EnvSpec>,
}

impl TaskIds {
    /// The id on the scene's current dynamics.
    pub fn current(&self) -> &EnvSpec {
        self.versions
            .iter()
            .find(|s| s.standing() == Standing::Current)
            .expect("every scene has a current version")
    }

    /// The ids a user is shown by default: the current one, then the thesis's reference where
    /// the task has one (`-v0` of a cloth task), then, in a build that links a newer MuJoCo
    /// line, the previews it runs.
    pub fn listed(&self) -> Vec<&EnvSpec> {
        let reference = self
            .versions
            .iter()
            .filter(|s| s.standing() == Standing::Reference);
        let previews_here = self
            .versions
            .iter()
            .filter(|s| s.standing() == Standing::Preview && s.task.dynamics.runs_here());
        std::iter::once(self.current())
            .chain(reference)
            .chain(previews_here)
            .collect()
    }

    /// The preview ids (versions on a newer MuJoCo line), oldest first.
    pub fn previews(&self) -> Vec<&EnvSpec> {
        self.versions
            .iter()
            .filter(|s| s.standing() == Standing::Preview)
            .collect()
    }

    /// The deprecated ids, oldest first.
    pub fn deprecated(&self) -> Vec<&EnvSpec> {
        self.versions
            .iter()
            .filter(|s| s.standing() == Standing::Deprecated)
            .collect()
    }
}

/// Every task with its ids, in the registry's order.
pub fn tasks() -> Vec<TaskIds> {
    let mut tasks: Vec<TaskIds> = Vec::new();
    for spec in registry() {
        match tasks.iter_mut().find(|t| t.name == spec.name()) {
            Some(task) => task.versions.push(spec),
            None => tasks.push(TaskIds {
                name: spec.name().to_string(),
                versions: vec![spec],
            }),
        }
    }
    tasks
}

/// Looks up an id.
pub fn spec(id: &str) -> Result<EnvSpec> {
    let all = registry();
    all.iter()
        .find(|s| s.id == id)
        .cloned()
        .ok_or_else(|| EnvError::UnknownEnvId {
            id: id.into(),
            known: all
                .iter()
                .map(|s| s.id.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        })
}

/// The id of the task registered as `id` on `dynamics` where its scene has that version (the
/// cloth tasks have v1 to v5, the rope tasks v0 and v5); otherwise `id` itself.
pub fn on_dynamics(id: &str, dynamics: Dynamics) -> Result<String> {
    let spec = spec(id)?;
    Ok(if dynamics.exists_for(spec.task.scene) {
        env_id(spec.name(), dynamics)
    } else {
        spec.id
    })
}

/// Builds the environment registered as `id` with `config`, wrapped in the standard stack.
///
/// Tracking tasks (`drape/RopeUnloop-v0`, `drape/ClothUnfoldI-v0`, …) start from reference
/// demonstrations, so `make` refuses them with the fix in the error: build them with
/// [`make_with_references`] or `drape_oracle::make` (which makes the references with the
/// oracle).
///
/// ```no_run
/// let env = drape_envs::make("drape/FlattenRope-v0", &drape_envs::EnvConfig::default())?;
/// # Ok::<(), drape_envs::EnvError>(())
/// ```
pub fn make(id: &str, config: &EnvConfig) -> Result<SimEnv> {
    make_with_references(id, config, Vec::new())
}

/// [`make`] for a tracking task with its reference start states (each an [`EnvState`] that
/// carries the sub-goals, as a demonstration stores it); a plain reset picks one of them with
/// the reset seed.
pub fn make_with_references(
    id: &str,
    config: &EnvConfig,
    references: Vec<EnvState>,
) -> Result<SimEnv> {
    let spec = spec(id)?;
    if spec.task.start == Start::Reference && references.is_empty() {
        return Err(EnvError::Config(format!(
            "{id} starts from oracle demonstrations and none were given: build it with drape_oracle::make (the oracle makes its reference demonstration), or with drape_envs::make_with_references and the start states of demonstrations written by `drape oracle generate`"
        )));
    }
    registered_stack(spec, config, |env| env.with_references(references))
}

/// Builds a tracking env whose every seeded reset starts from `source`'s reference for that
/// seed (`drape_oracle::make` gives it the oracle's demonstration of the seed).
pub fn make_with_reference_source(
    id: &str,
    config: &EnvConfig,
    source: crate::manipulation::ReferenceSource,
) -> Result<SimEnv> {
    let spec = spec(id)?;
    if spec.task.start != Start::Reference {
        return Err(EnvError::Config(format!(
            "{id} does not start from oracle demonstrations; build it with drape_envs::make"
        )));
    }
    registered_stack(spec, config, |env| env.with_reference_source(source))
}

/// The standard stack around the env of a registered `spec`, its starts set by `starts`.
fn registered_stack(
    spec: EnvSpec,
    config: &EnvConfig,
    starts: impl FnOnce(ManipulationEnv) -> Result<ManipulationEnv>,
) -> Result<SimEnv> {
    spec.task
        .dynamics
        .mujoco()
        .require_linked(spec.id.as_str())?;
    crate::deprecation::warn_once(&spec);
    let max_steps = config.max_episode_steps.unwrap_or(spec.task.horizon);
    let base = starts(ManipulationEnv::new(spec.task.clone(), config.clone())?.with_spec(spec))?;
    Ok(standard_stack(base, max_steps))
}

/// The standard stack of [`make`] around a task that has no id, e.g. a registered task with
/// another start (data collection's flat starts).
pub fn make_task(task: TaskSpec, config: &EnvConfig) -> Result<SimEnv> {
    let max_steps = config.max_episode_steps.unwrap_or(task.horizon);
    Ok(standard_stack(
        ManipulationEnv::new(task, config.clone())?,
        max_steps,
    ))
}

fn standard_stack(base: ManipulationEnv, max_steps: usize) -> SimEnv {
    Box::new(ActionChecker::new(TimeLimit::new(base, max_steps)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_id_lists_the_known_ones() {
        let err = spec("drape/SmoothClth-v0").unwrap_err().to_string();
        assert!(
            err.contains("drape/SmoothCloth-v0") && err.contains("drape/FlattenRope-v0"),
            "{err}"
        );
    }

    #[test]
    fn ids_are_unique_and_well_formed() {
        let all = registry();
        let mut ids: Vec<_> = all.iter().map(|s| s.id.clone()).collect();
        ids.sort();
        ids.dedup();
        assert_eq!(ids.len(), all.len());
        for s in &all {
            let d = s.task.dynamics;
            assert!(
                s.id.starts_with("drape/") && s.id.ends_with(&format!("-{d}")),
                "{}",
                s.id
            );
        }
    }

    #[test]
    fn each_task_lists_its_current_id_then_v0_and_deprecates_the_rest() {
        let tasks = tasks();
        assert_eq!(tasks.len(), SHORT_TASKS.len() + TrackingTask::ALL.len());
        let cloth = tasks.iter().find(|t| t.name == "SmoothCloth").unwrap();
        let listed: Vec<_> = cloth.listed().iter().map(|s| s.id.as_str()).collect();
        assert_eq!(listed, ["drape/SmoothCloth-v4", "drape/SmoothCloth-v0"]);
        let deprecated: Vec<_> = cloth.deprecated().iter().map(|s| s.id.as_str()).collect();
        assert_eq!(
            deprecated,
            [
                "drape/SmoothCloth-v1",
                "drape/SmoothCloth-v2",
                "drape/SmoothCloth-v3"
            ]
        );
        let rope = tasks.iter().find(|t| t.name == "FlattenRope").unwrap();
        let listed: Vec<_> = rope.listed().iter().map(|s| s.id.as_str()).collect();
        assert_eq!(listed, ["drape/FlattenRope-v0"]);
        assert!(rope.deprecated().is_empty());
        let old = spec("drape/ClothFold-v1").unwrap().deprecation().unwrap();
        assert!(
            old.contains("drape/ClothFold-v4 (current)") && old.contains("drape/ClothFold-v0"),
            "{old}"
        );
        assert_eq!(spec("drape/ClothFold-v0").unwrap().deprecation(), None);
        assert_eq!(spec("drape/ClothFold-v4").unwrap().deprecation(), None);
    }

    #[test]
    fn cloth_tasks_move_to_v1_and_rope_tasks_stay() {
        assert_eq!(
            on_dynamics("drape/ClothFold-v0", Dynamics::V1).unwrap(),
            "drape/ClothFold-v1"
        );
        assert_eq!(
            on_dynamics("drape/SmoothCloth-v1", Dynamics::V0).unwrap(),
            "drape/SmoothCloth-v0"
        );
        assert_eq!(
            on_dynamics("drape/FlattenRope-v0", Dynamics::V1).unwrap(),
            "drape/FlattenRope-v0"
        );
        assert_eq!(
            spec("drape/ClothUnfoldII-v1").unwrap().name(),
            "ClothUnfoldII"
        );
    }

    #[test]
    fn every_task_has_a_mujoco_4_2_preview_that_other_builds_refuse_with_the_fix() {
        let all = registry();
        let v5: Vec<_> = all
            .iter()
            .filter(|s| s.task.dynamics == Dynamics::V5)
            .collect();
        assert_eq!(v5.len(), SHORT_TASKS.len() + TrackingTask::ALL.len());
        assert!(v5.iter().all(|s| s.standing() == Standing::Preview));
        assert_eq!(
            on_dynamics("drape/FlattenRope-v0", Dynamics::V5).unwrap(),
            "drape/FlattenRope-v5"
        );
        if !Dynamics::V5.runs_here() {
            let refused = make("drape/SmoothCloth-v5", &EnvConfig::default())
                .err()
                .expect("a 3.17 build cannot run v5");
            assert_eq!(
                refused.to_string(),
                "drape/SmoothCloth-v5 is defined on MuJoCo 4.2.0, and this build links MuJoCo 3.17.0: \
                 build one that links MuJoCo 4.2 with `bash scripts/build-mujoco4.sh` (it prints the binary's path)"
            );
        }
    }

    #[test]
    fn every_task_has_v0_and_every_cloth_task_also_v1() {
        let all = registry();
        let ids = |d: Dynamics| all.iter().filter(move |s| s.task.dynamics == d);
        assert_eq!(
            ids(Dynamics::V0).count(),
            SHORT_TASKS.len() + TrackingTask::ALL.len()
        );
        let v1: Vec<_> = ids(Dynamics::V1).map(|s| s.id.as_str()).collect();
        assert!(v1.contains(&"drape/SmoothCloth-v1") && v1.contains(&"drape/ClothUnfoldII-v1"));
        assert!(ids(Dynamics::V1).all(|s| s.task.scene == SceneKind::Cloth));
        let cloth_v0 = ids(Dynamics::V0)
            .filter(|s| s.task.scene == SceneKind::Cloth)
            .count();
        assert_eq!(v1.len(), cloth_v0);
        for later in [Dynamics::V2, Dynamics::V3, Dynamics::V4] {
            assert_eq!(ids(later).count(), cloth_v0, "{later}");
            assert!(ids(later).all(|s| s.task.scene == SceneKind::Cloth));
        }
    }
}
