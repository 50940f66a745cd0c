//! The registry of environment ids (`drape/<Task>-v<N>`) and `make`.
//!
//! `make` always builds the same stack: `ActionChecker(TimeLimit(ManipulationEnv))`. Versions
//! bump whenever dynamics, observations or rewards change, so results stay comparable per id.

pub use crate::env_spec::EnvSpec;
use crate::error::{EnvError, Result};
use crate::manipulation::{EnvConfig, EnvState, ManipulationEnv};
use crate::pickpull_env::SimEnv;
use crate::scenes::SceneKind;
use crate::tasks::{Goal, Start, TaskSpec, TrackingTask};
use crate::wrappers::{ActionChecker, TimeLimit};

/// Seed of the fixed start of the "-X" variants.
pub const FIXED_START_SEED: u64 = 2020;

fn entry(name: &str, scene: SceneKind, start: Start, goal: Goal, description: &str) -> EnvSpec {
    EnvSpec {
        id: format!("drape/{name}-v0"),
        description: description.into(),
        task: TaskSpec::short(scene, start, goal),
    }
}

/// Every registered environment, in a stable order: the short-horizon tasks, then the tracking
/// tasks.
pub fn registry() -> Vec<EnvSpec> {
    use SceneKind::{Cloth, Rope};
    let mut all = vec![
        entry(
            "FlattenRope",
            Rope,
            Start::Random,
            Goal::Flat,
            "straighten a randomly bent rope (20 actions)",
        ),
        entry(
            "RandomRope",
            Rope,
            Start::Random,
            Goal::Random,
            "bring a random rope into another random shape (20 actions)",
        ),
        entry(
            "FlattenRopeX",
            Rope,
            Start::Fixed(FIXED_START_SEED),
            Goal::Flat,
            "FlattenRope from one fixed start, for side-by-side comparisons (20 actions)",
        ),
        entry(
            "SmoothCloth",
            Cloth,
            Start::Random,
            Goal::Flat,
            "smooth a crumpled cloth flat (40 actions)",
        ),
        entry(
            "RandomCloth",
            Cloth,
            Start::Random,
            Goal::Random,
            "bring a crumpled cloth into another random configuration (40 actions)",
        ),
        entry(
            "SmoothClothX",
            Cloth,
            Start::Fixed(FIXED_START_SEED),
            Goal::Flat,
            "SmoothCloth from one fixed start, for side-by-side comparisons (40 actions)",
        ),
    ];
    all.extend(TrackingTask::ALL.into_iter().map(|t| EnvSpec {
        id: t.id(),
        description: t.description().into(),
        task: TaskSpec::tracking(t),
    }));
    all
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
    let max_steps = config.max_episode_steps.unwrap_or(spec.task.horizon);
    let base = ManipulationEnv::new(spec.task.clone(), config.clone())?
        .with_spec(spec)
        .with_references(references)?;
    Ok(Box::new(ActionChecker::new(TimeLimit::new(
        base, max_steps,
    ))))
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
        assert!(
            all.iter()
                .all(|s| s.id.starts_with("drape/") && s.id.ends_with("-v0"))
        );
    }
}
