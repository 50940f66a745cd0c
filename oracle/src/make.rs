//! `make` for every registered id, tracking tasks included: their reference demonstrations are
//! made by the oracle (once per task and configuration in a process) or loaded from disk.

use std::collections::HashMap;
use std::path::Path;
use std::sync::{Arc, Mutex, OnceLock};

use drape_envs::scenes::Dynamics;
use drape_envs::tasks::TrackingTask;
use drape_envs::{EnvConfig, EnvState, SimEnv, make_with_references};

use crate::demo::generate;
use crate::error::{OracleError, Result};
use crate::store::load_dir;

/// Seed of the default reference demonstration of every tracking task: one reference, held
/// constant, as in the thesis's tracking experiments.
pub const REFERENCE_SEED: u64 = 0;

type Cache = Mutex<HashMap<(TrackingTask, Dynamics, String), Arc<EnvState>>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The default reference start state of `task` on `dynamics` under `config` (made once, then
/// cached).
pub fn default_reference(
    task: TrackingTask,
    dynamics: Dynamics,
    config: &EnvConfig,
) -> Result<EnvState> {
    let key = (
        task,
        dynamics,
        serde_json::to_string(config).expect("configs serialise"),
    );
    if let Some(s) = cache().lock().expect("cache lock").get(&key) {
        return Ok((**s).clone());
    }
    let demo = generate(task, dynamics, REFERENCE_SEED, config)?;
    let state = Arc::new(demo.start);
    cache()
        .lock()
        .expect("cache lock")
        .insert(key, state.clone());
    Ok((*state).clone())
}

/// Builds any registered env; tracking tasks get the default reference demonstration.
///
/// ```no_run
/// use drape_envs::{Env, EnvConfig, GoalEnv};
/// let mut env = drape_oracle::make("drape/ClothUnfoldII-v0", &EnvConfig::default())?;
/// let (obs, info) = env.reset(Some(0))?;
/// println!("{} sub-goals, IoU to the first {}", env.subgoals().len(), info["stage_iou"]);
/// # Ok::<(), drape_oracle::OracleError>(())
/// ```
pub fn make(id: &str, config: &EnvConfig) -> Result<SimEnv> {
    let spec = drape_envs::registry::spec(id)?;
    let references = match spec.task.tracking {
        Some(task) => vec![default_reference(task, spec.task.dynamics, config)?],
        None => Vec::new(),
    };
    Ok(make_with_references(id, config, references)?)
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
