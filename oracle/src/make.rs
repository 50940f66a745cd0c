//! `make` for every registered id, tracking tasks included: their reference demonstrations are
//! made by the oracle (once per task, seed and configuration in a process) or loaded from disk.

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, OnceLock};

use drape_envs::protocol::TrackingStarts;
use drape_envs::scenes::Dynamics;
use drape_envs::tasks::TrackingTask;
use drape_envs::{
    EnvConfig, EnvError, EnvState, ReferenceSource, SimEnv, make_with_reference_source,
    make_with_references,
};

use crate::demo::generate;
use crate::error::{OracleError, Result};
use crate::store::load_dir;

/// Seed of the single reference demonstration of a tracking task
/// ([`TrackingStarts::Single`], the thesis's protocol).
pub const REFERENCE_SEED: u64 = drape_envs::protocol::REFERENCE_SEED;

type Cache = Mutex<HashMap<(TrackingTask, Dynamics, String, u64), Arc<EnvState>>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The reference start state of `task` on `dynamics` under `config` for env seed `seed`: the
/// start of the oracle's demonstration on that seed (made once per process, then cached).
pub fn reference(
    task: TrackingTask,
    dynamics: Dynamics,
    seed: u64,
    config: &EnvConfig,
) -> Result<EnvState> {
    let key = (
        task,
        dynamics,
        serde_json::to_string(config).expect("configs serialise"),
        seed,
    );
    if let Some(s) = cache().lock().expect("cache lock").get(&key) {
        return Ok((**s).clone());
    }
    let demo = generate(task, dynamics, seed, config)?;
    let state = Arc::new(demo.start);
    cache()
        .lock()
        .expect("cache lock")
        .insert(key, state.clone());
    Ok((*state).clone())
}

/// The single reference start state of `task` ([`REFERENCE_SEED`]'s demonstration).
pub fn default_reference(
    task: TrackingTask,
    dynamics: Dynamics,
    config: &EnvConfig,
) -> Result<EnvState> {
    reference(task, dynamics, REFERENCE_SEED, config)
}

/// Builds any registered env; each seeded reset of a tracking task starts from the oracle's
/// demonstration on that seed ([`TrackingStarts::PerSeed`]), made on first use.
///
/// ```no_run
/// use drape_envs::{Env, EnvConfig, GoalEnv};
/// let mut env = drape_oracle::make("drape/ClothUnfoldII-v0", &EnvConfig::default())?;
/// let (obs, info) = env.reset(Some(0))?;
/// println!("{} sub-goals, IoU to the first {}", env.subgoals().len(), info["stage_iou"]);
/// # Ok::<(), drape_oracle::OracleError>(())
/// ```
pub fn make(id: &str, config: &EnvConfig) -> Result<SimEnv> {
    make_with_starts(id, config, TrackingStarts::PerSeed)
}

/// Builds any registered env, a tracking task's starts as `starts` says: one reference per
/// reset seed, or the single reference of [`REFERENCE_SEED`] for every reset.
pub fn make_with_starts(id: &str, config: &EnvConfig, starts: TrackingStarts) -> Result<SimEnv> {
    let spec = drape_envs::registry::spec(id)?;
    let Some(task) = spec.task.tracking else {
        return Ok(make_with_references(id, config, Vec::new())?);
    };
    let dynamics = spec.task.dynamics;
    match starts {
        TrackingStarts::Single => {
            let references = vec![default_reference(task, dynamics, config)?];
            Ok(make_with_references(id, config, references)?)
        }
        TrackingStarts::PerSeed => {
            let config_of_source = config.clone();
            let source: ReferenceSource = Arc::new(move |seed| {
                reference(task, dynamics, seed, &config_of_source).map_err(|e| {
                    EnvError::Config(format!(
                        "the reference demonstration of {} for env seed {seed} could not be made: {e}; reset with another seed, or build the env with drape_oracle::make_with_starts(.., TrackingStarts::Single) for the one reference of seed {REFERENCE_SEED}",
                        task.name()
                    ))
                })
            });
            Ok(make_with_reference_source(id, config, source)?)
        }
    }
}

/// Builds a tracking env whose references are the demonstrations stored under `dir` (written
/// by `drape oracle generate`); a seeded reset picks one of them. Demonstrations made for
/// another id (another task, or the same task on other dynamics) are refused.
pub fn make_from_demos(id: &str, config: &EnvConfig, dir: &Path) -> Result<SimEnv> {
    let demos = load_dir(dir)?;
    if let Some(other) = demos.iter().find(|d| d.meta.env_id != id) {
        return Err(OracleError::WrongDemonstrations {
            id: id.into(),
            dir: dir.into(),
            found: other.meta.env_id.clone(),
        });
    }
    let references = demos.into_iter().map(|d| d.start).collect();
    Ok(make_with_references(id, config, references)?)
}
